// expect: script 2:7 unions are not supported
union u { int i; float f; };
int main(void) { return 0; }

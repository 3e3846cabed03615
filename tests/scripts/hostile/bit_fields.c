// expect: script 2:25 bit-fields are not supported
struct flags { unsigned a : 1; unsigned b : 3; };
int main(void) { return 0; }

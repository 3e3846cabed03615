// expect: script 2:20 too many initialisers
int a[2] = { 1, 2, 3 };
int main(void) { return a[0]; }

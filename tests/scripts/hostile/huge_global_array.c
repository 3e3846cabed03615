// expect: script 2:7 memory limit exceeded
float big[512 * 1024 * 1024];
int main(void) { big[0] = 1; return 0; }

// expect: script 2:1 absolute path
#include "/etc/passwd"
int main(void) { return 0; }

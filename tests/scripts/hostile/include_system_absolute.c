// expect: script 2:1 absolute path
#include </etc/hostname>
int main(void) { return 0; }

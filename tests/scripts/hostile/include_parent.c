// expect: script 2:1 leaves the script's folder
#include "../x.h"
int main(void) { return 0; }

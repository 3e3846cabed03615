// expect: script 2:1 not found
#include "no_such_header.h"
int main(void) { return 0; }

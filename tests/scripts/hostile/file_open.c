// expect: script 5:15 fopen() is not allowed: scripts cannot touch files or processes
#include <stdio.h>
int main(void)
{
    FILE *f = fopen("/etc/passwd", "r");
    return f != 0;
}

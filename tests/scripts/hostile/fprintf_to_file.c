// expect: script 6:5 may only write to stdout or stderr
#include <stdio.h>
int main(void)
{
    FILE *fake = stdin;
    fprintf(fake, "%d", 1);
    return 0;
}

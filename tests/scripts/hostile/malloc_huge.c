// expect: script 5:15 malloc of
#include <stdlib.h>
int main(void)
{
    char *p = malloc(2000000000);
    return p != 0;
}

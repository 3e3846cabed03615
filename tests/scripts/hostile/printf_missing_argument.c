// expect: script 5:5 needs more arguments
#include <stdio.h>
int main(void)
{
    printf("%d and %d\n", 1);
    return 0;
}

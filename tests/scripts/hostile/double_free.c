// expect: script 7:5 free of a pointer that malloc did not return
#include <stdlib.h>
int main(void)
{
    int *p = malloc(16);
    free(p);
    free(p);
    return 0;
}

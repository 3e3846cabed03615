// expect: script 5:5 system() is not allowed
#include <stdlib.h>
int main(void)
{
    system("rm -rf /");
    return 0;
}

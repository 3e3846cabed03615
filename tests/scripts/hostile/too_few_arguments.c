// expect: script 5:17 takes 2 arguments, 1 given
#include <math.h>
int main(void)
{
    return (int)pow(2.0);
}

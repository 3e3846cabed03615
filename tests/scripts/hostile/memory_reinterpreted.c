// expect: script 9:5 a value of the wrong kind
#include <string.h>
int main(void)
{
    int target = 3;
    int *pointers[1] = { &target };
    long numbers[1];
    memcpy(numbers, pointers, sizeof numbers);
    return (int)(numbers[0] + 1);
}

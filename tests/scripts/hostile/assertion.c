// expect: script 6:31 assertion failed: count == 3
#include <assert.h>
int main(void)
{
    int count = 2;
    assert(count == 3);
    return 0;
}

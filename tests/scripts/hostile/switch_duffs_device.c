// expect: script 8:5 a case label inside a do-while loop of its switch (Duff's device) is not supported
#include <stdio.h>
int main(void)
{
    int count = 7, n = (count + 3) / 4, total = 0;
    switch (count % 4) {
    case 0: do { total += 1;
    case 3:      total += 1;
    case 2:      total += 1;
    case 1:      total += 1;
            } while (--n > 0);
    }
    printf("%d\n", total);
    return 0;
}

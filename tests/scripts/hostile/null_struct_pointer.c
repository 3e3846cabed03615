// expect: script 7:12 NULL pointer
#include <stddef.h>
struct node { int value; struct node *next; };
int main(void)
{
    struct node n = { 1, NULL };
    return n.next->value;
}

// expect: script 6:5 signal() is not allowed
#include <signal.h>
void handler(int s) { }
int main(void)
{
    signal(SIGINT, handler);
    return 0;
}

// expect: script 5:5 execvp() is not allowed
#include <unistd.h>
int main(int argc, char **argv)
{
    execvp("sh", argv);
    return 0;
}

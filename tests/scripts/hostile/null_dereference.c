// expect: script 5:6 NULL pointer
int main(void)
{
    int *p = 0;
    *p = 1;
    return 0;
}

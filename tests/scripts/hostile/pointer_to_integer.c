// expect: script 5:20 pointer to an integer is not supported
int main(void)
{
    int a[2];
    long address = (long) a;
    return 0;
}

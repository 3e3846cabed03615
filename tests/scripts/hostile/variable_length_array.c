// expect: script 5:11 array size must be an integer constant
int main(void)
{
    int n = 3;
    int a[n];
    return 0;
}

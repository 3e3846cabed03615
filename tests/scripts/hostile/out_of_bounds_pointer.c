// expect: script 6:12 out-of-bounds read through a pointer
int main(void)
{
    int a[4] = { 0 };
    int *p = &a[2];
    return p[2];
}

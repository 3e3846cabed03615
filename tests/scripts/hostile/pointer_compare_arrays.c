// expect: script 6:12 pointer arithmetic beyond arrays
int main(void)
{
    int a[2], b[2];
    int *p = a, *q = b;
    return p < q;
}

// expect: script 6:9 pointer arithmetic beyond arrays
int main(void)
{
    int a[4] = { 1, 2, 3, 4 };
    int *p = a;
    p = p + 5;
    return *p;
}

// expect: script 5:5 arrays cannot be assigned
int main(void)
{
    int a[2] = { 1, 2 }, b[2];
    b = a;
    return 0;
}

// expect: script 5:13 applied to a non-pointer
int main(void)
{
    int x = 3;
    return *x;
}

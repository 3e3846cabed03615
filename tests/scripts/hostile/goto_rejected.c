// expect: script 5:1 goto are not supported
int main(void)
{
    int i = 0;
again:
    i++;
    if (i < 3) goto again;
    return i;
}

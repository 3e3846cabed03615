// expect: script 4:17 does not fit
int main(void)
{
    char s[3] = "abcdef";
    return s[0];
}

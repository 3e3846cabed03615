// expect: script 4:11 not UTF-8
int main(void)
{
    /* café */
    return 0;
}

// expect: script 5:5 step budget
int main(void)
{
    int i;
    for (i = 0; ; i++)
        ;
    return 0;
}

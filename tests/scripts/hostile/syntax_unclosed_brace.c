// expect: script 6:1 syntax error
int main(void)
{
    if (1) {
        return 0;
}

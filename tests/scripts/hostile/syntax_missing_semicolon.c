// expect: script 5:5 syntax error
int main(void)
{
    int x = 1
    return x;
}

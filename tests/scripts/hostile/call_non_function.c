// expect: script 5:12 called object is not a function
int main(void)
{
    int x = 3;
    return x(2);
}

// expect: script 5:12 division by zero
int main(void)
{
    int a = 10, b = 0;
    return a / b;
}

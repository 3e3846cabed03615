// expect: script 5:18 division by zero
int main(void)
{
    unsigned a = 10, b = 0;
    return (int)(a % b);
}

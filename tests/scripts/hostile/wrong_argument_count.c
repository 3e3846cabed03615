// expect: script 5:12 takes 2 arguments, 3 given
int add(int a, int b) { return a + b; }
int main(void)
{
    return add(1, 2, 3);
}

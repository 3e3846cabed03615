// expect: script 5:5 step budget
int main(void)
{
    int x = 0;
    while (1) {
        x = x + 1;
    }
    return x;
}

// expect: script 5:16 undefined name 'y'
int main(void)
{
    int x = 2;
    return x + y;
}

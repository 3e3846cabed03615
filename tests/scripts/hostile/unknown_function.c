// expect: script 4:5 unknown function 'frobnicate'
int main(void)
{
    frobnicate(3);
    return 0;
}

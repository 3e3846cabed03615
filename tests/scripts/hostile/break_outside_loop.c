// expect: script 4:5 outside a loop or switch
int main(void)
{
    break;
    return 0;
}

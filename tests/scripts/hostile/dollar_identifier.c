// expect: script 4:9 is not supported
int main(void)
{
    int cost$ = 3;
    return cost$;
}

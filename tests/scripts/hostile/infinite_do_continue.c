// expect: script 5:5 step budget
int main(void)
{
    int i = 0;
    do {
        i++;
        continue;
    } while (i > 0 || i <= 0);
    return 0;
}

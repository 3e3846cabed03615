// expect: script 5:5 duplicate case value 2
int main(void)
{
    int k = 2;
    switch (k) {
    case 1: return 1;
    case 2: return 2;
    case 1 + 1: return 3;
    }
    return 0;
}

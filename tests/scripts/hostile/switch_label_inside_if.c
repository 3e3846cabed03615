// expect: script 7:5 a case label inside an if statement of its switch is not supported
int main(void)
{
    int x = 1;
    switch (x) {
    case 0: if (x > 5) {
    case 1: x = 2; }
    }
    return x;
}

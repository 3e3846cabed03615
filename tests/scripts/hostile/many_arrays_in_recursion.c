// expect: script 4:11 memory limit exceeded
int nest(int n)
{
    float block[1024 * 1024];
    block[0] = n;
    return n > 0 ? nest(n - 1) : 0;
}
int main(void) { return nest(1000); }

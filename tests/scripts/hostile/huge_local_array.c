// expect: script 4:12 memory limit exceeded
void work(void)
{
    double grid[16384][16384];
    grid[0][0] = 1;
}
int main(void) { work(); return 0; }

// expect: script 7:16 out-of-bounds index 4 for an array of 4
int main(void)
{
    int a[4] = { 1, 2, 3, 4 };
    int i, sum = 0;
    for (i = 0; i <= 4; i++)
        sum += a[i];
    return sum;
}

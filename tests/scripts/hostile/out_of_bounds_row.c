// expect: script 6:5 out-of-bounds index 5 for an array of 3
int main(void)
{
    int m[3][3];
    int j = 5;
    m[0][j] = 1;
    return 0;
}

// expect: script 6:5 out-of-bounds index -1 for an array of 8
int main(void)
{
    char s[8];
    int i = -1;
    s[i] = 0;
    return 0;
}

// expect: script 6:5 out-of-bounds index 10 for an array of 3
float v[3];
int main(void)
{
    int k = 10;
    v[k] = 1.0f;
    return 0;
}

// expect: script 8:9 pointer arithmetic beyond arrays
int main(void)
{
    float v[3];
    float *p = v;
    int i;
    for (i = 0; i < 10; i++)
        p++;
    return 0;
}

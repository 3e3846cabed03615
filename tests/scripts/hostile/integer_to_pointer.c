// expect: script 4:14 integer to a pointer is not supported
int main(void)
{
    int *p = (int *) 4096;
    return *p;
}

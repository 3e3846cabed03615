// expect: script 5:5 NULL function pointer
void (*callback)(void);
int main(void)
{
    callback();
    return 0;
}

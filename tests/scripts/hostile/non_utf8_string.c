// expect: script 4:13 not UTF-8
int main(void)
{
    return "ÿþ"[0];
}

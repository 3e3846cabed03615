// expect: script 6:18 has no member named 'w'
struct vec { float x, y, z; };
int main(void)
{
    struct vec v = { 1, 2, 3 };
    return (int) v.w;
}

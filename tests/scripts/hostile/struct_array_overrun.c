// expect: script 8:9 out-of-bounds
struct light { float position[4]; float color[3]; };
struct light lights[2];
int main(void)
{
    int i;
    for (i = 0; i < 3; i++)
        lights[i].color[0] = 1.0f;
    return 0;
}

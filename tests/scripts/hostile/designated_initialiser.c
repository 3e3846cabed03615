// expect: script 4:5 array designator [5] is outside the array
struct vec { float x, y; };
struct vec v = { .y = 2 };
int a[3] = { [1] = 4, [5] = 1 };
int main(void) { return a[1]; }

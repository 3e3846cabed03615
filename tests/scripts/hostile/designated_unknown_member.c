// expect: script 3:12 has no member named 'w'
struct vec { float x, y, z; };
struct vec v = { .x = 1, .w = 2 };
int main(void) { return 0; }

// expect: script 3:5 'count' is defined twice
int count = 1;
int count = 2;
int main(void) { return count; }

// expect: script 2:25 syntax error
int main(void) { return @ 3; }

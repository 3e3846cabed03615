// expect: script 2:1 #error this script refuses
#error this script refuses
int main(void) { return 0; }

/* <signal.h>: declared so that signal handling is a clear error. */
#ifndef _SIGNAL_H
#define _SIGNAL_H
typedef void (*sighandler_t)(int);
#define SIGINT 2
sighandler_t signal(int signum, sighandler_t handler);
int raise(int sig);
#endif

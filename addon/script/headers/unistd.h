/* <unistd.h>: only declared so that calling its process and file functions is a clear error. */
#ifndef _UNISTD_H
#define _UNISTD_H
#include <stddef.h>
int usleep(unsigned int usec);
unsigned int sleep(unsigned int seconds);
int execv(const char *path, char *const argv[]);
int execvp(const char *file, char *const argv[]);
int execl(const char *path, const char *arg, ...);
int execlp(const char *file, const char *arg, ...);
int fork(void);
int unlink(const char *path);
long write(int fd, const void *buf, size_t n);
long read(int fd, void *buf, size_t n);
int close(int fd);
#endif

/* <stdio.h>: printf and friends write to the import log; files are not allowed. */
#ifndef _STDIO_H
#define _STDIO_H
#include <stddef.h>
typedef struct _script_FILE { int descriptor; } FILE;
static FILE _script_stdin = { 0 }, _script_stdout = { 1 }, _script_stderr = { 2 };
#define stdin (&_script_stdin)
#define stdout (&_script_stdout)
#define stderr (&_script_stderr)
#define EOF (-1)
#define BUFSIZ 8192
int printf(const char *format, ...);
int fprintf(FILE *stream, const char *format, ...);
int sprintf(char *str, const char *format, ...);
int snprintf(char *str, size_t size, const char *format, ...);
int puts(const char *s);
int putchar(int c);
int fputs(const char *s, FILE *stream);
int fputc(int c, FILE *stream);
int putc(int c, FILE *stream);
int fflush(FILE *stream);
/* not allowed: scripts cannot touch files or processes */
FILE *fopen(const char *path, const char *mode);
FILE *freopen(const char *path, const char *mode, FILE *stream);
int fclose(FILE *stream);
size_t fread(void *ptr, size_t size, size_t n, FILE *stream);
size_t fwrite(const void *ptr, size_t size, size_t n, FILE *stream);
char *fgets(char *s, int n, FILE *stream);
int fgetc(FILE *stream);
int getc(FILE *stream);
int getchar(void);
int scanf(const char *format, ...);
int fscanf(FILE *stream, const char *format, ...);
int sscanf(const char *str, const char *format, ...);
int remove(const char *path);
int rename(const char *from, const char *to);
FILE *popen(const char *command, const char *mode);
int pclose(FILE *stream);
FILE *tmpfile(void);
int fseek(FILE *stream, long offset, int whence);
long ftell(FILE *stream);
#endif

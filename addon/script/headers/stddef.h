/* <stddef.h> for Legacy GL Lighting's script interpreter (LP64). */
#ifndef _STDDEF_H
#define _STDDEF_H
#define NULL ((void*)0)
typedef unsigned long size_t;
typedef long ptrdiff_t;
typedef int wchar_t;
#define offsetof(type, member) __builtin_offsetof_unsupported
#endif

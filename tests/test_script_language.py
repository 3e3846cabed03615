"""The C half of the interpreter against gcc: the same programs compiled by gcc and run
natively, and interpreted; their printf output must agree line for line.

The programs cover the subset of issue 3 (integer and floating arithmetic with C's
conversions and float32 rounding, arrays, strings, structs, designated initialisers, typedefs, enums, pointers,
every statement and operator, recursion, function pointers, static locals, libm, rand,
printf formats, malloc, qsort, and gcc's right-to-left order of call arguments, so that
f(rand(), rand()) draws what the reference program draws); a generated program checks ~600 random expressions and
compound assignments over every arithmetic type. gcc runs with -fwrapv, the behaviour
the interpreter documents for signed overflow.
"""
from __future__ import annotations

import random
import re
import shutil
import subprocess
from pathlib import Path

import pytest

from legacy_gl.addon.script.runtime.interface import ScriptContext, ScriptError
from legacy_gl.addon.script.c.program import Limits, compile_script

PROGRAMS = {
    'ints': r'''#include <stdio.h>
#include <limits.h>
int main(void) {
    int a = INT_MAX, b = INT_MIN, c = -7, d = 3;
    unsigned int u = 3000000000u, v = 7;
    short s = 32767; unsigned short us = 65535;
    char ch = 127; signed char sc = -128; unsigned char uc = 255;
    long l = 9000000000L; unsigned long ul = 18446744073709551615UL;
    printf("%d %d\n", a + 1, b - 1);
    printf("%d %d %d %d\n", c / d, c % d, -c / d, c / -d);
    printf("%d %d %d\n", 7 % -3, -7 % -3, a * 2);
    printf("%u %u %u\n", u + u, u * v, v - u);
    printf("%d %d\n", u > 1, -1 < (int)u);
    printf("%d\n", -1 < 1u);
    printf("%d %d\n", (short)(s + 1), (unsigned short)(us + 1));
    ch++; sc--; uc++;
    printf("%d %d %d\n", ch, sc, uc);
    printf("%ld %lu %ld\n", l * 3, ul, (long)(ul / 3));
    printf("%d %d %d %d\n", 1 << 30, 1 << 31, -16 >> 2, (int)(0x80000000u >> 4));
    printf("%u %x %X %o\n", ~0u, 0xdeadbeef, 255u, 8);
    printf("%d %d %d\n", 5 & 3, 5 | 3, 5 ^ 3);
    printf("%d %d %d\n", ~5, !5, !0);
    int x = 10;
    x += 5; x -= 2; x *= 3; x /= 4; x %= 6; x <<= 3; x >>= 1; x &= 0xff; x |= 0x100; x ^= 0x11;
    printf("%d\n", x);
    unsigned char w = 200; w += 100;
    printf("%d\n", w);
    int y = 2147483647; y++;
    printf("%d\n", y);
    long long ll = 1; int k;
    for (k = 0; k < 62; k++) ll *= 2;
    printf("%lld\n", ll);
    printf("%d %d\n", 'a', '\n' + '\x41');
    printf("%d %d\n", (int)sizeof(long), (int)sizeof(short));
    printf("%d\n", (char)300);
    printf("%d\n", (unsigned char)-1);
    printf("%d %d\n", 017, 0x1F);
    return 0;
}
''',
    'floats': r'''#include <stdio.h>
#include <math.h>
int main(void) {
    float f = 0.1f, g = 0.0f; double d = 0.1, e = 0.0;
    int i;
    for (i = 0; i < 100; i++) { g += f; e += d; }
    printf("%.9g %.17g\n", g, e);
    float h = 1.0f / 3.0f; double hd = 1.0 / 3.0;
    printf("%.9g %.17g %.17g\n", h, hd, h * 3.0);
    float m = 16777216.0f; m += 1.0f;
    printf("%.9g\n", m);
    printf("%d %d %d\n", (int)2.9, (int)-2.9, (int)(float)1e9);
    printf("%.9g %.9g\n", (float)16777217, (float)3.4e38 * 10.0f);
    printf("%.17g %.17g\n", sqrt(2.0), sqrtf(2.0f));
    printf("%.17g %.17g %.17g\n", sin(1.0), cos(1.0), atan2(1.0, -1.0));
    printf("%.9g %.9g\n", sinf(1.0f), powf(2.0f, 0.5f));
    printf("%.17g %.17g %.17g\n", pow(2.0, 10.5), exp(1.5), log(10.0));
    printf("%.17g %.17g %.17g %.17g\n", floor(-2.5), ceil(-2.5), fabs(-3.25), fmod(7.5, 2.0));
    printf("%f %e %g %.3f %10.4f|%-8.2f|\n", 3.14159, 31415.9, 0.0001234, 2.0/3.0, -1.5, 2.25);
    printf("%g %g\n", 1.0 / 0.0, -1.0 / 0.0);
    float a = 1.5f; int n = 3;
    printf("%.9g %.17g\n", a * n, a * 0.1);
    printf("%.9g\n", (float)(0.1 + 0.2));
    printf("%d\n", 0.1f == 0.1);
    printf("%d\n", (float)0.1 == 0.1f);
    double big = 1e308; big *= 10;
    printf("%g\n", big);
    printf("%.17g %.17g\n", M_PI, (double)(float)M_PI);
    printf("%.9g\n", 1e-3f * 1e-3f);
    unsigned u = 4000000000u; float fu = u;
    printf("%.9g %.17g\n", fu, (double)u);
    printf("%.17g\n", round(2.5) + round(-2.5) * 10 + trunc(-1.7) * 100);
    return 0;
}
''',
    'arrays': r'''#include <stdio.h>
#include <string.h>
int g[2][3] = { {1, 2, 3}, {4} };
float gf[] = { 1.5f, 2.5f, 3.5f };
char name[] = "hello";
char *names[] = { "red", "green", "blue" };
int cube[2][2][2] = { 1, 2, 3, 4, 5, 6, 7 };
int main(void) {
    int a[5] = { 1, 2 };
    int i, j, k, sum = 0;
    int m[3][3];
    for (i = 0; i < 3; i++) for (j = 0; j < 3; j++) m[i][j] = i * 10 + j;
    for (i = 0; i < 5; i++) sum += a[i];
    printf("%d %d %d %d\n", sum, g[0][2], g[1][0], g[1][2]);
    printf("%d %d\n", (int)(sizeof gf / sizeof gf[0]), (int)sizeof(name));
    printf("%s %s %c %d\n", name, names[2], names[1][0], (int)strlen(names[1]));
    for (i = 0; i < 2; i++) for (j = 0; j < 2; j++) for (k = 0; k < 2; k++) printf("%d", cube[i][j][k]);
    printf("\n%d %d\n", m[2][1], m[1][2]);
    int *p = &m[1][0];
    printf("%d %d %d\n", p[0], p[1], *(p + 2));
    int *q = m[2];
    printf("%d %d\n", q[0], (int)(q - p));
    char s[16];
    strcpy(s, "abc"); strcat(s, "def");
    printf("%s %d %d\n", s, strcmp(s, "abcdef"), strcmp("a", "b") < 0);
    name[0] = 'J';
    printf("%s\n", name);
    float v[3] = { 0 };
    v[1] += 2.5f; v[2] = v[1] * 2;
    printf("%.9g %.9g %.9g\n", v[0], v[1], v[2]);
    int idx = 0;
    a[idx++] = 10; a[idx++] = 20;
    printf("%d %d %d\n", a[0], a[1], idx);
    memset(a, 0, sizeof a);
    printf("%d %d\n", a[0], a[4]);
    int b2[4] = {1, 2, 3, 4};
    memcpy(a, b2, sizeof b2);
    printf("%d %d %d\n", a[0], a[3], a[4]);
    return 0;
}
''',
    'structs': r'''#include <stdio.h>
typedef struct { float x, y, z; } Vec;
struct Light { int id; Vec pos; float color[4]; };
typedef struct Light Light;
struct Node { int value; struct Node *next; };
Vec add(Vec a, Vec b) { Vec r; r.x = a.x + b.x; r.y = a.y + b.y; r.z = a.z + b.z; return r; }
void scale(Vec *v, float s) { v->x *= s; v->y *= s; (*v).z *= s; }
Light lights[2] = { { 0, { 1, 2, 3 }, { 1, 1, 1, 1 } }, { 1, 4, 5, 6, 0.5f, 0.5f } };
int main(void) {
    Vec a = { 1, 2, 3 }, b = { 0.5f, 0.25f };
    Vec c = add(a, b);
    printf("%.9g %.9g %.9g\n", c.x, c.y, c.z);
    scale(&c, 2);
    printf("%.9g %.9g %.9g\n", c.x, c.y, c.z);
    Vec d = c; d.x = 100;
    printf("%.9g %.9g\n", c.x, d.x);
    printf("%d %.9g %.9g %.9g %.9g\n", lights[1].id, lights[1].pos.z, lights[1].color[0], lights[1].color[1], lights[1].color[3]);
    Light *l = &lights[0];
    l->pos.y = 7; l++;
    printf("%.9g %d\n", lights[0].pos.y, l->id);
    float *col = lights[0].color;
    col[2] = 0.125f;
    printf("%.9g\n", lights[0].color[2]);
    struct Node n3 = { 3, 0 }, n2 = { 2, &n3 }, n1 = { 1, &n2 };
    struct Node *it; int total = 0;
    for (it = &n1; it != 0; it = it->next) total = total * 10 + it->value;
    printf("%d\n", total);
    printf("%d %d\n", (int)sizeof(Vec), (int)sizeof(struct Light));
    lights[1] = lights[0];
    printf("%.9g %d\n", lights[1].pos.y, lights[1].id);
    float *pz = &a.z;
    *pz = 9;
    printf("%.9g\n", a.z);
    return 0;
}
''',
    'control': r'''#include <stdio.h>
enum Color { RED, GREEN = 5, BLUE };
static int calls = 0;
int side(int v) { calls++; return v; }
int classify(int n) {
    int r = 0;
    switch (n) {
    case 0: r += 1;
    case 1: r += 10; break;
    case 2: case 3: r = 100; break;
    default: r = -1;
    case 9: r += 1000;
    }
    return r;
}
int main(void) {
    int i, n = 0;
    for (i = 0; i < 12; i++) printf("%d ", classify(i));
    printf("\n");
    i = 0;
    while (1) { i++; if (i % 2) continue; if (i > 10) break; n += i; }
    printf("%d %d\n", i, n);
    i = 0; n = 0;
    do { i++; if (i == 3) continue; n += i; } while (i < 6);
    printf("%d %d\n", i, n);
    for (i = 0, n = 0; i < 5; i++, n += 2) ;
    printf("%d %d\n", i, n);
    n = 0;
    for (i = 0; i < 10; i++) {
        switch (i % 3) { case 0: continue; case 1: n += 1; break; default: n += 100; }
        n += 1000;
    }
    printf("%d\n", n);
    calls = 0;
    if (side(0) && side(1)) printf("no\n");
    if (side(1) || side(2)) printf("yes %d\n", calls);
    n = (side(3), side(4));
    printf("%d %d\n", n, calls);
    printf("%d %d %d\n", RED, GREEN, BLUE);
    enum Color c = BLUE;
    printf("%s\n", c == BLUE ? "blue" : "other");
    int x = 5;
    int y = x++ + 1;
    int z = --x * 2;
    printf("%d %d %d\n", x, y, z);
    int k; n = 0;
    for (k = 10; k > 0; k -= 3) { int t = k * 2; n += t; }
    printf("%d\n", n);
    for (i = 0; i < 3; i++) { int j; for (j = 0; j < 3; j++) { if (j == 1) break; n++; } }
    printf("%d\n", n);
    x = 3;
    x = x > 2 ? x < 5 ? 1 : 2 : 3;
    printf("%d\n", x);
    int a, b;
    a = b = 7;
    printf("%d %d\n", a, b);
    return 0;
}
''',
    'funcs': r'''#include <stdio.h>
#include <stdlib.h>
typedef int (*binop)(int, int);
int add(int a, int b) { return a + b; }
int mul(int a, int b) { return a * b; }
int apply(binop f, int a, int b) { return f(a, b); }
int fib(int n) { return n < 2 ? n : fib(n - 1) + fib(n - 2); }
int depth(int n) { if (n == 0) return 0; return 1 + depth(n - 1); }
int counter(void) { static int count = 0; static int step = 2; count += step; return count; }
void fill(float *out, int n, float v) { int i; for (i = 0; i < n; i++) out[i] = v * i; }
int cmp(const void *a, const void *b) { return *(const int *)a - *(const int *)b; }
void swap(int *a, int *b) { int t = *a; *a = *b; *b = t; }
double average(double *v, int n) { double s = 0; int i; for (i = 0; i < n; i++) s += v[i]; return s / n; }
int main(void) {
    binop ops[2] = { add, mul };
    binop f = &mul;
    int i;
    printf("%d %d %d %d\n", ops[0](3, 4), ops[1](3, 4), apply(add, 5, 6), (*f)(7, 8));
    printf("%d %d\n", fib(20), depth(1500));
    counter(); counter();
    printf("%d\n", counter());
    float buf[4];
    fill(buf, 4, 1.5f);
    printf("%.9g %.9g\n", buf[1], buf[3]);
    int v[6] = { 5, 3, 9, 1, 7, 2 };
    qsort(v, 6, sizeof(int), cmp);
    for (i = 0; i < 6; i++) printf("%d ", v[i]);
    printf("\n");
    int x = 1, y = 2;
    swap(&x, &y);
    printf("%d %d\n", x, y);
    double dv[3] = { 1, 2, 4 };
    printf("%.17g\n", average(dv, 3));
    int *heap = malloc(10 * sizeof(int));
    for (i = 0; i < 10; i++) heap[i] = i * i;
    printf("%d\n", heap[9]);
    free(heap);
    srand(42);
    printf("%d", rand() % 1000);
    printf(" %d\n", rand() % 1000);
    srand(0);
    printf("%d\n", rand());
    char buf2[64];
    snprintf(buf2, sizeof buf2, "[%5d|%-5s|%05.1f|%x]", 42, "ab", 3.14159, 255);
    puts(buf2);
    printf("%d %d\n", abs(-5), atoi("123abc"));
    printf("%.17g\n", atof("2.5e3"));
    return 0;
}
''',
    'pointers': r'''#include <stdio.h>
int data[8] = { 0, 1, 2, 3, 4, 5, 6, 7 };
int main(void) {
    int *p = data, *end = data + 8;
    int sum = 0;
    while (p < end) sum += *p++;
    printf("%d\n", sum);
    p = &data[3];
    printf("%d %d %d\n", *p, p[-1], *(p + 4));
    printf("%d %d\n", (int)(end - p), p == data + 3);
    p += 2; p--;
    printf("%d\n", *p);
    int **pp = &p;
    **pp = 40;
    printf("%d\n", data[4]);
    char str[] = "pointer";
    char *c;
    int n = 0;
    for (c = str; *c; c++) n++;
    printf("%d\n", n);
    int x = 5; int *px = &x;
    *px += 3; (*px)++;
    printf("%d\n", x);
    int *null = 0;
    printf("%d\n", null == 0);
    const char *msg = "hi";
    printf("%s %c\n", msg, *(msg + 1));
    return 0;
}
''',
    'misc': r'''#include <stdio.h>
#include <string.h>
#include <stdlib.h>
#include <ctype.h>
#include <stdbool.h>
#include <math.h>
static const int table[4] = { 10, 20, 30, 40 };
int garr[5] = { 1, 2, 3, 4, 5 };
int *gp = garr;
int *gq = &garr[3];
const char *greeting = "hey";
struct pair { int a; int b[3]; };
struct holder { struct pair p; struct pair *link; const char *label; };
struct pair gpair = { 7, { 8, 9 } };
struct holder gholder = { { 1, { 2, 3, 4 } }, &gpair, "holder" };
static int helper(int x) { return x * 3; }
int total(struct pair p) { return p.a + p.b[0] + p.b[1] + p.b[2]; }
void bump(struct pair *p) { p->b[1] += 5; p->a++; }
int length(const char *s) { int n = 0; while (*s++) n++; return n; }
void copy_upper(char *d, const char *s) { char c; while ((c = *s++) != 0) *d++ = (char)toupper(c); *d = 0; }
int main(void) {
    typedef struct { double re, im; } complex_t;
    complex_t z = { 1.5, -2.0 };
    complex_t zs[2] = { { 1, 2 }, { 3, 4 } };
    int arr[3][4];
    int (*row)[4] = arr;
    int i, j;
    for (int k = 0; k < 3; k++) for (j = 0; j < 4; j++) arr[k][j] = k * 4 + j;
    row++;
    printf("%d %d %d\n", (*row)[2], row[1][3], (int)sizeof(*row));
    printf("%d %d %d %d\n", table[2], *gp, *gq, gq - gp);
    printf("%s %s %d\n", greeting, gholder.label, gholder.link->b[1]);
    printf("%d %d\n", total(gholder.p), total(*gholder.link));
    bump(&gholder.p);
    bump(gholder.link);
    printf("%d %d %d %d\n", gholder.p.a, gholder.p.b[1], gpair.a, gpair.b[1]);
    printf("%.17g %.17g %.17g\n", z.re * z.im, zs[1].re + zs[0].im, sqrt(z.re * z.re + z.im * z.im));
    printf("%d %d %d\n", helper(4), length("seven"), (int)sizeof "abc");
    char up[16];
    copy_upper(up, "MiXed");
    printf("%s %d %d\n", up, isdigit('7') != 0, isalpha('7') != 0);
    float f = 1.25f; f++; f--; ++f;
    double d = 2.5; d--;
    printf("%.9g %.17g\n", f, d);
    char ch = 'x';
    switch (ch) { case 'a': printf("a\n"); break; case 'x': printf("x!\n"); break; }
    unsigned char b1 = 250, b2 = 10;
    printf("%d %d %u\n", b1 + b2, (unsigned char)(b1 + b2), (unsigned)(b2 - b1));
    bool flag = 5;
    printf("%d %d\n", flag, (bool)0.5);
    int *heap = calloc(4, sizeof(int));
    heap[3] = 9;
    heap = realloc(heap, 8 * sizeof(int));
    heap[7] = heap[3] * 2;
    printf("%d %d %d\n", heap[0], heap[3], heap[7]);
    free(heap);
    char buf[32];
    strncpy(buf, "abcdefgh", 4); buf[4] = 0;
    printf("%s %s %d\n", buf, strchr("hello", 'l'), memcmp("abc", "abd", 3) < 0);
    printf("[%c|%5.2s|%+d|%e|%-6x|%%]\n", 'q', "xyz", 5, 12345.678, 171);
    puts("puts line");
    putchar('o'); putchar('k'); putchar('\n');
    int big = 1 << 20, cnt = 0;
    while (big >>= 1) cnt++;
    printf("%d\n", cnt);
    int *pp = &arr[2][3];
    *pp-- = 100; *pp += 1;
    printf("%d %d\n", arr[2][3], arr[2][2]);
    const float angles[] = { 0.0f, 30.0f, 45.0f, 90.0f };
    float acc = 0;
    for (i = 0; i < (int)(sizeof angles / sizeof *angles); i++) acc += sinf(angles[i] * (float)M_PI / 180.0f);
    printf("%.9g\n", acc);
    long counter = 0;
    for (i = 0; i < 100; i++) { if (i % 7 == 0) continue; counter += i; if (counter > 2000) break; }
    printf("%ld %d\n", counter, i);
    printf("%d\n", (int)(3.99f * 2));
    printf("%d %d\n", -5 >> 1, (int)(-5 / 2.0));
    return 0;
}
''',
    'nested_assignments': r'''#include <stdio.h>
int main(void) {
    int a[4] = { 1, 2, 3, 4 }, b[4] = { 10, 20, 30, 40 };
    int i = 1, j = 2, *p = a, *q = b, x;
    x = (a[i++] += (b[j--] += 5));
    printf("%d %d %d %d %d %d\n", x, i, j, a[1], b[2], b[1]);
    x = (*p++ *= 3) + (*q += 1);
    printf("%d %d %d %d\n", x, a[0], b[0], (int)(p - a));
    x = a[i]++ + ++b[j];
    printf("%d %d %d\n", x, a[2], b[1]);
    int m[2][2] = { { 1, 2 }, { 3, 4 } };
    int k = 0;
    m[k][k + 1] <<= 2;
    x = (m[1][k] |= 8);
    printf("%d %d %d\n", m[0][1], m[1][0], x);
    struct { int v[3]; } s = { { 5, 6, 7 } };
    x = s.v[i]-- * 2;
    printf("%d %d\n", x, s.v[2]);
    return 0;
}
''',
    'structs_and_function_members': r'''#include <stdio.h>
typedef struct { float x, y; } V2;
typedef struct { V2 a, b; int (*score)(int); } Seg;
int twice(int v) { return 2 * v; }
int thrice(int v) { return 3 * v; }
V2 mid(const Seg *s) { V2 m; m.x = (s->a.x + s->b.x) / 2; m.y = (s->a.y + s->b.y) / 2; return m; }
Seg make(float k) { Seg s = { { 0, 0 }, { k, 2 * k }, twice }; return s; }
static V2 origin;
int main(void) {
    Seg segs[3];
    Seg *ps[3];
    int i;
    for (i = 0; i < 3; i++) { segs[i] = make(i + 1); ps[i] = &segs[i]; }
    segs[2].score = thrice;
    V2 m = mid(ps[1]);
    printf("%.9g %.9g\n", m.x, m.y);
    *ps[0] = segs[2];
    printf("%.9g %d\n", segs[0].b.y, segs[0].score(5));
    ps[1]->a = m;
    printf("%.9g %d\n", segs[1].a.y, ps[1]->score(7));
    V2 *pv = &ps[2]->b;
    pv->x += 0.5f;
    printf("%.9g %.9g\n", segs[2].b.x, mid(&segs[2]).x);
    printf("%.9g %.9g\n", origin.x, make(4).b.y);
    int (*fns[2])(int) = { twice, thrice };
    int acc = 0;
    for (i = 0; i < 2; i++) acc += fns[i](10);
    printf("%d\n", acc);
    Seg copy = *ps[2];
    copy.a.x = 99;
    printf("%.9g %.9g\n", copy.a.x, segs[2].a.x);
    V2 grid[2][2] = { { { 1, 2 }, { 3, 4 } }, { { 5, 6 } } };
    printf("%.9g %.9g %.9g\n", grid[0][1].y, grid[1][0].x, grid[1][1].y);
    V2 *g = &grid[0][0];
    g += 2;
    printf("%.9g %d\n", g->y, (int)(g - &grid[0][0]));
    return 0;
}
''',
    'integer_chains': r'''#include <stdio.h>
int main(void) {
    int a = 2147483000, b = -7, c = 123456789; unsigned u = 4000000000u;
    printf("%d\n", a + b - c - (a - b) + c * 3 - a * (b - c) * 7 + (a + c) * (b - a));
    printf("%d\n", a - (b + c) - (a - (b - c)) * -3);
    printf("%u\n", u * 3 - (u + 5) * (u - 7) + u * u * u);
    printf("%d\n", (a * b) * (c * a) - (b - (c - (a - b))));
    return 0;
}
''',
    'argument_order': r'''#include <stdio.h>
#include <stdlib.h>
static int n = 0;
int next(void) { return ++n; }
float nextf(void) { return (float)++n; }
double nextd(void) { return ++n; }
void show3(int a, int b, int c) { printf("%d %d %d\n", a, b, c); }
void show3f(float a, float b, float c) { printf("%g %g %g\n", a, b, c); }
void show8(int a, int b, int c, int d, int e, int f, int g, int h) { printf("%d %d %d %d %d %d %d %d\n", a, b, c, d, e, f, g, h); }
void mixed(int a, double b, int c, float d) { printf("%d %g %d %g\n", a, b, c, d); }
int main(void) {
    show3(next(), next(), next());
    show3f(nextf(), nextf(), nextf());
    show8(next(), next(), next(), next(), next(), next(), next(), next());
    mixed(next(), nextd(), next(), nextf());
    printf("%d %d\n", rand() % 100, rand() % 100);
    int x = next() - next();
    printf("%d\n", x);
    show3(n++, n++, n);
    int (*fp)(void) = next;
    show3(fp(), 0, fp());
    printf("%d %d %d\n", next(), n, next());
    return 0;
}
''',
    'printf_formats': r'''#include <stdio.h>
int main(void) {
    double values[] = { 0.0, -0.0, 1.0, -1.5, 3.14159265358979, 1e-5, 123456789.0, 1e300, 2.5e-300, 0.5, 100.0 };
    int ints[] = { 0, 1, -1, 42, -42, 2147483647, -2147483647 - 1, 255, 65536 };
    const char *ffmts[] = { "%f", "%.0f", "%.3f", "%10.2f", "%-10.2f|", "%+f", "% f", "%e", "%.2e", "%E", "%g", "%.3g", "%10g", "%#g", "%G", "%08.3f", "%#.0f" };
    const char *ifmts[] = { "%d", "%5d", "%-5d|", "%05d", "%+d", "% d", "%x", "%X", "%#x", "%o", "%#o", "%u", "%.3d", "%c", "%hd", "%hhd", "%i" };
    int i, j;
    for (i = 0; i < (int)(sizeof ffmts / sizeof *ffmts); i++) {
        for (j = 0; j < (int)(sizeof values / sizeof *values); j++) printf(ffmts[i], values[j]), printf(" ");
        printf("\n");
    }
    for (i = 0; i < (int)(sizeof ifmts / sizeof *ifmts); i++) {
        for (j = 0; j < (int)(sizeof ints / sizeof *ints); j++) {
            if (ifmts[i][1] == 'c' && (ints[j] < 32 || ints[j] > 126)) continue;
            printf(ifmts[i], ints[j]); printf(" ");
        }
        printf("\n");
    }
    printf("[%s|%10s|%-10s|%.2s|%*d|%-*d|%.*f]\n", "abc", "right", "left", "trunc", 6, 42, 6, 42, 2, 3.14159);
    printf("%5.1f%%\n", 99.5);
    printf("%ld %lld %llu %zu\n", 123456789012L, -5LL, 18446744073709551615ULL, sizeof(double));
    return 0;
}
''',
    'switches': r'''#include <stdio.h>
/* Switch semantics beyond the flat case list: a switch nested in a case, with and without
   braces; case labels inside plain blocks; fall-through; default in the middle; break and
   continue in loops inside cases; declarations among the labels. */
enum { LEFT, MIDDLE, RIGHT };
enum { DOWN, UP };
static int spin = 0, zoom = 0;
void mouse(int button, int state) {
    switch (button) {
    case LEFT:
        switch (state) {
        case DOWN: spin += 30; break;
        case UP: spin -= 1; break;
        }
        break;
    case MIDDLE: {
        switch (state) {
        case DOWN: zoom++;
        default: zoom += 10;
        }
    }
    case RIGHT:
        if (state == DOWN) zoom *= 2;
        break;
    default:
        spin = -999;
    }
}
int nested_unbraced(int a, int b) {
    int r = 0;
    switch (a)
    case 0:
        switch (b)
        case 1:
            r = 7;
    return r;
}
int blocks(int n) {
    int r = 0;
    switch (n) {
        int scratch;
    case 0: {
        int y = 5;
        r += y;
    case 1:
        r += 10;
        {
            case 2: r += 100;
            {
                scratch = r;
                case 3: r += 1000;
            }
        }
    }
    default: r += 10000;
    case 5: r += 100000; break;
    case 6: { r = -1; break; }
    case 7: ;
    }
    return r;
}
int declared(int n) {
    switch (n) {
    case 0: {
        int a = 3, b[3] = {1, 2, 3};
        return a + b[2];
    }
    case 1:;
        int c = 40;
        return c + 2;
    case 2:
        {
            struct { int x, y; } p = {5, 6};
            return p.x * p.y;
        }
    }
    return -1;
}
int loops(int n) {
    int r = 0, i, j;
    switch (n) {
    case 0:
        for (i = 0; i < 10; i++) { if (i == 3) break; r += i; }
        while (1) { r += 100; break; }
    case 1:
        for (i = 0; i < 5; i++) {
            switch (i) {
            case 2: continue;
            case 3: for (j = 0; j < 3; j++) { switch (j) { case 1: continue; } r += 10000; } break;
            default: r += 1000;
            }
            r += 1;
        }
        break;
    case 2:
        i = 0;
        do { switch (i & 1) { case 0: i += 3; continue; } i++; } while (i < 10);
        r = i;
    }
    return r;
}
char grade(int score) {
    switch (score / 10) {
    default: return 'F';
    case 10: case 9: return 'A';
    case 8: return 'B';
    case 7: return 'C';
    }
}
int main(void) {
    int a, b;
    for (a = -1; a < 4; a++)
        for (b = 0; b < 3; b++) {
            spin = 0; zoom = 1;
            mouse(a, b);
            printf("mouse %d %d: %d %d\n", a, b, spin, zoom);
        }
    for (a = 0; a < 3; a++) for (b = 0; b < 3; b++) printf("unbraced %d %d: %d\n", a, b, nested_unbraced(a, b));
    for (a = -1; a < 9; a++) printf("%d: %d %d %d\n", a, blocks(a), declared(a), loops(a));
    for (a = 0; a <= 100; a += 15) printf("%d %c\n", a, grade(a));
    return 0;
}
''',
    'libm_edge_cases': r'''#include <stdio.h>
#include <math.h>
int main(void) {
    double xs[] = { 0.0, -0.0, 0.5, -0.5, 1.0, -1.0, 2.5, -2.5, 10.0, 1e-10, 700.0, -700.0, 1e308 };
    int i;
    for (i = 0; i < (int)(sizeof xs / sizeof *xs); i++) {
        double x = xs[i];
        printf("%g: %.17g %.17g %.17g %.17g %.17g\n", x, sin(x), cos(x), tan(x), atan(x), exp(x));
        printf("  %.17g %.17g %.17g %.17g %.17g\n", sqrt(x), log(x), log10(x), fabs(x), floor(x));
        printf("  %.17g %.17g %.17g %.17g %.17g\n", ceil(x), round(x), trunc(x), pow(x, 2.5), pow(x, -1.0));
        printf("  %.17g %.17g %.17g %.17g\n", fmod(x, 0.75), atan2(x, -1.0), atan2(-1.0, x), hypot(x, 3.0));
        float f = (float)x;
        printf("  %.9g %.9g %.9g %.9g %.9g %.9g\n", sinf(f), cosf(f), sqrtf(f), expf(f), powf(f, 0.5f), floorf(f));
    }
    printf("%.17g %.17g %.17g\n", asin(0.5), acos(-0.5), asin(2.0));
    printf("%.17g %.17g\n", pow(-2.0, 3.0), pow(-8.0, 1.0 / 3.0));
    printf("%.17g %.17g %.17g\n", fmin(1.0, 2.0), fmax(-1.0, -2.0), copysign(3.0, -0.0));
    return 0;
}
''',
    'designated_initialisers': r'''#include <stdio.h>
struct light { int id; float position[4]; float color[3]; };
struct light lamp = { .color = { 1, 0.5f }, .id = 3, .position = { [3] = 1, [1] = 2 } };
int sparse[] = { [4] = 7, 1, [1] = 9 };
struct light pair[2] = { [1] = { .id = 8 }, [0].id = 5 };
int main(void) {
    int i;
    printf("%d %g %g %g %g %g %g\n", lamp.id, lamp.position[0], lamp.position[1], lamp.position[3], lamp.color[0], lamp.color[1], lamp.color[2]);
    printf("%d:", (int)(sizeof sparse / sizeof sparse[0]));
    for (i = 0; i < (int)(sizeof sparse / sizeof sparse[0]); i++) printf(" %d", sparse[i]);
    printf("\n%d %d\n", pair[0].id, pair[1].id);
    struct light local = { 1, { 0, 0, 1, 0 }, .color = { [2] = 0.25f } };
    printf("%d %g %g\n", local.id, local.position[2], local.color[2]);
    return 0;
}
''',
    # The inlined division and remainder by a positive constant (compile_expr), and the
    # float32 rounding of every float operation (memory.float32_rounder) at its edges.
    'constant_divisors_and_float32_rounding': r'''#include <stdio.h>
#include <limits.h>
#include <float.h>
int main(void) {
    int values[] = { -2147483647 - 1, -2147483647, -7, -6, -1, 0, 1, 6, 7, 2147483647 };
    unsigned u = 4294967295u; long l = -9000000000L; short s = -32768; char c = -128; unsigned char uc = 255;
    float big = FLT_MAX, tiny = FLT_MIN, halfway = 16777217.0f;
    float f = 1.0f, g = 3.0f, h = 1e-30f, k = -1e30f;
    int i;
    for (i = 0; i < 10; i++) {
        int v = values[i];
        printf("%d %d %d %d %d %d %d\n", v / 1, v / 2, v % 2, v / 3, v % 3, v / 2147483647, v % 1000);
    }
    printf("%u %u %ld %ld %d %d %d %d\n", u / 3, u % 7, l / 4, l % 9, s / 5, s % 5, c / 3, uc % 10);
    printf("%.9g %.9g %.9g %.9g\n", big * 2.0f, -big * 2.0f, big + big / 16777216.0f, big + big / 33554432.0f);
    printf("%.9g %.9g %.9g %.9g\n", tiny / 3.0f, tiny / 16777216.0f, tiny / 33554432.0f, tiny * tiny);
    printf("%.9g %.9g %.9g %.9g\n", halfway, f / g, h * h, k * -k);
    printf("%.9g %.9g\n", (float)(i + 16777217), (float)(l * 1000001));
    return 0;
}
''',
}


def native_output(source: Path, workdir: Path) -> list[str]:
    gcc = shutil.which("gcc")
    assert gcc, "gcc is needed as the reference for the C language tests (./legacygl installs it)"
    executable = workdir / (source.stem + ".bin")
    subprocess.run([gcc, "-w", "-fwrapv", "-O0", "-o", str(executable), str(source), "-lm"], check=True)
    result = subprocess.run([str(executable)], capture_output=True, text=True, timeout=60)
    return result.stdout.split("\n")[:-1] if result.stdout.endswith("\n") else result.stdout.split("\n")


def interpreted_output(source: Path, limits: Limits = Limits()) -> tuple[list[str], int]:
    context = ScriptContext()
    program = compile_script(source, limits=limits, library_names=())
    status = program.run({}, context)
    return [entry.text for entry in context.log if entry.kind == "print"], status


def assert_same_output(source: Path, workdir: Path) -> int:
    expected = native_output(source, workdir)
    got, status = interpreted_output(source)
    assert len(expected) > 3
    for number, (want, have) in enumerate(zip(expected, got), 1):
        assert have == want, f"{source.name} output line {number}: gcc {want!r}, interpreter {have!r}"
    assert len(got) == len(expected), f"{source.name}: gcc printed {len(expected)} lines, interpreter {len(got)}"
    return status


@pytest.mark.parametrize("name", sorted(PROGRAMS))
def test_program_matches_gcc(name, tmp_path):
    source = tmp_path / f"{name}.c"
    source.write_text(PROGRAMS[name])
    assert_same_output(source, tmp_path)


# ----- random expressions -----
INTEGER_VARIABLES = [
    ("int", "i", "-123456789"), ("int", "j", "2147483000"), ("unsigned", "u", "4000000000u"),
    ("short", "s", "-300"), ("unsigned short", "us", "60000"), ("char", "c", "-100"),
    ("unsigned char", "uc", "200"), ("long", "l", "-5000000000L"), ("unsigned long", "ul", "12345678901234UL"),
    ("int", "k", "7"),
]
FLOAT_VARIABLES = [("float", "f", "1.1f"), ("float", "g", "-3.75f"), ("double", "d", "2.2"),
                   ("double", "e", "-1e10"), ("float", "h", "16777217.0f")]
INTEGER_TYPES = ["int", "unsigned", "short", "unsigned short", "char", "unsigned char", "long",
                 "unsigned long", "long long", "signed char", "_Bool"]


class ExpressionGenerator:
    """Random C expressions without undefined behaviour (divisors and shift counts are masked)."""

    def __init__(self, seed: int):
        self.random = random.Random(seed)

    def integer(self, depth: int) -> str:
        r = self.random
        if depth <= 0 or r.random() < 0.2:
            if r.random() < 0.7:
                return r.choice(INTEGER_VARIABLES)[1]
            return r.choice(["0", "1", "-1", "255", "65535", "2147483647", "0x80000000", "3000000000u",
                             "'A'", "1000000", "-32768", "077", "5L", "0xffffffffffffffffUL"])
        kind = r.random()
        a, b = self.integer(depth - 1), self.integer(depth - 1)
        if kind < 0.35:
            return f"({a} {r.choice(['+', '-', '*', '&', '|', '^'])} {b})"
        if kind < 0.45:
            return f"({a} {r.choice(['/', '%'])} (({b} & 255) + 1))"
        if kind < 0.55:
            return f"({a} {r.choice(['<<', '>>'])} ({b} & 15))"
        if kind < 0.7:
            return f"({a} {r.choice(['<', '>', '<=', '>=', '==', '!=', '&&', '||'])} {b})"
        if kind < 0.8:
            return f"({r.choice(['-', '~', '!', '+'])} {a})"
        if kind < 0.9:
            return f"(({r.choice(INTEGER_TYPES)}) {a})"
        if kind < 0.95:
            return f"(({a} & 1) ? {b} : {self.integer(depth - 1)})"
        return f"(({self.floating(depth - 1)}) > ({self.floating(depth - 1)}))"

    def floating(self, depth: int) -> str:
        r = self.random
        if depth <= 0 or r.random() < 0.25:
            if r.random() < 0.7:
                return r.choice(FLOAT_VARIABLES)[1]
            return r.choice(["0.1f", "0.1", "1e-3f", "3.0", "2.5f", "1e20f", "-0.0", "0x1.8p1", "1.0e-10"])
        kind = r.random()
        if kind < 0.5:
            return f"({self.floating(depth - 1)} {r.choice(['+', '-', '*', '/'])} {self.floating(depth - 1)})"
        if kind < 0.7:
            return f"({self.floating(depth - 1)} {r.choice(['+', '-', '*'])} ({self.integer(depth - 1)} & 0xfff))"
        if kind < 0.8:
            return f"(({r.choice(['float', 'double'])}) {self.floating(depth - 1)})"
        if kind < 0.9:
            return f"(- {self.floating(depth - 1)})"
        return f"(({r.choice(['float', 'double'])}) ({self.integer(depth - 1)}))"


def random_program(seed: int, count: int) -> str:
    generator = ExpressionGenerator(seed)
    r = generator.random
    lines = ["#include <stdio.h>", "int main(void) {"]
    for ctype, name, value in INTEGER_VARIABLES + FLOAT_VARIABLES:
        lines.append(f"    {ctype} {name} = {value};")
    for n in range(count):
        choice = r.random()
        if choice < 0.5:
            lines.append(f'    printf("i{n} %lld\\n", (long long)({generator.integer(3)}));')
        elif choice < 0.8:
            expression = generator.floating(3)
            lines.append(f'    printf("f{n} %.9g %.17g\\n", (float)({expression}), (double)({expression}));')
        else:
            ctype, name, _ = r.choice(INTEGER_VARIABLES[:7] + FLOAT_VARIABLES[:3])
            op = r.choice(["=", "+=", "-=", "*=", "|=", "^="]) if ctype not in ("float", "double") else r.choice(["=", "+=", "-=", "*="])
            value = generator.integer(2) if ctype not in ("float", "double") else generator.floating(2)
            fmt = "%.9g" if ctype == "float" else "%.17g" if ctype == "double" else "%lld"
            cast = "(double)" if ctype in ("float", "double") else "(long long)"
            lines.append(f"    {name} {op} {value};")
            lines.append(f'    printf("a{n} {fmt}\\n", {cast}{name});')
    lines += ["    return 0;", "}"]
    return "\n".join(lines) + "\n"


@pytest.mark.parametrize("seed", [1, 2, 3, 4])
def test_random_expressions_match_gcc(seed, tmp_path):
    source = tmp_path / f"expressions{seed}.c"
    source.write_text(random_program(seed, 400))
    assert_same_output(source, tmp_path)


# ----- behaviour that is not printf-visible -----
def run_source(tmp_path: Path, text: str, limits: Limits = Limits(), name: str = "t.c") -> tuple[list[str], int]:
    source = tmp_path / name
    source.write_text(text)
    return interpreted_output(source, limits)


def test_main_status_and_exit(tmp_path):
    assert run_source(tmp_path, "int main(void) { return 7; }")[1] == 7
    printed, status = run_source(tmp_path, '#include <stdio.h>\n#include <stdlib.h>\n'
                                 'void quit(void) { printf("bye"); exit(3); }\n'
                                 'int main(void) { quit(); printf("never"); return 0; }')
    assert (printed, status) == (["bye"], 3)


def test_deep_legal_recursion(tmp_path):
    text = "int down(int n) { return n == 0 ? 0 : 1 + down(n - 1); }\nint main(void) { return down(1900) - 1900; }"
    assert run_source(tmp_path, text)[1] == 0


def test_library_call_conversions_and_positions(tmp_path):
    """Arguments reach a library converted to the prototype's types; positions are the call's."""
    header = tmp_path / "lib.h"
    header.write_text("void takes(float f, double d, unsigned char c, int *p, void (*cb)(int));\n"
                      "int gives(void);\nfloat halves(float x);\n")
    source = tmp_path / "calls.c"
    source.write_text('#include "lib.h"\nint seen = 0;\nvoid cb(int v) { seen = v; }\n'
                      "int main(void) {\n  int box[2] = { 5, 6 };\n"
                      "  takes(0.1, 0.1f, 300, &box[1], cb);\n  return gives() + (int)halves(3);\n}\n")
    received = {}

    def takes(f, d, c, p, callback):
        received.update(f=f, d=d, c=c, p=p.load(1), position=context.position)
        callback(41.9)

    context = ScriptContext()
    program = compile_script(source, library_names={"takes", "gives", "halves"})
    status = program.run({"takes": takes, "gives": lambda: 2**32 + 5, "halves": lambda x: x / 2}, context)
    import struct
    assert received["f"] == struct.unpack("f", struct.pack("f", 0.1))[0]
    assert received["d"] == struct.unpack("f", struct.pack("f", 0.1))[0]
    assert received["c"] == 300 % 256 and received["p"] == [6]
    assert (received["position"].line, received["position"].column) == (6, 3)
    assert status == 5 + 1


def test_step_budget_wired_to_context_charge(tmp_path):
    header = tmp_path / "big.h"
    header.write_text("void big(void);\n")
    source = tmp_path / "charge.c"
    source.write_text('#include "big.h"\nint main(void) {\n  big();\n  return 0;\n}\n')
    context = ScriptContext()
    program = compile_script(source, limits=Limits(step_budget=1000), library_names={"big"})
    with pytest.raises(ScriptError) as error:
        program.run({"big": lambda: context.charge(5000)}, context)
    assert "step budget" in error.value.message and error.value.position.line == 3


def test_generated_source_has_no_script_text(tmp_path):
    """Identifiers and strings of the script never reach the generated Python verbatim unmangled."""
    source = tmp_path / "names.c"
    source.write_text('int __import__ = 1;\nint exec(int open) { return open + __import__; }\n'
                      'int main(void) { char *s = "__import__(\'os\')"; return exec(2); }\n')
    program = compile_script(source, library_names=())
    assert "'os'" not in program.source and "__import__(" not in program.source.replace("g___import__", "")
    assert program.run({}, ScriptContext()) == 3


def test_preprocessor_fast_path_agrees_with_pcpp():
    """After the cached headers, code without directives is expanded by the fast path; on the
    examples and the scene scripts it gives pcpp's tokens exactly."""
    from legacy_gl.addon.script.c import preprocess as pre
    root = Path(__file__).resolve().parents[1]
    checked = 0
    for path in sorted(root.glob("examples/*.c")) + sorted(root.glob("tests/scenes/*.c")):
        text = pre.read_source(path, str(path), None)
        end, headers = pre.system_include_prefix(text)
        if not headers:
            continue
        script = pre.preprocess_script(path)
        _, macros = pre._PREFIX_CACHE[script.prefix_key]
        first_line = text.count("\n", 0, end) + 1
        fast = pre.expand_object_macros(text[end:], str(path), first_line, macros)
        if fast is None:
            continue
        slow, _ = pre._run_pcpp("\n" * (first_line - 1) + text[end:], str(path), path.parent, macros)

        def tokens(output):
            output = re.sub(r"^#line.*$", "", output, flags=re.M)
            return re.findall(r'"(?:\\.|[^"\\])*"|\w+|\S', output)
        assert tokens(fast) == tokens(slow), path.name
        assert len(fast.split("\n")) - 1 == len(text[end:].split("\n")), "line numbers shift"
        checked += 1
    assert checked >= 3


def test_generated_source_uses_only_mangled_names(tmp_path):
    """Safety by construction: the Python the compiler writes holds no string literal and
    no name but keywords, mangled script names, its own helpers and three methods."""
    import io
    import keyword
    import tokenize
    allowed = re.compile(r"^(?:(?:v|g|b|f|F|L|LF|P|C|SB)_[A-Za-z0-9_]+|_[A-Za-z0-9_]+)$")
    methods = {"copy", "get", "position"}
    for name, text in PROGRAMS.items():
        source = tmp_path / f"{name}.c"
        source.write_text(text)
        generated = compile_script(source, library_names=()).source
        for token in tokenize.generate_tokens(io.StringIO(generated).readline):
            assert token.type != tokenize.STRING, f"{name}: string literal {token.string} in generated code"
            if token.type == tokenize.NAME:
                assert keyword.iskeyword(token.string) or allowed.match(token.string) or token.string in methods, \
                    f"{name}: unexpected name {token.string!r} in generated code"


def test_tentative_definitions(tmp_path):
    text = "int x;\nint x;\nint x = 5;\nfloat a[3];\nfloat a[3] = { 1, 2, 3 };\nint main(void) { return x + (int)a[2]; }\n"
    assert run_source(tmp_path, text)[1] == 8

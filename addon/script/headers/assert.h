/* <assert.h> */
#ifndef _ASSERT_H
#define _ASSERT_H
void __script_assert_fail(const char *expression, int line);
#define assert(e) ((e) ? (void)0 : __script_assert_fail(#e, __LINE__))
#endif

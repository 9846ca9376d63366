/* A counting allocator for the tests, installed as ANISO_MALLOC / ANISO_FREE: include
   it before the implementation. It counts calls and live blocks, remembers the last
   size, and fails call number alloc_fail_at (0: none) or every call (alloc_fail_all),
   so that tests can compare allocations with the documented byte counts, find leaks
   and walk every out-of-memory path. It counts the frees too; with alloc_free_dry set
   it only counts them (a test can pass garbage to a free function without a crash). */
#ifndef ANISO_ALLOC_HOOK_H
#define ANISO_ALLOC_HOOK_H
#include <stdlib.h>

static size_t alloc_last_size;
static int alloc_calls, alloc_live, alloc_fail_at, alloc_fail_all, alloc_free_calls, alloc_free_dry;

static void *test_malloc(size_t size) {
  void *p;
  if (++alloc_calls == alloc_fail_at || alloc_fail_all) return NULL;
  p = malloc(size);
  if (p) {
    alloc_live++;
    alloc_last_size = size;
  }
  return p;
}

static void test_free(void *p) {
  alloc_free_calls++;
  if (alloc_free_dry) return;
  if (p) alloc_live--;
  free(p);
}

#define ANISO_MALLOC(size) test_malloc(size)
#define ANISO_FREE(ptr) test_free(ptr)
#endif

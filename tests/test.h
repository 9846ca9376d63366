/* A minimal test harness shared by the tests: CHECK counts, a failure prints where. */
#ifndef ANISO_TEST_H
#define ANISO_TEST_H
#include <stdio.h>

static int test_passed, test_failed;

#define CHECK(cond) CHECK_MSG(cond, "%s", #cond)
#define CHECK_MSG(cond, ...)                                        \
  do {                                                              \
    if (cond) {                                                     \
      test_passed++;                                                \
    } else {                                                        \
      test_failed++;                                                \
      fprintf(stderr, "%s:%d: check failed: ", __FILE__, __LINE__); \
      fprintf(stderr, __VA_ARGS__);                                 \
      fputc('\n', stderr);                                          \
    }                                                               \
  } while (0)

/* Prints the line tests/run.sh adds up; returns main's exit status. */
static int test_summary(const char *name) {
  printf("%s: %d passed, %d failed\n", name, test_passed, test_failed);
  return test_failed != 0;
}
#endif

/* aniso_choose_method: never over budget, no memory for a budget of 0, MEASURE
   bounded in time. Speed itself is measured by `make bench`, not here. */
#define _POSIX_C_SOURCE 199309L /* clock_gettime, for the wall-clock check of MEASURE */
#define ANISO_CACHE_IMPLEMENTATION
#include "aniso_cache.h"
#include "test.h"
#if defined(ANISO_NO_CLOCK) && defined(CLOCKS_PER_SEC)
#error "ANISO_NO_CLOCK: the header included <time.h>"
#endif
#include <time.h>

static const int sizes[][2] = {{1, 1}, {3, 2}, {64, 64}, {640, 480}, {1024, 768}, {1280, 720},
                               {1920, 1080}, {3840, 2160}, {ANISO_MAX_DIMENSION, ANISO_MAX_DIMENSION}};
#define SIZE_COUNT ((int)(sizeof sizes / sizeof sizes[0]))

static int is_method(aniso_method m) { return (int)m >= 0 && (int)m < ANISO_METHOD_COUNT; }

/* Budgets around every method's exact size, so "fits" is tested at its edge. */
static void check_budgets(int w, int h, aniso_precision p, aniso_choose how) {
  int k, d;
  for (k = 0; k < ANISO_METHOD_COUNT; k++) {
    size_t exact = aniso_cache_bytes((aniso_method)k, p, w, h);
    for (d = -1; d <= 1; d++) {
      size_t budget = d < 0 ? (exact > 0 ? exact - 1 : 0) : exact + (size_t)d;
      aniso_method m = aniso_choose_method(w, h, p, budget, how);
      CHECK_MSG(is_method(m) && aniso_cache_bytes(m, p, w, h) <= budget,
                "%dx%d precision %d how %d budget %lu: method %d keeps %lu bytes", w, h, (int)p, (int)how,
                (unsigned long)budget, (int)m, (unsigned long)aniso_cache_bytes(m, p, w, h));
    }
  }
}

/* Wall-clock seconds (POSIX): generous bounds only, a shared machine may stall us. */
static double seconds_now(void) {
  struct timespec t;
  clock_gettime(CLOCK_MONOTONIC, &t);
  return (double)t.tv_sec + 1e-9 * (double)t.tv_nsec;
}

int main(void) {
  int s, p, how;
  /* A budget of 0 gives a method that keeps no memory, for every size and precision. */
  for (s = 0; s < SIZE_COUNT; s++)
    for (p = 0; p < 2; p++)
      for (how = 0; how < 2; how++) {
        aniso_method m = aniso_choose_method(sizes[s][0], sizes[s][1], (aniso_precision)p, 0, (aniso_choose)how);
        CHECK_MSG(m == ANISO_CLASSIC || m == ANISO_ACCELERATED, "%dx%d: budget 0 gave method %d", sizes[s][0],
                  sizes[s][1], (int)m);
      }
  /* Never over budget, with the budget at, just under and just over each method's size. */
  for (s = 0; s < SIZE_COUNT; s++)
    for (p = 0; p < 2; p++) check_budgets(sizes[s][0], sizes[s][1], (aniso_precision)p, ANISO_CHOOSE_ESTIMATE);
  for (s = 2; s < 7; s++)
    for (p = 0; p < 2; p++) check_budgets(sizes[s][0], sizes[s][1], (aniso_precision)p, ANISO_CHOOSE_MEASURE);
  /* A huge budget lets every method in: the answer is still a real method. */
  for (p = 0; p < 2; p++) {
    aniso_method m = aniso_choose_method(1920, 1080, (aniso_precision)p, (size_t)-1, ANISO_CHOOSE_ESTIMATE);
    CHECK(is_method(m));
  }
  /* Invalid sizes, precision or mode: a method that keeps no memory, never a crash. */
  {
    static const int bad[][2] = {{0, 10}, {10, 0}, {-5, 10}, {ANISO_MAX_DIMENSION + 1, 4}, {4, INT_MAX}, {INT_MIN, 1}};
    int b;
    for (b = 0; b < 6; b++)
      for (how = 0; how < 2; how++) {
        aniso_method m = aniso_choose_method(bad[b][0], bad[b][1], ANISO_FLOAT, (size_t)-1, (aniso_choose)how);
        CHECK_MSG(m == ANISO_CLASSIC || m == ANISO_ACCELERATED, "bad size %dx%d gave %d", bad[b][0], bad[b][1], (int)m);
      }
#ifndef __cplusplus /* an out-of-range enum value is undefined in C++ */
    {
      int bogus_precision = 7, bogus_how = 9;
      aniso_method m = aniso_choose_method(640, 480, (aniso_precision)bogus_precision, (size_t)-1, ANISO_CHOOSE_MEASURE);
      CHECK(m == ANISO_CLASSIC || m == ANISO_ACCELERATED);
      CHECK(is_method(aniso_choose_method(640, 480, ANISO_FLOAT, (size_t)-1, (aniso_choose)bogus_how)));
    }
#endif
  }
  /* "The fastest that fits": a larger budget only adds candidates, so when the method
     chosen with the larger budget also fits the smaller one, the smaller gives it too. */
  for (s = 0; s < SIZE_COUNT; s++)
    for (p = 0; p < 2; p++) {
      int w = sizes[s][0], h = sizes[s][1], a, b;
      size_t budgets[ANISO_METHOD_COUNT + 1];
      for (a = 0; a < ANISO_METHOD_COUNT; a++) budgets[a] = aniso_cache_bytes((aniso_method)a, (aniso_precision)p, w, h);
      budgets[ANISO_METHOD_COUNT] = (size_t)-1;
      for (a = 0; a <= ANISO_METHOD_COUNT; a++)
        for (b = 0; b <= ANISO_METHOD_COUNT; b++) {
          aniso_method big, small;
          if (budgets[a] > budgets[b]) continue;
          small = aniso_choose_method(w, h, (aniso_precision)p, budgets[a], ANISO_CHOOSE_ESTIMATE);
          big = aniso_choose_method(w, h, (aniso_precision)p, budgets[b], ANISO_CHOOSE_ESTIMATE);
          if (aniso_cache_bytes(big, (aniso_precision)p, w, h) <= budgets[a])
            CHECK_MSG(small == big, "%dx%d: budget %lu gave %d but %lu gave %d, which fits both", w, h,
                      (unsigned long)budgets[a], (int)small, (unsigned long)budgets[b], (int)big);
        }
    }
  /* The model knows the accelerated derivatives beat the classic formula. */
  for (p = 0; p < 2; p++) CHECK(aniso_choose_method(1280, 720, (aniso_precision)p, 0, ANISO_CHOOSE_ESTIMATE) == ANISO_ACCELERATED);
  /* ESTIMATE runs nothing: the same answer every time. */
  for (s = 0; s < SIZE_COUNT; s++) {
    aniso_method m0 = aniso_choose_method(sizes[s][0], sizes[s][1], ANISO_FLOAT, (size_t)-1, ANISO_CHOOSE_ESTIMATE);
    aniso_method m1 = aniso_choose_method(sizes[s][0], sizes[s][1], ANISO_FLOAT, (size_t)-1, ANISO_CHOOSE_ESTIMATE);
    CHECK(m0 == m1);
  }
  /* MEASURE stays within its bound (ANISO_CHOOSE_MEASURE_MS of processor time); wall
     time checked here with a generous margin (50 times the bound, averaged over 10
     calls) so that a busy machine or a sanitizer build does not fail it. */
  {
    double t0 = seconds_now(), t;
    int k;
    for (k = 0; k < 10; k++)
      (void)aniso_choose_method(1920, 1080, k & 1 ? ANISO_DOUBLE : ANISO_FLOAT, (size_t)-1, ANISO_CHOOSE_MEASURE);
    t = (seconds_now() - t0) / 10.0;
    CHECK_MSG(t < 50.0 * ANISO_CHOOSE_MEASURE_MS / 1000.0, "MEASURE took %.1f ms a call (bound %d ms)", t * 1000.0,
              ANISO_CHOOSE_MEASURE_MS);
  }
#if defined(ANISO_NO_CLOCK)
  /* Without a clock MEASURE is ESTIMATE, for every size, precision and budget. */
  for (s = 0; s < SIZE_COUNT; s++)
    for (p = 0; p < 2; p++) {
      int k;
      for (k = 0; k <= ANISO_METHOD_COUNT; k++) {
        size_t budget = k < ANISO_METHOD_COUNT ? aniso_cache_bytes((aniso_method)k, (aniso_precision)p, sizes[s][0], sizes[s][1])
                                               : (size_t)-1;
        aniso_method e = aniso_choose_method(sizes[s][0], sizes[s][1], (aniso_precision)p, budget, ANISO_CHOOSE_ESTIMATE);
        aniso_method m = aniso_choose_method(sizes[s][0], sizes[s][1], (aniso_precision)p, budget, ANISO_CHOOSE_MEASURE);
        CHECK_MSG(e == m, "no clock, %dx%d budget %lu: MEASURE %d, ESTIMATE %d", sizes[s][0], sizes[s][1],
                  (unsigned long)budget, (int)m, (int)e);
      }
    }
#endif
  return test_summary("test_choose");
}

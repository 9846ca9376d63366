/* A caller's function-like malloc, free, memcpy, memset, floor, sqrt and exp macros,
   defined after the system headers and before the implementation (as allocation
   trackers and embedded heaps do): the implementation compiles, every allocation
   through the default ANISO_MALLOC / ANISO_FREE goes through the caller's macros and
   is freed once, and the results are unchanged (an affine map's ellipse computed by
   hand; a constant texture filtered to its colour by every filter). */
#include <math.h>
#include <stdlib.h>
#include <string.h>

static int count_mallocs, count_frees, count_copies, count_sets, count_math;

static void *count_malloc(size_t n) {
  count_mallocs++;
  return (malloc)(n);
}
static void count_free(void *p) {
  if (p) count_frees++;
  (free)(p);
}
static double count_floor(double x) {
  count_math++;
  return (floor)(x);
}

#define malloc(n) count_malloc(n)
#define free(p) count_free(p)
#define memcpy(d, s, n) (count_copies++, (memcpy)(d, s, n))
#define memset(d, c, n) (count_sets++, (memset)(d, c, n))
#define floor(x) count_floor(x)
#define sqrt(x) (sqrt)(x)
#define exp(x) (exp)(x)

#define ANISO_CACHE_IMPLEMENTATION
#include "aniso_cache.h"
#include "test.h"

static int near(double got, double want) { return fabs(got - want) <= 1e-6 * fabs(want); }

int main(void) {
  /* u = x / 8, v = x / 16 + y / 4: du/dx 1/8, dv/dx 1/16, du/dy 0, dv/dy 1/4, so
     A = dv/dx^2 + dv/dy^2 = 17/256, B = -2 du/dx dv/dx = -1/64, C = du/dx^2 = 1/64,
     F = (du/dx dv/dy - du/dy dv/dx)^2 = 1/1024 at every pixel. */
  aniso_map m = {0.125, 0.0, 0.0, 0.0625, 0.25, 0.0, 0.0, 0.0, 1.0};
  aniso_cache c;
  aniso_texture t;
  aniso_sampler s;
  aniso_ellipse e;
  float texels[16 * 16 * 4], out[8 * 4];
  const float colour[4] = {0.25f, 0.5f, 0.75f, 1.0f};
  int k, f, methods = 0;
  memset(&c, 0, sizeof c);
  memset(&t, 0, sizeof t);
  for (k = 0; k < 16 * 16 * 4; k++) texels[k] = colour[k % 4];
  for (k = 0; k < ANISO_METHOD_COUNT; k++) {
    CHECK(aniso_cache_init(&c, (aniso_method)k, ANISO_DOUBLE, &m, 8, 8) == ANISO_OK);
    aniso_cache_ellipse(&c, 3, 5, &e);
    CHECK_MSG(near((double)e.A, 17.0 / 256) && near((double)e.B, -1.0 / 64) && near((double)e.C, 1.0 / 64) && near((double)e.F, 1.0 / 1024),
              "method %d: ellipse %g %g %g %g", k, (double)e.A, (double)e.B, (double)e.C, (double)e.F);
    methods += aniso_cache_bytes((aniso_method)k, ANISO_DOUBLE, 8, 8) > 0;
    if (k != ANISO_CACHE_SEPARABLE) aniso_cache_free(&c);
  }
  CHECK(aniso_texture_init_rgba32f(&t, texels, 16, 16, 0) == ANISO_OK);
  aniso_sampler_default(&s);
  for (f = ANISO_FILTER_NEAREST; f <= ANISO_FILTER_EWA; f++) {
    s.filter = (aniso_filter)f;
    for (k = 0; k < 8 * 4; k++) out[k] = -1.0f;
    aniso_shade_span(&c, &t, &s, 4, 0, 8, out);
    for (k = 0; k < 8 * 4; k++) CHECK_MSG(out[k] == colour[k % 4], "filter %d: out[%d] = %g", f, k, (double)out[k]);
  }
  aniso_texture_free(&t);
  aniso_cache_free(&c);
  CHECK_MSG(count_mallocs == methods + 1 && count_frees == count_mallocs,
            "%d allocations through the caller's malloc (want %d), %d frees", count_mallocs, methods + 1, count_frees);
  CHECK(count_mallocs > 0 && count_copies + count_sets > 0);
  return test_summary("test_macros");
}

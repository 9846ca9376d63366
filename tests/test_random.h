/* A test file's reproducible random numbers: xorshift32 from the seed the file defines
   as TEST_RANDOM_SEED before including this, and random float texels from them. */
#ifndef ANISO_TEST_RANDOM_H
#define ANISO_TEST_RANDOM_H
#include <stdlib.h>

static unsigned rng_state = TEST_RANDOM_SEED;
static double rnd(void) { /* uniform [0, 1) */
  rng_state ^= rng_state << 13;
  rng_state ^= rng_state >> 17;
  rng_state ^= rng_state << 5;
  return (double)(rng_state >> 8) / 16777216.0;
}

/* w x h RGBA texels uniform in [lo, hi); the caller frees them. */
static float *random_pixels(int w, int h, double lo, double hi) {
  float *p = (float *)malloc(sizeof(float) * 4 * (size_t)w * (size_t)h);
  size_t k;
  for (k = 0; k < 4 * (size_t)w * (size_t)h; k++) p[k] = (float)(lo + (hi - lo) * rnd());
  return p;
}
#endif

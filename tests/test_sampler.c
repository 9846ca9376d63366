/* The sampler's controls (lod_bias, min_lod, max_lod, ANISO_WRAP_BORDER) and the
   continuity of the filters that blend levels, each checked against a value computed
   another way. */
/* the implementation: tests/aniso_impl.c, linked (one object per configuration) */
#include "aniso_cache.h"
#include "test.h"
#include <math.h>
#include <stdlib.h>
#include <string.h>

#define TEST_RANDOM_SEED 88172645u
#include "test_random.h"

/* The ellipse of semi-axes major, minor (texels of a w x h texture) along theta, from
   its Jacobian as the caches build it: A = vx^2 + vy^2, B = -2 (ux vx + uy vy),
   C = ux^2 + uy^2, F = det^2. */
static aniso_ellipse oriented(double major, double minor, double theta, int w, int h) {
  double c = cos(theta), s = sin(theta), ux = major * c / w, uy = -minor * s / w, vx = major * s / h, vy = minor * c / h;
  double det = ux * vy - uy * vx;
  aniso_ellipse e;
  e.A = (float)(vx * vx + vy * vy);
  e.B = (float)(-2.0 * (ux * vx + uy * vy));
  e.C = (float)(ux * ux + uy * uy);
  e.F = (float)(det * det);
  return e;
}

static void sampler(aniso_sampler *s, aniso_filter f, aniso_wrap wrap) {
  aniso_sampler_default(s);
  s->filter = f;
  s->wrap_u = s->wrap_v = wrap;
}

/* Bilinear on level l at (u, v) with repeat, in double, from the stored texels. */
static void bilinear_on(const aniso_texture *t, int l, double u, double v, double out[4]) {
  const aniso__level *L = &t->level[l];
  double s = (u - floor(u)) * L->w - 0.5, r = (v - floor(v)) * L->h - 0.5, fs = floor(s), fr = floor(r);
  double a = s - fs, b = r - fr;
  int i0 = ((int)fs % L->w + L->w) % L->w, j0 = ((int)fr % L->h + L->h) % L->h, i1 = (i0 + 1) % L->w,
      j1 = (j0 + 1) % L->h, c;
  for (c = 0; c < 4; c++) {
    double p00 = (double)L->texels[(j0 * L->w + i0) * 4 + c], p10 = (double)L->texels[(j0 * L->w + i1) * 4 + c];
    double p01 = (double)L->texels[(j1 * L->w + i0) * 4 + c], p11 = (double)L->texels[(j1 * L->w + i1) * 4 + c];
    out[c] = (1 - b) * ((1 - a) * p00 + a * p10) + b * ((1 - a) * p01 + a * p11);
  }
}

/* Two results alike: the same bits, or in float-only builds within 1e-5 (there the level
   of detail is a float, whose last bit the bias's addition may round away). */
static int same_result(const float *a, const float *b) {
#if defined(ANISO_FLOAT_ONLY_ACTIVE)
  int c, ok = 1;
  for (c = 0; c < 4; c++) ok &= fabs((double)a[c] - (double)b[c]) <= 1e-5;
  return ok;
#else
  return memcmp(a, b, 4 * sizeof(float)) == 0;
#endif
}

/* lod_bias: with trilinear, +1 gives exactly the result of a footprint twice as large
   (F times 4 doubles the ellipse); -1 exactly that of one half as large. */
static void test_lod_bias(void) {
  const int w = 128, h = 128;
  float *px = random_pixels(w, h, 0.0, 1.0);
  aniso_texture t;
  aniso_sampler plain, up, down;
  int k;
  CHECK(aniso_texture_init_rgba32f(&t, px, w, h, 0) == ANISO_OK);
  sampler(&plain, ANISO_FILTER_TRILINEAR, ANISO_WRAP_REPEAT);
  up = down = plain;
  up.lod_bias = 1.0f;
  down.lod_bias = -1.0f;
  for (k = 0; k < 400; k++) {
    double major = 1.5 * pow(40.0, rnd()), minor = major * (0.1 + 0.9 * rnd());
    aniso_ellipse e = oriented(major, minor, rnd() * 6.3, w, h), twice = e, half = e;
    float u = (float)(rnd() * 3 - 1), v = (float)(rnd() * 3 - 1), a[4], b[4], c[4], d[4];
    twice.F = 4.0f * e.F; /* the same ellipse scaled by 2 (exact in float) */
    half.F = 0.25f * e.F;
    aniso_sample(&t, &up, u, v, &e, a);
    aniso_sample(&t, &plain, u, v, &twice, b);
    CHECK_MSG(same_result(a, b), "bias +1 %g, footprint twice as large %g (major %g)", (double)a[0],
              (double)b[0], major);
    if (major >= 3.0) { /* half of it still at least 1.5 texels */
      aniso_sample(&t, &down, u, v, &e, c);
      aniso_sample(&t, &plain, u, v, &half, d);
      CHECK_MSG(same_result(c, d), "bias -1 %g, footprint half as large %g", (double)c[0], (double)d[0]);
    }
  }
  aniso_texture_free(&t);
  free(px);
}

/* min_lod = max_lod = k: TRILINEAR reads level k alone (bilinear there), whatever the
   footprint: magnified, minified or longer than the texture. A fractional bound blends
   the two levels. */
static void test_lod_bounds(void) {
  const int w = 64, h = 64;
  float *px = random_pixels(w, h, 0.0, 1.0);
  aniso_texture t;
  aniso_sampler s;
  int k, l, c, f;
  CHECK(aniso_texture_init_rgba32f(&t, px, w, h, 0) == ANISO_OK);
  for (l = 1; l < t.levels; l++)
    for (k = 0; k < 60; k++) {
      double major = pow(10.0, rnd() * 8 - 3), minor = major * (0.05 + 0.95 * rnd()), ref[4];
      aniso_ellipse e = oriented(major, minor, rnd() * 6.3, w, h);
      float u = (float)rnd(), v = (float)rnd(), out[4];
      if (k == 0) e.A = e.C = 1e-30f, e.B = 0.0f; /* longer than any texture: the largest level of detail */
      sampler(&s, ANISO_FILTER_TRILINEAR, ANISO_WRAP_REPEAT);
      s.min_lod = s.max_lod = (float)l;
      aniso_sample(&t, &s, u, v, &e, out);
      bilinear_on(&t, l, (double)u, (double)v, ref);
      for (c = 0; c < 4; c++)
        CHECK_MSG(fabs((double)out[c] - ref[c]) < 2e-6, "lod %d: trilinear %g, bilinear on level %d %g (major %g)", l,
                  (double)out[c], l, ref[c], major);
      s.min_lod = s.max_lod = (float)l - 0.25f; /* 3/4 of level l, 1/4 of level l - 1 */
      aniso_sample(&t, &s, u, v, &e, out);
      {
        double finer[4];
        bilinear_on(&t, l - 1, (double)u, (double)v, finer);
        for (c = 0; c < 4; c++)
          CHECK_MSG(fabs((double)out[c] - (0.25 * finer[c] + 0.75 * ref[c])) < 2e-6, "lod %g: %g, want %g",
                    l - 0.25, (double)out[c], 0.25 * finer[c] + 0.75 * ref[c]);
      }
    }
  /* min_lod above max_lod acts as max_lod; NaN bounds and bias act as their defaults */
  for (f = ANISO_FILTER_TRILINEAR; f <= ANISO_FILTER_EWA_FAST; f++)
    for (k = 0; k < 40; k++) {
      aniso_sampler a, b;
      aniso_ellipse e = oriented(2.0 + 6.0 * rnd(), 1.0 + rnd(), rnd() * 6.3, w, h); /* levels 0 to 3 of 0 to 6 */
      float u = (float)rnd(), v = (float)rnd(), x[4], y[4];
      sampler(&a, (aniso_filter)f, ANISO_WRAP_REPEAT);
      b = a;
      a.min_lod = 5.0f;
      a.max_lod = 2.0f;
      b.min_lod = b.max_lod = 2.0f;
      aniso_sample(&t, &a, u, v, &e, x);
      aniso_sample(&t, &b, u, v, &e, y);
      CHECK(memcmp(x, y, sizeof x) == 0);
      sampler(&a, (aniso_filter)f, ANISO_WRAP_REPEAT);
      b = a;
      b.lod_bias = b.min_lod = b.max_lod = (float)NAN;
      aniso_sample(&t, &a, u, v, &e, x);
      aniso_sample(&t, &b, u, v, &e, y);
      CHECK(memcmp(x, y, sizeof x) == 0);
      /* a bias of +2 reads coarser levels than no bias: a different value */
      b = a;
      b.lod_bias = 2.0f;
      aniso_sample(&t, &b, u, v, &e, y);
      CHECK(memcmp(x, y, sizeof x) != 0);
    }
  /* a footprint a million texels long held on level 0 by max_lod: the probe filters move
     their line to a level where it fits (no int overflow: the asan build checks casts),
     and stay within the texels' range */
  for (f = ANISO_FILTER_ANISOTROPIC; f <= ANISO_FILTER_EWA_FAST; f++)
    for (k = 0; k < 4; k++) {
      aniso_sampler a;
      aniso_ellipse e = oriented(1e6 * (k + 1), 1e6 / 16 * (k + 1), 0.3 * k, w, h);
      float x[4];
      if (f == ANISO_FILTER_EWA) continue;
      sampler(&a, (aniso_filter)f, k % 2 ? ANISO_WRAP_BORDER : ANISO_WRAP_CLAMP);
      a.max_lod = 0.0f;
      a.lod_bias = -20.0f;
      aniso_sample(&t, &a, 0.25f, 0.5f, &e, x);
      for (c = 0; c < 4; c++) CHECK_MSG(x[c] >= 0.0f && x[c] <= 1.0f, "filter %d: %g", f, (double)x[c]);
    }
  /* NEAREST and BILINEAR read level 0 whatever the bounds */
  for (f = ANISO_FILTER_NEAREST; f <= ANISO_FILTER_BILINEAR; f++) {
    aniso_sampler a, b;
    aniso_ellipse e = oriented(20.0, 3.0, 0.4, w, h);
    float x[4], y[4];
    sampler(&a, (aniso_filter)f, ANISO_WRAP_REPEAT);
    b = a;
    b.min_lod = b.max_lod = 3.0f;
    b.lod_bias = 2.0f;
    aniso_sample(&t, &a, 0.3f, 0.7f, &e, x);
    aniso_sample(&t, &b, 0.3f, 0.7f, &e, y);
    CHECK(memcmp(x, y, sizeof x) == 0);
  }
  aniso_texture_free(&t);
  free(px);
}

/* ANISO_WRAP_BORDER: NEAREST outside [0, 1) returns the border colour exactly (16-bit
   and float storage, one sample or a span); every filter stays within the range of the
   texels and the border; inside, away from the edge, it is CLAMP bit for bit; far
   outside it is the border colour. */
static void test_border(void) {
  const int w = 48, h = 40;
  static const float border[4] = {0.9f, 0.05f, 0.6180339f, 1.0f};
  float *px = random_pixels(w, h, 0.25, 0.75);
  unsigned char *bytes = (unsigned char *)malloc((size_t)(w * h * 4));
  aniso_texture tex[2];
  int k, f, c, n;
  for (k = 0; k < w * h * 4; k++) bytes[(size_t)k] = (unsigned char)(64 + rnd() * 128);
  CHECK(aniso_texture_init_rgba32f(&tex[0], px, w, h, 0) == ANISO_OK);
  CHECK(aniso_texture_init_rgba8(&tex[1], bytes, w, h, 0, 1) == ANISO_OK);
  for (n = 0; n < 2; n++) {
    const aniso_texture *t = &tex[n];
    double lo[4], hi[4];
    for (c = 0; c < 4; c++) { /* the texels' range (the 8-bit one widened to [0, 1]) and the border */
      double b = (double)border[c], tlo = n ? 0.0 : 0.25, thi = n ? 1.0 : 0.75;
      lo[c] = tlo < b ? tlo : b;
      hi[c] = thi > b ? thi : b;
    }
    for (f = ANISO_FILTER_NEAREST; f <= ANISO_FILTER_EWA_FAST; f++) {
      aniso_sampler s, clamp;
      sampler(&s, (aniso_filter)f, ANISO_WRAP_BORDER);
      sampler(&clamp, (aniso_filter)f, ANISO_WRAP_CLAMP);
      memcpy(s.border, border, sizeof border);
      for (k = 0; k < 300; k++) {
        aniso_ellipse e = oriented(pow(10.0, rnd() * 2.5 - 1), 0.1 + 2 * rnd(), rnd() * 6.3, w, h);
        float u = (float)(rnd() * 1.6 - 0.3), v = (float)(rnd() * 1.6 - 0.3), out[4], ref[4];
        aniso_sample(t, &s, u, v, &e, out);
        for (c = 0; c < 4; c++)
          CHECK_MSG((double)out[c] >= lo[c] - 1e-6 && (double)out[c] <= hi[c] + 1e-6, "filter %d storage %d: %g outside [%g, %g]", f, n,
                    (double)out[c], lo[c], hi[c]);
        if (f == ANISO_FILTER_NEAREST && (u < 0.0f || u >= 1.0f || v < 0.0f || v >= 1.0f))
          CHECK_MSG(memcmp(out, border, sizeof out) == 0, "nearest at (%g, %g): %g, border %g", (double)u, (double)v,
                    (double)out[0], (double)border[0]);
        /* inside, with a small footprint: exactly clamp */
        e = oriented(0.2 + 1.5 * rnd(), 0.1 + 0.5 * rnd(), rnd() * 6.3, w, h);
        u = (float)(0.3 + 0.4 * rnd());
        v = (float)(0.3 + 0.4 * rnd());
        aniso_sample(t, &s, u, v, &e, out);
        aniso_sample(t, &clamp, u, v, &e, ref);
        CHECK_MSG(memcmp(out, ref, sizeof out) == 0, "filter %d storage %d inside: border %g, clamp %g", f, n,
                  (double)out[0], (double)ref[0]);
        /* far outside: nothing but border */
        u = (float)(3.0 + 10 * rnd());
        aniso_sample(t, &s, u, v, &e, out);
        for (c = 0; c < 4; c++)
          CHECK_MSG(fabs((double)out[c] - (double)border[c]) < 1e-6, "filter %d far outside: %g, border %g", f,
                    (double)out[c], (double)border[c]);
      }
    }
  }
  /* NEAREST through a span: the pixels whose centre maps outside [0, 1) get the border */
  {
    static const double screen[8] = {0, 0, 64, 0, 64, 16, 0, 16}, uv[8] = {-0.5, -0.25, 1.5, -0.25, 1.5, 1.25, -0.5, 1.25};
    aniso_map m;
    aniso_cache cache;
    aniso_sampler s;
    float row[64 * 4];
    int x, y, outside = 0;
    double u = 0.0, v = 0.0;
    CHECK(aniso_map_from_quad(&m, screen, uv) == ANISO_OK);
    CHECK(aniso_cache_init(&cache, ANISO_CACHE_SEPARABLE, ANISO_FLOAT, &m, 64, 16) == ANISO_OK);
    sampler(&s, ANISO_FILTER_NEAREST, ANISO_WRAP_BORDER);
    memcpy(s.border, border, sizeof border);
    for (n = 0; n < 2; n++)
      for (y = 0; y < 16; y++) {
        aniso_shade_span(&cache, &tex[n], &s, y, 0, 64, row);
        for (x = 0; x < 64; x++) {
          CHECK(aniso_map_uv(&m, x + 0.5, y + 0.5, &u, &v));
          if (u >= 0.0 && u < 1.0 && v >= 0.0 && v < 1.0) continue;
          outside++;
          CHECK_MSG(memcmp(row + 4 * x, border, sizeof border) == 0, "span pixel (%d, %d) at (%g, %g): %g", x, y, u, v,
                    (double)row[4 * x]);
        }
      }
    CHECK(outside > 500);
    aniso_cache_free(&cache);
  }
  aniso_texture_free(&tex[0]);
  aniso_texture_free(&tex[1]);
  free(px);
  free(bytes);
}

/* Continuity: at a fixed (u, v), the ellipse's scale swept from 1.5 to 64 texels in
   3000 geometric steps over a random texture. The largest change between neighbouring
   steps stays within 20 times the 90th percentile of the changes (a blend of levels
   gives about 3 to 5; a level switched without a blend gave 150 to 230 in a harness
   that dropped the blend). */
static int by_value(const void *a, const void *b) {
  double x = *(const double *)a, y = *(const double *)b;
  return x < y ? -1 : x > y;
}
static double sweep_ratio(const aniso_texture *t, const aniso_sampler *s, double ratio, double theta) {
#define STEPS 3000
  static double change[STEPS - 1];
  float prev[4] = {0, 0, 0, 0}, out[4];
  double most = 0.0;
  int k, c;
  for (k = 0; k < STEPS; k++) {
    double minor = 1.5 * pow(64.0 / 1.5, k / (STEPS - 1.0));
    aniso_ellipse e = oriented(ratio * minor, minor, theta, t->w, t->h);
    aniso_sample(t, s, 0.3f, 0.6f, &e, out);
    if (k) {
      change[k - 1] = 0.0;
      for (c = 0; c < 3; c++) change[k - 1] += fabs((double)out[c] - (double)prev[c]);
      if (change[k - 1] > most) most = change[k - 1];
    }
    memcpy(prev, out, sizeof prev);
  }
  qsort(change, STEPS - 1, sizeof change[0], by_value);
  return most / change[(int)(0.9 * (STEPS - 1))];
}
#undef STEPS

static void test_continuity(void) {
  const int w = 256, h = 256;
  float *px = random_pixels(w, h, 0.0, 1.0);
  aniso_texture t;
  int f, k;
  static const double shapes[3][2] = {{1.0, 0.0}, {4.0, 0.3}, {12.0, 1.1}}; /* ratio of the axes, angle */
  CHECK(aniso_texture_init_rgba32f(&t, px, w, h, 0) == ANISO_OK);
  for (f = ANISO_FILTER_EWA; f <= ANISO_FILTER_EWA_FAST; f++)
    for (k = 0; k < 3; k++) {
      aniso_sampler s;
      double r;
      sampler(&s, (aniso_filter)f, ANISO_WRAP_REPEAT);
      r = sweep_ratio(&t, &s, shapes[k][0], shapes[k][1]);
      printf("continuity: %s, axes %g:1, largest change %.1f times the 90th percentile\n",
             f == ANISO_FILTER_EWA ? "EWA" : "EWA_FAST", shapes[k][0], r);
      CHECK_MSG(r <= 20.0, "filter %d, axes %g:1: largest change %.1f times the 90th percentile", f, shapes[k][0], r);
    }
  aniso_texture_free(&t);
  free(px);
}

int main(void) {
  test_lod_bias();
  test_lod_bounds();
  test_border();
  test_continuity();
  return test_summary("test_sampler");
}

/* The magnification filter (aniso_sampler's mag_filter, issue 21): where
   clamp(log2(major radius in level-0 texels) + lod_bias, min_lod, max_lod) <= 0,
   ANISO_MAG_NEAREST gives ANISO_FILTER_NEAREST's result bit for bit and
   ANISO_MAG_LINEAR ANISO_FILTER_BILINEAR's; elsewhere, and with ANISO_MAG_DEFAULT or an
   unknown value, each filter's own. Through aniso_sample, aniso_sample_n and the spans (their
   sRGB bytes within one code: the scalar builds' integer blends serve spans without a mag filter). */
/* the implementation: tests/aniso_impl.c, linked (one object per configuration) */
#include "aniso_cache.h"
#include "test.h"
#include <math.h>
#include <stdlib.h>
#include <string.h>

#define TW 64
#define TH 64
#define N 150

static unsigned rng = 12345u;
static float rnd(void) {
  rng = rng * 1664525u + 1013904223u;
  return (float)(rng >> 8) / 16777216.0f;
}

/* Whether the bytes of two pixels lie within one code of each other. */
static int within_one(const unsigned char *a, const unsigned char *b) {
  int c, ok = 1;
  for (c = 0; c < 4; c++) ok &= abs(a[c] - b[c]) <= 1;
  return ok;
}

/* A circle of radius r level-0 texels, stretched to major r along u and minor r / 3
   along v when oblong (the major radius is r either way). */
static aniso_ellipse ellipse_r(double r, int oblong) {
  double ux = r / TW, vy = (oblong ? r / 3.0 : r) / TH, det = ux * vy;
  aniso_ellipse e;
  e.A = (float)(vy * vy);
  e.B = 0.0f;
  e.C = (float)(ux * ux);
  e.F = (float)(det * det);
  return e;
}

/* The rule, in double from the ellipse, as the header states it. */
static double lod_of(const aniso_ellipse *e, const aniso_sampler *s) {
  double A = (double)e->A, B = (double)e->B, C = (double)e->C, F = (double)e->F;
  double bias = (double)s->lod_bias, lo = (double)s->min_lod, hi = (double)s->max_lod;
  double at = A / (TW * TW), bt = B / (TW * TH), ct = C / (TH * TH);
  double det = (A * C - 0.25 * B * B) / ((double)TW * TW * TH * TH);
  double half = 0.5 * (at - ct), lmax = 0.5 * (at + ct) + sqrt(half * half + 0.25 * bt * bt);
  double lod = 0.5 * log2(F * lmax / det) + bias;
  return lod < lo ? lo : lod > hi ? hi : lod;
}

static void sampler(aniso_sampler *s, int filter, int mag) {
  aniso_sampler_default(s);
  s->filter = (aniso_filter)filter;
  s->mag_filter = (aniso_mag_filter)mag;
  s->max_anisotropy = 8.0f;
  s->wrap_v = ANISO_WRAP_MIRROR;
}

static int same(const float *a, const float *b, int n) { return memcmp(a, b, sizeof(float) * (size_t)n) == 0; }

/* aniso_sample at N points with ellipse e: s against the reference sampler r. */
static int sample_same(const aniso_texture *t, const aniso_sampler *s, const aniso_sampler *r, const aniso_ellipse *e) {
  int k, ok = 1;
  for (k = 0; k < N; k++) {
    float u = 3.0f * rnd() - 1.0f, v = 3.0f * rnd() - 1.0f, a[4], b[4];
    aniso_sample(t, s, u, v, e, a);
    aniso_sample(t, r, u, v, e, b);
    ok &= same(a, b, 4);
  }
  return ok;
}

/* Whether s at radius r takes the mag filter (mag: 1 NEAREST, 2 LINEAR) or the filter. */
static void check_switch(const aniso_texture *t, int f, double r, float bias, float lo, float hi, int expect_mag,
                         int line) {
  aniso_sampler s, ref;
  aniso_ellipse e = ellipse_r(r, f >= ANISO_FILTER_ANISOTROPIC);
  int mag;
  for (mag = 1; mag <= 2; mag++) {
    sampler(&s, f, mag);
    s.lod_bias = bias;
    s.min_lod = lo;
    s.max_lod = hi;
    ref = s;
    ref.mag_filter = ANISO_MAG_DEFAULT;
    if (expect_mag) ref.filter = mag == 1 ? ANISO_FILTER_NEAREST : ANISO_FILTER_BILINEAR;
    CHECK_MSG((lod_of(&e, &s) <= 0.0) == expect_mag, "line %d: the test's own rule", line);
    CHECK_MSG(sample_same(t, &s, &ref, &e), "line %d: filter %d mag %d radius %g bias %g lod [%g, %g]: expected %s", line,
              f, mag, r, (double)bias, (double)lo, (double)hi, expect_mag ? "the mag filter" : "the filter's own");
  }
}

static void test_sample(const aniso_texture *t) {
  int f;
  for (f = ANISO_FILTER_NEAREST; f <= ANISO_FILTER_EWA_FAST; f++) {
    aniso_sampler s, ref;
    aniso_ellipse e;
    int bad;
    check_switch(t, f, 0.4, 0.0f, 0.0f, 1000.0f, 1, __LINE__);  /* magnified */
    check_switch(t, f, 6.0, 0.0f, 0.0f, 1000.0f, 0, __LINE__);  /* minified */
    check_switch(t, f, 0.5, 0.5f, 0.0f, 1000.0f, 1, __LINE__);  /* lod -1 + 0.5 */
    check_switch(t, f, 0.5, 1.5f, 0.0f, 1000.0f, 0, __LINE__);  /* lod -1 + 1.5 */
    check_switch(t, f, 4.0, -2.5f, -5.0f, 1000.0f, 1, __LINE__); /* lod 2 - 2.5 */
    check_switch(t, f, 4.0, -1.5f, -5.0f, 1000.0f, 0, __LINE__); /* lod 2 - 1.5 */
    check_switch(t, f, 4.0, -2.5f, 0.25f, 1000.0f, 0, __LINE__); /* min_lod 0.25 lifts it */
    check_switch(t, f, 6.0, 0.0f, -3.0f, 0.0f, 1, __LINE__);    /* max_lod 0 caps it */
    check_switch(t, f, 6.0, 0.0f, -3.0f, -0.5f, 1, __LINE__);
    check_switch(t, f, 0.25, 0.0f, 0.5f, 0.5f, 0, __LINE__);    /* min_lod = max_lod = 0.5 */
    check_switch(t, f, 1.2, 0.0f, 0.0f, 1000.0f, 0, __LINE__);  /* lod 0.26 */
    check_switch(t, f, 0.9, 0.0f, 0.0f, 1000.0f, 1, __LINE__);  /* lod -0.15 */
    /* DEFAULT and an unknown value: the filter's own (the test is not vacuous: a
       magnified EWA differs from NEAREST) */
    e = ellipse_r(0.4, 0);
    sampler(&ref, f, ANISO_MAG_DEFAULT);
    sampler(&s, f, 3);
    CHECK(sample_same(t, &s, &ref, &e));
#ifndef __cplusplus /* C++ leaves an enum's value beyond its bits unspecified */
    s.mag_filter = (aniso_mag_filter)-1;
    CHECK(sample_same(t, &s, &ref, &e));
    s.mag_filter = (aniso_mag_filter)1000;
    CHECK(sample_same(t, &s, &ref, &e));
#endif
    sampler(&s, ANISO_FILTER_NEAREST, ANISO_MAG_DEFAULT);
    bad = !sample_same(t, &s, &ref, &e);
    CHECK(f == ANISO_FILTER_NEAREST || bad);
  }
}

/* aniso_sample_n over a mixture of magnified and minified ellipses. */
static void test_sample_n(const aniso_texture *t) {
  static float u[N], v[N], out[N * 4], own[N * 4], mag_ref[N * 4];
  static aniso_ellipse e[N];
  static const double radii[6] = {0.3, 0.7, 0.95, 1.1, 3.0, 20.0};
  int f, mag, k, mixed[2] = {0, 0};
  for (k = 0; k < N; k++) {
    u[k] = 4.0f * rnd() - 2.0f;
    v[k] = 4.0f * rnd() - 2.0f;
    e[k] = ellipse_r(radii[(int)(6.0f * rnd()) % 6], k & 1);
  }
  e[7].F = 0.0f; /* no footprint: untouched */
  for (f = ANISO_FILTER_NEAREST; f <= ANISO_FILTER_EWA_FAST; f++) {
    for (mag = 0; mag <= 3; mag++) {
      aniso_sampler s, r;
      int ok = 1;
      sampler(&s, f, mag);
      r = s;
      r.mag_filter = ANISO_MAG_DEFAULT;
      for (k = 0; k < N * 4; k++) out[k] = own[k] = mag_ref[k] = -3.0f;
      aniso_sample_n(t, &s, N, u, v, e, out);
      aniso_sample_n(t, &r, N, u, v, e, own);
      r.filter = mag == 1 ? ANISO_FILTER_NEAREST : ANISO_FILTER_BILINEAR;
      aniso_sample_n(t, &r, N, u, v, e, mag_ref);
      for (k = 0; k < N; k++) {
        int m = (mag == 1 || mag == 2) && e[k].F > 0.0f && lod_of(&e[k], &s) <= 0.0;
        mixed[m]++;
        ok &= same(out + 4 * k, m ? mag_ref + 4 * k : own + 4 * k, 4);
      }
      CHECK_MSG(ok, "sample_n: filter %d mag %d", f, mag);
      CHECK(out[28] == -3.0f);
    }
  }
  CHECK(mixed[0] > 0 && mixed[1] > 0);
}

/* The spans over a floor from magnified (the bottom rows) to minified (the horizon). */
static void test_spans(const aniso_texture *t) {
  enum { SW = 150, SH = 64 };
  const double quad_xy[8] = {-40, 63.5, 190, 63.5, 90, 10, 60, 10};
  const double quad_uv[8] = {0, 0, 0.5, 0, 0.5, 3, 0, 3};
  static float out[SW * 4], own[SW * 4], mag_ref[SW * 4];
  static unsigned char out8[SW * 4], own8[SW * 4], ref8[SW * 4];
  static unsigned short o565[SW], w565[SW], r565[SW];
  aniso_map map;
  aniso_cache cache;
  int f, mag, y, x, counts[2] = {0, 0}, near = 0;
  CHECK(aniso_map_from_quad(&map, quad_xy, quad_uv) == ANISO_OK);
  map.g *= 1.6;
  CHECK(aniso_cache_init(&cache, ANISO_CACHE_SEPARABLE, ANISO_DOUBLE, &map, SW, SH) == ANISO_OK);
  for (f = ANISO_FILTER_NEAREST; f <= ANISO_FILTER_EWA_FAST; f++) {
    for (mag = 1; mag <= 2; mag++) {
      aniso_sampler s, r, m, raw;
      int ok = 1, ok8 = 1, ok565 = 1;
      sampler(&s, f, mag);
      raw = s;
      raw.min_lod = -1000.0f; /* the level of detail before min_lod's clamp, to see how near the switch it is */
      r = s;
      r.mag_filter = ANISO_MAG_DEFAULT;
      m = r;
      m.filter = mag == 1 ? ANISO_FILTER_NEAREST : ANISO_FILTER_BILINEAR;
      for (y = 0; y < SH; y++) {
        aniso_shade_span(&cache, t, &s, y, 0, SW, out);
        aniso_shade_span(&cache, t, &r, y, 0, SW, own);
        aniso_shade_span(&cache, t, &m, y, 0, SW, mag_ref);
        aniso_shade_span_rgba8(&cache, t, &s, y, 0, SW, out8, 1);
        aniso_shade_span_rgba8(&cache, t, &r, y, 0, SW, own8, 1);
        aniso_shade_span_rgba8(&cache, t, &m, y, 0, SW, ref8, 1);
        aniso_shade_span_rgb565(&cache, t, &s, y, 0, SW, o565, ANISO_RGB565_SRGB);
        aniso_shade_span_rgb565(&cache, t, &r, y, 0, SW, w565, ANISO_RGB565_SRGB);
        aniso_shade_span_rgb565(&cache, t, &m, y, 0, SW, r565, ANISO_RGB565_SRGB);
        for (x = 0; x < SW; x++) {
          aniso_ellipse e;
          double lod;
          int is_mag;
          aniso_cache_ellipse(&cache, x, y, &e);
          if (!(e.F > 0.0f)) continue;
          lod = lod_of(&e, &raw);
          if (fabs(lod) < 1e-3) { /* at the switch: float and double may round either way */
            near++;
            continue;
          }
          is_mag = lod <= 0.0;
          counts[is_mag]++;
          ok &= same(out + 4 * x, is_mag ? mag_ref + 4 * x : own + 4 * x, 4);
          ok8 &= within_one(out8 + 4 * x, is_mag ? ref8 + 4 * x : own8 + 4 * x);
          ok565 &= o565[x] == (is_mag ? r565[x] : w565[x]);
        }
      }
      CHECK_MSG(ok, "shade_span: filter %d mag %d", f, mag);
      CHECK_MSG(ok8, "shade_span_rgba8: filter %d mag %d", f, mag);
      CHECK_MSG(ok565, "shade_span_rgb565: filter %d mag %d", f, mag);
    }
  }
  CHECK_MSG(counts[0] > 1000 && counts[1] > 1000, "magnified %d, minified %d", counts[1], counts[0]);
  CHECK(near < 50);
  aniso_cache_free(&cache);
}

int main(void) {
  static float px[TW * TH * 4];
  static unsigned char px8[TW * TH * 4];
  aniso_texture t, t8;
  aniso_sampler s;
  int k;
  for (k = 0; k < TW * TH * 4; k++) {
    px[k] = rnd();
    px8[k] = (unsigned char)(256.0f * rnd());
  }
  aniso_sampler_default(&s);
  CHECK(s.mag_filter == ANISO_MAG_DEFAULT);
  CHECK(aniso_texture_init_rgba32f(&t, px, TW, TH, 0) == ANISO_OK);
  CHECK(aniso_texture_init_rgba8(&t8, px8, TW, TH, 0, 1) == ANISO_OK);
  test_sample(&t);
  test_sample(&t8);
  test_sample_n(&t);
  test_sample_n(&t8);
  test_spans(&t);
  test_spans(&t8);
  aniso_texture_free(&t);
  aniso_texture_free(&t8);
  return test_summary("test_mag");
}

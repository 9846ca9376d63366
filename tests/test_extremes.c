/* Extremes, each against what the header documents: pixels a fraction of a pixel from
   the horizon, maps scaled towards the limits of double (the map is homogeneous),
   coefficients near float's and double's limits, 1 x 1 and maximum-size caches and
   textures (ANISO_MAX_DIMENSION: the byte counts at the maximum, and a full-width row
   and a full-height column built for real), max_anisotropy at, below and beyond its
   range (NaN and infinity included); and, in the scalar build, no floating-point
   exception flag but inexact from any filter (the header's SIMD section: only the
   vector lanes of SIMD builds may raise them). */
#include <fenv.h>
#include <float.h>
#include <limits.h>
#include <math.h>
#include <stdlib.h>
#include <string.h>
/* the implementation: tests/aniso_impl.c, linked (one object per configuration) */
#include "aniso_cache.h"
#include "test.h"

#define MAXD ANISO_MAX_DIMENSION

static int ellipse_ok(double A, double B, double C, double F) {
  if (!isfinite(A) || !isfinite(B) || !isfinite(C) || !isfinite(F)) return 0;
  if (F > 0.0) return A >= 0.0 && C >= 0.0;
  return A == 0.0 && B == 0.0 && C == 0.0 && F == 0.0;
}

/* Every pixel of a span, both precisions: finite, and valid or the invalid ellipse.
   Returns how many were valid, -1 if one was neither. */
static int span_valid(const aniso_cache *c, int y, int x0, int n) {
  aniso_ellipse f[64];
  aniso_ellipse_d d[64];
  int k, valid = 0, ok = 1;
  for (; n > 0; x0 += 64, n -= 64) {
    int m = n < 64 ? n : 64;
    aniso_cache_ellipse_span(c, y, x0, m, f);
    aniso_cache_ellipse_span_d(c, y, x0, m, d);
    for (k = 0; k < m; k++) {
      ok &= ellipse_ok((double)f[k].A, (double)f[k].B, (double)f[k].C, (double)f[k].F);
      ok &= ellipse_ok(d[k].A, d[k].B, d[k].C, d[k].F);
      valid += d[k].F > 0.0;
    }
  }
  return ok ? valid : -1;
}

static int span_ok(const aniso_cache *c, int y, int x0, int n, const char *what) {
  int valid = span_valid(c, y, x0, n);
  CHECK_MSG(valid >= 0, "%s: a non-finite value, or neither valid nor the invalid ellipse (row %d)", what, y);
  return valid;
}

/* A constant texture: every filter must give the constant, whatever the footprint. */
static const float grey[4] = {0.25f, 0.5f, 0.75f, 1.0f};
static aniso_texture constant_texture(int w, int h) {
  aniso_texture t;
  float *px = (float *)malloc(sizeof(float) * 4 * (size_t)w * (size_t)h);
  size_t k;
  memset(&t, 0, sizeof(t));
  if (!px) return t;
  for (k = 0; k < 4 * (size_t)w * (size_t)h; k++) px[k] = grey[k % 4];
  CHECK(aniso_texture_init_rgba32f(&t, px, w, h, 0) == ANISO_OK);
  free(px);
  return t;
}

static int is_grey(const float *px) {
  int k;
  for (k = 0; k < 4; k++)
    if (!(fabsf(px[k] - grey[k]) <= 1e-5f * grey[k])) return 0;
  return 1;
}

/* ---- the horizon ---- */

/* The horizon is the row y = yh: Dn = 0.01 (y - yh), tilted a little so that it is
   not a row boundary everywhere; u, v grow without bound towards it. */
static aniso_map horizon_map(double yh, double tilt) {
  aniso_map m;
  m.a = 1.0; m.b = 0.3; m.c = 0.0;
  m.d = 0.2; m.e = 1.0; m.f = 0.0;
  m.g = 0.01 * tilt; m.h = 0.01; m.i = -0.01 * yh;
  return m;
}

static void test_horizon(void) {
  static const double gaps[] = {1.5, 0.5, 1e-1, 1e-3, 1e-6, 1e-9, 1e-12, 1e-15, 0.0};
  aniso_texture t = constant_texture(64, 32);
  aniso_sampler s;
  int g, method, precision, f;
  aniso_sampler_default(&s);
  for (g = 0; g < (int)(sizeof(gaps) / sizeof(gaps[0])); g++) {
    /* row 20's centres lie gaps[g] pixels in front of the horizon, row 19's beyond it */
    aniso_map m = horizon_map(20.5 - gaps[g], 0.0), tilted = horizon_map(20.5 - gaps[g], 1e-4);
    for (method = 0; method < ANISO_METHOD_COUNT; method++)
      for (precision = 0; precision < 2; precision++) {
        aniso_cache c;
        aniso_ellipse e;
        int valid;
        if (aniso_cache_init(&c, (aniso_method)method, (aniso_precision)precision, &m, 128, 40) != ANISO_OK) {
          CHECK_MSG(0, "init at gap %g failed", gaps[g]);
          continue;
        }
        valid = span_ok(&c, 20, 0, 128, "horizon row");
        span_ok(&c, 19, 0, 128, "beyond the horizon");
        span_ok(&c, 21, 0, 128, "next to the horizon");
        aniso_cache_ellipse(&c, 64, 19, &e);
        if (gaps[g] < 1.0) CHECK_MSG(e.F == 0.0f, "a pixel beyond the horizon has a footprint (gap %g)", gaps[g]);
        aniso_cache_ellipse(&c, 64, 22, &e);
        CHECK_MSG(e.F > 0.0f, "method %d: a pixel 1.5 rows in front has no footprint (gap %g)", method, gaps[g]);
        if (gaps[g] >= 1e-3) /* at a tenth of a pixel and more, even float keeps a footprint */
          CHECK_MSG(valid == 128 || (precision == ANISO_FLOAT && gaps[g] < 0.5), "method %d: %d of 128 valid at gap %g",
                    method, valid, gaps[g]);
        if (gaps[g] == 0.0) CHECK_MSG(valid == 0, "on the horizon itself: %d valid", valid);
        /* shading the rows around the horizon: the constant, or untouched */
        for (f = ANISO_FILTER_NEAREST; f <= ANISO_FILTER_EWA_FAST; f++) {
          float rgba[128 * 4];
          int k, y, ok = 1;
          s.filter = (aniso_filter)f;
          s.wrap_u = (aniso_wrap)((f + method) % 3); /* every wrap mode meets every filter */
          s.wrap_v = (aniso_wrap)((f + method + precision) % 3);
          for (y = 19; y <= 21; y++) {
            for (k = 0; k < 128 * 4; k++) rgba[k] = -7.0f;
            aniso_shade_span(&c, &t, &s, y, 0, 128, rgba);
            for (k = 0; k < 128; k++) ok &= rgba[4 * k] == -7.0f || is_grey(rgba + 4 * k);
          }
          CHECK_MSG(ok, "filter %d near the horizon (gap %g, method %d): not the constant", f, gaps[g], method);
        }
        aniso_cache_free(&c);
        if (aniso_cache_init(&c, (aniso_method)method, (aniso_precision)precision, &tilted, 128, 40) == ANISO_OK) {
          span_ok(&c, 20, 0, 128, "tilted horizon");
          aniso_cache_free(&c);
        }
      }
  }
  aniso_texture_free(&t);
}

/* ---- maps near the limits ---- */

static aniso_map scaled(const aniso_map *m, int exponent) {
  aniso_map s = *m;
  double *k = &s.a;
  int n;
  for (n = 0; n < 9; n++) k[n] = ldexp(k[n], exponent);
  return s;
}

/* Does every non-zero coefficient of m stay a normal double once scaled by 2^exponent? */
static int stays_normal(const aniso_map *m, int exponent) {
  const double *k = &m->a;
  int n, e;
  for (n = 0; n < 9; n++) {
    if (k[n] == 0.0) continue;
    frexp(k[n], &e);
    if (e + exponent > DBL_MAX_EXP || e + exponent - 1 < DBL_MIN_EXP - 1) return 0;
  }
  return 1;
}

/* A texture that is not constant, so that shading shows where (u, v) fall. */
static aniso_texture ramp_texture(int w, int h) {
  aniso_texture t;
  float px[4 * 16 * 16];
  int k;
  memset(&t, 0, sizeof(t));
  for (k = 0; k < 4 * w * h && k < 4 * 16 * 16; k++) px[k] = (float)((k * 37) % 101) / 100.0f;
  CHECK(aniso_texture_init_rgba32f(&t, px, w, h, 0) == ANISO_OK);
  return t;
}

/* The map is homogeneous: scaled by any power of two that keeps its coefficients
   normal doubles, it gives the same bits (ellipses of every method and precision,
   aniso_map_uv's (u, v), shaded spans); its raw determinant may underflow or overflow
   on the way (2^-1000 or 2^1023 times the map's). Scaled further (coefficients that
   round to denormals or zero), still a valid result or ANISO_ERROR_SINGULAR_MAP. */
static void test_scaled_maps(void) {
  aniso_map m = horizon_map(-30.0, 0.2);
  aniso_texture t = ramp_texture(16, 16);
  aniso_sampler smp;
  int exponent, method, precision;
  aniso_sampler_default(&smp);
  for (method = 0; method < ANISO_METHOD_COUNT; method++)
    for (precision = 0; precision < 2; precision++) {
      aniso_cache base;
      aniso_ellipse_d want[64];
      float shaded[64 * 4];
      CHECK(aniso_cache_init(&base, (aniso_method)method, (aniso_precision)precision, &m, 64, 8) == ANISO_OK);
      aniso_cache_ellipse_span_d(&base, 5, 0, 64, want);
      memset(shaded, 0, sizeof(shaded));
      aniso_shade_span(&base, &t, &smp, 5, 0, 64, shaded);
      for (exponent = -1070; exponent <= 1023; exponent += exponent < 1020 ? 10 : 1) {
        aniso_map s = scaled(&m, exponent);
        aniso_cache c;
        aniso_result r = aniso_cache_init(&c, (aniso_method)method, (aniso_precision)precision, &s, 64, 8);
        int same = stays_normal(&m, exponent);
        if (same)
          CHECK_MSG(r == ANISO_OK, "map scaled by 2^%d: %s", exponent, aniso_result_string(r));
        else
          CHECK_MSG(r == ANISO_OK || r == ANISO_ERROR_SINGULAR_MAP, "map scaled by 2^%d: %s", exponent,
                    aniso_result_string(r));
        if (r == ANISO_OK) {
          aniso_ellipse_d got[64];
          float rgba[64 * 4];
          aniso_cache_ellipse_span_d(&c, 5, 0, 64, got);
          memset(rgba, 0, sizeof(rgba));
          aniso_shade_span(&c, &t, &smp, 5, 0, 64, rgba);
          if (same) {
            CHECK_MSG(memcmp(got, want, sizeof(got)) == 0, "method %d: map scaled by 2^%d gives other ellipses", method,
                      exponent);
            CHECK_MSG(memcmp(rgba, shaded, sizeof(rgba)) == 0, "method %d: map scaled by 2^%d shades otherwise",
                      method, exponent);
          }
          span_ok(&c, 5, 0, 64, "scaled map");
          aniso_cache_free(&c);
        }
      }
      aniso_cache_free(&base);
    }
  for (exponent = -1012; exponent <= 1023; exponent++) { /* (u, v): the same bits wherever the map's are finite */
    aniso_map s = scaled(&m, exponent);
    double x, u0, v0, u1, v1;
    int same = 1;
    for (x = 0.5; x < 20000.0; x *= 3.0) {
      int ok0 = aniso_map_uv(&m, x, 0.75 * x, &u0, &v0), ok1 = aniso_map_uv(&s, x, 0.75 * x, &u1, &v1);
      same &= ok0 == ok1 && (!ok0 || (u0 == u1 && v0 == v1));
    }
    CHECK_MSG(same, "aniso_map_uv: the map scaled by 2^%d gives another (u, v)", exponent);
  }
  aniso_texture_free(&t);
}

/* Scales that are not powers of two (1e-300 to 1e300): the same map up to the rounding
   of its scaled coefficients, so the same ellipses and (u, v) to a few ulps. */
static void test_decimal_scales(void) {
  static const double scales[] = {1e-300, 1e-110, 1e-20, 1e20, 1e110, 1e300};
  aniso_map m = horizon_map(-30.0, 0.2);
  int k, n, method, precision;
  for (k = 0; k < (int)(sizeof(scales) / sizeof(scales[0])); k++) {
    aniso_map s = m;
    double u0 = 0.0, v0 = 0.0, u1 = 1.0, v1 = 1.0;
    for (n = 0; n < 9; n++) (&s.a)[n] *= scales[k];
    CHECK(aniso_map_uv(&m, 40.5, 3.5, &u0, &v0) && aniso_map_uv(&s, 40.5, 3.5, &u1, &v1));
    CHECK_MSG(fabs(u1 - u0) <= 1e-14 * fabs(u0) && fabs(v1 - v0) <= 1e-14 * fabs(v0), "aniso_map_uv at scale %g", scales[k]);
    for (method = 0; method < ANISO_METHOD_COUNT; method++)
      for (precision = 0; precision < 2; precision++) {
        aniso_cache base, c;
        aniso_ellipse_d want[64], got[64];
        aniso_result r;
        int j, close = 1;
        /* float-only builds: Dn from float pairs, steps of 33 bits (1e-6 measured, near the horizon) */
#if defined(ANISO_FLOAT_ONLY_ACTIVE)
        double tol = precision == ANISO_FLOAT ? 4e-6 : 1e-12;
#else
        double tol = precision == ANISO_FLOAT ? 1e-6 : 1e-12;
#endif
        CHECK(aniso_cache_init(&base, (aniso_method)method, (aniso_precision)precision, &m, 64, 8) == ANISO_OK);
        r = aniso_cache_init(&c, (aniso_method)method, (aniso_precision)precision, &s, 64, 8);
        CHECK_MSG(r == ANISO_OK, "method %d: map scaled by %g: %s", method, scales[k], aniso_result_string(r));
        if (r != ANISO_OK) { aniso_cache_free(&base); continue; }
        aniso_cache_ellipse_span_d(&base, 5, 0, 64, want);
        aniso_cache_ellipse_span_d(&c, 5, 0, 64, got);
        for (j = 0; j < 64; j++) {
          double size = want[j].A + want[j].C;
          close &= fabs(got[j].A - want[j].A) <= tol * size && fabs(got[j].B - want[j].B) <= tol * size &&
                   fabs(got[j].C - want[j].C) <= tol * size && fabs(got[j].F - want[j].F) <= tol * want[j].F;
        }
        CHECK_MSG(close, "method %d, precision %d: map scaled by %g gives other ellipses", method, precision, scales[k]);
        aniso_cache_free(&c);
        aniso_cache_free(&base);
      }
  }
}

/* Single coefficients near float's and double's limits: never a non-finite value;
   where the float cache keeps a footprint, it is the double one rounded. */
static void test_limit_coefficients(void) {
  static const double big[] = {1e300, -1e300, DBL_MAX / 4, 1e-300, (double)FLT_MAX, (double)FLT_MAX * 4,
                               (double)FLT_MIN, 1e-40, 1e20, 1e38};
  aniso_map base = horizon_map(-30.0, 0.2);
  int b, n, method;
  for (b = 0; b < (int)(sizeof(big) / sizeof(big[0])); b++)
    for (n = 0; n < 9; n++)
      for (method = 0; method < ANISO_METHOD_COUNT; method++) {
        aniso_map m = base;
        aniso_cache cf, cd;
        aniso_result rf, rd;
        (&m.a)[n] = big[b];
        rf = aniso_cache_init(&cf, (aniso_method)method, ANISO_FLOAT, &m, 48, 6);
        rd = aniso_cache_init(&cd, (aniso_method)method, ANISO_DOUBLE, &m, 48, 6);
        CHECK_MSG(rf == rd, "float and double caches disagree on the map (%s, %s)", aniso_result_string(rf),
                  aniso_result_string(rd));
        CHECK(rd == ANISO_OK || rd == ANISO_ERROR_SINGULAR_MAP);
        if (rf == ANISO_OK && rd == ANISO_OK) {
          aniso_ellipse f[48];
          aniso_ellipse_d d[48];
          int y, k, close = 1;
          for (y = 0; y < 6; y++) {
            span_ok(&cf, y, 0, 48, "float cache, limit coefficient");
            span_ok(&cd, y, 0, 48, "double cache, limit coefficient");
            aniso_cache_ellipse_span(&cf, y, 0, 48, f);
            aniso_cache_ellipse_span_d(&cd, y, 0, 48, d);
            for (k = 0; k < 48; k++) {
              double scale = d[k].A + d[k].C;
              if (!(f[k].F > 0.0f) || !(d[k].F > 0.0)) continue;
              close &= fabs((double)f[k].A - d[k].A) <= 1e-3 * scale && fabs((double)f[k].C - d[k].C) <= 1e-3 * scale;
            }
          }
          CHECK_MSG(close, "coefficient %d = %g, method %d: float and double footprints far apart", n, big[b], method);
        }
        if (rf == ANISO_OK) aniso_cache_free(&cf);
        if (rd == ANISO_OK) aniso_cache_free(&cd);
      }
}

/* ---- sizes: 1 x 1 and the maximum ---- */

static void test_sizes(void) {
  aniso_map m = horizon_map(-300.0, 0.1);
  int method, precision;
  /* The byte counts at the maximum: exact, no overflow (method 1 in double is 8 GiB);
     one beyond: 0. */
  {
    size_t wh = (size_t)MAXD * MAXD, wph = 2 * (size_t)MAXD;
    CHECK(aniso_cache_bytes(ANISO_CACHE_ELLIPSE, ANISO_FLOAT, MAXD, MAXD) == 16 * wh);
    CHECK(aniso_cache_bytes(ANISO_CACHE_ELLIPSE, ANISO_DOUBLE, MAXD, MAXD) == 32 * wh);
    CHECK(aniso_cache_bytes(ANISO_CACHE_NUMERATORS, ANISO_FLOAT, MAXD, MAXD) == 8 * wph);
    CHECK(aniso_cache_bytes(ANISO_CACHE_NUMERATORS_DENOMINATORS, ANISO_DOUBLE, MAXD, MAXD) == 16 * wph + 8 * wh);
    CHECK(aniso_cache_bytes(ANISO_CACHE_SEPARABLE, ANISO_DOUBLE, MAXD, MAXD) == 24 * wph);
    CHECK(aniso_cache_bytes(ANISO_CACHE_ELLIPSE, ANISO_FLOAT, MAXD + 1, 1) == 0);
    CHECK(aniso_cache_bytes(ANISO_CACHE_ELLIPSE, ANISO_FLOAT, 1, MAXD + 1) == 0);
    CHECK(aniso_texture_rgba32f_bytes(MAXD, MAXD) > 16 * wh && aniso_texture_rgba32f_bytes(MAXD + 1, 1) == 0);
  }
  for (method = 0; method < ANISO_METHOD_COUNT; method++)
    for (precision = 0; precision < 2; precision++) {
      aniso_method me = (aniso_method)method;
      aniso_precision pr = (aniso_precision)precision;
      aniso_cache c;
      aniso_ellipse e;
      /* 1 x 1, also at the far corner of int */
      CHECK(aniso_cache_init(&c, me, pr, &m, 1, 1) == ANISO_OK);
      CHECK(span_ok(&c, 0, -3, 7, "1 x 1") == 1);
      aniso_cache_free(&c);
      CHECK(aniso_cache_init_rect(&c, me, pr, &m, INT_MAX - 1, INT_MAX - 1, 1, 1) == ANISO_OK);
      aniso_cache_ellipse(&c, INT_MAX - 1, INT_MAX - 1, &e);
      CHECK(ellipse_ok((double)e.A, (double)e.B, (double)e.C, (double)e.F));
      aniso_cache_ellipse(&c, INT_MAX, INT_MAX - 1, &e);
      CHECK(e.F == 0.0f);
      aniso_cache_free(&c);
      CHECK(aniso_cache_init_rect(&c, me, pr, &m, INT_MAX, 0, 1, 1) == ANISO_ERROR_BAD_SIZE);
      /* a full-width row and a full-height column; one more is a bad size */
      CHECK(aniso_cache_init(&c, me, pr, &m, MAXD, 1) == ANISO_OK);
      CHECK_MSG(span_ok(&c, 0, -1, MAXD + 2, "maximum width") == MAXD, "method %d: maximum-width row", method);
      CHECK(aniso_cache_update(&c, &m, MAXD + 1, 1) == ANISO_ERROR_BAD_SIZE);
      CHECK(aniso_cache_update(&c, &m, 1, MAXD) == ANISO_OK);
      {
        int y, valid = 0;
        for (y = 0; y < MAXD; y++) valid += span_valid(&c, y, 0, 1) == 1;
        CHECK_MSG(valid == MAXD, "method %d: maximum-height column has %d valid pixels", method, valid);
      }
      aniso_cache_free(&c);
      CHECK(aniso_cache_init(&c, me, pr, &m, 1, MAXD + 1) == ANISO_ERROR_BAD_SIZE);
    }
  /* Textures: 1 x 1, a full-width row and a full-height column, every filter. */
  {
    static const int dims[][2] = {{1, 1}, {MAXD, 1}, {1, MAXD}};
    int d, f;
    for (d = 0; d < 3; d++) {
      aniso_texture t = constant_texture(dims[d][0], dims[d][1]);
      aniso_sampler s;
      aniso_ellipse e = {4e6f, 1e6f, 3e6f, 1e3f};
      aniso_sampler_default(&s);
      CHECK(aniso_texture_rgba32f_bytes(dims[d][0], dims[d][1]) > 0);
      for (f = ANISO_FILTER_NEAREST; f <= ANISO_FILTER_EWA_FAST; f++) {
        float out[4];
        s.filter = (aniso_filter)f;
        aniso_sample(&t, &s, 0.3f, 0.8f, &e, out);
        CHECK_MSG(is_grey(out), "texture %dx%d, filter %d: not the constant", dims[d][0], dims[d][1], f);
        aniso_sample(&t, &s, -1e30f, 1e30f, &e, out);
        CHECK_MSG(is_grey(out), "texture %dx%d, filter %d, huge coordinates", dims[d][0], dims[d][1], f);
      }
      aniso_texture_free(&t);
    }
  }
}

/* ---- texels near float's limits ---- */

/* Is every channel of px finite and within [lo, hi] of its channel? */
static int in_range(const float *px, const float *lo, const float *hi) {
  int c;
  for (c = 0; c < 4; c++)
    if (!(px[c] >= lo[c] && px[c] <= hi[c])) return 0; /* also refuses NaN; lo, hi finite */
  return 1;
}

/* Float textures whose texels reach float's largest values (every texel 1e38, FLT_MAX,
   -FLT_MAX, or a random mix of +-FLT_MAX): every filter with every wrap, through
   aniso_sample, aniso_shade_span and aniso_shade_span_rgba8, over minified and
   magnified footprints, gives finite values within each channel's range of the
   texels. Sums of such texels overflow float unless the texture is scaled. */
static void test_huge_texels(void) {
  static const float values[] = {1e38f, FLT_MAX, -FLT_MAX, 0.0f /* random +-FLT_MAX */};
  enum { TW = 13, TH = 6, SW = 96, SH = 12 };
  aniso_map maps[2];
  int v, f, wrap, m, k, y;
  maps[0] = horizon_map(-30.0, 0.2);           /* minified, a receding plane */
  maps[1] = horizon_map(-30.0, 0.2);
  for (k = 0; k < 6; k++) (&maps[1].a)[k] *= 1e-3; /* magnified, still projective */
  srand(38);
  for (v = 0; v < 4; v++) {
    float px[TW * TH * 4], lo[4], hi[4];
    unsigned char bytes[SW * 4], want_byte[4];
    aniso_texture t;
    for (k = 0; k < 4; k++) { lo[k] = FLT_MAX; hi[k] = -FLT_MAX; }
    for (k = 0; k < TW * TH * 4; k++) {
      px[k] = v < 3 ? values[v] : (rand() & 1 ? FLT_MAX : -FLT_MAX);
      lo[k % 4] = fminf(lo[k % 4], px[k]);
      hi[k % 4] = fmaxf(hi[k % 4], px[k]);
    }
    for (k = 0; k < 4; k++) want_byte[k] = (unsigned char)(lo[k] > 0.0f ? 255 : hi[k] < 0.0f ? 0 : 1);
    CHECK(aniso_texture_init_rgba32f(&t, px, TW, TH, 0) == ANISO_OK);
    for (f = ANISO_FILTER_NEAREST; f <= ANISO_FILTER_EWA; f++)
      for (wrap = 0; wrap < 3; wrap++) {
        aniso_sampler s;
        int bad = 0, bad_bytes = 0, shaded = 0;
        aniso_sampler_default(&s);
        s.filter = (aniso_filter)f;
        s.wrap_u = (aniso_wrap)wrap;
        s.wrap_v = (aniso_wrap)((wrap + 1) % 3);
        for (k = 0; k < 40; k++) { /* footprints from magnified to long and thin */
          float out[4];
          double major = 0.002 * pow(1.25, k), minor = major / (1.0 + (k % 7) * 5.0), turn = 0.3 * k;
          double ia = 1.0 / (major * major), ib = 1.0 / (minor * minor), cs = cos(turn), sn = sin(turn);
          aniso_ellipse e;
          e.A = (float)(ia * cs * cs + ib * sn * sn);
          e.B = (float)(2.0 * (ia - ib) * cs * sn);
          e.C = (float)(ia * sn * sn + ib * cs * cs);
          e.F = 1.0f;
          aniso_sample(&t, &s, 0.37f * (float)k - 3.0f, 0.11f * (float)k - 1.0f, &e, out);
          bad += !in_range(out, lo, hi);
        }
        for (m = 0; m < 2; m++) {
          aniso_cache c;
          CHECK(aniso_cache_init(&c, ANISO_CACHE_SEPARABLE, ANISO_FLOAT, &maps[m], SW, SH) == ANISO_OK);
          for (y = 0; y < SH; y++) {
            float rgba[SW * 4];
            for (k = 0; k < SW * 4; k++) rgba[k] = nanf("");
            aniso_shade_span(&c, &t, &s, y, 0, SW, rgba);
            memset(bytes, 1, sizeof(bytes));
            aniso_shade_span_rgba8(&c, &t, &s, y, 0, SW, bytes, 1);
            for (k = 0; k < SW; k++) {
              if (isnan(rgba[4 * k])) continue; /* no footprint: untouched */
              shaded++;
              bad += !in_range(rgba + 4 * k, lo, hi);
              if (v < 3) bad_bytes += memcmp(bytes + 4 * k, want_byte, 4) != 0;
            }
          }
          aniso_cache_free(&c);
        }
        CHECK_MSG(shaded > SW * SH, "texels %g, filter %d: only %d pixels shaded", (double)values[v], f, shaded);
        CHECK_MSG(bad == 0, "texels %g, filter %d, wrap %d: %d results not finite or outside the texels' range",
                  (double)values[v], f, wrap, bad);
        CHECK_MSG(bad_bytes == 0, "texels %g, filter %d, wrap %d: %d bytes wrong", (double)values[v], f, wrap,
                  bad_bytes);
      }
    aniso_texture_free(&t);
  }
}

/* A border colour near float's limits (1e38, -1e38, +-FLT_MAX; wrap_u BORDER, wrap_v
   REPEAT) on RGBA16 (aniso_texture_init_rgba8), RGBA32F and huge-texel RGBA32F textures:
   every filter, through aniso_sample and aniso_shade_span, over long anisotropic
   footprints off the texture's edge, gives per channel a finite result within the
   hull of the texels' range and the border; a footprint that reads the border alone
   gives the border (to 1e-6). The border stored in the 16-bit unit (1/65535) overflows else. */
static void test_huge_border(void) {
  static const float borders[2][4] = {{1e38f, 0.5f, -1e38f, FLT_MAX}, {-FLT_MAX, 1e38f, 0.25f, -1e38f}};
  enum { TW = 16, TH = 8, SW = 96, SH = 12 };
  int kind, b, f, k, m, y, c;
  aniso_map maps[2];
  maps[0] = horizon_map(-30.0, 0.2);
  maps[1] = horizon_map(-30.0, 0.7);
  aniso_map_scroll(&maps[0], -0.5, 0.0);
  aniso_map_scroll(&maps[1], 0.3, 0.0);
  srand(21);
  for (kind = 0; kind < 3; kind++) { /* RGBA16, RGBA32F, RGBA32F of texels near FLT_MAX (scaled) */
    unsigned char bytes[TW * TH * 4];
    float px[TW * TH * 4], tlo[4], thi[4];
    aniso_texture t;
    for (c = 0; c < 4; c++) { tlo[c] = FLT_MAX; thi[c] = -FLT_MAX; }
    for (k = 0; k < TW * TH * 4; k++) {
      bytes[k] = (unsigned char)(rand() & 255);
      px[k] = kind == 1 ? (float)(rand() % 2001 - 1000) / 500.0f : (rand() & 1 ? 3e37f : -2e38f);
      if (kind == 0) px[k] = (float)bytes[k] / 255.0f;
      tlo[k % 4] = fminf(tlo[k % 4], px[k]);
      thi[k % 4] = fmaxf(thi[k % 4], px[k]);
    }
    if (kind == 0) CHECK(aniso_texture_init_rgba8(&t, bytes, TW, TH, 0, 0) == ANISO_OK);
    else CHECK(aniso_texture_init_rgba32f(&t, px, TW, TH, 0) == ANISO_OK);
    for (b = 0; b < 2; b++) {
      float lo[4], hi[4];
      for (c = 0; c < 4; c++) {
        lo[c] = fminf(tlo[c], borders[b][c]);
        hi[c] = fmaxf(thi[c], borders[b][c]);
      }
      for (f = ANISO_FILTER_NEAREST; f <= ANISO_FILTER_EWA_FAST; f++) {
        aniso_sampler s;
        int bad = 0, shaded = 0, not_border = 0;
        aniso_sampler_default(&s);
        s.filter = (aniso_filter)f;
        s.wrap_u = ANISO_WRAP_BORDER;
        s.wrap_v = ANISO_WRAP_REPEAT;
        memcpy(s.border, borders[b], sizeof s.border);
        for (k = 0; k < 60; k++) { /* long footprints along u, centred from off the left edge to off the right */
          float out[4];
          double major = 0.01 * pow(1.15, k % 30), minor = major / (1.0 + (k % 7) * 8.0), turn = 0.05 * (k % 5);
          double ia = 1.0 / (major * major), ib = 1.0 / (minor * minor), cs = cos(turn), sn = sin(turn);
          aniso_ellipse e;
          e.A = (float)(ia * cs * cs + ib * sn * sn);
          e.B = (float)(2.0 * (ia - ib) * cs * sn);
          e.C = (float)(ia * sn * sn + ib * cs * cs);
          e.F = 1.0f;
          aniso_sample(&t, &s, -1.5f + 0.07f * (float)k, 0.13f * (float)k, &e, out);
          bad += !in_range(out, lo, hi);
        }
        { /* far off the edge, a small footprint: the border alone */
          float out[4];
          aniso_ellipse e;
          e.A = e.C = 1e4f;
          e.B = 0.0f;
          e.F = 1.0f;
          aniso_sample(&t, &s, -3.0f, 0.4f, &e, out);
          for (c = 0; c < 4; c++) not_border += !(fabsf(out[c] - borders[b][c]) <= 1e-6f * fabsf(borders[b][c]));
        }
        for (m = 0; m < 2; m++) {
          aniso_cache cache;
          CHECK(aniso_cache_init(&cache, ANISO_CACHE_SEPARABLE, ANISO_FLOAT, &maps[m], SW, SH) == ANISO_OK);
          for (y = 0; y < SH; y++) {
            float rgba[SW * 4];
            for (k = 0; k < SW * 4; k++) rgba[k] = nanf("");
            aniso_shade_span(&cache, &t, &s, y, 0, SW, rgba);
            for (k = 0; k < SW; k++) {
              if (isnan(rgba[4 * k])) continue; /* no footprint: untouched */
              shaded++;
              bad += !in_range(rgba + 4 * k, lo, hi);
            }
          }
          aniso_cache_free(&cache);
        }
        CHECK_MSG(shaded > SW * SH, "texture %d, filter %d: only %d pixels shaded", kind, f, shaded);
        CHECK_MSG(bad == 0, "texture %d, border %d, filter %d: %d results not finite or outside the hull", kind, b, f,
                  bad);
        CHECK_MSG(not_border == 0, "texture %d, border %d, filter %d: %d channels of the border alone differ", kind,
                  b, f, not_border);
      }
    }
    aniso_texture_free(&t);
  }
}

/* Nearly singular maps: row 3 equal to row 1 (or rows 1 and 2 equal), the row or the
   whole map scaled by 1e200 or 1e-200, whose determinant is a rounding error instead
   of 0, are ANISO_ERROR_SINGULAR_MAP (|det| <= 16 DBL_EPSILON |r1| |r2| |r3|) from
   aniso_cache_init, _init_rect and _update; a plane at a grazing angle is accepted. */
static void test_nearly_singular(void) {
  static const double scales[] = {1e200, 1e-200, 1.0};
  const aniso_map good = {0.013, 0.0021, 0.3, -0.0017, 0.011, 0.7, 0.00031, 0.0047, 1.1};
  int sc, kind;
  for (sc = 0; sc < 3; sc++)
    for (kind = 0; kind < 4; kind++) {
      aniso_map m = good;
      aniso_cache c;
      double *k = &m.a;
      int j;
      if (kind == 0) for (j = 0; j < 3; j++) k[6 + j] = k[j] * scales[sc];   /* row 3 = row 1 scaled */
      if (kind == 1) for (j = 0; j < 3; j++) k[3 + j] = k[j] * scales[sc];   /* row 2 = row 1 scaled */
      if (kind >= 2) for (j = 0; j < 3; j++) k[6 + j] = k[j];                /* then the whole map scaled */
      if (kind == 3) for (j = 0; j < 3; j++) k[3 + j] = k[j];
      if (kind >= 2) for (j = 0; j < 9; j++) k[j] *= scales[sc];
      CHECK_MSG(aniso_cache_init(&c, ANISO_CACHE_SEPARABLE, ANISO_FLOAT, &m, 16, 16) == ANISO_ERROR_SINGULAR_MAP,
                "scale %g, kind %d: accepted", scales[sc], kind);
      CHECK(aniso_cache_init_rect(&c, ANISO_CLASSIC, ANISO_DOUBLE, &m, -3, 2, 8, 8) == ANISO_ERROR_SINGULAR_MAP);
      CHECK(aniso_cache_init(&c, ANISO_CACHE_ELLIPSE, ANISO_DOUBLE, &good, 16, 16) == ANISO_OK);
      CHECK(aniso_cache_update(&c, &m, 16, 16) == ANISO_ERROR_SINGULAR_MAP);
      aniso_cache_free(&c);
    }
  { /* a floor seen at a grazing angle, 0.05 degrees above edge-on: ill-conditioned, accepted */
    double eye = 1e-3, M[16] = {1, 0, 0, 0, 0, 1, 0, 0, 0, 0, -1, -0.2, 0, 0, -1, 0}, o[3], au[3] = {1, 0, 0},
           av[3] = {0, 0, -1};
    aniso_map m;
    o[0] = -0.5; o[1] = -eye; o[2] = -1.0;
    CHECK(aniso_map_from_plane(&m, M, 256, 256, o, au, av) == ANISO_OK);
  }
}

/* ---- ellipses and coordinates beyond float's products ---- */

/* A 64 x 32 texture of a pattern in [0.1, 0.9], stored as floats (storage 0) or in the
   16-bit unit (1); lo, hi: each channel's range over the texels and the border given. */
static aniso_texture pattern_texture(int storage, const float *border, float *lo, float *hi) {
  static unsigned char bytes[64 * 32 * 4];
  static float floats[64 * 32 * 4];
  aniso_texture t;
  int k;
  for (k = 0; k < 4; k++) lo[k] = hi[k] = border[k];
  for (k = 0; k < 64 * 32 * 4; k++) {
    bytes[k] = (unsigned char)(26 + (k * 37 + k / 256 * 11) % 204); /* 0.1 to 0.9 */
    floats[k] = (float)bytes[k] / 255.0f;
    lo[k % 4] = fminf(lo[k % 4], floats[k]);
    hi[k % 4] = fmaxf(hi[k % 4], floats[k]);
  }
  if (storage == 0) CHECK(aniso_texture_init_rgba32f(&t, floats, 64, 32, 0) == ANISO_OK);
  else CHECK(aniso_texture_init_rgba8(&t, bytes, 64, 32, 0, 0) == ANISO_OK);
  return t;
}

/* The ellipse is homogeneous: (A, B, C, F) times 2^k is the same ellipse, and samples
   as it, bit for bit, for k from -100 to 100 (every product of the base fits float;
   the scaled ones overflow or underflow it, the float-only build's footprints
   rescale them), every filter, wrap and storage, with and without a mag filter. */
static void test_scaled_ellipses(void) {
  static const int scales[] = {-100, -60, -20, 20, 60, 100};
  static const float border[4] = {0.5f, 0.5f, 0.5f, 0.5f};
  static const aniso_ellipse base[3] = {{0.75f, -0.5f, 0.5f, 1.2e-3f},  /* about 1.5 x 3 texels, turned */
                                        {0.625f, 0.0f, 0.00125f, 2e-3f}, /* long: 2.5 x 80 texels */
                                        {0.5f, 0.25f, 0.5f, 1e-6f}};     /* magnified */
  float lo[4], hi[4];
  int storage, f, w, k, b, mag, differ = 0, cases = 0;
  for (storage = 0; storage < 2; storage++) {
    aniso_texture t = pattern_texture(storage, border, lo, hi);
    for (f = ANISO_FILTER_NEAREST; f <= ANISO_FILTER_EWA_FAST; f++)
      for (w = ANISO_WRAP_REPEAT; w <= ANISO_WRAP_BORDER; w++)
        for (mag = 0; mag < 2; mag++)
          for (b = 0; b < 3; b++) {
            aniso_sampler s;
            float want[4], out[4];
            aniso_sampler_default(&s);
            s.filter = (aniso_filter)f;
            s.wrap_u = s.wrap_v = (aniso_wrap)w;
            s.mag_filter = mag ? ANISO_MAG_LINEAR : ANISO_MAG_DEFAULT;
            memcpy(s.border, border, sizeof border);
            aniso_sample(&t, &s, 0.3f, 0.7f, &base[b], want);
            CHECK_MSG(in_range(want, lo, hi), "filter %d, wrap %d, ellipse %d: outside the texels' range", f, w, b);
            for (k = 0; k < (int)(sizeof(scales) / sizeof(scales[0])); k++) {
              aniso_ellipse e;
              e.A = ldexpf(base[b].A, scales[k]);
              e.B = ldexpf(base[b].B, scales[k]);
              e.C = ldexpf(base[b].C, scales[k]);
              e.F = ldexpf(base[b].F, scales[k]);
              aniso_sample(&t, &s, 0.3f, 0.7f, &e, out);
              cases++;
              if (memcmp(out, want, sizeof out) != 0 && differ++ < 5)
                fprintf(stderr, "storage %d, filter %d, wrap %d, mag %d, ellipse %d times 2^%d: %g, not %g\n", storage,
                        f, w, mag, b, scales[k], (double)out[0], (double)want[0]);
            }
          }
    aniso_texture_free(&t);
  }
  CHECK_MSG(differ == 0, "%d of %d scaled ellipses sample otherwise than the ellipse", differ, cases);
}

/* Finite coefficients and coordinates far beyond a texture's, which the double builds
   take in their stride and the float-only build must catch where they enter: each
   sample is finite and within the texels' and the border's range, held near level 0
   or not. The comments say what the float-only build made of each before issue 28's
   fix (its sanitizer build, floatasan, aborted on each but the probes' case). */
static void test_float_range(void) {
  typedef struct {
    const char *what;
    aniso_filter filter;
    int storage; /* 0 float, 1 16-bit */
    aniso_wrap wrap_u, wrap_v;
    float u, v;
    aniso_ellipse e;
  } hostile;
  static const hostile cases[] = {
      /* the radii underflowed to 0: EWA_FAST's reach 0 / 0 made an int (its probe count overflowed) */
      {"a point-like ellipse (F a denormal)", ANISO_FILTER_EWA_FAST, 1, ANISO_WRAP_BORDER, ANISO_WRAP_BORDER, 0.3f,
       0.6f, {1e15f, -1.0f, 1e20f, 1e-40f}},
      /* the minor radius underflowed: NaN probe positions made ints (bilinear taps, then -INT_MIN in a wrap) */
      {"a point-like ellipse along u (F a denormal)", ANISO_FILTER_EWA_FAST, 1, ANISO_WRAP_BORDER, ANISO_WRAP_BORDER,
       0.3f, 0.6f, {1e12f, 0.0f, 1e6f, 1e-40f}},
      /* A C overflowed: no direction, an EWA shape of NaN: the walk's centre -3.2e37 and NaN extents made ints
         (its lines' numbers overflowed), and the float texels' NaN weights */
      {"a tiny ellipse whose A C overflows, far beyond a border", ANISO_FILTER_EWA, 0, ANISO_WRAP_BORDER,
       ANISO_WRAP_BORDER, -1.0f, -1e36f, {1e20f, 1e12f, 1e20f, 1.0f}},
      /* the same near the texture: NaN extents, the 16-bit texels' NaN weights */
      {"a tiny ellipse whose A C overflows", ANISO_FILTER_EWA, 1, ANISO_WRAP_REPEAT, ANISO_WRAP_REPEAT, 0.3f, 0.6f,
       {1e20f, 1e12f, 1e20f, 1.0f}},
      /* lmax overflowed: no footprint, transparent black */
      {"a tiny ellipse whose A C overflows, probes", ANISO_FILTER_ANISOTROPIC, 0, ANISO_WRAP_CLAMP, ANISO_WRAP_CLAMP,
       0.3f, 0.6f, {1e30f, 0.0f, 1e30f, 1e-4f}},
      /* the EWA shape's determinant overflowed: its centre and extents made ints, a line of 2^32 texels */
      {"a huge ellipse (F 1e20)", ANISO_FILTER_EWA, 1, ANISO_WRAP_REPEAT, ANISO_WRAP_CLAMP, 1e25f, 1e36f,
       {1.0f, 1.0f, 0.3f, 1e20f}},
  };
  static const float border[4] = {0.9f, 0.1f, 0.5f, 1.0f};
  float lo[2][4], hi[2][4];
  aniso_texture t[2];
  int k, max_lod;
  t[0] = pattern_texture(0, border, lo[0], hi[0]);
  t[1] = pattern_texture(1, border, lo[1], hi[1]);
  for (k = 0; k < (int)(sizeof(cases) / sizeof(cases[0])); k++)
    for (max_lod = 0; max_lod < 2; max_lod++) {
      const hostile *h = &cases[k];
      aniso_sampler s;
      float out[4];
      aniso_sampler_default(&s);
      s.filter = h->filter;
      s.wrap_u = h->wrap_u;
      s.wrap_v = h->wrap_v;
      if (max_lod) s.max_lod = 1.0f; /* held near level 0 */
      memcpy(s.border, border, sizeof border);
      aniso_sample(&t[h->storage], &s, h->u, h->v, &h->e, out);
      CHECK_MSG(in_range(out, lo[h->storage], hi[h->storage]), "%s, max_lod %d: %g %g %g %g", h->what,
                max_lod ? 1 : 1000, (double)out[0], (double)out[1], (double)out[2], (double)out[3]);
    }
  aniso_texture_free(&t[0]);
  aniso_texture_free(&t[1]);
}

/* ---- max_anisotropy ---- */

/* Below 1 or NaN acts as 1; above ANISO_MAX_ANISOTROPY, infinity included, as the
   maximum: the same bits. And 1 and the maximum do differ on an eccentric footprint
   over a varying texture (else these checks could not fail). */
static void test_anisotropy(void) {
  static const float as_one[] = {1.0f, 0.5f, 0.0f, -3.0f, -HUGE_VALF};
  static const float as_max[] = {(float)ANISO_MAX_ANISOTROPY, 1000.0f, 1e30f, HUGE_VALF};
  unsigned char px[64 * 64 * 4];
  aniso_texture t;
  aniso_sampler s;
  /* an ellipse 400 times longer than wide, turned 30 degrees */
  double major = 0.2, minor = major / 400.0, cs = cos(0.52), sn = sin(0.52);
  double ia = 1.0 / (major * major), ib = 1.0 / (minor * minor);
  aniso_ellipse e;
  int k, f;
  e.A = (float)(ia * cs * cs + ib * sn * sn);
  e.B = (float)(2.0 * (ia - ib) * cs * sn);
  e.C = (float)(ia * sn * sn + ib * cs * cs);
  e.F = 1.0f;
  for (k = 0; k < 64 * 64 * 4; k++) px[k] = (unsigned char)((k / 4 % 64) * 4 ^ (k / 256) * 4);
  CHECK(aniso_texture_init_rgba8(&t, px, 64, 64, 0, 0) == ANISO_OK);
  aniso_sampler_default(&s);
  for (f = ANISO_FILTER_ANISOTROPIC; f <= ANISO_FILTER_EWA_FAST; f++) {
    float one[4], most[4], out[4];
    s.filter = (aniso_filter)f;
    s.max_anisotropy = 1.0f;
    aniso_sample(&t, &s, 0.4f, 0.6f, &e, one);
    s.max_anisotropy = (float)ANISO_MAX_ANISOTROPY;
    aniso_sample(&t, &s, 0.4f, 0.6f, &e, most);
    CHECK_MSG(memcmp(one, most, sizeof(one)) != 0, "filter %d: anisotropy 1 and the maximum agree", f);
    for (k = 0; k < (int)(sizeof(as_one) / sizeof(as_one[0])); k++) {
      s.max_anisotropy = as_one[k];
      aniso_sample(&t, &s, 0.4f, 0.6f, &e, out);
      CHECK_MSG(memcmp(out, one, sizeof(out)) == 0, "filter %d: anisotropy %g does not act as 1", f,
                (double)as_one[k]);
    }
    s.max_anisotropy = nanf("");
    aniso_sample(&t, &s, 0.4f, 0.6f, &e, out);
    CHECK_MSG(memcmp(out, one, sizeof(out)) == 0, "filter %d: anisotropy NaN does not act as 1", f);
    for (k = 0; k < (int)(sizeof(as_max) / sizeof(as_max[0])); k++) {
      s.max_anisotropy = as_max[k];
      aniso_sample(&t, &s, 0.4f, 0.6f, &e, out);
      CHECK_MSG(memcmp(out, most, sizeof(out)) == 0, "filter %d: anisotropy %g does not act as the maximum", f,
                (double)as_max[k]);
    }
  }
  aniso_texture_free(&t);
}

/* The scalar build raises no division by zero, invalid operation or overflow for
   valid input: aniso_sample with every filter on ordinary, huge, tiny, very eccentric
   and degenerate (unbounded) ellipses, every wrap. (SIMD builds may raise flags in the
   unused lanes, as the header says.) */
static void test_exception_flags(void) {
#if defined(ANISO_NO_SIMD) && defined(FE_DIVBYZERO) && defined(FE_INVALID) && defined(FE_OVERFLOW)
  static unsigned char texels[64 * 32 * 4];
  static const aniso_ellipse e[6] = {{1, 2, 1, 1},     {1e4f, 0, 1e4f, 1}, {1e-4f, 0, 1e-4f, 1},
                                     {100, 50, 30, 1}, {1e6f, 0, 1, 1},    {1e-30f, 0, 1e-30f, 1e-30f}};
  aniso_texture t;
  aniso_sampler s;
  float out[4];
  int f, k, w, raised = 0;
  for (k = 0; k < (int)sizeof texels; k++) texels[k] = (unsigned char)(k * 7);
  CHECK(aniso_texture_init_rgba8(&t, texels, 64, 32, 0, 1) == ANISO_OK);
  for (f = ANISO_FILTER_NEAREST; f <= ANISO_FILTER_EWA_FAST; f++)
    for (w = ANISO_WRAP_REPEAT; w <= ANISO_WRAP_BORDER; w++)
      for (k = 0; k < 6; k++) {
        aniso_sampler_default(&s);
        s.filter = (aniso_filter)f;
        s.wrap_u = s.wrap_v = (aniso_wrap)w;
        s.max_anisotropy = 16.0f;
        feclearexcept(FE_ALL_EXCEPT);
        aniso_sample(&t, &s, 0.3f, 0.7f, &e[k], out);
        if (fetestexcept(FE_DIVBYZERO | FE_INVALID | FE_OVERFLOW)) {
          if (raised++ < 5) fprintf(stderr, "filter %d wrap %d ellipse %d raised a flag\n", f, w, k);
        }
      }
  CHECK_MSG(raised == 0, "%d samples raised division by zero, invalid or overflow", raised);
  aniso_texture_free(&t);
#endif
}

int main(void) {
  test_exception_flags();
  test_horizon();
  test_scaled_maps();
  test_decimal_scales();
  test_limit_coefficients();
  test_sizes();
  test_anisotropy();
  test_huge_texels();
  test_huge_border();
  test_nearly_singular();
  test_scaled_ellipses();
  test_float_range();
  return test_summary("extremes");
}

/* The fuzz targets' bodies, shared by the libFuzzer builds (tests/fuzz/fuzz_*.c, make
   fuzz) and by the plain replay driver of make test (tests/test_fuzz_replay.c).

   Include after aniso_cache.h with its implementation. Each target takes arbitrary
   bytes, turns them into arguments (sizes capped so that no input can allocate more
   than a few MiB, but raw integers and raw doubles still reach every validation path)
   and checks what the contract promises for any input: a documented result, nothing
   changed on failure, finite outputs within range, the invalid ellipse where there is
   no footprint. A broken promise calls FUZZ_FAIL(text): abort() by default, so that
   libFuzzer records the input; the replay driver counts it instead. */
#ifndef ANISO_FUZZ_TARGETS_H
#define ANISO_FUZZ_TARGETS_H

#include <float.h>
#include <limits.h>
#include <math.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include "examples/ppm.h"
#include "tests/mip_chain.h"

#ifndef FUZZ_FAIL
#define FUZZ_FAIL(text) (fprintf(stderr, "%s:%d: fuzz check failed: %s\n", __FILE__, __LINE__, text), abort())
#endif
#define FUZZ_CHECK(cond)          \
  do {                            \
    if (!(cond)) FUZZ_FAIL(#cond); \
  } while (0)

/* Checks of bugs reported to the lead and not yet fixed in aniso_cache.h: off by
   default, so that make fuzz looks for new findings and make test stays green. make
   fuzz-pending replays tests/fuzz/pending/ with them on: each input there fails until
   its fix lands, then moves to the corpus and its check loses its FUZZ_PENDING guard.
   None is pending at present (tests/fuzz/pending/README lists the fixed ones). */
#ifndef FUZZ_PENDING
#define FUZZ_PENDING 0
#endif

/* Nothing an input may allocate beyond this (bytes of a cache or a texture). */
#define FUZZ_MAX_BYTES (4u << 20)
#define FUZZ_MAX_SPAN 700

/* ---- reading arguments from the bytes: past the end, everything reads as 0 ---- */

typedef struct fuzz_bytes { const uint8_t *p; size_t n, at; } fuzz_bytes;

static unsigned fuzz_u8(fuzz_bytes *b) { return b->at < b->n ? b->p[b->at++] : 0u; }

static uint32_t fuzz_u32(fuzz_bytes *b) {
  uint32_t v = 0;
  int k;
  for (k = 0; k < 4; k++) v |= (uint32_t)fuzz_u8(b) << (8 * k);
  return v;
}

static unsigned fuzz_u16(fuzz_bytes *b) {
  unsigned lo = fuzz_u8(b); /* one read per statement: C leaves the order of operands open */
  return lo | fuzz_u8(b) << 8;
}

/* Any int, INT_MIN and INT_MAX included (the bits, not a conversion). */
static int fuzz_int(fuzz_bytes *b) {
  uint32_t u = fuzz_u32(b);
  int32_t v;
  memcpy(&v, &u, sizeof(v));
  return (int)v;
}

static int fuzz_small_int(fuzz_bytes *b) { return (int)fuzz_u16(b) - 32768; }

static float fuzz_raw_float(fuzz_bytes *b) {
  uint32_t u = fuzz_u32(b);
  float f;
  memcpy(&f, &u, sizeof(f));
  return f;
}

static double fuzz_raw_double(fuzz_bytes *b) {
  uint64_t lo = fuzz_u32(b), u = lo | (uint64_t)fuzz_u32(b) << 32;
  double d;
  memcpy(&d, &u, sizeof(d));
  return d;
}

/* A double the fuzzer can steer: raw bits, a small fixed-point number (most maps that
   mean something), a special value, or a small number scaled by a power of two. */
static double fuzz_double(fuzz_bytes *b) {
  static const double special[] = {0.0,     -0.0,     1.0,      -1.0,    0.5,     DBL_MAX, -DBL_MAX,
                                   DBL_MIN, DBL_MIN * DBL_EPSILON, (double)FLT_MAX, (double)FLT_MIN, 1e300,  1e-300,
                                   16384.0, 1e16,     HUGE_VAL, -HUGE_VAL};
  unsigned kind = fuzz_u8(b) % 5;
  if (kind == 0) return fuzz_raw_double(b);
  if (kind == 1) return ldexp((double)fuzz_small_int(b), -(int)(fuzz_u8(b) % 24));
  if (kind == 2) {
    unsigned k = fuzz_u8(b);
    return k == 255 ? nan("") : special[k % (sizeof(special) / sizeof(special[0]))];
  }
  return ldexp((double)fuzz_small_int(b), (int)(fuzz_u8(b) % 128) - 64);
}

/* A float through raw bits or through fuzz_double, never by an out-of-range cast. */
static float fuzz_float(fuzz_bytes *b) {
  double d;
  if (fuzz_u8(b) & 1) return fuzz_raw_float(b);
  d = fuzz_double(b);
  if (d != d) return (float)d;
  return d > (double)FLT_MAX ? HUGE_VALF : d < -(double)FLT_MAX ? -HUGE_VALF : (float)d;
}

static void fuzz_map(fuzz_bytes *b, aniso_map *m) {
  double *k = &m->a;
  int n;
  for (n = 0; n < 9; n++) k[n] = fuzz_double(b);
}

/* A map from a quad (Heckbert's construction) or nine coefficients. */
static void fuzz_any_map(fuzz_bytes *b, aniso_map *m) {
  double screen[8], tex[8];
  aniso_map before;
  aniso_result r;
  int n;
  if (fuzz_u8(b) & 1) {
    fuzz_map(b, m);
    return;
  }
  for (n = 0; n < 8; n++) screen[n] = fuzz_double(b);
  for (n = 0; n < 8; n++) tex[n] = fuzz_double(b);
  memset(m, 0x5a, sizeof(*m));
  before = *m;
  r = aniso_map_from_quad(m, screen, tex);
  FUZZ_CHECK(r == ANISO_OK || r == ANISO_ERROR_DEGENERATE_QUAD || r == ANISO_ERROR_SINGULAR_MAP);
  if (r != ANISO_OK) {
    FUZZ_CHECK(memcmp(m, &before, sizeof(*m)) == 0);
    fuzz_map(b, m);
    return;
  }
  for (n = 0; n < 9; n++) FUZZ_CHECK(isfinite((&m->a)[n]));
}

/* ---- the cache: construction, update and every query ---- */

/* The paper's memory formulas, written out once more: values per row, per column,
   per pixel of each method. */
static size_t fuzz_expected_bytes(aniso_method method, aniso_precision precision, int w, int h) {
  static const unsigned kept[ANISO_METHOD_COUNT][3] = {{0, 0, 0}, {0, 0, 0}, {0, 0, 4},
                                                        {2, 2, 0}, {2, 2, 1}, {3, 3, 0}};
  const unsigned *k = kept[method];
  size_t values = k[0] * (size_t)h + k[1] * (size_t)w + k[2] * (size_t)w * (size_t)h;
  return values * (precision == ANISO_FLOAT ? 4u : 8u);
}

static int fuzz_size_ok(int w, int h) { return w >= 1 && h >= 1 && w <= ANISO_MAX_DIMENSION && h <= ANISO_MAX_DIMENSION; }

/* A valid ellipse has finite A, C >= 0 and F > 0; the invalid one is all zero. */
static int fuzz_ellipse_ok(double A, double B, double C, double F) {
  if (!isfinite(A) || !isfinite(B) || !isfinite(C) || !isfinite(F)) return 0;
  if (F > 0.0) return A >= 0.0 && C >= 0.0;
  return A == 0.0 && B == 0.0 && C == 0.0 && F == 0.0;
}

/* One span of row y from x0 in both precisions and pixel by pixel. */
static void fuzz_check_span(const aniso_cache *c, int y, int x0, int count) {
  aniso_ellipse *e = (aniso_ellipse *)malloc(sizeof(*e) * (size_t)(count > 0 ? count : 1));
  aniso_ellipse_d *d = (aniso_ellipse_d *)malloc(sizeof(*d) * (size_t)(count > 0 ? count : 1));
  int k;
  if (!e || !d) {
    free(e);
    free(d);
    return;
  }
  memset(e, 0x7f, sizeof(*e));
  memset(d, 0x7f, sizeof(*d));
  aniso_cache_ellipse_span(c, y, x0, count, e);
  aniso_cache_ellipse_span_d(c, y, x0, count, d);
  if (count <= 0) { /* writes nothing */
    FUZZ_CHECK(e[0].A == e[0].B && e[0].A > 1e38f);
    FUZZ_CHECK(d[0].A == d[0].B && d[0].A > 1e300);
  }
  for (k = 0; k < count; k++) {
    long long x = (long long)x0 + k;
    int inside = y >= c->y0 && (long long)y < (long long)c->y0 + c->h && x >= c->x0 && x < (long long)c->x0 + c->w;
    aniso_ellipse one;
    FUZZ_CHECK(fuzz_ellipse_ok((double)e[k].A, (double)e[k].B, (double)e[k].C, (double)e[k].F));
    FUZZ_CHECK(fuzz_ellipse_ok(d[k].A, d[k].B, d[k].C, d[k].F));
    if (!inside) FUZZ_CHECK(e[k].F == 0.0f && d[k].F == 0.0);
    if (c->precision == ANISO_FLOAT) { /* span_d widens the float values exactly */
      FUZZ_CHECK((double)e[k].A == d[k].A && (double)e[k].B == d[k].B && (double)e[k].C == d[k].C &&
                 (double)e[k].F == d[k].F);
    } else if (e[k].F > 0.0f) { /* span rounds the double values, or gives the invalid ellipse */
      FUZZ_CHECK(e[k].A == (float)d[k].A && e[k].B == (float)d[k].B && e[k].C == (float)d[k].C &&
                 e[k].F == (float)d[k].F);
    } else {
      FUZZ_CHECK(!(d[k].F > 0.0) || d[k].F < (double)FLT_MIN || d[k].A + d[k].C + d[k].F > (double)FLT_MAX * 0.99);
    }
    if (x >= INT_MIN && x <= INT_MAX && k < 64) { /* one pixel alone: the same bits */
      aniso_cache_ellipse(c, (int)x, y, &one);
      FUZZ_CHECK(memcmp(&one, &e[k], sizeof(one)) == 0);
    }
  }
  free(e);
  free(d);
}

/* base + offset, saturated to int. */
static int fuzz_near(int base, int offset) {
  long long v = (long long)base + offset;
  return v > INT_MAX ? INT_MAX : v < INT_MIN ? INT_MIN : (int)v;
}

static void fuzz_check_queries(fuzz_bytes *b, const aniso_cache *c) {
  int q, n = 1 + (int)(fuzz_u8(b) % 4);
  for (q = 0; q < n; q++) {
    unsigned how = fuzz_u8(b);
    int y = how & 1 ? fuzz_int(b) : fuzz_near(c->y0, fuzz_small_int(b) % 600);
    int x0 = how & 2 ? fuzz_int(b) : fuzz_near(c->x0, fuzz_small_int(b) % 600);
    int count = how & 4 ? -(int)(fuzz_u32(b) & 0x7fffffffu) : (int)(fuzz_u16(b) % FUZZ_MAX_SPAN);
    fuzz_check_span(c, y, x0, count);
  }
}

/* A size from the bytes: raw (any int, for the validation) or 1..512; a valid size
   whose cache would be large is folded back to 1..512. */
static void fuzz_size(fuzz_bytes *b, aniso_method method, aniso_precision precision, int *w, int *h) {
  if (fuzz_u8(b) & 1) {
    *w = fuzz_int(b);
    *h = fuzz_int(b);
  } else {
    *w = 1 + (int)(fuzz_u16(b) % 512);
    *h = 1 + (int)(fuzz_u16(b) % 512);
  }
  if (fuzz_size_ok(*w, *h) && (aniso_cache_bytes(method, precision, *w, *h) > FUZZ_MAX_BYTES ||
                               (long long)*w * *h > 1024 * 1024)) {
    *w = 1 + *w % 512;
    *h = 1 + *h % 512;
  }
}

static void fuzz_check_bytes(aniso_method method, aniso_precision precision, int w, int h) {
  size_t bytes = aniso_cache_bytes(method, precision, w, h);
  if ((int)method < 0 || (int)method >= ANISO_METHOD_COUNT || !fuzz_size_ok(w, h)) FUZZ_CHECK(bytes == 0);
  else FUZZ_CHECK(bytes == fuzz_expected_bytes(method, precision, w, h));
}

/* aniso_choose_method (the benchmarks section, where present), by its cost model:
   never a method over the budget, one that keeps nothing for a budget of 0, and
   ANISO_ACCELERATED for an invalid size. */
static void fuzz_check_choose(fuzz_bytes *b, aniso_precision precision, int w, int h) {
#ifdef ANISO_CHOOSE_MEASURE_MS
  unsigned how = fuzz_u8(b);
  size_t budget = how & 1 ? 0 : how & 2 ? (size_t)fuzz_u32(b) << (fuzz_u8(b) % 32) : (size_t)fuzz_u16(b);
  aniso_method m = aniso_choose_method(w, h, precision, budget, ANISO_CHOOSE_ESTIMATE);
  FUZZ_CHECK((int)m >= 0 && (int)m < ANISO_METHOD_COUNT);
  if (!fuzz_size_ok(w, h)) FUZZ_CHECK(m == ANISO_ACCELERATED);
  else FUZZ_CHECK(aniso_cache_bytes(m, precision, w, h) <= budget);
  if (budget == 0) FUZZ_CHECK(m == ANISO_CLASSIC || m == ANISO_ACCELERATED);
#else
  (void)b;
  (void)precision;
  (void)w;
  (void)h;
#endif
}

static int fuzz_map_cache(const uint8_t *data, size_t size) {
  fuzz_bytes b = {data, size, 0};
  aniso_method method = (aniso_method)(fuzz_u8(&b) % 8); /* 6 and 7 are no method */
  aniso_precision precision = (aniso_precision)(fuzz_u8(&b) & 1);
  aniso_cache cache, before;
  aniso_map map, next;
  aniso_result r;
  double u = 7.0, v = 7.0, px, py;
  int x0, y0, w, h, rows, columns;
  size_t pixels;

  fuzz_any_map(&b, &map);
  px = fuzz_double(&b);
  py = fuzz_double(&b);
  if (aniso_map_uv(&map, px, py, &u, &v)) FUZZ_CHECK(isfinite(u) && isfinite(v));
  else FUZZ_CHECK(u == 7.0 && v == 7.0);

  fuzz_size(&b, method, precision, &w, &h);
  fuzz_check_bytes(method, precision, w, h);
  x0 = fuzz_int(&b);
  y0 = fuzz_int(&b);
  fuzz_check_bytes(method, precision, x0, y0); /* raw sizes: no allocation */
  x0 = fuzz_u8(&b) & 1 ? fuzz_int(&b) : fuzz_small_int(&b);
  y0 = fuzz_u8(&b) & 1 ? fuzz_int(&b) : fuzz_small_int(&b);
  fuzz_check_choose(&b, precision, w, h);

  memset(&cache, 0xa5, sizeof(cache));
  before = cache;
  r = aniso_cache_init_rect(&cache, method, precision, &map, x0, y0, w, h);
  if (r != ANISO_OK) {
    FUZZ_CHECK(r == ANISO_ERROR_BAD_ENUM || r == ANISO_ERROR_BAD_SIZE || r == ANISO_ERROR_NOT_FINITE ||
               r == ANISO_ERROR_SINGULAR_MAP);
    FUZZ_CHECK(memcmp(&cache, &before, sizeof(cache)) == 0);
    return 0;
  }
  FUZZ_CHECK(fuzz_size_ok(w, h) && (int)method < ANISO_METHOD_COUNT);
  FUZZ_CHECK(aniso_cache_last_rebuild(&cache) != 0);
  fuzz_check_queries(&b, &cache);

  /* An update to another map and size: on failure the cache is exactly as it was. */
  fuzz_any_map(&b, &next);
  if (fuzz_u8(&b) & 1) next = map;
  fuzz_size(&b, method, precision, &w, &h);
  before = cache;
  r = aniso_cache_update(&cache, &next, w, h);
  if (r != ANISO_OK) {
    FUZZ_CHECK(r == ANISO_ERROR_BAD_SIZE || r == ANISO_ERROR_NOT_FINITE || r == ANISO_ERROR_SINGULAR_MAP);
    FUZZ_CHECK(memcmp(&cache, &before, sizeof(cache)) == 0);
  } else {
    aniso_cache_last_rebuild_counts(&cache, &rows, &columns, &pixels);
    FUZZ_CHECK(rows >= 0 && rows <= h && columns >= 0 && columns <= w && pixels <= (size_t)w * (size_t)h);
  }
  fuzz_check_queries(&b, &cache);

  /* The same map and size again does no work and changes no value. */
  {
    aniso_ellipse first[8], second[8];
    int y = cache.y0 + (int)(fuzz_u8(&b) % (unsigned)cache.h);
    aniso_cache_ellipse_span(&cache, y, cache.x0, 8, first);
    next = cache.map;
    r = aniso_cache_update(&cache, &next, cache.w, cache.h);
    FUZZ_CHECK(r == ANISO_OK && aniso_cache_last_rebuild(&cache) == 0);
    aniso_cache_ellipse_span(&cache, y, cache.x0, 8, second);
    FUZZ_CHECK(memcmp(first, second, sizeof(first)) == 0);
  }
  aniso_cache_free(&cache);
  aniso_cache_free(&cache); /* a freed cache may be freed again */
  FUZZ_CHECK(aniso_cache_update(&cache, &map, 1, 1) == ANISO_ERROR_NOT_INITIALIZED);
  return 0;
}

/* ---- the texture ---- */

#ifdef ANISO_MAX_ANISOTROPY /* the filters section is present */

/* Every level of a w x h pyramid: sides halve, rounded down, down to 1 x 1. */
static size_t fuzz_expected_texture_bytes(int w, int h, size_t texel_bytes) {
  size_t texels = 0;
  for (;;) {
    texels += (size_t)w * (size_t)h;
    if (w == 1 && h == 1) break;
    w = w > 1 ? w / 2 : 1;
    h = h > 1 ? h / 2 : 1;
  }
  return texels * texel_bytes + 4u * (256u + 1u + 256u);
}

/* The pixels an init reads: rows stride apart, filled from the input bytes. */
static void *fuzz_pixels(fuzz_bytes *b, size_t bytes) {
  unsigned char *p = (unsigned char *)malloc(bytes ? bytes : 1);
  size_t k, left = b->n - b->at;
  if (!p) return NULL;
  for (k = 0; k < bytes; k++) p[k] = left ? b->p[b->at + k % left] : (unsigned char)k;
  return p;
}

/* A texel at its centre through the nearest filter with a tiny ellipse. */
static void fuzz_texel(const aniso_texture *t, int w, int h, int i, int j, float out[4]) {
  aniso_sampler s;
  aniso_ellipse e = {1.0f, 0.0f, 1.0f, 1e-12f};
  aniso_sampler_default(&s);
  s.filter = ANISO_FILTER_NEAREST;
  aniso_sample(t, &s, (float)((i + 0.5) / w), (float)((j + 0.5) / h), &e, out);
}

static int fuzz_texture(const uint8_t *data, size_t size) {
  fuzz_bytes b = {data, size, 0};
  unsigned how = fuzz_u8(&b);
  int is_float = how & 1, srgb = (how & 2) != 0, w, h, stride, c;
  size_t elem = is_float ? sizeof(float) : 1u, row, bytes;
  aniso_texture t, before;
  aniso_result r, expect = ANISO_OK;
  void *pixels;

  if (how & 4) {
    w = fuzz_int(&b);
    h = fuzz_int(&b);
    stride = fuzz_int(&b);
  } else {
    w = 1 + (int)(fuzz_u8(&b) % 96);
    h = 1 + (int)(fuzz_u8(&b) % 96);
    stride = how & 8 ? 0 : 4 * w + (int)(fuzz_u8(&b) % 16) - 4;
  }
  if (fuzz_size_ok(w, h)) {
    FUZZ_CHECK(aniso_texture_rgba32f_bytes(w, h) == fuzz_expected_texture_bytes(w, h, 16u));
    FUZZ_CHECK(aniso_texture_storage_bytes(ANISO_STORAGE_RGBA16, w, h) == fuzz_expected_texture_bytes(w, h, 8u));
  } else {
    FUZZ_CHECK(aniso_texture_rgba32f_bytes(w, h) == 0 && aniso_texture_storage_bytes(ANISO_STORAGE_RGBA16, w, h) == 0);
  }
  /* Keep what a valid input reads small: fold a large size, then a large stride. */
  if (fuzz_size_ok(w, h) && (long long)w * h > 256 * 256) {
    w = 1 + w % 256;
    h = 1 + h % 256;
  }
  if (!fuzz_size_ok(w, h)) expect = ANISO_ERROR_BAD_SIZE;
  else if (stride < 0 || (stride > 0 && stride < 4 * w)) expect = ANISO_ERROR_BAD_STRIDE;
  if (expect == ANISO_OK && (size_t)stride * (size_t)h * elem > FUZZ_MAX_BYTES) stride = 4 * w + stride % 8;
  row = stride > 0 ? (size_t)stride : 4u * (size_t)w;
  bytes = expect == ANISO_OK ? ((size_t)(h - 1) * row + 4u * (size_t)w) * elem : 16u;
  pixels = fuzz_pixels(&b, bytes);
  if (!pixels) return 0;

  memset(&t, 0xa5, sizeof(t));
  before = t;
  r = is_float ? aniso_texture_init_rgba32f(&t, (const float *)pixels, w, h, stride)
               : aniso_texture_init_rgba8(&t, (const unsigned char *)pixels, w, h, stride, srgb);
  FUZZ_CHECK(r == expect);
  if (r != ANISO_OK) {
    FUZZ_CHECK(memcmp(&t, &before, sizeof(t)) == 0);
    free(pixels);
    return 0;
  }
  /* Level 0 holds each pixel, read at its stride, decoded: check a few. */
  for (c = 0; c < 6; c++) {
    int i = (int)(fuzz_u16(&b) % (unsigned)w), j = (int)(fuzz_u16(&b) % (unsigned)h), k;
    float got[4];
    fuzz_texel(&t, w, h, i, j, got);
    for (k = 0; k < 4; k++) {
      size_t at = (size_t)j * row + 4u * (size_t)i + (size_t)k;
      float want;
      if (is_float) {
        want = ((const float *)pixels)[at];
        if (!isfinite(want)) want = 0.0f;
      } else {
        unsigned char q = ((const unsigned char *)pixels)[at];
        want = srgb && k < 3 ? got[k] : (float)(q / 255.0); /* sRGB decoding: test_filters' job */
        if (srgb && k < 3) FUZZ_CHECK(got[k] >= 0.0f && got[k] <= 1.0f);
      }
      /* 8-bit sources are stored at 16 bits: q / 255 is 257 q / 65535, within float rounding;
         a float texture with huge texels is kept times 2^-k (unit 2^k), exact but for the
         values that become denormals there: within their quantum, 2^-149 times the unit */
      FUZZ_CHECK(is_float ? got[k] == want || fabsf(got[k] - want) <= ldexpf(1.0f, -149) * t.unit
                          : fabsf(got[k] - want) <= 2e-7f);
    }
  }
  FUZZ_CHECK(t.storage == (is_float ? ANISO_STORAGE_RGBA32F : ANISO_STORAGE_RGBA16));
  aniso_texture_free(&t);
  aniso_texture_free(&t);
  free(pixels);
  return 0;
}

/* ---- sampling and spans ---- */

/* The range of every channel over level 0; outputs must stay inside it. */
typedef struct fuzz_range { float lo[4], hi[4]; } fuzz_range;

static int fuzz_in_range(const fuzz_range *g, const float px[4]) {
  int k;
  for (k = 0; k < 4; k++) {
    float slack = 1e-5f * fmaxf(fabsf(g->lo[k]), fabsf(g->hi[k]));
    if (!isfinite(px[k]) || px[k] < g->lo[k] - slack || px[k] > g->hi[k] + slack) return 0;
  }
  return 1;
}

/* A small texture: 8-bit texels from the bytes, or floats of moderate size. */
static int fuzz_small_texture(fuzz_bytes *b, aniso_texture *t, fuzz_range *g) {
  int w = 1 + (int)(fuzz_u8(b) % 40), h = 1 + (int)(fuzz_u8(b) % 40), k, n = w * h * 4;
  float *px = (float *)malloc(sizeof(float) * (size_t)n);
  aniso_result r;
  if (!px) return 0;
  for (k = 0; k < 4; k++) {
    g->lo[k] = FLT_MAX;
    g->hi[k] = -FLT_MAX;
  }
  for (k = 0; k < n; k++) {
    px[k] = (float)fuzz_small_int(b) / 256.0f;
    if (px[k] < g->lo[k % 4]) g->lo[k % 4] = px[k];
    if (px[k] > g->hi[k % 4]) g->hi[k % 4] = px[k];
  }
  r = aniso_texture_init_rgba32f(t, px, w, h, 0);
  free(px);
  return r == ANISO_OK;
}

/* Sampler fields as raw bytes: any filter, wrap and anisotropy, garbage included. */
/* Any enums, lod fields and anisotropy; a border colour within the texels' range g
   (each channel its least or greatest), so that every result stays checkable. */
static void fuzz_sampler(fuzz_bytes *b, aniso_sampler *s, const fuzz_range *g) {
  int filter = fuzz_u8(b) & 1 ? fuzz_int(b) : (int)(fuzz_u8(b) % 6);
  int wu = fuzz_u8(b) & 1 ? fuzz_int(b) : (int)(fuzz_u8(b) % 4);
  int wv = fuzz_u8(b) & 1 ? fuzz_int(b) : (int)(fuzz_u8(b) % 4);
  int c;
  aniso_sampler_default(s);
  memcpy(&s->filter, &filter, sizeof(filter) < sizeof(s->filter) ? sizeof(filter) : sizeof(s->filter));
  memcpy(&s->wrap_u, &wu, sizeof(wu) < sizeof(s->wrap_u) ? sizeof(wu) : sizeof(s->wrap_u));
  memcpy(&s->wrap_v, &wv, sizeof(wv) < sizeof(s->wrap_v) ? sizeof(wv) : sizeof(s->wrap_v));
  s->max_anisotropy = fuzz_float(b);
  if (fuzz_u8(b) & 1) {
    s->lod_bias = fuzz_float(b);
    s->min_lod = fuzz_float(b);
    s->max_lod = fuzz_float(b);
  }
  for (c = 0; c < 4; c++) s->border[c] = fuzz_u8(b) & 1 ? g->hi[c] : g->lo[c];
}

/* An ellipse as raw floats, or from a Jacobian (the kind a cache gives). */
static void fuzz_ellipse(fuzz_bytes *b, aniso_ellipse *e) {
  if (fuzz_u8(b) & 1) {
    e->A = fuzz_float(b);
    e->B = fuzz_float(b);
    e->C = fuzz_float(b);
    e->F = fuzz_float(b);
  } else {
    double ux = fuzz_double(b), vx = fuzz_double(b), uy = fuzz_double(b), vy = fuzz_double(b), q = ux * vy - uy * vx;
    double v[4];
    int k;
    v[0] = vx * vx + vy * vy;
    v[1] = -2.0 * (ux * vx + uy * vy);
    v[2] = ux * ux + uy * uy;
    v[3] = q * q;
    for (k = 0; k < 4; k++) {
      if (!(fabs(v[k]) <= (double)FLT_MAX)) v[k] = 0.0;
      (&e->A)[k] = (float)v[k];
    }
  }
}

static int fuzz_sample(const uint8_t *data, size_t size) {
  fuzz_bytes b = {data, size, 0};
  aniso_texture t;
  aniso_sampler s;
  aniso_cache c;
  aniso_map map;
  aniso_method method;
  aniso_precision precision;
  fuzz_range g;
  int n, k, x0, y0, w, h;
  if (!fuzz_small_texture(&b, &t, &g)) return 0;
  for (n = 0; n < 4; n++) {
    aniso_ellipse e;
    float u, v, out[4];
    fuzz_sampler(&b, &s, &g);
    u = fuzz_float(&b);
    v = fuzz_float(&b);
    fuzz_ellipse(&b, &e);
    aniso_sample(&t, &s, u, v, &e, out);
    if (out[0] == 0.0f && out[1] == 0.0f && out[2] == 0.0f && out[3] == 0.0f) continue; /* transparent black */
    FUZZ_CHECK(isfinite(u) && isfinite(v) && e.F > 0.0f);
    FUZZ_CHECK(fuzz_in_range(&g, out));
  }
  /* A span straight from a cache over a small rectangle, in float and in bytes. */
  fuzz_any_map(&b, &map);
  fuzz_sampler(&b, &s, &g);
  method = (aniso_method)(fuzz_u8(&b) % ANISO_METHOD_COUNT);
  precision = (aniso_precision)(fuzz_u8(&b) & 1);
  x0 = fuzz_small_int(&b);
  y0 = fuzz_small_int(&b);
  w = 1 + (int)(fuzz_u8(&b) % 64);
  h = 1 + (int)(fuzz_u8(&b) % 64);
  if (aniso_cache_init_rect(&c, method, precision, &map, x0, y0, w, h) == ANISO_OK) {
    float rgba[4 * 80];
    unsigned char bytes[4 * 80];
    aniso_ellipse e[80];
    int y = y0 + (int)(fuzz_u8(&b) % (unsigned)h), count;
    x0 += (int)(fuzz_u8(&b) % 32) - 16;
    count = (int)(fuzz_u8(&b) % 81);
    for (k = 0; k < 4 * 80; k++) rgba[k] = -1e30f;
    memset(bytes, 0x33, sizeof(bytes));
    aniso_shade_span(&c, &t, &s, y, x0, count, rgba);
    aniso_shade_span_rgba8(&c, &t, &s, y, x0, count, bytes, (int)(fuzz_u8(&b) & 1));
    aniso_cache_ellipse_span(&c, y, x0, 80, e);
    for (k = 0; k < 80; k++) {
      int touched = rgba[4 * k] != -1e30f;
      if (k >= count || !(e[k].F > 0.0f)) { /* no footprint, or beyond the span: untouched */
        FUZZ_CHECK(!touched && bytes[4 * k] == 0x33 && bytes[4 * k + 3] == 0x33);
      } else if (touched) {
        FUZZ_CHECK(fuzz_in_range(&g, rgba + 4 * k));
      }
    }
    aniso_cache_free(&c);
  }
  aniso_texture_free(&t);
  return 0;
}

/* ---- a mesh's entry points: triangle maps, a caller's derivatives, sample_n, mip chains ---- */

static void fuzz_check_triangle(fuzz_bytes *b) {
  double xy[6], iw[3], uv[6], u, v;
  aniso_map m, before;
  aniso_result r;
  int k, finite = 1, behind = 0;
  for (k = 0; k < 6; k++) xy[k] = fuzz_double(b);
  for (k = 0; k < 3; k++) iw[k] = fuzz_double(b);
  for (k = 0; k < 6; k++) uv[k] = fuzz_double(b);
  for (k = 0; k < 6; k++) finite &= isfinite(xy[k]) && isfinite(uv[k]) && isfinite(iw[k / 2]);
  for (k = 0; k < 3; k++) behind |= !(iw[k] > 0.0);
  memset(&m, 0x5a, sizeof(m));
  before = m;
  r = aniso_map_from_triangle(&m, xy, iw, uv);
  if (!finite) FUZZ_CHECK(r == ANISO_ERROR_NOT_FINITE);
  else if (behind) FUZZ_CHECK(r == ANISO_ERROR_BEHIND_CAMERA);
  else FUZZ_CHECK(r == ANISO_OK || r == ANISO_ERROR_DEGENERATE_QUAD || r == ANISO_ERROR_NOT_FINITE);
  if (r != ANISO_OK) {
    FUZZ_CHECK(memcmp(&m, &before, sizeof(m)) == 0);
    return;
  }
  for (k = 0; k < 9; k++) FUZZ_CHECK(isfinite((&m.a)[k]));
  if (aniso_map_uv(&m, (xy[0] + xy[2] + xy[4]) / 3.0, (xy[1] + xy[3] + xy[5]) / 3.0, &u, &v))
    FUZZ_CHECK(isfinite(u) && isfinite(v));
}

/* aniso_ellipse_from_derivatives of four fuzzed floats (read one per statement). */
static void fuzz_derivatives_ellipse(fuzz_bytes *b, aniso_ellipse *e) {
  float d[4];
  int k;
  for (k = 0; k < 4; k++) d[k] = fuzz_float(b);
  aniso_ellipse_from_derivatives(d[0], d[1], d[2], d[3], e);
}

/* n pixels through aniso_sample_n and one by one through aniso_sample: drawn pixels
   in range, the others (and those past n) untouched where aniso_sample gives black. */
static void fuzz_check_sample_n(fuzz_bytes *b, const aniso_texture *t, const fuzz_range *g) {
  float u[80], v[80], out[4 * 81], ref[4];
  aniso_ellipse e[80];
  aniso_sampler s;
  int n = (int)(fuzz_u8(b) % 81), k;
  fuzz_sampler(b, &s, g);
  for (k = 0; k < n; k++) {
    u[k] = fuzz_u8(b) & 1 ? fuzz_float(b) : (float)(fuzz_small_int(b) / 4096.0);
    v[k] = fuzz_u8(b) & 1 ? fuzz_float(b) : (float)(fuzz_small_int(b) / 4096.0);
    if (fuzz_u8(b) & 1) fuzz_ellipse(b, &e[k]);
    else fuzz_derivatives_ellipse(b, &e[k]);
  }
  for (k = 0; k < 4 * 81; k++) out[k] = -1e30f;
  aniso_sample_n(t, &s, n, u, v, e, out);
  for (k = 0; k < 81; k++) {
    int touched = out[4 * k] != -1e30f || out[4 * k + 3] != -1e30f;
    if (k >= n) {
      FUZZ_CHECK(!touched);
      continue;
    }
    aniso_sample(t, &s, u[k], v[k], &e[k], ref);
    if (touched) FUZZ_CHECK(fuzz_in_range(g, out + 4 * k));
    else FUZZ_CHECK(ref[0] == 0.0f && ref[1] == 0.0f && ref[2] == 0.0f && ref[3] == 0.0f);
  }
}

/* A caller's chain of float levels, sizes and length steered (mostly right): the
   expected result, unchanged on failure, each level's texel (0, 0) as given. */
static void fuzz_check_mips(fuzz_bytes *b) {
  aniso_mip_level chain[12];
  float *px[12];
  aniso_texture t, before;
  aniso_result r;
  int w = 1 + (int)(fuzz_u8(b) % 40), h = 1 + (int)(fuzz_u8(b) % 40), n, count, k, ok = 1, breaks;
  unsigned bend = fuzz_u8(b);
  count = test_mip_chain_sizes(chain, 12, w, h, NULL); /* the right chain, then one size or the length bent on request */
  n = count - 1;
  breaks = (int)(bend % 4);
  if (breaks == 1) count += (int)(fuzz_u8(b) % 3) - 1;         /* one short, right, one long */
  if (count > 12) count = 12;
  if (breaks == 2) chain[fuzz_u8(b) % (unsigned)(n + 1)].w += 1; /* one wrong width */
  for (k = n + 1; k < count; k++) chain[k] = chain[n];
  for (k = 0; k < count; k++) {
    size_t texels = 4 * (size_t)chain[k].w * (size_t)chain[k].h, j;
    px[k] = (float *)malloc(sizeof(float) * texels);
    if (!px[k]) ok = 0;
    for (j = 0; px[k] && j < texels; j++) px[k][j] = (float)fuzz_small_int(b) / 256.0f;
    chain[k].pixels = px[k];
  }
  if (ok) {
    int right = count >= 1 && chain[count - 1].w == 1 && chain[count - 1].h == 1; /* each level half the last */
    for (k = 1; k < count && right; k++)
      right = chain[k].w == (chain[k - 1].w > 1 ? chain[k - 1].w / 2 : 1) &&
              chain[k].h == (chain[k - 1].h > 1 ? chain[k - 1].h / 2 : 1) && (chain[k - 1].w > 1 || chain[k - 1].h > 1);
    memset(&t, 0xa5, sizeof(t));
    before = t;
    r = fuzz_u8(b) & 1 ? aniso_texture_init_rgba32f_mips_with(&t, chain, count, NULL)
                       : aniso_texture_init_rgba8_mips_with(&t, chain, count, (int)(fuzz_u8(b) & 1), NULL);
    FUZZ_CHECK(right ? r == ANISO_OK : r == ANISO_ERROR_BAD_SIZE);
    if (r == ANISO_OK) {
      FUZZ_CHECK(t.levels == count);
      for (k = 0; k < count && t.storage == ANISO_STORAGE_RGBA32F; k++) FUZZ_CHECK(t.level[k].texels[0] == px[k][0]);
      aniso_texture_free(&t);
    } else {
      FUZZ_CHECK(memcmp(&t, &before, sizeof(t)) == 0);
    }
  }
  for (k = 0; k < count; k++) free(px[k]);
}

static int fuzz_mesh(const uint8_t *data, size_t size) {
  fuzz_bytes b = {data, size, 0};
  aniso_texture t;
  fuzz_range g;
  aniso_ellipse e;
  int k;
  for (k = 0; k < 3; k++) fuzz_check_triangle(&b);
  for (k = 0; k < 4; k++) {
    fuzz_derivatives_ellipse(&b, &e);
    FUZZ_CHECK(fuzz_ellipse_ok((double)e.A, (double)e.B, (double)e.C, (double)e.F));
  }
  if (fuzz_small_texture(&b, &t, &g)) {
    fuzz_check_sample_n(&b, &t, &g);
    aniso_texture_free(&t);
  }
  fuzz_check_mips(&b);
  return 0;
}

#endif /* ANISO_MAX_ANISOTROPY */

/* ---- the examples' PPM reader ---- */

static int fuzz_ppm(const uint8_t *data, size_t size) {
  ppm_image img;
  ppm_result r = ppm_parse(data, size, &img);
  if (r == PPM_OK) {
    FUZZ_CHECK(img.w >= 1 && img.h >= 1 && img.rgba != NULL);
    FUZZ_CHECK((img.channels == 1 || img.channels == 3) && img.maxval >= 1 && img.maxval <= 65535);
    FUZZ_CHECK(img.rgba[4 * ((size_t)img.w * (size_t)img.h - 1) + 3] == 255);
    /* the raster was in the input: at least one byte per sample */
    FUZZ_CHECK((size_t)img.w * (size_t)img.h * (size_t)img.channels <= size);
  } else {
    FUZZ_CHECK(img.rgba == NULL && img.w == 0 && img.h == 0);
  }
  ppm_free(&img);
  return 0;
}

#endif

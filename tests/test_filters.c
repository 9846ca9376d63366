/* The texture, its pyramid, the wrap modes, the five filters and the span functions,
   each checked against values computed another way. */
/* the implementation: tests/aniso_impl.c, linked (one object per configuration) */
#include "aniso_cache.h"
#include "test.h"
#include "mip_chain.h"
#include <math.h>
#include <stdlib.h>
#include <string.h>

#define TEST_RANDOM_SEED 2463534242u
#include "test_random.h"

/* The ellipse of the Jacobian [ux uy; vx vy] (normalized units): the core's formula. */
static aniso_ellipse ellipse_of(double ux, double uy, double vx, double vy) {
  aniso_ellipse e;
  double det = ux * vy - uy * vx;
  e.A = (float)(vx * vx + vy * vy);
  e.B = (float)(-2.0 * (ux * vx + uy * vy));
  e.C = (float)(ux * ux + uy * uy);
  e.F = (float)(det * det);
  return e;
}

/* A circle of radius r texels of a w x h texture. */
static aniso_ellipse circle(double r, int w, int h) { return ellipse_of(r / w, 0.0, 0.0, r / h); }

/* An ellipse with semi-axes major, minor (texels) along the angle theta (texel space). */
static aniso_ellipse oriented(double major, double minor, double theta, int w, int h) {
  double c = cos(theta), s = sin(theta);
  return ellipse_of(major * c / w, -minor * s / w, major * s / h, minor * c / h);
}

static void sampler(aniso_sampler *s, aniso_filter f, aniso_wrap wu, aniso_wrap wv, float aniso) {
  aniso_sampler_default(s);
  s->filter = f;
  s->wrap_u = wu;
  s->wrap_v = wv;
  s->max_anisotropy = aniso;
}

/* Channel k (4 * texel + channel) of level l, in linear units, whatever the storage. */
static double texel_value(const aniso_texture *t, int l, size_t k) {
  if (t->storage == ANISO_STORAGE_RGBA16) return t->level[l].texels16[k] / 65535.0;
  return (double)t->level[l].texels[k];
}

static size_t texels_of(int w, int h) { /* over every level */
  size_t n = 0;
  for (;;) {
    n += (size_t)w * (size_t)h;
    if (w == 1 && h == 1) return n;
    w = w > 1 ? w / 2 : 1;
    h = h > 1 ? h / 2 : 1;
  }
}

static double level_mean(const aniso_texture *t, int l, int c) {
  double sum = 0;
  size_t k, n = (size_t)t->level[l].w * (size_t)t->level[l].h;
  for (k = 0; k < n; k++) sum += texel_value(t, l, 4 * k + (size_t)c);
  return sum / (double)n;
}

/* ---- texture and pyramid --------------------------------------------------------- */

static void test_init_errors(void) {
  unsigned char px[64 * 4];
  aniso_texture t, before;
  int k;
  memset(px, 7, sizeof px);
  memset(&t, 0x5a, sizeof t);
  before = t;
  CHECK(aniso_texture_init_rgba8(NULL, px, 4, 4, 0, 0) == ANISO_ERROR_NULL_POINTER);
  CHECK(aniso_texture_init_rgba8(&t, NULL, 4, 4, 0, 0) == ANISO_ERROR_NULL_POINTER);
  CHECK(aniso_texture_init_rgba8(&t, NULL, 0, 0, 0, 0) == ANISO_ERROR_NULL_POINTER);
  CHECK(aniso_texture_init_rgba8(&t, px, 0, 4, 0, 0) == ANISO_ERROR_BAD_SIZE);
  CHECK(aniso_texture_init_rgba8(&t, px, 4, -1, 0, 0) == ANISO_ERROR_BAD_SIZE);
  CHECK(aniso_texture_init_rgba8(&t, px, ANISO_MAX_DIMENSION + 1, 1, 0, 0) == ANISO_ERROR_BAD_SIZE);
  CHECK(aniso_texture_init_rgba8(&t, px, 1, ANISO_MAX_DIMENSION + 1, 0, 0) == ANISO_ERROR_BAD_SIZE);
  CHECK(aniso_texture_init_rgba8(&t, px, 4, 4, 15, 0) == ANISO_ERROR_BAD_STRIDE);
  CHECK(aniso_texture_init_rgba8(&t, px, 4, 4, -16, 0) == ANISO_ERROR_BAD_STRIDE);
  CHECK(aniso_texture_init_rgba32f(NULL, (const float *)NULL, 4, 4, 0) == ANISO_ERROR_NULL_POINTER);
  CHECK(aniso_texture_init_rgba32f(&t, (const float *)(const void *)px, -3, 4, 0) == ANISO_ERROR_BAD_SIZE);
  CHECK(aniso_texture_init_rgba32f(&t, (const float *)(const void *)px, 2, 2, 7) == ANISO_ERROR_BAD_STRIDE);
  CHECK_MSG(memcmp(&t, &before, sizeof t) == 0, "a failed init changed the texture");
  CHECK(aniso_texture_rgba32f_bytes(0, 5) == 0);
  CHECK(aniso_texture_rgba32f_bytes(5, ANISO_MAX_DIMENSION + 1) == 0);
  CHECK(aniso_texture_storage_bytes(ANISO_STORAGE_RGBA16, 0, 5) == 0);
  for (k = -1; k <= 4; k += 5) CHECK(aniso_texture_storage_bytes((aniso_storage)k, 5, 5) == 0); /* -1 and 4 */
  CHECK(strcmp(aniso_result_string(ANISO_ERROR_BAD_STRIDE), aniso_result_string(ANISO_OK)) != 0);
  aniso_texture_free(NULL);
}

/* The byte count the header states: 16 (float) or 8 (16-bit) per texel of each level
   (sides halved, rounded down, to 1 x 1) plus 2052, and that it is what the texture
   holds; every level's mean is level 0's, to the storage's rounding. */
static void test_bytes_and_levels(void) {
  static const int sizes[][2] = {{1, 1}, {1, 9}, {5, 3}, {7, 9}, {64, 64}, {33, 17}, {100, 1}, {640, 480}};
  size_t k;
  /* the figures the header gives for 1024 x 1024 (the bound: 11.6 MB for RGBA16) */
  CHECK(aniso_texture_storage_bytes(ANISO_STORAGE_RGBA32F, 1024, 1024) == 22371668u);
  CHECK(aniso_texture_rgba32f_bytes(1024, 1024) == 22371668u);
  CHECK(aniso_texture_storage_bytes(ANISO_STORAGE_RGBA16, 1024, 1024) == 11186860u);
  for (k = 0; k < sizeof sizes / sizeof sizes[0]; k++) {
    int w = sizes[k][0], h = sizes[k][1], lw = w, lh = h, levels = 0, l, i;
    size_t texels = 0;
    float *px = random_pixels(w, h, 0.0, 1.0);
    unsigned char *bytes = (unsigned char *)malloc((size_t)w * (size_t)h * 4);
    aniso_texture t;
    for (i = 0; i < w * h * 4; i++) bytes[i] = (unsigned char)(255.0f * px[i] + 0.5f);
    CHECK_MSG(aniso_texture_storage_bytes(ANISO_STORAGE_RGBA16, w, h) == 8 * texels_of(w, h) + 2052, "%dx%d", w, h);
    CHECK(aniso_texture_init_rgba8(&t, bytes, w, h, 0, 1) == ANISO_OK);
    CHECK(t.storage == ANISO_STORAGE_RGBA16 && t.bytes == aniso_texture_storage_bytes(ANISO_STORAGE_RGBA16, w, h));
    for (l = 1; l < t.levels; l++) {
      int c;
      for (c = 0; c < 4; c++) { /* each level rounds to the nearest 1/65535 once more */
        double m0 = level_mean(&t, 0, c), ml = level_mean(&t, l, c);
        CHECK_MSG(fabs(ml - m0) <= l * 0.5 / 65535.0 + 1e-9, "16-bit %dx%d level %d channel %d: mean %.9f, level 0 %.9f",
                  w, h, l, c, ml, m0);
      }
    }
    aniso_texture_free(&t);
    free(bytes);
    for (;;) {
      texels += (size_t)lw * (size_t)lh;
      levels++;
      if (lw == 1 && lh == 1) break;
      lw = lw > 1 ? lw / 2 : 1;
      lh = lh > 1 ? lh / 2 : 1;
    }
    CHECK_MSG(aniso_texture_rgba32f_bytes(w, h) == 16 * texels + 2052, "%dx%d: %lu bytes", w, h,
              (unsigned long)aniso_texture_rgba32f_bytes(w, h));
    CHECK(aniso_texture_init_rgba32f(&t, px, w, h, 0) == ANISO_OK);
    CHECK(t.storage == ANISO_STORAGE_RGBA32F && t.bytes == aniso_texture_rgba32f_bytes(w, h) && t.levels == levels);
    CHECK(t.level[levels - 1].w == 1 && t.level[levels - 1].h == 1);
    /* every level's mean is level 0's, to float rounding */
    for (l = 1; l < t.levels; l++) {
      int c;
      for (c = 0; c < 4; c++) {
        double m0 = level_mean(&t, 0, c), ml = level_mean(&t, l, c);
        CHECK_MSG(fabs(ml - m0) <= 2e-7 * fabs(m0) + 1e-9, "%dx%d level %d channel %d: mean %.9f, level 0 %.9f", w,
                  h, l, c, ml, m0);
      }
    }
    aniso_texture_free(&t);
    CHECK(t.memory == NULL && t.levels == 0);
    aniso_texture_free(&t); /* twice is fine */
    free(px);
  }
}

/* An odd width halves by area: 5 -> 2 weighs the texels 0.4 0.4 0.2 and 0.2 0.4 0.4. */
static void test_odd_downsample(void) {
  float px[5 * 4];
  aniso_texture t;
  int i, c;
  for (i = 0; i < 5; i++)
    for (c = 0; c < 4; c++) px[i * 4 + c] = (float)(i * i + c);
  CHECK(aniso_texture_init_rgba32f(&t, px, 5, 1, 0) == ANISO_OK);
  CHECK(t.levels == 3 && t.level[1].w == 2 && t.level[2].w == 1);
  for (c = 0; c < 4; c++) {
    double a = 0.4 * (0 + c) + 0.4 * (1 + c) + 0.2 * (4 + c), b = 0.2 * (4 + c) + 0.4 * (9 + c) + 0.4 * (16 + c);
    CHECK(fabs((double)t.level[1].texels[c] - a) < 1e-5 && fabs((double)t.level[1].texels[4 + c] - b) < 1e-5);
    CHECK(fabs((double)t.level[2].texels[c] - (a + b) / 2) < 1e-5);
  }
  aniso_texture_free(&t);
}

static void test_strides_and_decoding(void) {
  unsigned char packed[3 * 2 * 4], padded[2 * 20];
  float fpacked[3 * 2 * 4], fpadded[2 * 15];
  aniso_texture a, b;
  int k, y;
  for (k = 0; k < 24; k++) packed[k] = (unsigned char)(k * 11);
  memset(padded, 0xEE, sizeof padded);
  for (y = 0; y < 2; y++) memcpy(padded + y * 20, packed + y * 12, 12);
  CHECK(aniso_texture_init_rgba8(&a, packed, 3, 2, 0, 1) == ANISO_OK);
  CHECK(aniso_texture_init_rgba8(&b, padded, 3, 2, 20, 1) == ANISO_OK);
  CHECK(memcmp(a.memory, b.memory, a.bytes) == 0);
  /* sRGB decode of colour, alpha linear */
  for (k = 0; k < 24; k++) {
    double c = packed[k] / 255.0;
    double want = (k % 4 == 3) ? c : c <= 0.04045 ? c / 12.92 : pow((c + 0.055) / 1.055, 2.4);
    CHECK_MSG(fabs(texel_value(&a, 0, (size_t)k) - want) <= 0.5 / 65535.0, "byte %d: %f, want %f", packed[k],
              texel_value(&a, 0, (size_t)k), want);
  }
  aniso_texture_free(&a);
  aniso_texture_free(&b);
  CHECK(aniso_texture_init_rgba8(&a, packed, 3, 2, 12, 0) == ANISO_OK);
  for (k = 0; k < 24; k++) CHECK(a.level[0].texels16[k] == 257 * packed[k]); /* k / 255 exactly */
  aniso_texture_free(&a);
  /* float: strides in floats, non-finite texels stored as 0 */
  for (k = 0; k < 24; k++) fpacked[k] = (float)k * 0.25f;
  fpacked[5] = (float)NAN;
  fpacked[6] = (float)INFINITY;
  for (y = 0; y < 2; y++) memcpy(fpadded + y * 15, fpacked + y * 12, 12 * sizeof(float));
  CHECK(aniso_texture_init_rgba32f(&a, fpacked, 3, 2, 0) == ANISO_OK);
  CHECK(aniso_texture_init_rgba32f(&b, fpadded, 3, 2, 15) == ANISO_OK);
  CHECK(memcmp(a.memory, b.memory, a.bytes) == 0);
  CHECK(a.level[0].texels[5] == 0.0f && a.level[0].texels[6] == 0.0f && a.level[0].texels[7] == 1.75f);
  aniso_texture_free(&a);
  aniso_texture_free(&b);
}

/* ---- wrap modes, texel by texel ------------------------------------------------------ */

static int expect_wrap(int i, int n, aniso_wrap mode) {
  int period = i >= 0 ? i / n : -((-i + n - 1) / n), k = i - period * n;
  if (mode == ANISO_WRAP_CLAMP) return i < 0 ? 0 : i >= n ? n - 1 : i;
  if (mode == ANISO_WRAP_MIRROR) return (period % 2 == 0) ? k : n - 1 - k;
  return k;
}

static void test_wrap_modes(void) {
  const int w = 5, h = 3;
  float px[5 * 3 * 4];
  aniso_texture t;
  aniso_sampler s;
  aniso_ellipse tiny = circle(0.01, w, h);
  int i, j, c, mu, mv;
  for (j = 0; j < h; j++)
    for (i = 0; i < w; i++)
      for (c = 0; c < 4; c++) px[(j * w + i) * 4 + c] = (float)(i + 10 * j + 100 * c);
  CHECK(aniso_texture_init_rgba32f(&t, px, w, h, 0) == ANISO_OK);
  for (mu = 0; mu < 3; mu++)
    for (mv = 0; mv < 3; mv++) {
      int bad = 0;
      for (j = -7; j <= 7; j++)
        for (i = -12; i <= 12; i++) {
          float out[4], bl[4];
          int ei = expect_wrap(i, w, (aniso_wrap)mu), ej = expect_wrap(j, h, (aniso_wrap)mv);
          int ei1 = expect_wrap(i + 1, w, (aniso_wrap)mu);
          double want;
          sampler(&s, ANISO_FILTER_NEAREST, (aniso_wrap)mu, (aniso_wrap)mv, 1.0f);
          aniso_sample(&t, &s, (float)((i + 0.5) / w), (float)((j + 0.5) / h), &tiny, out);
          for (c = 0; c < 4; c++) bad += out[c] != px[(ej * w + ei) * 4 + c];
          /* bilinear halfway between texel i and i + 1 of row j */
          sampler(&s, ANISO_FILTER_BILINEAR, (aniso_wrap)mu, (aniso_wrap)mv, 1.0f);
          aniso_sample(&t, &s, (float)((i + 1.0) / w), (float)((j + 0.5) / h), &tiny, bl);
          for (c = 0; c < 4; c++) {
            want = 0.5 * ((double)px[(ej * w + ei) * 4 + c] + (double)px[(ej * w + ei1) * 4 + c]);
            bad += fabs((double)bl[c] - want) > 1e-4;
          }
        }
      CHECK_MSG(bad == 0, "wrap u %d v %d: %d texels wrong", mu, mv, bad);
    }
  aniso_texture_free(&t);
}

/* Every filter honours the modes: repeat is periodic, mirror is symmetric about 0
   (the ellipse mirrored with it), clamp far outside sees only the edge column. */
static void test_wrap_filters(void) {
  const int w = 12, h = 10;
  float *px = random_pixels(w, h, 0.0, 1.0);
  aniso_texture t;
  aniso_sampler s;
  int f, k, c, i, j;
  aniso_ellipse e = oriented(6.0, 1.5, 0.7, w, h), m = e;
  m.B = -e.B;
  CHECK(aniso_texture_init_rgba32f(&t, px, w, h, 0) == ANISO_OK);
  for (f = ANISO_FILTER_NEAREST; f <= ANISO_FILTER_EWA_FAST; f++)
    for (k = 0; k < 20; k++) {
      float a[4], b[4];
      float u = (float)(rnd() * 2 - 0.5), v = (float)(rnd() * 2 - 0.5);
      sampler(&s, (aniso_filter)f, ANISO_WRAP_REPEAT, ANISO_WRAP_REPEAT, 16.0f);
      aniso_sample(&t, &s, u, v, &e, a);
      aniso_sample(&t, &s, u + 3.0f, v - 2.0f, &e, b);
      for (c = 0; c < 4; c++) CHECK_MSG(fabs((double)a[c] - (double)b[c]) < 1e-5, "repeat, filter %d", f);
      sampler(&s, (aniso_filter)f, ANISO_WRAP_MIRROR, ANISO_WRAP_REPEAT, 16.0f);
      aniso_sample(&t, &s, u, v, &e, a);
      aniso_sample(&t, &s, -u, v, &m, b);
      if (f != ANISO_FILTER_NEAREST) /* nearest rounds ties one way */
        for (c = 0; c < 4; c++)
          CHECK_MSG(fabs((double)a[c] - (double)b[c]) < 1e-4, "mirror, filter %d: %f %f", f, (double)a[c],
                    (double)b[c]);
    }
  /* clamp: the last four columns a colour of their own (so also the last column of
     levels 1 and 2), read from far to the right */
  for (i = 0; i < h; i++)
    for (j = w - 4; j < w; j++)
      for (c = 0; c < 4; c++) px[(i * w + j) * 4 + c] = (float)(2 + c);
  aniso_texture_free(&t);
  CHECK(aniso_texture_init_rgba32f(&t, px, w, h, 0) == ANISO_OK);
  for (f = ANISO_FILTER_NEAREST; f <= ANISO_FILTER_EWA_FAST; f++) {
    float out[4];
    aniso_ellipse small = oriented(3.0, 1.0, 0.3, w, h);
    float far[3] = {2.5f, 40.25f, 3.0e6f};
    for (k = 0; k < 3; k++) {
      sampler(&s, (aniso_filter)f, ANISO_WRAP_CLAMP, ANISO_WRAP_CLAMP, 16.0f);
      aniso_sample(&t, &s, far[k], 0.4f, &small, out);
      for (c = 0; c < 4; c++)
        CHECK_MSG(fabs((double)out[c] - (2.0 + c)) < 1e-5, "clamp, filter %d, u %g: %f", f, (double)far[k],
                  (double)out[c]);
    }
  }
  aniso_texture_free(&t);
  free(px);
}

/* ---- the filters ------------------------------------------------------------------- */

/* A constant texture gives the constant for every filter, wrap and ellipse. */
static void test_constant(void) {
  const int w = 37, h = 23;
  float *px = (float *)malloc(sizeof(float) * 4 * 37 * 23);
  const float value[4] = {0.3f, 0.71f, 1234.5f, 1e-3f};
  aniso_texture t;
  aniso_sampler s;
  int k, f, wrap, c, bad = 0;
  for (k = 0; k < w * h * 4; k++) px[k] = value[k % 4];
  CHECK(aniso_texture_init_rgba32f(&t, px, w, h, 0) == ANISO_OK);
  for (k = 0; k < 400; k++) {
    double major = pow(10.0, rnd() * 8 - 3), ratio = pow(10.0, rnd() * 6 * rnd());
    aniso_ellipse e = oriented(major, major / ratio, rnd() * 6.3, w, h);
    float u = (float)((rnd() - 0.5) * (k % 4 == 0 ? 2e6 : 4)), v = (float)((rnd() - 0.5) * 4);
    for (f = ANISO_FILTER_NEAREST; f <= ANISO_FILTER_EWA_FAST; f++)
      for (wrap = 0; wrap < 3; wrap++) {
        float out[4];
        sampler(&s, (aniso_filter)f, (aniso_wrap)wrap, (aniso_wrap)((wrap + k) % 3), (float)(1 + k % 64));
        aniso_sample(&t, &s, u, v, &e, out);
        for (c = 0; c < 4; c++)
          if (!(fabs((double)out[c] - (double)value[c]) <= 1e-5 * (double)value[c])) {
            if (bad++ < 5)
              fprintf(stderr, "constant: filter %d wrap %d major %g ratio %g: %g, want %g\n", f, wrap, major, ratio,
                      (double)out[c], (double)value[c]);
          }
      }
  }
  CHECK_MSG(bad == 0, "%d constant-texture outputs off", bad);
  aniso_texture_free(&t);
  free(px);
}

/* Every output lies within the range of the texels. */
static void test_range(void) {
  const int w = 64, h = 48;
  float *px = random_pixels(w, h, 0.2, 0.8);
  aniso_texture t;
  aniso_sampler s;
  float lo[4] = {1, 1, 1, 1}, hi[4] = {0, 0, 0, 0};
  int k, f, c, bad = 0;
  for (k = 0; k < w * h * 4; k++) {
    if (px[k] < lo[k % 4]) lo[k % 4] = px[k];
    if (px[k] > hi[k % 4]) hi[k % 4] = px[k];
  }
  CHECK(aniso_texture_init_rgba32f(&t, px, w, h, 0) == ANISO_OK);
  for (k = 0; k < 3000; k++) {
    double major = pow(10.0, rnd() * 5 - 2), ratio = pow(10.0, rnd() * 3);
    aniso_ellipse e = oriented(major, major / ratio, rnd() * 6.3, w, h);
    float out[4];
    f = k % 5;
    sampler(&s, (aniso_filter)f, (aniso_wrap)(k % 3), (aniso_wrap)((k / 3) % 3), (float)(rnd() * 70));
    aniso_sample(&t, &s, (float)(rnd() * 3 - 1), (float)(rnd() * 3 - 1), &e, out);
    for (c = 0; c < 4; c++) bad += !(out[c] >= lo[c] * (1 - 1e-6f) && out[c] <= hi[c] * (1 + 1e-6f));
  }
  CHECK_MSG(bad == 0, "%d outputs outside the texels' range", bad);
  aniso_texture_free(&t);
  free(px);
}

/* Bilinear against the formula in double. */
static void test_bilinear_value(void) {
  const int w = 8, h = 6;
  float *px = random_pixels(w, h, 0.0, 1.0);
  aniso_texture t;
  aniso_sampler s;
  aniso_ellipse e = circle(0.2, w, h);
  int k, c;
  CHECK(aniso_texture_init_rgba32f(&t, px, w, h, 0) == ANISO_OK);
  sampler(&s, ANISO_FILTER_BILINEAR, ANISO_WRAP_REPEAT, ANISO_WRAP_REPEAT, 1.0f);
  for (k = 0; k < 50; k++) {
    double si = 0.5 + rnd() * (w - 2), sj = 0.5 + rnd() * (h - 2); /* texel space, inside */
    int i = (int)floor(si), j = (int)floor(sj);
    double a = si - i, b = sj - j;
    float out[4];
    aniso_sample(&t, &s, (float)((si + 0.5) / w), (float)((sj + 0.5) / h), &e, out);
    for (c = 0; c < 4; c++) {
      double want = (1 - b) * ((1 - a) * (double)px[(j * w + i) * 4 + c] + a * (double)px[(j * w + i + 1) * 4 + c]) +
                    b * ((1 - a) * (double)px[((j + 1) * w + i) * 4 + c] + a * (double)px[((j + 1) * w + i + 1) * 4 + c]);
      CHECK(fabs((double)out[c] - want) < 1e-5);
    }
  }
  aniso_texture_free(&t);
  free(px);
}

/* Trilinear at a radius of exactly 2^k texels is bilinear on level k: checked against
   a texture made of level k alone. Half way between, the two levels blend 50/50. */
static void test_trilinear_levels(void) {
  const int w = 64, h = 64;
  float *px = random_pixels(w, h, 0.0, 1.0);
  aniso_texture t, lk, lk1;
  aniso_sampler s, bil;
  int k, c, n;
  CHECK(aniso_texture_init_rgba32f(&t, px, w, h, 0) == ANISO_OK);
  sampler(&s, ANISO_FILTER_TRILINEAR, ANISO_WRAP_REPEAT, ANISO_WRAP_REPEAT, 1.0f);
  sampler(&bil, ANISO_FILTER_BILINEAR, ANISO_WRAP_REPEAT, ANISO_WRAP_REPEAT, 1.0f);
  for (k = 1; k < 5; k++) {
    aniso_ellipse at = circle(pow(2.0, k), w, h), half = circle(pow(2.0, k + 0.5), w, h), small = circle(0.1, w, h);
    CHECK(aniso_texture_init_rgba32f(&lk, t.level[k].texels, t.level[k].w, t.level[k].h, 0) == ANISO_OK);
    CHECK(aniso_texture_init_rgba32f(&lk1, t.level[k + 1].texels, t.level[k + 1].w, t.level[k + 1].h, 0) == ANISO_OK);
    for (n = 0; n < 20; n++) {
      float u = (float)rnd(), v = (float)rnd(), a[4], b[4], b1[4];
      aniso_sample(&t, &s, u, v, &at, a);
      aniso_sample(&lk, &bil, u, v, &small, b);
      for (c = 0; c < 4; c++) CHECK_MSG(fabs((double)a[c] - (double)b[c]) < 1e-5, "level %d", k);
      aniso_sample(&t, &s, u, v, &half, a);
      aniso_sample(&lk1, &bil, u, v, &small, b1);
      for (c = 0; c < 4; c++) CHECK(fabs((double)a[c] - 0.5 * ((double)b[c] + (double)b1[c])) < 1e-4);
    }
    aniso_texture_free(&lk);
    aniso_texture_free(&lk1);
  }
  aniso_texture_free(&t);
  free(px);
}

/* The anisotropic filter is the average of N = min(ceil(major/minor), max) trilinear
   probes at (i/(N+1) - 1/2) M, each on the level of major / N. */
static void test_anisotropic_rule(void) {
  const int w = 128, h = 64;
  float *px = random_pixels(w, h, 0.0, 1.0);
  aniso_texture t;
  aniso_sampler s, tri;
  int k, c;
  CHECK(aniso_texture_init_rgba32f(&t, px, w, h, 0) == ANISO_OK);
  sampler(&tri, ANISO_FILTER_TRILINEAR, ANISO_WRAP_REPEAT, ANISO_WRAP_REPEAT, 1.0f);
  for (k = 0; k < 40; k++) {
    double major = 2.0 + rnd() * 40, ratio = 1.0 + rnd() * 20, theta = rnd() * 6.3, maxa = 1 + floor(rnd() * 12);
    int n = (int)(ceil(ratio) < maxa ? ceil(ratio) : maxa), i;
    aniso_ellipse e = oriented(major, major / ratio, theta, w, h), probe_e = circle(major / n, w, h);
    double u = rnd(), v = rnd(), want[4] = {0, 0, 0, 0};
    float out[4];
    for (i = 1; i <= n; i++) {
      double o = (double)i / (n + 1) - 0.5;
      float p[4];
      aniso_sample(&t, &tri, (float)(u + o * major * cos(theta) / w), (float)(v + o * major * sin(theta) / h),
                   &probe_e, p);
      for (c = 0; c < 4; c++) want[c] += (double)p[c] / n;
    }
    sampler(&s, ANISO_FILTER_ANISOTROPIC, ANISO_WRAP_REPEAT, ANISO_WRAP_REPEAT, (float)maxa);
    aniso_sample(&t, &s, (float)u, (float)v, &e, out);
    for (c = 0; c < 4; c++)
      CHECK_MSG(fabs((double)out[c] - want[c]) < 2e-3, "anisotropic: major %.2f ratio %.2f N %d: %f, want %f", major,
                ratio, n, (double)out[c], want[c]);
  }
  aniso_texture_free(&t);
  free(px);
}

/* EWA on level 0 (a footprint under one texel across) against a direct evaluation in
   double: Heckbert's ellipse plus the unit circle, Gaussian weights offset to 0 at the
   edge, every texel of the texture visited. */
static void test_ewa_direct(void) {
  const int w = 16, h = 16;
  float *px = random_pixels(w, h, 0.0, 1.0);
  aniso_texture t;
  aniso_sampler s;
  int k, c, i, j;
  CHECK(aniso_texture_init_rgba32f(&t, px, w, h, 0) == ANISO_OK);
  sampler(&s, ANISO_FILTER_EWA, ANISO_WRAP_REPEAT, ANISO_WRAP_REPEAT, 16.0f);
  for (k = 0; k < 30; k++) {
    double major = 0.1 + rnd() * 0.85, minor = major * (0.2 + 0.8 * rnd()), theta = rnd() * 6.3;
    double cs = cos(theta), sn = sin(theta), sum[4] = {0, 0, 0, 0}, wsum = 0;
    /* covariance of the footprint in texels, plus the unit circle */
    double a = major * major * cs * cs + minor * minor * sn * sn + 1, b = (major * major - minor * minor) * cs * sn;
    double cc = major * major * sn * sn + minor * minor * cs * cs + 1, det = a * cc - b * b;
    double u = 0.2 + 0.6 * rnd(), v = 0.2 + 0.6 * rnd(), s0 = u * w - 0.5, t0 = v * h - 0.5;
    aniso_ellipse e = oriented(major, minor, theta, w, h);
    float out[4];
    for (j = 0; j < h; j++)
      for (i = 0; i < w; i++) {
        double ds = i - s0, dt = j - t0, q = (cc * ds * ds - 2 * b * ds * dt + a * dt * dt) / det, wt;
        if (q >= 1) continue;
        wt = exp(-2 * q) - exp(-2.0);
        for (c = 0; c < 4; c++) sum[c] += wt * (double)px[(j * w + i) * 4 + c];
        wsum += wt;
      }
    aniso_sample(&t, &s, (float)u, (float)v, &e, out);
    for (c = 0; c < 4; c++)
      CHECK_MSG(fabs((double)out[c] - sum[c] / wsum) < 4e-3, "EWA direct: %f, want %f", (double)out[c],
                sum[c] / wsum);
  }
  aniso_texture_free(&t);
  free(px);
}

/* Minified EWA reads level k alone where the true minor radius is 2^(k + 1/4) to
   2^(k + 1) texels: with the minor 2^(k + 1/2), it is the direct evaluation on level k
   of the ellipse scaled to that level's texels plus the unit circle. */
static void test_ewa_level(void) {
  const int w = 64, h = 64;
  float *px = random_pixels(w, h, 0.0, 1.0);
  aniso_texture t;
  aniso_sampler s;
  int k, n, c, i, j;
  CHECK(aniso_texture_init_rgba32f(&t, px, w, h, 0) == ANISO_OK);
  sampler(&s, ANISO_FILTER_EWA, ANISO_WRAP_REPEAT, ANISO_WRAP_REPEAT, 16.0f);
  for (k = 1; k <= 2; k++)
    for (n = 0; n < 10; n++) {
      const aniso__level *L = &t.level[k];
      double minor = pow(2.0, k + 0.5), major = minor * (1.5 + 2 * rnd()), theta = rnd() * 6.3, scale = pow(2.0, -k);
      double cs = cos(theta), sn = sin(theta), sum[4] = {0, 0, 0, 0}, wsum = 0;
      double M = major * scale, m = minor * scale; /* in texels of level k */
      double a = M * M * cs * cs + m * m * sn * sn + 1, b = (M * M - m * m) * cs * sn;
      double cc = M * M * sn * sn + m * m * cs * cs + 1, det = a * cc - b * b;
      double u = rnd(), v = rnd(), s0 = u * L->w - 0.5, t0 = v * L->h - 0.5;
      aniso_ellipse e = oriented(major, minor, theta, w, h);
      float out[4];
      for (j = -L->h; j < 2 * L->h; j++)
        for (i = -L->w; i < 2 * L->w; i++) {
          double ds = i - s0, dt = j - t0, q = (cc * ds * ds - 2 * b * ds * dt + a * dt * dt) / det, wt;
          const float *p;
          if (q >= 1) continue;
          wt = exp(-2 * q) - exp(-2.0);
          p = L->texels + (((j + L->h) % L->h) * L->w + (i + L->w) % L->w) * 4;
          for (c = 0; c < 4; c++) sum[c] += wt * (double)p[c];
          wsum += wt;
        }
      aniso_sample(&t, &s, (float)u, (float)v, &e, out);
      for (c = 0; c < 4; c++)
        CHECK_MSG(fabs((double)out[c] - sum[c] / wsum) < 4e-3, "EWA level %d: %f, want %f", k, (double)out[c],
                  sum[c] / wsum);
    }
  aniso_texture_free(&t);
  free(px);
}

/* Magnified EWA is as sharp as bilinear: across a step edge its 10%-90% rise is no
   wider; and from magnified to minified nothing jumps (no seam between regimes). */
static void test_ewa_magnification(void) {
  const int w = 16, h = 16;
  float px[16 * 16 * 4];
  aniso_texture t;
  aniso_sampler ewa, bil;
  double rise[2] = {0, 0};
  int i, j, f, k;
  float prev[4] = {0, 0, 0, 0};
  double worst = 0;
  for (j = 0; j < h; j++)
    for (i = 0; i < w; i++)
      for (k = 0; k < 4; k++) px[(j * w + i) * 4 + k] = (i >= 8) ? 1.0f : 0.0f;
  CHECK(aniso_texture_init_rgba32f(&t, px, w, h, 0) == ANISO_OK);
  sampler(&ewa, ANISO_FILTER_EWA, ANISO_WRAP_CLAMP, ANISO_WRAP_CLAMP, 16.0f);
  sampler(&bil, ANISO_FILTER_BILINEAR, ANISO_WRAP_CLAMP, ANISO_WRAP_CLAMP, 16.0f);
  for (f = 0; f < 2; f++) {
    double x10 = -1, x90 = -1;
    aniso_ellipse e = circle(0.05, w, h);
    for (k = 0; k <= 4000; k++) { /* texel-space s from 5 to 11 */
      double s0 = 5.0 + 6.0 * k / 4000.0;
      float out[4];
      aniso_sample(&t, f ? &bil : &ewa, (float)((s0 + 0.5) / w), 0.5f, &e, out);
      if (x10 < 0 && out[0] >= 0.1f) x10 = s0;
      if (x90 < 0 && out[0] >= 0.9f) x90 = s0;
    }
    rise[f] = x90 - x10;
  }
  CHECK_MSG(rise[0] <= rise[1] * 1.02, "EWA edge rise %.3f texels, bilinear %.3f", rise[0], rise[1]);
  /* radius from 0.05 to 20 texels in small steps: the output moves a little each step */
  for (k = 0; k <= 2000; k++) {
    aniso_ellipse e = circle(0.05 * pow(400.0, k / 2000.0), w, h);
    float out[4];
    aniso_sample(&t, &ewa, 0.47f, 0.5f, &e, out);
    if (k > 0 && fabs((double)out[0] - (double)prev[0]) > worst) worst = fabs((double)out[0] - (double)prev[0]);
    prev[0] = out[0];
  }
  CHECK_MSG(worst < 0.01, "EWA jumps by %f between neighbouring footprint sizes", worst);
  aniso_texture_free(&t);
}

/* Far from the origin the coordinates wrap before they are scaled. */
static void test_huge_coordinates(void) {
  const int w = 32, h = 32;
  float *px = random_pixels(w, h, 0.0, 1.0);
  aniso_texture t;
  aniso_sampler s;
  aniso_ellipse e = oriented(5.0, 1.0, 0.4, w, h);
  int f, c;
  CHECK(aniso_texture_init_rgba32f(&t, px, w, h, 0) == ANISO_OK);
  for (f = ANISO_FILTER_NEAREST; f <= ANISO_FILTER_EWA_FAST; f++) {
    float a[4], b[4], m[4], mb[4];
    sampler(&s, (aniso_filter)f, ANISO_WRAP_REPEAT, ANISO_WRAP_REPEAT, 16.0f);
    aniso_sample(&t, &s, 0.25f, 0.625f, &e, a);
    aniso_sample(&t, &s, 1048576.25f, -1048575.375f, &e, b); /* exact in float */
    sampler(&s, (aniso_filter)f, ANISO_WRAP_MIRROR, ANISO_WRAP_MIRROR, 16.0f);
    aniso_sample(&t, &s, 0.25f, 0.625f, &e, m);
    aniso_sample(&t, &s, 1048576.25f, 1048576.625f, &e, mb);
    for (c = 0; c < 4; c++) {
      CHECK_MSG(fabs((double)a[c] - (double)b[c]) < 1e-5, "repeat far away, filter %d", f);
      CHECK_MSG(fabs((double)m[c] - (double)mb[c]) < 1e-5, "mirror far away, filter %d", f);
    }
  }
  aniso_texture_free(&t);
  free(px);
}

/* ---- bad input --------------------------------------------------------------------- */

static int is_black(const float *o) { return o[0] == 0.0f && o[1] == 0.0f && o[2] == 0.0f && o[3] == 0.0f; }

static void test_bad_input(void) {
  const int w = 8, h = 8;
  float *px = random_pixels(w, h, 0.5, 1.0);
  aniso_texture t, empty;
  aniso_sampler s, g;
  aniso_ellipse good = circle(2.0, w, h), bad[7];
  float out[4], ref[4];
  int k, f, c;
  memset(&empty, 0, sizeof empty);
  CHECK(aniso_texture_init_rgba32f(&t, px, w, h, 0) == ANISO_OK);
  for (k = 0; k < 7; k++) bad[k] = good;
  bad[0].F = 0.0f;
  bad[1].F = -1.0f;
  bad[2].F = (float)NAN;
  bad[3].A = (float)NAN;
  bad[4].B = (float)INFINITY;
  bad[5].A = -1.0f;
  bad[6].A = bad[6].B = bad[6].C = 0.0f;
  for (f = ANISO_FILTER_NEAREST; f <= ANISO_FILTER_EWA_FAST; f++) {
    sampler(&s, (aniso_filter)f, ANISO_WRAP_REPEAT, ANISO_WRAP_REPEAT, 8.0f);
    for (k = 0; k < 7; k++) {
      out[0] = out[1] = out[2] = out[3] = 9.0f;
      aniso_sample(&t, &s, 0.5f, 0.5f, &bad[k], out);
      CHECK_MSG(is_black(out), "filter %d, bad ellipse %d", f, k);
    }
    out[0] = 9.0f;
    aniso_sample(&t, &s, (float)NAN, 0.5f, &good, out);
    CHECK(is_black(out));
    out[0] = 9.0f;
    aniso_sample(&t, &s, 0.5f, (float)INFINITY, &good, out);
    CHECK(is_black(out));
    out[0] = 9.0f;
    aniso_sample(&empty, &s, 0.5f, 0.5f, &good, out);
    CHECK(is_black(out));
    out[0] = 9.0f;
    aniso_sample(NULL, &s, 0.5f, 0.5f, &good, out);
    CHECK(is_black(out));
    out[0] = 9.0f;
    aniso_sample(&t, &s, 0.5f, 0.5f, NULL, out);
    CHECK(is_black(out));
    aniso_sample(&t, &s, 0.5f, 0.5f, &good, NULL);
  }
  out[0] = 9.0f;
  aniso_sample(&t, NULL, 0.5f, 0.5f, &good, out);
  CHECK(is_black(out));
  /* a degenerate ellipse (B^2 = 4AC: an endless strip) covers the whole texture: the
     last level's mean, for the filters that use the footprint */
  for (f = ANISO_FILTER_TRILINEAR; f <= ANISO_FILTER_EWA_FAST; f++) {
    aniso_ellipse strip;
    strip.A = 1.0f;
    strip.B = 2.0f;
    strip.C = 1.0f;
    strip.F = 1.0f;
    sampler(&s, (aniso_filter)f, ANISO_WRAP_REPEAT, ANISO_WRAP_REPEAT, 8.0f);
    aniso_sample(&t, &s, 0.3f, 0.6f, &strip, out);
    for (c = 0; c < 4; c++) CHECK_MSG(out[c] == t.level[t.levels - 1].texels[c], "filter %d, strip", f);
  }
  /* max_anisotropy: NaN and below 1 act as 1; above the maximum as the maximum */
  for (f = ANISO_FILTER_ANISOTROPIC; f <= ANISO_FILTER_EWA_FAST; f++) {
    aniso_ellipse thin = oriented(300.0, 0.5, 0.3, w, h);
    float odd[4][2] = {{(float)NAN, 1.0f}, {-5.0f, 1.0f}, {(float)INFINITY, (float)ANISO_MAX_ANISOTROPY},
                       {1e30f, (float)ANISO_MAX_ANISOTROPY}};
    for (k = 0; k < 4; k++) {
      sampler(&s, (aniso_filter)f, ANISO_WRAP_REPEAT, ANISO_WRAP_REPEAT, odd[k][0]);
      aniso_sample(&t, &s, 0.3f, 0.6f, &thin, out);
      sampler(&s, (aniso_filter)f, ANISO_WRAP_REPEAT, ANISO_WRAP_REPEAT, odd[k][1]);
      aniso_sample(&t, &s, 0.3f, 0.6f, &thin, ref);
      for (c = 0; c < 4; c++) CHECK_MSG(out[c] == ref[c], "filter %d max_anisotropy %g", f, (double)odd[k][0]);
    }
  }
  /* garbage in every field: never NaN; unknown enums act as EWA and repeat */
  for (k = 0; k < 200; k++) {
    unsigned char *bytes = (unsigned char *)&g;
    size_t b;
    aniso_ellipse e = oriented(pow(10.0, rnd() * 6 - 2), pow(10.0, rnd() * 3 - 2), rnd() * 7, w, h);
    for (b = 0; b < sizeof g; b++) bytes[b] = (unsigned char)(rnd() * 256);
    aniso_sample(&t, &g, (float)(rnd() * 10 - 5), (float)(rnd() * 10 - 5), &e, out);
    for (c = 0; c < 4; c++) CHECK(out[c] == out[c] && out[c] >= 0.5f * (1 - 1e-6f) && out[c] <= 1.0f + 1e-6f);
  }
  memset(&g, 0xff, sizeof g); /* every enum -1 */
  g.max_anisotropy = 16.0f;
  aniso_sample(&t, &g, 0.3f, 0.4f, &good, out);
  aniso_sampler_default(&s);
  aniso_sample(&t, &s, 0.3f, 0.4f, &good, ref);
  for (c = 0; c < 4; c++) CHECK(out[c] == ref[c]);
  aniso_sampler_default(NULL);
  CHECK(s.filter == ANISO_FILTER_EWA && s.wrap_u == ANISO_WRAP_REPEAT && s.wrap_v == ANISO_WRAP_REPEAT &&
        s.max_anisotropy == 16.0f);
  aniso_texture_free(&t);
  free(px);
}

/* ---- spans ------------------------------------------------------------------------- */

static double encode_srgb(double x) {
  x = x < 0 ? 0 : x > 1 ? 1 : x;
  return x <= 0.0031308 ? 12.92 * x : 1.055 * pow(x, 1 / 2.4) - 0.055;
}

static void test_spans(void) {
  enum { SW = 96, SH = 64 };
  const int w = 64, h = 64;
  float *px = random_pixels(w, h, 0.0, 1.0);
  static float row[SW * 4], one[4];
  static unsigned char row8[SW * 4];
  const double quad_xy[8] = {-40, 63.5, 135, 63.5, 70, 10, 26, 10}; /* a floor, far edge at y = 10 */
  const double quad_uv[8] = {0, 0, 3, 0, 3, 6, 0, 6};
  aniso_texture t;
  aniso_sampler s;
  aniso_map map;
  aniso_cache cache, rect;
  int y, x, c, f, untouched_ok = 1, same = 1, byte_bad = 0, byte_exact = 0, byte_total = 0;
  CHECK(aniso_texture_init_rgba32f(&t, px, w, h, 0) == ANISO_OK);
  CHECK(aniso_map_from_quad(&map, quad_xy, quad_uv) == ANISO_OK);
  map.g = map.g * 1.6; /* push the horizon into the frame */
  CHECK(aniso_cache_init(&cache, ANISO_CACHE_SEPARABLE, ANISO_DOUBLE, &map, SW, SH) == ANISO_OK);
  for (f = ANISO_FILTER_NEAREST; f <= ANISO_FILTER_EWA_FAST; f++) {
    sampler(&s, (aniso_filter)f, ANISO_WRAP_REPEAT, ANISO_WRAP_MIRROR, 8.0f);
    for (y = 0; y < SH; y++) {
      for (x = 0; x < SW * 4; x++) row[x] = -7.0f;
      aniso_shade_span(&cache, &t, &s, y, 0, SW, row);
      for (x = 0; x < SW; x++) {
        aniso_ellipse e;
        double u, v;
        aniso_cache_ellipse(&cache, x, y, &e);
        if (!(e.F > 0.0f) || !aniso_map_uv(&map, x + 0.5, y + 0.5, &u, &v)) {
          for (c = 0; c < 4; c++) untouched_ok &= row[x * 4 + c] == -7.0f;
          continue;
        }
        if (f == ANISO_FILTER_NEAREST) { /* float (u, v) may round across a texel edge */
          double fu = u * w - floor(u * w), fv = v * h - floor(v * h);
          if (fu < 1e-4 || fu > 1 - 1e-4 || fv < 1e-4 || fv > 1 - 1e-4) continue;
        }
        aniso_sample(&t, &s, (float)u, (float)v, &e, one);
        for (c = 0; c < 4; c++)
          if (!(fabs((double)row[x * 4 + c] - (double)one[c]) < 2e-3)) {
            if (same) fprintf(stderr, "filter %d pixel %d,%d: %f %f\n", f, x, y, (double)row[x * 4 + c], (double)one[c]);
            same = 0;
          }
      }
      /* the 8-bit span: each channel the rounded float, sRGB-encoded colour */
      memset(row8, 0x77, sizeof row8);
      aniso_shade_span_rgba8(&cache, &t, &s, y, 0, SW, row8, (y & 1));
      for (x = 0; x < SW; x++) {
        if (row[x * 4] == -7.0f) {
          for (c = 0; c < 4; c++) untouched_ok &= row8[x * 4 + c] == 0x77;
          continue;
        }
        for (c = 0; c < 4; c++) {
          double lin = (double)row[x * 4 + c], want = ((y & 1) && c < 3 ? encode_srgb(lin) : lin) * 255.0 + 0.5;
          int wb = (int)floor(want < 0 ? 0 : want > 255.5 ? 255.5 : want), got = row8[x * 4 + c];
          byte_bad += abs(got - wb) > 1;
          byte_exact += got == wb;
          byte_total++;
        }
      }
    }
  }
  CHECK_MSG(untouched_ok, "a pixel without footprint was written");
  CHECK_MSG(same, "the span differs from aniso_sample per pixel");
  CHECK_MSG(byte_bad == 0 && byte_exact >= byte_total - byte_total / 500, "8-bit span: %d off by more than 1, %d of %d exact",
            byte_bad, byte_exact, byte_total);
  /* outside the cache's rectangle, NULL arguments, count <= 0: nothing written */
  CHECK(aniso_cache_init_rect(&rect, ANISO_CACHE_NUMERATORS, ANISO_FLOAT, &map, 20, 30, 40, 10) == ANISO_OK);
  aniso_sampler_default(&s);
  for (x = 0; x < SW * 4; x++) row[x] = -7.0f;
  aniso_shade_span(&rect, &t, &s, 35, 0, SW, row);
  for (x = 0; x < SW; x++)
    for (c = 0; c < 4; c++) CHECK((x >= 20 && x < 60) == (row[x * 4 + c] != -7.0f));
  for (x = 0; x < SW * 4; x++) row[x] = -7.0f;
  aniso_shade_span(&rect, &t, &s, 29, 0, SW, row);
  aniso_shade_span(&rect, &t, &s, 40, 0, SW, row);
  aniso_shade_span(NULL, &t, &s, 35, 0, SW, row);
  aniso_shade_span(&rect, NULL, &s, 35, 0, SW, row);
  aniso_shade_span(&rect, &t, NULL, 35, 0, SW, row);
  aniso_shade_span(&rect, &t, &s, 35, 0, 0, row);
  aniso_shade_span(&rect, &t, &s, 35, 0, -5, row);
  aniso_shade_span(&rect, &t, &s, 35, 0, SW, NULL);
  aniso_shade_span_rgba8(&rect, &t, &s, 35, 0, SW, NULL, 1);
  aniso_shade_span_rgba8(NULL, &t, &s, 35, 0, SW, row8, 1);
  aniso_shade_span(&rect, &t, &s, 35, 2147483600, 100, row); /* x0 + count overflows int: nothing inside */
  for (x = 0; x < SW * 4; x++) CHECK(row[x] == -7.0f);
  aniso_cache_free(&rect);
  aniso_cache_free(&cache);
  aniso_texture_free(&t);
  free(px);
}

/* sRGB bytes decoded at init and encoded by the 8-bit span come back exactly: one
   screen pixel per texel centre, nearest and bilinear. */
static void test_srgb_round_trip(void) {
  unsigned char px[16 * 16 * 4], row[16 * 4];
  aniso_texture t;
  aniso_sampler s;
  aniso_cache cache;
  aniso_map map = {1.0 / 16, 0, 0, 0, 1.0 / 16, 0, 0, 0, 1};
  int k, y, f, bad = 0;
  for (k = 0; k < 16 * 16 * 4; k++) px[k] = (unsigned char)((k * 37 + k / 4) & 255);
  for (k = 0; k < 256; k++) px[k * 4 + (k & 3)] = (unsigned char)k; /* every byte value */
  CHECK(aniso_texture_init_rgba8(&t, px, 16, 16, 0, 1) == ANISO_OK);
  CHECK(aniso_cache_init(&cache, ANISO_CACHE_NUMERATORS, ANISO_DOUBLE, &map, 16, 16) == ANISO_OK);
  for (f = ANISO_FILTER_NEAREST; f <= ANISO_FILTER_BILINEAR; f++) {
    sampler(&s, (aniso_filter)f, ANISO_WRAP_REPEAT, ANISO_WRAP_REPEAT, 1.0f);
    for (y = 0; y < 16; y++) {
      aniso_shade_span_rgba8(&cache, &t, &s, y, 0, 16, row, 1);
      for (k = 0; k < 16 * 4; k++) bad += row[k] != px[y * 16 * 4 + k];
    }
  }
  CHECK_MSG(bad == 0, "%d bytes changed in the sRGB round trip", bad);
  aniso_cache_free(&cache);
  aniso_texture_free(&t);
}

/* A span whose last pixels have no footprint (the map's horizon crosses the row at
   x = 40, inside the cache): those bytes are left as they were, and the others are
   those of the span cut at the horizon, for every filter. Run under valgrind in the
   scalar build (make valgrind), it also checks that no value the span left unset is
   read (the sRGB guesses once read them). */
static void test_span_horizon_bytes(void) {
  unsigned char px[32 * 32 * 4], whole[64 * 4], cut[64 * 4];
  aniso_texture t;
  aniso_sampler s;
  aniso_cache cache;
  aniso_map map = {1.0 / 32, 0, 0, 0, 1.0 / 32, 0, -1.0 / 40, 0, 1}; /* denominator 1 - x / 40 */
  int k, f, srgb, y, bad = 0, untouched = 1;
  for (k = 0; k < 32 * 32 * 4; k++) px[k] = (unsigned char)((k * 53 + k / 7) & 255);
  CHECK(aniso_texture_init_rgba8(&t, px, 32, 32, 0, 1) == ANISO_OK);
  CHECK(aniso_cache_init(&cache, ANISO_CACHE_SEPARABLE, ANISO_FLOAT, &map, 64, 4) == ANISO_OK);
  for (f = ANISO_FILTER_NEAREST; f <= ANISO_FILTER_EWA_FAST; f++)
    for (srgb = 0; srgb <= 1; srgb++)
      for (y = 0; y < 4; y++) {
        sampler(&s, (aniso_filter)f, ANISO_WRAP_REPEAT, ANISO_WRAP_REPEAT, 8.0f);
        memset(whole, 0x77, sizeof whole);
        memset(cut, 0x77, sizeof cut);
        aniso_shade_span_rgba8(&cache, &t, &s, y, 0, 64, whole, srgb);
        aniso_shade_span_rgba8(&cache, &t, &s, y, 0, 40, cut, srgb);
        for (k = 0; k < 40 * 4; k++) bad += whole[k] != cut[k];
        for (k = 40 * 4; k < 64 * 4; k++) untouched &= whole[k] == 0x77;
      }
  CHECK_MSG(bad == 0, "%d bytes of the span differ from the span cut at the horizon", bad);
  CHECK_MSG(untouched, "a pixel past the horizon was written");
  aniso_cache_free(&cache);
  aniso_texture_free(&t);
}

/* Near the horizon the span's coordinates are large: wrapped in double before they are
   scaled, a scroll by a million texture widths changes nothing. */
static void test_span_far_scroll(void) {
  const int w = 32, h = 32;
  float *px = random_pixels(w, h, 0.0, 1.0);
  static float a[64 * 4], b[64 * 4];
  const double quad_xy[8] = {0, 63.5, 64, 63.5, 44, 2, 20, 2}, quad_uv[8] = {0, 0, 4, 0, 4, 40, 0, 40};
  aniso_texture t;
  aniso_sampler s;
  aniso_map map, far;
  aniso_cache ca, cb;
  int y, k, bad = 0;
  CHECK(aniso_texture_init_rgba32f(&t, px, w, h, 0) == ANISO_OK);
  CHECK(aniso_map_from_quad(&map, quad_xy, quad_uv) == ANISO_OK);
  far = map;
  aniso_map_scroll(&far, 1048576.0, -3145728.0);
  CHECK(aniso_cache_init(&ca, ANISO_CACHE_ELLIPSE, ANISO_FLOAT, &map, 64, 64) == ANISO_OK);
  CHECK(aniso_cache_init(&cb, ANISO_CACHE_ELLIPSE, ANISO_FLOAT, &far, 64, 64) == ANISO_OK);
  aniso_sampler_default(&s);
  for (y = 0; y < 64; y += 3) {
    memset(a, 0, sizeof a);
    memset(b, 0, sizeof b);
    aniso_shade_span(&ca, &t, &s, y, 0, 64, a);
    aniso_shade_span(&cb, &t, &s, y, 0, 64, b);
    for (k = 0; k < 64 * 4; k++) bad += fabs((double)a[k] - (double)b[k]) > 1e-3;
  }
  CHECK_MSG(bad == 0, "%d channels change with a scroll by whole texture widths", bad);
  aniso_cache_free(&ca);
  aniso_cache_free(&cb);
  aniso_texture_free(&t);
  free(px);
}

static aniso_result mips_init_and_free(const aniso_mip_level *chain, int count) {
  aniso_texture t;
  aniso_result r = aniso_texture_init_rgba32f_mips_with(&t, chain, count, NULL);
  if (r == ANISO_OK) aniso_texture_free(&t);
  return r;
}

/* A caller's mip chain of constant levels (level l all value (l + 1) / 16, unlike the
   box average of level 0) is used as given: TRILINEAR with a circle of radius 2^l
   texels (lod l) returns level l's value. Bad chains are refused, *t untouched. */
static void test_mip_chain(void) {
  enum { W = 40, H = 24, LEVELS = 6 }; /* 40x24, 20x12, 10x6, 5x3, 2x1, 1x1 */
  float *fl[LEVELS];
  unsigned char *by[LEVELS];
  aniso_mip_level chain[LEVELS + 1], bad[LEVELS + 1];
  aniso_texture t, before;
  aniso_sampler s;
  int l, k, storage;
  CHECK(test_mip_chain_sizes(chain, LEVELS + 1, W, H, NULL) == LEVELS);
  for (l = 0; l < LEVELS; l++) {
    int texels = 4 * chain[l].w * chain[l].h;
    fl[l] = (float *)malloc(sizeof(float) * (size_t)texels);
    by[l] = (unsigned char *)malloc((size_t)texels);
    for (k = 0; k < texels; k++) {
      fl[l][k] = (float)(l + 1) / 16.0f;
      by[l][k] = (unsigned char)(40 * l + 15);
    }
  }
  chain[LEVELS] = chain[LEVELS - 1];
  sampler(&s, ANISO_FILTER_TRILINEAR, ANISO_WRAP_REPEAT, ANISO_WRAP_REPEAT, 1.0f);
  for (storage = 0; storage < 2; storage++) {
    aniso_result r;
    for (l = 0; l < LEVELS; l++) chain[l].pixels = storage ? (const void *)by[l] : (const void *)fl[l];
    r = storage ? aniso_texture_init_rgba8_mips_with(&t, chain, LEVELS, 0, NULL)
                : aniso_texture_init_rgba32f_mips_with(&t, chain, LEVELS, NULL);
    CHECK_MSG(r == ANISO_OK, "init mips (%s): %s", storage ? "rgba8" : "rgba32f", aniso_result_string(r));
    if (r != ANISO_OK) continue;
    CHECK(t.levels == LEVELS);
    for (l = 0; l < LEVELS; l++) {
      aniso_ellipse e = circle(ldexp(1.0, l), W, H);
      float out[4];
      double want = storage ? (40 * l + 15) / 255.0 : (l + 1) / 16.0;
      aniso_sample(&t, &s, 0.3f, 0.6f, &e, out);
      CHECK_MSG(fabs((double)out[0] - want) < 1e-6 && fabs((double)out[3] - want) < 1e-6,
                "level %d (%s): %g, want %g", l, storage ? "rgba8" : "rgba32f", (double)out[0], want);
    }
    aniso_texture_free(&t);
  }
  /* bad chains: too short, too long, a wrong size, a NULL level, a bad stride, not to 1 x 1 */
  memset(&before, 0x6B, sizeof before);
  t = before;
  for (l = 0; l < LEVELS; l++) chain[l].pixels = fl[l];
  chain[LEVELS].pixels = fl[LEVELS - 1];
  CHECK(aniso_texture_init_rgba32f_mips_with(&t, chain, LEVELS - 1, NULL) == ANISO_ERROR_BAD_SIZE);
  CHECK(aniso_texture_init_rgba32f_mips_with(&t, chain, LEVELS + 1, NULL) == ANISO_ERROR_BAD_SIZE);
  CHECK(aniso_texture_init_rgba32f_mips_with(&t, chain, 0, NULL) == ANISO_ERROR_BAD_SIZE);
  CHECK(mips_init_and_free(chain + 1, LEVELS - 1) == ANISO_OK); /* the chain of a 20 x 12 texture */
  memcpy(bad, chain, sizeof bad);
  bad[2].w++;
  CHECK(aniso_texture_init_rgba32f_mips_with(&t, bad, LEVELS, NULL) == ANISO_ERROR_BAD_SIZE);
  memcpy(bad, chain, sizeof bad);
  bad[0].h = 26; /* level 1 must be 13 high */
  CHECK(aniso_texture_init_rgba32f_mips_with(&t, bad, LEVELS, NULL) == ANISO_ERROR_BAD_SIZE);
  memcpy(bad, chain, sizeof bad);
  bad[3].pixels = NULL;
  CHECK(aniso_texture_init_rgba8_mips_with(&t, bad, LEVELS, 1, NULL) == ANISO_ERROR_NULL_POINTER);
  memcpy(bad, chain, sizeof bad);
  bad[1].stride = 3;
  CHECK(aniso_texture_init_rgba32f_mips_with(&t, bad, LEVELS, NULL) == ANISO_ERROR_BAD_STRIDE);
  CHECK(aniso_texture_init_rgba32f_mips_with(&t, NULL, LEVELS, NULL) == ANISO_ERROR_NULL_POINTER);
  CHECK(aniso_texture_init_rgba32f_mips_with(NULL, chain, LEVELS, NULL) == ANISO_ERROR_NULL_POINTER);
  CHECK(memcmp(&t, &before, sizeof t) == 0);
  for (l = 0; l < LEVELS; l++) {
    free(fl[l]);
    free(by[l]);
  }
}

/* aniso_sample_n against aniso_sample pixel by pixel, every filter and wrap, on 8-bit
   and float textures, with invalid ellipses and non-finite coordinates mixed in (left
   untouched there), n across chunk boundaries; bit-identical in the scalar build, within
   test_simd's tolerance (1e-5 of the texels' range) in the SIMD ones. Bad arguments write nothing. */
static void test_sample_n(void) {
  enum { N = 200 };
  const int w = 37, h = 24;
  const float sentinel = -7.0f;
  float *px = random_pixels(w, h, 0.0, 2.0), u[N], v[N], out[4 * N], ref[4];
  unsigned char *bytes = (unsigned char *)malloc(4 * (size_t)w * (size_t)h);
  aniso_ellipse e[N];
  aniso_texture tex[2];
  aniso_sampler s;
  int k, f, wr, tx, drawn = 0, mismatched = 0, touched = 0;
  double worst = 0.0, range = 2.0, allowed;
#if defined(ANISO_NO_SIMD)
  allowed = 0.0;
#else
  allowed = 1e-5;
#endif
  for (k = 0; k < 4 * w * h; k++) bytes[k] = (unsigned char)(rnd() * 256.0);
  CHECK(aniso_texture_init_rgba32f(&tex[0], px, w, h, 0) == ANISO_OK);
  CHECK(aniso_texture_init_rgba8(&tex[1], bytes, w, h, 0, 1) == ANISO_OK);
  for (k = 0; k < N; k++) {
    u[k] = (float)(rnd() * 6.0 - 3.0);
    v[k] = (float)(rnd() * 6.0 - 3.0);
    e[k] = oriented(0.3 + 40.0 * rnd() * rnd(), 0.2 + 2.0 * rnd(), 6.3 * rnd(), w, h);
    switch (k % 23) { /* the bad inputs among the good */
      case 5: e[k].F = 0.0f; break;
      case 9: e[k].A = -1.0f; break;
      case 11: u[k] = (float)NAN; break;
      case 13: v[k] = (float)INFINITY; break;
      case 17: e[k].B = (float)NAN; break;
      default: break;
    }
  }
  for (tx = 0; tx < 2; tx++)
    for (f = ANISO_FILTER_NEAREST; f <= ANISO_FILTER_EWA_FAST; f++)
      for (wr = 0; wr < 3; wr++) {
        sampler(&s, (aniso_filter)f, (aniso_wrap)wr, (aniso_wrap)((wr + 1) % 3), 8.0f);
        for (k = 0; k < 4 * N; k++) out[k] = sentinel;
        aniso_sample_n(&tex[tx], &s, N, u, v, e, out);
        for (k = 0; k < N; k++) {
          int c, invalid;
          aniso_sample(&tex[tx], &s, u[k], v[k], &e[k], ref);
          invalid = k % 23 == 5 || k % 23 == 9 || k % 23 == 11 || k % 23 == 13 || k % 23 == 17;
          if (invalid) {
            touched += out[4 * k] != sentinel || out[4 * k + 3] != sentinel || !is_black(ref);
            continue;
          }
          drawn++;
          for (c = 0; c < 4; c++) {
            double d = fabs((double)out[4 * k + c] - (double)ref[c]) / (tx == 0 ? range : 1.0);
            if (d > worst) worst = d;
            mismatched += !(d <= allowed);
          }
        }
      }
  CHECK_MSG(drawn == 2 * 6 * 3 * (N - 44), "%d pixels compared", drawn); /* 44 of the 200 are bad */
  CHECK_MSG(mismatched == 0, "aniso_sample_n vs aniso_sample: %d channels differ, worst %.3g of the range", mismatched, worst);
  CHECK_MSG(touched == 0, "%d pixels with no footprint written (or not black by aniso_sample)", touched);
  for (k = 0; k < 4 * N; k++) out[k] = sentinel;
  aniso_sample_n(NULL, &s, N, u, v, e, out);
  aniso_sample_n(&tex[0], NULL, N, u, v, e, out);
  aniso_sample_n(&tex[0], &s, N, NULL, v, e, out);
  aniso_sample_n(&tex[0], &s, N, u, NULL, e, out);
  aniso_sample_n(&tex[0], &s, N, u, v, NULL, out);
  aniso_sample_n(&tex[0], &s, 0, u, v, e, out);
  aniso_sample_n(&tex[0], &s, -5, u, v, e, out);
  aniso_sample_n(&tex[0], &s, N, u, v, e, NULL);
  for (k = 0; k < 4 * N && out[k] == sentinel; k++) {}
  CHECK_MSG(k == 4 * N, "a bad call wrote element %d", k);
  aniso_texture_free(&tex[0]);
  aniso_texture_free(&tex[1]);
  free(px);
  free(bytes);
}

int main(void) {
  test_init_errors();
  test_bytes_and_levels();
  test_odd_downsample();
  test_strides_and_decoding();
  test_wrap_modes();
  test_wrap_filters();
  test_constant();
  test_range();
  test_bilinear_value();
  test_trilinear_levels();
  test_anisotropic_rule();
  test_ewa_direct();
  test_ewa_level();
  test_ewa_magnification();
  test_srgb_round_trip();
  test_span_horizon_bytes();
  test_huge_coordinates();
  test_bad_input();
  test_spans();
  test_span_far_scroll();
  test_sample_n();
  test_mip_chain();
  return test_summary("test_filters");
}

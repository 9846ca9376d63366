/* NEAREST and BILINEAR through the spans (issue 25's lean path: no ellipse where the cache's
   valid range of Dn holds the pixel, in every build), on random ground planes seen by a camera
   turned, pitched and rolled at random, the horizon often in the frame:
   1. the pixels written and their values are those of the path that takes each pixel's
      ellipse (the same filter as the mag filter of the other one, max_lod 0: every pixel
      with a footprint magnified), bit for bit, for every cache method and precision;
   2. the precision of issue 25: each channel within one code of the exact value (the map
      in double, the texels as the texture decodes them, GL's taps for each wrap, weights
      in double) wherever the coordinate error the header states (FLOAT-ONLY) moves the
      value by less than half a code; every 8-bit output within one code of the span's own
      float output encoded exactly; texture sizes 1 to 256 (odd too), every storage, sRGB
      and linear, every wrap;
   3. issue 25's float-only case: a horizon tilted across a block of 64 columns, NEAREST
      reads the texel the exact coordinate falls in;
   4. TRILINEAR's lean levels (aniso__trilinear_level) against the footprint's
      (aniso__prepare, aniso__pick_level): the same pixels with a footprint, the level of
      detail within 0.01 (the header states the same levels and weights), and the values
      of aniso_sample_n (the lean path) within TRILINEAR's tolerance of aniso_sample's; in the
      float-only builds the quick loops' levels stepped along a row (aniso__row_major2) within
      1e-3 of those, the same pixels with a footprint, and thin ellipses their own way.
   5. BILINEAR's integer blends of linear RGBA8 and RGB565 texels into linear outputs and of
      RGBA16 texels into bytes and linear RGB565: the 8-bit bounds of 2, one code and the
      rounding edges (THE LEAN PATH in the header), the taps in fixed point and not; the
      integer encoders of 16-bit values against the float ones, every value. */
#include <math.h>
#include <stdlib.h>
#include <string.h>
#define ANISO_CACHE_IMPLEMENTATION
#include "aniso_cache.h"
#include "test.h"
#define TEST_RANDOM_SEED 0x1ea25u
#include "test_random.h"

enum { SW = 64, SH = 48 };

/* A ground plane z = 0 seen from height 1 with a 60-degree field of view, the camera pitched
   down by 2 to 70 degrees (the horizon in the frame below about 30), turned and rolled at
   random; the texture repeated every `scale` world units, turned too. */
static int random_plane(aniso_map *map, double scale) {
  const double pi = 3.14159265358979323846;
  double pitch = (2 + 68 * rnd()) * pi / 180, yaw = 2 * pi * rnd(), roll = (rnd() - 0.5) * pi / 2,
         turn = 2 * pi * rnd();
  double f[3], r[3], up[3], c[3] = {0, 0, 1}, M[16], fy = 1 / tan(pi / 6), fx = fy * (double)SH / (double)SW;
  double origin[3], au[3], av[3], cr = cos(roll), sr = sin(roll);
  int k;
  f[0] = cos(pitch) * cos(yaw), f[1] = cos(pitch) * sin(yaw), f[2] = -sin(pitch);
  r[0] = sin(yaw), r[1] = -cos(yaw), r[2] = 0; /* f x (0, 0, 1), normalized */
  up[0] = r[1] * f[2] - r[2] * f[1], up[1] = r[2] * f[0] - r[0] * f[2], up[2] = r[0] * f[1] - r[1] * f[0]; /* r x f */
  for (k = 0; k < 3; k++) { /* the roll about f */
    double rk = cr * r[k] + sr * up[k], uk = cr * up[k] - sr * r[k];
    r[k] = rk, up[k] = uk;
  }
  for (k = 0; k < 3; k++) {
    M[k] = fx * r[k], M[4 + k] = fy * up[k], M[8 + k] = f[k], M[12 + k] = f[k];
  }
  M[3] = -fx * (r[0] * c[0] + r[1] * c[1] + r[2] * c[2]);
  M[7] = -fy * (up[0] * c[0] + up[1] * c[1] + up[2] * c[2]);
  M[11] = M[15] = -(f[0] * c[0] + f[1] * c[1] + f[2] * c[2]);
  origin[0] = 10 * rnd() - 5, origin[1] = 10 * rnd() - 5, origin[2] = 0;
  au[0] = scale * cos(turn), au[1] = scale * sin(turn), au[2] = 0;
  av[0] = -scale * sin(turn), av[1] = scale * cos(turn), av[2] = 0;
  return aniso_map_from_plane(map, M, SW, SH, origin, au, av) == ANISO_OK;
}

/* The storages under test. */
enum { KIND_RGBA32F, KIND_RGBA16, KIND_RGBA8, KIND_RGB565, KIND_VIEW8, KIND_VIEW565, KIND_SHORT_CHAIN, KINDS };
static const char *const kind_name[KINDS] = {
    "RGBA32F", "RGBA16", "RGBA8", "RGB565", "RGBA8 view", "RGB565 view", "RGBA8 view of 2 levels"};

/* A w x h texture of a kind from random bytes (kept in bytes and rgb565 for the views). */
static int make_texture(aniso_texture *t, int kind, int w, int h, int srgb, unsigned char *bytes,
                        unsigned short *rgb565) {
  aniso_mip_level level[2];
  size_t k, n = (size_t)w * (size_t)h;
  for (k = 0; k < 4 * n; k++) bytes[k] = (unsigned char)(rnd() * 256);
  for (k = 0; k < n; k++)
    rgb565[k] = (unsigned short)((bytes[4 * k] >> 3) << 11 | (bytes[4 * k + 1] >> 2) << 5 | bytes[4 * k + 2] >> 3);
  level[0].w = w, level[0].h = h, level[0].stride = 0;
  level[0].pixels = kind == KIND_RGB565 || kind == KIND_VIEW565 ? (const void *)rgb565 : (const void *)bytes;
  level[1].w = w > 1 ? w / 2 : 1, level[1].h = h > 1 ? h / 2 : 1, level[1].stride = 0, level[1].pixels = bytes;
  switch (kind) {
    case KIND_RGBA32F: {
      float *floats = random_pixels(w, h, 0.0, 1.0);
      int ok = floats && aniso_texture_init_rgba32f(t, floats, w, h, 0) == ANISO_OK;
      free(floats);
      return ok;
    }
    case KIND_RGBA16:
      return aniso_texture_init_rgba8(t, bytes, w, h, 0, srgb) == ANISO_OK;
    case KIND_RGBA8:
      return aniso_texture_init_mips_as_with(t, ANISO_STORAGE_RGBA8, level, 1, srgb, NULL) == ANISO_OK;
    case KIND_RGB565:
      return aniso_texture_init_mips_as_with(t, ANISO_STORAGE_RGB565, level, 1, srgb, NULL) == ANISO_OK;
    case KIND_VIEW8:
      return aniso_texture_view_mips_with(t, ANISO_STORAGE_RGBA8, level, 1, srgb, NULL) == ANISO_OK;
    case KIND_VIEW565:
      return aniso_texture_view_mips_with(t, ANISO_STORAGE_RGB565, level, 1, srgb, NULL) == ANISO_OK;
    default:
      return aniso_texture_view_mips_with(t, ANISO_STORAGE_RGBA8, level, w > 1 || h > 1 ? 2 : 1, srgb, NULL) == ANISO_OK;
  }
}

static void sampler_of(aniso_sampler *s, aniso_filter f, aniso_wrap wu, aniso_wrap wv) {
  aniso_sampler_default(s);
  s->filter = f;
  s->wrap_u = wu;
  s->wrap_v = wv;
  s->border[0] = 0.25f, s->border[1] = 0.5f, s->border[2] = 0.75f, s->border[3] = 1.0f;
}

/* ---- 1. the lean path against the path that takes the ellipses ------------------------- */

static void test_against_ellipses(void) {
  static float lean[SW * 4], given[SW * 4];
  static unsigned char bytes[64 * 64 * 4];
  static unsigned short rgb565[64 * 64];
  int plane, bad_written = 0, bad_value = 0, compared = 0, written = 0, beyond = 0;
  for (plane = 0; plane < 24; plane++) {
    aniso_map map;
    aniso_texture t;
    int w = 1 + (int)(rnd() * 64), h = 1 + (int)(rnd() * 64), kind = plane % KINDS, m, prec, f, y, x, c;
    if (plane % 3 == 0) w = 1 << (int)(rnd() * 7), h = 1 << (int)(rnd() * 7); /* masks, for the power-of-two repeat */
    if (!random_plane(&map, 0.05 + 2 * rnd()) || !make_texture(&t, kind, w, h, plane & 1, bytes, rgb565)) {
      CHECK_MSG(0, "plane %d: map or texture failed", plane);
      continue;
    }
    for (m = 0; m < ANISO_METHOD_COUNT; m++)
      for (prec = 0; prec < 2; prec++) {
        aniso_cache cache;
        aniso_precision precision = prec ? ANISO_DOUBLE : ANISO_FLOAT;
        if (aniso_cache_init(&cache, (aniso_method)m, precision, &map, SW, SH) != ANISO_OK) {
          CHECK_MSG(0, "plane %d method %d: cache failed", plane, m);
          continue;
        }
        for (f = ANISO_FILTER_NEAREST; f <= ANISO_FILTER_BILINEAR; f++) {
          aniso_sampler a, b;
          aniso_wrap wu = (aniso_wrap)((plane + m) % 4), wv = (aniso_wrap)((plane + m + f + prec) % 4);
          if (plane % 3 == 0) wu = wv = ANISO_WRAP_REPEAT;
          sampler_of(&a, (aniso_filter)f, wu, wv);
          sampler_of(&b, f == ANISO_FILTER_NEAREST ? ANISO_FILTER_BILINEAR : ANISO_FILTER_NEAREST, wu, wv);
          b.mag_filter = f == ANISO_FILTER_NEAREST ? ANISO_MAG_NEAREST : ANISO_MAG_LINEAR;
          b.max_lod = 0.0f; /* every pixel with a footprint magnified: f from its ellipse */
          for (y = 0; y < SH; y++) {
            for (x = 0; x < SW * 4; x++) lean[x] = given[x] = -7.0f;
            aniso_shade_span(&cache, &t, &a, y, 0, SW, lean);
            aniso_shade_span(&cache, &t, &b, y, 0, SW, given);
            for (x = 0; x < SW; x++) {
              aniso_ellipse e;
              aniso_cache_ellipse(&cache, x, y, &e);
              bad_written += (lean[4 * x] == -7.0f) != (given[4 * x] == -7.0f);
              beyond += lean[4 * x] != -7.0f && !(e.F > 0.0f); /* written without an ellipse */
              written += lean[4 * x] != -7.0f;
              for (c = 0; c < 4; c++) bad_value += memcmp(&lean[4 * x + c], &given[4 * x + c], sizeof(float)) != 0;
              compared++;
            }
          }
        }
        aniso_cache_free(&cache);
      }
    aniso_texture_free(&t);
  }
  printf("lean against ellipses: %d pixels compared, %d written, %d differ in being written, %d channels differ\n",
         compared, written, bad_written, bad_value);
  CHECK_MSG(bad_written == 0, "%d pixels written by one path only", bad_written);
  CHECK_MSG(bad_value == 0, "%d channels differ from the path with ellipses", bad_value);
  CHECK_MSG(beyond == 0, "%d pixels written without an ellipse", beyond);
  CHECK_MSG(written > compared / 4 && written < compared, "the planes show too little or too much ground: %d of %d",
            written, compared);
}

/* ---- 2. precision ------------------------------------------------------------------------ */

static double srgb_encode(double x) {
  x = x < 0 ? 0 : x > 1 ? 1 : x;
  return x <= 0.0031308 ? 12.92 * x : 1.055 * pow(x, 1 / 2.4) - 0.055;
}
/* The encoding's slope at x (its largest near black: 12.92). */
static double srgb_slope(double x) { return x <= 0.0031308 ? 12.92 : 1.055 / 2.4 * pow(x, 1 / 2.4 - 1); }
static int code_of(double x, int srgb, int levels) {
  double e = srgb ? srgb_encode(x) : (x < 0 ? 0 : x > 1 ? 1 : x);
  return (int)floor(e * levels + 0.5);
}

/* GL's wrap of texel i on a side of n; -1 beyond a border edge. */
static int gl_wrap(long long i, int n, aniso_wrap mode) {
  long long m;
  switch (mode) {
    case ANISO_WRAP_CLAMP:
      return i < 0 ? 0 : i >= n ? n - 1 : (int)i;
    case ANISO_WRAP_BORDER:
      return i < 0 || i >= n ? -1 : (int)i;
    case ANISO_WRAP_MIRROR:
      m = ((i % (2 * n)) + 2 * n) % (2 * n);
      return (int)(m < n ? m : 2 * n - 1 - m);
    default:
      return (int)(((i % n) + n) % n);
  }
}

/* Texel (i, j) as the texture decodes it (NEAREST at its centre), or the border. */
static void texel(const aniso_texture *t, const aniso_sampler *s, int i, int j, double out[4]) {
  aniso_ellipse e;
  aniso_sampler q = *s;
  float o[4];
  int c;
  if (i < 0 || j < 0) {
    for (c = 0; c < 4; c++) out[c] = (double)s->border[c];
    return;
  }
  q.filter = ANISO_FILTER_NEAREST;
  q.wrap_u = q.wrap_v = ANISO_WRAP_CLAMP;
  aniso_ellipse_from_derivatives(0.25f / (float)t->level[0].w, 0.0f, 0.0f, 0.25f / (float)t->level[0].h, &e);
  aniso_sample(t, &q, (float)((i + 0.5) / t->level[0].w), (float)((j + 0.5) / t->level[0].h), &e, o);
  for (c = 0; c < 4; c++) out[c] = (double)o[c];
}

/* The exact value of filter f at (u, v), and the largest difference between the texels it
   weighs (what a coordinate error scales). */
static void exact_value(const aniso_texture *t, const aniso_sampler *s, double u, double v, double out[4],
                        double *spread) {
  int w = t->level[0].w, h = t->level[0].h, c, k;
  double p[4][4];
  if (s->filter == ANISO_FILTER_NEAREST) {
    texel(t, s, gl_wrap((long long)floor(u * w), w, s->wrap_u), gl_wrap((long long)floor(v * h), h, s->wrap_v), out);
    *spread = 0;
    return;
  } else {
    double x = u * w - 0.5, y = v * h - 0.5, fx = floor(x), fy = floor(y), a = x - fx, b = y - fy;
    long long i = (long long)fx, j = (long long)fy;
    texel(t, s, gl_wrap(i, w, s->wrap_u), gl_wrap(j, h, s->wrap_v), p[0]);
    texel(t, s, gl_wrap(i + 1, w, s->wrap_u), gl_wrap(j, h, s->wrap_v), p[1]);
    texel(t, s, gl_wrap(i, w, s->wrap_u), gl_wrap(j + 1, h, s->wrap_v), p[2]);
    texel(t, s, gl_wrap(i + 1, w, s->wrap_u), gl_wrap(j + 1, h, s->wrap_v), p[3]);
    *spread = 0;
    for (c = 0; c < 4; c++) {
      out[c] = (1 - b) * ((1 - a) * p[0][c] + a * p[1][c]) + b * ((1 - a) * p[2][c] + a * p[3][c]);
      for (k = 1; k < 4; k++) *spread = fmax(*spread, fabs(p[k][c] - p[0][c]));
    }
  }
}

/* The coordinate error the header states, in texels along a side of n (u at the pixel,
   u0 at its block's first column, dudx its step): in float-only builds 2^-22 of u's
   change since u0 (at most 16: beyond, the pixel's own reduction), of its step times 64,
   and where Dn cancels 2^-30 k (|u| + 1), k Dn's conditioning; in the double builds
   2^-40 k (|u| + 1). */
static double stated_error(const aniso_map *m, int x, int y, double u, double u0, double dudx, int n) {
  double px = x + 0.5, py = y + 0.5, dn = m->g * px + m->h * py + m->i;
  double k = (fabs(m->g * px) + fabs(m->h * py) + fabs(m->i)) / fabs(dn);
#if defined(ANISO_FLOAT_ONLY_ACTIVE)
  return n * (ldexp(fmin(fabs(u - u0), 16) + 2 + 64 * fabs(dudx), -22) + ldexp(k * (fabs(u) + 1), -30));
#else
  (void)u0;
  (void)dudx;
  return n * ldexp(k * (fabs(u) + 1), -40);
#endif
}
/* u and v of pixel (x, y)'s centre, of the next column's and of its block's first column's. */
static int map_uvs(const aniso_map *m, int x, int y, double uv[2], double next[2], double first[2]) {
  return aniso_map_uv(m, x + 0.5, y + 0.5, &uv[0], &uv[1]) && aniso_map_uv(m, x + 1.5, y + 0.5, &next[0], &next[1]) &&
         aniso_map_uv(m, (x & ~63) + 0.5, y + 0.5, &first[0], &first[1]);
}

/* What compare_codes saw: codes compared, those that differ from the float output's, those
   more than one code from it, those that differ away from a rounding edge, the largest difference,
   the pixels that differ where the row is shaded in two spans; in the scalar builds the pixels
   whose codes differ from the library's float encoders of the float output (what the float path
   writes: none where the integer blends did not run). */
typedef struct codes_seen {
  int codes, differ, beyond, far, worst, split, moved;
} codes_seen;

/* Whether linear x lies within the integer blends' bound of a rounding edge of its code (THE LEAN PATH): the codes'
   blend's 2^-13 (d_u + d_v) + 0.003 of a code, d_u and d_v at most the levels n, or the 16-bit values' 2^-13 (d_u +
   d_v) + 2^-16 in linear units, d_u and d_v at most 1; sides: how many of d_u and d_v may be their most; the probe
   filters (probes) add their mean's rounding to 16 bits, 2^-17. */
static int near_edge(double x, int enc, int levels, int sides, int probes) {
  double e = (enc ? srgb_encode(x) : x) * levels, d = sides * ldexp(1, -13) + ldexp(1, -16) + probes * ldexp(1, -17);
  return fabs(e - floor(e) - 0.5) < sides * levels * ldexp(1, -13) + 0.003 ||
         code_of(x - d, enc, levels) != code_of(x + d, enc, levels);
}

/* The 8-bit outputs of row y (RGBA8 linear and sRGB, RGB565 linear, sRGB, sRGB swapped, linear
   swapped) against the span's float output row (-7 where not written) encoded exactly: within
   one code, and different only near a rounding edge (near_edge; sides 2, or 1 where the texels
   change along u alone). Each row is also shaded in two spans, cut anywhere: the same codes. */
static void compare_codes(const aniso_cache *cache, const aniso_texture *t, const aniso_sampler *s, int y,
                          const float *row, int sides, const char *what, codes_seen *seen) {
  static unsigned char row8[SW * 4], cut8[SW * 4];
  static unsigned short row565[SW], cut565[SW];
  int i, x, c, cut = 1 + (y * 37 + 11) % (SW - 2); /* not rnd(): the later tests' planes stay */
  for (i = 0; i < 6; i++) {
    int flags = i == 2   ? 0
                : i == 3 ? ANISO_RGB565_SRGB
                : i == 4 ? ANISO_RGB565_SRGB | ANISO_RGB565_SWAP
                         : ANISO_RGB565_SWAP;
    memset(row8, 7, sizeof row8), memset(cut8, 7, sizeof cut8), memset(row565, 7, sizeof row565);
    memset(cut565, 7, sizeof cut565);
    if (i < 2) {
      aniso_shade_span_rgba8(cache, t, s, y, 0, SW, row8, i);
      aniso_shade_span_rgba8(cache, t, s, y, 0, cut, cut8, i);
      aniso_shade_span_rgba8(cache, t, s, y, cut, SW - cut, cut8 + 4 * cut, i);
    } else {
      aniso_shade_span_rgb565(cache, t, s, y, 0, SW, row565, flags);
      aniso_shade_span_rgb565(cache, t, s, y, 0, cut, cut565, flags);
      aniso_shade_span_rgb565(cache, t, s, y, cut, SW - cut, cut565 + cut, flags);
    }
    for (x = 0; x < SW; x++)
      seen->split += i < 2 ? memcmp(row8 + 4 * x, cut8 + 4 * x, 4) != 0 : row565[x] != cut565[x];
    for (x = 0; x < SW; x++) {
      if (row[4 * x] == -7.0f) continue;
#if ANISO__ENCODE_GROUP == 1
      {
        unsigned char b[4];
        unsigned short v;
        if (i < 2) aniso__encode_rgba8(row + 4 * x, i ? t->srgb_threshold : NULL, b);
        else aniso__encode_rgb565(row + 4 * x, flags, &v);
        seen->moved += i < 2 ? memcmp(b, row8 + 4 * x, 4) != 0 : v != row565[x];
      }
#endif
      for (c = 0; c < (i < 2 ? 4 : 3); c++) {
        int levels = i < 2 ? 255 : c == 1 ? 63 : 31, got, want, d, enc = (i == 1 || i == 3 || i == 4) && c < 3;
        unsigned v565 = i >= 4 ? (unsigned)((row565[x] >> 8) | ((row565[x] & 0xFFu) << 8)) : row565[x];
        got = i < 2 ? row8[4 * x + c] : (int)(c == 0 ? v565 >> 11 : c == 1 ? (v565 >> 5) & 63u : v565 & 31u);
        want = code_of((double)row[4 * x + c], enc, levels);
        d = abs(got - want);
        seen->worst = d > seen->worst ? d : seen->worst;
        seen->beyond += d > 1;
        if (d) {
          double e = (enc ? srgb_encode((double)row[4 * x + c]) : (double)row[4 * x + c]) * levels;
          seen->differ++;
          if (!near_edge((double)row[4 * x + c], enc, levels, sides,
                         s->filter == ANISO_FILTER_ANISOTROPIC || s->filter == ANISO_FILTER_EWA_FAST) &&
              seen->far++ < 5)
            fprintf(stderr, "%s: filter %d output %d pixel (%d, %d) channel %d: %d, float %.4f\n", what,
                    (int)s->filter, i, x, y, c, got, e);
        }
        seen->codes++;
      }
    }
  }
}
static void check_codes(const char *what, const codes_seen *seen) {
  printf("%s: 8-bit outputs within %d of the float output encoded (%d of %d codes differ, each where the float's "
         "value lies within the bound of a rounding edge)\n",
         what, seen->worst, seen->differ, seen->codes);
  CHECK_MSG(seen->beyond == 0, "%s: %d 8-bit channels more than one code from the float output encoded", what,
            seen->beyond);
  CHECK_MSG(seen->far == 0, "%s: %d 8-bit channels differ from the float output encoded away from a rounding edge",
            what, seen->far);
  CHECK_MSG(seen->codes > 0, "%s: codes compared", what);
  CHECK_MSG(seen->split == 0, "%s: %d pixels differ where their row is shaded in two spans", what, seen->split);
}

static void test_precision(void) {
  static float row[SW * 4];
  static unsigned char bytes[256 * 256 * 4];
  static unsigned short rgb565[256 * 256];
  int plane, checked = 0, skipped = 0, worst = 0, bad = 0;
  codes_seen seen = {0, 0, 0, 0, 0, 0, 0};
  for (plane = 0; plane < 70; plane++) {
    aniso_map map;
    aniso_texture t;
    aniso_cache cache;
    int sizes[4] = {1, 7, 64, 256}, kind = plane % KINDS, srgb = (plane / KINDS) & 1, f, y, x, c;
    int w = plane < 40 ? sizes[plane % 4] : 1 + (int)(rnd() * 256),
        h = plane < 40 ? sizes[(plane / 4) % 4] : 1 + (int)(rnd() * 256);
    if (kind == KIND_RGBA32F) srgb = 0;
    if (!random_plane(&map, 0.1 + 3 * rnd()) || !make_texture(&t, kind, w, h, srgb, bytes, rgb565) ||
        aniso_cache_init(&cache, (aniso_method)(plane % ANISO_METHOD_COUNT), ANISO_FLOAT, &map, SW, SH) != ANISO_OK) {
      CHECK_MSG(0, "plane %d: set-up failed", plane);
      continue;
    }
    for (f = ANISO_FILTER_NEAREST; f <= ANISO_FILTER_BILINEAR; f++) {
      aniso_sampler s;
      sampler_of(&s, (aniso_filter)f, (aniso_wrap)(plane % 4), (aniso_wrap)((plane / 4 + f) % 4));
      for (y = 0; y < SH; y++) {
        for (x = 0; x < SW * 4; x++) row[x] = -7.0f;
        aniso_shade_span(&cache, &t, &s, y, 0, SW, row);
        compare_codes(&cache, &t, &s, y, row, 2, kind_name[kind], &seen);
        for (x = 0; x < SW; x++) { /* the float output against the exact value */
          double uv[2], next[2], first[2], u, v, exact[4], spread, eu, ev;
          if (row[4 * x] == -7.0f || !map_uvs(&map, x, y, uv, next, first)) continue;
          u = uv[0], v = uv[1];
          eu = stated_error(&map, x, y, u, first[0], next[0] - u, w);
          ev = stated_error(&map, x, y, v, first[1], next[1] - v, h);
          exact_value(&t, &s, u, v, exact, &spread);
          if (f == ANISO_FILTER_NEAREST) { /* either neighbour within the error of an edge */
            double fu = u * w - floor(u * w), fv = v * h - floor(v * h);
            if (fu < eu || fu > 1 - eu || fv < ev || fv > 1 - ev) {
              skipped++;
              continue;
            }
          }
          for (c = 0; c < 4; c++) {
            int enc = srgb && c < 3, got, want, d;
            double moved = (eu + ev) * spread * (enc ? srgb_slope(exact[c]) : 1.0) * 255;
            if (eu >= 0.001 || ev >= 0.001 || moved >= 0.5) {
              skipped++;
              continue;
            }
            got = code_of((double)row[4 * x + c], enc, 255);
            want = code_of(exact[c], enc, 255);
            d = abs(got - want);
            worst = d > worst ? d : worst;
            if (d > 1 && bad++ < 5)
              fprintf(stderr, "plane %d (%s %dx%d, wraps %d %d) filter %d pixel (%d, %d) channel %d: %d, exact %d\n",
                      plane, kind_name[kind], w, h, (int)s.wrap_u, (int)s.wrap_v, f, x, y, c, got, want);
            checked++;
          }
        }
      }
    }
    aniso_cache_free(&cache);
    aniso_texture_free(&t);
  }
  printf("precision: %d channels within %d code(s) of the exact value (%d left out by the stated error)\n", checked,
         worst, skipped);
  CHECK_MSG(bad == 0, "%d channels more than one code from the exact value", bad);
  check_codes("precision's planes", &seen);
  CHECK_MSG(checked > skipped, "most channels should be checked: %d checked, %d left out", checked, skipped);
}


/* The integer blends where the texels change along u alone, by the whole range of each
   channel (a 4 x 1 texture of black and white, repeated, seen through an affine map that
   sweeps the weights, negative u too): each code within the one-side bound of the float's,
   for RGBA8 and RGB565 texels (linear) and RGBA16 ones (linear and from sRGB bytes). */
static void test_integer_ramp(void) {
  static const double screen[8] = {0, 0, SW, 0, SW, SH, 0, SH};
  static const double uv[8] = {-3.7, 0.1, -3.7 + (double)SW * 0.00371, 0.1,
                               -3.7 + (double)SW * 0.00371 + (double)SH * 0.0213, 0.9, -3.7 + (double)SH * 0.0213, 0.9};
  static const char *const name[4] = {"RGBA8 ramp", "RGB565 ramp", "RGBA16 ramp", "RGBA16 ramp from sRGB"};
  static float row[SW * 4];
  unsigned char bytes[16];
  unsigned short rgb565[4];
  int kind, i, y, x;
  for (i = 0; i < 4; i++) {
    unsigned char on = (unsigned char)(i & 1 ? 255 : 0);
    bytes[4 * i] = bytes[4 * i + 2] = on, bytes[4 * i + 1] = bytes[4 * i + 3] = (unsigned char)(255 - on);
    rgb565[i] = (unsigned short)(i & 1 ? 0xF81Fu : 0x07E0u);
  }
  for (kind = 0; kind < 4; kind++) {
    aniso_map map;
    aniso_texture t;
    aniso_cache cache;
    aniso_sampler s;
    aniso_mip_level level;
    codes_seen seen = {0, 0, 0, 0, 0, 0, 0};
    int storage = kind < 3 ? kind : 2, srgb = kind == 3;
    level.w = 4, level.h = 1, level.stride = 0;
    level.pixels = storage == 1 ? (const void *)rgb565 : (const void *)bytes;
    if (aniso_map_from_quad(&map, screen, uv) != ANISO_OK ||
        (storage < 2 ? aniso_texture_init_mips_as_with(&t, storage ? ANISO_STORAGE_RGB565 : ANISO_STORAGE_RGBA8, &level,
                                                       1, srgb, NULL)
                     : aniso_texture_init_rgba8(&t, bytes, 4, 1, 0, srgb)) != ANISO_OK) {
      CHECK_MSG(0, "ramp %d: set-up failed", kind);
      continue;
    }
    if (aniso_cache_init(&cache, ANISO_CACHE_SEPARABLE, ANISO_FLOAT, &map, SW, SH) != ANISO_OK) {
      CHECK_MSG(0, "ramp %d: set-up failed", kind);
      aniso_texture_free(&t);
      continue;
    }
    sampler_of(&s, ANISO_FILTER_BILINEAR, ANISO_WRAP_REPEAT, ANISO_WRAP_REPEAT);
    for (y = 0; y < SH; y++) {
      for (x = 0; x < SW * 4; x++) row[x] = -7.0f;
      aniso_shade_span(&cache, &t, &s, y, 0, SW, row);
      compare_codes(&cache, &t, &s, y, row, 1, name[kind], &seen);
    }
    aniso_cache_free(&cache);
    aniso_texture_free(&t);
    check_codes(name[kind], &seen);
    CHECK_MSG(seen.codes == SW * SH * (2 * 4 + 4 * 3), "%s: every pixel written (%d codes)", name[kind], seen.codes);
#if ANISO__ENCODE_GROUP == 1
    CHECK_MSG(seen.moved > 0, "%s: no code differs from the float path's (the integer blends ran?)", name[kind]);
#endif
  }
}

#if ANISO__ENCODE_GROUP == 1
/* The scalar builds' integer encoders of 16-bit linear values (THE LEAN PATH) against the float encoders of the
   value times the 16-bit unit: every value, every code the same. */
static void test_codes16(void) {
  static const unsigned char one[4] = {0, 0, 0, 255};
  aniso_texture t;
  unsigned x, bad = 0;
  if (aniso_texture_init_rgba8(&t, one, 1, 1, 0, 1) != ANISO_OK) {
    CHECK_MSG(0, "codes16: set-up failed");
    return;
  }
  for (x = 0; x < 65536; x++) {
    float f = (float)x * t.unit;
    bad += aniso__srgb_byte16(x) != aniso__srgb_byte_of(f, t.srgb_threshold);
    bad += aniso__linear_code16(x, 255u) != aniso__linear_byte(f);
    bad += aniso__linear_code16(x, 31u) != aniso__code565(f, 0, 31);
    bad += aniso__linear_code16(x, 63u) != aniso__code565(f, 0, 63);
    bad += aniso__srgb_code16(x, 31u) != aniso__code565(f, 1, 31);
    bad += aniso__srgb_code16(x, 63u) != aniso__code565(f, 1, 63);
  }
  aniso_texture_free(&t);
  printf("codes of 16-bit values: %u of 6 x 65536 differ from the float encoders'\n", bad);
  CHECK_MSG(bad == 0, "%u codes of 16-bit values differ from the float encoders'", bad);
}
#endif

/* The 8-bit outputs of every row of a plane against its float output (compare_codes). */
static void compare_plane(const aniso_cache *cache, const aniso_texture *t, const aniso_sampler *s, int sides,
                          const char *what, codes_seen *seen) {
  static float row[SW * 4];
  int y, x;
  for (y = 0; y < SH; y++) {
    for (x = 0; x < SW * 4; x++) row[x] = -7.0f;
    aniso_shade_span(cache, t, s, y, 0, SW, row);
    compare_codes(cache, t, s, y, row, sides, what, seen);
  }
}

/* Filter f over random planes (the texture repeated every scale to scale + 4 scale world units) of textures of
   the kinds given, linear and sRGB, into every output: power-of-two sizes that repeat (the taps in fixed point) and
   other sizes and wraps, border taps among them; compare_codes' bounds with sides sides. */
/* wide: power-of-two textures 2,048 or 4,096 texels across and at most 8 down, repeating (the fixed-point taps of
   a mask wider than 2^10 texels), else any size up to 256 and every wrap. */
static void integer_planes(aniso_filter f, const int *kinds, int n, int planes, double scale, int sides, int wide,
                           codes_seen *seen) {
  static unsigned char bytes[256 * 256 * 4];
  static unsigned short rgb565[256 * 256];
  int plane;
  for (plane = 0; plane < planes; plane++) {
    aniso_map map;
    aniso_texture t;
    aniso_cache cache;
    aniso_sampler s;
    int kind = kinds[plane % n], repeats = wide || plane % 3 != 2;
    int w = wide ? 2048 << (plane & 1) : repeats ? 1 << (int)(rnd() * 9) : 1 + (int)(rnd() * 256),
        h = wide ? 1 << (int)(rnd() * 4) : repeats ? 1 << (int)(rnd() * 9) : 1 + (int)(rnd() * 256);
    if (!random_plane(&map, scale * (1 + 4 * rnd())) ||
        !make_texture(&t, kind, w, h, (plane / n) & 1, bytes, rgb565) ||
        aniso_cache_init(&cache, (aniso_method)(plane % ANISO_METHOD_COUNT), ANISO_FLOAT, &map, SW, SH) != ANISO_OK) {
      CHECK_MSG(0, "filter %d plane %d: set-up failed", (int)f, plane);
      continue;
    }
    sampler_of(&s, f, repeats ? ANISO_WRAP_REPEAT : (aniso_wrap)(rnd() * 4),
               repeats ? ANISO_WRAP_REPEAT : (aniso_wrap)(rnd() * 4));
    compare_plane(&cache, &t, &s, sides, kind_name[kind], seen);
    aniso_cache_free(&cache);
    aniso_texture_free(&t);
  }
}

/* BILINEAR and TRILINEAR (the float-only builds' quick loops, their taps wrapped in integers) on odd sizes, each
   pair of the wraps that the quick loops serve (repeat, mirror, clamp) and border, RGBA16 from sRGB bytes and
   linear RGB565 texels: compare_codes' bounds. */
static void test_odd_wraps(void) {
  static const int sizes[4][2] = {{7, 5}, {48, 40}, {3, 1}, {97, 2}};
  static unsigned char bytes[97 * 40 * 4];
  static unsigned short rgb565[97 * 40];
  codes_seen seen = {0, 0, 0, 0, 0, 0, 0};
  int wraps, f, plane = 0;
  for (f = ANISO_FILTER_BILINEAR; f <= ANISO_FILTER_TRILINEAR; f++)
    for (wraps = 0; wraps < 16; wraps++, plane++) {
      aniso_map map;
      aniso_texture t;
      aniso_cache cache;
      aniso_sampler s;
      int kind = plane & 1 ? KIND_RGB565 : KIND_RGBA16, w = sizes[plane % 4][0], h = sizes[plane % 4][1];
      if (!random_plane(&map, f == ANISO_FILTER_BILINEAR ? 0.2 : 0.05) ||
          !make_texture(&t, kind, w, h, kind == KIND_RGBA16, bytes, rgb565) ||
          aniso_cache_init(&cache, ANISO_CACHE_SEPARABLE, ANISO_FLOAT, &map, SW, SH) != ANISO_OK) {
        CHECK_MSG(0, "odd wraps, plane %d: set-up failed", plane);
        continue;
      }
      sampler_of(&s, (aniso_filter)f, (aniso_wrap)(wraps % 4), (aniso_wrap)(wraps / 4));
      compare_plane(&cache, &t, &s, f == ANISO_FILTER_BILINEAR ? 2 : 3, kind_name[kind], &seen);
      aniso_cache_free(&cache);
      aniso_texture_free(&t);
    }
  check_codes("odd sizes, every wrap", &seen);
}

/* The spans' integer blends (THE LEAN PATH) on random planes (integer_planes): BILINEAR of RGBA8 and RGB565 texels
   (built and viewed) and of RGBA16 texels; TRILINEAR of RGBA16, RGBA8 and RGB565 texels, its bound with three sides
   (d_u, d_v and the levels' difference), and in the scalar builds some codes off the float path's (the integer
   blends ran); ANISOTROPIC's and EWA_FAST's probes (scalar builds: in integers into bytes or RGB565, a probe's bound a
   mean's; each filter's own check that its integer reads ran: ANISOTROPIC sums its probes in integers); BILINEAR and the probes on levels 2,048 and 4,096 wide (the taps' bits of masks beyond 2^10); then the
   ramps and the 16-bit encoders. */
static void test_integer_blends(void) {
  static const int packed[5] = {KIND_RGBA8, KIND_RGB565, KIND_VIEW8, KIND_VIEW565, KIND_RGBA16};
  static const int levels[3] = {KIND_RGBA16, KIND_RGBA8, KIND_RGB565};
  static const int probed[4] = {KIND_RGBA16, KIND_RGBA8, KIND_RGB565, KIND_VIEW565};
  codes_seen seen = {0, 0, 0, 0, 0, 0, 0}, tri = {0, 0, 0, 0, 0, 0, 0}, probes = {0, 0, 0, 0, 0, 0, 0};
  codes_seen fast = {0, 0, 0, 0, 0, 0, 0};
  codes_seen wide = {0, 0, 0, 0, 0, 0, 0};
  integer_planes(ANISO_FILTER_BILINEAR, packed, 5, 36, 0.1, 2, 0, &seen);
  check_codes("integer blends", &seen);
  integer_planes(ANISO_FILTER_TRILINEAR, levels, 3, 12, 0.02, 3, 0, &tri);
  check_codes("integer trilinear", &tri);
#if ANISO__ENCODE_GROUP == 1
  CHECK_MSG(tri.moved > 0, "integer trilinear: no code differs from the float path's (the integer blends ran?)");
#endif
  integer_planes(ANISO_FILTER_ANISOTROPIC, probed, 4, 8, 0.02, 2, 0, &probes);
  check_codes("integer probes, ANISOTROPIC", &probes);
  integer_planes(ANISO_FILTER_EWA_FAST, probed, 4, 8, 0.02, 2, 0, &fast);
  check_codes("integer probes, EWA_FAST", &fast);
  integer_planes(ANISO_FILTER_BILINEAR, probed, 4, 4, 1.0, 2, 1, &wide);
  integer_planes(ANISO_FILTER_ANISOTROPIC, probed, 4, 4, 1.0, 2, 1, &wide);
  integer_planes(ANISO_FILTER_EWA_FAST, probed, 4, 4, 1.0, 2, 1, &wide);
  check_codes("integer taps, levels 2,048 and 4,096 wide", &wide);
#if ANISO__ENCODE_GROUP == 1
  CHECK_MSG(probes.moved > 0, "ANISOTROPIC's integer probes: no code differs from the float path's (they ran?)");
  CHECK_MSG(fast.moved > 0, "EWA_FAST's integer probes: no code differs from the float path's (they ran?)");
#endif
  test_integer_ramp();
#if ANISO__ENCODE_GROUP == 1
  test_codes16();
#endif
}

#if defined(ANISO_FLOAT_ONLY_ACTIVE)
/* The quick NEAREST's floor of one sign (aniso__floor_signed, its terms as aniso__quick_signs sets them) against
   floorf: integers and the floats either side of them, and random floats of every scale up to 2^21, both signs. */
static void test_floor_signed(void) {
  int k, e, bad = 0, tried = 0;
  for (k = 0; k < 4000; k++) {
    float x;
    e = k % 52 - 30; /* 2^-30 to 2^21 */
    x = k % 3 ? (float)ldexp(0.5 + 0.5 * fmod(k * 0.6180339887, 1.0), e) : (float)(k % 2000); /* (not rnd()) */
    for (e = -1; e <= 1; e++) {
      float y = e ? nextafterf(x, e < 0 ? -1e30f : 1e30f) : x, z = -y;
      if (y > 0.0f) bad += aniso__floor_signed(y, 1.0f, 0) != (int)floorf(y), tried++;
      if (z < 0.0f) bad += aniso__floor_signed(z, -0.99999994f, -1) != (int)floorf(z), tried++;
    }
  }
  bad += aniso__floor_signed(0.0f, 1.0f, 0) != 0 || aniso__floor_signed(-0.0f, 1.0f, 0) != 0;
  printf("floor of one sign: %d of %d floats differ from floorf\n", bad, tried + 2);
  CHECK_MSG(bad == 0, "aniso__floor_signed: %d floats differ from floorf", bad);
  /* the texel numbers of two such floors under masks (aniso__signed_texel), each sign of each, against floorf's */
  for (k = bad = tried = 0; k < 4000; k++) {
    const int mask_w = (1 << (k % 9)) - 1, mask_h = (1 << (k / 9 % 7)) - 1;
    const float u = (float)ldexp(fmod(k * 0.6180339887, 1.0), k % 22);
    const float v = (float)ldexp(fmod(k * 0.41421356, 1.0), k % 19);
    for (e = 0; e < 4; e++) {
      aniso__signed_floor q;
      const float su = e & 1 ? -u : u, sv = e & 2 ? -v : v;
      size_t want = (size_t)((int)floorf(sv) & mask_h) * (size_t)(mask_w + 1) + (size_t)((int)floorf(su) & mask_w);
      size_t flip;
      if (su == 0.0f || sv == 0.0f) continue;
      q.m[0] = su < 0.0f ? -0.99999994f : 1.0f, q.f[0] = su < 0.0f ? -1 : 0;
      q.m[1] = sv < 0.0f ? -0.99999994f : 1.0f, q.f[1] = sv < 0.0f ? -1 : 0;
      flip = aniso__signed_flip(&q, mask_w, mask_h);
      bad += aniso__signed_texel(su, sv, q.m[0], q.m[1], mask_w, mask_h, flip) != want;
      tried++;
    }
  }
  printf("texel numbers of two such floors under masks: %d of %d differ from floorf's\n", bad, tried);
  CHECK_MSG(bad == 0 && tried > 15000, "aniso__signed_texel: %d of %d texel numbers differ from floorf's", bad, tried);
}

/* The float-only coordinates themselves against the map in double (modulo 2, the period
   that serves repeat and mirror), in units of the stated error, over random planes: three
   ways, the spans' walk (aniso__uv_chunk: the quick walk of its groups where it serves) of
   BILINEAR (groups of 32, 16 and 8) and of NEAREST (first the whole 64 columns), and each
   pixel's own (aniso__columns_uv, the way of the other groups). */
static void test_coordinate_error(void) {
  static const char *const way_name[3] = {"BILINEAR's walk", "NEAREST's walk", "each pixel's own way"};
  int plane, y, x, c, measured = 0, quick[2] = {0, 0}, whole = 0, way;
  double worst[3] = {0, 0, 0}, worst_abs = 0;
  for (plane = 0; plane < 60; plane++) {
    aniso_map map;
    aniso_cache cache;
    aniso_sampler s;
    aniso_texture t;
    aniso__params p[2];
    float px[4] = {0, 0, 0, 0};
    if (!random_plane(&map, 0.02 + 3 * rnd()) ||
        aniso_cache_init(&cache, ANISO_CACHE_SEPARABLE, ANISO_FLOAT, &map, SW, SH) != ANISO_OK)
      continue;
    CHECK(aniso_texture_init_rgba32f(&t, px, 1, 1, 0) == ANISO_OK);
    for (way = 0; way < 2; way++) {
      sampler_of(&s, way ? ANISO_FILTER_NEAREST : ANISO_FILTER_BILINEAR, ANISO_WRAP_REPEAT, ANISO_WRAP_MIRROR);
      aniso__params_from(&t, &s, &p[way]);
    }
    for (y = 0; y < SH; y++) {
      aniso__uv_walk walk[2];
      aniso__coords src[2];
      aniso__uv_columns b;
      for (way = 0; way < 2; way++) {
        src[way].map = &cache.map, src[way].cache = &cache, src[way].y = y, src[way].u = src[way].v = NULL;
        src[way].walk = &walk[way];
        aniso__uv_walk_start(&walk[way], &cache, y);
      }
      for (x = 0; x < SW; x++) { /* a pixel a call: each walk then says whether it took a quick group */
        float fu[2][2], one[2], dn;
        double u[2], u1[2], u0[2];
        aniso__pixels inside, mapped[2];
        for (way = 0; way < 2; way++) {
          src[way].x = x;
          mapped[way] = aniso__uv_chunk(&src[way], &p[way], 1, 0.0f, 0.0f, &fu[way][0], &fu[way][1], &inside);
          quick[way] += walk[way].quick;
        }
        whole += walk[1].quick && walk[1].group_len == 64;
        if (x % 64 == 0) aniso__uv_columns_at(&walk[0].row, x, &p[0], &b);
        if (!map_uvs(&map, x, y, u, u1, u0)) continue;
        for (way = 0; way < 3; way++) {
          if (way == 2 ? !aniso__columns_uv(&b, x % 64, &one[0], &one[1], &dn) : !mapped[way]) continue;
          for (c = 0; c < 2; c++) {
            double d = (double)(way == 2 ? one[c] : fu[way][c]) - u[c];
            double e = stated_error(&map, x, y, u[c], u0[c], u1[c] - u[c], 1);
            d -= 2 * floor(0.5 * d + 0.5);
            measured++;
            worst[way] = fmax(worst[way], fabs(d) / e);
            if (e < 1e-3) worst_abs = fmax(worst_abs, fabs(d));
          }
        }
      }
    }
    aniso_cache_free(&cache);
    aniso_texture_free(&t);
  }
  printf("float-only coordinates: %d measured, largest error of the stated one %.3g in BILINEAR's walk (%d pixels of "
         "%d in its quick groups), %.3g in NEAREST's (%d in its quick groups, %d of them in groups of 64), %.3g "
         "each pixel's own way (%.3g of the texture where it states less than 1e-3)\n",
         measured, worst[0], quick[0], 60 * SW * SH, worst[1], quick[1], whole, worst[2], worst_abs);
  CHECK_MSG(measured > 100000, "only %d coordinates measured", measured);
  for (way = 0; way < 3; way++)
    CHECK_MSG(worst[way] <= 1.0, "the float-only coordinates err by %g of the stated error in %s", worst[way],
              way_name[way]);
  CHECK_MSG(quick[0] > 60 * SW * SH * 3 / 4 && quick[1] > 60 * SW * SH * 3 / 4,
            "only %d and %d pixels took the quick walk", quick[0], quick[1]);
  CHECK_MSG(whole > 60 * SW * SH / 4, "only %d pixels took NEAREST's groups of 64", whole);
}
#endif

/* ---- 3. issue 25's float-only case --------------------------------------------------------- */

static void test_tilted_block(void) {
  static const aniso_map map = {59.118565019067574,  -2.7822829428735645, -5090.2412868543215,
                                -238.63632450846978, -212.35913971098984, 10531.311895491603,
                                5.9461670167580563,  14.155243469213103,  -376.41086488226841};
  float px[7 * 7 * 4], row[97 * 4], want[4];
  aniso_texture t;
  aniso_cache cache;
  aniso_sampler s;
  double u, v;
  int k, i, j;
  for (k = 0; k < 7 * 7 * 4; k++) px[k] = (float)k / 196.0f; /* every texel its own value */
  CHECK(aniso_texture_init_rgba32f(&t, px, 7, 7, 0) == ANISO_OK);
  CHECK(aniso_cache_init(&cache, ANISO_CACHE_SEPARABLE, ANISO_FLOAT, &map, 97, 61) == ANISO_OK);
  sampler_of(&s, ANISO_FILTER_NEAREST, ANISO_WRAP_MIRROR, ANISO_WRAP_CLAMP);
  aniso_shade_span(&cache, &t, &s, 26, 0, 97, row);
  CHECK(aniso_map_uv(&map, 60.5, 26.5, &u, &v));
  i = gl_wrap((long long)floor(u * 7), 7, ANISO_WRAP_MIRROR);
  j = gl_wrap((long long)floor(v * 7), 7, ANISO_WRAP_CLAMP);
  for (k = 0; k < 4; k++) want[k] = px[4 * (7 * j + i) + k];
  CHECK_MSG(i == 2 && j == 0, "the exact texel is (%d, %d)", i, j);
  CHECK_MSG(memcmp(row + 4 * 60, want, sizeof want) == 0, "pixel (60, 26) reads %g, texel (%d, %d) is %g",
            (double)row[4 * 60], i, j, (double)want[0]);
  aniso_cache_free(&cache);
  aniso_texture_free(&t);
}

/* ---- 4. NEAREST's copies of packed texels ----------------------------------------------- */

/* Where a packed texel's own value is the output's code (RGBA8 into bytes, RGB565 into RGB565
   unswapped, each with the texture's encoding), NEAREST's spans copy it: every stored value,
   decoded and encoded again by the float path, must come back. A 256 x 256 texture holds
   every RGB565 value and every byte in each RGBA8 channel; the screen maps pixel centres to
   texel centres. The other pairings are encoded: checked against the float output too. Then
   the same on a floor receding to a horizon (the quick walk's NEAREST, aniso__quick_nearest),
   and every row also in two spans cut anywhere; and RGBA16 of one alpha on that floor. */
static void test_copied_texels(void) {
  static unsigned char bytes[256 * 256 * 4], row8[256 * 4], cut8[256 * 4];
  static unsigned short rgb565[256 * 256], row565[256], cut565[256];
  static float rowf[256 * 4];
  static const double screen[8] = {96, 64, 160, 64, 256, 256, 0, 256}, quad[8] = {0, 0, 4, 0, 4, 4, 0, 4};
  aniso_map map[2] = {{1.0 / 256, 0, 0, 0, 1.0 / 256, 0, 0, 0, 1}}; /* texel for pixel; a floor to a horizon */
  aniso_sampler s;
  aniso_mip_level level;
  int k, y, srgb, out_srgb, x, c, m, wrong8 = 0, wrong565 = 0, copied8 = 0, copied565 = 0, split = 0;
  for (k = 0; k < 256 * 256; k++) {
    bytes[4 * k] = (unsigned char)k, bytes[4 * k + 1] = (unsigned char)(k >> 8);
    bytes[4 * k + 2] = (unsigned char)(k * 37 >> 3), bytes[4 * k + 3] = (unsigned char)(255 - (k & 255));
    rgb565[k] = (unsigned short)k;
  }
  CHECK(aniso_map_from_quad(&map[1], screen, quad) == ANISO_OK);
  sampler_of(&s, ANISO_FILTER_NEAREST, ANISO_WRAP_REPEAT, ANISO_WRAP_REPEAT);
  level.w = level.h = 256, level.stride = 0;
  for (m = 0; m < 2; m++) {
    aniso_cache cache;
    CHECK(aniso_cache_init(&cache, ANISO_CACHE_SEPARABLE, ANISO_FLOAT, &map[m], 256, 256) == ANISO_OK);
    for (srgb = 0; srgb < 2; srgb++)
      for (k = 0; k < 2; k++) {
        aniso_texture t;
        level.pixels = k ? (const void *)rgb565 : (const void *)bytes;
        CHECK(aniso_texture_init_mips_as_with(&t, k ? ANISO_STORAGE_RGB565 : ANISO_STORAGE_RGBA8, &level, 1, srgb,
                                              NULL) == ANISO_OK);
        for (out_srgb = 0; out_srgb < 2; out_srgb++)
          for (y = 0; y < 256; y++) {
            int cut = 1 + (y * 37 + 11) % 254; /* the row also in two spans, cut there: the same codes */
            for (x = 0; x < 256 * 4; x++) rowf[x] = -7.0f;
            aniso_shade_span(&cache, &t, &s, y, 0, 256, rowf);
            memset(row8, 7, sizeof row8), memset(cut8, 7, sizeof cut8), memset(row565, 7, sizeof row565);
            memset(cut565, 7, sizeof cut565);
            if (!k) {
              aniso_shade_span_rgba8(&cache, &t, &s, y, 0, 256, row8, out_srgb);
              aniso_shade_span_rgba8(&cache, &t, &s, y, 0, cut, cut8, out_srgb);
              aniso_shade_span_rgba8(&cache, &t, &s, y, cut, 256 - cut, cut8 + 4 * cut, out_srgb);
              split += memcmp(row8, cut8, sizeof row8) != 0;
              for (x = 0; x < 256; x++)
                for (c = 0; c < 4 && rowf[4 * x] != -7.0f; c++) {
                  int want = code_of((double)rowf[4 * x + c], c < 3 && out_srgb, 255);
                  wrong8 += row8[4 * x + c] != want;
                  copied8 += !m && srgb == out_srgb && row8[4 * x + c] == bytes[4 * (256 * y + x) + c];
                }
              continue;
            }
            aniso_shade_span_rgb565(&cache, &t, &s, y, 0, 256, row565, out_srgb ? ANISO_RGB565_SRGB : 0);
            aniso_shade_span_rgb565(&cache, &t, &s, y, 0, cut, cut565, out_srgb ? ANISO_RGB565_SRGB : 0);
            aniso_shade_span_rgb565(&cache, &t, &s, y, cut, 256 - cut, cut565 + cut, out_srgb ? ANISO_RGB565_SRGB : 0);
            split += memcmp(row565, cut565, sizeof row565) != 0;
            for (x = 0; x < 256; x++) {
              int want = code_of((double)rowf[4 * x], out_srgb, 31) << 11 |
                         code_of((double)rowf[4 * x + 1], out_srgb, 63) << 5 |
                         code_of((double)rowf[4 * x + 2], out_srgb, 31);
              if (rowf[4 * x] == -7.0f) continue;
              wrong565 += row565[x] != want;
              copied565 += !m && srgb == out_srgb && row565[x] == rgb565[256 * y + x];
            }
          }
        aniso_texture_free(&t);
      }
    aniso_cache_free(&cache);
  }
  { /* RGBA16 of one alpha, not opaque, on the floor (the quick walk's alpha code found once): encoded as the float
       output's */
    aniso_cache cache;
    aniso_texture t;
    for (k = 0; k < 256 * 256; k++) bytes[4 * k + 3] = 200;
    CHECK(aniso_texture_init_rgba8(&t, bytes, 256, 256, 0, 1) == ANISO_OK);
    CHECK(aniso_cache_init(&cache, ANISO_CACHE_SEPARABLE, ANISO_FLOAT, &map[1], 256, 256) == ANISO_OK);
    for (out_srgb = 0; out_srgb < 2; out_srgb++)
      for (y = 0; y < 256; y++) {
        for (x = 0; x < 256 * 4; x++) rowf[x] = -7.0f;
        aniso_shade_span(&cache, &t, &s, y, 0, 256, rowf);
        aniso_shade_span_rgba8(&cache, &t, &s, y, 0, 256, row8, out_srgb);
        for (x = 0; x < 256; x++)
          for (c = 0; c < 4 && rowf[4 * x] != -7.0f; c++)
            wrong8 += row8[4 * x + c] != code_of((double)rowf[4 * x + c], c < 3 && out_srgb, 255);
      }
    aniso_cache_free(&cache);
    aniso_texture_free(&t);
  }
  CHECK_MSG(wrong8 == 0, "%d RGBA8 channels differ from the float output encoded", wrong8);
  CHECK_MSG(wrong565 == 0, "%d RGB565 values differ from the float output encoded", wrong565);
  CHECK_MSG(copied8 == 2 * 256 * 256 * 4, "%d of %d RGBA8 channels come back as stored", copied8, 2 * 256 * 256 * 4);
  CHECK_MSG(copied565 == 2 * 256 * 256, "%d of %d RGB565 values come back as stored", copied565, 2 * 256 * 256);
  CHECK_MSG(split == 0, "%d rows differ where shaded in two spans", split);
}

/* ---- 4. TRILINEAR's lean levels ------------------------------------------------------- */

/* A pixel's ellipse at random: A and C over 16 decades, B up to 1.2 times its largest valid
   value (so det of either sign), F over 20; one in eight with a coefficient at an edge (0,
   -0, negative, denormal, FLT_MIN, huge, infinite, NaN), one in sixteen with u or v not
   finite. */
static void random_ellipse(aniso_ellipse *e, float *u, float *v) {
  const float edge[10] = {0.0f,   -0.0f, -1.0f,  FLT_MIN / 8, FLT_MIN, FLT_MAX,
                          1e30f, 1e-30f, (float)HUGE_VAL, (float)NAN};
  double a = pow(10.0, 16 * rnd() - 8), c = a * pow(10.0, 8 * rnd() - 4);
  e->A = (float)a;
  e->C = (float)c;
  e->B = (float)((2.4 * rnd() - 1.2) * 2 * sqrt(a * c));
  e->F = (float)pow(10.0, 20 * rnd() - 10);
  if (rnd() < 0.125) {
    float x = edge[(int)(rnd() * 10)];
    switch ((int)(rnd() * 4)) {
      case 0: e->A = x; break;
      case 1: e->B = x; break;
      case 2: e->C = x; break;
      default: e->F = x; break;
    }
  }
  *u = (float)(8 * rnd() - 4);
  *v = (float)(8 * rnd() - 4);
  if (rnd() < 0.0625) *(rnd() < 0.5 ? u : v) = rnd() < 0.5 ? (float)NAN : (float)HUGE_VAL;
}

static void test_trilinear_levels(void) {
  static const int size[5][2] = {{1, 1}, {7, 5}, {64, 64}, {256, 32}, {3, 200}};
  static const float lods[5][3] = {{0, 0, 1000}, {0.6f, 0.5f, 3.25f}, {-1.5f, 0, 1000}, {0, 2.5f, 2.5f}, {40, 0, 1000}};
  static unsigned char bytes[256 * 200 * 4];
  enum { N = 200 };
  aniso_ellipse e[N];
  float u[N], v[N], lean[4 * N], given[4 * N];
  int z, s, k, c, plane, judged = 0, bad_judged = 0, bad_lod = 0, same = 0, bad_value = 0, plains = 0;
  double worst_lod = 0, worst_value = 0;
  for (k = 0; k < (int)sizeof bytes; k++) bytes[k] = (unsigned char)(rnd() * 256);
  for (z = 0; z < 5; z++) {
    aniso_texture t;
    if (aniso_texture_init_rgba8(&t, bytes, size[z][0], size[z][1], 0, z & 1) != ANISO_OK) {
      CHECK_MSG(0, "texture %d failed", z);
      continue;
    }
    for (plane = 0; plane < 8; plane++) {
      aniso_map map;
      aniso_cache cache;
      int from_plane = plane % 2 == 0 && random_plane(&map, 0.05 + 2 * rnd()) &&
                       aniso_cache_init(&cache, ANISO_CACHE_SEPARABLE, ANISO_FLOAT, &map, SW, SH) == ANISO_OK;
      for (k = 0; k < N; k++) { /* a row of the plane's ellipses (the horizon often in it), or random ones */
        random_ellipse(&e[k], &u[k], &v[k]);
        if (from_plane) aniso_cache_ellipse(&cache, k % SW, (int)(rnd() * (double)SH), &e[k]);
      }
      if (from_plane) aniso_cache_free(&cache);
      for (s = 0; s < 5; s++) {
        aniso_sampler smp;
        aniso__params p;
        sampler_of(&smp, ANISO_FILTER_TRILINEAR, ANISO_WRAP_REPEAT, ANISO_WRAP_MIRROR);
        smp.lod_bias = lods[s][0];
        smp.min_lod = lods[s][1];
        smp.max_lod = lods[s][2];
        aniso__params_from(&t, &smp, &p);
        for (k = 0; k < N; k++) {
          aniso__footprint fp;
          float frac, want_frac;
          int plain = aniso__lod_plain(&t, &p), want = -1; /* the quick loop's way where the sampler allows */
          int got = aniso__trilinear_level(&t, &p, (aniso__real)u[k], (aniso__real)v[k], &e[k], plain, &frac);
          plains += plain;
          if (aniso__prepare(&t, &p, (aniso__real)u[k], (aniso__real)v[k], &e[k], &fp))
            want = aniso__pick_level(&t, &p, fp.unbounded ? ANISO__HUGE : fp.major2, &want_frac);
          bad_judged += (got < 0) != (want < 0);
          if (got >= 0 && want >= 0) {
            double d = fabs((got + (double)frac) - (want + (double)want_frac)); /* the levels of detail read */
            worst_lod = d > worst_lod ? d : worst_lod;
            bad_lod += !(d < 0.01);
            same += got == want && memcmp(&frac, &want_frac, sizeof frac) == 0;
            judged++;
          }
        }
        for (k = 0; k < 4 * N; k++) lean[k] = -7.0f;
        aniso_sample_n(&t, &smp, N, u, v, e, lean); /* the lean path in the scalar and float-only builds */
        for (k = 0; k < N; k++) {
          aniso_sample(&t, &smp, u[k], v[k], &e[k], given + 4 * k); /* the footprint's */
          for (c = 0; c < 4; c++) {
            double d = lean[4 * k] == -7.0f ? (given[4 * k + c] == 0.0f ? 0.0 : 1.0) /* untouched: none */
                                            : fabs((double)lean[4 * k + c] - (double)given[4 * k + c]);
            worst_value = d > worst_value ? d : worst_value;
            bad_value += !(d <= 3e-5);
          }
        }
      }
    }
    aniso_texture_free(&t);
  }
  printf("TRILINEAR's lean levels: %d with a footprint, %d the same as the footprint's, largest difference in the "
         "level of detail %.3g; values within %.3g of aniso_sample's\n",
         judged, same, worst_lod, worst_value);
  CHECK_MSG(bad_judged == 0, "%d pixels judged otherwise than by their footprint", bad_judged);
  CHECK_MSG(bad_lod == 0, "%d levels of detail 0.01 or more from the footprint's", bad_lod);
  CHECK_MSG(same == judged, "%d of %d levels or weights not the footprint's bit for bit (the header's claim)",
            judged - same, judged);
  CHECK_MSG(bad_value == 0, "%d channels beyond TRILINEAR's tolerance of aniso_sample's", bad_value);
  CHECK_MSG(judged > 5 * 5 * 8 * N / 2, "too few pixels with a footprint: %d", judged);
  CHECK_MSG(plains > 0 && plains < 5 * 5 * 8 * N, "the samplers' levels of detail plain for %d pixels", plains);
}

#if defined(ANISO_FLOAT_ONLY_ACTIVE)
/* The quick loops' level and weight of a radius^2 (aniso__quick_level) against aniso__pick_level_of's for a plain
   sampler: the level of detail within 7e-6 plus the weight's truncation, 2^-16 (the header's claim), for radii^2
   of every scale from 2^-4 to 2^40 (64 x 48 texels: 7 levels, so the last level's clamp too) and the powers of two
   from 2^-4 to 2^83 with the floats either side of them. */
static void test_quick_level(void) {
  static unsigned char bytes[64 * 48 * 4];
  aniso_texture t;
  aniso_sampler smp;
  aniso__params p;
  unsigned seed = 1u;
  int k, bad = 0;
  double worst = 0;
  if (aniso_texture_init_rgba8(&t, bytes, 64, 48, 0, 1) != ANISO_OK) {
    CHECK_MSG(0, "quick level: set-up failed");
    return;
  }
  sampler_of(&smp, ANISO_FILTER_TRILINEAR, ANISO_WRAP_REPEAT, ANISO_WRAP_REPEAT);
  aniso__params_from(&t, &smp, &p);
  CHECK_MSG(aniso__lod_plain(&t, &p) && t.levels == 7, "quick level: a plain sampler on 7 levels");
  for (k = 0; k < 200000; k++) {
    const float x = ldexpf(1.0f, k / 3 - 4);
    float r2 = k < 88 * 3 ? k % 3 == 0 ? x : nextafterf(x, k % 3 == 1 ? 0.0f : 1e30f)
                          : (float)ldexp(1 + (double)(seed >> 8) / 16777216.0, k % 44 - 4), frac;
    unsigned w;
    int got = aniso__quick_level(r2, t.levels - 1, &w), want = aniso__pick_level_of(&t, &p, r2, 1, &frac);
    seed = seed * 1103515245u + 12345u; /* (not rnd(): the later tests' planes stay) */
    double d = fabs((got + w / 65536.0) - (want + (double)frac));
    worst = d > worst ? d : worst;
    bad += !(d <= 7e-6 + ldexp(1, -16)) || w > 65536u;
  }
  printf("quick levels: largest difference in the level of detail from aniso__pick_level_of's %.3g\n", worst);
  CHECK_MSG(bad == 0, "%d quick levels beyond 7e-6 + 2^-16 of aniso__pick_level_of's", bad);
  aniso_texture_free(&t);
}

/* TRILINEAR's stepped levels (aniso__row_major2 and aniso__quick_level, the quick loops' on every cache method and
   precision): where a
   part of the quick walk serves and a pixel's ellipse is not too thin, the pixel has a footprint, and its level of
   detail is within 1e-3 of aniso__trilinear_level's from the cache's ellipse (the header's claim); most pixels of a
   plane go that way. The last map stretches the texture 1,024 times more across than down: every ellipse too thin,
   each pixel's level from its ellipse, its codes compare_codes' bounds from the float output. */
static void test_stepped_levels(void) {
  static unsigned char bytes[64 * 48 * 4];
  static const int size[3][2] = {{64, 48}, {7, 5}, {1, 1}};
  static const double screen[8] = {0, 0, SW, 0, SW, SH, 0, SH}, stretched[8] = {0, 0, 2048, 0, 2048, 0.1, 0, 0.1};
  enum { PLANES = 25 };
  codes_seen seen = {0, 0, 0, 0, 0, 0, 0};
  int plane, z, method, y, k, stepped = 0, thin = 0, mapped = 0, bad_judged = 0, bad_lod = 0;
  double worst = 0;
  for (k = 0; k < (int)sizeof bytes; k++) bytes[k] = (unsigned char)(rnd() * 256);
  for (plane = 0; plane < PLANES; plane++) {
    aniso_map map;
    if (plane == PLANES - 1 ? aniso_map_from_quad(&map, screen, stretched) != ANISO_OK
                            : !random_plane(&map, 0.02 + 4 * rnd())) {
      CHECK_MSG(0, "plane %d failed", plane);
      continue;
    }
    for (z = 0; z < 3; z++) {
      aniso_texture t;
      aniso_sampler smp;
      aniso__params p;
      if (aniso_texture_init_rgba8(&t, bytes, size[z][0], size[z][1], 0, 1) != ANISO_OK) continue;
      sampler_of(&smp, ANISO_FILTER_TRILINEAR, ANISO_WRAP_REPEAT, ANISO_WRAP_REPEAT);
      aniso__params_from(&t, &smp, &p);
      for (method = 0; method < 6; method++) {
        aniso_cache cache;
        if (aniso_cache_init(&cache, (aniso_method)method, (plane + method) % 3 ? ANISO_FLOAT : ANISO_DOUBLE, &map, SW,
                             SH) != ANISO_OK)
          continue;
        for (y = 0; y < SH; y++) {
          aniso__coords src;
          aniso__uv_walk walk;
          aniso__row_lod lod;
          int at, end;
          src.map = &cache.map;
          src.cache = &cache;
          src.y = y;
          src.x = 0;
          src.u = src.v = NULL;
          src.walk = &walk;
          aniso__uv_walk_start(&walk, &cache, y);
          if (!aniso__row_lod_start(&cache, y, &t, &lod)) continue;
          for (k = 0; k < SW && aniso__uv_part(&src, &p, k, SW, &at, &end); ) {
            const aniso__uv_group g = walk.group;
            const float last = (float)(walk.group_len - 1);
            float ft = (float)at;
            if (!aniso__row_lod_serves(&lod, (float)walk.group_at, last, g.d0, g.d0 + g.dd * last)) {
              k = end;
              continue;
            }
            for (; k < end; k++, ft += 1.0f) {
              aniso_ellipse e;
              float u, v, major2, frac, want_frac;
              const float inv = 1.0f / aniso__group_uv(&g, ft, &u, &v);
              unsigned w;
              int got, want;
              mapped++;
              if (!aniso__row_major2(&lod, ft, inv, &major2)) {
                thin++;
                continue;
              }
              got = aniso__quick_level(major2, t.levels - 1, &w);
              frac = (float)w / 65536.0f;
              aniso_cache_ellipse(&cache, k, y, &e);
              want = e.F > 0.0f ? aniso__trilinear_level(&t, &p, u, v, &e, 1, &want_frac) : -1;
              stepped++;
              if (want < 0) {
                bad_judged++;
                continue;
              }
              { /* the levels chosen, and the levels of detail before the clamp to the pyramid (each pixel) */
                aniso__texel_terms m;
                double d = fabs((got + (double)frac) - (want + (double)want_frac)), lod_d;
                aniso__texel_terms_of(&t, e.A, e.B, e.C, &m);
                lod_d = fabs(0.5 * log2((double)major2 / ((double)e.F * (double)m.lmax / (double)m.det)));
                d = lod_d > d ? lod_d : d;
                worst = d > worst ? d : worst;
                bad_lod += !(d <= 1e-3);
              }
            }
          }
        }
        if (plane == PLANES - 1) compare_plane(&cache, &t, &smp, 2, "TRILINEAR's thin ellipses", &seen);
        aniso_cache_free(&cache);
      }
      aniso_texture_free(&t);
    }
  }
  printf("TRILINEAR's stepped levels: %d of %d pixels of the quick walk (%d too thin), largest difference in the "
         "level of detail %.3g\n", stepped, mapped, thin, worst);
  CHECK_MSG(bad_judged == 0, "%d stepped pixels without a footprint", bad_judged);
  CHECK_MSG(bad_lod == 0, "%d stepped levels of detail more than 1e-3 from aniso__trilinear_level's", bad_lod);
  CHECK_MSG(stepped > mapped / 2, "too few pixels stepped: %d of %d", stepped, mapped);
  CHECK_MSG(thin >= 6 * 3 * SW * SH / 2, "too few thin ellipses: %d", thin);
  check_codes("TRILINEAR's thin ellipses", &seen);
}
#endif

int main(void) {
  test_against_ellipses();
  test_precision();
  test_tilted_block();
  test_copied_texels();
  test_trilinear_levels();
#if defined(ANISO_FLOAT_ONLY_ACTIVE)
  test_floor_signed();
  test_coordinate_error();
  test_stepped_levels();
  test_quick_level();
#endif
  test_integer_blends();
  test_odd_wraps();
  return test_summary("test_lean");
}

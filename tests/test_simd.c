/* Every SIMD build against the scalar reference, in one process: this file is built
   with the build's own instruction set, tests/simd_scalar.c with ANISO_NO_SIMD (both
   keep the library private with ANISO_CACHE_STATIC), and every case is shaded by both.
   The images must agree within a tolerance relative to the texels' range (the largest
   difference measured is printed per filter), and draw exactly the same pixels. The
   build must also be the one its compiler flags ask for (aniso_simd_name). */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#ifndef ANISO_CACHE_STATIC
#define ANISO_CACHE_STATIC
#endif
#define ANISO_CACHE_IMPLEMENTATION
#include "aniso_cache.h"
#include "test.h"
#define SIMD_RENDER render_simd
#include "simd_render.h"

const char *render_scalar(const simd_case *sc, float *out);

#define W 160
#define H 120
#define UNDRAWN -1234.5f /* what the outputs hold before shading */

/* Largest |SIMD - scalar| over the texels' range, per filter, that the suite accepts.
   FMA builds (AVX2 with -mfma, AVX-512, NEON) differ in the last bits of the texel
   blends: up to 2.4e-7 measured here, 1.6e-6 for ANISOTROPIC's sums of up to 64 probes
   on random textures; SSE2 gives 0 (coordinates, levels and texel positions agree bit
   for bit) but for three kernels in float lanes: ANISOTROPIC's and EWA_FAST's probes
   (placed within 2^-16 texel, the blend weights folded into the taps: 5.2e-7 and
   4.2e-7 SSE2 and clang, 4.4e-7 and 4.2e-7 AVX2 and AVX-512), and TRILINEAR's levels,
   taps and weights, found in float from the coordinates reduced in double (up to 6.6e-6
   in every SIMD build: a texel position's rounding at 256 texels). About 6x the most
   measured (TRILINEAR 4.5x). */
#define FILTERS 6
enum { TOL_LISTED, TOL_UNFUSED, TOL_FUSED, TOL_FLOAT_ONLY };
static const double tolerances[4][FILTERS] = {
/* AVX-512's and AVX2's EWA (the listed walk) finds each texel's Q from its position, not
   stepped from the last (and sums in float): a texel whose Q lies within rounding of a
   weight bin's edge may take the next bin's weight, up to about 1/110 of the centre's, which
   moved a pixel by up to 9.7e-4 of the range here (the bench scene: 3.1e-4, 125 dB). About
   4x that allowed. */
  {1e-5, 1e-5, 3e-5, 1e-5, 4e-3, 1e-5},
/* SSE2 without fused multiply-adds (no FMA on the target, or ANISO_NO_FMA with the compiler's contraction off):
   NEAREST, BILINEAR and EWA take the scalar code's operations in the same order, so its values bit for bit. */
  {0.0, 0.0, 3e-5, 1e-5, 0.0, 1e-5},
  {1e-5, 1e-5, 3e-5, 1e-5, 1e-5, 1e-5}, /* the other FMA builds */
/* The float-only build (ANISO_FLOAT_ONLY) against the double scalar reference, at pixels
   at least 2 pixels in front of the horizon (nearer, a float coordinate keeps no fraction
   under clamp and border, and such pixels are only required to be drawn alike). Its
   coordinates err by about 1e-7 of the texture, which moves a bilinear weight by up to
   1e-7 of the texture's width, and a texel boundary under NEAREST: measured at most 6.6e-5
   for BILINEAR (checker edges near the horizon), 1.1e-3 for EWA (a weight bin of its
   table crossed), 1.3e-5 for the others; NEAREST read no other texel there. About 4x
   that allowed, and NEAREST another texel at 0.1 % of the pixels. */
  {1.0, 5e-4, 5e-5, 5e-5, 4e-3, 5e-5}};
#if defined(ANISO_FLOAT_ONLY_ACTIVE)
#define NEAREST_FLIPS 1e-3
#endif
/* The tolerances of the path that runs (name: aniso_simd_name()); a dispatched build's paths are those of the
   single-path builds (SSE2 unfused: its baseline build has no FMA, like the gcc configuration's). */
static const double *tolerance_of(const char *name) {
#if defined(ANISO__DISPATCH)
  return tolerances[strcmp(name, "avx512") == 0 || strcmp(name, "avx2") == 0 ? TOL_LISTED : TOL_UNFUSED];
#else
  (void)name;
#if defined(ANISO_FLOAT_ONLY_ACTIVE)
  return tolerances[TOL_FLOAT_ONLY];
#elif defined(__AVX2__) && !defined(ANISO_NO_SIMD) && !defined(ANISO_NO_AVX2)
  return tolerances[TOL_LISTED];
#elif !defined(ANISO_NO_SIMD) && (defined(__SSE2__) || defined(_M_X64)) && \
    (!defined(__AVX2__) || defined(ANISO_NO_AVX2)) && (!defined(__FMA__) || defined(ANISO_NO_FMA))
  return tolerances[TOL_UNFUSED];
#else
  return tolerances[TOL_FUSED];
#endif
#endif
}
static const char *const filter_names[FILTERS] = {"nearest", "bilinear", "trilinear", "anisotropic", "ewa", "ewa-fast"};

/* The path the build should run: its compiler's macros say which, or in a dispatched build the environment's
   ANISO_SIMD (make test runs it with each path the processor has; unset, whatever runs is taken). */
static const char *expected_build(void) {
#if defined(ANISO__DISPATCH)
  const char *forced = getenv("ANISO_SIMD");
  return forced ? forced : aniso_simd_name();
#elif defined(ANISO_NO_SIMD) || defined(ANISO_FLOAT_ONLY_ACTIVE)
  return "scalar";
#elif defined(__AVX512F__) && !defined(ANISO_NO_AVX512) && !defined(ANISO_NO_AVX2)
  return "avx512";
#elif defined(__AVX2__) && !defined(ANISO_NO_AVX2)
  return "avx2";
#elif defined(__SSE2__) || defined(_M_X64)
  return "sse2";
#elif defined(__aarch64__) || defined(_M_ARM64)
  return "neon";
#else
  return "scalar";
#endif
}

static unsigned rng = 20261216u;
static double rnd(void) {
  rng = rng * 1664525u + 1013904223u;
  return (double)(rng >> 8) / 16777216.0;
}

/* Detail at every scale: checkers of 32 and 4 texels, lines, noise; values in [0, 1]
   (8-bit) or [0, 3] (float: HDR). */
static void pattern(int w, int h, unsigned char *bytes, float *floats) {
  int i, j, c;
  for (j = 0; j < h; j++)
    for (i = 0; i < w; i++)
      for (c = 0; c < 4; c++) {
        double big = ((i / 32) + (j / 32)) & 1, small = ((i / 4) + (j / 4)) & 1, line = i % 16 == 0 || j % 16 == 0;
        double v = c == 3 ? 0.5 + 0.5 * small : 0.1 + 0.4 * big + 0.2 * small * (c + 1) / 3.0 + 0.2 * line + 0.1 * rnd();
        size_t k = ((size_t)j * (size_t)w + (size_t)i) * 4 + (size_t)c;
        if (bytes) bytes[k] = (unsigned char)(v * 255.0 + 0.5);
        if (floats) floats[k] = (float)(v * 3.0);
      }
}

/* A camera over a ground plane, horizon at 30 % of the height, the texture turned. */
static void ground(double m[9]) {
  double f = 0.5 * W / tan(3.14159265358979 / 6.0), cy = 0.5 * H, cx = 0.5 * W;
  double pitch = atan((cy - 0.3 * H) / f), sp = sin(pitch), cp = cos(pitch), ca = cos(0.5) / 2.0, sa = sin(0.5) / 2.0;
  double zb = -sp, zc = cy * sp + f * cp;
  m[0] = ca; m[1] = -sa * zb; m[2] = -ca * cx - sa * zc;
  m[3] = sa; m[4] = ca * zb;  m[5] = -sa * cx + ca * zc;
  m[6] = 0.0; m[7] = cp;      m[8] = f * sp - cy * cp;
}

static void from_quad(double m[9], const double tex[8]) {
  static const double screen[8] = {-20, -10, W + 30, 5, W + 10, H + 20, -5, H - 5};
  aniso_map map;
  CHECK(aniso_map_from_quad(&map, screen, tex) == ANISO_OK);
  memcpy(m, &map, sizeof map);
}

#if defined(ANISO__SIMD)
/* The vector kernels of the plan phase against the scalar functions they stand for,
   value by value, bit for bit (this suite's builds do not contract the scalar code's
   a * b + c: gcc in ISO C mode, clang without FMA), on inputs the scenes rarely reach:
   the level choice (aniso__pick_levels / aniso__pick_level) at NaN, 0, denormals,
   exactly 1, level boundaries, 1e300 and infinity, under biases and bounds; the probe
   plans (aniso__plan_probes_simd / aniso__plan_start) of random, degenerate and
   unbounded footprints. */
static void check_plan_kernels(void) {
  static unsigned char texels[256 * 64 * 4];
  static const float biases[5][3] = {{0, 0, 1000}, {0.6f, 0.5f, 3.25f}, {-1.5f, 0, 1000}, {0, 2.5f, 2.5f}, {40, 0, 1000}};
  double radius2[ANISO__CHUNK];
  int level[ANISO__CHUNK], k, s, f, round, bad = 0;
  float frac[ANISO__CHUNK];
  aniso_texture t;
  aniso_sampler smp;
  aniso__params p;
  memset(texels, 90, sizeof texels);
  CHECK(aniso_texture_init_rgba8(&t, texels, 256, 64, 0, 1) == ANISO_OK);
  for (s = 0; s < 5; s++) {
    aniso_sampler_default(&smp);
    smp.lod_bias = biases[s][0];
    smp.min_lod = biases[s][1];
    smp.max_lod = biases[s][2];
    aniso__params_from(&t, &smp, &p);
    for (round = 0; round < 40; round++) {
      for (k = 0; k < ANISO__CHUNK; k++) {
        static const double edge[16] = {0.0, 1e-320, 1e-300, 0.25, 1.0, 1.0000000000000002, 4.0, 3.9999999999999996,
                                        16.0, 1e30, 1e299, 1e300, 1e301, -1.0, 2.0, 65536.0};
        double r = round == 0 ? (k < 16 ? edge[k] : k == 16 ? HUGE_VAL : k == 17 ? -HUGE_VAL : k == 18 ? (double)NAN : k * 0.37)
                              : pow(10.0, 14.0 * rnd() - 4.0);
        radius2[k] = r;
      }
      aniso__pick_levels(&t, &p, radius2, ANISO__CHUNK, level, frac);
      for (k = 0; k < ANISO__CHUNK; k++) {
        float want_frac;
        int want = aniso__pick_level(&t, &p, radius2[k], &want_frac);
        if (level[k] != want || memcmp(&frac[k], &want_frac, sizeof want_frac) != 0) {
          if (bad++ < 5)
            fprintf(stderr, "pick_levels(%.17g, sampler %d): level %d frac %.9g, scalar %d %.9g\n", radius2[k], s,
                    level[k], (double)frac[k], want, (double)want_frac);
        }
      }
    }
  }
  CHECK_MSG(bad == 0, "aniso__pick_levels differs from aniso__pick_level at %d values", bad);
  bad = 0;
  aniso_sampler_default(&smp);
  for (f = 0; f < 2; f++)
    for (round = 0; round < 100; round++) {
      aniso__chunk_arrays B;
      aniso__probe_lines line;
      smp.filter = f ? ANISO_FILTER_EWA_FAST : ANISO_FILTER_ANISOTROPIC;
      smp.max_anisotropy = round % 3 == 0 ? 64.0f : round % 3 == 1 ? 8.0f : 2.5f;
      aniso__params_from(&t, &smp, &p);
      memset(&B, 0, sizeof B); /* the lanes of pixels without a footprint: zeros */
      for (k = 0; k < ANISO__CHUNK; k++) { /* ellipses of every eccentricity and angle, some degenerate */
        double angle = 6.283185307179586 * rnd(), big = pow(10.0, 6.0 * rnd() - 3.0), small = big * pow(rnd(), 3.0);
        double c = cos(angle), sn = sin(angle), A, Bc, C;
        aniso__footprint fp;
        if (k % 16 == 5) small = 0.0; /* a line: det 0 */
        memset(&fp, 0, sizeof fp); /* both filters set every field: gcc cannot see it */
        A = big * c * c + small * sn * sn;
        Bc = 2.0 * (big - small) * c * sn;
        C = big * sn * sn + small * c * c;
        if (k % 16 == 11) { /* a circle in texels: no major direction */
          A = big * 256.0 * 256.0;
          Bc = 0.0;
          C = big * 64.0 * 64.0;
        }
        if (!aniso__footprint_of(&t, A, Bc, C, k % 16 == 9 ? 1e-30 : 1.0, p.filter, &fp)) continue;
        B.at[k] = fp.at;
        B.bt[k] = fp.bt;
        B.ct[k] = fp.ct;
        B.lmin[k] = fp.lmin;
        B.major2[k] = fp.major2;
        B.minor2[k] = fp.minor2;
        B.done |= 1ull << k;
        if (fp.unbounded) B.unbounded |= 1ull << k;
      }
      aniso__plan_probes_simd(&t, &p, &B, ANISO__CHUNK, &line, radius2);
      for (k = 0; k < ANISO__CHUNK; k++) {
        aniso__footprint fp;
        aniso__plan want;
        double want_r2;
        if (!((B.done >> k) & 1u)) {
          if (radius2[k] != 0.0) bad++;
          continue;
        }
        aniso__chunk_footprint(&B, k, &fp);
        want_r2 = aniso__plan_start(&t, &p, &fp, &want);
        if (memcmp(&want_r2, &radius2[k], sizeof want_r2) != 0 || (float)want.probes != line.probes[k] ||
            (want.probes > 0 && (memcmp(&want.mu, &line.mu[k], sizeof want.mu) != 0 ||
                                 memcmp(&want.mv, &line.mv[k], sizeof want.mv) != 0 ||
                                 (f && memcmp(&want.step2, &line.step2[k], sizeof want.step2) != 0)))) {
          if (bad++ < 5)
            fprintf(stderr, "plan_probes_simd (%s, pixel %d): probes %g r2 %.17g, scalar %d %.17g\n",
                    f ? "ewa-fast" : "anisotropic", k, (double)line.probes[k], radius2[k], want.probes, want_r2);
        }
      }
    }
  CHECK_MSG(bad == 0, "aniso__plan_probes_simd differs from aniso__plan_start at %d pixels", bad);
  aniso_texture_free(&t);
}
#endif

/* The bytes of the span functions (aniso__encode_rgba8: in lanes in SIMD builds, a pixel
   at a time in scalar ones; and the scalar aniso__srgb_byte_of in every build) against a
   binary search over the thresholds (sRGB) and aniso__linear_byte (alpha, and every
   channel without sRGB): every float within 300 steps of each threshold, every 997th
   float in [0, 1.5], every 65521st of all 2^32 (negatives, beyond 1, infinities, NaNs),
   every 4099th denormal, the ends and the specials. Each value passes through each of
   the four channels of a pixel. (All 2^32 floats were checked once, sRGB and linear
   bytes and RGB565 with every flag, in the SSE2, AVX2 and AVX-512 builds: none
   differs; aniso__srgb_byte_of all 2^32 floats, none differs; AVX-512's guess by quarter
   octaves again, sRGB bytes and both RGB565 widths: none differs.) */
#if defined(ANISO__SIMD)
/* The cache's kernels in lanes (aniso__span_f and aniso__span_d, through the public span calls: in a dispatched build
   the pass that runs) against the scalar kernels they stand for (aniso__span_scalar_f and _d), bit for bit: every
   method in both precisions, on the scenes' maps and one with the horizon across the middle, spans of every start
   and length mod 16 (whole groups and the tails after them). */
static void check_cache_kernels(const double maps[][9], int count) {
  static aniso_ellipse f[W], want_f[W];
  static aniso_ellipse_d d[W], want_d[W];
  int m, method, precision, y, x0, n, bad = 0, valid = 0, spans = 0;
  for (m = 0; m <= count; m++)
    for (method = 0; method < ANISO_METHOD_COUNT; method++)
      for (precision = 0; precision < 2; precision++) {
        aniso_map map;
        aniso_cache c;
        if (m < count) {
          memcpy(&map, maps[m], sizeof map);
        } else { /* the ground's, its horizon lowered to mid-height */
          memcpy(&map, maps[0], sizeof map);
          map.i -= 0.2 * H * map.h;
        }
        CHECK(aniso_cache_init(&c, (aniso_method)method, (aniso_precision)precision, &map, W, H) == ANISO_OK);
        for (y = 0; y < H; y += 7)
          for (x0 = 0; x0 < W; x0 += 13)
            for (n = 1; x0 + n <= W; n += 5 + n / 2) {
              int k;
              if (precision == ANISO_FLOAT) {
                aniso_cache_ellipse_span(&c, y, x0, n, f);
                aniso__span_scalar_f(&c, y - c.y0, x0 - c.x0, n, want_f);
              } else {
                aniso_cache_ellipse_span_d(&c, y, x0, n, d);
                aniso__span_scalar_d(&c, y - c.y0, x0 - c.x0, n, want_d);
              }
              spans++;
              for (k = 0; k < n; k++) {
                int same = precision == ANISO_FLOAT ? memcmp(&f[k], &want_f[k], sizeof f[k]) == 0
                                                    : memcmp(&d[k], &want_d[k], sizeof d[k]) == 0;
                valid += precision == ANISO_FLOAT ? want_f[k].F > 0.0f : want_d[k].F > 0.0;
                if (!same && bad++ < 5)
                  fprintf(stderr, "map %d method %d precision %d: pixel (%d, %d) of span %d+%d differs from the scalar "
                          "kernels\n", m, method, precision, x0 + k, y, x0, n);
              }
            }
        aniso_cache_free(&c);
      }
  CHECK_MSG(bad == 0, "the cache's lane kernels differ from the scalar kernels at %d pixels", bad);
  CHECK_MSG(valid > spans * 10, "only %d valid ellipses in %d spans", valid, spans); /* the horizon's zeros too */
}
#endif

static unsigned char srgb_by_search(float x, const float *threshold) {
  int k = 0, step;
  for (step = 128; step > 0; step >>= 1)
    if (threshold[k + step - 1] <= x) k += step;
  return (unsigned char)k;
}
typedef struct srgb_batch {
  float threshold[256], x[64]; /* 16 pixels: whole groups of every build's lanes */
  int n, checked, bad;
} srgb_batch;
static void srgb_flush(srgb_batch *b) {
  float px[64];
  unsigned char srgb[64], linear[64];
  int k, turn, g;
  for (turn = 0; turn < 4; turn++) {
    for (k = 0; k < 64; k++) px[k] = b->x[(k + turn) % 64];
    for (g = 0; g < 16; g += ANISO__ENCODE_GROUP) {
      aniso__encode_rgba8(px + 4 * g, b->threshold, srgb + 4 * g);
      aniso__encode_rgba8(px + 4 * g, NULL, linear + 4 * g);
    }
    for (k = 0; k < 64; k++) {
      unsigned char lin = aniso__linear_byte(px[k]);
      b->bad += srgb[k] != (k % 4 == 3 ? lin : srgb_by_search(px[k], b->threshold)) || linear[k] != lin;
    }
  }
  for (k = 0; k < b->n; k++)
    b->bad += aniso__srgb_byte_of(b->x[k], b->threshold) != srgb_by_search(b->x[k], b->threshold);
  b->checked += b->n;
  b->n = 0;
}
static void srgb_add(srgb_batch *b, unsigned bits) {
  memcpy(&b->x[b->n++], &bits, sizeof bits);
  if (b->n == 64) srgb_flush(b);
}
/* aniso__srgb_byte_of's table, rebuilt from the thresholds: each bucket's entry is the
   byte at its start and at most two thresholds lie above that start in it, so that the
   two comparisons give every float of [2^-13, 1) its byte; below 2^-13 the byte is 0. */
static int check_srgb_table(const float *threshold) {
  int i, k, bad = threshold[0] < 1.0f / 8192.0f;
  for (i = 0; i < (int)sizeof aniso__srgb_bucket; i++) {
    uint32_t lo = 0x39000000u + ((uint32_t)i << 17), hi = lo + (1u << 17);
    float start, end;
    int at_start = 0, inside = 0;
    memcpy(&start, &lo, sizeof start);
    memcpy(&end, &hi, sizeof end);
    for (k = 0; k < 255; k++) {
      at_start += threshold[k] <= start;
      inside += threshold[k] > start && threshold[k] < end;
    }
    bad += aniso__srgb_bucket[i] != at_start || inside > 2 || at_start > 254;
  }
  return bad;
}
static void check_srgb_bytes(void) {
  static const float specials[12] = {0.0f, -0.0f, 1.0f, 1e-45f, -1.0f, 3.4e38f, 0.0031308f, 0.99999994f, 1.00000012f,
                                     -3.4e38f, 0.0f, 0.0f};
  static const unsigned nans[4] = {0x7fc00000u, 0x7f800001u, 0xffc00000u, 0xffffffffu};
  static srgb_batch b;
  float ewa[ANISO__EWA_TABLE + 1], special[12];
  unsigned bits, at;
  int k, table_bad;
  memcpy(special, specials, sizeof special);
  special[10] = (float)INFINITY;
  special[11] = -(float)INFINITY;
  aniso__build_tables(ewa, b.threshold);
  table_bad = check_srgb_table(b.threshold);
  CHECK_MSG(table_bad == 0, "%d buckets of the sRGB table disagree with the thresholds", table_bad);
  for (k = 0; k < 255; k++) {
    memcpy(&at, &b.threshold[k], sizeof at);
    for (bits = at - 300; bits <= at + 300; bits++) srgb_add(&b, bits);
  }
  for (bits = 0; bits <= 0x3fc00000u; bits += 997) srgb_add(&b, bits);
  for (bits = 0; bits <= 0xffffffffu - 65521u; bits += 65521u) srgb_add(&b, bits);
  for (bits = 1; bits < 0x00800000u; bits += 4099u) {
    srgb_add(&b, bits);
    srgb_add(&b, bits | 0x80000000u);
  }
  for (k = 0; k < 12; k++) {
    memcpy(&bits, &special[k], sizeof bits);
    srgb_add(&b, bits);
  }
  for (k = 0; k < 4; k++) srgb_add(&b, nans[k]);
  srgb_flush(&b);
  CHECK_MSG(b.bad == 0, "%d of %d sRGB bytes differ from the binary search's", b.bad, b.checked);
  printf("  sRGB bytes: %d values checked, %d differ; table %d buckets\n", b.checked, b.bad,
         (int)sizeof aniso__srgb_bucket);
}

int main(void) {
  static unsigned char bytes[256 * 256 * 4], odd_bytes[97 * 64 * 4];
  static float floats[256 * 256 * 4];
  static const double magnified[8] = {0.1, 0.1, 0.3, 0.12, 0.32, 0.3, 0.08, 0.28}; /* texels larger than pixels */
  static const double across[8] = {-1.3, -0.7, 2.7, -1.1, 1.9, 2.4, -0.9, 1.6};   /* crosses every edge */
  /* the last pair also biases the level of detail and bounds it */
  static const int wraps[4][2] = {{ANISO_WRAP_REPEAT, ANISO_WRAP_REPEAT}, {ANISO_WRAP_CLAMP, ANISO_WRAP_MIRROR},
                                  {ANISO_WRAP_MIRROR, ANISO_WRAP_CLAMP}, {ANISO_WRAP_BORDER, ANISO_WRAP_REPEAT}};
  float *a = (float *)malloc(sizeof(float) * W * H * 4), *b = (float *)malloc(sizeof(float) * W * H * 4);
  double worst[FILTERS] = {0, 0, 0, 0, 0, 0}, maps[3][9];
  int quick = getenv("ANISO_TEST_QUICK") != NULL, m, tx, f, wr, cases = 0, drawn_total = 0;
  const char *name = aniso_simd_name();
  const double *tolerance = tolerance_of(name);
  CHECK_MSG(strcmp(name, expected_build()) == 0, "aniso_simd_name() is %s, the compiler's macros say %s", name,
            expected_build());
#if defined(ANISO__SIMD)
  check_plan_kernels();
#endif
  check_srgb_bytes();
  pattern(256, 256, bytes, floats);
  pattern(97, 64, odd_bytes, NULL); /* its first 61 rows the 97 x 61 texture's */
  ground(maps[0]);
  from_quad(maps[1], magnified);
  from_quad(maps[2], across);
#if defined(ANISO__SIMD)
  check_cache_kernels((const double(*)[9])maps, 3);
#endif
  for (m = 0; m < 3; m++)
    for (tx = 0; tx < 3; tx++)
      for (f = 0; f < FILTERS; f++)
        for (wr = 0; wr < (quick ? 1 : 4); wr++) {
          simd_case sc;
          const char *got_a, *got_b;
          double lo = 0.0, range = tx == 1 ? 3.0 : 1.0, diff = 0.0;
          int k, drawn = 0, same_set = 1;
          /* EWA on the ground at level 0 alone (REPEAT): footprints that fill the listed walk's list */
          const int long_ewa = m == 0 && wr == 0 && f == ANISO_FILTER_EWA;
#if defined(ANISO_FLOAT_ONLY_ACTIVE)
          int flips = 0, flipped = -1;
#endif
          memset(&sc, 0, sizeof sc);
          memcpy(sc.map, maps[m], sizeof sc.map);
          /* three ways to the ellipses: the paper's caches would change nothing here */
          sc.method = m == 0 ? (f % 3 == 0 ? ANISO_CLASSIC : f % 3 == 1 ? ANISO_CACHE_ELLIPSE : ANISO_CACHE_SEPARABLE)
                             : ANISO_CACHE_SEPARABLE;
          sc.precision = f % 2 ? ANISO_DOUBLE : ANISO_FLOAT;
          sc.tex_w = tx == 2 ? 97 : 256;
          /* 97 x 64 where v repeats beside u's border: a power-of-two height under an odd width */
          sc.tex_h = tx == 2 ? (wr == 3 ? 64 : 61) : 256;
          sc.bytes = tx == 0 ? bytes : tx == 2 ? odd_bytes : NULL;
          sc.floats = tx == 1 ? floats : NULL;
          sc.srgb = tx == 0;
          sc.filter = f;
          sc.wrap_u = wraps[wr][0];
          sc.wrap_v = wraps[wr][1];
          /* 64: probe lines long enough to fill the SIMD builds' probe batches in a few pixels */
          sc.max_anisotropy = long_ewa ? 64.0f : m == 0 ? 8.0f : wr == 2 ? 1.0f : wr == 1 ? 64.0f : 16.0f;
          sc.lod_bias = wr == 3 ? 0.6f : 0.0f;
          sc.min_lod = wr == 3 ? 0.5f : 0.0f;
          sc.max_lod = wr == 3 ? 3.25f : long_ewa ? 0.0f : 1000.0f;
          for (k = 0; k < 4; k++) sc.border[k] = (float)((0.2 + 0.2 * k) * range); /* inside the texels' range */
          sc.w = W;
          sc.h = H;
          for (k = 0; k < W * H * 4; k++) a[k] = b[k] = UNDRAWN;
          got_a = render_simd(&sc, a);
          got_b = render_scalar(&sc, b);
          CHECK(got_a != NULL && got_b != NULL && strcmp(got_b, "scalar") == 0);
          for (k = 0; k < W * H * 4; k++) {
            double x, d;
            if ((a[k] == UNDRAWN) != (b[k] == UNDRAWN)) same_set = 0;
            if (a[k] == UNDRAWN || b[k] == UNDRAWN) continue;
            drawn += k % 4 == 0;
            x = (double)a[k];
            d = fabs(x - (double)b[k]) / range;
#if defined(ANISO_FLOAT_ONLY_ACTIVE)
            { /* the horizon within 2 pixels: the map's denominator over its gradient */
              const double *q = sc.map;
              double px = (k / 4) % W + 0.5, py = (k / 4) / W + 0.5;
              if (!((q[6] * px + q[7] * py + q[8]) / hypot(q[6], q[7]) >= 2.0)) d = 0.0;
              if (f == 0 && d > 0.0 && k / 4 != flipped) { /* a pixel with any channel off */
                flips++;
                flipped = k / 4;
              }
              if (f == 0) d = 0.0;
            }
#endif
            if (d > diff) diff = d;
            if (!(x >= lo - 1e-6 && x <= lo + range + 1e-6)) same_set = 0; /* within the texels' range */
          }
          CHECK_MSG(same_set, "case %d (map %d texture %d %s wrap %d): drawn pixels or range differ", cases, m, tx,
                    filter_names[f], wr);
          CHECK_MSG(diff <= tolerance[f], "case %d (map %d texture %d %s wrap %d): SIMD differs by %.3g of the range",
                    cases, m, tx, filter_names[f], wr, diff);
          CHECK_MSG(drawn > W * H / 4, "case %d: only %d pixels drawn", cases, drawn);
#if defined(ANISO_FLOAT_ONLY_ACTIVE)
          CHECK_MSG(flips <= NEAREST_FLIPS * drawn, "case %d: NEAREST reads other texels at %d of %d pixels", cases, flips,
                    drawn);
#endif
          if (diff > worst[f]) worst[f] = diff;
          drawn_total += drawn;
          cases++;
        }
  printf("%s build against the scalar reference, %d cases, %d pixels: largest difference over the texels' range:\n",
         name, cases, drawn_total);
  for (f = 0; f < FILTERS; f++) printf("  %-12s %.3g (allowed %.0e)\n", filter_names[f], worst[f], tolerance[f]);
  free(a);
  free(b);
  return test_summary("test_simd");
}

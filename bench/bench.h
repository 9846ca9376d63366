/* What the bench programs share: the library built with a counting allocator, a
   monotonic clock, medians, the ground-plane camera, CSV output, and the paper's
   figures. Each bench program is one translation unit that includes this first. */
#ifndef ANISO_BENCH_H
#define ANISO_BENCH_H
#define _POSIX_C_SOURCE 200809L /* clock_gettime, pthreads */
#include <math.h>
#include <stdarg.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>

/* ---- the library, with every allocation counted ----------------------------- */

/* Bytes the library holds right now through ANISO_MALLOC. Each block carries its size
   in a header (16 bytes, so the block keeps malloc's alignment). */
static size_t bench_live_bytes;
typedef union bench_block { size_t size; double align_d; void *align_p; long double align_ld; } bench_block;

static void *bench_malloc(size_t n) {
  bench_block *b = (bench_block *)malloc(sizeof(bench_block) + n);
  if (!b) return NULL;
  b->size = n;
  bench_live_bytes += n;
  return b + 1;
}
static void bench_free(void *p) {
  bench_block *b;
  if (!p) return;
  b = (bench_block *)p - 1;
  bench_live_bytes -= b->size;
  free(b);
}
#define ANISO_MALLOC(n) bench_malloc(n)
#define ANISO_FREE(p) bench_free(p)
#define ANISO_CACHE_IMPLEMENTATION
#include "aniso_cache.h"

/* ---- querying ---------------------------------------------------------------- */

/* The queries, called through volatile pointers as from another file: the compiler
   can neither inline them into the consumers nor drop any of their work. */
static void (*volatile bench_span_f)(const aniso_cache *, int, int, int, aniso_ellipse *) = aniso_cache_ellipse_span;
static void (*volatile bench_span_d)(const aniso_cache *, int, int, int, aniso_ellipse_d *) = aniso_cache_ellipse_span_d;

/* One screen used at once, as a rasterizer does: 64 pixels into a small buffer, one
   word of which goes into the checksum. */
static inline uint64_t bench_pass_at_once(const aniso_cache *c, int w, int h, aniso_precision p) {
  union { aniso_ellipse f[64]; aniso_ellipse_d d[64]; uint64_t bits[64 * 4]; } buf;
  uint64_t sum = 0;
  int x, y, n;
  for (y = 0; y < h; y++) {
    for (x = 0; x < w; x += n) {
      n = w - x < 64 ? w - x : 64;
      if (p == ANISO_FLOAT)
        bench_span_f(c, y, x, n, buf.f);
      else
        bench_span_d(c, y, x, n, buf.d);
      sum ^= buf.bits[(x + y) % n];
    }
  }
  return sum;
}

/* ---- time ------------------------------------------------------------------- */

static inline double bench_now_ms(void) {
  struct timespec t;
  clock_gettime(CLOCK_MONOTONIC, &t);
  return (double)t.tv_sec * 1e3 + (double)t.tv_nsec * 1e-6;
}

/* Processor time of the whole process: over wall time, how many cores it got. */
static inline double bench_cpu_ms(void) {
  struct timespec t;
  clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &t);
  return (double)t.tv_sec * 1e3 + (double)t.tv_nsec * 1e-6;
}

/* Median and quartiles of n samples (sorts them). */
typedef struct bench_stats { double median, p25, p75, min; int runs; } bench_stats;

static inline int bench_cmp_double(const void *a, const void *b) {
  double x = *(const double *)a, y = *(const double *)b;
  return (x > y) - (x < y);
}
static inline double bench_quantile(const double *sorted, int n, double q) {
  double pos = q * (double)(n - 1);
  int k = (int)pos;
  if (k >= n - 1) return sorted[n - 1];
  return sorted[k] + (pos - (double)k) * (sorted[k + 1] - sorted[k]);
}
static inline bench_stats bench_summarize(double *samples, int n) {
  bench_stats s;
  qsort(samples, (size_t)n, sizeof *samples, bench_cmp_double);
  s.median = bench_quantile(samples, n, 0.5);
  s.p25 = bench_quantile(samples, n, 0.25);
  s.p75 = bench_quantile(samples, n, 0.75);
  s.min = samples[0];
  s.runs = n;
  return s;
}

/* ---- the scene: a camera over a textured ground plane ------------------------- */

/* A row (p, q, t) of a map, read at (x', y') = (cr x - sr y + tx, sr x + cr y + ty)
   instead of (x, y): (p cr + q sr, q cr - p sr, p tx + q ty + t). */
static inline void bench_turn_row(double *p, double *q, double *t, double cr, double sr, double tx, double ty) {
  double p0 = *p, q0 = *q;
  *p = p0 * cr + q0 * sr;
  *q = q0 * cr - p0 * sr;
  *t += p0 * tx + q0 * ty;
}

/* The map of a camera 1 unit above the ground plane, 60 degrees of horizontal field
   of view, pitched down so that the horizon lies at row horizon_row (negative: above
   the screen, every pixel sees the ground), looking at a texture that repeats every
   `repeat` units of ground and is turned by `angle` radians against the screen, the
   camera then rolled by `roll` radians about its axis (0: level, the horizon a row).
   Dn = (y - horizon_row) cos(pitch): positive below the horizon. */
static inline void bench_ground_map(aniso_map *m, int w, int h, double horizon_row, double repeat, double angle,
                                    double roll) {
  double f = 0.5 * (double)w / tan(3.14159265358979 / 6.0), cy = 0.5 * (double)h, cx = 0.5 * (double)w;
  double pitch = atan((cy - horizon_row) / f), sp = sin(pitch), cp = cos(pitch);
  double ca = cos(angle) / repeat, sa = sin(angle) / repeat;
  double cr = cos(roll), sr = sin(roll), tx = cx - cr * cx + sr * cy, ty = cy - sr * cx - cr * cy;
  /* ground X = (x - cx) / Dn, ground Z = ((cy - y) sp + f cp) / Dn */
  double xa = 1.0, xc = -cx;                      /* X numerator: xa x + xc */
  double zb = -sp, zc = cy * sp + f * cp;         /* Z numerator: zb y + zc */
  m->a = ca * xa;  m->b = -sa * zb; m->c = ca * xc - sa * zc;
  m->d = sa * xa;  m->e = ca * zb;  m->f = sa * xc + ca * zc;
  m->g = 0.0;      m->h = cp;       m->i = f * sp - cy * cp;
  /* The roll: the rolled camera sees at (x, y) what the level one saw at (x, y) turned
     by `roll` about the screen's centre. Then g = h sin(roll): depth changes along a row. */
  bench_turn_row(&m->a, &m->b, &m->c, cr, sr, tx, ty);
  bench_turn_row(&m->d, &m->e, &m->f, cr, sr, tx, ty);
  bench_turn_row(&m->g, &m->h, &m->i, cr, sr, tx, ty);
}

/* The scene of the pipeline benches: the horizon at 30 % of the height (at the centre
   column), the texture repeating every 2 units, turned 0.5 radians. The bench scene is
   it level (roll 0: every row at one depth, the map's g = 0, the easy case); the rolled
   scene is it rolled BENCH_ROLL radians, its horizon tilted across the screen. */
#define BENCH_ROLL 0.3
static inline void bench_scene_map(aniso_map *m, int w, int h, double roll) {
  bench_ground_map(m, w, h, 0.3 * h, 2.0, 0.5, roll);
}

/* The pipeline benches' texture side and filters. */
#define BENCH_TEX 1024
#define BENCH_FILTERS 6
static const char *const bench_filter_names[BENCH_FILTERS] = {"nearest", "bilinear", "trilinear", "anisotropic",
                                                              "ewa", "ewa-fast"};

/* The pipeline benches' texture (BENCH_TEX x BENCH_TEX RGBA8, sRGB), with detail at
   every scale: a checkerboard of 64-texel squares, each holding a finer 8-texel checker
   and a thin grid line, in a few colours. */
static inline void bench_texture_pixels(unsigned char *px) {
  int x, y;
  for (y = 0; y < BENCH_TEX; y++)
    for (x = 0; x < BENCH_TEX; x++) {
      unsigned char *p = px + ((size_t)y * BENCH_TEX + (size_t)x) * 4;
      int coarse = ((x >> 6) + (y >> 6)) & 1, fine = ((x >> 3) + (y >> 3)) & 1, line = (x & 63) == 0 || (y & 63) == 0;
      p[0] = (unsigned char)(line ? 20 : coarse ? 200 + 40 * fine : 60 + 30 * fine);
      p[1] = (unsigned char)(line ? 20 : coarse ? 150 + 40 * fine : 90 + 30 * fine);
      p[2] = (unsigned char)(line ? 20 : coarse ? 90 + 20 * fine : 160 + 40 * fine);
      p[3] = 255;
    }
}

/* Texels each filter reads per pixel, estimated from the pixel's ellipse by the rules
   the header states for each filter (the filters expose no counter): nearest 1,
   bilinear 4, trilinear 8 (4 on level 0 alone), anisotropic that per probe times the
   probes, EWA the texel centres inside the clamped ellipse plus the reconstruction
   term on its level, and on the next one when two are blended. A degenerate ellipse
   (det <= 0, as near a tilted horizon) covers the whole texture: the filters read the
   last level, one trilinear probe there, EWA its one texel. */
static inline void bench_estimate_texels(double A, double B, double C, double F, double max_aniso,
                                         double texels[BENCH_FILTERS]) {
  double at = A / (BENCH_TEX * BENCH_TEX), bt = B / (BENCH_TEX * BENCH_TEX), ct = C / (BENCH_TEX * BENCH_TEX), det = at * ct - 0.25 * bt * bt;
  double half = 0.5 * (at - ct), lmax = 0.5 * (at + ct) + sqrt(half * half + 0.25 * bt * bt);
  double major = sqrt(F / (det / lmax)), minor = sqrt(F / lmax), top = log2((double)BENCH_TEX), kept, lod, n, scale;
  int k;
  texels[0] = 1;
  texels[1] = 4;
  if (!(det > 0) || !(major < 1e15)) { /* the library's "unbounded" footprint */
    texels[2] = texels[3] = texels[5] = 4;
    texels[4] = 1;
    return;
  }
  texels[2] = major > 1 && log2(major) < top ? 8 : 4;
  n = ceil(major / minor) < floor(max_aniso) ? ceil(major / minor) : floor(max_aniso);
  texels[3] = n * (major / n > 1 && log2(major / n) < top ? 8 : 4);
  kept = major > max_aniso * minor ? major / max_aniso : minor;
  lod = kept > 1 ? log2(kept) - 0.25 : 0; /* EWA: a quarter of a level finer, blended over the top quarter */
  if (lod < 0) lod = 0;
  texels[4] = 0;
  for (k = 0; k < 2; k++) { /* level floor(lod), and the next if blended */
    if (k == 1 && (lod - floor(lod) <= 0.75 || lod >= top)) break;
    scale = pow(2.0, -(floor(lod) + k));
    texels[4] += floor(lod) + k >= top ? 1 /* the last level is its mean */
                                       : 3.14159265 * sqrt(major * major * scale * scale + 1) * sqrt(kept * kept * scale * scale + 1);
  }
  /* EWA_FAST: probes one kept minor apart within the major radius, on log2(1.22 kept) */
  n = 2 * floor(major / kept) + 1;
  if (n > 63) n = 63;
  lod = log2(kept * sqrt(1.5));
  texels[5] = n * (lod > 0 && lod < top && lod != floor(lod) ? 8 : 4);
}

/* The four screen sizes of the paper's tables. */
static const int bench_sizes[4][2] = {{640, 480}, {1024, 768}, {1280, 720}, {1920, 1080}};

static const char *const bench_method_names[ANISO_METHOD_COUNT] = {
  "classic", "accelerated", "1 ellipse", "2 numerators", "3 num+denom", "separable"};
static const char *const bench_method_short[ANISO_METHOD_COUNT] = {"classic", "accel", "m1", "m2", "m3", "sep"};

/* ---- the paper's figures (double precision, Intel i5-4590) ----------------------- */

/* Seconds per screen, by size (rows as bench_sizes) and method (-1: not in the paper). */
static const double bench_paper_s[4][ANISO_METHOD_COUNT] = {
  {0.0073, 0.0059, 0.0018, 0.0051, 0.0044, -1},
  {0.0191, 0.0151, 0.0035, 0.0130, 0.0110, -1},
  {0.0225, 0.0175, 0.0056, 0.0152, 0.0128, -1},
  {0.0496, 0.0396, 0.0114, 0.0337, 0.0284, -1}};
/* The gains the paper printed, percent, over classic and over accelerated (-1: none). */
static const double bench_paper_gain_classic[4][ANISO_METHOD_COUNT] = {
  {-1, -1, 75.6, 30.7, 40.43, -1}, {-1, -1, 81.73, 31.74, 42.2, -1},
  {-1, -1, 75.0, 32.5, 43.13, -1}, {-1, -1, 77.11, 31.96, 42.7, -1}};
static const double bench_paper_gain_accel[4][ANISO_METHOD_COUNT] = {
  {-1, -1, -1, 13.97, 26.05, -1}, {-1, -1, -1, 13.49, 26.75, -1},
  {-1, -1, -1, 13.5, 27.12, -1}, {-1, -1, -1, 14.87, 28.31, -1}};
/* Extra memory in KB the paper printed (double). */
static const double bench_paper_kb[4][ANISO_METHOD_COUNT] = {
  {0, 0, 9600, 17.5, 2417.5, -1}, {0, 0, 24576, 28, 6172, -1},
  {0, 0, 28800, 31.25, 7231.25, -1}, {0, 0, 64800, 46.88, 16246.88, -1}};

/* ---- output ------------------------------------------------------------------- */

/* Opens dir/name for writing, or exits with a message. */
static inline FILE *bench_open(const char *dir, const char *name, const char *mode) {
  char path[1024];
  FILE *f;
  snprintf(path, sizeof path, "%s/%s", dir, name);
  f = fopen(path, mode);
  if (!f) {
    fprintf(stderr, "cannot open %s\n", path);
    exit(1);
  }
  return f;
}

/* A bench's targets: each verdict printed, written to out (where open) a line each, and counted. */
typedef struct bench_targets { FILE *out; int met, missed; } bench_targets;
static inline void bench_target(bench_targets *t, int met, const char *fmt, ...) {
  char line[512];
  va_list ap;
  va_start(ap, fmt);
  vsnprintf(line, sizeof line, fmt, ap);
  va_end(ap);
  printf("  %-7s %s\n", met ? "MET" : "MISSED", line);
  if (t->out) fprintf(t->out, "%s %s\n", met ? "MET" : "MISSED", line);
  if (met) t->met++;
  else t->missed++;
}

/* A fatal error in a bench: say what and stop. */
static inline void bench_check(aniso_result r, const char *what) {
  if (r != ANISO_OK) {
    fprintf(stderr, "%s: %s\n", what, aniso_result_string(r));
    exit(1);
  }
}

/* The pixels of a w x h screen that see the plane, and the texels each filter reads per
   such pixel on average (estimated as above). */
static inline size_t bench_texels_per_pixel(const aniso_map *map, int w, int h, double max_aniso,
                                            double texels[BENCH_FILTERS]) {
  aniso_cache cache;
  aniso_ellipse e;
  double sum[BENCH_FILTERS] = {0, 0, 0, 0, 0}, one[BENCH_FILTERS];
  size_t shaded = 0;
  int x, y, f;
  bench_check(aniso_cache_init(&cache, ANISO_CLASSIC, ANISO_DOUBLE, map, w, h), "aniso_cache_init");
  for (y = 0; y < h; y++)
    for (x = 0; x < w; x++) {
      aniso_cache_ellipse(&cache, x, y, &e);
      if (!(e.F > 0)) continue;
      shaded++;
      bench_estimate_texels((double)e.A, (double)e.B, (double)e.C, (double)e.F, max_aniso, one);
      for (f = 0; f < BENCH_FILTERS; f++) sum[f] += one[f];
    }
  for (f = 0; f < BENCH_FILTERS; f++) texels[f] = sum[f] / (double)shaded;
  aniso_cache_free(&cache);
  return shaded;
}

#endif

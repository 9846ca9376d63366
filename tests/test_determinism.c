/* Determinism: the same inputs give bit-identical outputs, run after run, however the
   work is split: rows shared between threads, a row cut into spans anywhere, one
   pixel at a time, a cache built at once or reached by updates. And across builds
   (the six configurations of make test: compilers, C and C++, optimization levels,
   vectorized or not): each run compares what it computed with what the first
   configuration recorded, within the accuracy the header documents, and says how
   much of it was bit-identical.

   A built cache is read only, so which thread asks for a row cannot change its answer
   unless the answer depends on state; splitting rows in one thread therefore checks
   the same property, and the two-thread run (glibc 2.34+, where pthreads need no
   extra library) checks it under real concurrency (and, in the sanitizer build, that
   queries write nothing shared). */
#ifndef _POSIX_C_SOURCE
#define _POSIX_C_SOURCE 200809L
#endif
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <math.h>
/* the implementation: tests/aniso_impl.c, linked (one object per configuration) */
#include "aniso_cache.h"
#include "test.h"

#if defined(__GLIBC__) && (__GLIBC__ > 2 || (__GLIBC__ == 2 && __GLIBC_MINOR__ >= 34))
#define HAVE_THREADS 1
#include <pthread.h>
#else
#define HAVE_THREADS 0
#endif

#define W 240
#define H 136
#define PAD 5 /* queried beyond each end of a row: the invalid ellipse */
#define ROW (W + 2 * PAD)

static unsigned long long rng = 0x9e3779b97f4a7c15ull;
static unsigned rnd(unsigned n) {
  rng = rng * 6364136223846793005ull + 1442695040888963407ull;
  return (unsigned)(rng >> 33) % n;
}

/* A ground plane seen by a camera: a square of texture (8 x 8 repeats, turned by
   `turn` against the screen) on a trapezoid whose sides meet on the horizon, row
   0.44 H, inside the screen. */
static aniso_map plane_map(double turn) {
  double screen[8] = {0.4 * W, 0.5 * H, 0.6 * W, 0.5 * H, 1.5 * W, (double)H, -0.5 * W, (double)H};
  double corners[8] = {0, 0, 8, 0, 8, 8, 0, 8}, tex[8], c = cos(turn), s = sin(turn);
  aniso_map m;
  int k;
  for (k = 0; k < 4; k++) {
    tex[2 * k] = c * corners[2 * k] - s * corners[2 * k + 1];
    tex[2 * k + 1] = s * corners[2 * k] + c * corners[2 * k + 1];
  }
  CHECK(aniso_map_from_quad(&m, screen, tex) == ANISO_OK);
  return m;
}

/* Every row of the cache with PAD pixels either side, one span per row. */
typedef struct frame { aniso_ellipse f[H][ROW]; aniso_ellipse_d d[H][ROW]; } frame;

static void whole_rows(const aniso_cache *c, frame *out) {
  int y;
  for (y = 0; y < H; y++) {
    aniso_cache_ellipse_span(c, y, -PAD, ROW, out->f[y]);
    aniso_cache_ellipse_span_d(c, y, -PAD, ROW, out->d[y]);
  }
}

/* Row y cut into random pieces, asked for in a random order. */
static void row_in_pieces(const aniso_cache *c, int y, aniso_ellipse *f, aniso_ellipse_d *d) {
  int cut[ROW + 1], order[ROW], n = 0, x, k;
  for (x = 0; x < ROW; x += 1 + (int)rnd(x < 8 ? 3u : 70u)) cut[n++] = x;
  cut[n] = ROW;
  for (k = 0; k < n; k++) order[k] = k;
  for (k = n - 1; k > 0; k--) { /* Fisher-Yates */
    int j = (int)rnd((unsigned)(k + 1)), t = order[k];
    order[k] = order[j];
    order[j] = t;
  }
  for (k = 0; k < n; k++) {
    int at = cut[order[k]], len = cut[order[k] + 1] - at;
    aniso_cache_ellipse_span(c, y, at - PAD, len, f + at);
    aniso_cache_ellipse_span_d(c, y, at - PAD, len, d + at);
  }
}

static int same_frame(const frame *a, const frame *b) { return memcmp(a, b, sizeof(*a)) == 0; }

static frame reference, other;

#if HAVE_THREADS
typedef struct worker { const aniso_cache *c; frame *out; int first, step; } worker;
static void *work(void *arg) {
  worker *w = (worker *)arg;
  int y;
  for (y = w->first; y < H; y += w->step) {
    aniso_cache_ellipse_span(w->c, y, -PAD, ROW, w->out->f[y]);
    aniso_cache_ellipse_span_d(w->c, y, -PAD, ROW, w->out->d[y]);
  }
  return NULL;
}
/* Two threads, alternate rows (as a renderer shares a frame). */
static int rows_by_threads(const aniso_cache *c, frame *out) {
  pthread_t t;
  worker a, b;
  a.c = b.c = c;
  a.out = b.out = out;
  a.first = 0;
  b.first = 1;
  a.step = b.step = 2;
  if (pthread_create(&t, NULL, work, &b) != 0) return 0;
  work(&a);
  pthread_join(t, NULL);
  return 1;
}
#endif

/* ---- one cache: every way of asking gives the same bits ---- */

static void test_splits(aniso_method m, aniso_precision p, const aniso_map *map) {
  aniso_cache c, again;
  int x, y, ok = 1, valid = 0;
  if (aniso_cache_init(&c, m, p, map, W, H) != ANISO_OK) {
    CHECK_MSG(0, "init of method %d failed", (int)m);
    return;
  }
  whole_rows(&c, &reference);
  for (y = 0; y < H; y++)
    for (x = 0; x < ROW; x++) valid += reference.f[y][x].F > 0.0f;
  CHECK_MSG(valid > W * H / 3 && valid < W * H, "method %d: %d valid pixels (the horizon should cut the frame)", (int)m, valid);

  /* run after run: a second cache from the same inputs */
  CHECK(aniso_cache_init(&again, m, p, map, W, H) == ANISO_OK);
  whole_rows(&again, &other);
  CHECK_MSG(same_frame(&reference, &other), "method %d precision %d: a second build differs", (int)m, (int)p);
  aniso_cache_free(&again);

  /* random pieces, in random order */
  memset(&other, 0x55, sizeof(other));
  for (y = 0; y < H; y++) row_in_pieces(&c, y, other.f[y], other.d[y]);
  CHECK_MSG(same_frame(&reference, &other), "method %d precision %d: spans in pieces differ", (int)m, (int)p);

  /* one pixel at a time, rows bottom up */
  for (y = H - 1; y >= 0; y--)
    for (x = 0; x < ROW; x++) {
      aniso_ellipse e;
      aniso_cache_ellipse(&c, x - PAD, y, &e);
      ok &= memcmp(&e, &reference.f[y][x], sizeof(e)) == 0;
    }
  CHECK_MSG(ok, "method %d precision %d: pixel queries differ from spans", (int)m, (int)p);

#if HAVE_THREADS
  memset(&other, 0x55, sizeof(other));
  CHECK(rows_by_threads(&c, &other));
  CHECK_MSG(same_frame(&reference, &other), "method %d precision %d: two threads differ", (int)m, (int)p);
#endif
  aniso_cache_free(&c);
}

/* ---- shading: the filters read the texture and the cache only ---- */

static float shaded[H][ROW * 4], shaded2[H][ROW * 4];

static void shade_rows(const aniso_cache *c, const aniso_texture *t, const aniso_sampler *s, int first, int step,
                       float (*out)[ROW * 4]) {
  int y;
  for (y = first; y < H; y += step) aniso_shade_span(c, t, s, y, -PAD, ROW, out[y]);
}

#if HAVE_THREADS
typedef struct shader { const aniso_cache *c; const aniso_texture *t; const aniso_sampler *s; int first; } shader;
static void *shade_work(void *arg) {
  shader *w = (shader *)arg;
  shade_rows(w->c, w->t, w->s, w->first, 2, shaded2);
  return NULL;
}
#endif

/* Every filter, a whole frame: whole rows, rows in random pieces, and (with threads)
   alternate rows on two threads give the same bits. */
static void test_shading(void) {
  static unsigned char texels[64 * 64 * 4];
  aniso_map map = plane_map(0.7);
  aniso_texture t;
  aniso_sampler s;
  aniso_cache c;
  int k, f, y;
  for (k = 0; k < 64 * 64 * 4; k++) texels[k] = (unsigned char)((k * 7 + (k >> 8) * 13) ^ (k >> 5));
  CHECK(aniso_texture_init_rgba8(&t, texels, 64, 64, 0, 1) == ANISO_OK);
  CHECK(aniso_cache_init(&c, ANISO_CACHE_SEPARABLE, ANISO_FLOAT, &map, W, H) == ANISO_OK);
  aniso_sampler_default(&s);
  s.wrap_v = ANISO_WRAP_MIRROR;
  for (f = ANISO_FILTER_NEAREST; f <= ANISO_FILTER_EWA_FAST; f++) {
    s.filter = (aniso_filter)f;
    memset(shaded, 0, sizeof(shaded));
    shade_rows(&c, &t, &s, 0, 1, shaded);
    for (y = 0, k = 0; y < H * ROW; y++) k += shaded[y / ROW][4 * (y % ROW) + 3] != 0.0f;
    CHECK_MSG(k > W * H / 3, "filter %d shaded only %d pixels", f, k);
    memset(shaded2, 0, sizeof(shaded2));
    for (y = 0; y < H; y++) {
      int x = 0;
      while (x < ROW) {
        int n = 1 + (int)rnd(90u);
        if (n > ROW - x) n = ROW - x;
        aniso_shade_span(&c, &t, &s, y, x - PAD, n, shaded2[y] + 4 * x);
        x += n;
      }
    }
    CHECK_MSG(memcmp(shaded, shaded2, sizeof(shaded)) == 0, "filter %d: rows shaded in pieces differ", f);
#if HAVE_THREADS
    {
      pthread_t th;
      shader a, b;
      memset(shaded2, 0, sizeof(shaded2));
      a.c = b.c = &c;
      a.t = b.t = &t;
      a.s = b.s = &s;
      a.first = 0;
      b.first = 1;
      CHECK(pthread_create(&th, NULL, shade_work, &b) == 0);
      shade_work(&a);
      pthread_join(th, NULL);
      CHECK_MSG(memcmp(shaded, shaded2, sizeof(shaded)) == 0, "filter %d: rows shaded by two threads differ", f);
    }
#endif
  }
  aniso_cache_free(&c);
  aniso_texture_free(&t);
}

/* ---- built at once, or reached by updates ---- */

static void test_updates(aniso_method m, aniso_precision p, const aniso_map *map, const aniso_map *unrelated) {
  aniso_cache c;
  if (aniso_cache_init(&c, m, p, map, W, H) != ANISO_OK) return;
  whole_rows(&c, &reference);
  aniso_cache_free(&c);

  /* from another map and size: everything rebuilt */
  CHECK(aniso_cache_init(&c, m, p, unrelated, W / 3, H / 2) == ANISO_OK);
  CHECK(aniso_cache_update(&c, map, W, H) == ANISO_OK);
  whole_rows(&c, &other);
  CHECK_MSG(same_frame(&reference, &other), "method %d precision %d: updated from another map differs", (int)m, (int)p);

  /* the same map again: nothing rebuilt, nothing changed */
  CHECK(aniso_cache_update(&c, map, W, H) == ANISO_OK);
  CHECK(aniso_cache_last_rebuild(&c) == 0);
  whole_rows(&c, &other);
  CHECK_MSG(same_frame(&reference, &other), "method %d precision %d: a repeated update changed values", (int)m, (int)p);
  aniso_cache_free(&c);

  /* grown from a smaller cache of the same map (kept rows and columns), and shrunk
     from a larger one */
  CHECK(aniso_cache_init(&c, m, p, map, W / 2 + 1, H / 3) == ANISO_OK);
  CHECK(aniso_cache_update(&c, map, W, H) == ANISO_OK);
  whole_rows(&c, &other);
  CHECK_MSG(same_frame(&reference, &other), "method %d precision %d: grown cache differs", (int)m, (int)p);
  aniso_cache_free(&c);
  CHECK(aniso_cache_init(&c, m, p, map, W + 31, H + 9) == ANISO_OK);
  CHECK(aniso_cache_update(&c, map, W, H) == ANISO_OK);
  whole_rows(&c, &other);
  CHECK_MSG(same_frame(&reference, &other), "method %d precision %d: shrunk cache differs", (int)m, (int)p);
  aniso_cache_free(&c);
}

/* ---- across builds ---- */

/* FNV-1a of a file's bytes, 0 if it cannot be read. */
static unsigned long long file_hash(const char *path) {
  FILE *f = fopen(path, "rb");
  unsigned long long h = 14695981039346656037ull;
  int ch;
  if (!f) return 0;
  while ((ch = fgetc(f)) != EOF) h = (h ^ (unsigned long long)ch) * 1099511628211ull;
  fclose(f);
  return h;
}

/* Every method and precision at a fixed set of pixels, in double. */
#define PROBES 97
#define RECORD (ANISO_METHOD_COUNT * 2 * PROBES * 4)
static void record(const aniso_map *map, double *out) {
  int m, p, k, n = 0;
  for (m = 0; m < ANISO_METHOD_COUNT; m++)
    for (p = 0; p < 2; p++) {
      aniso_cache c;
      if (aniso_cache_init(&c, (aniso_method)m, (aniso_precision)p, map, W, H) != ANISO_OK) return;
      for (k = 0; k < PROBES; k++) {
        aniso_ellipse_d e;
        aniso_cache_ellipse_span_d(&c, (k * 7) % H, (k * 37) % W, 1, &e);
        out[n++] = e.A;
        out[n++] = e.B;
        out[n++] = e.C;
        out[n++] = e.F;
      }
      aniso_cache_free(&c);
    }
}

/* The first configuration to run writes its values (keyed by the header and this
   file, so an edit starts afresh) into ANISO_TEST_SHARED (tests/run.sh; else
   ANISO_TEST_OUT); the others compare with them: within the documented accuracy (1e-4
   of the ellipse's scale in float, 1e-9 in double, twice over for two builds), and
   report how many values were bit-identical. The record is written in this build's own
   folder and renamed into place, so that a build running at the same time reads all of
   it or none. */
static void test_across_builds(const aniso_map *map) {
  static double mine[RECORD], theirs[RECORD];
  const char *own = getenv("ANISO_TEST_OUT"), *shared = getenv("ANISO_TEST_SHARED");
  char path[1024], draft[1024];
  FILE *f;
  int k, identical = 0, ok = 1;
  if (!own) own = "build";
  if (!shared) shared = own;
  record(map, mine);
  snprintf(path, sizeof(path), "%s/determinism-%016llx-%016llx.bin", shared, file_hash("aniso_cache.h"),
           file_hash("tests/test_determinism.c"));
  f = fopen(path, "rb");
  if (!f || fread(theirs, sizeof(double), RECORD, f) != RECORD) {
    if (f) fclose(f);
    snprintf(draft, sizeof(draft), "%s/determinism-draft.bin", own);
    f = fopen(draft, "wb");
    if (f) {
      int written = fwrite(mine, sizeof(double), RECORD, f) == RECORD;
      if (fclose(f) == 0 && written) (void)rename(draft, path);
    }
    printf("determinism: values recorded in %s for the other builds\n", path);
    return;
  }
  fclose(f);
  for (k = 0; k < RECORD; k += 4) {
    int p = (k / (PROBES * 4)) % 2, j;
    double scale = fabs(theirs[k]) + fabs(theirs[k + 2]), tol = 2.0 * (p == ANISO_FLOAT ? 1e-4 : 1e-9);
    for (j = 0; j < 4; j++) {
      double s = j == 3 ? 0.25 * scale * scale : scale;
      identical += memcmp(&mine[k + j], &theirs[k + j], sizeof(double)) == 0;
      ok &= fabs(mine[k + j] - theirs[k + j]) <= tol * s;
    }
  }
  CHECK_MSG(ok, "values differ from another build's beyond the documented accuracy (%s)", path);
  printf("determinism: %d of %d values bit-identical to the first build's\n", identical, RECORD);
}

int main(void) {
  aniso_map map = plane_map(0.4), unrelated = plane_map(-1.1);
  int m, p;
  for (m = 0; m < ANISO_METHOD_COUNT; m++)
    for (p = 0; p < 2; p++) {
      test_splits((aniso_method)m, (aniso_precision)p, &map);
      test_updates((aniso_method)m, (aniso_precision)p, &map, &unrelated);
    }
  test_shading();
  test_across_builds(&map);
  return test_summary("determinism");
}

/* Quick timing of the filters: a 1280x720 receding ground plane (horizon in frame, the
   texture turned 0.5 rad), a 1024x1024 RGBA texture, one thread, aniso_shade_span per
   row. Prints the best of a few frames per filter, in ms; then EWA on two threads
   shading alternate rows (wall time).
   Build: cc -std=c99 -O2 -I. bench/filters_quick.c -o filters_quick -lm -pthread
   Run:   ./filters_quick [max_anisotropy (8)] */
#define _POSIX_C_SOURCE 200809L
#define ANISO_CACHE_IMPLEMENTATION
#include "aniso_cache.h"
#include <stdio.h>
#include <stdlib.h>
#include <time.h>
#include <pthread.h>

#define W 1280
#define H 720
#define TS 1024

static double now_ms(void) {
  struct timespec ts;
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &ts);
  return (double)ts.tv_sec * 1e3 + (double)ts.tv_nsec * 1e-6;
}

/* Camera at height 1 pitched down 0.35 rad, focal 900 px; texture 2 world units wide. */
static void ground_map(aniso_map *m) {
  double sp = sin(0.35), cp = cos(0.35), ca = cos(0.5), sa = sin(0.5), f = 900.0, cx = W / 2.0, cy = H / 2.0;
  double xa = 1.0, xc = -cx, zb = -sp, zc = cy * sp + f * cp, scale = 2.0;
  m->a = ca * xa / scale; m->b = -sa * zb / scale; m->c = (ca * xc - sa * zc) / scale;
  m->d = sa * xa / scale; m->e = ca * zb / scale; m->f = (sa * xc + ca * zc) / scale;
  m->g = 0.0; m->h = cp; m->i = f * sp - cy * cp;
}

typedef struct job {
  const aniso_cache *cache;
  const aniso_texture *tex;
  const aniso_sampler *s;
  int first;
  float out[W * 4];
} job;

static void *shade_rows(void *arg) { /* every other row from job->first */
  job *j = (job *)arg;
  int y;
  for (y = j->first; y < H; y += 2) aniso_shade_span(j->cache, j->tex, j->s, y, 0, W, j->out);
  return NULL;
}

static double wall_ms(void) {
  struct timespec ts;
  clock_gettime(CLOCK_MONOTONIC, &ts);
  return (double)ts.tv_sec * 1e3 + (double)ts.tv_nsec * 1e-6;
}

int main(int argc, char **argv) {
  static const char *names[5] = {"nearest", "bilinear", "trilinear", "anisotropic", "ewa"};
  unsigned char *px = (unsigned char *)malloc((size_t)TS * TS * 4);
  float *out = (float *)malloc(sizeof(float) * W * 4);
  float aniso = argc > 1 ? (float)atof(argv[1]) : 8.0f;
  aniso_texture tex;
  aniso_cache cache;
  aniso_map map;
  int i, j, k, rep;
  double sink = 0;
  for (j = 0; j < TS; j++)
    for (i = 0; i < TS; i++)
      for (k = 0; k < 4; k++) px[((size_t)j * TS + (size_t)i) * 4 + (size_t)k] = (unsigned char)(((i / 8 + j / 8) & 1) * 160 + (i * 7 + j * 13 + k * 50) % 90);
  if (aniso_texture_init_rgba8(&tex, px, TS, TS, 0, 1) != ANISO_OK) return 1;
  ground_map(&map);
  if (aniso_cache_init(&cache, ANISO_CACHE_SEPARABLE, ANISO_FLOAT, &map, W, H) != ANISO_OK) return 1;
  printf("1280x720 ground plane, 1024x1024 texture, max anisotropy %.0f, one thread (best of 5, thread CPU time):\n", (double)aniso);
  for (k = 0; k < 5; k++) {
    aniso_sampler s;
    double best = 1e30;
    aniso_sampler_default(&s);
    s.filter = (aniso_filter)k;
    s.max_anisotropy = aniso;
    for (rep = 0; rep < 5; rep++) {
      double t0 = now_ms(), t1;
      int y;
      for (y = 0; y < H; y++) {
        aniso_shade_span(&cache, &tex, &s, y, 0, W, out);
        sink += (double)out[4 * (y % W)];
      }
      t1 = now_ms() - t0;
      if (t1 < best) best = t1;
    }
    printf("  %-12s %7.1f ms\n", names[k], best);
  }
  { /* EWA, one thread against two threads on alternate rows, wall time */
    static job jobs[2];
    aniso_sampler s;
    double one = 1e30, two = 1e30;
    aniso_sampler_default(&s);
    s.max_anisotropy = aniso;
    for (k = 0; k < 2; k++) {
      jobs[k].cache = &cache;
      jobs[k].tex = &tex;
      jobs[k].s = &s;
      jobs[k].first = k;
    }
    for (rep = 0; rep < 3; rep++) {
      pthread_t th;
      double t0 = wall_ms(), t1;
      shade_rows(&jobs[0]);
      shade_rows(&jobs[1]);
      t1 = wall_ms() - t0;
      if (t1 < one) one = t1;
      t0 = wall_ms();
      pthread_create(&th, NULL, shade_rows, &jobs[1]);
      shade_rows(&jobs[0]);
      pthread_join(th, NULL);
      t1 = wall_ms() - t0;
      if (t1 < two) two = t1;
    }
    printf("  ewa, wall time: one thread %.1f ms, two threads (alternate rows) %.1f ms: %.2fx\n", one, two,
           one / two);
  }
  aniso_cache_free(&cache);
  aniso_texture_free(&tex);
  free(px);
  free(out);
  return sink == 12345.0;
}

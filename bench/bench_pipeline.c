/* The whole filtering pipeline: frames of a receding textured ground plane (1024x1024
   RGBA texture, horizon in frame) shaded span by span with every filter, on one and
   two threads (blocks of 8 rows in turn, the two timed in alternate frames), at 1280x720
   and 1920x1080; per coefficient method, how much of a frame the ellipse coefficients
   take; and the rolled scene (the same plane, the camera rolled: rows no longer at one
   depth) against the bench scene, one thread pinned to a core, the scenes in alternate
   frames, per pixel drawn and per texel read.

   usage: bench_pipeline OUT_DIR [FRAMES]
   prints the tables, writes OUT_DIR/pipeline.csv, OUT_DIR/scenes.csv,
   OUT_DIR/pipeline_ewa_1280x720.ppm and OUT_DIR/pipeline_ewa_rolled_1280x720.ppm */
#ifdef __linux__
#define _GNU_SOURCE /* sched_setaffinity */
#include <sched.h>
#endif
#include "bench.h"
#include "bench_units.h"
#include <pthread.h>

#define MAX_THREADS 2
#define MAX_ANISO 8
#define SCENE_ROUNDS 11 /* rounds of the rolled scene against the bench scene: about 8 s in all */

static const aniso_filter filters[] = {ANISO_FILTER_NEAREST, ANISO_FILTER_BILINEAR, ANISO_FILTER_TRILINEAR,
                                       ANISO_FILTER_ANISOTROPIC, ANISO_FILTER_EWA, ANISO_FILTER_EWA_FAST};

/* The bench texture (bench.h), sRGB bytes kept at 16 bits a channel. */
static void make_texture(aniso_texture *t) {
  unsigned char *px = (unsigned char *)malloc((size_t)BENCH_TEX * BENCH_TEX * 4);
  if (!px) exit(1);
  bench_texture_pixels(px);
  bench_check(aniso_texture_init_rgba8(t, px, BENCH_TEX, BENCH_TEX, 0, 1), "aniso_texture_init_rgba8");
  free(px);
}

/* One thread's share of a frame: row blocks first, first + step, ... (bench_row_is_mine) */
typedef struct job {
  const aniso_cache *cache;
  const aniso_texture *tex;
  const aniso_sampler *sampler;
  float *frame;
  int w, h, first, step;
} job;

static void *shade_rows(void *arg) {
  const job *j = (const job *)arg;
  int y;
  for (y = 0; y < j->h; y++)
    if (bench_row_is_mine(y, j->first, j->step))
      aniso_shade_span(j->cache, j->tex, j->sampler, y, 0, j->w, j->frame + (size_t)y * (size_t)j->w * 4);
  return NULL;
}

/* Shades one frame on `threads` threads, rows split between them; returns ms. */
static double render(const aniso_cache *c, const aniso_texture *t, const aniso_sampler *s, float *frame, int w, int h,
                     int threads) {
  pthread_t tid[MAX_THREADS];
  job jobs[MAX_THREADS];
  double t0 = bench_now_ms();
  int k;
  for (k = 0; k < threads; k++) {
    jobs[k].cache = c;
    jobs[k].tex = t;
    jobs[k].sampler = s;
    jobs[k].frame = frame;
    jobs[k].w = w;
    jobs[k].h = h;
    jobs[k].first = k;
    jobs[k].step = threads;
  }
  for (k = 1; k < threads; k++)
    if (pthread_create(&tid[k], NULL, shade_rows, &jobs[k]) != 0) exit(1);
  shade_rows(&jobs[0]);
  for (k = 1; k < threads; k++) pthread_join(tid[k], NULL);
  return bench_now_ms() - t0;
}

/* The coefficients alone, as the span shader gets them (64 pixels at a time): ms. */
static double coefficients_only(const aniso_cache *c, int w, int h) {
  static volatile uint64_t sink;
  double t0 = bench_now_ms();
  sink = sink ^ bench_pass_at_once(c, w, h, ANISO_FLOAT); /* read and written: clang's unused-but-set warning */
  return bench_now_ms() - t0;
}

/* What a timed frame renders: a cache (a scene) on a number of threads. */
typedef struct config { const aniso_cache *cache; int threads; } config;
#define MAX_CONFIGS 2
#define MAX_FRAMES 64

/* Frame times of n configurations compared with each other: a warm-up frame of each,
   then rounds of one frame of each, in order and in reverse by turns (so that the
   machine's changes of speed fall on all of them alike and none is always first), up to
   `frames` rounds, stopping after ms_budget a configuration once 2 rounds are timed.
   Per configuration: the median frame, its processor time (for one thread, about what
   the frame takes on a core nobody else uses), and how many cores the process got
   (processor over wall time: fewer when others use the machine). */
typedef struct frame_stats { bench_stats t, cpu; double cores; } frame_stats;

static void time_frames(const config *cf, int n, const aniso_texture *t, const aniso_sampler *s, float *frame,
                        int w, int h, int frames, double ms_budget, frame_stats *out) {
  double ms[MAX_CONFIGS][MAX_FRAMES], cpu[MAX_CONFIGS][MAX_FRAMES], wall[MAX_CONFIGS] = {0}, cpu_sum[MAX_CONFIGS] = {0};
  int k = 0, j;
  if (frames > MAX_FRAMES) frames = MAX_FRAMES;
  for (j = 0; j < n; j++) render(cf[j].cache, t, s, frame, w, h, cf[j].threads);
  while (k < frames && (k < 2 || wall[0] < ms_budget)) {
    for (j = 0; j < n; j++) {
      int c = k % 2 ? n - 1 - j : j;
      double c0 = bench_cpu_ms();
      ms[c][k] = render(cf[c].cache, t, s, frame, w, h, cf[c].threads);
      cpu[c][k] = bench_cpu_ms() - c0;
      wall[c] += ms[c][k];
      cpu_sum[c] += cpu[c][k];
    }
    k++;
  }
  for (j = 0; j < n; j++) {
    out[j].cores = cpu_sum[j] / wall[j];
    out[j].t = bench_summarize(ms[j], k);
    out[j].cpu = bench_summarize(cpu[j], k);
  }
}

/* The frame as a binary PPM, sRGB-encoded, so one can see what was timed. */
static void write_ppm(const char *dir, const char *name, const float *frame, int w, int h) {
  FILE *f = bench_open(dir, name, "wb");
  size_t k;
  fprintf(f, "P6\n%d %d\n255\n", w, h);
  for (k = 0; k < (size_t)w * (size_t)h * 4; k++) {
    double v = frame[k] < 0 ? 0 : frame[k] > 1 ? 1 : (double)frame[k];
    if (k % 4 == 3) continue;
    v = v <= 0.0031308 ? 12.92 * v : 1.055 * pow(v, 1 / 2.4) - 0.055;
    fputc((int)(v * 255.0 + 0.5), f);
  }
  fclose(f);
}

/* The scene at one screen size, level (roll 0) or rolled: its map, a frame buffer, how
   many pixels see ground (are drawn: in front of the horizon), and the estimated texels
   per such pixel for each filter. */
typedef struct scene {
  int w, h;
  double roll;
  aniso_map map;
  float *frame;
  size_t shaded;
  double texels[BENCH_FILTERS];
} scene;

static void scene_init(scene *sc, int w, int h, double roll, double max_aniso) {
  sc->w = w;
  sc->h = h;
  sc->roll = roll;
  sc->frame = (float *)calloc((size_t)w * (size_t)h * 4, sizeof(float));
  if (!sc->frame) exit(1);
  bench_scene_map(&sc->map, w, h, roll);
  sc->shaded = bench_texels_per_pixel(&sc->map, w, h, max_aniso, sc->texels);
}

static FILE *csv;

static void csv_row(const scene *sc, int filter, int threads, aniso_method m, frame_stats t, double coeff_ms) {
  fprintf(csv, "%d,%d,%s,%d,%d,float,%d,%.3f,%.3f,%.3f,%.3f,%.2f,%.1f,%.2f,%.3f,%.4f\n", sc->w, sc->h,
          bench_filter_names[filter], threads, (int)m, t.t.runs, t.t.median, t.t.p25, t.t.p75, t.cpu.median,
          t.t.median * 1e6 / (double)sc->shaded, sc->texels[filter], t.cores, coeff_ms, coeff_ms / t.t.median);
}

/* Every filter on one and two threads (in alternate frames), with one cache method. */
static void filters_table(const char *dir, scene *sc, const aniso_texture *tex, aniso_method method, int frames,
                          double ms_budget) {
  aniso_sampler sampler;
  aniso_cache cache;
  config cf[2];
  double coeff;
  int f;
  aniso_sampler_default(&sampler);
  sampler.max_anisotropy = MAX_ANISO;
  bench_check(aniso_cache_init(&cache, method, ANISO_FLOAT, &sc->map, sc->w, sc->h), "aniso_cache_init");
  coefficients_only(&cache, sc->w, sc->h);
  coeff = coefficients_only(&cache, sc->w, sc->h);
  cf[0].cache = cf[1].cache = &cache;
  cf[0].threads = 1;
  cf[1].threads = 2;
  for (f = 0; f < BENCH_FILTERS; f++) {
    frame_stats t[2], t1, t2;
    sampler.filter = filters[f];
    time_frames(cf, 2, tex, &sampler, sc->frame, sc->w, sc->h, frames, ms_budget, t);
    t1 = t[0];
    t2 = t[1];
    if (filters[f] == ANISO_FILTER_EWA && sc->w == 1280) write_ppm(dir, "pipeline_ewa_1280x720.ppm", sc->frame, sc->w, sc->h);
    printf("%4dx%-5d %-12s %9.2f %9.2f %5.2f %7.1f %9.2f %5.2f %7.1f %6.2fx %7.1f %6.1f%%\n", sc->w, sc->h,
           bench_filter_names[f], t1.t.median, t1.cpu.median, t1.cores, t1.t.median * 1e6 / (double)sc->shaded, t2.t.median,
           t2.cores, t2.t.median * 1e6 / (double)sc->shaded, t1.t.median / t2.t.median, sc->texels[f],
           100.0 * coeff / t1.t.median);
    csv_row(sc, f, 1, method, t1, coeff);
    csv_row(sc, f, 2, method, t2, coeff);
  }
  aniso_cache_free(&cache);
}

/* Per coefficient method, single thread: the frame with trilinear and EWA, and the
   share of it the coefficients alone take. */
static void methods_table(scene *sc, const aniso_texture *tex, int frames, double ms_budget) {
  static const int which[] = {2, 4}; /* trilinear, ewa */
  aniso_sampler sampler;
  config cf;
  int m, k;
  aniso_sampler_default(&sampler);
  sampler.max_anisotropy = MAX_ANISO;
  printf("\nPer coefficient method, %dx%d, one thread: the coefficients alone (64-pixel spans) and their share of "
         "the frame\n", sc->w, sc->h);
  printf("%-13s %10s %13s %7s %13s %7s\n", "method", "coeffs ms", "trilinear ms", "share", "ewa ms", "share");
  for (m = 0; m < ANISO_METHOD_COUNT; m++) {
    aniso_cache cache;
    double coeff;
    frame_stats t[2];
    bench_check(aniso_cache_init(&cache, (aniso_method)m, ANISO_FLOAT, &sc->map, sc->w, sc->h), "aniso_cache_init");
    coefficients_only(&cache, sc->w, sc->h);
    coeff = coefficients_only(&cache, sc->w, sc->h);
    cf.cache = &cache;
    cf.threads = 1;
    for (k = 0; k < 2; k++) {
      sampler.filter = filters[which[k]];
      time_frames(&cf, 1, tex, &sampler, sc->frame, sc->w, sc->h, frames, ms_budget, &t[k]);
      csv_row(sc, which[k], 1, (aniso_method)m, t[k], coeff);
    }
    printf("%-13s %10.3f %13.2f %6.1f%% %13.2f %6.1f%%\n", bench_method_names[m], coeff, t[0].t.median,
           100.0 * coeff / t[0].t.median, t[1].t.median, 100.0 * coeff / t[1].t.median);
    aniso_cache_free(&cache);
  }
}

/* Pins this thread, and the threads it starts after, to core 1, as make bench-ab pins
   itself with taskset -c 1: on a machine that others use too, a thread that the kernel
   does not move from core to core times more steadily. 1 if pinned (Linux only). */
static int pin_to_core_1(void) {
#ifdef __linux__
  cpu_set_t set;
  CPU_ZERO(&set);
  CPU_SET(1, &set);
  return sched_setaffinity(0, sizeof set, &set) == 0;
#else
  return 0;
#endif
}

/* The rolled scene against the bench scene (the same size): every filter on one thread,
   the two scenes in alternate frames, per pixel drawn and per texel read (texels per
   pixel drawn as bench.h estimates them). The rolled scene's rows are not at one depth,
   so what a filter saves on the bench scene's rows (footprints alike along a row, texels
   read in order) it does not save there: per texel read, issue 20 asks at most 1.15x. */
static void scenes_table(const char *dir, const scene *level, const scene *rolled, const aniso_texture *tex,
                         aniso_method method, int rounds, int pinned) {
  const scene *sc[2];
  aniso_sampler sampler;
  aniso_cache cache[2];
  config cf[2];
  FILE *out = bench_open(dir, "scenes.csv", "w");
  int f, k;
  aniso_sampler_default(&sampler);
  sampler.max_anisotropy = MAX_ANISO;
  sc[0] = level;
  sc[1] = rolled;
  for (k = 0; k < 2; k++) {
    bench_check(aniso_cache_init(&cache[k], method, ANISO_FLOAT, &sc[k]->map, sc[k]->w, sc[k]->h), "aniso_cache_init");
    cf[k].cache = &cache[k];
    cf[k].threads = 1;
  }
  fprintf(out, "width,height,filter,scene,roll,pinned,frames,median_ms,p25_ms,p75_ms,cpu_ms,drawn_pixels,"
               "texels_per_pixel_est,ns_per_pixel,ns_per_texel\n");
  printf("\n==== the rolled scene (camera rolled %.1f rad: rows not at one depth) against the bench scene ====\n",
         sc[1]->roll);
  printf("%dx%d, cache %s float, one thread%s, %d rounds, the scenes in alternate frames. ms: median (p25-p75).\n"
         "Drawn: pixels in front of the horizon, bench %lu, rolled %lu. ns/px: per pixel drawn. texels: read per\n"
         "pixel drawn, ESTIMATED from each pixel's ellipse by the filter's rules (bench.h). ns/tx: per texel.\n",
         sc[0]->w, sc[0]->h, bench_method_names[method], pinned ? " pinned to core 1" : " (not pinned)", rounds,
         (unsigned long)sc[0]->shaded, (unsigned long)sc[1]->shaded);
  printf("%-12s %21s %21s %7s %7s %7s %7s %7s %7s %s\n", "", "bench scene", "rolled scene", "ns/px", "", "texels",
         "", "ns/tx", "", "rolled / bench");
  printf("%-12s %21s %21s %7s %7s %7s %7s %7s %7s %7s %9s\n", "filter", "ms", "ms", "bench", "rolled", "bench",
         "rolled", "bench", "rolled", "per px", "per texel");
  for (f = 0; f < BENCH_FILTERS; f++) {
    frame_stats t[2];
    double ns_px[2], ns_tx[2];
    sampler.filter = filters[f];
    time_frames(cf, 2, tex, &sampler, sc[0]->frame, sc[0]->w, sc[0]->h, rounds, 1e30, t);
    for (k = 0; k < 2; k++) {
      ns_px[k] = t[k].t.median * 1e6 / (double)sc[k]->shaded;
      ns_tx[k] = ns_px[k] / sc[k]->texels[f];
      fprintf(out, "%d,%d,%s,%s,%.2f,%d,%d,%.3f,%.3f,%.3f,%.3f,%lu,%.2f,%.2f,%.4f\n", sc[k]->w, sc[k]->h,
              bench_filter_names[f], k ? "rolled" : "bench", sc[k]->roll, pinned, t[k].t.runs, t[k].t.median,
              t[k].t.p25, t[k].t.p75, t[k].cpu.median, (unsigned long)sc[k]->shaded, sc[k]->texels[f], ns_px[k], ns_tx[k]);
    }
    printf("%-12s %7.2f (%5.1f-%5.1f) %7.2f (%5.1f-%5.1f) %7.1f %7.1f %7.1f %7.1f %7.2f %7.2f %6.2fx %8.2fx\n",
           bench_filter_names[f], t[0].t.median, t[0].t.p25, t[0].t.p75, t[1].t.median, t[1].t.p25, t[1].t.p75,
           ns_px[0], ns_px[1], sc[0]->texels[f], sc[1]->texels[f], ns_tx[0], ns_tx[1], ns_px[1] / ns_px[0],
           ns_tx[1] / ns_tx[0]);
    if (filters[f] == ANISO_FILTER_EWA) { /* what the rolled scene looks like */
      render(cf[1].cache, tex, &sampler, sc[1]->frame, sc[1]->w, sc[1]->h, 1);
      write_ppm(dir, "pipeline_ewa_rolled_1280x720.ppm", sc[1]->frame, sc[1]->w, sc[1]->h);
    }
  }
  for (k = 0; k < 2; k++) aniso_cache_free(&cache[k]);
  fclose(out);
}

int main(int argc, char **argv) {
  const char *dir = argc > 1 ? argv[1] : ".";
  int frames = argc > 2 ? atoi(argv[2]) : 5;
  double ms_budget = argc > 3 ? atof(argv[3]) : 600.0;
  const aniso_method method = ANISO_CACHE_SEPARABLE; /* for the filters table */
  aniso_texture tex;
  scene sc[3]; /* 1280x720, 1920x1080, 1280x720 rolled */
  double t0 = bench_now_ms();
  int k;
  make_texture(&tex);
  scene_init(&sc[0], 1280, 720, 0.0, MAX_ANISO);
  scene_init(&sc[1], 1920, 1080, 0.0, MAX_ANISO);
  scene_init(&sc[2], 1280, 720, BENCH_ROLL, MAX_ANISO);
  csv = bench_open(dir, "pipeline.csv", "w");
  fprintf(csv, "width,height,filter,threads,method,precision,frames,median_ms,p25_ms,p75_ms,cpu_ms,ns_per_pixel,"
               "texels_per_pixel_est,cores_used,coeff_ms,coeff_share\n");
  printf("\n==== the whole pipeline: ground plane, horizon at 30%% of the height, %dx%d RGBA8 sRGB texture, "
         "max anisotropy %d ====\n", BENCH_TEX, BENCH_TEX, MAX_ANISO);
  printf("cache: %s, float. ms: wall time, median of up to %d frames after a warm-up one (at least 2, about\n"
         "%.0f ms a config; one and two threads in alternate frames). cpu ms: processor time of the one-thread\n"
         "frame (what it takes on a core nobody else uses). cores: processor over wall time (1 or 2 on an idle\n"
         "machine, less when others use it). ns/px: per pixel below the horizon. texels: per pixel, ESTIMATED\n"
         "from the ellipses by the filters' stated rules (no counter exposed). coeffs: share of the one-thread\n"
         "frame the coefficients alone take.\n",
         bench_method_names[method], frames, ms_budget);
  printf("%-10s %-12s %9s %9s %5s %7s %9s %5s %7s %7s %7s %7s\n", "screen", "filter", "1 thr ms", "cpu ms", "cores",
         "ns/px", "2 thr ms", "cores", "ns/px", "speedup", "texels", "coeffs");
  filters_table(dir, &sc[0], &tex, method, frames, ms_budget);
  filters_table(dir, &sc[1], &tex, method, frames, ms_budget);
  methods_table(&sc[0], &tex, frames, ms_budget);
  fclose(csv);
  /* last: pinning holds for every thread started after it */
  scenes_table(dir, &sc[0], &sc[2], &tex, method, SCENE_ROUNDS, pin_to_core_1());
  for (k = 0; k < 3; k++) free(sc[k].frame);
  aniso_texture_free(&tex);
  printf("(pipeline took %.1f s)\n", (bench_now_ms() - t0) / 1e3);
  return 0;
}

/* The whole filtering pipeline: frames of a receding textured ground plane (1024x1024
   RGBA texture, horizon in frame) shaded span by span with every filter, on one and
   two threads (blocks of 8 rows in turn), at 1280x720 and 1920x1080; and, per coefficient
   method, how much of a frame the ellipse coefficients take.

   usage: bench_pipeline OUT_DIR [FRAMES]
   prints the tables, writes OUT_DIR/pipeline.csv and OUT_DIR/pipeline_ewa_1280x720.ppm */
#include "bench.h"
#include "bench_units.h"
#include <pthread.h>

#define MAX_THREADS 2
#define MAX_ANISO 8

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

/* Frame times: the median of up to `frames` frames after a warm-up one, stopping
   after ms_budget once 2 are timed; the processor time per frame (for one thread,
   about what the frame takes on a core nobody else uses); and how many cores the
   process got (processor time over wall time: fewer when others use the machine). */
typedef struct frame_stats { bench_stats t, cpu; double cores; } frame_stats;

static frame_stats time_frames(const aniso_cache *c, const aniso_texture *t, const aniso_sampler *s, float *frame,
                               int w, int h, int threads, int frames, double ms_budget) {
  double ms[64], cpu[64], wall = 0, cpu_sum = 0;
  frame_stats r;
  int k = 0;
  if (frames > 64) frames = 64;
  render(c, t, s, frame, w, h, threads);
  while (k < frames && (k < 2 || wall < ms_budget)) {
    double c0 = bench_cpu_ms();
    ms[k] = render(c, t, s, frame, w, h, threads);
    cpu[k] = bench_cpu_ms() - c0;
    wall += ms[k];
    cpu_sum += cpu[k++];
  }
  r.cores = cpu_sum / wall;
  r.t = bench_summarize(ms, k);
  r.cpu = bench_summarize(cpu, k);
  return r;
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

/* The scene of one screen size: its map, a frame buffer, how many pixels see ground,
   and the estimated texels per such pixel for each filter. */
typedef struct scene {
  int w, h;
  aniso_map map;
  float *frame;
  size_t shaded;
  double texels[BENCH_FILTERS];
} scene;

static void scene_init(scene *sc, int w, int h, double max_aniso) {
  sc->w = w;
  sc->h = h;
  sc->frame = (float *)calloc((size_t)w * (size_t)h * 4, sizeof(float));
  if (!sc->frame) exit(1);
  bench_ground_map(&sc->map, w, h, 0.3 * h, 2.0, 0.5);
  sc->shaded = bench_texels_per_pixel(&sc->map, w, h, max_aniso, sc->texels);
}

static FILE *csv;

static void csv_row(const scene *sc, int filter, int threads, aniso_method m, frame_stats t, double coeff_ms) {
  fprintf(csv, "%d,%d,%s,%d,%d,float,%d,%.3f,%.3f,%.3f,%.3f,%.2f,%.1f,%.2f,%.3f,%.4f\n", sc->w, sc->h,
          bench_filter_names[filter], threads, (int)m, t.t.runs, t.t.median, t.t.p25, t.t.p75, t.cpu.median,
          t.t.median * 1e6 / (double)sc->shaded, sc->texels[filter], t.cores, coeff_ms, coeff_ms / t.t.median);
}

/* Every filter on one and two threads, with one cache method. */
static void filters_table(const char *dir, scene *sc, const aniso_texture *tex, aniso_method method, int frames,
                          double ms_budget) {
  aniso_sampler sampler;
  aniso_cache cache;
  double coeff;
  int f;
  aniso_sampler_default(&sampler);
  sampler.max_anisotropy = MAX_ANISO;
  bench_check(aniso_cache_init(&cache, method, ANISO_FLOAT, &sc->map, sc->w, sc->h), "aniso_cache_init");
  coefficients_only(&cache, sc->w, sc->h);
  coeff = coefficients_only(&cache, sc->w, sc->h);
  for (f = 0; f < BENCH_FILTERS; f++) {
    frame_stats t1, t2;
    sampler.filter = filters[f];
    t1 = time_frames(&cache, tex, &sampler, sc->frame, sc->w, sc->h, 1, frames, ms_budget);
    if (filters[f] == ANISO_FILTER_EWA && sc->w == 1280) write_ppm(dir, "pipeline_ewa_1280x720.ppm", sc->frame, sc->w, sc->h);
    t2 = time_frames(&cache, tex, &sampler, sc->frame, sc->w, sc->h, 2, frames, ms_budget);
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
    for (k = 0; k < 2; k++) {
      sampler.filter = filters[which[k]];
      t[k] = time_frames(&cache, tex, &sampler, sc->frame, sc->w, sc->h, 1, frames, ms_budget);
      csv_row(sc, which[k], 1, (aniso_method)m, t[k], coeff);
    }
    printf("%-13s %10.3f %13.2f %6.1f%% %13.2f %6.1f%%\n", bench_method_names[m], coeff, t[0].t.median,
           100.0 * coeff / t[0].t.median, t[1].t.median, 100.0 * coeff / t[1].t.median);
    aniso_cache_free(&cache);
  }
}

int main(int argc, char **argv) {
  const char *dir = argc > 1 ? argv[1] : ".";
  int frames = argc > 2 ? atoi(argv[2]) : 5;
  double ms_budget = argc > 3 ? atof(argv[3]) : 600.0;
  const aniso_method method = ANISO_CACHE_SEPARABLE; /* for the filters table */
  aniso_texture tex;
  scene sc[2];
  double t0 = bench_now_ms();
  make_texture(&tex);
  scene_init(&sc[0], 1280, 720, MAX_ANISO);
  scene_init(&sc[1], 1920, 1080, MAX_ANISO);
  csv = bench_open(dir, "pipeline.csv", "w");
  fprintf(csv, "width,height,filter,threads,method,precision,frames,median_ms,p25_ms,p75_ms,cpu_ms,ns_per_pixel,"
               "texels_per_pixel_est,cores_used,coeff_ms,coeff_share\n");
  printf("\n==== the whole pipeline: ground plane, horizon at 30%% of the height, %dx%d RGBA8 sRGB texture, "
         "max anisotropy %d ====\n", BENCH_TEX, BENCH_TEX, MAX_ANISO);
  printf("cache: %s, float. ms: wall time, median of up to %d frames after a warm-up one (at least 2, about\n"
         "%.0f ms a config). cpu ms: processor time of the one-thread frame (what it takes on a core nobody else\n"
         "uses). cores: processor over wall time (1 or 2 on an idle machine, less when others use it). ns/px: per\n"
         "pixel below the horizon. texels: per pixel, ESTIMATED from the ellipses by the filters' stated rules (no\n"
         "counter exposed). coeffs: share of the one-thread frame the coefficients alone take.\n",
         bench_method_names[method], frames, ms_budget);
  printf("%-10s %-12s %9s %9s %5s %7s %9s %5s %7s %7s %7s %7s\n", "screen", "filter", "1 thr ms", "cpu ms", "cores",
         "ns/px", "2 thr ms", "cores", "ns/px", "speedup", "texels", "coeffs");
  filters_table(dir, &sc[0], &tex, method, frames, ms_budget);
  filters_table(dir, &sc[1], &tex, method, frames, ms_budget);
  methods_table(&sc[0], &tex, frames, ms_budget);
  fclose(csv);
  free(sc[0].frame);
  free(sc[1].frame);
  aniso_texture_free(&tex);
  printf("(pipeline took %.1f s)\n", (bench_now_ms() - t0) / 1e3);
  return 0;
}

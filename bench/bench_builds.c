/* The filtering pipeline built four ways, side by side in one process: scalar
   (-O2 -DANISO_NO_SIMD), portable (-O2 -DANISO_NO_DISPATCH: SSE2 on x86-64), AVX2 (-O2 -mavx2 -mfma) and
   native (-O3 -march=native), each unit a private copy of the library (bench_units.h).
   The bench scene (ground plane, horizon at 30 % of the height, the 1024 x 1024 RGBA8
   texture stored at 16 bits a channel, max anisotropy 8, float separable cache) at
   1280x720 and 1920x1080, every filter into floats and two (nearest, trilinear) into sRGB
   bytes as a display takes them, on one and two threads (blocks of 8 rows in turn). Each
   round times one frame of every build in turn, so that the machine's changes of speed
   fall on all of them alike; the medians are compared as ratios to the scalar build.

   usage: bench_builds OUT_DIR [ROUNDS (5)]
   prints the table; writes OUT_DIR/builds.csv and OUT_DIR/builds.md (the README's table) */
#include "bench.h"
#include "bench_units.h"
#include <pthread.h>

#define MAX_ANISO 8.0f
#define BUILDS 4
#define MAX_ROUNDS 32

static const bench_unit *const units[BUILDS] = {&bench_unit_scalar, &bench_unit_portable, &bench_unit_avx2,
                                                &bench_unit_native};

/* The fast-path issue's targets at 1280x720, one thread, ms (0: none): by build (as
   units), filter (nearest, bilinear, trilinear, anisotropic, ewa, ewa-fast: its target
   is 1.3x anisotropic's time, judged below). The scalar build's target (no slower
   than 0.1.0) needs 0.1.0 beside it: not judged here. */
static const double target_ms[BUILDS][BENCH_FILTERS] = {
    {0, 0, 0, 0, 0, 0}, {0, 0, 15, 50, 150, 0}, {10, 0, 12, 40, 130, 0}, {6, 0, 7, 30, 90, 0}};
#define TARGET_TEXTURE_BYTES 11.6e6 /* 1024 x 1024 RGBA8 with its pyramid */

/* The rows of the tables: every filter into floats, then nearest and trilinear into
   sRGB bytes (aniso_shade_span_rgba8). */
#define CASES (BENCH_FILTERS + 2)
static const int case_filter[CASES] = {0, 1, 2, 3, 4, 5, 0, 2};
static const char *const case_names[CASES] = {"nearest", "bilinear", "trilinear", "anisotropic", "ewa", "ewa-fast",
                                              "nearest-srgb8", "trilinear-srgb8"};

/* Whether this processor runs the unit (avx2 needs AVX2 and FMA). */
static int runs_here(const bench_unit *u) {
#if defined(__GNUC__) && (defined(__x86_64__) || defined(__i386__))
  if (strcmp(u->name, "avx2") == 0) return __builtin_cpu_supports("avx2") && __builtin_cpu_supports("fma");
#endif
  (void)u;
  return 1;
}

typedef struct job { const bench_unit *u; int c, first, step; } job;

static void *run_rows(void *arg) {
  const job *j = (const job *)arg;
  int output = j->c >= BENCH_FILTERS ? BENCH_OUT_SRGB8 : BENCH_OUT_FLOAT;
  j->u->rows(case_filter[j->c], MAX_ANISO, j->first, j->step, output);
  return NULL;
}

/* One frame of case c by the unit on `threads` threads (1 or 2): wall ms. */
static double frame_ms(const bench_unit *u, int c, int threads) {
  job mine = {u, c, 0, 1}, other = {u, c, 1, 2};
  pthread_t tid;
  double t0 = bench_now_ms();
  mine.step = threads;
  if (threads == 2 && pthread_create(&tid, NULL, run_rows, &other) != 0) exit(1);
  run_rows(&mine);
  if (threads == 2) pthread_join(tid, NULL);
  return bench_now_ms() - t0;
}

/* The largest difference of a build's frame of case c from the scalar build's. */
static double max_difference(const bench_unit *u, const bench_unit *scalar, int c, int w, int h) {
  double worst = 0;
  size_t k;
  for (k = 0; k < (size_t)w * (size_t)h * 4; k++) {
    double d = c >= BENCH_FILTERS ? fabs((double)u->frame_rgba8()[k] - (double)scalar->frame_rgba8()[k])
                                  : fabs((double)u->frame()[k] - (double)scalar->frame()[k]);
    if (d > worst) worst = d;
  }
  return worst;
}

/* The output kinds (bench_units.h): every filter into each, at 1280x720 on one thread,
   the frames of every build and output timed in turn each round; each build's time
   against its own float frame, and the target judged: sRGB bytes at most 1.15x
   the float output of the same filter (SSE2, AVX2 and native builds). Writes
   OUT_DIR/outputs.csv and OUT_DIR/outputs.md; adds to *met and *missed. */
#define OUTPUT_TARGET 1.15
static void outputs_table(const char *dir, int rounds, int *met, int *missed) {
  FILE *csv = bench_open(dir, "outputs.csv", "w"), *md = bench_open(dir, "outputs.md", "w");
  int f, o, b, r;
  fprintf(csv, "filter,output,build,simd,rounds,median_ms,p25_ms,p75_ms,ratio_to_float\n");
  fprintf(md, "| filter | output | scalar ms | portable (SSE2) ms | AVX2 ms | native ms | native vs its float |\n"
              "|---|---|---|---|---|---|---|\n");
  printf("\n1280x720, one thread, each output kind: ms median (p25-p75), x: over the same build's float frame\n");
  printf("%-12s %-12s", "filter", "output");
  for (b = 0; b < BUILDS; b++) printf(" %22s", units[b]->name);
  printf("\n");
  for (f = 0; f < BENCH_FILTERS; f++) {
    double ms[BENCH_OUTPUTS][BUILDS][MAX_ROUNDS], float_ms[BUILDS] = {0, 0, 0, 0};
    for (b = 0; b < BUILDS; b++) /* a warm-up frame of each */
      for (o = 0; o < BENCH_OUTPUTS; o++)
        if (runs_here(units[b])) units[b]->rows(f, MAX_ANISO, 0, 1, o);
    for (r = 0; r < rounds; r++)
      for (o = 0; o < BENCH_OUTPUTS; o++)
        for (b = 0; b < BUILDS; b++) {
          double t0 = bench_now_ms();
          if (!runs_here(units[b])) continue;
          units[b]->rows(f, MAX_ANISO, 0, 1, o);
          ms[o][b][r] = bench_now_ms() - t0;
        }
    for (o = 0; o < BENCH_OUTPUTS; o++) {
      double median[BUILDS] = {0, 0, 0, 0};
      printf("%-12s %-12s", bench_filter_names[f], bench_output_names[o]);
      for (b = 0; b < BUILDS; b++) {
        bench_stats st;
        if (!runs_here(units[b])) {
          printf(" %22s", "(not on this CPU)");
          continue;
        }
        st = bench_summarize(ms[o][b], rounds);
        median[b] = st.median;
        if (o == BENCH_OUT_FLOAT) float_ms[b] = st.median;
        printf(" %6.2f (%5.2f-%5.2f) %4.2fx", st.median, st.p25, st.p75, st.median / float_ms[b]);
        fprintf(csv, "%s,%s,%s,%s,%d,%.3f,%.3f,%.3f,%.3f\n", bench_filter_names[f], bench_output_names[o],
                units[b]->name, units[b]->simd(), rounds, st.median, st.p25, st.p75, st.median / float_ms[b]);
      }
      printf("\n");
      fprintf(md, "| %s | %s | %.2f | %.2f | %.2f | %.2f | %.2fx |\n", bench_filter_names[f], bench_output_names[o],
              median[0], median[1], median[2], median[3], median[3] / float_ms[3]);
    }
    for (b = 1; b < BUILDS; b++) { /* the target: the last table's sRGB bytes against its float */
      double ratio = 0;
      int ok;
      if (!runs_here(units[b])) continue;
      ratio = bench_summarize(ms[BENCH_OUT_SRGB8][b], rounds).median / float_ms[b];
      ok = ratio <= OUTPUT_TARGET;
      ok ? (*met)++ : (*missed)++;
      printf("  %-6s  %-8s %-12s sRGB bytes <= %.2fx float: %.2fx\n", ok ? "MET" : "MISSED", units[b]->name,
             bench_filter_names[f], OUTPUT_TARGET, ratio);
    }
  }
  fclose(csv);
  fclose(md);
}

int main(int argc, char **argv) {
  static const int sizes[2][2] = {{1280, 720}, {1920, 1080}};
  const char *dir = argc > 1 ? argv[1] : ".";
  int rounds = argc > 2 ? atoi(argv[2]) : 5, s, c, f, th, r, b, met = 0, missed = 0;
  double one_thread[BUILDS][BENCH_FILTERS], speedup[BENCH_FILTERS];
  size_t texture_bytes = 0;
  unsigned char *px = (unsigned char *)malloc((size_t)BENCH_TEX * BENCH_TEX * 4);
  FILE *csv = bench_open(dir, "builds.csv", "w"), *md = bench_open(dir, "builds.md", "w");
  double t0 = bench_now_ms();
  if (!px) return 1;
  if (rounds < 1) rounds = 1;
  if (rounds > MAX_ROUNDS) rounds = MAX_ROUNDS;
  bench_texture_pixels(px);
  fprintf(csv, "width,height,filter,threads,build,simd,rounds,median_ms,p25_ms,p75_ms,ratio_to_scalar,"
               "texels_per_pixel_est,texture_bytes_per_texel,max_diff_from_scalar\n");
  printf("\n==== the pipeline in four builds (gcc), one process, %d interleaved rounds ====\n", rounds);
  printf("ms: median frame (p25-p75); x: the scalar build's median over this build's (same round set).\n");
  fprintf(md, "| screen | filter | texels/px | threads | scalar ms | portable (SSE2) ms | AVX2 ms | native ms | "
              "native vs scalar | 2 threads vs 1 (native) |\n|---|---|---|---|---|---|---|---|---|---|\n");
  for (s = 0; s < 2; s++) {
    int w = sizes[s][0], h = sizes[s][1];
    double texels[BENCH_FILTERS], bytes_per_texel;
    aniso_map map;
    size_t pyramid = 0, shaded;
    int lw = BENCH_TEX, lh = BENCH_TEX;
    bench_scene_map(&map, w, h, 0.0);
    shaded = bench_texels_per_pixel(&map, w, h, (double)MAX_ANISO, texels);
    for (;;) {
      pyramid += (size_t)lw * (size_t)lh;
      if (lw == 1 && lh == 1) break;
      lw = lw > 1 ? lw / 2 : 1;
      lh = lh > 1 ? lh / 2 : 1;
    }
    for (b = 0; b < BUILDS; b++)
      if (runs_here(units[b])) units[b]->setup(px, BENCH_TEX, &map, w, h);
    bytes_per_texel = (double)units[0]->texture_bytes() / (double)pyramid;
    printf("\n%dx%d: %lu pixels see the ground; texture %lu bytes, %.2f bytes per texel over the pyramid\n", w, h,
           (unsigned long)shaded, (unsigned long)units[0]->texture_bytes(), bytes_per_texel);
    printf("%-15s %6s %3s", "filter", "tex/px", "thr");
    for (b = 0; b < BUILDS; b++) printf(" %22s", units[b]->name);
    printf("\n");
    for (c = 0; c < CASES; c++) {
      double one_native = 0;
      f = case_filter[c];
      for (th = 1; th <= 2; th++) {
        double ms[BUILDS][MAX_ROUNDS];
        bench_stats st[BUILDS];
        for (b = 0; b < BUILDS; b++) /* a warm-up frame each */
          if (runs_here(units[b])) frame_ms(units[b], c, th);
        for (r = 0; r < rounds; r++)
          for (b = 0; b < BUILDS; b++) ms[b][r] = runs_here(units[b]) ? frame_ms(units[b], c, th) : 0.0;
        printf("%-15s %6.1f %3d", case_names[c], texels[f], th);
        for (b = 0; b < BUILDS; b++) {
          double diff = b && runs_here(units[b]) ? max_difference(units[b], units[0], c, w, h) : 0.0;
          st[b] = bench_summarize(ms[b], rounds);
          if (!runs_here(units[b])) {
            printf(" %22s", "(not on this CPU)");
            continue;
          }
          printf(" %6.2f (%5.2f-%5.2f) %4.1fx", st[b].median, st[b].p25, st[b].p75, st[0].median / st[b].median);
          fprintf(csv, "%d,%d,%s,%d,%s,%s,%d,%.3f,%.3f,%.3f,%.3f,%.1f,%.2f,%.3g\n", w, h, case_names[c], th,
                  units[b]->name, units[b]->simd(), rounds, st[b].median, st[b].p25, st[b].p75,
                  st[0].median / st[b].median, texels[f], bytes_per_texel, diff);
        }
        printf("\n");
        if (th == 1) one_native = st[BUILDS - 1].median;
        if (s == 0 && th == 1 && c < BENCH_FILTERS)
          for (b = 0; b < BUILDS; b++) one_thread[b][f] = runs_here(units[b]) ? st[b].median : 0.0;
        if (s == 0 && th == 2 && c < BENCH_FILTERS) speedup[f] = one_native / st[BUILDS - 1].median;
        fprintf(md, "| %dx%d | %s | %.1f | %d | %.1f | %.1f | %.1f | %.1f | %.1fx | ", w, h, case_names[c],
                texels[f], th, st[0].median, st[1].median, st[2].median, st[3].median, st[0].median / st[3].median);
        if (th == 2) {
          fprintf(md, "%.2fx |\n", one_native / st[BUILDS - 1].median);
          printf("%-26s 2 threads over 1 (native): %.2fx\n", "", one_native / st[BUILDS - 1].median);
        } else {
          fprintf(md, "- |\n");
        }
      }
    }
    texture_bytes = units[0]->texture_bytes();
    if (s == 0) outputs_table(dir, rounds, &met, &missed);
    for (b = 0; b < BUILDS; b++)
      if (runs_here(units[b])) units[b]->release();
  }
  printf("\nTargets (1280x720, one thread, this run's medians):\n");
  for (b = 0; b < BUILDS; b++)
    for (f = 0; f < BENCH_FILTERS; f++) {
      int ok;
      if (target_ms[b][f] <= 0 || !runs_here(units[b])) continue;
      ok = one_thread[b][f] <= target_ms[b][f];
      ok ? met++ : missed++;
      printf("  %-6s  %-8s %-12s <= %5.1f ms: %6.1f ms (%.1fx over)\n", ok ? "MET" : "MISSED", units[b]->name,
             bench_filter_names[f], target_ms[b][f], one_thread[b][f], one_thread[b][f] / target_ms[b][f]);
    }
  for (f = 0; f < BENCH_FILTERS; f++) {
    int ok = speedup[f] >= 1.8;
    ok ? met++ : missed++;
    printf("  %-6s  native   %-12s two threads >= 1.8x one: %.2fx\n", ok ? "MET" : "MISSED", bench_filter_names[f],
           speedup[f]);
  }
  { /* EWA_FAST's time against ANISOTROPIC's, native build (units[BUILDS - 1]) */
    double ratio = one_thread[BUILDS - 1][5] / one_thread[BUILDS - 1][3];
    ratio <= 1.3 ? met++ : missed++;
    printf("  %-6s  native   ewa-fast     <= 1.3x anisotropic: %.2fx\n", ratio <= 1.3 ? "MET" : "MISSED", ratio);
  }
  printf("  %-6s  texture 1024x1024 RGBA8 <= 11.6 MB: %lu bytes\n", (double)texture_bytes <= TARGET_TEXTURE_BYTES ? "MET" : "MISSED",
         (unsigned long)texture_bytes);
  (double)texture_bytes <= TARGET_TEXTURE_BYTES ? met++ : missed++;
  printf("%d met, %d missed\n", met, missed);
  fclose(csv);
  fclose(md);
  free(px);
  printf("(builds bench took %.1f s)\n", (bench_now_ms() - t0) / 1e3);
  return 0;
}

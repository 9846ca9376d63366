/* The filtering pipeline in each build of the Makefile's table (BENCH_BUILDS: scalar, portable = SSE2 alone,
   AVX2, the default build that dispatches at run time, native), side by side in one process, each unit a
   private copy of the library (bench_units.h); the dispatched build once more at each path it can be capped
   to (aniso_simd_cap: "dispatched-avx2" and "dispatched-sse2" on an AVX-512 machine). The bench scene (ground
   plane, horizon at 30 % of the height, the 1024 x 1024 RGBA8 texture stored at 16 bits a channel, max
   anisotropy 8, float separable cache) at 1280x720 and 1920x1080, every filter into floats and two (nearest,
   trilinear) into sRGB bytes as a display takes them, on one and two threads (blocks of 8 rows in turn); then
   every filter into each output kind. Each round times one frame of every column in turn, so that the
   machine's changes of speed fall on all of them alike; the medians are compared as ratios to the native
   build's.

   usage: bench_builds OUT_DIR [ROUNDS (5)]
   prints the tables; writes OUT_DIR/builds.csv, builds.md, outputs.csv, outputs.md and builds_targets.txt */
#include "bench.h"
#include "bench_units.h"
#include <pthread.h>

#define MAX_ANISO 8.0f
#define MAX_ROUNDS 32

static bench_column columns[BENCH_MAX_COLUMNS];
static int ncolumns;
static const bench_column *native, *scalar; /* the reference of the times, and of the images */

/* The fast-path issue's targets at 1280x720, one thread, ms (0: none), by filter (nearest, bilinear,
   trilinear, anisotropic, ewa, ewa-fast: its target is 1.3x anisotropic's time, judged below). The scalar
   build's target (no slower than 0.1.0) needs 0.1.0 beside it: not judged here. */
typedef struct ms_target { const char *column; double ms[BENCH_FILTERS]; } ms_target;
static const ms_target ms_targets[] = {
    {"portable", {0, 0, 15, 50, 150, 0}}, {"avx2", {10, 0, 12, 40, 130, 0}}, {"native", {6, 0, 7, 30, 90, 0}}};
/* Issue 26's: the column's time over the native build's, at most, every filter (EWA's own bound); native_o2 is
   the native build at -O2, which should lose nothing to -O3. */
typedef struct ratio_target { const char *column; double bound, ewa_bound; } ratio_target;
static const ratio_target ratio_targets[] = {
    {"dispatched", 1.10, 1.10}, {"dispatched-avx2", 1.30, 1.35}, {"dispatched-sse2", 2.0, 2.0}, {"native_o2", 1.05, 1.05}};
#define TARGET_TEXTURE_BYTES 11.6e6 /* 1024 x 1024 RGBA8 with its pyramid */
/* Issue 25's: sRGB bytes out at most this over the float output of the same filter, in these columns. */
#define OUTPUT_TARGET 1.15
static const char *const output_judged[] = {"native", "dispatched", "dispatched-avx2", "dispatched-sse2"};

/* The rows of the tables: every filter into floats, then nearest and trilinear into
   sRGB bytes (aniso_shade_span_rgba8). */
#define CASES (BENCH_FILTERS + 2)
static const int case_filter[CASES] = {0, 1, 2, 3, 4, 5, 0, 2};
static const char *const case_names[CASES] = {"nearest", "bilinear", "trilinear", "anisotropic", "ewa", "ewa-fast",
                                              "nearest-srgb8", "trilinear-srgb8"};

static bench_targets targets; /* builds_targets.txt */

/* The columns (bench_units.h), native and scalar found (the last and first where not named so). */
static void find_columns(void) {
  ncolumns = bench_columns(columns);
  if (ncolumns == 0) exit(1);
  native = bench_column_named(columns, ncolumns, "native");
  scalar = bench_column_named(columns, ncolumns, "scalar");
  if (!native) native = &columns[ncolumns - 1];
  if (!scalar) scalar = &columns[0];
}

typedef struct job { const bench_column *col; int c, first, step; } job;

static void *run_rows(void *arg) {
  const job *j = (const job *)arg;
  int output = j->c >= BENCH_FILTERS ? BENCH_OUT_SRGB8 : BENCH_OUT_FLOAT;
  j->col->unit->rows(case_filter[j->c], MAX_ANISO, j->first, j->step, output);
  return NULL;
}

/* One frame of case c by the column on `threads` threads (1 or 2): wall ms. */
static double frame_ms(const bench_column *col, int c, int threads) {
  job mine = {col, c, 0, 1}, other = {col, c, 1, 2};
  pthread_t tid;
  double t0;
  bench_column_select(col);
  t0 = bench_now_ms();
  mine.step = threads;
  if (threads == 2 && pthread_create(&tid, NULL, run_rows, &other) != 0) exit(1);
  run_rows(&mine);
  if (threads == 2) pthread_join(tid, NULL);
  return bench_now_ms() - t0;
}

/* The largest difference of a unit's frame of case c from the scalar build's (which holds case c's frame:
   every column draws it once before the timed rounds). */
static double max_difference(const bench_unit *u, int c, int w, int h) {
  const bench_unit *s = scalar->unit;
  double worst = 0;
  size_t k;
  for (k = 0; k < (size_t)w * (size_t)h * 4; k++) {
    double d = c >= BENCH_FILTERS ? fabs((double)u->frame_rgba8()[k] - (double)s->frame_rgba8()[k])
                                  : fabs((double)u->frame()[k] - (double)s->frame()[k]);
    if (d > worst) worst = d;
  }
  return worst;
}

/* The output kinds (bench_units.h): every filter into each, at 1280x720 on one thread, the frames of every
   column and output timed in turn each round; each column's time against its own float frame, and issue
   25's target judged. Writes OUT_DIR/outputs.csv and OUT_DIR/outputs.md. */
static void outputs_table(const char *dir, int rounds) {
  FILE *csv = bench_open(dir, "outputs.csv", "w"), *md = bench_open(dir, "outputs.md", "w");
  int f, o, b, r, j;
  fprintf(csv, "filter,output,build,simd,rounds,median_ms,p25_ms,p75_ms,ratio_to_float\n");
  fprintf(md, "| filter | output |");
  for (b = 0; b < ncolumns; b++) fprintf(md, " %s ms |", columns[b].name);
  fprintf(md, "\n|---|---|");
  for (b = 0; b < ncolumns; b++) fprintf(md, "---|");
  fprintf(md, "\n");
  printf("\n1280x720, one thread, each output kind: ms median (p25-p75), x: over the same column's float frame\n");
  printf("%-12s %-12s", "filter", "output");
  for (b = 0; b < ncolumns; b++) printf(" %22s", columns[b].name);
  printf("\n");
  for (f = 0; f < BENCH_FILTERS; f++) {
    double ms[BENCH_OUTPUTS][BENCH_MAX_COLUMNS][MAX_ROUNDS], median[BENCH_OUTPUTS][BENCH_MAX_COLUMNS];
    for (b = 0; b < ncolumns; b++) { /* a warm-up frame of each */
      bench_column_select(&columns[b]);
      for (o = 0; o < BENCH_OUTPUTS; o++) columns[b].unit->rows(f, MAX_ANISO, 0, 1, o);
    }
    for (r = 0; r < rounds; r++)
      for (o = 0; o < BENCH_OUTPUTS; o++)
        for (b = 0; b < ncolumns; b++) {
          double t0;
          bench_column_select(&columns[b]);
          t0 = bench_now_ms();
          columns[b].unit->rows(f, MAX_ANISO, 0, 1, o);
          ms[o][b][r] = bench_now_ms() - t0;
        }
    for (o = 0; o < BENCH_OUTPUTS; o++) {
      printf("%-12s %-12s", bench_filter_names[f], bench_output_names[o]);
      fprintf(md, "| %s | %s |", bench_filter_names[f], bench_output_names[o]);
      for (b = 0; b < ncolumns; b++) {
        bench_stats st = bench_summarize(ms[o][b], rounds);
        double ratio;
        median[o][b] = st.median;
        ratio = st.median / median[BENCH_OUT_FLOAT][b]; /* the float row is the first */
        printf(" %6.2f (%5.2f-%5.2f) %4.2fx", st.median, st.p25, st.p75, ratio);
        fprintf(csv, "%s,%s,%s,%s,%d,%.3f,%.3f,%.3f,%.3f\n", bench_filter_names[f], bench_output_names[o],
                columns[b].unit->name, columns[b].simd, rounds, st.median, st.p25, st.p75, ratio);
        if (o == BENCH_OUT_FLOAT) fprintf(md, " %.2f |", st.median);
        else fprintf(md, " %.2f (%.2fx) |", st.median, ratio);
      }
      printf("\n");
      fprintf(md, "\n");
    }
    for (j = 0; j < (int)(sizeof output_judged / sizeof *output_judged); j++) {
      const bench_column *col = bench_column_named(columns, ncolumns, output_judged[j]);
      double ratio;
      if (!col) continue;
      b = (int)(col - columns);
      ratio = median[BENCH_OUT_SRGB8][b] / median[BENCH_OUT_FLOAT][b];
      bench_target(&targets, ratio <= OUTPUT_TARGET, "%-16s %-12s sRGB bytes <= %.2fx float: %.2fx", col->name,
                   bench_filter_names[f], OUTPUT_TARGET, ratio);
    }
  }
  fclose(csv);
  fclose(md);
}

/* Issue 26's and the fast-path issue's targets, on the one-thread medians at 1280x720 (ms[column][filter])
   and the native build's two-thread speed-up. */
static void judge_targets(double one_thread[][BENCH_FILTERS], const double *speedup, size_t texture_bytes) {
  size_t k;
  int f, b, n = (int)(native - columns);
  for (k = 0; k < sizeof ms_targets / sizeof *ms_targets; k++) {
    const bench_column *col = bench_column_named(columns, ncolumns, ms_targets[k].column);
    if (!col) continue;
    b = (int)(col - columns);
    for (f = 0; f < BENCH_FILTERS; f++) {
      double ms = one_thread[b][f], bound = ms_targets[k].ms[f];
      if (bound > 0)
        bench_target(&targets, ms <= bound, "%-16s %-12s <= %5.1f ms: %6.1f ms (%.1fx over)", col->name,
                     bench_filter_names[f], bound, ms, ms / bound);
    }
  }
  for (k = 0; k < sizeof ratio_targets / sizeof *ratio_targets; k++) {
    const bench_column *col = bench_column_named(columns, ncolumns, ratio_targets[k].column);
    if (!col) continue;
    b = (int)(col - columns);
    for (f = 0; f < BENCH_FILTERS; f++) {
      double ratio = one_thread[b][f] / one_thread[n][f];
      double bound = f == 4 ? ratio_targets[k].ewa_bound : ratio_targets[k].bound;
      bench_target(&targets, ratio <= bound, "%-16s %-12s <= %.2fx native: %.2fx", col->name, bench_filter_names[f],
                   bound, ratio);
    }
  }
  for (f = 0; f < BENCH_FILTERS; f++)
    bench_target(&targets, speedup[f] >= 1.8, "%-16s %-12s two threads >= 1.8x one: %.2fx", native->name,
                 bench_filter_names[f], speedup[f]);
  bench_target(&targets, one_thread[n][5] <= 1.3 * one_thread[n][3], "%-16s ewa-fast     <= 1.3x anisotropic: %.2fx",
               native->name, one_thread[n][5] / one_thread[n][3]);
  bench_target(&targets, (double)texture_bytes <= TARGET_TEXTURE_BYTES, "texture 1024x1024 RGBA8 <= 11.6 MB: %lu bytes",
               (unsigned long)texture_bytes);
}

int main(int argc, char **argv) {
  static const int sizes[2][2] = {{1280, 720}, {1920, 1080}};
  const char *dir = argc > 1 ? argv[1] : ".";
  int rounds = argc > 2 ? atoi(argv[2]) : 5, s, c, f, th, r, b;
  double one_thread[BENCH_MAX_COLUMNS][BENCH_FILTERS], speedup[BENCH_FILTERS];
  size_t texture_bytes = 0;
  unsigned char *px = (unsigned char *)malloc((size_t)BENCH_TEX * BENCH_TEX * 4);
  FILE *csv = bench_open(dir, "builds.csv", "w"), *md = bench_open(dir, "builds.md", "w");
  double t0 = bench_now_ms();
  if (!px) return 1;
  if (rounds < 1) rounds = 1;
  if (rounds > MAX_ROUNDS) rounds = MAX_ROUNDS;
  targets.out = bench_open(dir, "builds_targets.txt", "w");
  find_columns();
  bench_texture_pixels(px);
  fprintf(csv, "width,height,filter,threads,build,simd,rounds,median_ms,p25_ms,p75_ms,ratio_to_native,"
               "texels_per_pixel_est,texture_bytes_per_texel,max_diff_from_scalar\n");
  printf("\n==== the pipeline in each build (gcc), one process, %d interleaved rounds ====\n", rounds);
  printf("ms: median frame (p25-p75); x: this column's median over the %s build's (same round set).\n", native->name);
  fprintf(md, "| screen | filter | texels/px | threads |");
  for (b = 0; b < ncolumns; b++) fprintf(md, " %s ms |", columns[b].name);
  for (b = 0; b < ncolumns; b++)
    if (&columns[b] != native) fprintf(md, " %s / %s |", columns[b].name, native->name);
  fprintf(md, " 2 threads vs 1 (%s) |\n|---|---|---|---|", native->name);
  for (b = 0; b < 2 * ncolumns; b++) fprintf(md, "---|");
  fprintf(md, "\n");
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
    for (b = 0; b < ncolumns; b++)
      if (b == 0 || columns[b].unit != columns[b - 1].unit) columns[b].unit->setup(px, BENCH_TEX, &map, w, h);
    texture_bytes = native->unit->texture_bytes();
    bytes_per_texel = (double)texture_bytes / (double)pyramid;
    printf("\n%dx%d: %lu pixels see the ground; texture %lu bytes, %.2f bytes per texel over the pyramid\n", w, h,
           (unsigned long)shaded, (unsigned long)texture_bytes, bytes_per_texel);
    printf("%-15s %6s %3s", "filter", "tex/px", "thr");
    for (b = 0; b < ncolumns; b++) printf(" %22s", columns[b].name);
    printf("\n");
    for (c = 0; c < CASES; c++) {
      double one_native = 0;
      f = case_filter[c];
      for (th = 1; th <= 2; th++) {
        double ms[BENCH_MAX_COLUMNS][MAX_ROUNDS], diff[BENCH_MAX_COLUMNS];
        bench_stats st[BENCH_MAX_COLUMNS];
        for (b = 0; b < ncolumns; b++) frame_ms(&columns[b], c, th); /* a warm-up frame each */
        for (r = 0; r < rounds; r++)
          for (b = 0; b < ncolumns; b++) {
            ms[b][r] = frame_ms(&columns[b], c, th);
            if (r == rounds - 1) diff[b] = max_difference(columns[b].unit, c, w, h); /* before the unit's next */
          }
        for (b = 0; b < ncolumns; b++) st[b] = bench_summarize(ms[b], rounds);
        printf("%-15s %6.1f %3d", case_names[c], texels[f], th);
        fprintf(md, "| %dx%d | %s | %.1f | %d |", w, h, case_names[c], texels[f], th);
        for (b = 0; b < ncolumns; b++) {
          double ratio = st[b].median / st[native - columns].median;
          printf(" %6.2f (%5.2f-%5.2f) %4.2fx", st[b].median, st[b].p25, st[b].p75, ratio);
          fprintf(csv, "%d,%d,%s,%d,%s,%s,%d,%.3f,%.3f,%.3f,%.3f,%.1f,%.2f,%.3g\n", w, h, case_names[c], th,
                  columns[b].unit->name, columns[b].simd, rounds, st[b].median, st[b].p25, st[b].p75, ratio,
                  texels[f], bytes_per_texel, diff[b]);
          fprintf(md, " %.1f |", st[b].median);
          if (s == 0 && th == 1 && c < BENCH_FILTERS) one_thread[b][f] = st[b].median;
        }
        for (b = 0; b < ncolumns; b++)
          if (&columns[b] != native) fprintf(md, " %.2f |", st[b].median / st[native - columns].median);
        printf("\n");
        if (th == 1) {
          one_native = st[native - columns].median;
          fprintf(md, " - |\n");
        } else {
          double up = one_native / st[native - columns].median;
          if (s == 0 && c < BENCH_FILTERS) speedup[f] = up;
          fprintf(md, " %.2fx |\n", up);
          printf("%-26s 2 threads over 1 (%s): %.2fx\n", "", native->name, up);
        }
      }
    }
    if (s == 0) outputs_table(dir, rounds);
    for (b = 0; b < ncolumns; b++)
      if (b == 0 || columns[b].unit != columns[b - 1].unit) columns[b].unit->release();
  }
  printf("\nTargets (1280x720, one thread, this run's medians):\n");
  judge_targets(one_thread, speedup, texture_bytes);
  printf("%d met, %d missed\n", targets.met, targets.missed);
  fclose(csv);
  fclose(md);
  fclose(targets.out);
  free(px);
  printf("(builds bench took %.1f s)\n", (bench_now_ms() - t0) / 1e3);
  return 0;
}

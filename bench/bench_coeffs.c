/* The paper's Tables 1-3 on this machine: the time to get the ellipse coefficients
   of a whole screen through aniso_cache_ellipse_span, for every method, both
   precisions and the paper's four screen sizes, beside the paper's figures and the
   memory limit measured in the same run.

   usage: bench_coeffs BUILD_NAME OUT_DIR [MS_PER_CONFIG]
   prints the tables, writes OUT_DIR/coeffs-BUILD_NAME.csv */
#include "bench.h"

#define WARMUP 2      /* rounds run and thrown away first */
#define MIN_RUNS 9    /* timed rounds at least ... */
#define MAX_RUNS 41   /* ... and at most, stopping once the time per config is spent */

enum { WRITTEN, AT_ONCE, CONSUMERS };
static const char *const consumer_names[CONSUMERS] = {"written", "at_once"};
static const char *const consumer_titles[CONSUMERS] = {
  "written to a frame-sized array", "used at once, 64 pixels at a time"};

/* Everything measured for one screen size and precision. */
typedef struct result {
  bench_stats t[ANISO_METHOD_COUNT][CONSUMERS];
  bench_stats memset_ms, read_ms; /* the memory limit for the same bytes as the output */
  double build_ms[ANISO_METHOD_COUNT];
  double update_ms[ANISO_METHOD_COUNT]; /* aniso_cache_update after a camera move: an animated frame */
  double cores;                   /* processor time over wall time of the rounds: under 1 when others ran */
  size_t bytes_formula[ANISO_METHOD_COUNT], bytes_allocated[ANISO_METHOD_COUNT];
} result;

/* XOR of n 64-bit words: the read half of the memory limit. */
static uint64_t fold(const uint64_t *words, size_t n) {
  uint64_t acc = 0;
  size_t k;
  for (k = 0; k < n; k++) acc ^= words[k];
  return acc;
}

static size_t ellipse_size(aniso_precision p) {
  return p == ANISO_FLOAT ? sizeof(aniso_ellipse) : sizeof(aniso_ellipse_d);
}

/* One screen of coefficients written to a frame-sized array, row by row. */
static void pass_written(const aniso_cache *c, int w, int h, aniso_precision p, void *frame) {
  int y;
  for (y = 0; y < h; y++) {
    if (p == ANISO_FLOAT)
      bench_span_f(c, y, 0, w, (aniso_ellipse *)frame + (size_t)y * (size_t)w);
    else
      bench_span_d(c, y, 0, w, (aniso_ellipse_d *)frame + (size_t)y * (size_t)w);
  }
}

static volatile uint64_t sink; /* where checksums go, so no pass is optimized away */

/* Measures one size and precision: every method and consumer and the memory limit
   in interleaved rounds, so a change of machine load hits them all alike. */
static void measure(int w, int h, aniso_precision p, double ms_per_config, result *r) {
  static double samples[ANISO_METHOD_COUNT][CONSUMERS][MAX_RUNS], set_s[MAX_RUNS], read_s[MAX_RUNS];
  aniso_cache caches[ANISO_METHOD_COUNT];
  aniso_map map, turned;
  size_t frame_bytes = (size_t)w * (size_t)h * ellipse_size(p);
  void *frame = malloc(frame_bytes);
  double start, t0, cpu0;
  int m, round, runs = 0;
  if (!frame) {
    fprintf(stderr, "out of memory\n");
    exit(1);
  }
  /* Horizon a tenth of the screen above its top: every pixel sees the ground, as in
     the paper's whole-screen figures. */
  bench_ground_map(&map, w, h, -0.1 * h, 4.0, 0.5, 0.0);
  bench_ground_map(&turned, w, h, -0.12 * h, 4.0, 0.51, 0.0); /* pitched and turned: every term changes */
  for (m = 0; m < ANISO_METHOD_COUNT; m++) {
    size_t before = bench_live_bytes;
    t0 = bench_now_ms();
    bench_check(aniso_cache_init(&caches[m], (aniso_method)m, p, &map, w, h), "aniso_cache_init");
    r->build_ms[m] = bench_now_ms() - t0;
    r->bytes_allocated[m] = bench_live_bytes - before;
    r->bytes_formula[m] = aniso_cache_bytes((aniso_method)m, p, w, h);
    bench_check(aniso_cache_update(&caches[m], &turned, w, h), "aniso_cache_update");
    t0 = bench_now_ms(); /* the second update, into memory already touched */
    bench_check(aniso_cache_update(&caches[m], &map, w, h), "aniso_cache_update");
    r->update_ms[m] = bench_now_ms() - t0;
  }
  memset(frame, 1, frame_bytes); /* first touch of every page, before timing */
  start = bench_now_ms();
  cpu0 = bench_cpu_ms();
  for (round = 0; round < WARMUP + MAX_RUNS; round++) {
    int k = round - WARMUP, keep = k >= 0;
    t0 = bench_now_ms();
    memset(frame, round & 0xff, frame_bytes);
    if (keep) set_s[k] = bench_now_ms() - t0;
    t0 = bench_now_ms();
    sink ^= fold((const uint64_t *)frame, frame_bytes / 8);
    if (keep) read_s[k] = bench_now_ms() - t0;
    for (m = 0; m < ANISO_METHOD_COUNT; m++) {
      t0 = bench_now_ms();
      pass_written(&caches[m], w, h, p, frame);
      if (keep) samples[m][WRITTEN][k] = bench_now_ms() - t0;
      sink ^= ((const uint64_t *)frame)[(size_t)round % (frame_bytes / 8)];
      t0 = bench_now_ms();
      sink ^= bench_pass_at_once(&caches[m], w, h, p);
      if (keep) samples[m][AT_ONCE][k] = bench_now_ms() - t0;
    }
    if (keep) runs = k + 1;
    if (runs >= MIN_RUNS && bench_now_ms() - start > ms_per_config) break;
  }
  r->cores = (bench_cpu_ms() - cpu0) / (bench_now_ms() - start);
  for (m = 0; m < ANISO_METHOD_COUNT; m++) {
    r->t[m][WRITTEN] = bench_summarize(samples[m][WRITTEN], runs);
    r->t[m][AT_ONCE] = bench_summarize(samples[m][AT_ONCE], runs);
    aniso_cache_free(&caches[m]);
  }
  r->memset_ms = bench_summarize(set_s, runs);
  r->read_ms = bench_summarize(read_s, runs);
  free(frame);
}

/* "12.3" or "-" where the paper has no figure. */
static const char *paper_cell(char *buf, size_t size, double v, double scale, const char *fmt) {
  if (v < 0) return "-";
  snprintf(buf, size, fmt, v * scale);
  return buf;
}

static double gain(double base, double t) { return 100.0 * (base - t) / base; }

static void print_times(result r[4][2], aniso_precision p, int consumer) {
  int s, m;
  char b1[32], b2[32], b3[32];
  printf("\n%s precision, coefficients %s: ms per screen, median of the timed runs\n",
         p == ANISO_FLOAT ? "Single" : "Double", consumer_titles[consumer]);
  printf("(gains the paper's way, (t_base - t) / t_base; \"limit\": time over the %s of the same bytes)\n",
         consumer == WRITTEN ? "memset" : "read");
  printf("%-10s %-13s %8s %17s %8s | %7s %7s | %7s %7s | %6s\n", "screen", "method", "ms", "p25-p75",
         p == ANISO_DOUBLE ? "paper ms" : "", "%class", "paper", "%accel", "paper", "xlimit");
  for (s = 0; s < 4; s++) {
    const result *q = &r[s][p];
    double limit = consumer == WRITTEN ? q->memset_ms.median : q->read_ms.median;
    double classic = q->t[ANISO_CLASSIC][consumer].median, accel = q->t[ANISO_ACCELERATED][consumer].median;
    for (m = 0; m < ANISO_METHOD_COUNT; m++) {
      const bench_stats *t = &q->t[m][consumer];
      int dbl = p == ANISO_DOUBLE;
      char spread[40];
      snprintf(spread, sizeof spread, "%.3f-%.3f", t->p25, t->p75);
      printf("%4dx%-5d %-13s %8.3f %17s %8s | %7.1f %7s | %7.1f %7s | %6.2f\n", bench_sizes[s][0],
             bench_sizes[s][1], bench_method_names[m], t->median, spread,
             dbl ? paper_cell(b1, sizeof b1, bench_paper_s[s][m], 1e3, "%.1f") : "", gain(classic, t->median),
             dbl ? paper_cell(b2, sizeof b2, bench_paper_gain_classic[s][m], 1, "%.1f") : "",
             gain(accel, t->median), dbl ? paper_cell(b3, sizeof b3, bench_paper_gain_accel[s][m], 1, "%.1f") : "",
             t->median / limit);
    }
    printf("%4dx%-5d %-13s %8.3f   (%s of %.1f MB, %.1f GB/s; the bench got %.2f of a core)\n", bench_sizes[s][0],
           bench_sizes[s][1], "limit", limit, consumer == WRITTEN ? "memset" : "read",
           (double)bench_sizes[s][0] * bench_sizes[s][1] * (double)ellipse_size(p) / 1e6,
           (double)bench_sizes[s][0] * bench_sizes[s][1] * (double)ellipse_size(p) / 1e6 / limit, q->cores);
  }
}

static void print_memory(result r[4][2]) {
  int s, m;
  char b[32];
  printf("\nExtra memory in KB (1 KB = 1024 bytes): aniso_cache_bytes / counted through ANISO_MALLOC / paper;\n"
         "ms of aniso_cache_init (page faults of new memory included) and of aniso_cache_update after the camera\n"
         "pitched and turned (what an animated frame pays), double precision\n");
  printf("%-10s %-13s %24s %24s %10s %9s %9s\n", "screen", "method", "float formula/allocated",
         "double formula/allocated", "paper KB", "init ms", "update ms");
  for (s = 0; s < 4; s++)
    for (m = 0; m < ANISO_METHOD_COUNT; m++) {
      char f[40], d[40];
      snprintf(f, sizeof f, "%.2f / %.2f", (double)r[s][0].bytes_formula[m] / 1024.0,
               (double)r[s][0].bytes_allocated[m] / 1024.0);
      snprintf(d, sizeof d, "%.2f / %.2f", (double)r[s][1].bytes_formula[m] / 1024.0,
               (double)r[s][1].bytes_allocated[m] / 1024.0);
      printf("%4dx%-5d %-13s %24s %24s %10s %9.2f %9.3f\n", bench_sizes[s][0], bench_sizes[s][1],
             bench_method_names[m], f, d, paper_cell(b, sizeof b, bench_paper_kb[s][m], 1, "%.2f"),
             r[s][1].build_ms[m], r[s][1].update_ms[m]);
    }
}

/* What aniso_choose_method picks, beside the fastest method measured here. */
static void print_choices(result r[4][2]) {
  static const size_t budgets[] = {0, 64 * 1024, 4u << 20, (size_t)-1};
  static const char *const budget_names[] = {"0", "64 KB", "4 MB", "unlimited"};
  double worst[2] = {1.0, 1.0}; /* ESTIMATE's and MEASURE's time over the fastest's */
  int s, p, b, m;
  printf("\naniso_choose_method, by memory budget: ESTIMATE / MEASURE / the fastest measured above (used at once)\n");
  printf("%-10s %-7s", "screen", "prec");
  for (b = 0; b < 4; b++) printf(" | %-20s", budget_names[b]);
  printf("\n");
  for (s = 0; s < 4; s++)
    for (p = 0; p < 2; p++) {
      int w = bench_sizes[s][0], h = bench_sizes[s][1];
      printf("%4dx%-5d %-7s", w, h, p ? "double" : "float");
      for (b = 0; b < 4; b++) {
        aniso_method e = aniso_choose_method(w, h, (aniso_precision)p, budgets[b], ANISO_CHOOSE_ESTIMATE);
        aniso_method x = aniso_choose_method(w, h, (aniso_precision)p, budgets[b], ANISO_CHOOSE_MEASURE);
        int best = -1;
        char cell[64];
        for (m = 0; m < ANISO_METHOD_COUNT; m++)
          if (aniso_cache_bytes((aniso_method)m, (aniso_precision)p, w, h) <= budgets[b] &&
              (best < 0 || r[s][p].t[m][AT_ONCE].median < r[s][p].t[best][AT_ONCE].median))
            best = m;
        snprintf(cell, sizeof cell, "%s / %s / %s", bench_method_short[e], bench_method_short[x],
                 bench_method_short[best]);
        printf(" | %-20s", cell);
        worst[0] = fmax(worst[0], r[s][p].t[e][AT_ONCE].median / r[s][p].t[best][AT_ONCE].median);
        worst[1] = fmax(worst[1], r[s][p].t[x][AT_ONCE].median / r[s][p].t[best][AT_ONCE].median);
      }
      printf("\n");
    }
  printf("At worst, ESTIMATE's choice took %.0f%% longer than the fastest that fits, MEASURE's %.0f%%.\n",
         100.0 * (worst[0] - 1.0), 100.0 * (worst[1] - 1.0));
}

int main(int argc, char **argv) {
  static result r[4][2];
  const char *build = argc > 1 ? argv[1] : "unnamed";
  const char *dir = argc > 2 ? argv[2] : ".";
  double ms_per_config = argc > 3 ? atof(argv[3]) : 500.0;
  char name[256];
  FILE *csv;
  int s, p, m, c;
  double t0 = bench_now_ms();
  printf("==== ellipse coefficients, build \"%s\" ====\n", build);
  for (s = 0; s < 4; s++)
    for (p = 0; p < 2; p++) measure(bench_sizes[s][0], bench_sizes[s][1], (aniso_precision)p, ms_per_config, &r[s][p]);
  print_times(r, ANISO_DOUBLE, WRITTEN);
  print_times(r, ANISO_DOUBLE, AT_ONCE);
  print_times(r, ANISO_FLOAT, WRITTEN);
  print_times(r, ANISO_FLOAT, AT_ONCE);
  print_memory(r);
  print_choices(r);
  snprintf(name, sizeof name, "coeffs-%s.csv", build);
  csv = bench_open(dir, name, "w");
  fprintf(csv, "build,precision,width,height,method,consumer,median_ms,p25_ms,p75_ms,min_ms,runs,limit_ms,"
               "bytes_formula,bytes_allocated,build_ms,update_ms,cores\n");
  for (s = 0; s < 4; s++)
    for (p = 0; p < 2; p++)
      for (m = 0; m < ANISO_METHOD_COUNT; m++)
        for (c = 0; c < CONSUMERS; c++) {
          const bench_stats *t = &r[s][p].t[m][c];
          fprintf(csv, "%s,%s,%d,%d,%d,%s,%.4f,%.4f,%.4f,%.4f,%d,%.4f,%lu,%lu,%.3f,%.4f,%.2f\n", build,
                  p ? "double" : "float", bench_sizes[s][0], bench_sizes[s][1], m, consumer_names[c], t->median,
                  t->p25, t->p75, t->min, t->runs,
                  c == WRITTEN ? r[s][p].memset_ms.median : r[s][p].read_ms.median,
                  (unsigned long)r[s][p].bytes_formula[m], (unsigned long)r[s][p].bytes_allocated[m],
                  r[s][p].build_ms[m], r[s][p].update_ms[m], r[s][p].cores);
        }
  fclose(csv);
  printf("\n(build \"%s\" took %.1f s; checksum %lu)\n", build, (bench_now_ms() - t0) / 1e3,
         (unsigned long)(sink & 0xffff));
  return 0;
}

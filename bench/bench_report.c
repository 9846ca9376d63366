/* Reads what the bench programs wrote, compares the builds, says which targets are
   met, and draws the charts as SVG (no dependencies).

   usage: bench_report OUT_DIR BUILD...      (the builds as named to bench_coeffs: the Makefile's BENCH_BUILDS,
                                             the first the baseline, the last the one judged)
   reads OUT_DIR/coeffs-BUILD.csv and, if present, OUT_DIR/pipeline.csv and OUT_DIR/scenes.csv;
   writes OUT_DIR/fig3_memory.svg, coeffs_time_vs_paper.svg, coeffs_time_at_once.svg, coeffs_time_written.svg,
   pipeline_frame.svg and targets.txt */
#include "bench.h"
#include <stdarg.h> /* table_find */

#define MAX_BUILDS 8
#define FILTERS 6
static const char *const filter_names[FILTERS] = {"nearest", "bilinear", "trilinear", "anisotropic", "ewa", "ewa-fast"};
static const char *const consumers[] = {"at_once", "written"}; /* as in the coefficient CSV */

/* ---- CSV ------------------------------------------------------------------------ */

#define MAX_COLS 32
typedef struct table { int ncols, nrows; char *names[MAX_COLS]; char **cells; } table;

/* Splits line in place at commas into at most MAX_COLS fields; returns how many. */
static int split(char *line, char **fields) {
  int n = 0;
  line[strcspn(line, "\r\n")] = 0;
  while (n < MAX_COLS) {
    fields[n++] = line;
    line = strchr(line, ',');
    if (!line) break;
    *line++ = 0;
  }
  return n;
}

static char *copy(const char *s) {
  char *c = (char *)malloc(strlen(s) + 1);
  if (!c) exit(1);
  return strcpy(c, s);
}

/* Loads a CSV with a header line; 0 if the file is missing. */
static int table_load(table *t, const char *dir, const char *name) {
  char path[1024], line[2048], *f[MAX_COLS];
  FILE *in;
  int k, n, cap = 256;
  snprintf(path, sizeof path, "%s/%s", dir, name);
  in = fopen(path, "r");
  memset(t, 0, sizeof *t);
  if (!in) return 0;
  if (fgets(line, sizeof line, in)) {
    t->ncols = split(line, f);
    for (k = 0; k < t->ncols; k++) t->names[k] = copy(f[k]);
  }
  t->cells = (char **)malloc(sizeof(char *) * (size_t)(cap * t->ncols));
  while (t->cells && fgets(line, sizeof line, in)) {
    if ((n = split(line, f)) != t->ncols) continue;
    if (t->nrows == cap) {
      cap *= 2;
      t->cells = (char **)realloc(t->cells, sizeof(char *) * (size_t)(cap * t->ncols));
      if (!t->cells) exit(1);
    }
    for (k = 0; k < n; k++) t->cells[t->nrows * t->ncols + k] = copy(f[k]);
    t->nrows++;
  }
  fclose(in);
  return 1;
}

static const char *table_get(const table *t, int row, const char *col) {
  int k;
  for (k = 0; k < t->ncols; k++)
    if (strcmp(t->names[k], col) == 0) return t->cells[row * t->ncols + k];
  fprintf(stderr, "no column %s\n", col);
  exit(1);
}

/* The first row whose columns equal the given values: pairs of column name and
   value, then NULL. -1 if none. */
static int table_find(const table *t, ...) {
  int row;
  for (row = 0; row < t->nrows; row++) {
    va_list ap;
    const char *col;
    int ok = 1;
    va_start(ap, t);
    while (ok && (col = va_arg(ap, const char *)) != NULL) ok = strcmp(table_get(t, row, col), va_arg(ap, const char *)) == 0;
    va_end(ap);
    if (ok) return row;
  }
  return -1;
}

/* A number from a row found by table_find; NAN when the row is missing. */
static double table_num(const table *t, int row, const char *col) {
  return row < 0 ? (double)NAN : atof(table_get(t, row, col));
}

/* ---- SVG charts ------------------------------------------------------------------- */

static const char *const colors[] = {"#4e79a7", "#f28e2b", "#59a14f", "#e15759", "#76b7b2", "#b07aa1", "#9c755f"};
#define SVG_W 800
#define SVG_H 420
#define PLOT_L 80.0
#define PLOT_R 600.0
#define PLOT_T 50.0
#define PLOT_B 360.0

static FILE *svg_begin(const char *dir, const char *name, const char *title) {
  FILE *f = bench_open(dir, name, "w");
  fprintf(f, "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"%d\" height=\"%d\" font-family=\"sans-serif\" "
             "font-size=\"12\">\n<rect width=\"100%%\" height=\"100%%\" fill=\"white\"/>\n", SVG_W, SVG_H);
  fprintf(f, "<text x=\"%d\" y=\"24\" text-anchor=\"middle\" font-size=\"15\">%s</text>\n", SVG_W / 2, title);
  return f;
}

static void svg_legend(FILE *f, int n, const char *const *names) {
  int k;
  for (k = 0; k < n; k++) {
    double y = PLOT_T + 18.0 * k;
    fprintf(f, "<rect x=\"615\" y=\"%.0f\" width=\"12\" height=\"12\" fill=\"%s\"/>\n", y, colors[k % 7]);
    fprintf(f, "<text x=\"633\" y=\"%.0f\">%s</text>\n", y + 10, names[k]);
  }
}

/* The y axis: linear from 0 to a round top above ymax, or log10 over whole decades
   spanning [ymin, ymax]. Returns the scale's top (linear) or top decade (log). */
typedef struct axis { int log; double lo, hi; } axis;

static double axis_y(const axis *a, double v) {
  double t = a->log ? (log10(v) - a->lo) / (a->hi - a->lo) : (v - a->lo) / (a->hi - a->lo);
  return PLOT_B - t * (PLOT_B - PLOT_T);
}

static axis svg_axis(FILE *f, int log_scale, double ymin, double ymax, const char *ylabel) {
  axis a;
  double v, step;
  a.log = log_scale;
  if (log_scale) {
    a.lo = floor(log10(ymin));
    a.hi = ceil(log10(ymax));
    if (a.hi <= a.lo) a.hi = a.lo + 1;
    for (v = a.lo; v <= a.hi + 1e-9; v += 1) {
      double y = axis_y(&a, pow(10.0, v));
      fprintf(f, "<line x1=\"%.0f\" x2=\"%.0f\" y1=\"%.1f\" y2=\"%.1f\" stroke=\"#ddd\"/>\n", PLOT_L, PLOT_R, y, y);
      fprintf(f, "<text x=\"%.0f\" y=\"%.1f\" text-anchor=\"end\">%g</text>\n", PLOT_L - 6, y + 4, pow(10.0, v));
    }
  } else {
    step = pow(10.0, floor(log10(ymax / 5.0)));
    if (ymax / step > 25) step *= 5;
    else if (ymax / step > 10) step *= 2;
    a.lo = 0;
    a.hi = ceil(ymax / step) * step;
    for (v = 0; v <= a.hi + 1e-9 * step; v += step) {
      double y = axis_y(&a, v);
      fprintf(f, "<line x1=\"%.0f\" x2=\"%.0f\" y1=\"%.1f\" y2=\"%.1f\" stroke=\"#ddd\"/>\n", PLOT_L, PLOT_R, y, y);
      fprintf(f, "<text x=\"%.0f\" y=\"%.1f\" text-anchor=\"end\">%g</text>\n", PLOT_L - 6, y + 4, v);
    }
  }
  fprintf(f, "<line x1=\"%.0f\" x2=\"%.0f\" y1=\"%.0f\" y2=\"%.0f\" stroke=\"black\"/>\n", PLOT_L, PLOT_R, PLOT_B, PLOT_B);
  fprintf(f, "<text transform=\"translate(18,%.0f) rotate(-90)\" text-anchor=\"middle\">%s</text>\n",
          (PLOT_T + PLOT_B) / 2, ylabel);
  return a;
}

/* Grouped bars: values[g * nseries + s]; NAN draws nothing. A dashed line at
   `mark` (if > 0) labelled mark_label. */
static void svg_bars(const char *dir, const char *name, const char *title, const char *ylabel, int ngroups,
                     const char *const *groups, int nseries, const char *const *series, const double *values,
                     double mark, const char *mark_label) {
  FILE *f = svg_begin(dir, name, title);
  double ymax = mark, gw = (PLOT_R - PLOT_L) / ngroups, bw = gw * 0.8 / nseries;
  int g, s;
  axis a;
  for (g = 0; g < ngroups * nseries; g++)
    if (values[g] > ymax) ymax = values[g];
  a = svg_axis(f, 0, 0, ymax > 0 ? ymax : 1, ylabel);
  for (g = 0; g < ngroups; g++) {
    double x = PLOT_L + gw * g + gw * 0.1;
    for (s = 0; s < nseries; s++) {
      double v = values[g * nseries + s];
      if (v != v) continue;
      fprintf(f, "<rect x=\"%.1f\" y=\"%.1f\" width=\"%.1f\" height=\"%.1f\" fill=\"%s\"><title>%s %s: %.3g</title></rect>\n",
              x + bw * s, axis_y(&a, v), bw - 1, PLOT_B - axis_y(&a, v), colors[s % 7], groups[g], series[s], v);
    }
    fprintf(f, "<text x=\"%.1f\" y=\"%.0f\" text-anchor=\"middle\">%s</text>\n", PLOT_L + gw * (g + 0.5), PLOT_B + 18,
            groups[g]);
  }
  if (mark > 0) {
    fprintf(f, "<line x1=\"%.0f\" x2=\"%.0f\" y1=\"%.1f\" y2=\"%.1f\" stroke=\"black\" stroke-dasharray=\"6,4\"/>\n",
            PLOT_L, PLOT_R, axis_y(&a, mark), axis_y(&a, mark));
    fprintf(f, "<text x=\"%.0f\" y=\"%.1f\" font-size=\"11\">%s</text>\n", PLOT_R + 8, axis_y(&a, mark) + 4, mark_label);
  }
  svg_legend(f, nseries, series);
  fprintf(f, "</svg>\n");
  fclose(f);
}

/* The paper's Figure 3: extra memory against screen size, one line per method,
   log scale so the perimeter-sized caches show beside the area-sized ones. */
static void fig3_memory(const char *dir) {
  static const char *const names[] = {"method 1 (ellipse)", "method 2 (numerators)", "method 3 (num+denom)",
                                      "separable (ours)"};
  static const aniso_method methods[] = {ANISO_CACHE_ELLIPSE, ANISO_CACHE_NUMERATORS,
                                         ANISO_CACHE_NUMERATORS_DENOMINATORS, ANISO_CACHE_SEPARABLE};
  FILE *f = svg_begin(dir, "fig3_memory.svg", "Extra memory against screen size, double precision (paper's Figure 3)");
  double step = (PLOT_R - PLOT_L) / 4;
  int m, s;
  axis a = svg_axis(f, 1, 10, 1e5, "extra memory, KB (log scale)");
  for (s = 0; s < 4; s++)
    fprintf(f, "<text x=\"%.1f\" y=\"%.0f\" text-anchor=\"middle\">%dx%d</text>\n", PLOT_L + step * (s + 0.5),
            PLOT_B + 18, bench_sizes[s][0], bench_sizes[s][1]);
  for (m = 0; m < 4; m++) {
    fprintf(f, "<polyline fill=\"none\" stroke=\"%s\" stroke-width=\"2\" points=\"", colors[m]);
    for (s = 0; s < 4; s++)
      fprintf(f, "%.1f,%.1f ", PLOT_L + step * (s + 0.5),
              axis_y(&a, (double)aniso_cache_bytes(methods[m], ANISO_DOUBLE, bench_sizes[s][0], bench_sizes[s][1]) / 1024.0));
    fprintf(f, "\"/>\n");
    for (s = 0; s < 4; s++) {
      double kb = (double)aniso_cache_bytes(methods[m], ANISO_DOUBLE, bench_sizes[s][0], bench_sizes[s][1]) / 1024.0;
      fprintf(f, "<circle cx=\"%.1f\" cy=\"%.1f\" r=\"3\" fill=\"%s\"><title>%s %dx%d: %.2f KB</title></circle>\n",
              PLOT_L + step * (s + 0.5), axis_y(&a, kb), colors[m], names[m], bench_sizes[s][0], bench_sizes[s][1], kb);
    }
  }
  svg_legend(f, 4, names);
  fprintf(f, "</svg>\n");
  fclose(f);
}

/* ---- targets -------------------------------------------------------------------- */

static bench_targets targets;

/* ---- the README's tables, as Markdown ------------------------------------------------ */

/* The row of one coefficient measurement (-1 if missing), and one of its numbers. */
static int coeff_row(const table *t, const char *prec, int w, int method, const char *consumer) {
  char ws[16], ms[16];
  snprintf(ws, sizeof ws, "%d", w);
  snprintf(ms, sizeof ms, "%d", method);
  return table_find(t, "precision", prec, "width", ws, "method", ms, "consumer", consumer, (const char *)NULL);
}
static double coeff_ms(const table *t, const char *prec, int w, int method, const char *consumer, const char *col) {
  return table_num(t, coeff_row(t, prec, w, method, consumer), col);
}

/* The row of one pipeline measurement (-1 if missing). */
static int pipe_row(const table *t, const char *width, const char *filter, const char *threads, const char *method) {
  return table_find(t, "width", width, "filter", filter, "threads", threads, "method", method, (const char *)NULL);
}

/* The row of one filter of one scene ("bench" or "rolled") in scenes.csv (-1 if missing). */
static int scene_row(const table *t, const char *filter, const char *scene) {
  return table_find(t, "filter", filter, "scene", scene, (const char *)NULL);
}

/* One filter's time on the rolled scene over the bench scene's, per pixel drawn or
   (col "ns_per_texel") per texel read. */
static double rolled_over_bench(const table *t, const char *filter, const char *col) {
  return table_num(t, scene_row(t, filter, "rolled"), col) / table_num(t, scene_row(t, filter, "bench"), col);
}

/* summary.md: the paper's tables beside this machine's (double, every size, the last
   build), the builds compared (float, 1920x1080), the pipeline, and the rolled scene
   against the bench scene. */
static void write_summary(const char *dir, const table *coeffs, const char *const *builds, int nb, const table *pipe,
                          const table *scenes) {
  FILE *f = bench_open(dir, "summary.md", "w");
  const table *native = &coeffs[nb - 1];
  int s, m, b, c;
  fprintf(f, "Double precision, used at once (64 pixels at a time), ms per screen (median): the paper (i5-4590) / "
             "this machine's `%s` build / `%s` build:\n\n| screen |", builds[0], builds[nb - 1]);
  for (m = 0; m < ANISO_METHOD_COUNT; m++) fprintf(f, " %s |", bench_method_names[m]);
  fprintf(f, "\n|---|");
  for (m = 0; m < ANISO_METHOD_COUNT; m++) fprintf(f, "---|");
  fprintf(f, "\n");
  for (s = 0; s < 4; s++) {
    int w = bench_sizes[s][0];
    fprintf(f, "| %dx%d |", w, bench_sizes[s][1]);
    for (m = 0; m < ANISO_METHOD_COUNT; m++) {
      if (bench_paper_s[s][m] > 0) fprintf(f, " %.1f / ", bench_paper_s[s][m] * 1e3);
      else fprintf(f, " - / ");
      fprintf(f, "%.2f / %.2f |", coeff_ms(&coeffs[0], "double", w, m, "at_once", "median_ms"),
              coeff_ms(native, "double", w, m, "at_once", "median_ms"));
    }
    fprintf(f, "\n");
  }
  fprintf(f, "\nGains in percent, (t_base - t) / t_base, double, used at once: paper / `%s` / `%s`:\n\n", builds[0],
          builds[nb - 1]);
  fprintf(f, "| screen | m1 over classic | m2 over classic | m3 over classic | m2 over accelerated | m3 over accelerated "
             "| separable over classic | separable over accelerated |\n|---|---|---|---|---|---|---|---|\n");
  for (s = 0; s < 4; s++) {
    int w = bench_sizes[s][0], k;
    double g[2][ANISO_METHOD_COUNT][2]; /* build, method, over classic / over accelerated */
    for (k = 0; k < 2; k++) {
      const table *t = k ? native : &coeffs[0];
      double cl = coeff_ms(t, "double", w, 0, "at_once", "median_ms"), ac = coeff_ms(t, "double", w, 1, "at_once", "median_ms");
      for (m = 0; m < ANISO_METHOD_COUNT; m++) {
        double ms = coeff_ms(t, "double", w, m, "at_once", "median_ms");
        g[k][m][0] = 100.0 * (cl - ms) / cl;
        g[k][m][1] = 100.0 * (ac - ms) / ac;
      }
    }
    fprintf(f, "| %dx%d |", w, bench_sizes[s][1]);
    for (m = 2; m <= 4; m++) fprintf(f, " %.1f / %.1f / %.1f |", bench_paper_gain_classic[s][m], g[0][m][0], g[1][m][0]);
    for (m = 3; m <= 4; m++) fprintf(f, " %.1f / %.1f / %.1f |", bench_paper_gain_accel[s][m], g[0][m][1], g[1][m][1]);
    fprintf(f, " - / %.1f / %.1f | - / %.1f / %.1f |\n", g[0][5][0], g[1][5][0], g[0][5][1], g[1][5][1]);
  }
  fprintf(f, "\nExtra memory in KB, paper / aniso_cache_bytes / counted through ANISO_MALLOC (double):\n\n");
  fprintf(f, "| screen | m1 | m2 | m3 | separable |\n|---|---|---|---|---|\n");
  for (s = 0; s < 4; s++) {
    int w = bench_sizes[s][0];
    fprintf(f, "| %dx%d |", w, bench_sizes[s][1]);
    for (m = 2; m < ANISO_METHOD_COUNT; m++) {
      if (bench_paper_kb[s][m] >= 0) fprintf(f, " %.2f /", bench_paper_kb[s][m]);
      else fprintf(f, " - /");
      fprintf(f, " %.2f / %.2f |", coeff_ms(native, "double", w, m, "at_once", "bytes_formula") / 1024.0,
              coeff_ms(native, "double", w, m, "at_once", "bytes_allocated") / 1024.0);
    }
    fprintf(f, "\n");
  }
  fprintf(f, "\nRebuilding a cache when the camera moves (aniso_cache_update after a pitch and a turn: what an "
             "animated frame pays before its queries), ms, double, build `%s`:\n\n| screen | m1 | m2 | m3 | separable |\n"
             "|---|---|---|---|---|\n", builds[nb - 1]);
  for (s = 0; s < 4; s++) {
    int w = bench_sizes[s][0];
    fprintf(f, "| %dx%d |", w, bench_sizes[s][1]);
    for (m = 2; m < ANISO_METHOD_COUNT; m++) fprintf(f, " %.3f |", coeff_ms(native, "double", w, m, "at_once", "update_ms"));
    fprintf(f, "\n");
  }
  for (c = 0; c < 2; c++) {
    fprintf(f, "\nFloat, 1920x1080, %s: ms per screen (median) and, in brackets, as a multiple of the %s of the "
               "same bytes measured in the same run:\n\n| method |", c == 0 ? "used at once" : "written to a frame array",
            c == 0 ? "read" : "memset");
    for (b = 0; b < nb; b++) fprintf(f, " %s |", builds[b]);
    fprintf(f, "\n|---|");
    for (b = 0; b < nb; b++) fprintf(f, "---|");
    fprintf(f, "\n");
    for (m = 0; m < ANISO_METHOD_COUNT; m++) {
      fprintf(f, "| %s |", bench_method_names[m]);
      for (b = 0; b < nb; b++)
        fprintf(f, " %.2f (%.2fx) |", coeff_ms(&coeffs[b], "float", 1920, m, consumers[c], "median_ms"),
                coeff_ms(&coeffs[b], "float", 1920, m, consumers[c], "median_ms") /
                    coeff_ms(&coeffs[b], "float", 1920, m, consumers[c], "limit_ms"));
      fprintf(f, "\n");
    }
    fprintf(f, "| limit (%s) |", c == 0 ? "read" : "memset");
    for (b = 0; b < nb; b++) fprintf(f, " %.2f |", coeff_ms(&coeffs[b], "float", 1920, 0, consumers[c], "limit_ms"));
    fprintf(f, "\n");
  }
  if (pipe->nrows > 0) {
    const char *method = table_get(pipe, 0, "method");
    fprintf(f, "\nWhole pipeline, ms per frame (median), cache `%s` float, max anisotropy 8; texels per pixel "
               "estimated; cores: what the 2-thread run got:\n\n", bench_method_names[atoi(method)]);
    fprintf(f, "| screen | filter | 1 thread ms | processor ms | ns/pixel | 2 threads ms | speed-up | cores | "
               "texels/pixel |\n|---|---|---|---|---|---|---|---|---|\n");
    for (s = 0; s < 2; s++)
      for (c = 0; c < FILTERS; c++) {
        int r1 = pipe_row(pipe, s ? "1920" : "1280", filter_names[c], "1", method);
        int r2 = pipe_row(pipe, s ? "1920" : "1280", filter_names[c], "2", method);
        fprintf(f, "| %s | %s | %.1f | %.1f | %.0f | %.1f | %.2fx | %.2f | %.1f |\n", s ? "1920x1080" : "1280x720",
                filter_names[c], table_num(pipe, r1, "median_ms"), table_num(pipe, r1, "cpu_ms"),
                table_num(pipe, r1, "ns_per_pixel"),
                table_num(pipe, r2, "median_ms"), table_num(pipe, r1, "median_ms") / table_num(pipe, r2, "median_ms"),
                table_num(pipe, r2, "cores_used"), table_num(pipe, r1, "texels_per_pixel_est"));
      }
    fprintf(f, "\nShare of a 1280x720 one-thread frame spent on the coefficients alone, per method:\n\n"
               "| method | coefficients ms | trilinear ms | share | EWA ms | share |\n|---|---|---|---|---|---|\n");
    for (m = 0; m < ANISO_METHOD_COUNT; m++) {
      char ms[16];
      int rt, re;
      snprintf(ms, sizeof ms, "%d", m);
      rt = pipe_row(pipe, "1280", "trilinear", "1", ms);
      re = pipe_row(pipe, "1280", "ewa", "1", ms);
      fprintf(f, "| %s | %.2f | %.1f | %.1f%% | %.1f | %.1f%% |\n", bench_method_names[m], table_num(pipe, rt, "coeff_ms"),
              table_num(pipe, rt, "median_ms"), 100 * table_num(pipe, rt, "coeff_share"), table_num(pipe, re, "median_ms"),
              100 * table_num(pipe, re, "coeff_share"));
    }
  }
  if (scenes->nrows > 0) {
    int r0 = scene_row(scenes, "nearest", "bench"), r1 = scene_row(scenes, "nearest", "rolled");
    fprintf(f, "\nThe rolled scene (the camera rolled %s rad: rows not at one depth) against the bench scene, %sx%s, "
               "one thread%s, %s rounds with the scenes in alternate frames; ms: median (p25-p75); drawn: pixels in "
               "front of the horizon (bench %s, rolled %s); texels read per pixel drawn estimated (bench.h):\n\n",
            table_get(scenes, r1, "roll"), table_get(scenes, r0, "width"), table_get(scenes, r0, "height"),
            atoi(table_get(scenes, r0, "pinned")) ? " pinned to core 1" : " (not pinned)", table_get(scenes, r0, "frames"),
            table_get(scenes, r0, "drawn_pixels"), table_get(scenes, r1, "drawn_pixels"));
    fprintf(f, "| filter | bench ms | rolled ms | bench ns/pixel | rolled ns/pixel | bench texels/pixel | "
               "rolled texels/pixel | bench ns/texel | rolled ns/texel | rolled/bench per pixel | rolled/bench per texel |\n"
               "|---|---|---|---|---|---|---|---|---|---|---|\n");
    for (c = 0; c < FILTERS; c++) {
      int rb = scene_row(scenes, filter_names[c], "bench"), rr = scene_row(scenes, filter_names[c], "rolled");
      fprintf(f, "| %s | %.1f (%.1f-%.1f) | %.1f (%.1f-%.1f) | %.1f | %.1f | %.1f | %.1f | %.2f | %.2f | %.2fx | %.2fx |\n",
              filter_names[c], table_num(scenes, rb, "median_ms"), table_num(scenes, rb, "p25_ms"),
              table_num(scenes, rb, "p75_ms"), table_num(scenes, rr, "median_ms"), table_num(scenes, rr, "p25_ms"),
              table_num(scenes, rr, "p75_ms"), table_num(scenes, rb, "ns_per_pixel"), table_num(scenes, rr, "ns_per_pixel"),
              table_num(scenes, rb, "texels_per_pixel_est"), table_num(scenes, rr, "texels_per_pixel_est"),
              table_num(scenes, rb, "ns_per_texel"), table_num(scenes, rr, "ns_per_texel"),
              rolled_over_bench(scenes, filter_names[c], "ns_per_pixel"),
              rolled_over_bench(scenes, filter_names[c], "ns_per_texel"));
    }
  }
  fclose(f);
}

/* ---- the sections of the report --------------------------------------------------- */

/* The builds side by side: 1920x1080, every method, both consumers and precisions. */
static void compare_builds(const table *coeffs, const char *const *builds, int nb) {
  int p, c, m, b;
  printf("\n==== the builds compared: ms per 1920x1080 screen (median), and as a multiple of the memory limit ====\n");
  for (p = 0; p < 2; p++)
    for (c = 0; c < 2; c++) {
      const char *prec = p ? "double" : "float";
      printf("\n%s, %s %-13s", prec, consumers[c], "");
      for (b = 0; b < nb; b++) printf(" %22s", builds[b]);
      printf("\n");
      for (m = 0; m < ANISO_METHOD_COUNT; m++) {
        printf("  %-26s", bench_method_names[m]);
        for (b = 0; b < nb; b++)
          printf("   %8.3f ms (%5.2fx)", coeff_ms(&coeffs[b], prec, 1920, m, consumers[c], "median_ms"),
                 coeff_ms(&coeffs[b], prec, 1920, m, consumers[c], "median_ms") /
                     coeff_ms(&coeffs[b], prec, 1920, m, consumers[c], "limit_ms"));
        printf("\n");
      }
      printf("  %-26s", c == 0 ? "limit: read of the output" : "limit: memset of the output");
      for (b = 0; b < nb; b++) printf("   %8.3f ms         ", coeff_ms(&coeffs[b], prec, 1920, 0, consumers[c], "limit_ms"));
      printf("\n");
    }
}

/* The coefficient charts: float per build (both consumers), double beside the paper. */
static void coeff_charts(const char *dir, const table *coeffs, const char *const *builds, int nb) {
  double v[ANISO_METHOD_COUNT * (MAX_BUILDS + 1)];
  const char *series[MAX_BUILDS + 1];
  char title[160], name[64];
  int c, m, b;
  for (c = 0; c < 2; c++) {
    for (m = 0; m < ANISO_METHOD_COUNT; m++)
      for (b = 0; b < nb; b++) v[m * nb + b] = coeff_ms(&coeffs[b], "float", 1920, m, consumers[c], "median_ms");
    snprintf(title, sizeof title, "Ellipse coefficients of a 1920x1080 screen, float, %s",
             c == 0 ? "used at once (64-pixel chunks)" : "written to a frame-sized array");
    snprintf(name, sizeof name, "coeffs_time_%s.svg", consumers[c]);
    svg_bars(dir, name, title, "ms per screen (median)", ANISO_METHOD_COUNT, bench_method_short, nb, builds, v,
             coeff_ms(&coeffs[nb - 1], "float", 1920, 0, consumers[c], "limit_ms"),
             c == 0 ? "- - read of the output's bytes" : "- - memset of the output's bytes");
  }
  series[0] = "paper (i5-4590)";
  for (b = 0; b < nb; b++) series[b + 1] = builds[b];
  for (m = 0; m < ANISO_METHOD_COUNT; m++) {
    v[m * (nb + 1)] = bench_paper_s[3][m] > 0 ? bench_paper_s[3][m] * 1e3 : (double)NAN;
    for (b = 0; b < nb; b++) v[m * (nb + 1) + b + 1] = coeff_ms(&coeffs[b], "double", 1920, m, "at_once", "median_ms");
  }
  svg_bars(dir, "coeffs_time_vs_paper.svg", "Ellipse coefficients of a 1920x1080 screen, double: the paper and this machine",
           "ms per screen (median)", ANISO_METHOD_COUNT, bench_method_short, nb + 1, series, v, 0, "");
}

/* The coefficient targets, judged on one build (the native one). */
static void coeff_targets(const table *t) {
  int m;
  for (m = 0; m < ANISO_METHOD_COUNT; m++) {
    int row = coeff_row(t, "float", 1920, m, "at_once");
    double ms = table_num(t, row, "median_ms");
    if (m == ANISO_CACHE_ELLIPSE)
      printf("  (info)  float 1920x1080 used at once, %-12s %.3f ms (reads its stored ellipses; computes nothing live)\n",
             bench_method_names[m], ms);
    else
      bench_target(&targets, ms <= 1.0,
                   "float 1920x1080 coefficients used at once, %-12s <= 1.0 ms: %.3f ms (best run %.3f; %.2f of a core)",
                   bench_method_names[m], ms, table_num(t, row, "min_ms"), table_num(t, row, "cores"));
  }
  for (m = 0; m < ANISO_METHOD_COUNT; m++) {
    int row = coeff_row(t, "float", 1920, m, "written");
    double ms = table_num(t, row, "median_ms"), limit = table_num(t, row, "limit_ms");
    bench_target(&targets, ms <= 1.5 * limit,
                 "float 1920x1080 written to a frame array, %-12s <= 1.5 x memset (%.3f ms): %.3f ms = %.2fx",
                 bench_method_names[m], limit, ms, ms / limit);
  }
  printf("          (the coefficient bench got %.2f of a core for this size)\n",
         coeff_ms(t, "float", 1920, 0, "written", "cores"));
}

/* The pipeline's targets (1280x720, the cache method of its filters table) and its chart. */
static void pipeline_section(const char *dir, const table *pipe) {
  static const double budget_ms[FILTERS] = {-1, -1, 10.0, 25.0, 50.0, -1}; /* per filter; -1: no target */
  static const char *const series[] = {"1280x720, 1 thread", "1280x720, 2 threads", "1920x1080, 1 thread",
                                       "1920x1080, 2 threads"};
  const char *method = table_get(pipe, 0, "method");
  double v[FILTERS * 4];
  int f, s;
  for (f = 0; f < FILTERS; f++) {
    int r1 = pipe_row(pipe, "1280", filter_names[f], "1", method), r2 = pipe_row(pipe, "1280", filter_names[f], "2", method);
    double t1 = table_num(pipe, r1, "median_ms"), t2 = table_num(pipe, r2, "median_ms");
    if (budget_ms[f] > 0)
      bench_target(&targets, t1 <= budget_ms[f],
                   "pipeline 1280x720 %-11s <= %.0f ms per frame: %.1f ms (processor time %.1f ms; %.2f of a core)",
                   filter_names[f], budget_ms[f], t1, table_num(pipe, r1, "cpu_ms"), table_num(pipe, r1, "cores_used"));
    bench_target(&targets, t1 / t2 >= 1.8,
                 "pipeline 1280x720 %-11s two threads >= 1.8x one: %.2fx (%.1f -> %.1f ms; %.2f cores got)",
                 filter_names[f], t1 / t2, t1, t2, table_num(pipe, r2, "cores_used"));
    for (s = 0; s < 4; s++)
      v[f * 4 + s] = table_num(pipe, pipe_row(pipe, s < 2 ? "1280" : "1920", filter_names[f], s % 2 ? "2" : "1", method),
                               "median_ms");
  }
  svg_bars(dir, "pipeline_frame.svg", "Frame time per filter: receding ground plane, 1024x1024 RGBA texture",
           "ms per frame (median)", FILTERS, filter_names, 4, series, v, 0, "");
}

/* The rolled scene's targets (issue 20): per texel read, at most 1.15x the bench
   scene's time, for the filters whose work follows the footprint. */
static void scenes_section(const table *scenes) {
  static const int judged[FILTERS] = {0, 0, 1, 1, 1, 1};
  int f;
  for (f = 0; f < FILTERS; f++) {
    if (!judged[f]) continue;
    bench_target(&targets, rolled_over_bench(scenes, filter_names[f], "ns_per_texel") <= 1.15,
                 "rolled scene 1280x720 %-11s <= 1.15x the bench scene per texel read: %.2fx (per pixel drawn %.2fx; "
                 "%.1f -> %.1f ms)",
                 filter_names[f], rolled_over_bench(scenes, filter_names[f], "ns_per_texel"),
                 rolled_over_bench(scenes, filter_names[f], "ns_per_pixel"),
                 table_num(scenes, scene_row(scenes, filter_names[f], "bench"), "median_ms"),
                 table_num(scenes, scene_row(scenes, filter_names[f], "rolled"), "median_ms"));
  }
}

/* ---- main ----------------------------------------------------------------------- */

int main(int argc, char **argv) {
  const char *dir = argc > 1 ? argv[1] : ".";
  const char *const *builds = (const char *const *)(argv + 2);
  int nb = argc - 2, b, have_pipe, have_scenes;
  table coeffs[MAX_BUILDS], pipe, scenes;
  char name[256];
  if (nb < 1 || nb > MAX_BUILDS) {
    fprintf(stderr, "usage: bench_report OUT_DIR BUILD... (1 to %d builds)\n", MAX_BUILDS);
    return 2;
  }
  for (b = 0; b < nb; b++) {
    snprintf(name, sizeof name, "coeffs-%s.csv", builds[b]);
    if (!table_load(&coeffs[b], dir, name)) {
      fprintf(stderr, "missing %s/%s\n", dir, name);
      return 1;
    }
  }
  have_pipe = table_load(&pipe, dir, "pipeline.csv") && pipe.nrows > 0;
  have_scenes = table_load(&scenes, dir, "scenes.csv") && scenes.nrows > 0;
  targets.out = bench_open(dir, "targets.txt", "w");
  compare_builds(coeffs, builds, nb);
  coeff_charts(dir, coeffs, builds, nb);
  fig3_memory(dir);
  printf("\n==== targets (build \"%s\", single thread unless said) ====\n", builds[nb - 1]);
  coeff_targets(&coeffs[nb - 1]);
  if (have_pipe)
    pipeline_section(dir, &pipe);
  else
    printf("  (pipeline.csv missing: the pipeline bench did not run, its targets are not judged)\n");
  if (have_scenes) scenes_section(&scenes);
  write_summary(dir, coeffs, builds, nb, &pipe, &scenes);
  fclose(targets.out);
  printf("\n%d targets met, %d missed (written to %s/targets.txt; tables for the README in summary.md)\n", targets.met,
         targets.missed, dir);
  printf("charts: %s/fig3_memory.svg coeffs_time_vs_paper.svg coeffs_time_at_once.svg coeffs_time_written.svg%s\n", dir,
         have_pipe ? " pipeline_frame.svg" : "");
  return 0;
}

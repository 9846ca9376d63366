/* The library built several ways for bench_builds.c and bench_llvmpipe.c: bench_build_unit.c is compiled
   once per build of the Makefile's table (BENCH_BUILDS: a name and its flags) with BUILD set to its name,
   each copy of the library private to its unit (ANISO_CACHE_STATIC). These are each unit's entry points. */
#ifndef ANISO_BENCH_UNITS_H
#define ANISO_BENCH_UNITS_H
#include <stdio.h>
#include <string.h>
#include "aniso_cache.h"

/* Two threads share a frame in blocks of this many rows, in turn: thread k of n takes
   the rows y with (y / BENCH_ROW_BLOCK) % n == k. Neighbouring rows read the same
   texels, so a block stays in one core's caches: make bench's anisotropic frame on two
   threads was 1.47x and 1.64x the one-thread speed with alternate rows (two runs), 1.73x
   to 1.92x with blocks of 8 (three runs). */
#define BENCH_ROW_BLOCK 8
static inline int bench_row_is_mine(int y, int first, int step) { return (y / BENCH_ROW_BLOCK) % step == first; }

/* What a frame is shaded into: floats (aniso_shade_span), sRGB bytes (aniso_shade_span_rgba8,
   what a display takes), linear bytes, RGB565 with sRGB (aniso_shade_span_rgb565, in
   headers from 0.3.0 on: a unit built on an older one has no such output). */
enum { BENCH_OUT_FLOAT, BENCH_OUT_SRGB8, BENCH_OUT_LINEAR8, BENCH_OUT_RGB565, BENCH_OUTPUTS };
static const char *const bench_output_names[BENCH_OUTPUTS] = {"float", "srgb8", "linear8", "rgb565-srgb"};

typedef struct bench_unit {
  const char *name;
  /* the texture (RGBA8 sRGB, side x side) and a float separable cache for the map */
  void (*setup)(const unsigned char *pixels, int side, const aniso_map *map, int w, int h);
  /* shades the rows of blocks first, first + step, ... (bench_row_is_mine) with the
     filter into the unit's frame of that output (BENCH_OUT_*) */
  void (*rows)(int filter, float max_anisotropy, int first, int step, int output);
  int (*has_output)(int output);
  const float *(*frame)(void);
  const unsigned char *(*frame_rgba8)(void); /* both byte outputs */
  const unsigned short *(*frame_rgb565)(void);
  size_t (*texture_bytes)(void);
  const char *(*simd)(void);
  /* runs the instruction set named (aniso_simd_cap) from now on: 1, or 0 where this build has no such
     path (a build with one path takes its own name alone) */
  int (*cap)(const char *simd);
  void (*release)(void);
} bench_unit;

#define BENCH_UNIT_DECLARE(build) extern const bench_unit bench_unit_##build;

/* make bench's builds in the order of the Makefile's table, then NULL (bench_unit_list.c). */
extern const bench_unit *const bench_units[];

/* What the benches time side by side: each build of the table, and a build that dispatches at run time
   once more for each other path it runs, capped there ("dispatched-avx2": the default build as a
   processor without AVX-512 runs it). */
typedef struct bench_column {
  const bench_unit *unit;
  const char *simd; /* the path it runs, capped before each of its frames (bench_column_select) */
  char name[32];
} bench_column;
#define BENCH_MAX_COLUMNS 16

/* Whether this processor runs the unit (avx2 needs AVX2 and FMA), asked before any of its code runs. */
static inline int bench_unit_runs_here(const bench_unit *u) {
#if defined(__GNUC__) && (defined(__x86_64__) || defined(__i386__))
  if (strcmp(u->name, "avx2") == 0) return __builtin_cpu_supports("avx2") && __builtin_cpu_supports("fma");
#endif
  (void)u;
  return 1;
}

/* Fills columns from the units of bench_units this processor runs (it says which it leaves out); returns
   how many. */
static inline int bench_columns(bench_column *columns) {
  static const char *const paths[3] = {"avx512", "avx2", "sse2"}; /* a dispatched build's, best first */
  int n = 0, u, p;
  for (u = 0; bench_units[u] && n < BENCH_MAX_COLUMNS; u++) {
    const bench_unit *unit = bench_units[u];
    const char *own;
    if (!bench_unit_runs_here(unit)) {
      printf("(build %s: not on this processor, left out)\n", unit->name);
      continue;
    }
    own = unit->simd(); /* what it chose itself (the environment's ANISO_SIMD may cap it) */
    columns[n].unit = unit;
    columns[n].simd = own;
    snprintf(columns[n++].name, sizeof columns[0].name, "%s", unit->name);
    for (p = 0; p < 3 && n < BENCH_MAX_COLUMNS; p++)
      if (strcmp(paths[p], own) != 0 && unit->cap(paths[p])) {
        columns[n].unit = unit;
        columns[n].simd = paths[p];
        snprintf(columns[n++].name, sizeof columns[0].name, "%s-%s", unit->name, paths[p]);
      }
    unit->cap(own);
  }
  return n;
}

/* The column named, or NULL. */
static inline const bench_column *bench_column_named(const bench_column *columns, int n, const char *name) {
  int k;
  for (k = 0; k < n; k++)
    if (strcmp(columns[k].name, name) == 0) return &columns[k];
  return NULL;
}

/* Makes the column's unit run the column's path (before its frames). */
static inline void bench_column_select(const bench_column *c) { c->unit->cap(c->simd); }
#endif

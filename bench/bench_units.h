/* The library built four ways for bench_builds.c: bench_build_unit.c is compiled once
   per build with BUILD set to its name (and that build's flags), each copy of the
   library private to its unit (ANISO_CACHE_STATIC). These are each unit's entry points. */
#ifndef ANISO_BENCH_UNITS_H
#define ANISO_BENCH_UNITS_H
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
  void (*release)(void);
} bench_unit;

#define BENCH_UNIT_DECLARE(build) extern const bench_unit bench_unit_##build;
BENCH_UNIT_DECLARE(scalar)
BENCH_UNIT_DECLARE(portable)
BENCH_UNIT_DECLARE(avx2)
BENCH_UNIT_DECLARE(native)
BENCH_UNIT_DECLARE(dispatched) /* -O2 with no -m flags: the run-time dispatch (bench_llvmpipe.c) */
#endif

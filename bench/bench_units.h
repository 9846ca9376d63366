/* The library built four ways for bench_builds.c: bench_build_unit.c is compiled once
   per build with BUILD set to its name (and that build's flags), each copy of the
   library private to its unit (ANISO_CACHE_STATIC). These are each unit's entry points. */
#ifndef ANISO_BENCH_UNITS_H
#define ANISO_BENCH_UNITS_H
#include "aniso_cache.h"

typedef struct bench_unit {
  const char *name;
  /* the texture (RGBA8 sRGB, side x side) and a float separable cache for the map */
  void (*setup)(const unsigned char *pixels, int side, const aniso_map *map, int w, int h);
  /* shades rows first, first + step, ... with the filter into the unit's frame */
  void (*rows)(int filter, float max_anisotropy, int first, int step);
  const float *(*frame)(void);
  size_t (*texture_bytes)(void);
  const char *(*simd)(void);
  void (*release)(void);
} bench_unit;

#define BENCH_UNIT_DECLARE(build) extern const bench_unit bench_unit_##build;
BENCH_UNIT_DECLARE(scalar)
BENCH_UNIT_DECLARE(portable)
BENCH_UNIT_DECLARE(avx2)
BENCH_UNIT_DECLARE(native)
#endif

/* One build of the library for bench_builds.c, bench_llvmpipe.c and bench_ab.c (see bench_units.h). */
#include <stdlib.h>
#include <string.h>
#define ANISO_CACHE_STATIC
#define ANISO_CACHE_IMPLEMENTATION
#include "aniso_cache.h"
#include "bench_units.h"

#define UNIT_CAT2(a, b) a##b
#define UNIT_CAT(a, b) UNIT_CAT2(a, b)
#define UNIT_NAME2(b) #b
#define UNIT_NAME(b) UNIT_NAME2(b)

static aniso_texture unit_texture;
static aniso_cache unit_cache;
static float *unit_pixels;
static unsigned char *unit_bytes;
static unsigned short *unit_565;
static int unit_w, unit_h;

static void unit_setup(const unsigned char *pixels, int side, const aniso_map *map, int w, int h) {
  unit_w = w;
  unit_h = h;
  unit_pixels = (float *)calloc((size_t)w * (size_t)h * 4, sizeof(float));
  unit_bytes = (unsigned char *)calloc((size_t)w * (size_t)h, 4);
  unit_565 = (unsigned short *)calloc((size_t)w * (size_t)h, sizeof *unit_565);
  if (!unit_pixels || !unit_bytes || !unit_565 ||
      aniso_texture_init_rgba8(&unit_texture, pixels, side, side, 0, 1) != ANISO_OK ||
      aniso_cache_init(&unit_cache, ANISO_CACHE_SEPARABLE, ANISO_FLOAT, map, w, h) != ANISO_OK)
    exit(1);
}

static int unit_has_output(int output) {
#if !defined(ANISO_RGB565_SRGB) /* a header before 0.3.0 */
  if (output == BENCH_OUT_RGB565) return 0;
#endif
  return output >= 0 && output < BENCH_OUTPUTS;
}

static void unit_rows(int filter, float max_anisotropy, int first, int step, int output) {
  aniso_sampler s;
  int y;
  aniso_sampler_default(&s);
  s.filter = (aniso_filter)filter;
  s.max_anisotropy = max_anisotropy;
  for (y = 0; y < unit_h; y++) {
    size_t row = (size_t)y * (size_t)unit_w * 4;
    if (!bench_row_is_mine(y, first, step)) continue;
    if (output == BENCH_OUT_SRGB8 || output == BENCH_OUT_LINEAR8)
      aniso_shade_span_rgba8(&unit_cache, &unit_texture, &s, y, 0, unit_w, unit_bytes + row,
                             output == BENCH_OUT_SRGB8);
#if defined(ANISO_RGB565_SRGB)
    else if (output == BENCH_OUT_RGB565)
      aniso_shade_span_rgb565(&unit_cache, &unit_texture, &s, y, 0, unit_w, unit_565 + row / 4, ANISO_RGB565_SRGB);
#endif
    else
      aniso_shade_span(&unit_cache, &unit_texture, &s, y, 0, unit_w, unit_pixels + row);
  }
}

static const float *unit_frame(void) { return unit_pixels; }
static const unsigned char *unit_frame_rgba8(void) { return unit_bytes; }
static const unsigned short *unit_frame_rgb565(void) { return unit_565; }
static size_t unit_texture_bytes(void) { return unit_texture.bytes; }
static const char *unit_simd(void) { return aniso_simd_name(); }

static int unit_cap(const char *simd) {
#if defined(ANISO__DISPATCH) /* a build that dispatches at run time (so a header with aniso_simd_cap) */
  return aniso_simd_cap(simd) == ANISO_OK;
#else
  return strcmp(simd, aniso_simd_name()) == 0;
#endif
}

static void unit_release(void) {
  aniso_texture_free(&unit_texture);
  aniso_cache_free(&unit_cache);
  free(unit_pixels);
  free(unit_bytes);
  free(unit_565);
  unit_pixels = NULL;
  unit_bytes = NULL;
  unit_565 = NULL;
}

const bench_unit UNIT_CAT(bench_unit_, BUILD) = {
    UNIT_NAME(BUILD), unit_setup, unit_rows, unit_has_output, unit_frame, unit_frame_rgba8, unit_frame_rgb565,
    unit_texture_bytes, unit_simd, unit_cap, unit_release};

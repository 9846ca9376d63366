/* A unit for tests/test_left_out.c: the library private to this file (ANISO_CACHE_STATIC),
   built with every filter (UNIT_RENDER render_all) or with only NEAREST and BILINEAR
   (render_cheap: the Makefile adds the ANISO_NO_* macros), and one frame rendered with it. */
#include <string.h>
#define ANISO_CACHE_STATIC
#define ANISO_CACHE_IMPLEMENTATION
#include "aniso_cache.h"
#include "left_out_unit.h"

/* The w x h frame of the map from screen to uv over the tw x th texture px (linear RGBA
   floats): float spans into out (4 a pixel), sRGB bytes into bytes (4 a pixel), and
   aniso_sample at row y's pixel centres into sampled (4 a pixel, w pixels); 0 if a build failed. */
int UNIT_RENDER(const float *px, int tw, int th, const double screen[8], const double uv[8], int w, int h,
                const left_out_how *how, float *out, unsigned char *bytes, float *sampled) {
  aniso_texture t;
  aniso_map map;
  aniso_cache cache;
  aniso_sampler s;
  int x, y;
  if (aniso_texture_init_rgba32f(&t, px, tw, th, 0) != ANISO_OK) return 0;
  if (aniso_map_from_quad(&map, screen, uv) != ANISO_OK ||
      aniso_cache_init(&cache, ANISO_CACHE_SEPARABLE, ANISO_FLOAT, &map, w, h) != ANISO_OK) {
    aniso_texture_free(&t);
    return 0;
  }
  aniso_sampler_default(&s);
  s.filter = (aniso_filter)how->filter;
  s.mag_filter = (aniso_mag_filter)how->mag;
  s.wrap_v = ANISO_WRAP_MIRROR;
  for (y = 0; y < h; y++) {
    aniso_shade_span(&cache, &t, &s, y, 0, w, out + 4 * w * y);
    aniso_shade_span_rgba8(&cache, &t, &s, y, 0, w, bytes + 4 * w * y, 1);
  }
  for (x = 0; x < w; x++) {
    aniso_ellipse e;
    double u = 0, v = 0;
    aniso_map_uv(&map, x + 0.5, how->row + 0.5, &u, &v);
    aniso_cache_ellipse(&cache, x, how->row, &e);
    aniso_sample(&t, &s, (float)u, (float)v, &e, sampled + 4 * x);
  }
  aniso_cache_free(&cache);
  aniso_texture_free(&t);
  return 1;
}

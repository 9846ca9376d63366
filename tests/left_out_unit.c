/* A unit for tests/test_left_out.c: the library private to this file (ANISO_CACHE_STATIC),
   built with every filter (UNIT_RENDER render_all, UNIT_PROBE probe_all), with only NEAREST
   and BILINEAR (render_cheap), or with only NEAREST, BILINEAR, ANISO_ACCELERATED in float and
   no pyramid builder (render_lean, probe_lean): the Makefile adds the ANISO_NO_* macros. One
   frame rendered with it, and what its calls to left-out parts give. */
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
      aniso_cache_init(&cache, (aniso_method)how->method, ANISO_FLOAT, &map, w, h) != ANISO_OK) {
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

#if defined(UNIT_PROBE)
void UNIT_PROBE(left_out_probe *p) {
  static const double screen[8] = {2, 1, 18, 1, 20, 12, 0, 12}, uv[8] = {0, 0, 1, 0, 1, 1, 0, 1};
  static unsigned char px[LEFT_OUT_PROBE_W * LEFT_OUT_PROBE_H * 4];
  aniso_mip_level chain[2];
  aniso_map map;
  aniso_cache cache, as_was;
  aniso_texture t;
  int m, k;
  memset(p, 0, sizeof *p);
  memset(&cache, 0x5a, sizeof cache);
  as_was = cache;
  p->untouched = aniso_map_from_quad(&map, screen, uv) == ANISO_OK;
  for (m = 0; m < ANISO_METHOD_COUNT; m++)
    for (k = 0; k < 2; k++) {
      p->init[m][k] = (int)aniso_cache_init(&cache, (aniso_method)m, (aniso_precision)k, &map, LEFT_OUT_PROBE_W,
                                            LEFT_OUT_PROBE_H);
      if (p->init[m][k] == ANISO_OK) {
        aniso_cache_free(&cache);
        memset(&cache, 0x5a, sizeof cache);
      } else if (memcmp(&cache, &as_was, sizeof cache) != 0) {
        p->untouched = 0;
      }
      p->cache_bytes[m][k] = aniso_cache_bytes((aniso_method)m, (aniso_precision)k, LEFT_OUT_PROBE_W, LEFT_OUT_PROBE_H);
    }
  p->chosen[0] = (int)aniso_choose_method(640, 480, ANISO_FLOAT, 0, ANISO_CHOOSE_ESTIMATE);
  p->chosen[1] = (int)aniso_choose_method(640, 480, ANISO_FLOAT, 1u << 20, ANISO_CHOOSE_ESTIMATE);
  p->chosen[2] = (int)aniso_choose_method(640, 480, ANISO_DOUBLE, 1u << 20, ANISO_CHOOSE_ESTIMATE);
  for (k = 0; k < (int)sizeof px; k++) px[k] = (unsigned char)(k * 7);
  if (aniso_texture_init_rgba8(&t, px, LEFT_OUT_PROBE_W, LEFT_OUT_PROBE_H, 0, 1) == ANISO_OK) {
    p->levels = t.levels;
    p->texture_bytes = t.bytes;
    aniso_texture_free(&t);
  }
  p->storage_bytes = aniso_texture_storage_bytes(ANISO_STORAGE_RGBA16, LEFT_OUT_PROBE_W, LEFT_OUT_PROBE_H);
  chain[0].pixels = chain[1].pixels = px;
  chain[0].w = LEFT_OUT_PROBE_W; chain[0].h = LEFT_OUT_PROBE_H;
  chain[1].w = LEFT_OUT_PROBE_W / 2; chain[1].h = LEFT_OUT_PROBE_H / 2;
  chain[0].stride = chain[1].stride = 0;
  if (aniso_texture_init_mips_as_with(&t, ANISO_STORAGE_RGBA8, chain, 2, 1, NULL) == ANISO_OK) {
    p->chain_levels = t.levels;
    aniso_texture_free(&t);
  }
}
#endif

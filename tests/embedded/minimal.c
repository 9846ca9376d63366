/* The smallest useful program with the library, for the size report of make embedded: a
   texture, a cache and one span of sRGB bytes (linked -Os with --gc-sections and newlib-nano,
   as a firmware would be). The filter is chosen at run time, so every filter's code stays in. */
#define ANISO_CACHE_IMPLEMENTATION /* the one file of the program: it holds the library too */
#include "aniso_cache.h"

static unsigned char texels[8 * 8 * 4];
static unsigned char row[160 * 4];

int main(void) {
  static const double screen[8] = {60, 40, 100, 40, 160, 128, 0, 128}, uv[8] = {0, 0, 8, 0, 8, 8, 0, 8};
  aniso_map map;
  aniso_cache cache;
  aniso_texture tex;
  aniso_sampler s;
  int k;
  for (k = 0; k < 8 * 8; k++) { /* a grey checker of 1-texel squares, opaque */
    unsigned char c = ((k ^ (k >> 3)) & 1) ? 230 : 40;
    texels[4 * k] = texels[4 * k + 1] = texels[4 * k + 2] = c;
    texels[4 * k + 3] = 255;
  }
  if (aniso_map_from_quad(&map, screen, uv) != ANISO_OK) return 1;
  if (aniso_texture_init_rgba8(&tex, texels, 8, 8, 0, 1) != ANISO_OK) return 1;
  if (aniso_cache_init(&cache, ANISO_CACHE_SEPARABLE, ANISO_FLOAT, &map, 160, 128) != ANISO_OK) return 1;
  aniso_sampler_default(&s);
  aniso_shade_span_rgba8(&cache, &tex, &s, 64, 0, 160, row, 1);
  aniso_cache_free(&cache);
  aniso_texture_free(&tex);
  return row[4 * 80 + 3] == 255 ? 0 : 1; /* the middle pixel was shaded (opaque) */
}

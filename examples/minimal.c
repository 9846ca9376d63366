/* minimal.c - the smallest complete use of aniso_cache: a floor given by one screen quad,
   one cache of ellipse coefficients, one texture, one span call per row, EWA filtering.
   Writes minimal.ppm (or the path given as the first argument). main() is the code
   README.md shows (tests/readme_code.sh keeps the two the same).
   Build: cc -std=c99 -I. examples/minimal.c -lm */
#define ANISO_CACHE_IMPLEMENTATION
#include "aniso_cache.h"
#include <stdio.h>

enum { W = 320, H = 240, T = 64 };
static unsigned char texels[T * T * 4], image[W * H * 4];

/* A T x T checkerboard of 8 x 8 texel squares, black and white. */
static void checkerboard(void) {
  int i;
  for (i = 0; i < T * T; i++) {
    unsigned char c = (unsigned char)((((i % T) / 8 + (i / T) / 8) & 1) ? 255 : 0);
    texels[4 * i] = texels[4 * i + 1] = texels[4 * i + 2] = c;
    texels[4 * i + 3] = 255;
  }
}

static int fail(aniso_result r) {
  fprintf(stderr, "minimal: %s\n", aniso_result_string(r));
  return 1;
}

/* The image as a binary PPM (RGB: the alpha bytes are dropped). */
static int write_ppm(const char *path) {
  FILE *f = fopen(path, "wb");
  int i;
  if (!f) {
    perror(path);
    return 1;
  }
  fprintf(f, "P6\n%d %d\n255\n", W, H);
  for (i = 0; i < W * H; i++) fwrite(image + 4 * i, 1, 3, f);
  return fclose(f) == 0 ? 0 : 1;
}

int main(int argc, char **argv) {
  /* Four screen points (a trapezoid: a floor in perspective) and the texture
     coordinates they show: the texture repeats 8 times across and 8 times deep. */
  const double screen_xy[8] = {120, 80, 200, 80, 320, 240, 0, 240};
  const double tex_uv[8] = {0, 0, 8, 0, 8, 8, 0, 8};
  aniso_map map;
  aniso_cache cache;
  aniso_texture tex;
  aniso_sampler sampler;
  aniso_result r;
  int y;

  checkerboard();
  r = aniso_map_from_quad(&map, screen_xy, tex_uv);
  if (r == ANISO_OK) r = aniso_cache_init(&cache, ANISO_CACHE_SEPARABLE, ANISO_FLOAT, &map, W, H);
  if (r != ANISO_OK) return fail(r);
  r = aniso_texture_init_rgba8(&tex, texels, T, T, 0, 1); /* 1: the bytes are sRGB */
  if (r != ANISO_OK) {
    aniso_cache_free(&cache);
    return fail(r);
  }
  aniso_sampler_default(&sampler); /* EWA, repeat both ways, max anisotropy 16 */

  /* One span per row: texture coordinates, ellipse and filter for W pixels. Rows
     beyond the horizon have no footprint and are left as they were (black). */
  for (y = 0; y < H; y++) aniso_shade_span_rgba8(&cache, &tex, &sampler, y, 0, W, image + y * W * 4, 1);

  aniso_texture_free(&tex);
  aniso_cache_free(&cache);
  return write_ppm(argc > 1 ? argv[1] : "minimal.ppm");
}

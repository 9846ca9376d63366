/* rgb565.c - the microcontroller way (docs/EMBEDDED.md): a texture left where it is (a
   const RGB565 array, as it would sit in flash), no heap (the cache and the view's
   tables come from a static arena), and a 160 x 128 RGB565 frame buffer, as an SPI
   display takes it (ANISO_RGB565_SWAP swaps the two bytes where the display wants them).
   The same code runs on a Cortex-M4F (float-only there: see the header). Here it also
   writes the frame as a PPM (rgb565.ppm, or the path given) to look at.
   Build: cc -std=c99 -I. examples/rgb565.c -lm */
#define ANISO_CACHE_IMPLEMENTATION
#include "aniso_cache.h"
#include <stdio.h>

enum { W = 160, H = 128, T = 16 };

/* A 16 x 16 checker of 4 x 4 texel squares in two RGB565 colours, built by the
   compiler: a const array, read in place by the view. */
#define ORANGE 0xFC60u /* red 31, green 35, blue 0 */
#define NAVY 0x1010u   /* red 2, green 0, blue 16 */
#define ROW(a, b) a, a, a, a, b, b, b, b, a, a, a, a, b, b, b, b
#define FOUR(a, b) ROW(a, b), ROW(a, b), ROW(a, b), ROW(a, b)
static const unsigned short texels[T * T] = {FOUR(ORANGE, NAVY), FOUR(NAVY, ORANGE), FOUR(ORANGE, NAVY),
                                             FOUR(NAVY, ORANGE)};

static unsigned short frame[W * H];

/* The arena: every allocation the library makes here, from one static block. */
static unsigned char arena[8192];
static size_t arena_used;
static void *arena_alloc(size_t size, void *user) {
  size_t at = (arena_used + 15) & ~(size_t)15;
  (void)user;
  if (size > sizeof arena - at) return NULL;
  arena_used = at + size;
  return arena + at;
}
static void arena_free(void *ptr, void *user) { (void)ptr; (void)user; } /* all of it goes at once */

/* RGB565 to 8-bit RGB, for the PPM only. */
static int write_ppm(const char *path) {
  FILE *f = fopen(path, "wb");
  int i;
  if (!f) {
    perror(path);
    return 1;
  }
  fprintf(f, "P6\n%d %d\n255\n", W, H);
  for (i = 0; i < W * H; i++) {
    unsigned v = frame[i];
    unsigned char rgb[3];
    rgb[0] = (unsigned char)(((v >> 11) & 31u) * 255u / 31u);
    rgb[1] = (unsigned char)(((v >> 5) & 63u) * 255u / 63u);
    rgb[2] = (unsigned char)((v & 31u) * 255u / 31u);
    fwrite(rgb, 1, 3, f);
  }
  return fclose(f) == 0 ? 0 : 1;
}

int main(int argc, char **argv) {
  /* a floor receding to a horizon above the frame's top quarter, the texture 8 times each way */
  static const double screen[8] = {60, 40, 100, 40, 160, 128, 0, 128}, tex_uv[8] = {0, 0, 8, 0, 8, 8, 0, 8};
  aniso_allocator from_arena;
  aniso_mip_level level0;
  aniso_map map;
  aniso_cache cache;
  aniso_texture tex;
  aniso_sampler sampler;
  aniso_result r;
  int y;
  from_arena.alloc = arena_alloc;
  from_arena.free = arena_free;
  from_arena.user = NULL;
  level0.pixels = texels;
  level0.w = level0.h = T;
  level0.stride = 0;
  r = aniso_map_from_quad(&map, screen, tex_uv);
  if (r == ANISO_OK) r = aniso_cache_init_with(&cache, ANISO_CACHE_SEPARABLE, ANISO_FLOAT, &map, W, H, &from_arena);
  if (r == ANISO_OK) /* 1: sRGB */
    r = aniso_texture_view_mips_with(&tex, ANISO_STORAGE_RGB565, &level0, 1, 1, &from_arena);
  if (r != ANISO_OK) {
    fprintf(stderr, "rgb565: %s\n", aniso_result_string(r));
    return 1;
  }
  aniso_sampler_default(&sampler); /* EWA; a view of level 0 alone filters on level 0 */
  for (y = 0; y < H; y++) aniso_shade_span_rgb565(&cache, &tex, &sampler, y, 0, W, frame + W * y, ANISO_RGB565_SRGB);
  printf("rgb565: %d x %d RGB565 frame, %u bytes of the arena used (cache and view), texture read in place\n", W, H,
         (unsigned)arena_used);
  aniso_texture_free(&tex);
  aniso_cache_free(&cache);
  return write_ppm(argc > 1 ? argv[1] : "rgb565.ppm");
}

/* demo.c - what `make demo` runs: the classic demonstration of texture filtering, a
   checkerboard ground plane receding to the horizon, rendered with each of the five
   filters. Writes one PPM per filter and comparison.ppm (every filter side by side,
   with an enlarged crop of the place where they differ most), and prints the time per
   filter and the extra memory of each coefficient method.
   Usage: demo [output folder (default build/demo); it must exist] */
#define _POSIX_C_SOURCE 200809L /* clock_gettime under -std=c99 */
#define ANISO_CACHE_IMPLEMENTATION
#include "aniso_cache.h"
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include "ppm.h"
#include "scene.h"

#define W 640             /* each render */
#define H 360
#define FILTERS 6
#define CROP 80           /* the crop, in render pixels, shown ZOOM times larger */
#define ZOOM 4
#define GAP 4             /* between panels of the comparison */
#define LABEL 22          /* height of the label strip */
#define COL (W / 2)       /* one column of the comparison: the render at half size */
#define CW (GAP + FILTERS * (COL + GAP))
#define CH (GAP + LABEL + H / 2 + GAP + CROP * ZOOM + GAP)

/* ---- a 5 x 7 pixel font, only the letters of the filters' names ---- */
typedef struct glyph { char c; unsigned char rows[7]; } glyph;
static const glyph font[] = {
    {'A', {14, 17, 17, 31, 17, 17, 17}}, {'B', {30, 17, 17, 30, 17, 17, 30}}, {'C', {14, 17, 16, 16, 16, 17, 14}},
    {'E', {31, 16, 16, 30, 16, 16, 31}}, {'F', {31, 16, 16, 30, 16, 16, 16}}, {'I', {14, 4, 4, 4, 4, 4, 14}},
    {'L', {16, 16, 16, 16, 16, 16, 31}}, {'-', {0, 0, 0, 31, 0, 0, 0}},
    {'N', {17, 25, 21, 19, 17, 17, 17}}, {'O', {14, 17, 17, 17, 17, 17, 14}}, {'P', {30, 17, 17, 30, 16, 16, 16}},
    {'R', {30, 17, 17, 30, 20, 18, 17}}, {'S', {15, 16, 16, 14, 1, 1, 30}},   {'T', {31, 4, 4, 4, 4, 4, 4}},
    {'W', {17, 17, 17, 21, 21, 27, 17}}};

static void put(unsigned char *img, int w, int x, int y, const unsigned char rgb[3]) {
  memcpy(img + 3 * ((size_t)y * (size_t)w + (size_t)x), rgb, 3);
}

/* Draws upper-case text (letters of the font, others as blanks) at (x, y), each font
   pixel as a scale x scale square. */
static void draw_text(unsigned char *img, int w, int x, int y, int scale, const char *text, const unsigned char rgb[3]) {
  for (; *text; text++, x += 6 * scale) {
    size_t g;
    int r, c, dy, dx;
    char ch = *text >= 'a' && *text <= 'z' ? (char)(*text - 'a' + 'A') : *text;
    for (g = 0; g < sizeof font / sizeof font[0] && font[g].c != ch; g++) {}
    if (g == sizeof font / sizeof font[0]) continue;
    for (r = 0; r < 7; r++)
      for (c = 0; c < 5; c++)
        if (font[g].rows[r] & (16 >> c))
          for (dy = 0; dy < scale; dy++)
            for (dx = 0; dx < scale; dx++) put(img, w, x + c * scale + dx, y + r * scale + dy, rgb);
  }
}

/* ---- choosing the crop ---- */

static double luma(const unsigned char *p) { return 0.2126 * p[0] + 0.7152 * p[1] + 0.0722 * p[2]; }

/* Sum of squared luma differences of two renders over the CROP x CROP window at (x0, y0). */
static double window_ssd(const unsigned char *a, const unsigned char *b, int x0, int y0) {
  double sum = 0.0;
  int x, y;
  for (y = y0; y < y0 + CROP; y++)
    for (x = x0; x < x0 + CROP; x++) {
      size_t k = 4 * ((size_t)y * W + (size_t)x);
      double d = luma(a + k) - luma(b + k);
      sum += d * d;
    }
  return sum;
}

/* The window near the horizon (in the upper half of the ground) where the filters
   disagree most: where trilinear has blurred to grey and nearest aliases while EWA
   still resolves the pattern. */
static void choose_crop(unsigned char *const renders[FILTERS], int horizon, int *cx, int *cy) {
  double best = -1.0;
  int x, y;
  *cx = 0;
  *cy = horizon;
  for (y = horizon; y + CROP <= H && y <= horizon + (H - horizon) / 2; y += 4)
    for (x = 0; x + CROP <= W; x += 8) {
      double s = window_ssd(renders[ANISO_FILTER_TRILINEAR], renders[ANISO_FILTER_EWA], x, y) +
                 window_ssd(renders[ANISO_FILTER_NEAREST], renders[ANISO_FILTER_EWA], x, y);
      if (s > best) {
        best = s;
        *cx = x;
        *cy = y;
      }
    }
}

/* ---- the comparison image ---- */

static void compose(unsigned char *const renders[FILTERS], int cx, int cy, unsigned char *out) {
  static const unsigned char white[3] = {255, 255, 255}, yellow[3] = {255, 210, 0};
  int f, x, y, k;
  memset(out, 40, (size_t)CW * CH * 3);
  for (f = 0; f < FILTERS; f++) {
    const unsigned char *src = renders[f];
    int left = GAP + f * (COL + GAP), top = GAP + LABEL;
    draw_text(out, CW, left + 4, GAP + 3, 2, scene_filter_name(f), white);
    /* The whole render at half size (2 x 2 box average). */
    for (y = 0; y < H / 2; y++)
      for (x = 0; x < COL; x++) {
        unsigned char rgb[3];
        for (k = 0; k < 3; k++) {
          size_t a = 4 * ((size_t)(2 * y) * W + (size_t)(2 * x)) + (size_t)k;
          rgb[k] = (unsigned char)((src[a] + src[a + 4] + src[a + 4 * W] + src[a + 4 * W + 4] + 2) / 4);
        }
        put(out, CW, left + x, top + y, rgb);
      }
    /* Where the crop comes from. */
    for (k = 0; k < CROP / 2; k++) {
      put(out, CW, left + cx / 2 + k, top + cy / 2, yellow);
      put(out, CW, left + cx / 2 + k, top + (cy + CROP) / 2 - 1, yellow);
      put(out, CW, left + cx / 2, top + cy / 2 + k, yellow);
      put(out, CW, left + (cx + CROP) / 2 - 1, top + cy / 2 + k, yellow);
    }
    /* The crop, each pixel as a ZOOM x ZOOM square so single pixels stay visible. */
    top += H / 2 + GAP;
    for (y = 0; y < CROP * ZOOM; y++)
      for (x = 0; x < CROP * ZOOM; x++)
        put(out, CW, left + x, top + y, src + 4 * ((size_t)(cy + y / ZOOM) * W + (size_t)(cx + x / ZOOM)));
  }
}

int main(int argc, char **argv) {
  const char *dir = argc > 1 ? argv[1] : "build/demo";
  scene_camera cam;
  scene_plane ground;
  aniso_map map;
  aniso_cache cache;
  aniso_texture tex;
  aniso_sampler sampler;
  aniso_result r;
  unsigned char *renders[FILTERS], *comparison;
  char path[1024];
  int f, m, cx, cy, failed = 0;

  /* The scene: a 512 x 512 checkerboard of 8 x 8 squares, turned against the screen. */
  comparison = (unsigned char *)malloc((size_t)CW * CH * 3);
  for (f = 0; f < FILTERS; f++) renders[f] = (unsigned char *)malloc((size_t)W * H * 4);
  for (f = 0; f < FILTERS; f++) failed |= !renders[f];
  if (!comparison || failed) {
    fprintf(stderr, "demo: out of memory\n");
    return 1;
  }
  r = scene_texture(&tex, "checker", 512, 8);
  scene_ground_view(&cam, &ground, W, H);
  scene_plane_map(&cam, &ground, &map);
  if (r == ANISO_OK) r = aniso_cache_init(&cache, ANISO_CACHE_SEPARABLE, ANISO_FLOAT, &map, W, H);
  if (r != ANISO_OK) {
    fprintf(stderr, "demo: %s\n", aniso_result_string(r));
    return 1;
  }

  printf("demo: %dx%d ground plane, 512x512 checkerboard texture, one thread, separable float cache\n", W, H);
  printf("  %-12s %10s\n", "filter", "ms/frame");
  aniso_sampler_default(&sampler);
  sampler.max_anisotropy = 16.0f;
  for (f = 0; f < FILTERS; f++) {
    double best = 1e30;
    int run;
    sampler.filter = (aniso_filter)f;
    for (run = 0; run < 3; run++) { /* best of three, to keep a busy machine's noise out */
      double t0, t1;
      scene_fill(renders[f], W, H, 150, 180, 220);
      t0 = scene_seconds();
      scene_shade_rows(&cache, &tex, &sampler, W, H, 0, 1, renders[f]);
      t1 = scene_seconds();
      if (t1 - t0 < best) best = t1 - t0;
    }
    printf("  %-12s %10.2f\n", scene_filter_name(f), 1000.0 * best);
    snprintf(path, sizeof path, "%s/%s.ppm", dir, scene_filter_name(f));
    if (ppm_write_file(path, W, H, renders[f], 4, 0) != PPM_OK) {
      fprintf(stderr, "demo: cannot write %s\n", path);
      failed = 1;
    }
  }

  printf("\n  the texture with its pyramid: %lu bytes (8-bit source, kept at 16 bits a channel: "
         "aniso_texture_storage_bytes)\n", (unsigned long)aniso_texture_storage_bytes(ANISO_STORAGE_RGBA16, 512, 512));
  printf("  extra memory of each coefficient method, bytes (aniso_cache_bytes)\n");
  printf("  %-25s %12s %12s %12s %12s\n", "method", "640x360 f", "640x360 d", "1920x1080 f", "1920x1080 d");
  for (m = 0; scene_method_name(m); m++)
    printf("  %-25s %12lu %12lu %12lu %12lu\n", scene_method_name(m),
           (unsigned long)aniso_cache_bytes((aniso_method)m, ANISO_FLOAT, W, H),
           (unsigned long)aniso_cache_bytes((aniso_method)m, ANISO_DOUBLE, W, H),
           (unsigned long)aniso_cache_bytes((aniso_method)m, ANISO_FLOAT, 1920, 1080),
           (unsigned long)aniso_cache_bytes((aniso_method)m, ANISO_DOUBLE, 1920, 1080));

  /* The horizon crosses the screen at 30 % of its height (scene_ground_view). */
  choose_crop(renders, (int)(0.3 * H) + 2, &cx, &cy);
  compose(renders, cx, cy, comparison);
  snprintf(path, sizeof path, "%s/comparison.ppm", dir);
  if (ppm_write_file(path, CW, CH, comparison, 3, 0) != PPM_OK) {
    fprintf(stderr, "demo: cannot write %s\n", path);
    failed = 1;
  }
  printf("\n  crop: %dx%d pixels at (%d, %d), shown %d times larger\n", CROP, CROP, cx, cy, ZOOM);

  aniso_cache_free(&cache);
  aniso_texture_free(&tex);
  for (f = 0; f < FILTERS; f++) free(renders[f]);
  free(comparison);
  return failed;
}

/* The reference values of the Cortex-M suite, computed on the host in the double scalar build
   (-DANISO_NO_SIMD) and written as a C header to stdout (make writes it into the build folder;
   it is not committed): what test_embedded.c compares the boards' results with. It runs the
   very functions of scene.h that the board runs. */
#include <stdio.h>
#include <stdlib.h>
#define ANISO_CACHE_IMPLEMENTATION
#include "scene.h"

static void put_bytes(const unsigned char *b, int n) {
  int k;
  for (k = 0; k < n; k++) printf("%d,%s", b[k], k % 32 == 31 ? "\n" : "");
}
/* Hexadecimal float literals (C99): exactly the host's values. */
static void put_floats(const float *f, int n) {
  int k;
  for (k = 0; k < n; k++) printf("%af,%s", (double)f[k], k % 8 == 7 ? "\n" : "");
}

int main(void) {
  static unsigned char checker[SCENE_TEX * SCENE_TEX * 4], row[SCENE_W * 4];
  static float frow[SCENE_W * 4];
  aniso_texture tex[SCENE_TEX_KINDS];
  aniso_map map;
  aniso_cache cache;
  aniso_ellipse e[SCENE_W];
  int k, f, y, x, call;
  scene_checker(checker);
  if (aniso_map_from_quad(&map, scene_screen, scene_tex_uv) != ANISO_OK ||
      aniso_cache_init(&cache, ANISO_CACHE_SEPARABLE, ANISO_FLOAT, &map, SCENE_W, SCENE_H) != ANISO_OK) {
    fprintf(stderr, "gen_ref: the check frame's map or cache failed\n");
    return 1;
  }
  for (k = 0; k < SCENE_TEX_KINDS; k++)
    if (scene_texture_init(&tex[k], k, checker) != ANISO_OK) {
      fprintf(stderr, "gen_ref: texture kind %d failed\n", k);
      return 1;
    }
  printf("/* Written by tests/embedded/gen_ref.c (host, %s build): do not edit. */\n", aniso_simd_name());
  printf("#define REF_CASES %d\n", SCENE_CASES);
  printf("static const unsigned char ref_rgba8[%d] = {\n", SCENE_CASES * SCENE_H * SCENE_W * 4);
  for (k = 0; k < SCENE_CASES; k++)
    for (y = 0; y < SCENE_H; y++) {
      scene_shade_row(&scene_cases[k], &cache, &tex[scene_cases[k].texture], y, row);
      put_bytes(row, SCENE_W * 4);
    }
  printf("};\n");
  /* [call][filter][row][pixel * 4]: the float span over every row, the sample calls over
     scene_sample_row's rows. */
  printf("static const float ref_span[%d] = {\n", SCENE_FILTERS * SCENE_H * SCENE_W * 4);
  for (f = 0; f < SCENE_FILTERS; f++)
    for (y = 0; y < SCENE_H; y++) {
      scene_float_row(0, (aniso_filter)f, &map, &cache, &tex[0], y, frow);
      put_floats(frow, SCENE_W * 4);
    }
  printf("};\n");
  printf("static const float ref_sample[%d] = {\n", 2 * SCENE_FILTERS * SCENE_SAMPLE_ROWS * SCENE_W * 4);
  for (call = 1; call < SCENE_FLOAT_CALLS; call++)
    for (f = 0; f < SCENE_FILTERS; f++)
      for (y = 0; y < SCENE_SAMPLE_ROWS; y++) {
        scene_float_row(call, (aniso_filter)f, &map, &cache, &tex[0], scene_sample_row[y], frow);
        put_floats(frow, SCENE_W * 4);
      }
  printf("};\n");
  printf("static const float ref_ellipse[%d] = {\n", SCENE_H * SCENE_W * 4);
  for (y = 0; y < SCENE_H; y++) {
    aniso_cache_ellipse_span(&cache, y, 0, SCENE_W, e);
    for (x = 0; x < SCENE_W; x++) {
      float q[4];
      q[0] = e[x].A, q[1] = e[x].B, q[2] = e[x].C, q[3] = e[x].F;
      put_floats(q, 4);
    }
  }
  printf("};\n");
  for (k = 0; k < SCENE_TEX_KINDS; k++) aniso_texture_free(&tex[k]);
  aniso_cache_free(&cache);
  return 0;
}

/* The software double calls of each per-pixel call (issue 19, item 1), on the Cortex-M boards:
   linked with double_wrap.c and -Wl,--wrap for every routine of double_routines.h, so each
   call of one is counted. For a float cache it reports, per filter, the calls per pixel of
   aniso_shade_span, aniso_shade_span_rgba8, aniso_shade_span_rgb565, aniso_sample_n,
   aniso_sample, and of the ellipse queries aniso_cache_ellipse_span and aniso_cache_ellipse,
   over three rows of the measurement frame (near the horizon, the middle, the bottom), with an
   RGBA16 texture and with an RGB565 view.
   Where the header announces its float-only per-pixel path (it defines ANISO_FLOAT_ONLY_ACTIVE:
   M-profile ARM without a double FPU, or ANISO_FLOAT_ONLY), each of those counts must be 0 and
   is a check; elsewhere the counts are printed and the line says they were not checked.
   A program of its own: the wrappers' few instructions a call would inflate test_embedded's
   instruction counts. Prints "test_doubles_m4: N passed, M failed" (or _m7). */
#include <stdio.h>
#include "scene.h"
#include "double_wrap.h"
#include "../test.h"

#ifndef EMB_BOARD
#define EMB_BOARD "m4"
#endif

#define ROWS 3
static const int rows[ROWS] = {16, 64, 120};
#define PIXELS (ROWS * MEASURE_W)

enum { SPAN, SPAN_RGBA8, SPAN_RGB565, SAMPLE_N, SAMPLE, ELLIPSE_SPAN, ELLIPSE, CALLS };
static const char *const call_name[CALLS] = {"aniso_shade_span", "aniso_shade_span_rgba8", "aniso_shade_span_rgb565",
                                             "aniso_sample_n", "aniso_sample", "aniso_cache_ellipse_span",
                                             "aniso_cache_ellipse"};

static float u[ROWS][MEASURE_W], v[ROWS][MEASURE_W];
static aniso_ellipse e[ROWS][MEASURE_W];
static float out[MEASURE_W * 4];
static unsigned char out8[MEASURE_W * 4];
static unsigned short out565[MEASURE_W];

/* Runs one call kind over the rows with filter f; returns the double calls it made. */
static unsigned long count(int call, aniso_filter f, const aniso_cache *cache, const aniso_texture *tex) {
  scene_case c = {ANISO_FILTER_NEAREST, ANISO_WRAP_REPEAT, ANISO_WRAP_REPEAT, 0, 0};
  aniso_sampler s;
  aniso_ellipse one[MEASURE_W];
  int r, x;
  c.filter = f;
  scene_sampler(&s, &c);
  emb_double_reset();
  for (r = 0; r < ROWS; r++) switch (call) {
    case SPAN: aniso_shade_span(cache, tex, &s, rows[r], 0, MEASURE_W, out); break;
    case SPAN_RGBA8: aniso_shade_span_rgba8(cache, tex, &s, rows[r], 0, MEASURE_W, out8, 1); break;
    case SPAN_RGB565:
      aniso_shade_span_rgb565(cache, tex, &s, rows[r], 0, MEASURE_W, out565, ANISO_RGB565_SRGB | ANISO_RGB565_SWAP);
      break;
    case SAMPLE_N: aniso_sample_n(tex, &s, MEASURE_W, u[r], v[r], e[r], out); break;
    case SAMPLE:
      for (x = 0; x < MEASURE_W; x++) aniso_sample(tex, &s, u[r][x], v[r][x], &e[r][x], out + 4 * x);
      break;
    case ELLIPSE_SPAN: aniso_cache_ellipse_span(cache, rows[r], 0, MEASURE_W, one); break;
    default:
      for (x = 0; x < MEASURE_W; x++) aniso_cache_ellipse(cache, x, rows[r], &one[x]);
      break;
    }
  return emb_double_total();
}

int main(void) {
  static unsigned char checker[SCENE_TEX * SCENE_TEX * 4];
  aniso_texture tex, view;
  aniso_map map;
  aniso_cache cache;
  int call, f, r, x, k, which;
  unsigned long most = 0;
  volatile double a = 1.5, b = 2.5, product;

  /* The wrappers are in place: one double multiplication in C is one __aeabi_dmul call
     without double hardware, none with it. */
  emb_double_reset();
  product = a * b;
  (void)product;
#if defined(__ARM_FP) && (__ARM_FP & 8)
  CHECK_MSG(emb_double_count(EMB_DOUBLE_ID___aeabi_dmul) == 0, "a double multiply called __aeabi_dmul on a double FPU");
#else
  CHECK_MSG(emb_double_count(EMB_DOUBLE_ID___aeabi_dmul) == 1, "one double multiply: %lu __aeabi_dmul calls counted",
            emb_double_count(EMB_DOUBLE_ID___aeabi_dmul));
#endif

  scene_checker(checker);
  CHECK(aniso_texture_init_rgba8(&tex, checker, SCENE_TEX, SCENE_TEX, 0, 1) == ANISO_OK);
  CHECK(aniso_map_from_quad(&map, measure_screen, scene_tex_uv) == ANISO_OK);
  CHECK(aniso_cache_init(&cache, ANISO_CACHE_SEPARABLE, ANISO_FLOAT, &map, MEASURE_W, MEASURE_H) == ANISO_OK);
  for (r = 0; r < ROWS; r++) { /* the sample calls' inputs, made before any count */
    aniso_cache_ellipse_span(&cache, rows[r], 0, MEASURE_W, e[r]);
    for (x = 0; x < MEASURE_W; x++) {
      double du = 0, dv = 0;
      aniso_map_uv(&map, x + 0.5, rows[r] + 0.5, &du, &dv);
      u[r][x] = (float)du, v[r][x] = (float)dv;
    }
  }

  CHECK(scene_texture_init(&view, SCENE_TEX_RGB565_VIEW, checker) == ANISO_OK);
  for (which = 0; which < 2; which++) { /* an RGBA16 texture, then an RGB565 view */
  const aniso_texture *t = which ? &view : &tex;
  printf("software double calls per pixel (__aeabi_d* and double libm), float separable cache, rows 16, 64 and 120\n"
         "of the 160 x 128 frame (%d pixels), %s, %s:\n", PIXELS,
         EMB_BOARD[1] == '4' ? "Cortex-M4F (mps2-an386)" : "Cortex-M7 with a double FPU (mps2-an500)",
         which ? "an RGB565 view (aniso_texture_view_mips_with)" : "an RGBA16 texture (aniso_texture_init_rgba8)");
  printf("| %-24s |", "call");
  for (f = 0; f < SCENE_FILTERS; f++) printf(" %11s |", scene_filter_name((aniso_filter)f));
  printf("\n|--------------------------|");
  for (f = 0; f < SCENE_FILTERS; f++) printf("-------------|");
  printf("\n");
  for (call = 0; call < CALLS; call++) {
    printf("| %-24s |", call_name[call]);
    for (f = 0; f < SCENE_FILTERS; f++) {
      unsigned long n = count(call, (aniso_filter)f, &cache, t);
      if (n > most) most = n;
      printf(" %11.1f |", (double)n / PIXELS);
#ifdef ANISO_FLOAT_ONLY_ACTIVE
      CHECK_MSG(n == 0, "float-only mode: %s, %s made %lu software double calls", call_name[call],
                scene_filter_name((aniso_filter)f), n);
#endif
    }
    printf("\n");
  }
  }
  aniso_texture_free(&view);
  /* Which routines one call uses: the sRGB bytes span, nearest. */
  count(SPAN_RGBA8, ANISO_FILTER_NEAREST, &cache, &tex);
  printf("aniso_shade_span_rgba8, nearest, per pixel:");
  for (k = 0; k < EMB_DOUBLE_COUNT; k++)
    if (emb_double_count(k)) printf(" %s %.1f", emb_double_name[k], (double)emb_double_count(k) / PIXELS);
  printf("%s\n", emb_double_total() ? "" : " none");

#ifdef ANISO_FLOAT_ONLY_ACTIVE
  printf("float-only mode active: every count above must be 0 (%s)\n", most ? "FAILED" : "checked, passed");
#else
  printf("not checked: float-only not active (the header does not define ANISO_FLOAT_ONLY_ACTIVE; largest count "
         "%lu)\n", most);
#endif
  aniso_cache_free(&cache);
  aniso_texture_free(&tex);
  return test_summary("test_doubles_" EMB_BOARD);
}

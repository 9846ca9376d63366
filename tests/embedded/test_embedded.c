/* The Cortex-M suite's main program (issue 19, item 4), run under QEMU on the Cortex-M4F board
   (mps2-an386, single-precision FPU) and the Cortex-M7 board (mps2-an500, double FPU), RAM
   limited to 192 KB by link.ld. It prints "test_embedded_m4: N passed, M failed" (or _m7) for
   tests/run.sh, after:
   1. the SysTick calibration (instructions per tick under -icount shift=0);
   2. the checks: every case of scene.h (every filter; RGBA8 out, sRGB and linear; every wrap
      mode) and the float calls (aniso_shade_span, aniso_sample_n, aniso_sample) and the
      ellipses, each compared with the reference the host computed in the double scalar build
      (ref.h, written by gen_ref.c), within the tolerances below;
   3. the measurement of issue 19's "Why": instructions per pixel per filter for the 160 x 128
      frame, and what the texture, the cache build and a per-frame update cost;
   4. the stack a span call keeps, measured by painting it.
   Counting the software double calls needs the routines wrapped at link time: test_doubles.c
   does that, in its own program, so that the wrappers do not slow the measurement here. */
#include <stdio.h>
#include <stdlib.h>
#include <stdint.h>
#include <math.h>
#include "scene.h"
#include "board.h"
#include "ref.h"
#include "../test.h"

#ifndef EMB_BOARD
#define EMB_BOARD "m4"
#endif

/* Tolerances against the host's double scalar build. Today both run the same double code and
   agree to the last bit but for libm's last digits; a float-only per-pixel path (issue 19,
   item 1) will differ slightly, most near the horizon, where NEAREST's texel can flip. So a
   pixel matches when every channel is within the tolerance, and a case passes when at most
   EMB_MISMATCH_PERCENT of its pixels do not. */
#define EMB_BYTE_TOL 2          /* RGBA8 bytes, per channel */
#define EMB_RGB565_TOL 1        /* RGB565 channels, in their own 5- or 6-bit units */
#define EMB_FLOAT_TOL 0.004f    /* linear floats (about one 8-bit step) */
#define EMB_ELLIPSE_TOL 1e-4f   /* the header's ACCURACY measure for a float cache */
#define EMB_MISMATCH_PERCENT 2  /* of the pixels compared */

/* One comparison's tally: pixels compared, those beyond the tolerance, the largest
   difference and where it is. */
typedef struct tally {
  int pixels, beyond, worst_x, worst_y;
  float worst;
} tally;

static void tally_pixel(tally *t, float diff, float tol, int x, int y) {
  t->pixels++;
  if (diff > tol) t->beyond++;
  if (diff > t->worst) t->worst = diff, t->worst_x = x, t->worst_y = y;
}

static void tally_check(const tally *t, const char *what, const char *unit) {
  CHECK_MSG(t->beyond * 100 <= t->pixels * EMB_MISMATCH_PERCENT, "%s %d of %d pixels beyond the tolerance", what,
            t->beyond, t->pixels);
  printf("  %-44s largest difference %.3g%s at (%d, %d), %d of %d pixels beyond\n", what, (double)t->worst, unit,
         t->worst_x, t->worst_y, t->beyond, t->pixels);
}

static float max_abs_diff(const float *a, const float *b, int n) {
  float m = 0;
  int k;
  for (k = 0; k < n; k++) {
    float d = fabsf(a[k] - b[k]);
    if (!(d <= m)) m = d; /* NaN counts as the largest */
  }
  return m;
}

/* ---- 1. calibration ------------------------------------------------------------------------ */

static uint32_t instructions_per_tick = 40;

/* 10 million rounds of a 3-instruction loop, as ../shared's cal.c: 30,000,000 instructions. */
static void calibrate(void) {
  uint64_t t0, t1;
  t0 = emb_ticks();
  /* movw/movt rather than ldr r1, =10000000, whose literal pool may land out of reach */
  __asm volatile("mov r0, #0\n movw r1, #:lower16:10000000\n movt r1, #:upper16:10000000\n"
                 "1: adds r0, r0, #1\n cmp r0, r1\n bne 1b" ::: "r0", "r1", "cc");
  t1 = emb_ticks();
  printf("calibration: %lu SysTick ticks for 30,000,000 instructions", (unsigned long)(t1 - t0));
  CHECK_MSG(t1 - t0 >= 749000 && t1 - t0 <= 751000, "SysTick: expected 750,000 ticks under -icount shift=0");
  if (t1 > t0) instructions_per_tick = (uint32_t)((30000000u + (t1 - t0) / 2) / (t1 - t0));
  printf(": %lu instructions a tick\n", (unsigned long)instructions_per_tick);
}

static uint64_t instructions_since(uint64_t t0) { return (emb_ticks() - t0) * instructions_per_tick; }

/* ---- 2. checks against the host ---------------------------------------------------------- */

static void check_cases(const aniso_cache *cache, const aniso_texture *tex) {
  static unsigned char row[SCENE_W * 4];
  int k, x, y, ch;
  printf("checks against the host's double scalar build (tolerance: %d per byte, %d per RGB565 channel, at most "
         "%d %% of the pixels beyond):\n",
         EMB_BYTE_TOL, EMB_RGB565_TOL, EMB_MISMATCH_PERCENT);
  CHECK_MSG(REF_CASES == SCENE_CASES, "ref.h has %d cases, scene.h %d: rebuild ref.h", REF_CASES, SCENE_CASES);
  for (k = 0; k < SCENE_CASES && k < REF_CASES; k++) {
    const scene_case *c = &scene_cases[k];
    int tol = c->out >= SCENE_OUT_RGB565_SRGB ? EMB_RGB565_TOL : EMB_BYTE_TOL;
    char what[96];
    tally t = {0, 0, 0, 0, 0};
    for (y = 0; y < SCENE_H; y++) {
      const unsigned char *ref = ref_rgba8 + ((size_t)k * SCENE_H + (size_t)y) * SCENE_W * 4;
      scene_shade_row(c, cache, &tex[c->texture], y, row);
      for (x = 0; x < SCENE_W; x++) {
        int d = 0;
        for (ch = 0; ch < 4; ch++) d = abs(row[4 * x + ch] - ref[4 * x + ch]) > d ? abs(row[4 * x + ch] - ref[4 * x + ch]) : d;
        tally_pixel(&t, (float)d, (float)tol, x, y);
      }
    }
    snprintf(what, sizeof what, "%s, %s, %s/%s%s%s:", scene_filter_name(c->filter), scene_out_name(c->out),
             scene_wrap_name(c->wrap_u), scene_wrap_name(c->wrap_v), c->texture ? ", " : "",
             c->texture ? scene_texture_name(c->texture) : "");
    tally_check(&t, what, "");
  }
}

static void check_float_calls(const aniso_map *map, const aniso_cache *cache, const aniso_texture *tex) {
  static float row[SCENE_W * 4];
  int call, f, r, x;
  for (call = 0; call < SCENE_FLOAT_CALLS; call++)
    for (f = 0; f < SCENE_FILTERS; f++) {
      char what[96];
      tally t = {0, 0, 0, 0, 0};
      int rows = call == 0 ? SCENE_H : SCENE_SAMPLE_ROWS;
      for (r = 0; r < rows; r++) {
        int y = call == 0 ? r : scene_sample_row[r];
        const float *ref = call == 0 ? ref_span + ((size_t)f * SCENE_H + (size_t)r) * SCENE_W * 4
                                     : ref_sample + (((size_t)(call - 1) * SCENE_FILTERS + (size_t)f) * SCENE_SAMPLE_ROWS +
                                                     (size_t)r) * SCENE_W * 4;
        scene_float_row(call, (aniso_filter)f, map, cache, tex, y, row);
        for (x = 0; x < SCENE_W; x++) tally_pixel(&t, max_abs_diff(row + 4 * x, ref + 4 * x, 4), EMB_FLOAT_TOL, x, y);
      }
      snprintf(what, sizeof what, "%s, %s, linear floats:", scene_float_call_name[call], scene_filter_name((aniso_filter)f));
      tally_check(&t, what, "");
    }
}

/* The ellipses, by the header's ACCURACY measure against the host's: |dA|, |dB|, |dC| over
   |A| + |C|, |dF| over ((|A| + |C|) / 2)^2; a pixel valid on one side only counts as beyond. */
static void check_ellipses(const aniso_cache *cache) {
  tally t = {0, 0, 0, 0, 0};
  aniso_ellipse e[SCENE_W], one;
  int x, y, same = 1;
  for (y = 0; y < SCENE_H; y++) {
    aniso_cache_ellipse_span(cache, y, 0, SCENE_W, e);
    for (x = 0; x < SCENE_W; x++) {
      const float *r = ref_ellipse + ((size_t)y * SCENE_W + (size_t)x) * 4;
      float s = fabsf(r[0]) + fabsf(r[2]), d;
      aniso_cache_ellipse(cache, x, y, &one);
      same &= one.A == e[x].A && one.B == e[x].B && one.C == e[x].C && one.F == e[x].F;
      if ((r[3] > 0) != (e[x].F > 0)) d = 1;
      else if (!(r[3] > 0)) d = 0;
      else {
        d = fmaxf(fmaxf(fabsf(e[x].A - r[0]), fabsf(e[x].B - r[1])), fabsf(e[x].C - r[2])) / s;
        d = fmaxf(d, fabsf(e[x].F - r[3]) / (0.25f * s * s));
      }
      tally_pixel(&t, d, EMB_ELLIPSE_TOL, x, y);
    }
  }
  tally_check(&t, "aniso_cache_ellipse_span:", " (relative)");
  CHECK_MSG(same, "aniso_cache_ellipse differs from aniso_cache_ellipse_span");
}

/* ---- 3. the measurement of issue 19 ------------------------------------------------------ */

/* One aniso_cache_update, its instructions and what it rebuilt. */
static void timed_update(aniso_cache *cache, const aniso_map *map, const char *what) {
  int rows, columns;
  size_t pixels;
  uint64_t t0 = emb_ticks(), n;
  CHECK(aniso_cache_update(cache, map, MEASURE_W, MEASURE_H) == ANISO_OK);
  n = instructions_since(t0);
  aniso_cache_last_rebuild_counts(cache, &rows, &columns, &pixels);
  printf("  %-52s %10lu (%d rows, %d columns rebuilt)\n", what, (unsigned long)n, rows, columns);
}

/* One table: each filter's frame, one span call per row into out (SCENE_OUT_*), wraps u and v,
   in issue 19's order of filters. */
static void measure_table(const aniso_cache *cache, const aniso_texture *tex, int drawn, int out, aniso_wrap wrap_u,
                          aniso_wrap wrap_v, const char *what) {
  static const int order[SCENE_FILTERS] = {ANISO_FILTER_NEAREST, ANISO_FILTER_BILINEAR, ANISO_FILTER_TRILINEAR,
                                           ANISO_FILTER_ANISOTROPIC, ANISO_FILTER_EWA_FAST, ANISO_FILTER_EWA};
  static unsigned char row[MEASURE_W * 4];
  const long frame = MEASURE_W * MEASURE_H;
  aniso_sampler s;
  uint64_t t0, n;
  int f, y;
  int repeat = wrap_u == ANISO_WRAP_REPEAT && wrap_v == ANISO_WRAP_REPEAT;
  printf("%s, %s out%s:\n", what, scene_out_name(out), repeat ? "" : ", wraps below");
  if (!repeat) printf("  (wrap %s across, %s down)\n", scene_wrap_name(wrap_u), scene_wrap_name(wrap_v));
  printf("| filter      | per frame pixel | per drawn pixel | frame, instructions |\n");
  printf("|-------------|-----------------|-----------------|---------------------|\n");
  for (f = 0; f < SCENE_FILTERS; f++) {
    scene_case c = {ANISO_FILTER_NEAREST, ANISO_WRAP_REPEAT, ANISO_WRAP_REPEAT, 0, 0};
    c.filter = (aniso_filter)order[f];
    c.wrap_u = wrap_u;
    c.wrap_v = wrap_v;
    scene_sampler(&s, &c);
    t0 = emb_ticks();
    for (y = 0; y < MEASURE_H; y++) switch (out) {
      case SCENE_OUT_RGBA8_SRGB: aniso_shade_span_rgba8(cache, tex, &s, y, 0, MEASURE_W, row, 1); break;
#ifdef ANISO_RGB565_SRGB
      case SCENE_OUT_RGB565_SRGB:
      case SCENE_OUT_RGB565_LINEAR:
        aniso_shade_span_rgb565(cache, tex, &s, y, 0, MEASURE_W, (unsigned short *)(void *)row,
                                out == SCENE_OUT_RGB565_SRGB ? ANISO_RGB565_SRGB : 0);
        break;
#endif
      default: break;
      }
    n = instructions_since(t0);
    printf("| %-11s | %15lu | %15lu | %19lu |\n", scene_filter_name(c.filter), (unsigned long)((n + frame / 2) / frame),
           (unsigned long)(drawn ? (n + (uint64_t)drawn / 2) / (uint64_t)drawn : 0), (unsigned long)n);
  }
}

/* What main's texture builds cost, instructions, and the memory each keeps. */
static uint64_t texture_cost[SCENE_TEX_KINDS];
static size_t texture_bytes[SCENE_TEX_KINDS];
static const char *const texture_built[] = {"aniso_texture_init_rgba8, 64 x 64 sRGB, pyramid:",
#ifdef ANISO_RGB565_SRGB
                                            "aniso_texture_init_mips_as_with, RGBA8, pyramid:",
                                            "aniso_texture_init_mips_as_with, RGB565, pyramid:",
                                            "aniso_texture_view_mips_with, RGB565, level 0 in place:",
                                            "aniso_texture_init_mips_as_with, RGB565 linear, pyramid:",
#endif
                                            NULL};

static void measure(const aniso_texture tex[SCENE_TEX_KINDS]) {
  static const double moved[8] = {58, 42, 102, 42, 160, 128, 0, 128}; /* the camera moved a little */
  aniso_map map, next;
  aniso_cache cache;
  aniso_ellipse e[MEASURE_W];
  uint64_t t0, n;
  int x, y, k, drawn = 0;

  CHECK(aniso_map_from_quad(&map, measure_screen, scene_tex_uv) == ANISO_OK);
  CHECK(aniso_map_from_quad(&next, moved, scene_tex_uv) == ANISO_OK);
  printf("\nset-up, instructions:\n");
  for (k = 0; k < SCENE_TEX_KINDS; k++) /* built by main, before the checks: all of them at once fill the RAM */
    printf("  %-52s %10lu (%lu bytes)\n", texture_built[k], (unsigned long)texture_cost[k], (unsigned long)texture_bytes[k]);
  t0 = emb_ticks();
  CHECK(aniso_cache_init(&cache, ANISO_CACHE_SEPARABLE, ANISO_FLOAT, &map, MEASURE_W, MEASURE_H) == ANISO_OK);
  n = instructions_since(t0);
  printf("  %-52s %10lu (%lu bytes)\n", "aniso_cache_init, separable float, 160 x 128:", (unsigned long)n,
         (unsigned long)aniso_cache_bytes(ANISO_CACHE_SEPARABLE, ANISO_FLOAT, MEASURE_W, MEASURE_H));
  timed_update(&cache, &next, "aniso_cache_update to a moved camera (per frame):");
  aniso_map_scroll(&next, 0.125, 0);
  timed_update(&cache, &next, "aniso_cache_update to a scrolled texture:");
  aniso_cache_free(&cache);

  /* The measured frame's cache, built outside the count. */
  CHECK(aniso_cache_init(&cache, ANISO_CACHE_SEPARABLE, ANISO_FLOAT, &map, MEASURE_W, MEASURE_H) == ANISO_OK);
  for (y = 0; y < MEASURE_H; y++) {
    aniso_cache_ellipse_span(&cache, y, 0, MEASURE_W, e);
    for (x = 0; x < MEASURE_W; x++) drawn += e[x].F > 0;
  }
  printf("\ninstructions per pixel, %s: 160 x 128 frame (%d pixels in front of the horizon), float separable cache,\n"
         "64 x 64 sRGB checker, one span call per row\n",
         EMB_BOARD[1] == '4' ? "Cortex-M4F (mps2-an386)" : "Cortex-M7 with a double FPU (mps2-an500)", drawn);
  measure_table(&cache, &tex[SCENE_TEX_RGBA16], drawn, SCENE_OUT_RGBA8_SRGB, ANISO_WRAP_REPEAT, ANISO_WRAP_REPEAT,
                "RGBA16 texture (aniso_texture_init_rgba8)");
#ifdef ANISO_RGB565_SRGB
  measure_table(&cache, &tex[SCENE_TEX_RGB565_VIEW], drawn, SCENE_OUT_RGBA8_SRGB, ANISO_WRAP_REPEAT, ANISO_WRAP_REPEAT,
                "RGB565 view (aniso_texture_view_mips_with)");
  measure_table(&cache, &tex[SCENE_TEX_RGBA16], drawn, SCENE_OUT_RGB565_SRGB, ANISO_WRAP_REPEAT, ANISO_WRAP_REPEAT,
                "RGBA16 texture");
  measure_table(&cache, &tex[SCENE_TEX_RGB565_VIEW], drawn, SCENE_OUT_RGB565_SRGB, ANISO_WRAP_REPEAT, ANISO_WRAP_REPEAT,
                "RGB565 view");
  measure_table(&cache, &tex[SCENE_TEX_RGB565_LINEAR], drawn, SCENE_OUT_RGB565_LINEAR, ANISO_WRAP_REPEAT,
                ANISO_WRAP_REPEAT, "TGX's setting (issue 25): RGB565 texels, linear (aniso_texture_init_mips_as_with)");
#endif
  {
    /* issue 25's 48 x 40 texture: no power of two, mirrored across and clamped down */
    static unsigned char small[48 * 40 * 4];
    aniso_texture odd;
    scene_checker_of(small, 48, 40);
    CHECK(aniso_texture_init_rgba8(&odd, small, 48, 40, 0, 1) == ANISO_OK);
    measure_table(&cache, &odd, drawn, SCENE_OUT_RGBA8_SRGB, ANISO_WRAP_MIRROR, ANISO_WRAP_CLAMP,
                  "a 48 x 40 RGBA16 texture (aniso_texture_init_rgba8)");
    aniso_texture_free(&odd);
  }
  aniso_cache_free(&cache);
}

/* ---- 4. the stack of a span call ---------------------------------------------------------- */

extern void *_sbrk(ptrdiff_t increment); /* newlib's: the heap's end with 0 */
#define EMB_PAINT 0xC5A3C5A3u
static uint32_t *paint_low;

/* Paints the free RAM between the heap's end and this function's own frame. */
static __attribute__((noinline)) void paint_stack(void) {
  uint32_t sp, *p;
  __asm volatile("mov %0, sp" : "=r"(sp));
  paint_low = (uint32_t *)(((uintptr_t)_sbrk(0) + 256u) & ~(uintptr_t)3);
  for (p = paint_low; p < (uint32_t *)(uintptr_t)(sp - 64u); p++) *p = EMB_PAINT;
}

/* The bytes below sp that the call wrote: from sp down to the lowest unpainted word. */
static uint32_t stack_used(uint32_t sp) {
  const uint32_t *p = paint_low;
  while (*p == EMB_PAINT) p++;
  return sp - (uint32_t)(uintptr_t)p;
}

static void measure_stack(const aniso_texture *tex) {
  static unsigned char row[MEASURE_W * 4];
  static float frow[MEASURE_W * 4];
  aniso_map map;
  aniso_cache cache, deep; /* deep: the double per-pixel method, the longest ellipse calls under a span */
  aniso_sampler s;
  uint32_t sp, most8 = 0, mostf = 0, most_deep = 0;
  int f;
  CHECK(aniso_map_from_quad(&map, measure_screen, scene_tex_uv) == ANISO_OK);
  CHECK(aniso_cache_init(&cache, ANISO_CACHE_SEPARABLE, ANISO_FLOAT, &map, MEASURE_W, MEASURE_H) == ANISO_OK);
  CHECK(aniso_cache_init(&deep, ANISO_ACCELERATED, ANISO_DOUBLE, &map, MEASURE_W, MEASURE_H) == ANISO_OK);
  printf("\nstack of one span call (160 pixels of row 64, painted; interrupts off meanwhile), bytes:\n");
  printf("| filter      | aniso_shade_span_rgba8 | aniso_shade_span |\n");
  printf("|-------------|------------------------|------------------|\n");
  for (f = 0; f < SCENE_FILTERS; f++) {
    uint32_t used8, usedf;
    scene_case c = {ANISO_FILTER_NEAREST, ANISO_WRAP_REPEAT, ANISO_WRAP_REPEAT, 0, 0};
    c.filter = (aniso_filter)f;
    scene_sampler(&s, &c);
    __asm volatile("cpsid i" ::: "memory"); /* SysTick's exception frame would land on the stack too */
    paint_stack();
    __asm volatile("mov %0, sp" : "=r"(sp));
    aniso_shade_span_rgba8(&cache, tex, &s, 64, 0, MEASURE_W, row, 1);
    used8 = stack_used(sp);
    paint_stack();
    __asm volatile("mov %0, sp" : "=r"(sp));
    aniso_shade_span(&cache, tex, &s, 64, 0, MEASURE_W, frow);
    usedf = stack_used(sp);
    paint_stack();
    __asm volatile("mov %0, sp" : "=r"(sp));
    aniso_shade_span_rgba8(&deep, tex, &s, 64, 0, MEASURE_W, row, 1);
    if (stack_used(sp) > most_deep) most_deep = stack_used(sp);
    __asm volatile("cpsie i" ::: "memory");
    printf("| %-11s | %22lu | %16lu |\n", scene_filter_name(c.filter), (unsigned long)used8, (unsigned long)usedf);
    if (used8 > most8) most8 = used8;
    if (usedf > mostf) mostf = usedf;
  }
  printf("stack: at most %lu bytes (aniso_shade_span_rgba8), %lu (aniso_shade_span), %lu (rgba8, ANISO_ACCELERATED in "
         "double)\n", (unsigned long)most8, (unsigned long)mostf, (unsigned long)most_deep);
  if (most_deep > most8) most8 = most_deep;
#if defined(ANISO_FLOAT_ONLY_ACTIVE) /* the header's FLOAT-ONLY bound */
  CHECK_MSG(most8 <= 4096 && mostf <= 4096, "a float-only span call keeps %lu bytes of stack, the header says under 4 KB",
            (unsigned long)(most8 > mostf ? most8 : mostf));
#endif
  aniso_cache_free(&deep);
  aniso_cache_free(&cache);
}

int main(void) {
  static unsigned char checker[SCENE_TEX * SCENE_TEX * 4];
  aniso_texture tex[SCENE_TEX_KINDS];
  aniso_map map;
  aniso_cache cache;
  int k;
  emb_ticks_start();
  printf("test_embedded_%s: aniso_cache %s, %s build, float-only per-pixel path: %s\n", EMB_BOARD,
         ANISO_CACHE_VERSION_STRING, aniso_simd_name(),
#ifdef ANISO_FLOAT_ONLY_ACTIVE
         "active"
#else
         "not active"
#endif
  );
  calibrate();
  scene_checker(checker);
  for (k = 0; k < SCENE_TEX_KINDS; k++) {
    uint64_t t0 = emb_ticks();
    CHECK_MSG(scene_texture_init(&tex[k], k, checker) == ANISO_OK, "texture kind %d", k);
    texture_cost[k] = instructions_since(t0);
    texture_bytes[k] = tex[k].bytes;
  }
  CHECK(aniso_map_from_quad(&map, scene_screen, scene_tex_uv) == ANISO_OK);
  CHECK(aniso_cache_init(&cache, ANISO_CACHE_SEPARABLE, ANISO_FLOAT, &map, SCENE_W, SCENE_H) == ANISO_OK);
  check_cases(&cache, tex);
  check_float_calls(&map, &cache, &tex[0]);
  check_ellipses(&cache);
  aniso_cache_free(&cache);
  measure(tex);
  measure_stack(&tex[0]);
  for (k = 0; k < SCENE_TEX_KINDS; k++) aniso_texture_free(&tex[k]);
  return test_summary("test_embedded_" EMB_BOARD);
}

/* The scenes of the Cortex-M suite, shared by the host program that computes the reference
   values (gen_ref.c, the double scalar build on the host) and the programs that run on the
   boards (test_embedded.c, test_doubles.c). Both sides call the same functions below, so a
   case's reference is, by construction, what the board computes in the host's arithmetic.

   Two frames, one map shape:
   - the measurement frame of issue 19: 160 x 128 pixels, aniso_map_from_quad of the screen
     points {60,40, 100,40, 160,128, 0,128} to the texture points {0,0, 8,0, 8,8, 0,8} (a floor
     receding to a horizon near row 11, the texture repeated 8 times each way);
   - the check frame: the same quad a quarter the size each way (40 x 32), small enough that
     every case's reference fits in the board's flash and the suite runs in seconds, and still
     reaching from the horizon (row 3) to magnification at the bottom.
   The texture: 64 x 64 sRGB bytes, a checker of 8 x 8-texel squares, amber (230, 200, 40) and
   blue (40, 60, 160), opaque, made by aniso_texture_init_rgba8 (sRGB decoded, RGBA16 storage).

   Adding a case (a storage format, an output format) is a line in scene_cases[] and, for a new
   kind, a branch in scene_texture_init or scene_shade_row: gen_ref.c writes its reference and
   test_embedded.c compares it without further change. */
#ifndef EMB_SCENE_H
#define EMB_SCENE_H
#include <string.h>
#include "aniso_cache.h"

/* Each program uses a part of what follows: no warning for the rest. */
#if defined(__GNUC__) || defined(__clang__)
#define SCENE_FN static __attribute__((unused))
#else
#define SCENE_FN static
#endif

#define SCENE_TEX   64  /* the checker's side in texels */
#define SCENE_W     40  /* the check frame */
#define SCENE_H     32
#define MEASURE_W  160  /* the measurement frame */
#define MEASURE_H  128

static const double scene_tex_uv[8] = {0, 0, 8, 0, 8, 8, 0, 8};
static const double measure_screen[8] = {60, 40, 100, 40, 160, 128, 0, 128};
static const double scene_screen[8] = {15, 10, 25, 10, 40, 32, 0, 32};

/* A w x h checker of 8 x 8-texel squares, RGBA8 sRGB bytes, row after row. */
SCENE_FN void scene_checker_of(unsigned char *rgba, int w, int h) {
  static const unsigned char colour[2][4] = {{230, 200, 40, 255}, {40, 60, 160, 255}};
  int i, j;
  for (j = 0; j < h; j++)
    for (i = 0; i < w; i++) memcpy(rgba + 4 * (j * w + i), colour[((i >> 3) ^ (j >> 3)) & 1], 4);
}
/* The scene's checker: SCENE_TEX x SCENE_TEX. */
SCENE_FN void scene_checker(unsigned char *rgba) { scene_checker_of(rgba, SCENE_TEX, SCENE_TEX); }

/* How a case keeps its texture: today RGBA16 (aniso_texture_init_rgba8); with the compact and
   in-place storages of issue 19 (items 2 and 3; the header then defines ANISO_RGB565_SRGB) also
   RGBA8 and RGB565 copies with their pyramids (aniso_texture_init_mips_as_with) and a view of an
   RGB565 level 0 left where it is (aniso_texture_view_mips_with). */
enum {
  SCENE_TEX_RGBA16,
#ifdef ANISO_RGB565_SRGB
  SCENE_TEX_RGBA8, SCENE_TEX_RGB565, SCENE_TEX_RGB565_VIEW,
  SCENE_TEX_RGB565_LINEAR, /* TGX's setting (issue 25): RGB565 texels taken as linear, with the library's pyramid */
#endif
  SCENE_TEX_KINDS
};
/* What a case writes: RGBA8 with sRGB or linear colour; RGB565 once the header has it (sRGB, swapped, linear). */
enum {
  SCENE_OUT_RGBA8_SRGB, SCENE_OUT_RGBA8_LINEAR, SCENE_OUT_RGB565_SRGB, SCENE_OUT_RGB565_SRGB_SWAP, SCENE_OUT_RGB565_LINEAR
};

typedef struct scene_case {
  aniso_filter filter;
  aniso_wrap wrap_u, wrap_v;
  int out;       /* SCENE_OUT_* */
  int texture;   /* SCENE_TEX_* */
} scene_case;

#define SCENE_EACH_FILTER(wrap_u, wrap_v, out, texture)                                               \
  {ANISO_FILTER_NEAREST, wrap_u, wrap_v, out, texture}, {ANISO_FILTER_BILINEAR, wrap_u, wrap_v, out, texture}, \
  {ANISO_FILTER_TRILINEAR, wrap_u, wrap_v, out, texture},                                                      \
  {ANISO_FILTER_ANISOTROPIC, wrap_u, wrap_v, out, texture},                                                    \
  {ANISO_FILTER_EWA_FAST, wrap_u, wrap_v, out, texture}, {ANISO_FILTER_EWA, wrap_u, wrap_v, out, texture},

/* Every filter with sRGB and linear bytes out, and every wrap mode (and a mixed pair). */
static const scene_case scene_cases[] = {
  SCENE_EACH_FILTER(ANISO_WRAP_REPEAT, ANISO_WRAP_REPEAT, SCENE_OUT_RGBA8_SRGB, SCENE_TEX_RGBA16)
  SCENE_EACH_FILTER(ANISO_WRAP_REPEAT, ANISO_WRAP_REPEAT, SCENE_OUT_RGBA8_LINEAR, SCENE_TEX_RGBA16)
  SCENE_EACH_FILTER(ANISO_WRAP_CLAMP, ANISO_WRAP_CLAMP, SCENE_OUT_RGBA8_SRGB, SCENE_TEX_RGBA16)
  SCENE_EACH_FILTER(ANISO_WRAP_MIRROR, ANISO_WRAP_MIRROR, SCENE_OUT_RGBA8_SRGB, SCENE_TEX_RGBA16)
  SCENE_EACH_FILTER(ANISO_WRAP_BORDER, ANISO_WRAP_BORDER, SCENE_OUT_RGBA8_SRGB, SCENE_TEX_RGBA16)
  SCENE_EACH_FILTER(ANISO_WRAP_MIRROR, ANISO_WRAP_CLAMP, SCENE_OUT_RGBA8_LINEAR, SCENE_TEX_RGBA16)
#ifdef ANISO_RGB565_SRGB /* defined by the header once aniso_shade_span_rgb565 exists (issue 19, item 3) */
  SCENE_EACH_FILTER(ANISO_WRAP_REPEAT, ANISO_WRAP_REPEAT, SCENE_OUT_RGB565_SRGB, SCENE_TEX_RGBA16)
  SCENE_EACH_FILTER(ANISO_WRAP_REPEAT, ANISO_WRAP_REPEAT, SCENE_OUT_RGB565_SRGB_SWAP, SCENE_TEX_RGBA16)
  SCENE_EACH_FILTER(ANISO_WRAP_REPEAT, ANISO_WRAP_REPEAT, SCENE_OUT_RGBA8_SRGB, SCENE_TEX_RGBA8)
  SCENE_EACH_FILTER(ANISO_WRAP_REPEAT, ANISO_WRAP_REPEAT, SCENE_OUT_RGBA8_SRGB, SCENE_TEX_RGB565)
  SCENE_EACH_FILTER(ANISO_WRAP_REPEAT, ANISO_WRAP_REPEAT, SCENE_OUT_RGBA8_SRGB, SCENE_TEX_RGB565_VIEW)
  SCENE_EACH_FILTER(ANISO_WRAP_MIRROR, ANISO_WRAP_CLAMP, SCENE_OUT_RGB565_SRGB, SCENE_TEX_RGB565_VIEW)
  SCENE_EACH_FILTER(ANISO_WRAP_REPEAT, ANISO_WRAP_REPEAT, SCENE_OUT_RGB565_LINEAR, SCENE_TEX_RGB565_LINEAR)
#endif
};
#define SCENE_CASES ((int)(sizeof scene_cases / sizeof scene_cases[0]))
#define SCENE_FILTERS 6

SCENE_FN const char *scene_filter_name(aniso_filter f) {
  static const char *const name[SCENE_FILTERS] = {"nearest", "bilinear", "trilinear", "anisotropic", "EWA", "EWA_FAST"};
  return (unsigned)f < SCENE_FILTERS ? name[f] : "?"; /* unsigned: enums are short on arm-none-eabi */
}
SCENE_FN const char *scene_wrap_name(aniso_wrap w) {
  static const char *const name[4] = {"repeat", "clamp", "mirror", "border"};
  return (unsigned)w < 4 ? name[w] : "?";
}
SCENE_FN const char *scene_texture_name(int kind) {
  static const char *const name[5] = {"RGBA16", "RGBA8", "RGB565", "RGB565 view", "RGB565 linear"};
  return (unsigned)kind < 5 ? name[kind] : "?";
}
SCENE_FN const char *scene_out_name(int out) {
  static const char *const name[5] = {"rgba8 sRGB", "rgba8 linear", "rgb565 sRGB", "rgb565 sRGB swapped",
                                      "rgb565 linear"};
  return (unsigned)out < 5 ? name[out] : "?";
}

/* aniso_sampler_default with the case's filter and wraps; a visible border colour. */
SCENE_FN void scene_sampler(aniso_sampler *s, const scene_case *c) {
  aniso_sampler_default(s);
  s->filter = c->filter;
  s->wrap_u = c->wrap_u;
  s->wrap_v = c->wrap_v;
  s->border[0] = 0.2f;
  s->border[1] = 0.5f;
  s->border[2] = 0.8f;
  s->border[3] = 1.0f;
}

#ifdef ANISO_RGB565_SRGB
/* The checker as RGB565 values (sRGB-encoded channels rounded to 5, 6, 5 bits): what a view
   reads in place, so it must outlive the texture (static). */
static unsigned short scene_rgb565[SCENE_TEX * SCENE_TEX];
#endif

/* The texture of a kind from the checker (rgba, scene_checker's bytes); ANISO_OK or the error. */
SCENE_FN aniso_result scene_texture_init(aniso_texture *t, int kind, const unsigned char *rgba) {
#ifdef ANISO_RGB565_SRGB
  aniso_mip_level level0;
  int k;
  for (k = 0; k < SCENE_TEX * SCENE_TEX; k++)
    scene_rgb565[k] = (unsigned short)(((rgba[4 * k] * 31 + 127) / 255) << 11 | ((rgba[4 * k + 1] * 63 + 127) / 255) << 5 |
                                       (rgba[4 * k + 2] * 31 + 127) / 255);
  level0.w = level0.h = SCENE_TEX;
  level0.stride = 0;
  level0.pixels = kind == SCENE_TEX_RGBA8 ? (const void *)rgba : (const void *)scene_rgb565;
#endif
  switch (kind) {
  case SCENE_TEX_RGBA16: return aniso_texture_init_rgba8(t, rgba, SCENE_TEX, SCENE_TEX, 0, 1);
#ifdef ANISO_RGB565_SRGB
  case SCENE_TEX_RGBA8: return aniso_texture_init_mips_as_with(t, ANISO_STORAGE_RGBA8, &level0, 1, 1, NULL);
  case SCENE_TEX_RGB565: return aniso_texture_init_mips_as_with(t, ANISO_STORAGE_RGB565, &level0, 1, 1, NULL);
  case SCENE_TEX_RGB565_VIEW: return aniso_texture_view_mips_with(t, ANISO_STORAGE_RGB565, &level0, 1, 1, NULL);
  case SCENE_TEX_RGB565_LINEAR: return aniso_texture_init_mips_as_with(t, ANISO_STORAGE_RGB565, &level0, 1, 0, NULL);
#endif
  default: return ANISO_ERROR_BAD_ENUM;
  }
}

/* Each pixel of a case's row is compared as 4 bytes: RGBA8 as written; an RGB565 value as its
   channels (5, 6, 5 bits, in the unswapped order) and 255. Pixels the span leaves untouched
   (no footprint) keep the fill, 7. */
#define SCENE_FILL 7
SCENE_FN void scene_shade_row(const scene_case *c, const aniso_cache *cache, const aniso_texture *t, int y,
                            unsigned char out[SCENE_W * 4]) {
  aniso_sampler s;
  scene_sampler(&s, c);
  memset(out, SCENE_FILL, SCENE_W * 4);
  switch (c->out) {
  case SCENE_OUT_RGBA8_SRGB: aniso_shade_span_rgba8(cache, t, &s, y, 0, SCENE_W, out, 1); break;
  case SCENE_OUT_RGBA8_LINEAR: aniso_shade_span_rgba8(cache, t, &s, y, 0, SCENE_W, out, 0); break;
#ifdef ANISO_RGB565_SRGB
  case SCENE_OUT_RGB565_SRGB:
  case SCENE_OUT_RGB565_SRGB_SWAP:
  case SCENE_OUT_RGB565_LINEAR: {
    unsigned short px[SCENE_W];
    int x, swap = c->out == SCENE_OUT_RGB565_SRGB_SWAP;
    memset(px, 0, sizeof px);
    aniso_shade_span_rgb565(cache, t, &s, y, 0, SCENE_W, px,
                            (c->out == SCENE_OUT_RGB565_LINEAR ? 0 : ANISO_RGB565_SRGB) |
                                (swap ? ANISO_RGB565_SWAP : 0));
    for (x = 0; x < SCENE_W; x++) {
      unsigned v = swap ? (unsigned)((px[x] >> 8) | ((px[x] & 0xFFu) << 8)) : px[x];
      out[4 * x] = (unsigned char)(v >> 11);
      out[4 * x + 1] = (unsigned char)((v >> 5) & 63u);
      out[4 * x + 2] = (unsigned char)(v & 31u);
      out[4 * x + 3] = 255;
    }
    break;
  }
#endif
  default: break;
  }
}

/* The rows whose pixels aniso_sample and aniso_sample_n are given (u, v and the ellipse of each
   pixel of the check frame's cache): near the horizon, mid-way, near the bottom. */
#define SCENE_SAMPLE_ROWS 4
static const int scene_sample_row[SCENE_SAMPLE_ROWS] = {4, 10, 20, 31};

/* The (u, v) of row y's pixel centres (0 where the map has none) and their ellipses. */
SCENE_FN void scene_pixel_inputs(const aniso_map *map, const aniso_cache *cache, int y, float u[SCENE_W],
                               float v[SCENE_W], aniso_ellipse e[SCENE_W]) {
  int x;
  aniso_cache_ellipse_span(cache, y, 0, SCENE_W, e);
  for (x = 0; x < SCENE_W; x++) {
    double du = 0, dv = 0;
    aniso_map_uv(map, x + 0.5, y + 0.5, &du, &dv);
    u[x] = (float)du;
    v[x] = (float)dv;
  }
}

/* The float calls of filter f (repeat both ways) on the check frame: aniso_shade_span of row y,
   and aniso_sample_n and aniso_sample given scene_pixel_inputs of row y. Each fills its output
   with -1 first (pixels without a footprint keep it, but aniso_sample writes zeros there). */
SCENE_FN void scene_float_row(int call, aniso_filter f, const aniso_map *map, const aniso_cache *cache,
                            const aniso_texture *t, int y, float out[SCENE_W * 4]) {
  scene_case c = {ANISO_FILTER_NEAREST, ANISO_WRAP_REPEAT, ANISO_WRAP_REPEAT, 0, 0};
  aniso_sampler s;
  float u[SCENE_W], v[SCENE_W];
  aniso_ellipse e[SCENE_W];
  int k;
  c.filter = f;
  scene_sampler(&s, &c);
  for (k = 0; k < SCENE_W * 4; k++) out[k] = -1.0f;
  if (call == 0) {
    aniso_shade_span(cache, t, &s, y, 0, SCENE_W, out);
    return;
  }
  scene_pixel_inputs(map, cache, y, u, v, e);
  if (call == 1) aniso_sample_n(t, &s, SCENE_W, u, v, e, out);
  else
    for (k = 0; k < SCENE_W; k++) aniso_sample(t, &s, u[k], v[k], &e[k], out + 4 * k);
}
#define SCENE_FLOAT_CALLS 3
SCENE_FN const char *const scene_float_call_name[SCENE_FLOAT_CALLS] = {"aniso_shade_span", "aniso_sample_n",
                                                                     "aniso_sample"};
#endif

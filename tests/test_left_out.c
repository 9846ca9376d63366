/* Filters left out at compile time (issue 25): this file leaves out TRILINEAR, ANISOTROPIC
   and EWA and keeps EWA_FAST. A sampler asking for a left-out filter gets the next kept
   one in EWA, EWA_FAST, ANISOTROPIC, TRILINEAR, BILINEAR: here EWA gives EWA_FAST's
   values, TRILINEAR and ANISOTROPIC BILINEAR's, bit for bit, through the spans and
   aniso_sample alike (an unknown filter, EWA's stand-in, too); the kept filters still
   filter (EWA_FAST differs from BILINEAR where the floor is minified). */
#define ANISO_NO_TRILINEAR
#define ANISO_NO_ANISOTROPIC
#define ANISO_NO_EWA
#include <string.h>
#define ANISO_CACHE_IMPLEMENTATION
#include "aniso_cache.h"
#include "test.h"
#include "left_out_unit.h"
#define TEST_RANDOM_SEED 0x1ef70u
#include "test_random.h"

enum { W = 80, H = 60 };

static void shade(const aniso_cache *c, const aniso_texture *t, int filter, float *out) {
  aniso_sampler s;
  int y;
  aniso_sampler_default(&s);
  s.filter = (aniso_filter)filter;
  s.wrap_v = ANISO_WRAP_MIRROR;
  for (y = 0; y < W * H * 4; y++) out[y] = -7.0f;
  for (y = 0; y < H; y++) aniso_shade_span(c, t, &s, y, 0, W, out + 4 * W * y);
}

int main(void) {
  static const double screen[8] = {30, 12, 50, 12, 80, 60, 0, 60}, uv[8] = {0, 0, 4, 0, 4, 6, 0, 6};
  static float as[W * H * 4], want[W * H * 4];
  static const int left_out[3][2] = {{ANISO_FILTER_TRILINEAR, ANISO_FILTER_BILINEAR},
                                     {ANISO_FILTER_ANISOTROPIC, ANISO_FILTER_BILINEAR},
                                     {ANISO_FILTER_EWA, ANISO_FILTER_EWA_FAST}};
  float *px = random_pixels(32, 32, 0.0, 1.0), one[4], two[4];
  aniso_texture t;
  aniso_map map;
  aniso_cache cache;
  aniso_sampler s;
  aniso_ellipse e;
  int k, differs = 0;
  CHECK(aniso_texture_init_rgba32f(&t, px, 32, 32, 0) == ANISO_OK);
  CHECK(aniso_map_from_quad(&map, screen, uv) == ANISO_OK);
  CHECK(aniso_cache_init(&cache, ANISO_CACHE_SEPARABLE, ANISO_FLOAT, &map, W, H) == ANISO_OK);
  for (k = 0; k < 3; k++) {
    shade(&cache, &t, left_out[k][0], as);
    shade(&cache, &t, left_out[k][1], want);
    CHECK_MSG(memcmp(as, want, sizeof as) == 0, "filter %d is not filter %d", left_out[k][0], left_out[k][1]);
  }
  shade(&cache, &t, 99, as); /* unknown: EWA, left out: EWA_FAST */
  CHECK(memcmp(as, want, sizeof as) == 0);
  shade(&cache, &t, ANISO_FILTER_BILINEAR, as);
  for (k = 0; k < W * H * 4; k++) differs += as[k] != want[k];
  CHECK_MSG(differs > W * H, "EWA_FAST, kept, differs from BILINEAR at %d channels only", differs);
  aniso_cache_ellipse(&cache, 40, 20, &e);
  aniso_sampler_default(&s); /* EWA */
  aniso_sample(&t, &s, 0.3f, 0.7f, &e, one);
  s.filter = ANISO_FILTER_EWA_FAST;
  aniso_sample(&t, &s, 0.3f, 0.7f, &e, two);
  CHECK(memcmp(one, two, sizeof one) == 0);
  /* what a left-out build keeps gives the values of the build with every filter: this
     file's NEAREST, BILINEAR and EWA_FAST, and a NEAREST and BILINEAR build's
     (tests/left_out_unit.c) with each mag filter, through spans, bytes and aniso_sample */
  {
    static const int kept[3] = {ANISO_FILTER_NEAREST, ANISO_FILTER_BILINEAR, ANISO_FILTER_EWA_FAST};
    static float all[W * H * 4], cheap[W * H * 4], all_at[W * 4], cheap_at[W * 4];
    static unsigned char all_8[W * H * 4], cheap_8[W * H * 4];
    left_out_how how;
    how.mag = 0;
    how.row = 20;
    for (k = 0; k < 3; k++) {
      how.filter = kept[k];
      CHECK(render_all(px, 32, 32, screen, uv, W, H, &how, all, all_8, all_at));
      shade(&cache, &t, kept[k], as);
      CHECK_MSG(memcmp(as, all, sizeof as) == 0, "kept filter %d differs from the build with every filter", kept[k]);
    }
    for (k = 0; k < 2 * 3 * 2; k++) { /* filter, mag filter, uv: the test's, and one magnified (8 texels across) */
      static const double near_uv[8] = {0, 0, 0.25, 0, 0.25, 0.375, 0, 0.375};
      const double *to = k % 2 ? near_uv : uv;
      how.filter = kept[k / 6];
      how.mag = k / 2 % 3;
      for (how.row = 10; how.row < H; how.row += 40) { /* a row far off, one near */
        CHECK(render_all(px, 32, 32, screen, to, W, H, &how, all, all_8, all_at));
        CHECK(render_cheap(px, 32, 32, screen, to, W, H, &how, cheap, cheap_8, cheap_at));
        CHECK_MSG(memcmp(all, cheap, sizeof all) == 0 && memcmp(all_8, cheap_8, sizeof all_8) == 0 &&
                      memcmp(all_at, cheap_at, sizeof all_at) == 0,
                  "NEAREST and BILINEAR only: filter %d, mag %d, uv %d, row %d differ", how.filter, how.mag, k % 2,
                  how.row);
        CHECK(all_at[4 * (W / 2) + 3] > 0.0f); /* sampled (the random alpha is positive) */
      }
      if (k % 2 && how.mag == (how.filter == ANISO_FILTER_NEAREST ? 2 : 1)) { /* the mag filter used: other values */
        memcpy(cheap, all, sizeof all);
        how.mag = 0;
        CHECK(render_all(px, 32, 32, screen, to, W, H, &how, all, all_8, all_at));
        CHECK_MSG(memcmp(all, cheap, sizeof all) != 0, "filter %d: the mag filter changed nothing", how.filter);
      }
    }
  }
  aniso_cache_free(&cache);
  aniso_texture_free(&t);
  free(px);
  return test_summary("test_left_out");
}

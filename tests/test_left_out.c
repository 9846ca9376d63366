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
  aniso_cache_free(&cache);
  aniso_texture_free(&t);
  free(px);
  return test_summary("test_left_out");
}

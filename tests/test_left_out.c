/* Filters left out at compile time (issue 25): this file leaves out TRILINEAR, ANISOTROPIC
   and EWA and keeps EWA_FAST. A sampler asking for a left-out filter gets the next kept
   one in EWA, EWA_FAST, ANISOTROPIC, TRILINEAR, BILINEAR: here EWA gives EWA_FAST's
   values, TRILINEAR and ANISOTROPIC BILINEAR's, bit for bit, through the spans and
   aniso_sample alike (an unknown filter, EWA's stand-in, too); the kept filters still
   filter (EWA_FAST differs from BILINEAR where the floor is minified).
   Methods, the double caches and the pyramid builder left out: this file leaves out the two
   methods without memory, tests/left_out_unit.c's lean build every method but ANISO_ACCELERATED,
   the double caches and the pyramid builder. A left-out method or precision is refused (ANISO_ERROR_UNSUPPORTED,
   the cache untouched; aniso_cache_bytes 0; aniso_choose_method picks among the kept ones), a
   texture keeps the levels it is given, and what is kept gives the full build's values. */
#define ANISO_NO_TRILINEAR
#define ANISO_NO_ANISOTROPIC
#define ANISO_NO_EWA
#define ANISO_NO_CLASSIC
#define ANISO_NO_ACCELERATED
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
  CHECK(aniso_cache_init(&cache, ANISO_ACCELERATED, ANISO_FLOAT, &map, W, H) == ANISO_ERROR_UNSUPPORTED);
  CHECK(aniso_cache_init(&cache, ANISO_CLASSIC, ANISO_FLOAT, &map, W, H) == ANISO_ERROR_UNSUPPORTED);
  /* no method without memory: none fits a budget of 0, and a bad size has no answer either */
  CHECK(aniso_choose_method(W, H, ANISO_FLOAT, 0, ANISO_CHOOSE_ESTIMATE) == ANISO_METHOD_COUNT);
  CHECK(aniso_choose_method(0, H, ANISO_FLOAT, 1u << 20, ANISO_CHOOSE_ESTIMATE) == ANISO_METHOD_COUNT);
  CHECK(aniso_choose_method(W, H, ANISO_FLOAT, 1u << 20, ANISO_CHOOSE_MEASURE) >= ANISO_CACHE_ELLIPSE);
  CHECK(aniso_cache_init(&cache, aniso_choose_method(W, H, ANISO_FLOAT, 0, ANISO_CHOOSE_ESTIMATE), ANISO_FLOAT, &map,
                         W, H) == ANISO_ERROR_BAD_ENUM);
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
    how.method = ANISO_CACHE_SEPARABLE;
    how.row = 20;
    for (k = 0; k < 3; k++) {
      how.filter = kept[k];
      CHECK(render_all(px, 32, 32, screen, uv, W, H, &how, all, all_8, all_at));
      shade(&cache, &t, kept[k], as);
      CHECK_MSG(memcmp(as, all, sizeof as) == 0, "kept filter %d differs from the build with every filter", kept[k]);
    }
    for (k = 0; k < 2 * 3 * 2; k++) { /* filter, mag filter, uv: the test's, and one magnified (8 texels across) */
      how.method = ANISO_CACHE_SEPARABLE;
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
      how.method = ANISO_ACCELERATED; /* the lean build's one method, and its one-level texture */
      CHECK(render_all(px, 32, 32, screen, to, W, H, &how, all, all_8, all_at));
      CHECK(render_lean(px, 32, 32, screen, to, W, H, &how, cheap, cheap_8, cheap_at));
      CHECK_MSG(memcmp(all, cheap, sizeof all) == 0 && memcmp(all_8, cheap_8, sizeof all_8) == 0 &&
                    memcmp(all_at, cheap_at, sizeof all_at) == 0,
                "the lean build: filter %d, mag %d, uv %d differ", how.filter, how.mag, k % 2);
      if (k % 2 && how.mag == (how.filter == ANISO_FILTER_NEAREST ? 2 : 1)) { /* the mag filter used: other values */
        memcpy(cheap, all, sizeof all);
        how.mag = 0;
        CHECK(render_all(px, 32, 32, screen, to, W, H, &how, all, all_8, all_at));
        CHECK_MSG(memcmp(all, cheap, sizeof all) != 0, "filter %d: the mag filter changed nothing", how.filter);
      }
    }
  }
  { /* the calls the lean build leaves out */
    left_out_probe all, lean;
    int m, p;
    size_t texels = 0, tw = LEFT_OUT_PROBE_W, th = LEFT_OUT_PROBE_H;
    probe_all(&all);
    probe_lean(&lean);
    for (m = 0; m < ANISO_METHOD_COUNT; m++)
      for (p = 0; p < 2; p++) {
        int kept = m == ANISO_ACCELERATED && p == ANISO_FLOAT;
        CHECK_MSG(all.init[m][p] == ANISO_OK, "method %d, precision %d: %d in the full build", m, p, all.init[m][p]);
        CHECK_MSG(lean.init[m][p] == (kept ? ANISO_OK : ANISO_ERROR_UNSUPPORTED), "method %d, precision %d: %d", m,
                  p, lean.init[m][p]);
        CHECK_MSG(lean.cache_bytes[m][p] == 0, "method %d, precision %d: %d bytes", m, p, (int)lean.cache_bytes[m][p]);
        CHECK((all.cache_bytes[m][p] > 0) == (m >= ANISO_CACHE_ELLIPSE)); /* the memoryless methods: 0 */
      }
    CHECK(all.untouched && lean.untouched);
    CHECK(lean.chosen[0] == ANISO_ACCELERATED && lean.chosen[1] == ANISO_ACCELERATED);
    CHECK(lean.chosen[2] == ANISO_ACCELERATED); /* a precision left out: as one out of range */
    CHECK(all.chosen[0] == ANISO_ACCELERATED && all.chosen[1] == ANISO_CACHE_SEPARABLE &&
          all.chosen[2] == ANISO_CACHE_SEPARABLE); /* the model's fastest in 1 MB */
    for (;;) { /* the pyramid's texels */
      texels += tw * th;
      if (tw == 1 && th == 1) break;
      tw = tw > 1 ? tw / 2 : 1;
      th = th > 1 ? th / 2 : 1;
    }
    CHECK(all.levels == 5 && all.chain_levels == 5 && lean.levels == 1 && lean.chain_levels == 2);
    CHECK(all.texture_bytes == all.storage_bytes && lean.texture_bytes == lean.storage_bytes);
    CHECK_MSG(all.storage_bytes - lean.storage_bytes == 8 * (texels - LEFT_OUT_PROBE_W * LEFT_OUT_PROBE_H),
              "%d bytes with the pyramid, %d without", (int)all.storage_bytes, (int)lean.storage_bytes);
  }
  aniso_cache_free(&cache);
  aniso_texture_free(&t);
  free(px);
  return test_summary("test_left_out");
}

/* Allocation-failure injection: every function that allocates (cache init, init_rect,
   update with a new size, texture init) is run once per allocation it makes, with that
   allocation failing. Each must return ANISO_ERROR_OUT_OF_MEMORY, leak nothing and
   leave its object byte for byte as it was, answering queries exactly as before. */
#include <stdlib.h>
#include <string.h>

#include "alloc_hook.h"
#define ANISO_CACHE_IMPLEMENTATION
#include "aniso_cache.h"
#include "test.h"
#include "mip_chain.h"

/* One operation under test, on the object it may change. */
typedef struct op {
  const char *name;
  aniso_cache *cache;      /* the cache it works on, or NULL */
  aniso_texture *texture;  /* the texture it works on, or NULL */
  aniso_result (*run)(struct op *);
  aniso_method method;
  aniso_precision precision;
  const aniso_map *map;
  int x0, y0, w, h;        /* init_rect's rectangle, update's new size, the texture's size */
  int srgb, as_float, mips; /* mips: the caller's chain (every level read from the same texels) */
} op;

static aniso_result run_init(op *o) {
  return aniso_cache_init(o->cache, o->method, o->precision, o->map, o->w, o->h);
}
static aniso_result run_init_rect(op *o) {
  return aniso_cache_init_rect(o->cache, o->method, o->precision, o->map, o->x0, o->y0, o->w, o->h);
}
static aniso_result run_update(op *o) { return aniso_cache_update(o->cache, o->map, o->w, o->h); }

static unsigned char texels[64 * 64 * 4];
static float texels_f[64 * 64 * 4];
static aniso_result run_texture(op *o) {
  if (o->mips) {
    aniso_mip_level chain[16];
    int n = test_mip_chain_sizes(chain, 16, o->w, o->h, o->as_float ? (const void *)texels_f : (const void *)texels);
    if (o->as_float) return aniso_texture_init_rgba32f_mips_with(o->texture, chain, n, NULL);
    return aniso_texture_init_rgba8_mips_with(o->texture, chain, n, o->srgb, NULL);
  }
  if (o->as_float) return aniso_texture_init_rgba32f(o->texture, texels_f, o->w, o->h, 0);
  return aniso_texture_init_rgba8(o->texture, texels, o->w, o->h, 0, o->srgb);
}

/* Everything a cache answers, every row of its rectangle and a margin, in both
   precisions: what "answers exactly as before" compares. */
#define MAX_ANSWER (40 * 24 * 2 * (int)sizeof(aniso_ellipse_d))
static size_t cache_answers(const aniso_cache *c, unsigned char *out) {
  size_t at = 0;
  int y;
  for (y = -2; y < 22; y++) {
    aniso_cache_ellipse_span(c, y, -3, 40, (aniso_ellipse *)(out + at));
    at += 40 * sizeof(aniso_ellipse);
    aniso_cache_ellipse_span_d(c, y, -3, 40, (aniso_ellipse_d *)(out + at));
    at += 40 * sizeof(aniso_ellipse_d);
  }
  return at;
}

/* A texture answers through a few samples of every filter. */
static size_t texture_answers(const aniso_texture *t, unsigned char *out) {
  aniso_sampler s;
  aniso_ellipse e = {900.0f, 300.0f, 400.0f, 2.0f};
  float *px = (float *)out;
  int f, k;
  aniso_sampler_default(&s);
  for (f = ANISO_FILTER_NEAREST; f <= ANISO_FILTER_EWA_FAST; f++)
    for (k = 0; k < 4; k++) {
      s.filter = (aniso_filter)f;
      aniso_sample(t, &s, 0.1f + 0.23f * (float)k, 0.7f - 0.11f * (float)k, &e, px);
      px += 4;
    }
  return (size_t)((unsigned char *)px - out);
}

static size_t answers(const op *o, unsigned char *out) {
  return o->cache ? cache_answers(o->cache, out) : texture_answers(o->texture, out);
}

/* Fails allocation k = 1, 2, ... of the operation until it makes fewer than k; each
   failure must change nothing. Then the operation succeeds. Returns how many
   allocations it made; the object then holds the result. */
static int inject(op *o) {
  static unsigned char before[MAX_ANSWER], after[MAX_ANSWER];
  unsigned char snapshot[sizeof(aniso_cache) > sizeof(aniso_texture) ? sizeof(aniso_cache) : sizeof(aniso_texture)];
  size_t object_size = o->cache ? sizeof(*o->cache) : sizeof(*o->texture);
  void *object = o->cache ? (void *)o->cache : (void *)o->texture;
  int k;
  for (k = 1;; k++) {
    size_t n_before = answers(o, before), n_after;
    int live = alloc_live;
    aniso_result r;
    memcpy(snapshot, object, object_size);
    alloc_calls = 0;
    alloc_fail_at = k;
    r = o->run(o);
    alloc_fail_at = 0;
    if (alloc_calls < k) { /* made fewer than k: nothing failed */
      CHECK_MSG(r == ANISO_OK, "%s: %s without a failed allocation", o->name, aniso_result_string(r));
      return k - 1;
    }
    CHECK_MSG(r == ANISO_ERROR_OUT_OF_MEMORY, "%s, allocation %d failing: %s", o->name, k, aniso_result_string(r));
    CHECK_MSG(alloc_live == live, "%s, allocation %d failing: %d blocks leaked", o->name, k, alloc_live - live);
    CHECK_MSG(memcmp(snapshot, object, object_size) == 0, "%s, allocation %d failing: the object changed", o->name, k);
    n_after = answers(o, after);
    CHECK_MSG(n_before == n_after && memcmp(before, after, n_before) == 0,
              "%s, allocation %d failing: the answers changed", o->name, k);
  }
}

static aniso_map test_map(double tilt) {
  aniso_map m;
  m.a = 0.011; m.b = 0.002 + tilt; m.c = 0.1;
  m.d = -0.003; m.e = 0.013; m.f = 0.2;
  m.g = 0.0004; m.h = 0.021 + tilt; m.i = 0.9;
  return m;
}

static void test_caches(void) {
  aniso_map m1 = test_map(0.0), m2 = test_map(0.003);
  int method, precision;
  for (method = 0; method < ANISO_METHOD_COUNT; method++)
    for (precision = 0; precision < 2; precision++) {
      aniso_cache c;
      op o;
      int keeps = aniso_cache_bytes((aniso_method)method, (aniso_precision)precision, 1, 1) > 0, made;
      memset(&o, 0, sizeof(o));
      o.cache = &c;
      o.method = (aniso_method)method;
      o.precision = (aniso_precision)precision;
      o.map = &m1;

      /* init into a struct full of garbage (a new cache): it must stay garbage on failure */
      memset(&c, 0xa5, sizeof(c));
      o.name = "init";
      o.run = run_init;
      o.w = 33;
      o.h = 19;
      made = inject(&o);
      CHECK_MSG(made == keeps, "init of method %d made %d allocations", method, made);
      aniso_cache_free(&c);

      memset(&c, 0x5a, sizeof(c));
      o.name = "init_rect";
      o.run = run_init_rect;
      o.x0 = -5;
      o.y0 = 2;
      o.w = 30;
      o.h = 17;
      made = inject(&o);
      CHECK_MSG(made == keeps, "init_rect of method %d made %d allocations", method, made);

      /* updates that resize (grow, shrink, both), some with a new map; and one that
         keeps the size, which allocates nothing */
      {
        static const int sizes[][2] = {{34, 18}, {7, 5}, {40, 3}, {2, 20}, {2, 20}};
        int s;
        o.name = "update";
        o.run = run_update;
        for (s = 0; s < 5; s++) {
          o.w = sizes[s][0];
          o.h = sizes[s][1];
          o.map = s % 2 ? &m2 : &m1;
          made = inject(&o);
          CHECK_MSG(made == (s < 4 ? keeps : 0), "update %d of method %d made %d allocations", s, method, made);
        }
      }
      aniso_cache_free(&c);
      CHECK_MSG(alloc_live == 0, "method %d: %d blocks live after free", method, alloc_live);
    }
}

static void test_textures(void) {
  static const int sizes[][2] = {{1, 1}, {5, 3}, {64, 64}, {1, 37}};
  int s, k, kind;
  for (k = 0; k < 64 * 64 * 4; k++) {
    texels[k] = (unsigned char)(k * 37 + k / 256);
    texels_f[k] = (float)texels[k] / 255.0f;
  }
  for (s = 0; s < 4; s++)
    for (kind = 0; kind < 5; kind++) { /* rgba8 linear, sRGB, rgba32f; the caller's chain of both */
      aniso_texture t;
      op o;
      int made;
      memset(&o, 0, sizeof(o));
      memset(&t, 0xa5, sizeof(t));
      o.name = kind == 4 ? "texture_init_rgba32f_mips" : kind == 3 ? "texture_init_rgba8_mips"
             : kind == 2 ? "texture_init_rgba32f" : "texture_init_rgba8";
      o.texture = &t;
      o.run = run_texture;
      o.w = sizes[s][0];
      o.h = sizes[s][1];
      o.srgb = kind == 1 || kind == 3;
      o.as_float = kind == 2 || kind == 4;
      o.mips = kind >= 3;
      made = inject(&o);
      CHECK_MSG(made == 1, "%s %dx%d made %d allocations", o.name, o.w, o.h, made);
      aniso_texture_free(&t);
      CHECK_MSG(alloc_live == 0, "%s: %d blocks live after free", o.name, alloc_live);
    }
}

/* Structs that were never initialized (filled with garbage, as the stack leaves them):
   the free functions must not hand their pointer to ANISO_FREE, and the filters treat
   such a texture as no texture (transparent black; a span writes nothing), even one
   whose garbage looks like a texture. The same structs then initialize normally. */
static void test_garbage_structs(void) {
  static const unsigned char fills[] = {0xa5, 0x5a, 0x01, 0xff};
  aniso_map m = test_map(0.0);
  int k, n;
  srand(12);
  for (k = 0; k < 5; k++) {
    aniso_texture t;
    aniso_cache c;
    aniso_sampler s;
    aniso_ellipse e = {900.0f, 300.0f, 400.0f, 2.0f};
    float px[4] = {7, 7, 7, 7}, span[4 * 4];
    unsigned char *bytes = (unsigned char *)&t;
    if (k < 4) {
      memset(&t, fills[k], sizeof(t));
      memset(&c, fills[k], sizeof(c));
    } else { /* random bytes */
      for (n = 0; n < (int)sizeof(t); n++) bytes[n] = (unsigned char)(rand() >> 7);
      for (n = 0; n < (int)sizeof(c); n++) ((unsigned char *)&c)[n] = (unsigned char)(rand() >> 7);
    }
    t.levels = 1; /* the garbage looks like a texture to a check of its pointer and levels */
    t.w = t.h = t.level[0].w = t.level[0].h = 1;
    aniso_sampler_default(&s);
    aniso_sample(&t, &s, 0.5f, 0.5f, &e, px);
    CHECK_MSG(px[0] == 0.0f && px[1] == 0.0f && px[2] == 0.0f && px[3] == 0.0f, "fill %d: a garbage texture sampled", k);
    CHECK(aniso_cache_init(&c, ANISO_CACHE_SEPARABLE, ANISO_FLOAT, &m, 4, 4) == ANISO_OK);
    for (n = 0; n < 16; n++) span[n] = -3.0f;
    aniso_shade_span(&c, &t, &s, 1, 0, 4, span);
    for (n = 0; n < 16; n++) CHECK_MSG(span[n] == -3.0f, "fill %d: a span shaded from a garbage texture", k);
    aniso_cache_free(&c);
    memset(&c, fills[k % 4], sizeof(c));
    alloc_free_calls = 0;
    alloc_free_dry = 1;
    aniso_texture_free(&t);
    aniso_cache_free(&c);
    alloc_free_dry = 0;
    CHECK_MSG(alloc_free_calls == 0, "fill %d: garbage passed to ANISO_FREE %d times", k, alloc_free_calls);
    memset(&t, fills[k % 4], sizeof(t));
    CHECK(aniso_texture_init_rgba8(&t, texels, 8, 8, 0, 1) == ANISO_OK);
    alloc_free_calls = 0;
    aniso_texture_free(&t);
    CHECK_MSG(alloc_free_calls == 1 && alloc_live == 0, "fill %d: a texture freed with %d calls, %d live", k,
              alloc_free_calls, alloc_live);
    aniso_texture_free(&t); /* freed twice: the second is nothing */
    CHECK(alloc_free_calls == 1);
  }
}

/* aniso_choose_method's MEASURE (the benchmarks section, where present) builds
   caches to time them: with any of its allocations failing it still answers within
   the budget and leaks nothing (it falls back to its cost model). */
static void test_choose(void) {
#ifdef ANISO_CHOOSE_MEASURE_MS
  static const size_t budgets[] = {0, 4096, 1u << 20, (size_t)-1};
  int k, b;
  for (b = 0; b < 4; b++)
    for (k = 1;; k++) {
      aniso_method m;
      alloc_calls = 0;
      alloc_fail_at = k;
      m = aniso_choose_method(1280, 720, ANISO_FLOAT, budgets[b], ANISO_CHOOSE_MEASURE);
      alloc_fail_at = 0;
      CHECK_MSG(aniso_cache_bytes(m, ANISO_FLOAT, 1280, 720) <= budgets[b], "choose, allocation %d failing: over budget", k);
      CHECK_MSG(alloc_live == 0, "choose, allocation %d failing: %d blocks leaked", k, alloc_live);
      if (alloc_calls < k) break;
    }
#endif
}

int main(void) {
  test_caches();
  test_textures();
  test_garbage_structs();
  test_choose();
  return test_summary("alloc_failure");
}

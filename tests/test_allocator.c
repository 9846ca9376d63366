/* Memory with a context: a counting allocator with a user pointer receives every
   allocation and free of the caches and textures given it (exact counts and bytes
   against aniso_cache_bytes and aniso_texture_storage_bytes), ANISO_MALLOC none; one
   failing at call k, for every k, leaks nothing and leaves the object as it was. The
   names kept from before 0.5.0 do what the functions they alias do. */
#include <stdlib.h>
#include <string.h>

#include "alloc_hook.h" /* ANISO_MALLOC counted: it must see no call here */
#define ANISO_DEPRECATED(message) /* the old names are called here, on purpose */
#define ANISO_CACHE_IMPLEMENTATION
#include "aniso_cache.h"
#include "test.h"
#include "mip_chain.h"

typedef struct arena {
  int allocs, frees, live, fail_at; /* fail_at: the allocation (1, 2, ...) that fails; 0 none */
  size_t bytes_allocated, bytes_live;
  size_t sizes[64];
  void *blocks[64];
} arena;

static void *arena_alloc(size_t size, void *user) {
  arena *a = (arena *)user;
  void *p;
  if (++a->allocs == a->fail_at || a->live >= 64) return NULL;
  p = malloc(size);
  if (!p) return NULL;
  a->blocks[a->live] = p;
  a->sizes[a->live++] = size;
  a->bytes_allocated += size;
  a->bytes_live += size;
  return p;
}

static void arena_free(void *ptr, void *user) {
  arena *a = (arena *)user;
  int k;
  a->frees++;
  for (k = 0; k < a->live; k++)
    if (a->blocks[k] == ptr) {
      a->bytes_live -= a->sizes[k];
      a->blocks[k] = a->blocks[--a->live];
      a->sizes[k] = a->sizes[a->live];
      free(ptr);
      return;
    }
  a->frees += 1000; /* a pointer this arena never gave */
}

static aniso_allocator allocator_of(arena *a) {
  aniso_allocator al;
  al.alloc = arena_alloc;
  al.free = arena_free;
  al.user = a;
  return al;
}

/* A floor seen in perspective over the screen, its far edge narrowed by squeeze. */
static aniso_map test_map(double squeeze) {
  double xy[8] = {-10, 60, 70, 60, 50 - squeeze, -5, 10 + squeeze, -5}, uv[8] = {0, 0, 3, 0, 3, 4, 0, 4};
  aniso_map m;
  memset(&m, 0, sizeof m);
  CHECK(aniso_map_from_quad(&m, xy, uv) == ANISO_OK);
  return m;
}

static void test_cache_counts(void) {
  aniso_map m1 = test_map(0.0), m2 = test_map(6.0);
  int method;
  for (method = 0; method < ANISO_METHOD_COUNT; method++) {
    arena a;
    aniso_allocator al;
    aniso_cache c;
    size_t b1 = aniso_cache_bytes((aniso_method)method, ANISO_FLOAT, 30, 17);
    size_t b2 = aniso_cache_bytes((aniso_method)method, ANISO_FLOAT, 41, 9);
    int keeps = b1 > 0;
    memset(&a, 0, sizeof a);
    al = allocator_of(&a);
    alloc_calls = 0;
    CHECK(aniso_cache_init_rect_with(&c, (aniso_method)method, ANISO_FLOAT, &m1, -4, 3, 30, 17, &al) == ANISO_OK);
    CHECK_MSG(a.allocs == keeps && a.bytes_live == b1, "method %d init: %d allocations, %zu bytes (want %zu)", method,
              a.allocs, a.bytes_live, b1);
    CHECK(aniso_cache_update(&c, &m2, 41, 9) == ANISO_OK); /* a new size: one block for another */
    CHECK_MSG(a.allocs == 2 * keeps && a.frees == keeps && a.bytes_live == b2 && a.bytes_allocated == b1 + b2,
              "method %d update: %d allocations, %d frees, %zu bytes live", method, a.allocs, a.frees, a.bytes_live);
    CHECK(aniso_cache_update(&c, &m1, 41, 9) == ANISO_OK); /* the same size: none */
    CHECK(a.allocs == 2 * keeps);
    aniso_cache_free(&c);
    CHECK_MSG(a.live == 0 && a.frees == 2 * keeps && a.bytes_live == 0, "method %d free: %d live", method, a.live);
    CHECK_MSG(alloc_calls == 0, "method %d: ANISO_MALLOC called %d times", method, alloc_calls);
  }
}

/* The texture inits with a context: 0 rgba8, 1 rgba32f, 2 rgba8 chain, 3 rgba32f chain. */
static unsigned char bytes[13 * 6 * 4];
static float floats[13 * 6 * 4];
static aniso_result texture_init(int kind, aniso_texture *t, const aniso_allocator *al) {
  aniso_mip_level chain[4]; /* 13x6, 6x3, 3x1, 1x1 */
  test_mip_chain_sizes(chain, 4, 13, 6, kind == 3 ? (const void *)floats : (const void *)bytes);
  switch (kind) {
    case 0: return aniso_texture_init_rgba8_with(t, bytes, 13, 6, 0, 1, al);
    case 1: return aniso_texture_init_rgba32f_with(t, floats, 13, 6, 0, al);
    case 2: return aniso_texture_init_rgba8_mips_with(t, chain, 4, 1, al);
    default: return aniso_texture_init_rgba32f_mips_with(t, chain, 4, al);
  }
}

static void test_texture_counts(void) {
  int kind;
  for (kind = 0; kind < 4; kind++) {
    arena a;
    aniso_allocator al;
    aniso_texture t;
    size_t want = aniso_texture_storage_bytes(kind % 2 ? ANISO_STORAGE_RGBA32F : ANISO_STORAGE_RGBA16, 13, 6);
    memset(&a, 0, sizeof a);
    al = allocator_of(&a);
    alloc_calls = 0;
    CHECK(texture_init(kind, &t, &al) == ANISO_OK);
    CHECK_MSG(a.allocs == 1 && a.bytes_live == want && t.bytes == want, "texture %d: %d allocations, %zu bytes (want %zu)",
              kind, a.allocs, a.bytes_live, want);
    aniso_texture_free(&t);
    CHECK_MSG(a.frees == 1 && a.live == 0, "texture %d: %d frees, %d live", kind, a.frees, a.live);
    CHECK_MSG(alloc_calls == 0, "texture %d: ANISO_MALLOC called %d times", kind, alloc_calls);
  }
}

/* Allocation k failing, for every k until one succeeds: ANISO_ERROR_OUT_OF_MEMORY,
   nothing live, the object byte for byte as it was. */
static void test_failing_context(void) {
  aniso_map m1 = test_map(0.0), m2 = test_map(6.0);
  aniso_cache c, snapshot;
  aniso_texture t, tsnap;
  arena a;
  aniso_allocator al;
  int method, kind, k;
  for (method = 0; method < ANISO_METHOD_COUNT; method++) {
    int keeps = aniso_cache_bytes((aniso_method)method, ANISO_DOUBLE, 1, 1) > 0;
    for (k = 1; k <= keeps + 1; k++) {
      aniso_result r;
      memset(&a, 0, sizeof a);
      a.fail_at = k;
      al = allocator_of(&a);
      memset(&c, 0xa5, sizeof c);
      snapshot = c;
      r = aniso_cache_init_rect_with(&c, (aniso_method)method, ANISO_DOUBLE, &m1, 0, 0, 20, 11, &al);
      if (k <= keeps) {
        CHECK_MSG(r == ANISO_ERROR_OUT_OF_MEMORY && a.live == 0 && memcmp(&c, &snapshot, sizeof c) == 0,
                  "method %d, allocation %d failing: %s, %d live", method, k, aniso_result_string(r), a.live);
        continue;
      }
      CHECK(r == ANISO_OK);
      a.fail_at = a.allocs + 1; /* the update's allocation fails: the cache stays as it was */
      snapshot = c;
      r = aniso_cache_update(&c, &m2, 25, 13);
      CHECK_MSG(r == (keeps ? ANISO_ERROR_OUT_OF_MEMORY : ANISO_OK), "method %d update: %s", method, aniso_result_string(r));
      if (keeps) CHECK(memcmp(&c, &snapshot, sizeof c) == 0 && a.live == 1);
      aniso_cache_free(&c);
      CHECK(a.live == 0 && a.bytes_live == 0);
    }
  }
  for (kind = 0; kind < 4; kind++) {
    aniso_result r;
    memset(&a, 0, sizeof a);
    a.fail_at = 1;
    al = allocator_of(&a);
    memset(&t, 0x5a, sizeof t);
    tsnap = t;
    r = texture_init(kind, &t, &al);
    CHECK_MSG(r == ANISO_ERROR_OUT_OF_MEMORY && a.live == 0 && memcmp(&t, &tsnap, sizeof t) == 0,
              "texture %d, allocation failing: %s", kind, aniso_result_string(r));
  }
  { /* an allocator without both functions is refused before anything happens */
    aniso_allocator half;
    memset(&a, 0, sizeof a);
    half = allocator_of(&a);
    half.free = NULL;
    memset(&c, 0xa5, sizeof c);
    snapshot = c;
    CHECK(aniso_cache_init_rect_with(&c, ANISO_CACHE_ELLIPSE, ANISO_FLOAT, &m1, 0, 0, 8, 8, &half) == ANISO_ERROR_NULL_POINTER);
    half = allocator_of(&a);
    half.alloc = NULL;
    CHECK(texture_init(1, &t, &half) == ANISO_ERROR_NULL_POINTER);
    CHECK(a.allocs == 0 && memcmp(&c, &snapshot, sizeof c) == 0);
  }
}

/* A texture by an old name (old != 0) or the new one: 0 rgba8 chain, 1 rgba32f chain, 2 RGB565 copy, 3 RGB565
   view, 4 a chain of the wrong length. */
static unsigned short rgb565[13 * 6];
static aniso_result texture_by_name(int kind, int old, aniso_texture *t, const aniso_allocator *al) {
  aniso_mip_level chain[4];
  int n = test_mip_chain_sizes(chain, 4, 13, 6, kind == 1 ? (const void *)floats : (const void *)bytes);
  chain[0].pixels = kind == 2 || kind == 3 ? (const void *)rgb565 : chain[0].pixels;
  switch (kind) {
    case 0:
      return old ? aniso_texture_init_rgba8_mips(t, chain, n, 1, al)
                 : aniso_texture_init_rgba8_mips_with(t, chain, n, 1, al);
    case 1:
      return old ? aniso_texture_init_rgba32f_mips(t, chain, n, al)
                 : aniso_texture_init_rgba32f_mips_with(t, chain, n, al);
    case 2:
      return old ? aniso_texture_init_mips_as(t, ANISO_STORAGE_RGB565, chain, 1, 1, al)
                 : aniso_texture_init_mips_as_with(t, ANISO_STORAGE_RGB565, chain, 1, 1, al);
    case 3:
      return old ? aniso_texture_view_mips(t, ANISO_STORAGE_RGB565, chain, 1, 0, al)
                 : aniso_texture_view_mips_with(t, ANISO_STORAGE_RGB565, chain, 1, 0, al);
    default:
      return old ? aniso_texture_init_rgba8_mips(t, chain, 2, 0, al)
                 : aniso_texture_init_rgba8_mips_with(t, chain, 2, 0, al);
  }
}

static void test_old_names(void) {
  static const int sizes[5][2] = {{13, 6}, {1, 1}, {1024, 3}, {0, 4}, {ANISO_MAX_DIMENSION + 1, 1}};
  aniso_map m1 = test_map(0.0);
  aniso_ellipse e[2];
  aniso_sampler s;
  int kind, k;
  for (k = 0; k < 13 * 6 * 4; k++) {
    bytes[k] = (unsigned char)(k * 37 % 251);
    floats[k] = (float)(k % 29) / 7.0f;
  }
  for (k = 0; k < 13 * 6; k++) rgb565[k] = (unsigned short)((unsigned)k * 2957u);
  for (k = 0; k < 5; k++)
    CHECK(aniso_texture_bytes(sizes[k][0], sizes[k][1]) == aniso_texture_rgba32f_bytes(sizes[k][0], sizes[k][1]) &&
          aniso_texture_rgba32f_bytes(sizes[k][0], sizes[k][1]) ==
              aniso_texture_storage_bytes(ANISO_STORAGE_RGBA32F, sizes[k][0], sizes[k][1]));
  aniso_ellipse_from_derivatives(0.02f, 0.01f, -0.01f, 0.03f, &e[0]); /* a few texels */
  aniso_ellipse_from_derivatives(0.3f, 0.0f, 0.0f, 0.1f, &e[1]);      /* coarser levels */
  aniso_sampler_default(&s);
  for (kind = 0; kind < 5; kind++) {
    arena a[2];
    aniso_allocator al[2];
    aniso_texture t[2];
    aniso_result r[2];
    int old, same = 1;
    for (old = 0; old < 2; old++) {
      memset(&a[old], 0, sizeof a[old]);
      al[old] = allocator_of(&a[old]);
      memset(&t[old], 0, sizeof t[old]);
      r[old] = texture_by_name(kind, old, &t[old], &al[old]);
    }
    CHECK_MSG(r[0] == r[1] && (r[0] == ANISO_OK) == (kind != 4) && a[0].allocs == a[1].allocs &&
                  a[0].bytes_live == a[1].bytes_live && t[0].bytes == t[1].bytes && t[0].levels == t[1].levels &&
                  t[0].storage == t[1].storage,
              "texture %d: %s and %s, %zu and %zu bytes", kind, aniso_result_string(r[0]), aniso_result_string(r[1]),
              a[0].bytes_live, a[1].bytes_live);
    for (k = 0; r[0] == ANISO_OK && k < 2 * 64; k++) {
      float out[2][4];
      int f = k % 2 ? ANISO_FILTER_EWA : ANISO_FILTER_TRILINEAR;
      s.filter = (aniso_filter)f;
      for (old = 0; old < 2; old++)
        aniso_sample(&t[old], &s, (float)(k % 8) / 7.5f, (float)(k / 16) / 7.5f, &e[k / 8 % 2], out[old]);
      same &= memcmp(out[0], out[1], sizeof out[0]) == 0;
    }
    CHECK_MSG(same, "texture %d: the two names filter differently", kind);
    for (old = 0; old < 2; old++) {
      aniso_texture_free(&t[old]);
      CHECK(a[old].live == 0);
    }
  }
  { /* aniso_cache_init_with is init_rect_with at the origin, aniso_cache_init it with ANISO_MALLOC */
    arena a[2];
    aniso_allocator al[2];
    aniso_cache c[3];
    aniso_ellipse_d row[3][30];
    int same = 1, which;
    for (which = 0; which < 2; which++) {
      memset(&a[which], 0, sizeof a[which]);
      al[which] = allocator_of(&a[which]);
    }
    CHECK(aniso_cache_init_with(&c[0], ANISO_CACHE_ELLIPSE, ANISO_DOUBLE, &m1, 30, 17, &al[0]) == ANISO_OK);
    CHECK(aniso_cache_init_rect_with(&c[1], ANISO_CACHE_ELLIPSE, ANISO_DOUBLE, &m1, 0, 0, 30, 17, &al[1]) == ANISO_OK);
    alloc_calls = 0;
    CHECK(aniso_cache_init(&c[2], ANISO_CACHE_ELLIPSE, ANISO_DOUBLE, &m1, 30, 17) == ANISO_OK);
    CHECK_MSG(alloc_calls == 1 && a[0].allocs == 1 && a[1].allocs == 1 && a[0].bytes_live == a[1].bytes_live,
              "ANISO_MALLOC %d, the arenas %d and %d allocations", alloc_calls, a[0].allocs, a[1].allocs);
    for (k = 0; k < 17; k++) {
      for (which = 0; which < 3; which++) aniso_cache_ellipse_span_d(&c[which], k, 0, 30, row[which]);
      same &= memcmp(row[0], row[1], sizeof row[0]) == 0 && memcmp(row[0], row[2], sizeof row[0]) == 0;
    }
    CHECK_MSG(same, "aniso_cache_init_with, _init_rect_with and _init give different ellipses");
    CHECK(aniso_cache_init_with(&c[0], ANISO_CACHE_ELLIPSE, ANISO_DOUBLE, NULL, 30, 17, &al[0]) ==
          ANISO_ERROR_NULL_POINTER);
    for (which = 0; which < 3; which++) aniso_cache_free(&c[which]);
    CHECK(a[0].live == 0 && a[1].live == 0);
  }
}

int main(void) {
  test_cache_counts();
  test_texture_counts();
  test_failing_context();
  test_old_names();
  return test_summary("test_allocator");
}

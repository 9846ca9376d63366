/* The packed storages (ANISO_STORAGE_RGBA8, ANISO_STORAGE_RGB565), views and RGB565 out:
   exact byte counts, a view's allocation (one block of tables, at most 4 KB) and its free,
   RGB565 decoding of known values, RGBA8 storage against the RGBA16 init of the same
   bytes, a view of a short chain against a built texture read with max_lod at that level
   (every filter, every wrap, aniso_sample and aniso_sample_n: identical), footprints
   beyond the bounds on a view, the pyramid's encoding, RGB565 out against a double
   reference (every flag, the float span's values, and floats around every threshold),
   and bad input that leaves the texture as it was. */
#include <math.h>
#include <stdlib.h>
#include <string.h>

#define ANISO_CACHE_IMPLEMENTATION
#include "aniso_cache.h"
#include "test.h"
#define TEST_RANDOM_SEED 0x5170a9e5u
#include "test_random.h"
#include "mip_chain.h"

/* ---- a counting allocator ---- */
typedef struct counter {
  int allocs, frees, live;
  size_t bytes, largest;
} counter;
static void *counter_alloc(size_t size, void *user) {
  counter *c = (counter *)user;
  c->allocs++;
  c->live++;
  c->bytes += size;
  if (size > c->largest) c->largest = size;
  return malloc(size);
}
static void counter_free(void *ptr, void *user) {
  counter *c = (counter *)user;
  c->frees++;
  c->live--;
  free(ptr);
}
static aniso_allocator counting(counter *c) {
  aniso_allocator a;
  memset(c, 0, sizeof *c);
  a.alloc = counter_alloc;
  a.free = counter_free;
  a.user = c;
  return a;
}

static size_t texels_of(int w, int h) { /* over every level */
  aniso_mip_level chain[ANISO__MAX_LEVELS];
  size_t n = 0;
  int l, count = test_mip_chain_sizes(chain, ANISO__MAX_LEVELS, w, h, NULL);
  for (l = 0; l < count; l++) n += (size_t)chain[l].w * (size_t)chain[l].h;
  return n;
}

/* levels [0, count) of a chain from w x h, each with its own pixels (packed rows). */
static void chain_of(aniso_mip_level *L, int count, int w, int h, const void *const *pixels) {
  aniso_mip_level chain[ANISO__MAX_LEVELS];
  int l, n = test_mip_chain_sizes(chain, ANISO__MAX_LEVELS, w, h, NULL);
  for (l = 0; l < count; l++) { /* past 1 x 1: 1 x 1 again (a wrong chain) */
    L[l] = chain[l < n ? l : n - 1];
    L[l].pixels = pixels[l];
  }
}

static double srgb_encode(double x) { return x <= 0.0031308 ? 12.92 * x : 1.055 * pow(x, 1 / 2.4) - 0.055; }
static double srgb_decode(double c) { return c <= 0.04045 ? c / 12.92 : pow((c + 0.055) / 1.055, 2.4); }
/* round(n enc(x)), x clamped to [0, 1] (NaN as 0): the reference of RGB565 out */
static unsigned ref_level(float x, int n, int srgb) {
  double c = !(x > 0.0f) ? 0.0 : x >= 1.0f ? 1.0 : (double)x;
  return (unsigned)floor(n * (srgb ? srgb_encode(c) : c) + 0.5);
}
static unsigned short ref_565(const float *r, int flags) {
  int s = flags & ANISO_RGB565_SRGB;
  unsigned v = ref_level(r[0], 31, s) << 11 | ref_level(r[1], 63, s) << 5 | ref_level(r[2], 31, s);
  if (flags & ANISO_RGB565_SWAP) v = (v >> 8 | v << 8) & 0xffffu;
  return (unsigned short)v;
}

static void test_bytes(void) {
  static const int sizes[][2] = {{1, 1}, {5, 3}, {256, 256}, {37, 29}, {1024, 1024}, {1, 300}};
  counter c;
  aniso_allocator a = counting(&c);
  size_t k;
  for (k = 0; k < sizeof sizes / sizeof sizes[0]; k++) {
    int w = sizes[k][0], h = sizes[k][1];
    CHECK_MSG(aniso_texture_storage_bytes(ANISO_STORAGE_RGBA8, w, h) == 4 * texels_of(w, h) + 2052 + 1024, "%dx%d", w, h);
    CHECK_MSG(aniso_texture_storage_bytes(ANISO_STORAGE_RGB565, w, h) == 2 * texels_of(w, h) + 2052 + 384, "%dx%d", w, h);
  }
  /* the header's figures, and the target of 180,000 bytes for 256 x 256 RGB565 */
  CHECK(aniso_texture_storage_bytes(ANISO_STORAGE_RGB565, 256, 256) == 177198u);
  CHECK(aniso_texture_storage_bytes(ANISO_STORAGE_RGB565, 1024, 1024) == 2798638u);
  CHECK(aniso_texture_storage_bytes(ANISO_STORAGE_RGBA8, 1024, 1024) == 5595480u);
  CHECK(aniso_texture_storage_bytes(ANISO_STORAGE_RGB565, 0, 4) == 0);
  for (k = 0; k < 2; k++) CHECK(aniso_texture_storage_bytes((aniso_storage)(k ? 4 : -1), 4, 4) == 0);
  { /* what a built 256 x 256 RGB565 texture and a view allocate: one block each */
    unsigned short *px = (unsigned short *)calloc(256 * 256, 4); /* room for RGBA8 too */
    aniso_mip_level L;
    aniso_texture t;
    const void *p[1];
    int s;
    p[0] = px;
    chain_of(&L, 1, 256, 256, p);
    CHECK(aniso_texture_init_mips_as_with(&t, ANISO_STORAGE_RGB565, &L, 1, 1, &a) == ANISO_OK);
    CHECK(c.allocs == 1 && c.bytes == 177198u && t.bytes == 177198u);
    aniso_texture_free(&t);
    CHECK(c.frees == 1 && c.live == 0);
    for (s = ANISO_STORAGE_RGBA8; s <= ANISO_STORAGE_RGB565; s++) {
      size_t want = s == ANISO_STORAGE_RGBA8 ? 3076u : 2436u;
      unsigned short before = px[1234];
      a = counting(&c);
      px[1234] = 0x1234;
      CHECK(aniso_texture_view_mips_with(&t, (aniso_storage)s, &L, 1, s == ANISO_STORAGE_RGBA8, &a) == ANISO_OK);
      CHECK_MSG(c.allocs == 1 && c.bytes == want && c.bytes <= 4096, "storage %d: %d allocations, %lu bytes", s,
                c.allocs, (unsigned long)c.bytes);
      CHECK(t.level[0].packed == (const void *)px && t.levels == 1);
      aniso_texture_free(&t); /* frees the tables alone: the caller's texels stay */
      CHECK(c.frees == 1 && c.live == 0 && px[1234] == 0x1234);
      px[1234] = before;
    }
    free(px);
  }
}

/* The filtered value at texel (i, j)'s centre of a w x h texture with NEAREST. */
static void nearest_at(const aniso_texture *t, int i, int j, float out[4]) {
  aniso_sampler s;
  aniso_ellipse e;
  aniso_sampler_default(&s);
  s.filter = ANISO_FILTER_NEAREST;
  aniso_ellipse_from_derivatives(0.1f / (float)t->w, 0.0f, 0.0f, 0.1f / (float)t->h, &e);
  aniso_sample(t, &s, ((float)i + 0.5f) / (float)t->w, ((float)j + 0.5f) / (float)t->h, &e, out);
}

static void test_decode(void) {
  /* RGB565: bits 15-11 red, 10-5 green, 4-0 blue; alpha 1 */
  static const unsigned short px[8] = {0xF800, 0x07E0, 0x001F, 0x0000, 0xFFFF, 0x8410, 0x0821, 0x7BEF};
  static const unsigned char bytes[4 * 4] = {255, 0, 0, 255, 0, 128, 0, 64, 1, 2, 3, 0, 200, 100, 50, 25};
  aniso_mip_level L;
  aniso_texture t;
  const void *p[1];
  int srgb, k, c;
  p[0] = px;
  chain_of(&L, 1, 8, 1, p);
  for (srgb = 0; srgb < 2; srgb++) {
    CHECK(aniso_texture_view_mips_with(&t, ANISO_STORAGE_RGB565, &L, 1, srgb, NULL) == ANISO_OK);
    for (k = 0; k < 8; k++) {
      float out[4];
      unsigned code[3];
      code[0] = px[k] >> 11;
      code[1] = (px[k] >> 5) & 63u;
      code[2] = px[k] & 31u;
      nearest_at(&t, k, 0, out);
      for (c = 0; c < 3; c++) {
        double want = (double)code[c] / (c == 1 ? 63.0 : 31.0);
        if (srgb) want = srgb_decode(want);
        CHECK_MSG(fabs((double)out[c] - want) <= 1e-5, "565 %04x channel %d srgb %d: %.7f, want %.7f", px[k], c, srgb,
                  (double)out[c], want);
      }
      CHECK_MSG(fabs((double)out[3] - 1.0) <= 1e-6, "565 alpha %.8f", (double)out[3]);
    }
    /* the named values exactly: 0xF800 is red 1 (within float rounding of the unit) */
    {
      float out[4];
      nearest_at(&t, 0, 0, out);
      CHECK(fabs((double)out[0] - 1.0) <= 1e-6 && out[1] == 0.0f && out[2] == 0.0f);
      nearest_at(&t, 3, 0, out);
      CHECK(out[0] == 0.0f && out[1] == 0.0f && out[2] == 0.0f);
    }
    CHECK(t.least[3] == 65535.0f && t.most[3] == 65535.0f);
    CHECK(t.least[0] == 0.0f && t.most[0] == 65535.0f);
    aniso_texture_free(&t);
  }
  /* RGBA8: colour decoded (sRGB or not), alpha linear */
  p[0] = bytes;
  chain_of(&L, 1, 4, 1, p);
  for (srgb = 0; srgb < 2; srgb++) {
    CHECK(aniso_texture_view_mips_with(&t, ANISO_STORAGE_RGBA8, &L, 1, srgb, NULL) == ANISO_OK);
    for (k = 0; k < 4; k++) {
      float out[4];
      nearest_at(&t, k, 0, out);
      for (c = 0; c < 4; c++) {
        double want = bytes[4 * k + c] / 255.0;
        if (srgb && c < 3) want = srgb_decode(want);
        CHECK_MSG(fabs((double)out[c] - want) <= 1e-5, "rgba8 texel %d channel %d srgb %d: %.7f, want %.7f", k, c, srgb,
                  (double)out[c], want);
      }
    }
    CHECK(t.least[3] == 0.0f && t.most[3] == 65535.0f && t.most[2] == (srgb ? (float)(unsigned)(srgb_decode(50 / 255.0) * 65535 + 0.5) : 50 * 257.0f));
    aniso_texture_free(&t);
  }
}

/* Random RGBA8 bytes (w x h) and the same as RGB565 values. */
static unsigned char *random_bytes(int w, int h) {
  unsigned char *p = (unsigned char *)malloc(4 * (size_t)w * (size_t)h);
  size_t k;
  for (k = 0; k < 4 * (size_t)w * (size_t)h; k++) p[k] = (unsigned char)(rnd() * 256.0);
  return p;
}
static unsigned short *random_565(int w, int h) {
  unsigned short *p = (unsigned short *)malloc(2 * (size_t)w * (size_t)h);
  size_t k;
  for (k = 0; k < (size_t)w * (size_t)h; k++) p[k] = (unsigned short)(rnd() * 65536.0);
  return p;
}

/* A random ellipse of radii up to about major texels (minor up to major / 4 or more), at
   a random angle, in normalized units of a w x h texture. */
static void random_ellipse(int w, int h, double major, aniso_ellipse *e) {
  double a = major * (0.3 + 0.7 * rnd()), b = a * (0.25 + 0.75 * rnd()), th = 6.2831853 * rnd();
  aniso_ellipse_from_derivatives((float)(a * cos(th) / w), (float)(a * sin(th) / h), (float)(-b * sin(th) / w),
                                 (float)(b * cos(th) / h), e);
}

/* Every filter and wrap at n random points of both textures: the largest difference of
   aniso_sample's values and of aniso_sample_n's (the SIMD path); max_lod for t1. */
static double compare(const aniso_texture *t0, const aniso_texture *t1, float max_lod1, int filter, int wrap,
                      double major, int n) {
  enum { N = 96 };
  aniso_sampler s0, s1;
  aniso_ellipse e[N];
  float u[N], v[N], a[4 * N], b[4 * N], x[4], y[4];
  double worst = 0.0;
  int k, c;
  aniso_sampler_default(&s0);
  s0.filter = (aniso_filter)filter;
  s0.wrap_u = (aniso_wrap)wrap;
  s0.wrap_v = (aniso_wrap)((wrap + 1) % 4);
  s0.border[0] = 0.25f;
  s0.border[3] = 1.0f;
  s0.max_anisotropy = 8.0f;
  s1 = s0;
  s1.max_lod = max_lod1;
  if (n > N) n = N;
  for (k = 0; k < n; k++) {
    u[k] = (float)(3.0 * rnd() - 1.0);
    v[k] = (float)(3.0 * rnd() - 1.0);
    random_ellipse(t0->w, t0->h, major, &e[k]);
    aniso_sample(t0, &s0, u[k], v[k], &e[k], x);
    aniso_sample(t1, &s1, u[k], v[k], &e[k], y);
    for (c = 0; c < 4; c++) worst = fmax(worst, fabs((double)x[c] - (double)y[c]));
  }
  for (k = 0; k < 4 * n; k++) a[k] = b[k] = -7.0f;
  aniso_sample_n(t0, &s0, n, u, v, e, a);
  aniso_sample_n(t1, &s1, n, u, v, e, b);
  for (k = 0; k < 4 * n; k++) worst = fmax(worst, fabs((double)a[k] - (double)b[k]));
  return worst;
}

/* RGBA8 storage against RGBA16 of the same bytes: level 0 identical (NEAREST and BILINEAR
   equal bit for bit), the coarser levels within 8-bit quantisation (a code's half step,
   0.0045 at most in sRGB and 1 / 510 linear, per level below 0, from the one above). */
static void test_rgba8_vs_rgba16(void) {
  const int w = 37, h = 29; /* odd sizes: three-texel boxes */
  unsigned char *px = random_bytes(w, h);
  aniso_mip_level L;
  aniso_texture t16, t8;
  const void *p[1];
  int srgb, f, wrap;
  p[0] = px;
  chain_of(&L, 1, w, h, p);
  for (srgb = 0; srgb < 2; srgb++) {
    double step = srgb ? 0.0045 : 0.5 / 255, worst[6] = {0, 0, 0, 0, 0, 0};
    int levels;
    CHECK(aniso_texture_init_rgba8(&t16, px, w, h, 0, srgb) == ANISO_OK);
    CHECK(aniso_texture_init_mips_as_with(&t8, ANISO_STORAGE_RGBA8, &L, 1, srgb, NULL) == ANISO_OK);
    levels = t8.levels;
    CHECK(levels == t16.levels && memcmp(t8.least, t16.least, sizeof t8.least) == 0 &&
          memcmp(t8.most, t16.most, sizeof t8.most) == 0);
    for (f = 0; f < 6; f++)
      for (wrap = 0; wrap < 4; wrap++) worst[f] = fmax(worst[f], compare(&t16, &t8, 1000.0f, f, wrap, 6.0, 64));
    CHECK_MSG(worst[0] == 0.0 && worst[1] == 0.0, "srgb %d: nearest %g, bilinear %g", srgb, worst[0], worst[1]);
    for (f = 2; f < 6; f++)
      CHECK_MSG(worst[f] <= step * (levels - 1) + 1e-5, "srgb %d filter %d: %g over %g", srgb, f, worst[f],
                step * (levels - 1));
    printf("rgba8 against rgba16 (srgb %d): trilinear %.5f, anisotropic %.5f, ewa %.5f, ewa-fast %.5f (allowed %.4f)\n",
           srgb, worst[2], worst[3], worst[4], worst[5], step * (levels - 1) + 1e-5);
    aniso_texture_free(&t16);
    aniso_texture_free(&t8);
  }
  free(px);
}

/* A view of the first count levels of a chain against a texture built from them read
   with max_lod = count - 1: the same values, every filter and wrap, for footprints
   within the filters' bounds (there the chain's coarser levels are never read). */
static void test_view_vs_built(void) {
  const int w = 48, h = 40;
  void *p[6];
  const void *cp[6];
  aniso_mip_level L[6];
  int st, srgb, count, l, f, wrap;
  int sizes[6][2];
  for (l = 0; l < 6; l++) {
    sizes[l][0] = l == 0 ? w : sizes[l - 1][0] / 2;
    sizes[l][1] = l == 0 ? h : sizes[l - 1][1] / 2;
  }
  for (st = ANISO_STORAGE_RGBA8; st <= ANISO_STORAGE_RGB565; st++) {
    for (l = 0; l < 6; l++)
      cp[l] = p[l] = st == ANISO_STORAGE_RGBA8 ? (void *)random_bytes(sizes[l][0], sizes[l][1])
                                               : (void *)random_565(sizes[l][0], sizes[l][1]);
    for (srgb = 0; srgb < 2; srgb++)
      for (count = 1; count <= 3; count += 2) {
        aniso_texture view, built;
        double worst = 0.0;
        chain_of(L, count, w, h, cp);
        CHECK(aniso_texture_view_mips_with(&view, (aniso_storage)st, L, count, srgb, NULL) == ANISO_OK);
        CHECK(aniso_texture_init_mips_as_with(&built, (aniso_storage)st, L, count, srgb, NULL) == ANISO_OK);
        CHECK(view.levels == count && built.levels == 6);
        CHECK(memcmp(view.least, built.least, sizeof view.least) == 0 && memcmp(view.most, built.most, sizeof view.most) == 0);
        for (f = 0; f < 6; f++)
          for (wrap = 0; wrap < 4; wrap++)
            worst = fmax(worst, compare(&view, &built, (float)(count - 1), f, wrap, count == 1 ? 5.0 : 14.0, 48));
        CHECK_MSG(worst == 0.0, "storage %d srgb %d, %d levels: %g", st, srgb, count, worst);
        aniso_texture_free(&view);
        aniso_texture_free(&built);
      }
    for (l = 0; l < 6; l++) free(p[l]);
  }
}

/* Footprints far beyond a view's coarsest level (up to the horizon's): every filter ends,
   within the texels' and border's range, and its values are finite. */
static void test_view_huge(void) {
  const int w = 64, h = 32;
  unsigned short *px = random_565(w, h);
  aniso_mip_level L;
  aniso_texture t;
  aniso_sampler s;
  const void *p[1];
  int f, wrap, k, c, bad = 0;
  p[0] = px;
  chain_of(&L, 1, w, h, p);
  CHECK(aniso_texture_view_mips_with(&t, ANISO_STORAGE_RGB565, &L, 1, 1, NULL) == ANISO_OK);
  aniso_sampler_default(&s);
  for (f = 0; f < 6; f++)
    for (wrap = 0; wrap < 4; wrap++)
      for (k = 0; k < 12; k++) {
        aniso_ellipse e;
        float out[4] = {-1, -1, -1, -1};
        double major = pow(10.0, 0.5 * k) * w; /* up to 10^5.5 textures */
        s.filter = (aniso_filter)f;
        s.wrap_u = s.wrap_v = (aniso_wrap)wrap;
        random_ellipse(w, h, major, &e);
        if (k == 11) e.A = e.B = e.C = 1e-30f, e.F = 1e-30f; /* degenerate: covers everything */
        aniso_sample(&t, &s, (float)rnd(), (float)rnd(), &e, out);
        for (c = 0; c < 4; c++) bad += !(out[c] >= 0.0f && out[c] <= 1.0f);
      }
  CHECK_MSG(bad == 0, "%d values out of [0, 1]", bad);
  aniso_texture_free(&t);
  free(px);
}

/* The pyramid of the packed storages: level 1 of an even-sized texture is each 2 x 2
   box's mean in linear light, rounded to the nearest code of the encoding (within 1e-6
   of a tie: the thresholds are floats); RGBA16 and RGBA32F through _as as their own
   inits (strides in bytes). */
static void test_pyramid(void) {
  const int w = 32, h = 16;
  unsigned short *px = random_565(w, h);
  unsigned char *bytes = random_bytes(w, h);
  float *fl = random_pixels(w, h, -2.0, 3.0);
  aniso_mip_level L;
  aniso_texture t, u;
  const void *p[1];
  int srgb, i, j, c, bad = 0;
  for (srgb = 0; srgb < 2; srgb++) {
    const unsigned short *q;
    const unsigned char *b;
    p[0] = px;
    chain_of(&L, 1, w, h, p);
    CHECK(aniso_texture_init_mips_as_with(&t, ANISO_STORAGE_RGB565, &L, 1, srgb, NULL) == ANISO_OK);
    q = (const unsigned short *)t.level[1].packed;
    for (j = 0; j < h / 2; j++)
      for (i = 0; i < w / 2; i++)
        for (c = 0; c < 3; c++) {
          int n = c == 1 ? 63 : 31, shift = c == 0 ? 11 : c == 1 ? 5 : 0, di, dj;
          double sum = 0.0, code;
          for (dj = 0; dj < 2; dj++)
            for (di = 0; di < 2; di++) {
              unsigned k = ((unsigned)px[(2 * j + dj) * w + 2 * i + di] >> shift) & (unsigned)n;
              double lin = srgb ? srgb_decode((double)k / n) : (double)k / n;
              sum += floor(lin * 65535 + 0.5) / 65535; /* as the texture decodes: to 16 bits */
            }
          code = n * (srgb ? srgb_encode(sum / 4) : sum / 4);
          if ((((unsigned)q[j * (w / 2) + i] >> shift) & (unsigned)n) != (unsigned)floor(code + 0.5) &&
              fabs(code - floor(code) - 0.5) > 1e-6)
            bad++;
        }
    aniso_texture_free(&t);
    L.pixels = bytes;
    CHECK(aniso_texture_init_mips_as_with(&t, ANISO_STORAGE_RGBA8, &L, 1, srgb, NULL) == ANISO_OK);
    b = (const unsigned char *)t.level[1].packed;
    for (j = 0; j < h / 2; j++)
      for (i = 0; i < w / 2; i++)
        for (c = 0; c < 4; c++) {
          double sum = 0.0, code;
          int di, dj, s = srgb && c < 3;
          for (dj = 0; dj < 2; dj++)
            for (di = 0; di < 2; di++) {
              double lin = bytes[4 * ((2 * j + dj) * w + 2 * i + di) + c] / 255.0;
              sum += floor((s ? srgb_decode(lin) : lin) * 65535 + 0.5) / 65535;
            }
          code = 255 * (s ? srgb_encode(sum / 4) : sum / 4);
          if (b[4 * (j * (w / 2) + i) + c] != (unsigned char)floor(code + 0.5) && fabs(code - floor(code) - 0.5) > 1e-6)
            bad++;
        }
    aniso_texture_free(&t);
    /* RGBA16 through _as is aniso_texture_init_rgba8, with a stride in bytes */
    L.stride = 4 * w;
    CHECK(aniso_texture_init_mips_as_with(&t, ANISO_STORAGE_RGBA16, &L, 1, srgb, NULL) == ANISO_OK);
    CHECK(aniso_texture_init_rgba8(&u, bytes, w, h, 4 * w, srgb) == ANISO_OK);
    CHECK(t.bytes == u.bytes && memcmp(t.memory, u.memory, t.bytes) == 0);
    aniso_texture_free(&t);
    aniso_texture_free(&u);
  }
  CHECK_MSG(bad == 0, "%d codes of level 1 off the nearest", bad);
  p[0] = fl;
  chain_of(&L, 1, w, h, p);
  L.stride = 16 * w; /* bytes: 4 floats a texel */
  CHECK(aniso_texture_init_mips_as_with(&t, ANISO_STORAGE_RGBA32F, &L, 1, 1, NULL) == ANISO_OK);
  CHECK(aniso_texture_init_rgba32f(&u, fl, w, h, 4 * w) == ANISO_OK);
  CHECK(t.bytes == u.bytes && memcmp(t.memory, u.memory, t.bytes) == 0);
  aniso_texture_free(&t);
  aniso_texture_free(&u);
  free(px);
  free(bytes);
  free(fl);
}

/* The span's encoder (aniso__encode_rgb565: lanes in SIMD builds, a pixel at a time in
   scalar ones) over the n floats of x (n a multiple of 4), each float in each channel
   (pixel k: red x[k], green x[k + 1], blue x[k + 2], alpha 1), every flag, against the
   reference; returns how many pixels differ. */
static int rgb565_lanes(const float *x, int n) {
  enum { G = ANISO__ENCODE_GROUP };
  static float px[4 * (4096 + G)];
  static unsigned short got[4096 + G];
  int k, flags, bad = 0;
  for (k = 0; k < n + G; k++) {
    px[4 * k] = x[k % n];
    px[4 * k + 1] = x[(k + 1) % n];
    px[4 * k + 2] = x[(k + 2) % n];
    px[4 * k + 3] = 1.0f;
  }
  for (flags = 0; flags < 4; flags++) {
    for (k = 0; k < n; k += G) aniso__encode_rgb565(px + 4 * k, flags, got + k);
    for (k = 0; k < n; k++) bad += got[k] != ref_565(px + 4 * k, flags);
  }
  return bad;
}

/* RGB565 out: the sRGB codes' buckets, the encoder over floats around every threshold
   and random ones, then spans of a floor against the float span's values, every flag;
   pixels with no footprint untouched. */
static void test_rgb565_out(void) {
  enum { N = 4096 };
  static float x[N];
  int flags, k, m, bad = 0, lanes_bad = 0, table;
  for (table = 0; table < 2; table++) { /* the sRGB codes' buckets, rebuilt from the thresholds */
    const float *thr = table ? aniso__srgb_level6 : aniso__srgb_level5;
    const unsigned char *bucket = table ? aniso__srgb_bucket6 : aniso__srgb_bucket5;
    int n = table ? 63 : 31, i, wrong = 0, crowded = 0;
    for (i = 0; i < 13 << 6; i++) {
      uint32_t b0 = 0x39000000u + ((uint32_t)i << 17), b1 = b0 + (1u << 17) - 1;
      float x0, x1;
      int c0 = 0, c1 = 0;
      memcpy(&x0, &b0, sizeof x0);
      memcpy(&x1, &b1, sizeof x1);
      while (c0 < n && thr[c0] <= x0) c0++;
      while (c1 < n && thr[c1] <= x1) c1++;
      wrong += bucket[i] != c0;
      crowded += c1 - c0 > 1;
    }
    CHECK_MSG(wrong == 0 && crowded == 0, "RGB565 buckets of %d levels: %d entries wrong, %d holding two thresholds", n,
              wrong, crowded);
  }
  const float *tables[4] = {aniso__srgb_level5, aniso__srgb_level6, aniso__linear_level5, aniso__linear_level6};
  for (m = 0; m < 4 * 63 + 16; m++) { /* near each threshold, then random floats (all of [0, 1] and beyond) */
    int n = 0;
    if (m < 4 * 63) {
      const float *t = tables[m / 63];
      int i = m % 63, size = (m / 63) % 2 ? 63 : 31;
      float at;
      if (i >= size) continue;
      at = t[i];
      for (k = 0; k < 200; k++) { /* 200 floats either side */
        x[n++] = at;
        at = nextafterf(at, 2.0f);
      }
      for (k = 0, at = t[i]; k < 200; k++) x[n++] = at = nextafterf(at, 0.0f);
    } else {
      for (; n < N; n++) x[n] = m == 4 * 63 ? (float)n / (N - 1) : (float)(rnd() * (m % 2 ? 1.0 : 1e-3)) * (m % 5 ? 1.0f : 1.01f);
      x[0] = -0.5f, x[1] = 1.5f, x[2] = 0.0f, x[3] = 1.0f;
    }
    while (n % 4) x[n++] = 0.5f;
    for (k = 0; k < n; k++)
      for (flags = 0; flags < 4; flags++) {
        float r[3];
        int c;
        for (c = 0; c < 3; c++) r[c] = x[k];
        if (aniso__rgb565(r, flags) != ref_565(r, flags) && bad++ < 5)
          fprintf(stderr, "rgb565 of %.9g, flags %d: %04x, want %04x\n", (double)x[k], flags, aniso__rgb565(r, flags),
                  ref_565(r, flags));
      }
    lanes_bad += rgb565_lanes(x, n);
  }
  CHECK_MSG(bad == 0, "%d floats encoded off round(n enc(x))", bad);
  CHECK_MSG(lanes_bad == 0, "%d pixels encoded in groups (aniso__encode_rgb565) off the reference", lanes_bad);
  { /* the spans of a receding floor, every filter and flag */
    static const double xy[8] = {20, 12, 44, 12, 64, 40, 0, 40}, uv[8] = {0, 0, 3, 0, 3, 3, 0, 3};
    enum { W = 64, H = 40 };
    unsigned char *bytes = random_bytes(16, 16);
    static float fl[4 * W];
    static unsigned short out[W];
    aniso_mip_level L;
    aniso_texture t;
    aniso_map map;
    aniso_cache cache;
    aniso_sampler s;
    const void *p[1];
    int y, f, untouched = 0, mism = 0, shaded = 0;
    p[0] = bytes;
    chain_of(&L, 1, 16, 16, p);
    CHECK(aniso_map_from_quad(&map, xy, uv) == ANISO_OK);
    CHECK(aniso_cache_init(&cache, ANISO_CACHE_SEPARABLE, ANISO_FLOAT, &map, W, H) == ANISO_OK);
    CHECK(aniso_texture_view_mips_with(&t, ANISO_STORAGE_RGBA8, &L, 1, 1, NULL) == ANISO_OK);
    aniso_sampler_default(&s);
    for (f = 0; f < 6; f++)
      for (flags = 0; flags < 4; flags++)
        for (y = 0; y < H; y += 3) {
          s.filter = (aniso_filter)f;
          for (k = 0; k < 4 * W; k++) fl[k] = -1.0f;
          for (k = 0; k < W; k++) out[k] = 0xABCD;
          aniso_shade_span(&cache, &t, &s, y, 0, W, fl);
          aniso_shade_span_rgb565(&cache, &t, &s, y, 0, W, out, flags);
          for (k = 0; k < W; k++) {
            if (fl[4 * k] == -1.0f) untouched += out[k] != 0xABCD;
            else mism += out[k] != ref_565(fl + 4 * k, flags), shaded++;
          }
        }
    CHECK_MSG(untouched == 0 && mism == 0, "%d pixels without a footprint written, %d off the reference", untouched, mism);
    CHECK(shaded > 1000);
    aniso_shade_span_rgb565(&cache, &t, &s, 0, 0, W, NULL, 0); /* nothing */
    aniso_texture_free(&t);
    aniso_cache_free(&cache);
    free(bytes);
  }
}

/* Bad input: the error, and the texture exactly as it was. */
static void test_errors(void) {
  static unsigned short px[2 * 8 * 8];
  aniso_mip_level L[4], M;
  aniso_texture t, before;
  aniso_allocator none;
  const void *p[4];
  int k;
  memset(&none, 0, sizeof none);
  p[0] = px, p[1] = px, p[2] = px, p[3] = px;
  chain_of(L, 4, 8, 8, p);
  memset(&t, 0x5A, sizeof t);
  before = t;
  CHECK(aniso_texture_view_mips_with(NULL, ANISO_STORAGE_RGB565, L, 1, 0, NULL) == ANISO_ERROR_NULL_POINTER);
  CHECK(aniso_texture_view_mips_with(&t, ANISO_STORAGE_RGB565, NULL, 1, 0, NULL) == ANISO_ERROR_NULL_POINTER);
  CHECK(aniso_texture_init_mips_as_with(&t, ANISO_STORAGE_RGB565, L, 1, 0, &none) == ANISO_ERROR_NULL_POINTER);
  M = L[0];
  M.pixels = NULL;
  CHECK(aniso_texture_view_mips_with(&t, ANISO_STORAGE_RGBA8, &M, 1, 0, NULL) == ANISO_ERROR_NULL_POINTER);
  for (k = -1; k <= 4; k++) { /* views of RGBA32F and RGBA16 too */
    if (k != ANISO_STORAGE_RGBA8 && k != ANISO_STORAGE_RGB565)
      CHECK_MSG(aniso_texture_view_mips_with(&t, (aniso_storage)k, L, 1, 0, NULL) == ANISO_ERROR_BAD_ENUM, "%d", k);
    if (k < 0 || k > ANISO_STORAGE_RGB565)
      CHECK(aniso_texture_init_mips_as_with(&t, (aniso_storage)k, L, 1, 0, NULL) == ANISO_ERROR_BAD_ENUM);
  }
  M = L[0];
  M.stride = 17; /* odd: not on a 565 value */
  CHECK(aniso_texture_init_mips_as_with(&t, ANISO_STORAGE_RGB565, &M, 1, 0, NULL) == ANISO_ERROR_BAD_STRIDE);
  M.stride = 14; /* shorter than a row of 8 */
  CHECK(aniso_texture_init_mips_as_with(&t, ANISO_STORAGE_RGB565, &M, 1, 0, NULL) == ANISO_ERROR_BAD_STRIDE);
  M.stride = -16;
  CHECK(aniso_texture_view_mips_with(&t, ANISO_STORAGE_RGB565, &M, 1, 0, NULL) == ANISO_ERROR_BAD_STRIDE);
  M.stride = 18; /* fine for a copy, not for a view (rows read in place, packed) */
  CHECK(aniso_texture_view_mips_with(&t, ANISO_STORAGE_RGB565, &M, 1, 0, NULL) == ANISO_ERROR_BAD_STRIDE);
  M.stride = 32;
  CHECK(aniso_texture_view_mips_with(&t, ANISO_STORAGE_RGBA8, &M, 1, 0, NULL) == ANISO_OK); /* exactly a row */
  aniso_texture_free(&t);
  memset(&t, 0x5A, sizeof t);
  M.stride = 18;
  M.w = 4; /* RGBA32F: 16 bytes a row, 18 is no multiple of a float */
  CHECK(aniso_texture_init_mips_as_with(&t, ANISO_STORAGE_RGBA32F, &M, 1, 0, NULL) == ANISO_ERROR_BAD_STRIDE);
  M = L[0];
  M.pixels = (const unsigned char *)(const void *)px + 1; /* 565 values off their alignment */
  CHECK(aniso_texture_view_mips_with(&t, ANISO_STORAGE_RGB565, &M, 1, 0, NULL) == ANISO_ERROR_BAD_STRIDE);
  M = L[0];
  M.w = 0;
  CHECK(aniso_texture_view_mips_with(&t, ANISO_STORAGE_RGB565, &M, 1, 0, NULL) == ANISO_ERROR_BAD_SIZE);
  CHECK(aniso_texture_view_mips_with(&t, ANISO_STORAGE_RGB565, L, 0, 0, NULL) == ANISO_ERROR_BAD_SIZE);
  CHECK(aniso_texture_view_mips_with(&t, ANISO_STORAGE_RGB565, L, 33, 0, NULL) == ANISO_ERROR_BAD_SIZE);
  L[2].w = 3; /* a chain of the wrong sizes */
  CHECK(aniso_texture_view_mips_with(&t, ANISO_STORAGE_RGB565, L, 3, 0, NULL) == ANISO_ERROR_BAD_SIZE);
  CHECK(aniso_texture_init_mips_as_with(&t, ANISO_STORAGE_RGBA8, L, 3, 0, NULL) == ANISO_ERROR_BAD_SIZE);
  chain_of(L, 4, 1, 1, p); /* a level after 1 x 1 */
  CHECK(aniso_texture_init_mips_as_with(&t, ANISO_STORAGE_RGB565, L, 2, 0, NULL) == ANISO_ERROR_BAD_SIZE);
  CHECK_MSG(memcmp(&t, &before, sizeof t) == 0, "a failed init changed the texture");
  aniso_shade_span_rgb565(NULL, NULL, NULL, 0, 0, 4, NULL, 0); /* NULL: nothing, no crash */
}

int main(void) {
  test_bytes();
  test_decode();
  test_rgba8_vs_rgba16();
  test_view_vs_built();
  test_view_huge();
  test_pyramid();
  test_rgb565_out();
  test_errors();
  return test_summary("test_storage");
}

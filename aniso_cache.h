/* aniso_cache.h - anisotropic texture filtering with cached ellipse coefficients.
   Single-file C99 library, no dependencies beyond the C library and libm.
   MIT license or public domain (your choice): see the end of this file.

   WHAT IT IS
   Heckbert's Elliptical Weighted Average (EWA) filter gives every screen pixel an
   ellipse in the texture: A U^2 + B U V + C V^2 = F. Computing A, B, C, F per pixel
   costs a dozen multiplications and several divisions. Romaniuk and Dudnyk (2016)
   observed that when many polygons share one projective map (a floor, a road, a
   wall), the coefficients depend only on the pixel position, so their intermediate
   results can be cached. This library implements their three caches, the two
   uncached baselines, and one more cache of ours (ANISO_CACHE_SEPARABLE), in float
   and double, plus a mip-mapped texture and the filters that consume the ellipses.

   BUILDING
   In exactly one C or C++ file:
       #define ANISO_CACHE_IMPLEMENTATION
       #include "aniso_cache.h"
   Every other file includes the header without the define. Link with -lm.

   CONFIGURATION (define before the #include that has ANISO_CACHE_IMPLEMENTATION)
       ANISO_CACHE_STATIC      every function static (private to that file)
       ANISO_MALLOC(size)      allocator; define ANISO_FREE(ptr) with it (both or neither)
       ANISO_FREE(ptr)
       ANISO_ASSERT(x)         internal consistency checks (default: assert from <assert.h>)
       ANISO_MAX_DIMENSION     largest width or height accepted (default 16384)

   USAGE
       aniso_map map;                       // screen (x, y) -> texture (u, v)
       aniso_map_from_quad(&map, screen_xy, tex_uv);
       aniso_cache cache;                   // may live on the stack
       aniso_cache_init(&cache, ANISO_CACHE_SEPARABLE, ANISO_FLOAT, &map, width, height);
       aniso_ellipse row[64];
       aniso_cache_ellipse_span(&cache, y, x, 64, row);   // per scanline, any thread
       ...
       aniso_cache_update(&cache, &next_map, width, height);  // next frame: rebuilds only
       aniso_cache_free(&cache);                               // what changed

   CONVENTIONS
   - Screen: x to the right, y down, row 0 at the top. Pixel (x, y) covers
     [x, x+1) x [y, y+1); its values are those at its centre (x + 0.5, y + 0.5).
   - Texture coordinates are normalized: u = 1 is one texture width, v = 1 one
     texture height; texel (i, j) is centred at ((i + 0.5)/w, (j + 0.5)/h); texture
     row j = 0 is the first row in memory.
   - The map is u = (a x + b y + c) / Dn, v = (d x + e y + f) / Dn with
     Dn = g x + h y + i. Where Dn <= 0 the pixel sees the plane at or beyond the
     horizon (or behind the eye): it has no footprint.
   - Derivatives are the exact (analytic) Jacobian of the map at the pixel centre.
     With the numerators (the paper's, corrected: errata 2 and 4)
         n1(y) = a i - c g + (a h - b g) y     du/dx = n1 / Dn^2
         n2(y) = d i - f g + (d h - e g) y     dv/dx = n2 / Dn^2
         n3(x) = b i - c h + (b g - a h) x     du/dy = n3 / Dn^2
         n4(x) = e i - f h + (e g - d h) x     dv/dy = n4 / Dn^2
     the ellipse coefficients are the paper's formula (2) with F's sign corrected:
         A = (n2^2 + n4^2) / Dn^4,  B = -2 (n1 n2 + n3 n4) / Dn^4,
         C = (n1^2 + n3^2) / Dn^4,  F = det(map)^2 / Dn^6 = (Ux Vy - Uy Vx)^2
     in normalized texture units. F is computed from the determinant (errata 5),
     so it is positive at every valid pixel however eccentric the ellipse. No
     reconstruction term is added here; the filters add it, in texel units.
   - A pixel with no valid footprint gets the invalid ellipse A = B = C = F = 0:
     Dn <= 0, or a coefficient that would not be finite in the chosen precision.

   THE METHODS (extra memory for a w x h cache, float / double)
     ANISO_CLASSIC                        0 / 0      u, v and the four derivatives per
                                                     pixel from the map, quotient rule
     ANISO_ACCELERATED                    0 / 0      row numerators once per row, column
                                                     numerators and Dn per pixel
     ANISO_CACHE_ELLIPSE          (paper 1)  16wh / 32wh        A, B, C, F per pixel
     ANISO_CACHE_NUMERATORS       (paper 2)  8(w+h) / 16(w+h)   n1, n2 per row, n3, n4
                                                                per column; Dn live
     ANISO_CACHE_NUMERATORS_DENOMINATORS (3) 8(w+h)+4wh / 16(w+h)+8wh   method 2 plus
                                                                Dn per pixel
     ANISO_CACHE_SEPARABLE        (ours)     12(w+h) / 24(w+h)  the row and column parts
                                  of A, B, C Dn^4 (errata 5): n2^2, -2 n1 n2, n1^2 per
                                  row and n4^2, -2 n3 n4, n3^2 per column; Dn live
   aniso_cache_bytes() returns exactly these figures, and they are exactly what the
   cache allocates (one allocation per cache; none for the first two methods).
   Every method gives the same coefficients to its precision's rounding: they differ
   only in what they keep and what they compute per pixel.

   ACCURACY
   Error measure: |dA|, |dB|, |dC| over (|A| + |C|), |dF| over ((|A| + |C|)/2)^2,
   against exact arithmetic. At every pixel whose centre lies at least 2 pixels in
   front of the horizon, at most 1e-4 for float and 1e-9 for double. Dn is the one
   ill-conditioned quantity (it vanishes at the horizon while its terms do not), so
   every method evaluates it in double, also for float caches; the remaining error
   grows like (|g x| + |h y| + |i|) / |Dn| times the precision's epsilon only in
   double. Closer to the horizon every value is finite and either valid (F > 0) or
   the invalid ellipse.

   DYNAMIC CACHING
   aniso_cache_update() compares the new map with what the cache was built from,
   group by group (row terms, column terms, denominators), and rebuilds only the
   groups that changed, keeping what a new size leaves valid. A map that differs only
   by a translation of (u, v), a texture scroll (see aniso_map_scroll), leaves every
   derivative unchanged: nothing is rebuilt. aniso_cache_last_rebuild() says what the
   last init or update computed (ANISO_REBUILT_* bits), aniso_cache_last_rebuild_counts()
   how many rows, columns and pixels.

   MEMORY AND THREADS
   The caller owns every struct (they may live on the stack); the library owns the
   memory behind a cache and frees it in aniso_cache_free(). A built cache is read
   only for queries: any number of threads may query one cache at once. init, update
   and free need exclusive access. There is no global state.

   ERRORS
   Functions that can fail return aniso_result; aniso_result_string() names it. On
   failure nothing is allocated and the object passed in is left exactly as it was.
*/
#ifndef ANISO_CACHE_H
#define ANISO_CACHE_H

#include <stddef.h>

#define ANISO_CACHE_VERSION_MAJOR 0
#define ANISO_CACHE_VERSION_MINOR 1
#define ANISO_CACHE_VERSION_PATCH 0
#define ANISO_CACHE_VERSION_STRING "0.1.0"

#ifndef ANISO_MAX_DIMENSION
#define ANISO_MAX_DIMENSION 16384
#endif

#ifndef ANISODEF
#ifdef ANISO_CACHE_STATIC
#define ANISODEF static
#elif defined(__cplusplus)
#define ANISODEF extern "C"
#else
#define ANISODEF extern
#endif
#endif

/* ---- results ------------------------------------------------------------ */

typedef enum aniso_result {
  ANISO_OK = 0,
  ANISO_ERROR_NULL_POINTER,     /* a required pointer argument is NULL */
  ANISO_ERROR_BAD_SIZE,         /* w or h <= 0 or > ANISO_MAX_DIMENSION, or the rectangle overflows int */
  ANISO_ERROR_NOT_FINITE,       /* a map coefficient is NaN or infinite */
  ANISO_ERROR_SINGULAR_MAP,     /* the map's determinant is zero or not finite */
  ANISO_ERROR_DEGENERATE_QUAD,  /* two equal or three collinear points, or a non-finite coordinate */
  ANISO_ERROR_OUT_OF_MEMORY,    /* ANISO_MALLOC returned NULL */
  ANISO_ERROR_BAD_ENUM,         /* a method, precision or other enum argument out of range */
  ANISO_ERROR_NOT_INITIALIZED,  /* a cache that was never initialized, or was freed */
  ANISO_ERROR_BAD_STRIDE        /* a stride other than 0 smaller than one row, or overflowing */
} aniso_result;

/* A short English description of r ("ok", "out of memory", ...); never NULL. */
ANISODEF const char *aniso_result_string(aniso_result r);

/* ---- the projective map --------------------------------------------------- */

/* u = (a x + b y + c) / (g x + h y + i),  v = (d x + e y + f) / (g x + h y + i) */
typedef struct aniso_map { double a, b, c, d, e, f, g, h, i; } aniso_map;

/* The map that sends screen point k = (screen_xy[2k], screen_xy[2k+1]) to
   (tex_uv[2k], tex_uv[2k+1]), k = 0..3 (Heckbert's square-to-quad construction,
   composed with its inverse). Its sign is chosen so that g x + h y + i > 0 inside
   the quad. The points go round the quad in order (either direction). */
ANISODEF aniso_result aniso_map_from_quad(aniso_map *map, const double screen_xy[8], const double tex_uv[8]);

/* 1 and (u, v) where g x + h y + i > 0 and both results are finite; 0 (nothing
   written) at or beyond the horizon, for a NULL argument or non-finite input. */
ANISODEF int aniso_map_uv(const aniso_map *map, double x, double y, double *u, double *v);

/* Adds (du, dv) to the texture coordinates the map gives: a texture scroll. The
   derivatives stay exactly the same, so aniso_cache_update rebuilds nothing. */
ANISODEF void aniso_map_scroll(aniso_map *map, double du, double dv);

/* ---- ellipse coefficients and their caches -------------------------------- */

typedef enum aniso_method {
  ANISO_CLASSIC,                        /* everything per pixel from formula (1); no cache */
  ANISO_ACCELERATED,                    /* the accelerated derivatives (corrected), no cache */
  ANISO_CACHE_ELLIPSE,                  /* paper's method 1: A, B, C, F for every pixel */
  ANISO_CACHE_NUMERATORS,               /* method 2: numerators per row and per column */
  ANISO_CACHE_NUMERATORS_DENOMINATORS,  /* method 3: method 2 plus one denominator per pixel */
  ANISO_CACHE_SEPARABLE                 /* ours, beyond the paper: errata 5, row terms + column terms */
} aniso_method;
#define ANISO_METHOD_COUNT 6

typedef enum aniso_precision { ANISO_FLOAT, ANISO_DOUBLE } aniso_precision;

/* F <= 0 (and A = B = C = 0) marks a pixel with no valid footprint. */
typedef struct aniso_ellipse { float A, B, C, F; } aniso_ellipse;
typedef struct aniso_ellipse_d { double A, B, C, F; } aniso_ellipse_d;

/* Extra memory the method keeps for a w x h cache, in bytes (see THE METHODS above).
   0 for ANISO_CLASSIC and ANISO_ACCELERATED, for a bad method or precision, for a
   size out of range, and where the count would overflow size_t. */
ANISODEF size_t aniso_cache_bytes(aniso_method method, aniso_precision precision, int w, int h);

/* What the last init or update computed (aniso_cache_last_rebuild bits). */
#define ANISO_REBUILT_CONSTANTS 1u  /* the derivative constants changed (every method) */
#define ANISO_REBUILT_ROWS      2u  /* per-row terms were computed */
#define ANISO_REBUILT_COLUMNS   4u  /* per-column terms were computed */
#define ANISO_REBUILT_PIXELS    8u  /* per-pixel values were computed (methods 1 and 3) */
#define ANISO_REBUILT_RESIZED  16u  /* the cache's memory was allocated anew */

/* The constants one group of cached terms was computed from (private). */
typedef struct aniso__terms {
  double n1_0, n1_y, n2_0, n2_y;  /* row numerators n(y) = n_0 + n_y * (y + 0.5) */
  double n3_0, n3_x, n4_0, n4_x;  /* column numerators n(x) = n_0 + n_x * (x + 0.5) */
  double g, h, i;                 /* denominator Dn = g (x + 0.5) + h (y + 0.5) + i */
  double a, b, c, d, e, f;        /* the rest of the normalized map (ANISO_CLASSIC) */
  double det;                     /* determinant of the normalized map */
} aniso__terms;

/* Public so that it can live on the stack or inside another struct; every field
   is private: use the functions. */
typedef struct aniso_cache {
  aniso_method method;
  aniso_precision precision;
  int x0, y0, w, h;        /* the screen rectangle covered */
  aniso_map map;           /* the current map, as given (texture coordinates) */
  aniso__terms terms;      /* what the stored terms were built from (normalized map) */
  void *memory;            /* row terms, column terms, per-pixel values: one block */
  size_t bytes;
  unsigned rebuilt;        /* ANISO_REBUILT_* of the last init or update */
  int rebuilt_rows, rebuilt_columns;
  size_t rebuilt_pixels;
  int initialized;
} aniso_cache;

/* Builds a cache for the screen rectangle [0, w) x [0, h). The cache struct must be
   new or freed (init does not free what it held). Cost: the whole cache's terms. */
ANISODEF aniso_result aniso_cache_init(aniso_cache *cache, aniso_method method, aniso_precision precision,
                                       const aniso_map *map, int w, int h);
/* A cache that covers only [x0, x0+w) x [y0, y0+h), e.g. one polygon's bounding box
   where every polygon has its own map. Queries still take screen coordinates;
   memory follows the rectangle. x0, y0 may be negative. */
ANISODEF aniso_result aniso_cache_init_rect(aniso_cache *cache, aniso_method method, aniso_precision precision,
                                            const aniso_map *map, int x0, int y0, int w, int h);
/* The paper's dynamic caching: rebuilds only what the new map or size invalidates
   (nothing for the same map and size or a texture scroll). Keeps the origin. On
   failure the cache keeps its previous, valid state. */
ANISODEF aniso_result aniso_cache_update(aniso_cache *cache, const aniso_map *map, int w, int h);
/* Frees the cache's memory and marks it uninitialized; NULL or a freed cache is fine. */
ANISODEF void aniso_cache_free(aniso_cache *cache);

/* 0 when the last init or update rebuilt nothing; otherwise ANISO_REBUILT_* bits. */
ANISODEF unsigned aniso_cache_last_rebuild(const aniso_cache *cache);
/* How many rows, columns and pixels of terms the last init or update computed
   (any pointer may be NULL). */
ANISODEF void aniso_cache_last_rebuild_counts(const aniso_cache *cache, int *rows, int *columns, size_t *pixels);

/* The ellipse of pixel (x, y), and of count pixels of row y from x0 (the hot path).
   Read-only and thread-safe. Pixels outside the cache's rectangle, a NULL or
   uninitialized cache, give the invalid ellipse; count <= 0 or a NULL out writes
   nothing. Any x0 and count are accepted. The _d variant returns double values (of
   float precision for a float cache); the float variant rounds a double cache's. */
ANISODEF void aniso_cache_ellipse(const aniso_cache *cache, int x, int y, aniso_ellipse *out);
ANISODEF void aniso_cache_ellipse_span(const aniso_cache *cache, int y, int x0, int count, aniso_ellipse *out);
ANISODEF void aniso_cache_ellipse_span_d(const aniso_cache *cache, int y, int x0, int count, aniso_ellipse_d *out);

/* ==== TEXTURE, PYRAMID, FILTERS, SPANS: declarations (filters section) ==== */

/* ==== end of filters declarations ==== */

/* ==== CHOOSING A METHOD: declarations (benchmarks section) ==== */

/* How aniso_choose_method decides. */
typedef enum aniso_choose {
  ANISO_CHOOSE_ESTIMATE,  /* from a fixed cost model; runs nothing, allocates nothing */
  ANISO_CHOOSE_MEASURE    /* times the candidates on this machine for a bounded time */
} aniso_choose;

/* The longest MEASURE may run, in milliseconds of the clock below (default 4). */
#ifndef ANISO_CHOOSE_MEASURE_MS
#define ANISO_CHOOSE_MEASURE_MS 4
#endif

/* The fastest method whose aniso_cache_bytes(method, precision, w, h) is at most
   memory_budget bytes: never one over budget, and with a budget of 0 one of the two
   methods that keep no memory (ANISO_CLASSIC, ANISO_ACCELERATED). "Fastest" means the
   cost of the span queries of a built cache (the cache is built once and queried
   every frame); with a map that changes every frame, the build counts too (see
   THE METHODS).
   ESTIMATE ranks the methods by a fixed model of their per-pixel cost, measured on
   a 64-bit desktop core for the library's portable build (see the benchmarks in the
   README): the arithmetic of each method plus what it reads per pixel, and for the
   per-pixel caches (methods 1 and 3) whether that exceeds a typical cache.
   MEASURE builds each candidate for a small strip of the screen (at most 1024 x 4
   pixels, a few hundred KB at most, freed before returning), then queries the
   candidates in turn, 64 pixels at a time, for at most ANISO_CHOOSE_MEASURE_MS of
   processor time by C's clock(); it falls back to ESTIMATE when that clock is
   missing or too coarse (coarser than 1/64 of the bound), when a strip cannot be
   allocated, or for an invalid size or precision. clock() counts the processor time
   of the whole process: call MEASURE while the program's other threads are idle
   (at start-up, say), or their work both shortens the bound and blurs the timing.
   A strip is hot in the processor's caches, so MEASURE sees the arithmetic, not
   the memory traffic of a full-screen method 1 or 3 cache; ESTIMATE models that
   traffic. Thread-safe; no global state. */
ANISODEF aniso_method aniso_choose_method(int w, int h, aniso_precision precision, size_t memory_budget,
                                          aniso_choose how);

/* ==== end of choosing declarations ==== */

#endif /* ANISO_CACHE_H */

/* ========================================================================== */
/* Stop here if you only want the API: the implementation follows.            */
/* ========================================================================== */

#ifdef ANISO_CACHE_IMPLEMENTATION
#ifndef ANISO_CACHE_IMPLEMENTATION_DONE
#define ANISO_CACHE_IMPLEMENTATION_DONE

#if defined(ANISO_MALLOC) != defined(ANISO_FREE)
#error "define both ANISO_MALLOC and ANISO_FREE, or neither"
#endif
#ifndef ANISO_MALLOC
#include <stdlib.h>
#define ANISO_MALLOC(size) malloc(size)
#define ANISO_FREE(ptr) free(ptr)
#endif
#ifndef ANISO_ASSERT
#include <assert.h>
#define ANISO_ASSERT(x) assert(x)
#endif
#include <math.h>
#include <float.h>
#include <limits.h>
#include <string.h>

/* Private helpers are static; in ANISO_CACHE_STATIC builds some may go unused. */
#if defined(__GNUC__) || defined(__clang__)
#define ANISO__PRIVATE static __attribute__((unused))
#else
#define ANISO__PRIVATE static
#endif

/* ==== CORE IMPLEMENTATION ==== */

/* ==== end of core implementation ==== */

/* ==== TEXTURE AND PYRAMID, FILTERS, SPANS: implementation (filters section) ==== */

/* ==== end of filters implementation ==== */

/* ==== CHOOSING A METHOD: implementation (benchmarks section) ==== */

#include <time.h>

/* The fixed model of ESTIMATE: nanoseconds per pixel of a span query on a built
   cache, for float and double, with the cache (if any) in the processor's caches;
   then the bytes each method reads per pixel, which cost more once the per-pixel
   array is larger than ANISO__CHOOSE_HOT_BYTES. Figures from `make bench`, portable
   -O2 build (README); only their order matters much. */
static const float aniso__choose_ns[ANISO_METHOD_COUNT][2] = {
  {4.0f, 4.4f},   /* ANISO_CLASSIC */
  {3.2f, 3.6f},   /* ANISO_ACCELERATED */
  {0.6f, 1.0f},   /* ANISO_CACHE_ELLIPSE */
  {2.8f, 3.2f},   /* ANISO_CACHE_NUMERATORS */
  {2.3f, 2.7f},   /* ANISO_CACHE_NUMERATORS_DENOMINATORS */
  {2.0f, 2.4f}    /* ANISO_CACHE_SEPARABLE */
};
static const float aniso__choose_pixel_bytes[ANISO_METHOD_COUNT] = {0, 0, 16, 0, 4, 0}; /* float; x2 double */
#define ANISO__CHOOSE_HOT_BYTES (1024.0f * 1024.0f) /* a typical L2 cache */
#define ANISO__CHOOSE_COLD_NS_PER_BYTE 0.08f       /* streaming from memory, about 12 GB/s */

/* Whether `method` fits the budget; the two methods without a cache always do. A
   cached method whose size is invalid or overflows (aniso_cache_bytes 0) does not. */
ANISO__PRIVATE int aniso__choose_fits(aniso_method method, aniso_precision precision, int w, int h,
                                      size_t budget) {
  size_t bytes;
  if (method == ANISO_CLASSIC || method == ANISO_ACCELERATED) return 1;
  bytes = aniso_cache_bytes(method, precision, w, h);
  return bytes != 0 && bytes <= budget;
}

ANISO__PRIVATE float aniso__choose_model_ns(aniso_method method, aniso_precision precision, int w, int h) {
  int d = precision == ANISO_DOUBLE;
  float ns = aniso__choose_ns[method][d];
  float per_pixel = aniso__choose_pixel_bytes[method] * (d ? 2.0f : 1.0f);
  if (per_pixel * (float)w * (float)h > ANISO__CHOOSE_HOT_BYTES) ns += per_pixel * ANISO__CHOOSE_COLD_NS_PER_BYTE;
  return ns;
}

ANISO__PRIVATE aniso_method aniso__choose_estimate(const aniso_method *cand, int n, aniso_precision precision,
                                                   int w, int h) {
  int k, best = 0;
  float best_ns = aniso__choose_model_ns(cand[0], precision, w, h);
  for (k = 1; k < n; k++) {
    float ns = aniso__choose_model_ns(cand[k], precision, w, h);
    if (ns < best_ns) {
      best = k;
      best_ns = ns;
    }
  }
  return cand[best];
}

/* Processor seconds by C's clock(); negative where the clock is unavailable. */
ANISO__PRIVATE double aniso__choose_seconds(void) {
  clock_t t = clock();
  if (t == (clock_t)-1) return -1.0;
  return (double)t / (double)CLOCKS_PER_SEC;
}

/* The clock's step in seconds (waits for two changes, at most a bounded number of
   reads); negative where it does not move. */
ANISO__PRIVATE double aniso__choose_clock_step(void) {
  double t0 = aniso__choose_seconds(), t1 = t0, t2;
  long k;
  if (t0 < 0.0) return -1.0;
  for (k = 0; k < 20000 && t1 == t0; k++) t1 = aniso__choose_seconds();
  t2 = t1;
  for (k = 0; k < 20000 && t2 == t1; k++) t2 = aniso__choose_seconds();
  return t2 > t1 ? t2 - t1 : -1.0;
}

/* One pass over the strip as a rasterizer does it, 64 pixels at a time; returns a
   value of the results so the work cannot be optimized away. */
ANISO__PRIVATE float aniso__choose_pass(const aniso_cache *c, aniso_precision precision, int y0, int w, int h) {
  aniso_ellipse buf[64];
  aniso_ellipse_d bufd[64];
  float sink = 0.0f;
  int y, x, n;
  for (y = y0; y < y0 + h; y++) {
    for (x = 0; x < w; x += 64) {
      n = w - x < 64 ? w - x : 64;
      if (precision == ANISO_DOUBLE) {
        aniso_cache_ellipse_span_d(c, y, x, n, bufd);
        sink += (float)bufd[(x + y) & (n - 1)].A;
      } else {
        aniso_cache_ellipse_span(c, y, x, n, buf);
        sink += buf[(x + y) & (n - 1)].A;
      }
    }
  }
  return sink;
}

ANISO__PRIVATE aniso_method aniso__choose_measure(const aniso_method *cand, int n, aniso_precision precision,
                                                  int w, int h) {
  aniso_cache caches[ANISO_METHOD_COUNT];
  aniso_method built[ANISO_METHOD_COUNT];
  double spent[ANISO_METHOD_COUNT];
  double bound = (double)ANISO_CHOOSE_MEASURE_MS / 1000.0, step, start, t0, t1, total = 0.0;
  volatile float sink = 0.0f;
  aniso_map map;
  int k, m = 0, best = 0, sw = w < 1024 ? w : 1024, sh = h < 4 ? h : 4, sy = h / 2 - sh / 2;
  step = aniso__choose_clock_step();
  if (step <= 0.0 || step > bound / 64.0) return aniso__choose_estimate(cand, n, precision, w, h);
  start = aniso__choose_seconds();
  /* A ground plane seen by a camera tilted down, horizon a little above the screen,
     the texture turned against the screen: every pixel valid, no ellipse axis-aligned. */
  map.a = 0.8; map.b = 0.3; map.c = 0.1 * w;  map.d = -0.3; map.e = 0.8; map.f = 0.2 * h;
  map.g = 0.0; map.h = 1.0 / h; map.i = 0.25;
  for (k = 0; k < n; k++) {
    if (aniso_cache_init_rect(&caches[m], cand[k], precision, &map, 0, sy, sw, sh) == ANISO_OK) {
      sink = sink + aniso__choose_pass(&caches[m], precision, sy, sw, sh); /* warm-up */
      built[m] = cand[k];
      spent[m++] = 0.0;
    }
  }
  if (m == 0) return aniso__choose_estimate(cand, n, precision, w, h);
  /* Rounds of one pass per candidate in turn, so that a change of machine load hits
     them all alike, until the bound. */
  while (aniso__choose_seconds() - start < bound) {
    for (k = 0; k < m; k++) {
      t0 = aniso__choose_seconds();
      sink = sink + aniso__choose_pass(&caches[k], precision, sy, sw, sh);
      t1 = aniso__choose_seconds();
      spent[k] += t1 - t0;
      total += t1 - t0;
    }
  }
  for (k = 1; k < m; k++)
    if (spent[k] < spent[best]) best = k;
  for (k = 0; k < m; k++) aniso_cache_free(&caches[k]);
  (void)sink;
  /* Too few clock steps to tell the candidates apart: use the model. */
  if (total < 32.0 * step) return aniso__choose_estimate(cand, n, precision, w, h);
  return built[best];
}

ANISODEF aniso_method aniso_choose_method(int w, int h, aniso_precision precision, size_t memory_budget,
                                          aniso_choose how) {
  static const aniso_method all[ANISO_METHOD_COUNT] = {
    ANISO_CLASSIC, ANISO_ACCELERATED, ANISO_CACHE_ELLIPSE, ANISO_CACHE_NUMERATORS,
    ANISO_CACHE_NUMERATORS_DENOMINATORS, ANISO_CACHE_SEPARABLE};
  aniso_method cand[ANISO_METHOD_COUNT];
  int k, n = 0;
  int valid = w > 0 && h > 0 && w <= ANISO_MAX_DIMENSION && h <= ANISO_MAX_DIMENSION &&
              (precision == ANISO_FLOAT || precision == ANISO_DOUBLE);
  if (!valid) return ANISO_ACCELERATED; /* keeps no memory, and the faster of the two */
  for (k = 0; k < ANISO_METHOD_COUNT; k++)
    if (aniso__choose_fits(all[k], precision, w, h, memory_budget)) cand[n++] = all[k];
  if (how == ANISO_CHOOSE_MEASURE) return aniso__choose_measure(cand, n, precision, w, h);
  return aniso__choose_estimate(cand, n, precision, w, h);
}

/* ==== end of choosing implementation ==== */

#endif /* ANISO_CACHE_IMPLEMENTATION_DONE */
#endif /* ANISO_CACHE_IMPLEMENTATION */

/*
   VERSION HISTORY
     0.1.0  first release: map, six coefficient methods in float and double.

   LICENSE
   This software is available under either of two licenses; choose the one you like.
   ---------------------------------------------------------------------------------
   A - MIT License. Copyright (c) 2026 the aniso_cache authors.
   Permission is hereby granted, free of charge, to any person obtaining a copy of
   this software and associated documentation files (the "Software"), to deal in the
   Software without restriction, including without limitation the rights to use,
   copy, modify, merge, publish, distribute, sublicense, and/or sell copies of the
   Software, and to permit persons to whom the Software is furnished to do so,
   subject to the following conditions: The above copyright notice and this
   permission notice shall be included in all copies or substantial portions of the
   Software. THE SOFTWARE IS PROVIDED "AS IS", WITHOUT WARRANTY OF ANY KIND, EXPRESS
   OR IMPLIED, INCLUDING BUT NOT LIMITED TO THE WARRANTIES OF MERCHANTABILITY,
   FITNESS FOR A PARTICULAR PURPOSE AND NONINFRINGEMENT. IN NO EVENT SHALL THE
   AUTHORS OR COPYRIGHT HOLDERS BE LIABLE FOR ANY CLAIM, DAMAGES OR OTHER LIABILITY,
   WHETHER IN AN ACTION OF CONTRACT, TORT OR OTHERWISE, ARISING FROM, OUT OF OR IN
   CONNECTION WITH THE SOFTWARE OR THE USE OR OTHER DEALINGS IN THE SOFTWARE.
   ---------------------------------------------------------------------------------
   B - Public Domain (www.unlicense.org). Anyone is free to copy, modify, publish,
   use, compile, sell, or distribute this software, either in source code form or as
   a compiled binary, for any purpose, commercial or non-commercial, and by any
   means. In jurisdictions that recognize copyright laws, the author or authors of
   this software dedicate any and all copyright interest in the software to the
   public domain.
*/

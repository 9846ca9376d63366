/* raster.h - a small scanline rasterizer for convex polygons, for the aniso_cache
   examples. Not part of the library.

   Coverage follows the library's pixel convention: pixel (x, y) is drawn when its
   centre (x + 0.5, y + 0.5) lies inside the polygon, with the top-left rule for
   centres exactly on an edge: on a left or top edge they are in, on a right or
   bottom edge out. So polygons that share an edge cover every pixel along it exactly
   once: no gaps, no pixel shaded twice (tests/test_raster.c checks this).

   Each edge's crossing with a scanline is computed from the edge's endpoints taken
   in a fixed order (upper endpoint first), so two polygons sharing an edge compute
   bit-identical crossings whatever their winding. */
#ifndef ANISO_EXAMPLES_RASTER_H
#define ANISO_EXAMPLES_RASTER_H

#include <math.h>

#if defined(__GNUC__) || defined(__clang__)
#define RASTER__API static __attribute__((unused))
#else
#define RASTER__API static
#endif

/* Called once per covered run of a row: pixels x0 .. x0 + count - 1 of row y. */
typedef void (*raster_span_fn)(void *user, int y, int x0, int count);

/* First pixel index whose centre is at or after coordinate c, clamped to [lo, hi]. */
static int raster__first_centre(double c, int lo, int hi) {
  double k = ceil(c - 0.5);
  if (!(k > lo)) return lo;  /* also catches NaN */
  if (k > hi) return hi;
  return (int)k;
}

/* Rasterizes the convex polygon xy[0..2n-1] (n points (x, y), either winding) into the
   screen [0, w) x [0, h), calling span for each covered run. Polygons with a
   non-finite coordinate or fewer than 3 points draw nothing. */
RASTER__API void raster_convex(const double *xy, int n, int w, int h, raster_span_fn span, void *user) {
  double ymin, ymax;
  int k, y, y0, y1;
  if (n < 3 || w <= 0 || h <= 0) return;
  ymin = ymax = xy[1];
  for (k = 0; k < n; k++) {
    if (!isfinite(xy[2 * k]) || !isfinite(xy[2 * k + 1])) return;
    if (xy[2 * k + 1] < ymin) ymin = xy[2 * k + 1];
    if (xy[2 * k + 1] > ymax) ymax = xy[2 * k + 1];
  }
  /* Rows whose centre lies in [ymin, ymax): top edge in, bottom edge out. */
  y0 = raster__first_centre(ymin, 0, h);
  y1 = raster__first_centre(ymax, 0, h);
  for (y = y0; y < y1; y++) {
    double yc = y + 0.5, xl = HUGE_VAL, xr = -HUGE_VAL;
    int x0, x1;
    for (k = 0; k < n; k++) {
      const double *p = xy + 2 * k, *q = xy + 2 * ((k + 1) % n);
      double x;
      if (p[1] == q[1]) continue;  /* horizontal edges bound rows, not runs */
      if (p[1] > q[1]) {
        const double *t = p;
        p = q;
        q = t;
      }
      /* Half-open in y as well, so a vertex between two edges counts once. */
      if (yc < p[1] || yc >= q[1]) continue;
      x = p[0] + (yc - p[1]) * (q[0] - p[0]) / (q[1] - p[1]);
      if (x < xl) xl = x;
      if (x > xr) xr = x;
    }
    if (!(xl < xr)) continue;
    /* Centres in [xl, xr): left edge in, right edge out. */
    x0 = raster__first_centre(xl, 0, w);
    x1 = raster__first_centre(xr, 0, w);
    if (x1 > x0) span(user, y, x0, x1 - x0);
  }
}

#endif /* ANISO_EXAMPLES_RASTER_H */

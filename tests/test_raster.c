/* The examples' convex-polygon rasterizer (examples/raster.h): polygons that share
   edges cover every pixel exactly once, and what one polygon covers is exactly the set
   of pixel centres inside it (top-left rule on the edges). */
#include <math.h>
#include <string.h>
#include "tests/test.h"
#include "examples/raster.h"

#define W 64
#define H 48
static unsigned char counts[H][W];

static void count_span(void *user, int y, int x0, int count) {
  int x;
  (void)user;
  CHECK_MSG(y >= 0 && y < H && x0 >= 0 && count > 0 && x0 + count <= W, "span out of the screen");
  for (x = x0; x < x0 + count; x++) counts[y][x]++;
}

static unsigned seed = 2024u;
static double uniform(void) {
  seed = seed * 1664525u + 1013904223u;
  return (seed >> 8) * (1.0 / 16777216.0);
}

/* Coordinates on a half-pixel lattice put many vertices and edges exactly on pixel
   centres: the ties the fill rule must settle. */
static double snap(double c, int snapped) { return snapped ? floor(c * 2.0 + 0.5) * 0.5 : c; }

/* Signed area twice over (p, q, r): > 0 when r is left of p->q in a y-down screen. */
static double orient(const double *p, const double *q, const double *r) {
  return (q[0] - p[0]) * (r[1] - p[1]) - (q[1] - p[1]) * (r[0] - p[0]);
}

/* A random convex polygon (points on an ellipse, in angle order, some pushed off
   screen), fanned into triangles around an interior point: the triangles must tile
   exactly the pixels the whole polygon covers. */
/* 1 when poly[0..n-1] is strictly convex and c strictly inside it (snapping to the
   lattice may break either; such a draw is thrown away). */
static int strictly_convex_around(const double *poly, int n, const double *c, double *orientation) {
  int k, pos = 0, neg = 0;
  for (k = 0; k < n; k++) {
    double o = orient(poly + 2 * k, poly + 2 * ((k + 1) % n), poly + 2 * ((k + 2) % n));
    double oc = orient(poly + 2 * k, poly + 2 * ((k + 1) % n), c);
    pos += o > 0.0 && oc > 0.0;
    neg += o < 0.0 && oc < 0.0;
  }
  *orientation = pos == n ? 1.0 : -1.0;
  return pos == n || neg == n;
}

static void test_fan(int snapped) {
  double poly[2 * 12], tri[6], c[2], orientation;
  unsigned char whole[H][W];
  int n, k, x, y, once = 1, same = 1, inside_ok = 1;
  do {
    double cx = uniform() * W, cy = uniform() * H, rx = 4.0 + uniform() * 40.0, ry = 4.0 + uniform() * 30.0;
    double phase = uniform() * 6.283185307179586;
    n = 3 + (int)(uniform() * 9.0);
    c[0] = c[1] = 0.0;
    for (k = 0; k < n; k++) {
      double a = phase + 6.283185307179586 * k / n;
      poly[2 * k] = snap(cx + rx * cos(a), snapped);
      poly[2 * k + 1] = snap(cy + ry * sin(a), snapped);
      c[0] += poly[2 * k] / n;
      c[1] += poly[2 * k + 1] / n;
    }
    c[0] = snap(c[0], snapped);
    c[1] = snap(c[1], snapped);
  } while (!strictly_convex_around(poly, n, c, &orientation));

  memset(counts, 0, sizeof counts);
  raster_convex(poly, n, W, H, count_span, NULL);
  memcpy(whole, counts, sizeof whole);

  memset(counts, 0, sizeof counts);
  for (k = 0; k < n; k++) {
    tri[0] = c[0];
    tri[1] = c[1];
    tri[2] = poly[2 * k];
    tri[3] = poly[2 * k + 1];
    tri[4] = poly[2 * ((k + 1) % n)];
    tri[5] = poly[2 * ((k + 1) % n) + 1];
    raster_convex(tri, 3, W, H, count_span, NULL);
  }
  for (y = 0; y < H; y++) {
    for (x = 0; x < W; x++) {
      double p[2];
      int j, in = 1, out = 0;
      once &= counts[y][x] <= 1;
      same &= counts[y][x] == whole[y][x];
      /* Centres strictly inside must be covered, strictly outside must not. */
      p[0] = x + 0.5;
      p[1] = y + 0.5;
      for (j = 0; j < n; j++) {
        double o = orient(poly + 2 * j, poly + 2 * ((j + 1) % n), p);
        double s = orientation * o;
        if (s <= 0.0) in = 0;
        if (s < 0.0) out = 1;
      }
      if (in) inside_ok &= whole[y][x] == 1;
      if (out) inside_ok &= whole[y][x] == 0;
    }
  }
  CHECK_MSG(once, "a pixel was covered twice by the fan (snapped %d)", snapped);
  CHECK_MSG(same, "the fan and the whole polygon cover different pixels (snapped %d)", snapped);
  CHECK_MSG(inside_ok, "coverage disagrees with the pixel centres (snapped %d)", snapped);
}

int main(void) {
  int t;
  for (t = 0; t < 400; t++) test_fan(t & 1);
  {
    /* A 2 x 2 square on pixel edges covers exactly 4 pixels; its two triangles too. */
    const double sq[8] = {1, 1, 3, 1, 3, 3, 1, 3};
    const double t1[6] = {1, 1, 3, 1, 3, 3}, t2[6] = {1, 1, 3, 3, 1, 3};
    int total = 0, x, y;
    memset(counts, 0, sizeof counts);
    raster_convex(sq, 4, W, H, count_span, NULL);
    for (y = 0; y < H; y++)
      for (x = 0; x < W; x++) total += counts[y][x];
    CHECK(total == 4 && counts[1][1] == 1 && counts[2][2] == 1);
    memset(counts, 0, sizeof counts);
    raster_convex(t1, 3, W, H, count_span, NULL);
    raster_convex(t2, 3, W, H, count_span, NULL);
    total = 0;
    for (y = 0; y < H; y++)
      for (x = 0; x < W; x++) total += counts[y][x];
    CHECK(total == 4 && counts[1][1] == 1 && counts[1][2] == 1 && counts[2][1] == 1 && counts[2][2] == 1);
  }
  {
    /* Huge, non-finite and degenerate input: no span outside the screen, no crash. */
    const double huge[6] = {-1e300, -1e300, 1e300, -1e300, 0, 1e300};
    const double nan_pt[6] = {0, 0, 10, 0, (double)NAN, 10};
    const double line[6] = {0, 0, 5, 5, 10, 10};
    memset(counts, 0, sizeof counts);
    raster_convex(huge, 3, W, H, count_span, NULL);
    CHECK(counts[0][0] == 1 && counts[H - 1][W - 1] == 1);
    memset(counts, 0, sizeof counts);
    raster_convex(nan_pt, 3, W, H, count_span, NULL);
    raster_convex(line, 3, W, H, count_span, NULL);
    raster_convex(line, 2, W, H, count_span, NULL);
    CHECK(counts[0][0] == 0 && counts[5][5] == 0);
  }
  return test_summary("test_raster");
}

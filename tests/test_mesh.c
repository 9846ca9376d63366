/* Triangles and a caller's derivatives: aniso_map_from_triangle against the plane map of
   the plane the triangle lies on, aniso_ellipse_from_derivatives against the caches. */
#include <stdlib.h>
#include <string.h>
#include <math.h>

/* the implementation: tests/aniso_impl.c, linked (one object per configuration) */
#include "aniso_cache.h"
#include "test.h"
#include "../examples/raster.h"
#include "../examples/scene.h"
#include "../examples/mesh.h"

static unsigned long long rng_state = 0x2545F4914F6CDD1Dull;
static double rnd(double lo, double hi) {
  rng_state = rng_state * 6364136223846793005ull + 1442695040888963407ull;
  return lo + (hi - lo) * (double)(rng_state >> 11) * (1.0 / 9007199254740992.0);
}

/* A random scene camera over the ground z = 0, looking somewhat down, as the
   clip_from_world matrix aniso_map_from_plane takes (row-major, clip = M p): camera
   coordinates (right, down, forward) . (p - eye), then clip x = (2 f / w) xc + (2 cx / w - 1) zc,
   clip y = -(2 f / h) yc + (1 - 2 cy / h) zc, clip w = zc (clip z is not used). */
static void random_camera(double M[16], int w, int h) {
  scene_camera cam;
  double right[3], down[3], fwd[3], row[3][3];
  int r, k;
  scene_camera_init(&cam, w, h, rnd(0.6, 1.6));
  cam.pos[0] = rnd(-5, 5); cam.pos[1] = rnd(-5, 5); cam.pos[2] = rnd(0.5, 4);
  cam.yaw = rnd(-3, 3);
  cam.pitch = rnd(0.1, 1.0);
  scene_camera_basis(&cam, right, down, fwd);
  for (k = 0; k < 3; k++) {
    row[0][k] = 2 * cam.focal / w * right[k];
    row[1][k] = -2 * cam.focal / h * down[k];
    row[2][k] = fwd[k];
  }
  memset(M, 0, 16 * sizeof(double));
  for (r = 0; r < 3; r++) {
    int out = r == 2 ? 3 : r;
    for (k = 0; k < 3; k++) M[4 * out + k] = row[r][k];
    M[4 * out + 3] = -(row[r][0] * cam.pos[0] + row[r][1] * cam.pos[1] + row[r][2] * cam.pos[2]);
  }
  M[10] = 1.0;
}

/* Plane point (s, t) through the camera to screen (x, y) and 1 / clip w; 0 behind the eye. */
static int project(const double M[16], int w, int h, const double O[3], const double U[3], const double W[3],
                   double s, double t, double *x, double *y, double *inv_w) {
  double p[3], clip[4];
  int i;
  for (i = 0; i < 3; i++) p[i] = O[i] + s * U[i] + t * W[i];
  for (i = 0; i < 4; i++) clip[i] = M[4 * i] * p[0] + M[4 * i + 1] * p[1] + M[4 * i + 2] * p[2] + M[4 * i + 3];
  if (!(clip[3] > 1e-3)) return 0;
  *x = (clip[0] / clip[3] + 1) * w / 2;
  *y = (1 - clip[1] / clip[3]) * h / 2;
  *inv_w = 1 / clip[3];
  return 1;
}

static double rel(double a, double b) { return fabs(a - b) / fmax(1.0, fmax(fabs(a), fabs(b))); }

static void test_triangle_matches_plane(void) {
  int trial, tried = 0, worse = 0, vertex_bad = 0, k;
  double worst = 0.0, worst_vertex = 0.0, worst_dn = 0.0;
  const int w = 640, h = 480;
  for (trial = 0; trial < 1000; trial++) {
    double M[16], O[3], U[3], W[3], st[6], xy[6], iw[3];
    aniso_map plane, tri;
    random_camera(M, w, h);
    O[0] = rnd(-1, 1); O[1] = rnd(-1, 1); O[2] = 0;
    U[0] = rnd(0.5, 2); U[1] = rnd(-0.5, 0.5); U[2] = 0;
    W[0] = rnd(-0.5, 0.5); W[1] = rnd(0.5, 2); W[2] = 0;
    if (aniso_map_from_plane(&plane, M, w, h, O, U, W) != ANISO_OK) continue;
    for (k = 0; k < 3; k++) {
      st[2 * k] = rnd(-3, 3);
      st[2 * k + 1] = rnd(-3, 3);
      if (!project(M, w, h, O, U, W, st[2 * k], st[2 * k + 1], &xy[2 * k], &xy[2 * k + 1], &iw[k])) break;
      /* near the viewport: a sliver reaching thousands of pixels off screen loses digits to its input's rounding */
      if (fabs(xy[2 * k] - 0.5 * w) > w || fabs(xy[2 * k + 1] - 0.5 * h) > h) break;
    }
    if (k < 3) continue;
    if (aniso_map_from_triangle(&tri, xy, iw, st) != ANISO_OK) continue;
    tried++;
    for (k = 0; k < 3; k++) { /* the vertices' own uv, and Dn = inv_w there */
      double u, v;
      if (!aniso_map_uv(&tri, xy[2 * k], xy[2 * k + 1], &u, &v)) { vertex_bad++; continue; }
      worst_vertex = fmax(worst_vertex, fmax(rel(u, st[2 * k]), rel(v, st[2 * k + 1])));
      worst_dn = fmax(worst_dn, fabs(tri.g * xy[2 * k] + tri.h * xy[2 * k + 1] + tri.i - iw[k]) / iw[k]);
    }
    for (k = 0; k < 20; k++) { /* interior points: barycentric in screen space */
      double b0 = rnd(0.01, 1), b1 = rnd(0.01, 1), b2 = rnd(0.01, 1), sum = b0 + b1 + b2, x, y, u0, v0, u1, v1;
      b0 /= sum; b1 /= sum; b2 /= sum;
      x = b0 * xy[0] + b1 * xy[2] + b2 * xy[4];
      y = b0 * xy[1] + b1 * xy[3] + b2 * xy[5];
      if (!aniso_map_uv(&plane, x, y, &u0, &v0) || !aniso_map_uv(&tri, x, y, &u1, &v1)) { worse++; continue; }
      worst = fmax(worst, fmax(rel(u0, u1), rel(v0, v1)));
    }
  }
  CHECK_MSG(tried >= 100, "only %d triangles in front of the camera, near the viewport", tried);
  CHECK_MSG(worse == 0, "%d interior points without uv", worse);
  CHECK_MSG(worst <= 1e-12, "triangle vs plane map: worst relative difference %.3g", worst);
  CHECK_MSG(vertex_bad == 0 && worst_vertex <= 1e-12, "vertices: %d without uv, worst %.3g", vertex_bad, worst_vertex);
  CHECK_MSG(worst_dn <= 1e-12, "Dn at the vertices differs from inv_w by %.3g", worst_dn);
}

static void test_triangle_affine_and_errors(void) {
  double xy[6] = {10, 20, 300, 40, 120, 250}, iw[3] = {0.5, 0.5, 0.5}, uv[6] = {0, 0, 2, 0.5, 0.25, 3};
  double x = 0.2 * xy[0] + 0.5 * xy[2] + 0.3 * xy[4], y = 0.2 * xy[1] + 0.5 * xy[3] + 0.3 * xy[5], u, v, bad[6];
  aniso_map m, before;
  int k;
  CHECK(aniso_map_from_triangle(&m, xy, iw, uv) == ANISO_OK);
  CHECK(m.g == 0.0 && m.h == 0.0 && m.i > 0.0); /* affine: constant denominator */
  CHECK(aniso_map_uv(&m, x, y, &u, &v) && fabs(u - (0.5 * 2 + 0.3 * 0.25)) < 1e-13 && fabs(v - (0.5 * 0.5 + 0.3 * 3)) < 1e-13);
  memset(&before, 0x5A, sizeof(before));
  m = before;
  CHECK(aniso_map_from_triangle(NULL, xy, iw, uv) == ANISO_ERROR_NULL_POINTER);
  CHECK(aniso_map_from_triangle(&m, NULL, iw, uv) == ANISO_ERROR_NULL_POINTER);
  CHECK(aniso_map_from_triangle(&m, xy, NULL, uv) == ANISO_ERROR_NULL_POINTER);
  CHECK(aniso_map_from_triangle(&m, xy, iw, NULL) == ANISO_ERROR_NULL_POINTER);
  for (k = 0; k < 6; k++) {
    memcpy(bad, xy, sizeof(bad));
    bad[k] = k % 2 ? (double)NAN : (double)INFINITY;
    CHECK(aniso_map_from_triangle(&m, bad, iw, uv) == ANISO_ERROR_NOT_FINITE);
    memcpy(bad, uv, sizeof(bad));
    bad[k] = (double)NAN;
    CHECK(aniso_map_from_triangle(&m, xy, iw, bad) == ANISO_ERROR_NOT_FINITE);
  }
  for (k = 0; k < 3; k++) {
    double w2[3] = {0.5, 0.5, 0.5};
    w2[k] = (double)NAN;
    CHECK(aniso_map_from_triangle(&m, xy, w2, uv) == ANISO_ERROR_NOT_FINITE);
    w2[k] = 0.0;
    CHECK(aniso_map_from_triangle(&m, xy, w2, uv) == ANISO_ERROR_BEHIND_CAMERA);
    w2[k] = -1.0;
    CHECK(aniso_map_from_triangle(&m, xy, w2, uv) == ANISO_ERROR_BEHIND_CAMERA);
  }
  { /* zero area on screen (collinear, two equal points), in the texture (collinear, one uv) */
    double line[6] = {0, 0, 10, 10, 25, 25}, same[6] = {5, 5, 5, 5, 100, 3};
    double uv_line[6] = {0, 0, 1, 2, 2, 4}, uv_point[6] = {0.3, 0.7, 0.3, 0.7, 0.3, 0.7};
    CHECK(aniso_map_from_triangle(&m, line, iw, uv) == ANISO_ERROR_DEGENERATE_QUAD);
    CHECK(aniso_map_from_triangle(&m, same, iw, uv) == ANISO_ERROR_DEGENERATE_QUAD);
    CHECK(aniso_map_from_triangle(&m, xy, iw, uv_line) == ANISO_ERROR_DEGENERATE_QUAD);
    CHECK(aniso_map_from_triangle(&m, xy, iw, uv_point) == ANISO_ERROR_DEGENERATE_QUAD);
  }
  CHECK(memcmp(&m, &before, sizeof(m)) == 0);
  CHECK(strcmp(aniso_result_string(ANISO_ERROR_BEHIND_CAMERA), "unknown aniso_result") != 0);
}

/* The contract's error measure (test_core's): differences over the ellipse's scale. */
static double ellipse_error(const aniso_ellipse *r, const aniso_ellipse *e) {
  double sc = fabs((double)r->A) + fabs((double)r->C);
  double d = fmax(fmax(fabs((double)(e->A - r->A)), fabs((double)(e->B - r->B))), fabs((double)(e->C - r->C))) / sc;
  return fmax(d, fabs((double)(e->F - r->F)) / (sc * sc / 4));
}

/* For random camera maps and pixels, the exact Jacobian at the pixel centre fed to
   aniso_ellipse_from_derivatives gives the caches' ellipse (float tolerance 1e-4). */
static void test_ellipse_from_derivatives(void) {
  const int w = 320, h = 240;
  int trial, compared = 0, k, invalid_mismatch = 0;
  double worst = 0.0;
  for (trial = 0; trial < 40; trial++) {
    double M[16], O[3] = {0.3, -0.2, 0}, U[3], W[3];
    aniso_map m;
    aniso_cache caches[2];
    random_camera(M, w, h);
    U[0] = rnd(0.5, 2); U[1] = rnd(-0.5, 0.5); U[2] = 0;
    W[0] = rnd(-0.5, 0.5); W[1] = rnd(0.5, 2); W[2] = 0;
    if (aniso_map_from_plane(&m, M, w, h, O, U, W) != ANISO_OK) continue;
    if (aniso_cache_init(&caches[0], ANISO_CLASSIC, ANISO_FLOAT, &m, w, h) != ANISO_OK) continue;
    if (aniso_cache_init(&caches[1], ANISO_CACHE_SEPARABLE, ANISO_DOUBLE, &m, w, h) != ANISO_OK) {
      aniso_cache_free(&caches[0]);
      continue;
    }
    for (k = 0; k < 200; k++) {
      int x = (int)rnd(0, w), y = (int)rnd(0, h), c;
      double xc = x + 0.5, yc = y + 0.5, dn = m.g * xc + m.h * yc + m.i;
      double nu = m.a * xc + m.b * yc + m.c, nv = m.d * xc + m.e * yc + m.f, dn2 = dn * dn;
      double ux = (m.a * dn - m.g * nu) / dn2, vx = (m.d * dn - m.g * nv) / dn2;
      double uy = (m.b * dn - m.h * nu) / dn2, vy = (m.e * dn - m.h * nv) / dn2;
      aniso_ellipse mine, theirs;
      aniso_ellipse_from_derivatives((float)ux, (float)vx, (float)uy, (float)vy, &mine);
      for (c = 0; c < 2; c++) {
        aniso_cache_ellipse(&caches[c], x, y, &theirs);
        if (dn < 2 * sqrt(m.g * m.g + m.h * m.h)) continue; /* within 2 pixels of the horizon */
        if (theirs.F > 0.0f && mine.F > 0.0f) {
          worst = fmax(worst, ellipse_error(&theirs, &mine));
          compared++;
        } else if ((theirs.F > 0.0f) != (mine.F > 0.0f)) {
          invalid_mismatch++;
        }
      }
    }
    aniso_cache_free(&caches[0]);
    aniso_cache_free(&caches[1]);
  }
  CHECK_MSG(compared > 4000, "only %d pixels compared", compared);
  CHECK_MSG(worst <= 1e-4, "ellipse from derivatives vs caches: worst error %.3g", worst);
  CHECK_MSG(invalid_mismatch == 0, "%d pixels valid on one side only", invalid_mismatch);
  { /* invalid: zero determinant, non-finite; valid: a circle of radius 1/8 */
    aniso_ellipse e, before;
    float inf = (float)INFINITY, nan = (float)NAN;
    aniso_ellipse_from_derivatives(0.125f, 0.0f, 0.0f, 0.125f, &e);
    CHECK(e.A == 0.015625f && e.B == 0.0f && e.C == 0.015625f && e.F == 0.015625f * 0.015625f);
    aniso_ellipse_from_derivatives(0.1f, 0.2f, 0.2f, 0.4f, &e); /* parallel: zero determinant */
    CHECK(e.A == 0.0f && e.B == 0.0f && e.C == 0.0f && e.F == 0.0f);
    aniso_ellipse_from_derivatives(0.0f, 0.0f, 0.0f, 0.0f, &e);
    CHECK(e.A == 0.0f && e.F == 0.0f);
    aniso_ellipse_from_derivatives(nan, 0.0f, 0.0f, 1.0f, &e);
    CHECK(e.A == 0.0f && e.B == 0.0f && e.C == 0.0f && e.F == 0.0f);
    aniso_ellipse_from_derivatives(1.0f, 0.0f, 0.0f, inf, &e);
    CHECK(e.A == 0.0f && e.B == 0.0f && e.C == 0.0f && e.F == 0.0f);
    aniso_ellipse_from_derivatives(3e19f, 0.0f, 0.0f, 3e19f, &e); /* F beyond float's range */
    CHECK(e.A == 0.0f && e.F == 0.0f);
    before = e;
    aniso_ellipse_from_derivatives(1.0f, 0.0f, 0.0f, 1.0f, NULL);
    CHECK(memcmp(&e, &before, sizeof(e)) == 0);
  }
}

/* The z-buffer's promise: no triangle covering a pixel is nearer (a larger 1/z at the
   pixel centre) than the one that drew it. */
typedef struct depth_check { const mesh_frame *f; const aniso_map *map; long nearer, covered; } depth_check;
static void depth_run(void *user, int y, int x0, int count) {
  depth_check *d = (depth_check *)user;
  int x;
  for (x = x0; x < x0 + count; x++) {
    float z = (float)(d->map->g * (x + 0.5) + d->map->h * (y + 0.5) + d->map->i);
    d->nearer += z > d->f->depth[(size_t)y * (size_t)d->f->w + (size_t)x];
    d->covered++;
  }
}

/* examples/mesh.h at a small size: every drawn pixel equals a per-pixel reference, its
   triangle's map at the pixel centre (u, v rounded to float), a classic ellipse there and
   aniso_sample, within 2e-3 (the float coordinates move a sharp checker edge a little);
   both kinds of triangles (rectangle cache, live) are drawn; the near ones are clipped. */
static void test_mesh_render(void) {
  const int w = 200, h = 112;
  mesh_terrain terrain;
  mesh_frame frame;
  scene_camera cam;
  aniso_texture tex;
  aniso_sampler s;
  int filter, x, y;
  CHECK(mesh_terrain_init(&terrain, 20, 10, 40.0, -6.0, 60.0) && mesh_frame_init(&frame, w, h, terrain.triangles));
  CHECK(scene_texture(&tex, "checker", 64, 4) == ANISO_OK);
  mesh_view(&cam, w, h);
  for (filter = ANISO_FILTER_TRILINEAR; filter <= ANISO_FILTER_EWA_FAST; filter++) {
    double worst = 0.0, sum = 0.0;
    long drawn = 0, missing = 0;
    aniso_sampler_default(&s);
    s.filter = (aniso_filter)filter;
    CHECK(mesh_render(&terrain, &cam, &tex, &s, 40.0, &frame));
    CHECK_MSG(frame.cached_triangles > 20 && frame.live_triangles > 20, "%ld cached, %ld live triangles",
              frame.cached_triangles, frame.live_triangles);
    for (y = 0; y < h; y++)
      for (x = 0; x < w; x++) {
        size_t at = (size_t)y * (size_t)w + (size_t)x;
        int t = frame.owner[at], c;
        double u, v;
        aniso_cache one;
        aniso_ellipse e;
        float ref[4];
        if (t < 0) continue;
        if (!aniso_map_uv(&frame.maps[t], x + 0.5, y + 0.5, &u, &v) ||
            aniso_cache_init_rect(&one, ANISO_CLASSIC, ANISO_FLOAT, &frame.maps[t], x, y, 1, 1) != ANISO_OK) {
          missing++;
          continue;
        }
        aniso_cache_ellipse(&one, x, y, &e);
        aniso_sample(&tex, &s, (float)u, (float)v, &e, ref);
        for (c = 0; c < 4; c++) {
          double d = fabs((double)frame.rgba[4 * at + (size_t)c] - (double)ref[c]);
          worst = fmax(worst, d);
          sum += d;
        }
        drawn++;
      }
    CHECK_MSG(drawn > w * h / 3 && missing == 0, "%ld pixels drawn, %ld without a reference", drawn, missing);
    CHECK_MSG(worst <= 2e-3 && sum / (4.0 * (double)drawn) < 1e-5, "%s: mesh vs per-pixel reference: worst %.3g, mean %.3g",
              scene_filter_name(filter), worst, sum / (4.0 * (double)drawn));
  }
  { /* every triangle again, each covered pixel against the z-buffer */
    depth_check d;
    int t;
    d.f = &frame;
    d.nearer = d.covered = 0;
    for (t = 0; t < terrain.triangles; t++) {
      mesh__polygon p;
      mesh__clip_project(&terrain, t, &cam, &p);
      if (p.n < 3 || aniso_map_from_triangle(&frame.maps[t], p.xy, p.inv_z, p.uv) != ANISO_OK) continue;
      d.map = &frame.maps[t];
      raster_convex(p.xy, p.n, w, h, depth_run, &d);
    }
    CHECK_MSG(d.nearer == 0 && d.covered > w * h / 2, "%ld of %ld covered pixels nearer than what was drawn", d.nearer,
              d.covered);
  }
  { /* a triangle crossing the near plane is clipped, not refused: the nearest row of
       squares reaches behind the eye, and its pixels at the bottom of the screen are drawn */
    int bottom = 0;
    for (x = 0; x < w; x++) bottom += frame.owner[(size_t)(h - 1) * (size_t)w + (size_t)x] >= 0;
    CHECK_MSG(bottom == w, "%d of the bottom row's %d pixels drawn", bottom, w);
  }
  aniso_texture_free(&tex);
  mesh_frame_free(&frame);
  mesh_terrain_free(&terrain);
}

int main(void) {
  test_triangle_matches_plane();
  test_triangle_affine_and_errors();
  test_ellipse_from_derivatives();
  test_mesh_render();
  return test_summary("test_mesh");
}

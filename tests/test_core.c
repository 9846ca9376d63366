/* The core: the map, every coefficient method in both precisions against an
   independent long-double reference, the memory formulas, dynamic updates,
   rectangle caches and every bad input of the contract. */
#include <stdlib.h>
#include <string.h>
#include <math.h>
#include <limits.h>

/* Allocations counted (and failed on request) to check the memory formulas
   against what is really allocated, and the out-of-memory path. */
#include "alloc_hook.h"
#define ANISO_CACHE_IMPLEMENTATION
#include "aniso_cache.h"
#include "test.h"

/* ---- random numbers (a fixed LCG: the same maps on every run) ---- */
static unsigned long long rng_state = 88172645463325252ull;
static double rnd(double lo, double hi) {
  rng_state = rng_state * 6364136223846793005ull + 1442695040888963407ull;
  return lo + (hi - lo) * (double)(rng_state >> 11) * (1.0 / 9007199254740992.0);
}

/* An enum value no enumerator has, read at run time so the compiler cannot object. */
static volatile int out_of_range = 99;

/* ---- the reference: the quotient rule on formula (1), in long double ---- */
/* Computed in long double, kept in double: the errors measured are far above double's rounding. */
typedef struct reference { double A, B, C, F, dn, distance; } reference;

static reference reference_at(const aniso_map *m, int x, int y) {
  typedef long double L;
  L a = (L)m->a, b = (L)m->b, c = (L)m->c, d = (L)m->d, e = (L)m->e, f = (L)m->f, g = (L)m->g, h = (L)m->h, i = (L)m->i;
  long double xc = (long double)x + 0.5L, yc = (long double)y + 0.5L;
  long double nu = a * xc + b * yc + c, nv = d * xc + e * yc + f, dn = g * xc + h * yc + i, dn2 = dn * dn;
  long double ux = (a * dn - g * nu) / dn2, vx = (d * dn - g * nv) / dn2;
  long double uy = (b * dn - h * nu) / dn2, vy = (e * dn - h * nv) / dn2;
  long double j = ux * vy - uy * vx, grad = sqrtl(g * g + h * h);
  reference r;
  r.A = (double)(vx * vx + vy * vy);
  r.B = (double)(-2 * (ux * vx + uy * vy));
  r.C = (double)(ux * ux + uy * uy);
  r.F = (double)(j * j);
  r.dn = (double)dn;
  r.distance = grad > 0 ? (double)(dn / grad) : (dn > 0 ? 1e30 : -1e30); /* pixels from the horizon */
  return r;
}

/* The contract's error measure against the ellipse's scale. */
static double ellipse_error(const reference *r, double A, double B, double C, double F) {
  double s = fabs(r->A) + fabs(r->C), e;
  e = fmax(fmax(fabs(A - r->A), fabs(B - r->B)), fabs(C - r->C)) / s;
  return fmax(e, fabs(F - r->F) / (s * s / 4));
}

/* ---- maps: random quads and random cameras over a ground plane ---- */
static void mat3_mul(const double *p, const double *q, double *out) {
  int r, c;
  for (r = 0; r < 3; r++)
    for (c = 0; c < 3; c++) out[3 * r + c] = p[3 * r] * q[c] + p[3 * r + 1] * q[3 + c] + p[3 * r + 2] * q[6 + c];
}

static int random_quad_map(aniso_map *m, int w, int h) {
  /* a convex quad near the screen's rectangle, corners pulled in or out, and a
     texture quad that tapers (so the map is projective) */
  double s[8], t[8];
  s[0] = rnd(-0.3, 0.3) * w; s[1] = rnd(-0.3, 0.3) * h;
  s[2] = rnd(0.7, 1.3) * w;  s[3] = rnd(-0.3, 0.3) * h;
  s[4] = rnd(0.7, 1.3) * w;  s[5] = rnd(0.7, 1.3) * h;
  s[6] = rnd(-0.3, 0.3) * w; s[7] = rnd(0.7, 1.3) * h;
  t[0] = rnd(-1, 1); t[1] = rnd(-1, 1);
  t[2] = t[0] + rnd(1, 8); t[3] = t[1] + rnd(-0.5, 0.5);
  t[4] = t[2] + rnd(-0.5, 3); t[5] = t[3] + rnd(1, 8);
  t[6] = t[0] + rnd(-0.5, 0.5); t[7] = t[1] + rnd(1, 3);
  return aniso_map_from_quad(m, s, t) == ANISO_OK;
}

/* A pinhole camera at height z over the plane z = 0, yawed and pitched down; the
   texture's axes turned by theta. Dn = 1 / depth, so it is positive in front. */
static void camera_map(aniso_map *m, int w, int h, double z, double yaw, double pitch, double focal,
                       double theta, double scale) {
  double F[3], R[3], D[3], K[9], RT[9], P[9], H[9], inv[9], T[9], M[9], det;
  int k;
  F[0] = cos(yaw) * cos(pitch); F[1] = sin(yaw) * cos(pitch); F[2] = -sin(pitch);
  R[0] = sin(yaw); R[1] = -cos(yaw); R[2] = 0;
  D[0] = F[1] * R[2] - F[2] * R[1]; D[1] = F[2] * R[0] - F[0] * R[2]; D[2] = F[0] * R[1] - F[1] * R[0];
  K[0] = focal; K[1] = 0; K[2] = w / 2.0; K[3] = 0; K[4] = focal; K[5] = h / 2.0; K[6] = 0; K[7] = 0; K[8] = 1;
  for (k = 0; k < 3; k++) { RT[k] = R[k]; RT[3 + k] = D[k]; RT[6 + k] = F[k]; }
  /* plane point (X, Y, 1) -> camera vector (X, Y, -z) */
  P[0] = 1; P[1] = 0; P[2] = 0; P[3] = 0; P[4] = 1; P[5] = 0; P[6] = 0; P[7] = 0; P[8] = -z;
  mat3_mul(RT, P, M);
  mat3_mul(K, M, H);
  inv[0] = H[4] * H[8] - H[5] * H[7]; inv[1] = H[2] * H[7] - H[1] * H[8]; inv[2] = H[1] * H[5] - H[2] * H[4];
  inv[3] = H[5] * H[6] - H[3] * H[8]; inv[4] = H[0] * H[8] - H[2] * H[6]; inv[5] = H[2] * H[3] - H[0] * H[5];
  inv[6] = H[3] * H[7] - H[4] * H[6]; inv[7] = H[1] * H[6] - H[0] * H[7]; inv[8] = H[0] * H[4] - H[1] * H[3];
  det = H[0] * inv[0] + H[1] * inv[3] + H[2] * inv[6];
  for (k = 0; k < 9; k++) inv[k] /= det;
  T[0] = cos(theta) / scale; T[1] = sin(theta) / scale; T[2] = 0.25;
  T[3] = -sin(theta) / scale; T[4] = cos(theta) / scale; T[5] = -0.5;
  T[6] = 0; T[7] = 0; T[8] = 1;
  mat3_mul(T, inv, M);
  m->a = M[0]; m->b = M[1]; m->c = M[2]; m->d = M[3]; m->e = M[4]; m->f = M[5]; m->g = M[6]; m->h = M[7]; m->i = M[8];
}

static void random_camera_map(aniso_map *m, int w, int h, int horizon_in_frame) {
  double pitch = horizon_in_frame ? rnd(0.05, 0.35) : rnd(1.0, 1.4);
  camera_map(m, w, h, rnd(0.5, 3), rnd(-3, 3), pitch, rnd(0.6, 1.2) * w, rnd(0, 6.28), rnd(2, 20));
}

/* ---- checking one cache against the reference, every pixel ---- */
typedef struct verdict { double worst; int worst_x, worst_y, bad_near, bad_behind, bad_invalid, valid; } verdict;

static void verdict_add(verdict *v, const reference *r, int x, int y, double A, double B, double C, double F) {
  int is_invalid = A == 0 && B == 0 && C == 0 && F == 0;
  if (r->distance >= 2) {
    double e = is_invalid ? 1.0 : ellipse_error(r, A, B, C, F);
    if (!(e <= v->worst)) { v->worst = e; v->worst_x = x; v->worst_y = y; }
  } else {
    /* near the horizon: finite, and either valid or the invalid ellipse */
    if (!isfinite(A) || !isfinite(B) || !isfinite(C) || !isfinite(F) || (!is_invalid && !(F > 0 && A >= 0 && C >= 0))) v->bad_near++;
    if (r->dn < 0 && !is_invalid) v->bad_behind++;
  }
  if (!is_invalid && !(F > 0)) v->bad_invalid++;
  v->valid += !is_invalid;
}

static const char *method_name[] = {"classic", "accelerated", "cache_ellipse", "cache_numerators",
                                    "cache_numerators_denominators", "cache_separable"};

/* Checks caches cs[0..n) (all built for map m) over [x0, x0+w) x [y0, y0+h) through
   both span functions, against the reference computed once per pixel. The double
   span must meet the cache's precision's tolerance, the float span float's. */
static void check_caches(aniso_cache *const *cs, int n, const aniso_map *m, int x0, int y0, int w, int h, const char *what) {
  aniso_ellipse *row = (aniso_ellipse *)malloc((size_t)w * sizeof(*row));
  aniso_ellipse_d *row_d = (aniso_ellipse_d *)malloc((size_t)w * sizeof(*row_d));
  reference *ref = (reference *)malloc((size_t)w * sizeof(*ref));
  verdict v[2 * ANISO_METHOD_COUNT * 2];
  int mismatch[ANISO_METHOD_COUNT * 2];
  int x, y, k;
  memset(v, 0, sizeof(v));
  memset(mismatch, 0, sizeof(mismatch));
  for (y = y0; y < y0 + h; y++) {
    for (x = 0; x < w; x++) ref[x] = reference_at(m, x0 + x, y);
    for (k = 0; k < n; k++) {
      aniso_cache_ellipse_span(cs[k], y, x0, w, row);
      aniso_cache_ellipse_span_d(cs[k], y, x0, w, row_d);
      for (x = 0; x < w; x++) {
        verdict_add(&v[2 * k], &ref[x], x0 + x, y, (double)row[x].A, (double)row[x].B, (double)row[x].C, (double)row[x].F);
        verdict_add(&v[2 * k + 1], &ref[x], x0 + x, y, row_d[x].A, row_d[x].B, row_d[x].C, row_d[x].F);
        /* a float cache widens exactly into the double span */
        if (cs[k]->precision == ANISO_FLOAT && (row_d[x].A != (double)row[x].A || row_d[x].F != (double)row[x].F))
          mismatch[k]++;
      }
    }
  }
  for (k = 0; k < n; k++) {
    const aniso_cache *c = cs[k];
    const verdict *vf = &v[2 * k], *vd = &v[2 * k + 1];
    const char *mname = method_name[c->method], *pname = c->precision == ANISO_FLOAT ? "float" : "double";
    double tol = c->precision == ANISO_FLOAT ? 1e-4 : 1e-9;
    CHECK_MSG(vd->worst <= tol, "%s %s %s: worst error %.3g at (%d, %d), tolerance %g", what, mname, pname, vd->worst,
              vd->worst_x, vd->worst_y, tol);
    CHECK_MSG(vf->worst <= 1e-4, "%s %s %s (float span): worst error %.3g at (%d, %d)", what, mname, pname, vf->worst,
              vf->worst_x, vf->worst_y);
    CHECK_MSG(vf->bad_near + vd->bad_near == 0, "%s %s %s: %d near-horizon pixels neither valid nor invalid", what,
              mname, pname, vf->bad_near + vd->bad_near);
    CHECK_MSG(vf->bad_behind + vd->bad_behind == 0, "%s %s %s: %d pixels beyond the horizon not invalid", what, mname,
              pname, vf->bad_behind + vd->bad_behind);
    CHECK_MSG(vf->bad_invalid + vd->bad_invalid == 0, "%s %s %s: %d valid pixels with F <= 0", what, mname, pname,
              vf->bad_invalid + vd->bad_invalid);
    CHECK_MSG(mismatch[k] == 0, "%s %s: %d float values not widened exactly", what, mname, mismatch[k]);
  }
  free(row);
  free(row_d);
  free(ref);
}

static void check_cache_against_reference(aniso_cache *c, const aniso_map *m, int x0, int y0, int w, int h,
                                          const char *what) {
  check_caches(&c, 1, m, x0, y0, w, h, what);
}

/* Every method in both precisions on one map. */
static void check_all_methods(const aniso_map *m, int w, int h, const char *what) {
  aniso_cache caches[ANISO_METHOD_COUNT * 2], *built[ANISO_METHOD_COUNT * 2];
  int k, n = 0;
  for (k = 0; k < ANISO_METHOD_COUNT * 2; k++) {
    aniso_result r = aniso_cache_init(&caches[k], (aniso_method)(k / 2), (aniso_precision)(k % 2), m, w, h);
    CHECK_MSG(r == ANISO_OK, "%s: init %s: %s", what, method_name[k / 2], aniso_result_string(r));
    if (r == ANISO_OK) built[n++] = &caches[k];
  }
  check_caches(built, n, m, 0, 0, w, h, what);
  for (k = 0; k < n; k++) aniso_cache_free(built[k]);
}

static void test_methods_against_reference(void) {
  static const int sizes[4][2] = {{640, 480}, {1024, 768}, {1280, 720}, {1920, 1080}};
  int s, k, quick = getenv("ANISO_TEST_QUICK") != NULL; /* make valgrind: the smallest size only */
  for (s = 0; s < (quick ? 1 : 4); s++) {
    int w = sizes[s][0], h = sizes[s][1];
    char what[64];
    for (k = 0; k < 3; k++) {
      aniso_map m;
      if (k < 2) random_camera_map(&m, w, h, k == 0);
      else CHECK(random_quad_map(&m, w, h));
      snprintf(what, sizeof(what), "%dx%d %s", w, h, k == 0 ? "camera, horizon in frame" : k == 1 ? "camera" : "quad");
      check_all_methods(&m, w, h, what);
    }
  }
  /* more small maps, the horizon in every position and angle */
  for (k = 0; k < 24; k++) {
    aniso_map m;
    if (k % 3 == 2) { if (!random_quad_map(&m, 160, 120)) continue; }
    else random_camera_map(&m, 160, 120, k % 3 == 0);
    check_all_methods(&m, 160, 120, "160x120 random");
  }
}

/* ---- the map ---- */
static void test_map_from_quad(void) {
  int k, trial, bad = 0;
  for (trial = 0; trial < 200; trial++) {
    double s[8], t[8];
    aniso_map m;
    int ok = 1, reversed = trial & 1;
    s[0] = rnd(0, 100); s[1] = rnd(0, 100); s[2] = rnd(300, 400); s[3] = rnd(0, 100);
    s[4] = rnd(300, 400); s[5] = rnd(300, 400); s[6] = rnd(0, 100); s[7] = rnd(300, 400);
    for (k = 0; k < 8; k++) t[k] = rnd(-1, 1) + ((k == 2 || k == 4) ? 5 : 0) + ((k == 5 || k == 7) ? 5 : 0);
    if (reversed) { /* the other orientation: swap points 1 and 3 in both */
      double q;
      q = s[2]; s[2] = s[6]; s[6] = q; q = s[3]; s[3] = s[7]; s[7] = q;
      q = t[2]; t[2] = t[6]; t[6] = q; q = t[3]; t[3] = t[7]; t[7] = q;
    }
    if (aniso_map_from_quad(&m, s, t) != ANISO_OK) { bad++; continue; }
    for (k = 0; k < 4; k++) {
      double u, v;
      if (!aniso_map_uv(&m, s[2 * k], s[2 * k + 1], &u, &v) || fabs(u - t[2 * k]) > 1e-9 * (1 + fabs(t[2 * k])) ||
          fabs(v - t[2 * k + 1]) > 1e-9 * (1 + fabs(t[2 * k + 1])))
        ok = 0;
    }
    if (!(m.g * 200 + m.h * 200 + m.i > 0)) ok = 0;
    bad += !ok;
  }
  CHECK_MSG(bad == 0, "%d of 200 random quads not mapped corner to corner with Dn > 0 inside", bad);
}

/* Non-convex quads, on either side, are refused (no projective map sends a convex quad
   to one): a bow-tie, a dart (one reflex corner) and an arrowhead, each in both
   orientations; the convex quad with the same points in another order is accepted. */
static void test_map_from_quad_not_convex(void) {
  static const double square[8] = {0, 0, 100, 0, 100, 100, 0, 100};
  static const double bad[3][8] = {
      {0, 0, 100, 0, 0, 100, 100, 100}, /* bow-tie: edges 1-2 and 3-0 cross */
      {0, 0, 100, 0, 30, 30, 0, 100},   /* dart: the corner at (30, 30) is reflex */
      {0, 0, 50, 80, 100, 0, 50, 100},  /* arrowhead pointing up, its tip (50, 80) reflex */
  };
  aniso_map m, before;
  int k, j, reversed;
  CHECK(aniso_map_from_quad(&m, square, square) == ANISO_OK);
  before = m;
  for (k = 0; k < 3; k++)
    for (reversed = 0; reversed < 2; reversed++) {
      double q[8];
      for (j = 0; j < 4; j++) { /* reversed: the same corners the other way round */
        int from = reversed ? (4 - j) % 4 : j;
        q[2 * j] = bad[k][2 * from];
        q[2 * j + 1] = bad[k][2 * from + 1];
      }
      CHECK_MSG(aniso_map_from_quad(&m, q, square) == ANISO_ERROR_DEGENERATE_QUAD, "non-convex screen quad %d (%d)", k,
                reversed);
      CHECK_MSG(aniso_map_from_quad(&m, square, q) == ANISO_ERROR_DEGENERATE_QUAD, "non-convex texture quad %d (%d)", k,
                reversed);
    }
  CHECK(memcmp(&m, &before, sizeof(m)) == 0);
}

/* A 3D camera (perspective times look-at) and a plane: points of the plane projected
   by the matrix come back to their (s, t) through aniso_map_from_plane's map. */
static void test_map_from_plane(void) {
  int trial, bad = 0, k;
  for (trial = 0; trial < 100; trial++) {
    double eye[3], f[3], r[3], up[3], n, M[16], V[16], P[16], O[3], U[3], W[3];
    double fov = rnd(0.5, 1.5), aspect = 16.0 / 9.0, zn = 0.1, zf = 100, t = 1 / tan(fov / 2);
    aniso_map m;
    int i, j, w = 640, h = 360;
    eye[0] = rnd(-5, 5); eye[1] = rnd(-5, 5); eye[2] = rnd(0.5, 4);
    f[0] = rnd(-1, 1); f[1] = rnd(-1, 1); f[2] = rnd(-0.8, -0.1); /* looking somewhat down */
    n = sqrt(f[0] * f[0] + f[1] * f[1] + f[2] * f[2]); for (k = 0; k < 3; k++) f[k] /= n;
    r[0] = f[1]; r[1] = -f[0]; r[2] = 0; /* f x (0, 0, 1) */
    n = sqrt(r[0] * r[0] + r[1] * r[1]); r[0] /= n; r[1] /= n;
    up[0] = r[1] * f[2] - r[2] * f[1]; up[1] = r[2] * f[0] - r[0] * f[2]; up[2] = r[0] * f[1] - r[1] * f[0];
    memset(V, 0, sizeof(V)); memset(P, 0, sizeof(P));
    for (k = 0; k < 3; k++) { V[k] = r[k]; V[4 + k] = up[k]; V[8 + k] = -f[k]; }
    V[3] = -(r[0] * eye[0] + r[1] * eye[1] + r[2] * eye[2]);
    V[7] = -(up[0] * eye[0] + up[1] * eye[1] + up[2] * eye[2]);
    V[11] = f[0] * eye[0] + f[1] * eye[1] + f[2] * eye[2];
    V[15] = 1;
    P[0] = t / aspect; P[5] = t; P[10] = (zf + zn) / (zn - zf); P[11] = 2 * zf * zn / (zn - zf); P[14] = -1;
    for (i = 0; i < 4; i++)
      for (j = 0; j < 4; j++) M[4 * i + j] = P[4 * i] * V[j] + P[4 * i + 1] * V[4 + j] + P[4 * i + 2] * V[8 + j] + P[4 * i + 3] * V[12 + j];
    O[0] = rnd(-1, 1); O[1] = rnd(-1, 1); O[2] = 0;
    U[0] = rnd(0.5, 2); U[1] = rnd(-0.5, 0.5); U[2] = 0;
    W[0] = rnd(-0.5, 0.5); W[1] = rnd(0.5, 2); W[2] = 0;
    if (aniso_map_from_plane(&m, M, w, h, O, U, W) != ANISO_OK) { bad++; continue; }
    for (k = 0; k < 20; k++) {
      double s = rnd(-10, 10), tt = rnd(-10, 10), p[4], clip[4], x, y, u, v;
      for (i = 0; i < 3; i++) p[i] = O[i] + s * U[i] + tt * W[i];
      p[3] = 1;
      for (i = 0; i < 4; i++) clip[i] = M[4 * i] * p[0] + M[4 * i + 1] * p[1] + M[4 * i + 2] * p[2] + M[4 * i + 3];
      x = (clip[0] / clip[3] + 1) * w / 2;
      y = (1 - clip[1] / clip[3]) * h / 2;
      if (clip[3] > 0) { /* in front of the camera: maps back */
        if (!aniso_map_uv(&m, x, y, &u, &v) || fabs(u - s) > 1e-7 * (1 + fabs(s)) || fabs(v - tt) > 1e-7 * (1 + fabs(tt))) bad++;
      } else if (aniso_map_uv(&m, x, y, &u, &v)) { /* behind it: no footprint */
        bad++;
      }
    }
  }
  CHECK_MSG(bad == 0, "%d plane points not mapped back through aniso_map_from_plane", bad);
  {
    double M[16] = {1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 0, 0, 1, 0}, O[3] = {0, 0, 0}, U[3] = {1, 0, 0}, W[3] = {0, 1, 0};
    double E[3] = {1, 0, 0}, Z[3] = {0, 0, 1};
    aniso_map m, before;
    memset(&before, 0x3C, sizeof(before));
    m = before;
    CHECK(aniso_map_from_plane(&m, M, 640, 360, O, U, U) == ANISO_ERROR_SINGULAR_MAP); /* parallel axes */
    CHECK(aniso_map_from_plane(&m, M, 640, 360, O, E, Z) == ANISO_ERROR_SINGULAR_MAP); /* seen edge-on */
    CHECK(aniso_map_from_plane(&m, M, 0, 360, O, U, W) == ANISO_ERROR_BAD_SIZE);
    CHECK(aniso_map_from_plane(&m, NULL, 640, 360, O, U, W) == ANISO_ERROR_NULL_POINTER);
    O[1] = (double)NAN;
    CHECK(aniso_map_from_plane(&m, M, 640, 360, O, U, W) == ANISO_ERROR_NOT_FINITE);
    CHECK(memcmp(&m, &before, sizeof(m)) == 0);
  }
}

static void test_map_uv(void) {
  aniso_map m;
  double u = 7, v = 7;
  camera_map(&m, 640, 480, 1.5, 0.3, 0.2, 500, 0.4, 4);
  /* the horizon row: where Dn = 0 along x = 320 */
  {
    double y_h = -(m.g * 320 + m.i) / m.h;
    CHECK(aniso_map_uv(&m, 320, y_h + 10, &u, &v) == 1 && isfinite(u) && isfinite(v));
    u = v = 7;
    CHECK(aniso_map_uv(&m, 320, y_h - 10, &u, &v) == 0 && u == 7 && v == 7);
  }
  CHECK(aniso_map_uv(NULL, 1, 1, &u, &v) == 0);
  CHECK(aniso_map_uv(&m, (double)NAN, 300, &u, &v) == 0 && u == 7);
  CHECK(aniso_map_uv(&m, 300, 300, NULL, &v) == 0);
  {
    /* a scroll moves (u, v) by exactly what was asked and leaves g, h, i alone */
    aniso_map s = m;
    double u0 = 0, v0 = 0, u1 = 0, v1 = 0;
    aniso_map_scroll(&s, 0.37, -2.5);
    CHECK(aniso_map_uv(&m, 100, 400, &u0, &v0) && aniso_map_uv(&s, 100, 400, &u1, &v1));
    CHECK(fabs(u1 - u0 - 0.37) < 1e-9 && fabs(v1 - v0 + 2.5) < 1e-9);
    CHECK(s.g == m.g && s.h == m.h && s.i == m.i);
  }
}

/* ---- memory: the paper's tables and formulas, and the real allocation ---- */
static void test_cache_bytes(void) {
  static const int sizes[4][2] = {{640, 480}, {1024, 768}, {1280, 720}, {1920, 1080}};
  /* Tables 1-3 of the paper, KB (1024 bytes), double precision, two decimals */
  static const double paper_kb[4][3] = {
      {9600, 17.5, 2417.5}, {24576, 28, 6172}, {28800, 31.25, 7231.25}, {64800, 46.88, 16246.88}};
  int s, method, bad = 0;
  for (s = 0; s < 4; s++) {
    int w = sizes[s][0], h = sizes[s][1];
    size_t W = (size_t)w, H = (size_t)h;
    for (method = 0; method < 3; method++) {
      double kb = (double)aniso_cache_bytes((aniso_method)(ANISO_CACHE_ELLIPSE + method), ANISO_DOUBLE, w, h) / 1024.0;
      CHECK_MSG(fabs(kb - paper_kb[s][method]) <= 0.005 + 1e-9, "%dx%d method %d: %.3f KB, paper %.2f", w, h, method + 1, kb,
                paper_kb[s][method]);
    }
    bad += aniso_cache_bytes(ANISO_CACHE_ELLIPSE, ANISO_FLOAT, w, h) != 16 * W * H;
    bad += aniso_cache_bytes(ANISO_CACHE_NUMERATORS, ANISO_FLOAT, w, h) != 8 * (W + H);
    bad += aniso_cache_bytes(ANISO_CACHE_NUMERATORS_DENOMINATORS, ANISO_FLOAT, w, h) != 8 * (W + H) + 4 * W * H;
    bad += aniso_cache_bytes(ANISO_CACHE_SEPARABLE, ANISO_FLOAT, w, h) != 12 * (W + H);
    bad += aniso_cache_bytes(ANISO_CACHE_ELLIPSE, ANISO_DOUBLE, w, h) != 32 * W * H;
    bad += aniso_cache_bytes(ANISO_CACHE_NUMERATORS, ANISO_DOUBLE, w, h) != 16 * (W + H);
    bad += aniso_cache_bytes(ANISO_CACHE_NUMERATORS_DENOMINATORS, ANISO_DOUBLE, w, h) != 16 * (W + H) + 8 * W * H;
    bad += aniso_cache_bytes(ANISO_CACHE_SEPARABLE, ANISO_DOUBLE, w, h) != 24 * (W + H);
    bad += aniso_cache_bytes(ANISO_CLASSIC, ANISO_DOUBLE, w, h) != 0;
    bad += aniso_cache_bytes(ANISO_ACCELERATED, ANISO_FLOAT, w, h) != 0;
  }
  CHECK_MSG(bad == 0, "%d memory formulas differ from the documented ones", bad);
  CHECK(aniso_cache_bytes(ANISO_CACHE_ELLIPSE, ANISO_FLOAT, 0, 10) == 0);
  CHECK(aniso_cache_bytes(ANISO_CACHE_ELLIPSE, ANISO_FLOAT, 10, -1) == 0);
  CHECK(aniso_cache_bytes(ANISO_CACHE_ELLIPSE, ANISO_FLOAT, ANISO_MAX_DIMENSION + 1, 10) == 0);
  CHECK(aniso_cache_bytes(ANISO_CACHE_ELLIPSE, ANISO_DOUBLE, ANISO_MAX_DIMENSION, ANISO_MAX_DIMENSION) ==
        (sizeof(size_t) > 4 ? (size_t)32 * ANISO_MAX_DIMENSION * ANISO_MAX_DIMENSION : 0));
  CHECK(aniso_cache_bytes((aniso_method)out_of_range, ANISO_FLOAT, 10, 10) == 0);
  CHECK(aniso_cache_bytes(ANISO_CACHE_SEPARABLE, (aniso_precision)out_of_range, 10, 10) == 0);

  /* what init allocates is exactly aniso_cache_bytes, in one allocation */
  {
    aniso_map m;
    int precision, wrong = 0;
    camera_map(&m, 320, 200, 1.5, 0.3, 0.2, 300, 0.4, 4);
    for (method = 0; method < ANISO_METHOD_COUNT; method++)
      for (precision = 0; precision < 2; precision++) {
        aniso_cache c;
        int before = alloc_calls, live = alloc_live;
        alloc_last_size = 0;
        aniso_cache_init(&c, (aniso_method)method, (aniso_precision)precision, &m, 320, 200);
        size_t expect = aniso_cache_bytes((aniso_method)method, (aniso_precision)precision, 320, 200);
        wrong += alloc_calls - before != (expect ? 1 : 0) || alloc_last_size != expect;
        aniso_cache_free(&c);
        wrong += alloc_live != live;
      }
    CHECK_MSG(wrong == 0, "%d methods allocate other than aniso_cache_bytes in one block, or leak", wrong);
  }
}

/* ---- dynamic caching ---- */
static int caches_equal_values(const aniso_cache *c, const aniso_cache *d, int w, int h) {
  aniso_ellipse_d p[64], q[64];
  int x, y, j;
  for (y = 0; y < h; y++)
    for (x = 0; x < w; x += 64) {
      int n = w - x < 64 ? w - x : 64;
      aniso_cache_ellipse_span_d(c, y, x, n, p);
      aniso_cache_ellipse_span_d(d, y, x, n, q);
      for (j = 0; j < n; j++)
        if (p[j].A != q[j].A || p[j].B != q[j].B || p[j].C != q[j].C || p[j].F != q[j].F) return 0;
    }
  return 1;
}

static void test_update(void) {
  int method, precision;
  for (method = 0; method < ANISO_METHOD_COUNT; method++)
    for (precision = 0; precision < 2; precision++) {
      aniso_method me = (aniso_method)method;
      aniso_precision pr = (aniso_precision)precision;
      const char *name = method_name[method];
      aniso_map m, moved, scrolled, doubled;
      aniso_cache c, fresh, snapshot;
      int rows, cols;
      size_t pixels;
      camera_map(&m, 200, 150, 1.5, 0.3, 0.2, 180, 0.4, 4);
      camera_map(&moved, 200, 150, 1.7, 0.5, 0.25, 180, 0.4, 4);
      CHECK(aniso_cache_init(&c, me, pr, &m, 200, 150) == ANISO_OK);
      CHECK_MSG(aniso_cache_last_rebuild(&c) != 0, "%s: init reports no work", name);

      /* the same map and size: no work at all */
      CHECK(aniso_cache_update(&c, &m, 200, 150) == ANISO_OK);
      aniso_cache_last_rebuild_counts(&c, &rows, &cols, &pixels);
      CHECK_MSG(aniso_cache_last_rebuild(&c) == 0 && rows == 0 && cols == 0 && pixels == 0, "%s: same map rebuilt", name);

      /* a texture scroll, and the same map times 2: no work, and still right */
      scrolled = m;
      aniso_map_scroll(&scrolled, 0.37, -2.5);
      CHECK(aniso_cache_update(&c, &scrolled, 200, 150) == ANISO_OK);
      CHECK_MSG(aniso_cache_last_rebuild(&c) == 0, "%s: a scroll rebuilt %#x", name, aniso_cache_last_rebuild(&c));
      check_cache_against_reference(&c, &scrolled, 0, 0, 200, 150, "after a scroll");
      doubled = scrolled;
      { double *k = &doubled.a; int n; for (n = 0; n < 9; n++) k[n] *= 2; }
      CHECK(aniso_cache_update(&c, &doubled, 200, 150) == ANISO_OK);
      CHECK_MSG(aniso_cache_last_rebuild(&c) == 0, "%s: the map times 2 rebuilt", name);

      /* a new projection: rebuilt, and equal to a fresh cache of that map */
      CHECK(aniso_cache_update(&c, &moved, 200, 150) == ANISO_OK);
      CHECK_MSG(aniso_cache_last_rebuild(&c) & ANISO_REBUILT_CONSTANTS, "%s: a new map rebuilt nothing", name);
      CHECK(aniso_cache_init(&fresh, me, pr, &moved, 200, 150) == ANISO_OK);
      CHECK_MSG(caches_equal_values(&c, &fresh, 200, 150), "%s: updated cache differs from a fresh one", name);
      aniso_cache_free(&fresh);

      /* a new size with the same map: only the new rows, columns and pixels */
      CHECK(aniso_cache_update(&c, &moved, 260, 150) == ANISO_OK);
      aniso_cache_last_rebuild_counts(&c, &rows, &cols, &pixels);
      if (aniso__kept[method][0]) CHECK_MSG(rows == 0 && cols == 60, "%s: widening rebuilt %d rows %d columns", name, rows, cols);
      if (aniso__kept[method][2]) CHECK_MSG(pixels == 60 * 150, "%s: widening rebuilt %zu pixels", name, pixels);
      CHECK(aniso_cache_init(&fresh, me, pr, &moved, 260, 150) == ANISO_OK);
      CHECK_MSG(caches_equal_values(&c, &fresh, 260, 150), "%s: widened cache differs from a fresh one", name);
      aniso_cache_free(&fresh);
      CHECK(aniso_cache_update(&c, &moved, 100, 180) == ANISO_OK);
      aniso_cache_last_rebuild_counts(&c, &rows, &cols, &pixels);
      if (aniso__kept[method][0]) CHECK_MSG(rows == 30 && cols == 0, "%s: reshaping rebuilt %d rows %d columns", name, rows, cols);
      if (aniso__kept[method][2]) CHECK_MSG(pixels == 30 * 100, "%s: reshaping rebuilt %zu pixels", name, pixels);
      CHECK(aniso_cache_init(&fresh, me, pr, &moved, 100, 180) == ANISO_OK);
      CHECK_MSG(caches_equal_values(&c, &fresh, 100, 180), "%s: reshaped cache differs from a fresh one", name);
      aniso_cache_free(&fresh);
      check_cache_against_reference(&c, &moved, 0, 0, 100, 180, "after resizing");

      /* failures keep the previous, valid state, byte for byte */
      snapshot = c;
      {
        aniso_map bad = m;
        bad.e = (double)NAN;
        CHECK(aniso_cache_update(&c, &bad, 100, 180) == ANISO_ERROR_NOT_FINITE);
        memset(&bad, 0, sizeof(bad));
        CHECK(aniso_cache_update(&c, &bad, 100, 180) == ANISO_ERROR_SINGULAR_MAP);
        CHECK(aniso_cache_update(&c, &m, 0, 180) == ANISO_ERROR_BAD_SIZE);
        CHECK(aniso_cache_update(&c, NULL, 100, 180) == ANISO_ERROR_NULL_POINTER);
        alloc_fail_all = 1;
        CHECK(aniso_cache_update(&c, &m, 300, 200) == (aniso_cache_bytes(me, pr, 300, 200) ? ANISO_ERROR_OUT_OF_MEMORY : ANISO_OK));
        alloc_fail_all = 0;
        if (aniso_cache_bytes(me, pr, 300, 200)) {
          CHECK_MSG(memcmp(&snapshot, &c, sizeof(c)) == 0, "%s: a failed update changed the cache", name);
          check_cache_against_reference(&c, &moved, 0, 0, 100, 180, "after failed updates");
        }
      }
      aniso_cache_free(&c);
      CHECK(aniso_cache_update(&c, &m, 10, 10) == ANISO_ERROR_NOT_INITIALIZED);
      aniso_cache_free(&c); /* twice is harmless */
    }
  CHECK_MSG(alloc_live == 0, "%d allocations leaked", alloc_live);
}

/* ---- caches over a rectangle ---- */
static void test_rect(void) {
  aniso_map m;
  int method;
  camera_map(&m, 640, 480, 1.5, 0.3, 0.2, 500, 0.4, 4);
  for (method = 0; method < ANISO_METHOD_COUNT; method++) {
    aniso_cache c;
    aniso_ellipse e[4], span[8];
    int k, outside_valid = 0;
    CHECK(aniso_cache_init_rect(&c, (aniso_method)method, ANISO_FLOAT, &m, -40, 300, 200, 90) == ANISO_OK);
    check_cache_against_reference(&c, &m, -40, 300, 200, 90, "rectangle");
    /* pixels just outside the rectangle, on each side, are invalid */
    aniso_cache_ellipse(&c, -41, 320, &e[0]);
    aniso_cache_ellipse(&c, 160, 320, &e[1]);
    aniso_cache_ellipse(&c, 0, 299, &e[2]);
    aniso_cache_ellipse(&c, 0, 390, &e[3]);
    for (k = 0; k < 4; k++) outside_valid += e[k].F != 0;
    aniso_cache_ellipse_span(&c, 350, -44, 8, span); /* -44..-41 outside, -40..-37 inside */
    for (k = 0; k < 8; k++) outside_valid += (k < 4) == (span[k].F != 0);
    CHECK_MSG(outside_valid == 0, "%s: %d pixels outside the rectangle valid", method_name[method], outside_valid);
    /* the origin is kept across an update */
    CHECK(aniso_cache_update(&c, &m, 120, 60) == ANISO_OK);
    check_cache_against_reference(&c, &m, -40, 300, 120, 60, "rectangle after update");
    aniso_cache_free(&c);
  }
  {
    aniso_cache c;
    aniso_map affine = {0.001, 0.0005, 3, -0.0002, 0.001, 1, 0, 0, 1};
    CHECK(aniso_cache_init_rect(&c, ANISO_CACHE_SEPARABLE, ANISO_DOUBLE, &affine, INT_MAX - 10, INT_MAX - 10, 10, 10) == ANISO_OK);
    check_cache_against_reference(&c, &affine, INT_MAX - 10, INT_MAX - 10, 10, 10, "rectangle at INT_MAX");
    aniso_cache_free(&c);
    CHECK(aniso_cache_init_rect(&c, ANISO_CACHE_SEPARABLE, ANISO_DOUBLE, &affine, INT_MAX - 10, 0, 11, 10) == ANISO_ERROR_BAD_SIZE);
    CHECK(aniso_cache_init_rect(&c, ANISO_CACHE_SEPARABLE, ANISO_DOUBLE, &affine, 0, INT_MAX, 1, 1) == ANISO_ERROR_BAD_SIZE);
    CHECK(aniso_cache_init_rect(&c, ANISO_CACHE_SEPARABLE, ANISO_DOUBLE, &affine, INT_MIN, INT_MIN, 5, 5) == ANISO_OK);
    check_cache_against_reference(&c, &affine, INT_MIN, INT_MIN, 5, 5, "rectangle at INT_MIN");
    aniso_cache_free(&c);
  }
}

/* ---- bad input ---- */
static void test_bad_input(void) {
  aniso_map m, singular, huge, saved;
  aniso_cache c, untouched;
  aniso_result codes[8];
  aniso_ellipse e[4], sentinel;
  int k, j, distinct = 1;
  double good_s[8] = {0, 0, 100, 0, 100, 100, 0, 100}, good_t[8] = {0, 0, 1, 0, 1, 1, 0, 1}, q[8];
  camera_map(&m, 64, 48, 1.5, 0.3, 0.2, 50, 0.4, 4);
  memset(&singular, 0, sizeof(singular));
  singular.a = 1; singular.b = 2; singular.d = 2; singular.e = 4; singular.i = 1; /* rank 2 */
  huge = m;
  { double *p = &huge.a; for (k = 0; k < 9; k++) p[k] *= 1e110; } /* the same map: its raw determinant overflows */

  memset(&c, 0xAB, sizeof(c));
  untouched = c;
  codes[0] = aniso_cache_init(NULL, ANISO_CACHE_SEPARABLE, ANISO_FLOAT, &m, 64, 48);
  codes[1] = aniso_cache_init(&c, ANISO_CACHE_SEPARABLE, ANISO_FLOAT, &m, 0, 48);
  m.c = (double)INFINITY;
  codes[2] = aniso_cache_init(&c, ANISO_CACHE_SEPARABLE, ANISO_FLOAT, &m, 64, 48);
  m.c = 0.25;
  codes[3] = aniso_cache_init(&c, ANISO_CACHE_SEPARABLE, ANISO_FLOAT, &singular, 64, 48);
  codes[4] = aniso_map_from_quad(&saved, good_s, good_t); /* fine: sets saved */
  memcpy(q, good_s, sizeof(q)); q[2] = q[0]; q[3] = q[1];   /* two equal points */
  codes[4] = aniso_map_from_quad(&saved, q, good_t);
  alloc_fail_all = 1;
  codes[5] = aniso_cache_init(&c, ANISO_CACHE_SEPARABLE, ANISO_FLOAT, &m, 64, 48);
  alloc_fail_all = 0;
  codes[6] = aniso_cache_init(&c, (aniso_method)out_of_range, ANISO_FLOAT, &m, 64, 48);
  codes[7] = aniso_cache_update(&c, &m, 64, 48); /* c holds garbage, not a cache */
  CHECK(codes[0] == ANISO_ERROR_NULL_POINTER);
  CHECK(codes[1] == ANISO_ERROR_BAD_SIZE);
  CHECK(codes[2] == ANISO_ERROR_NOT_FINITE);
  CHECK(codes[3] == ANISO_ERROR_SINGULAR_MAP);
  CHECK(codes[4] == ANISO_ERROR_DEGENERATE_QUAD);
  CHECK(codes[5] == ANISO_ERROR_OUT_OF_MEMORY);
  CHECK(codes[6] == ANISO_ERROR_BAD_ENUM);
  CHECK(codes[7] == ANISO_ERROR_NOT_INITIALIZED);
  for (k = 0; k < 8; k++)
    for (j = k + 1; j < 8; j++)
      if (codes[k] == codes[j] || strcmp(aniso_result_string(codes[k]), aniso_result_string(codes[j])) == 0) distinct = 0;
  CHECK_MSG(distinct, "error results or their strings are not distinct");
  CHECK(memcmp(&c, &untouched, sizeof(c)) == 0);
  CHECK(aniso_cache_init(&c, ANISO_CACHE_SEPARABLE, ANISO_FLOAT, &huge, 64, 48) == ANISO_OK);
  aniso_cache_free(&c);
  untouched = c;
  CHECK(aniso_cache_init(&c, ANISO_CACHE_SEPARABLE, ANISO_FLOAT, NULL, 64, 48) == ANISO_ERROR_NULL_POINTER);
  CHECK(aniso_cache_init(&c, ANISO_CACHE_SEPARABLE, ANISO_FLOAT, &m, 64, ANISO_MAX_DIMENSION + 1) == ANISO_ERROR_BAD_SIZE);
  CHECK(aniso_cache_init(&c, ANISO_CACHE_SEPARABLE, ANISO_FLOAT, &m, -5, 48) == ANISO_ERROR_BAD_SIZE);
  CHECK(aniso_cache_init(&c, ANISO_CACHE_SEPARABLE, (aniso_precision)out_of_range, &m, 64, 48) == ANISO_ERROR_BAD_ENUM);
  CHECK(memcmp(&c, &untouched, sizeof(c)) == 0);
  CHECK(strcmp(aniso_result_string((aniso_result)out_of_range), "unknown aniso_result") == 0);

  /* degenerate quads leave the map alone */
  CHECK(aniso_map_from_quad(&saved, good_s, good_t) == ANISO_OK);
  {
    aniso_map before = saved;
    memcpy(q, good_s, sizeof(q)); q[2] = 50; q[3] = 0; q[4] = 100; q[5] = 0; /* 0, 1, 2 collinear */
    CHECK(aniso_map_from_quad(&saved, q, good_t) == ANISO_ERROR_DEGENERATE_QUAD);
    memcpy(q, good_t, sizeof(q)); q[5] = (double)NAN;
    CHECK(aniso_map_from_quad(&saved, good_s, q) == ANISO_ERROR_DEGENERATE_QUAD);
    memcpy(q, good_s, sizeof(q)); q[6] = (double)INFINITY;
    CHECK(aniso_map_from_quad(&saved, q, good_t) == ANISO_ERROR_DEGENERATE_QUAD);
    CHECK(aniso_map_from_quad(&saved, NULL, good_t) == ANISO_ERROR_NULL_POINTER);
    CHECK(aniso_map_from_quad(NULL, good_s, good_t) == ANISO_ERROR_NULL_POINTER);
    CHECK(memcmp(&before, &saved, sizeof(saved)) == 0);
  }

  /* spans accept any x0 and count */
  CHECK(aniso_cache_init(&c, ANISO_CACHE_NUMERATORS, ANISO_FLOAT, &m, 64, 48) == ANISO_OK);
  memset(&sentinel, 0x5A, sizeof(sentinel));
  for (k = 0; k < 4; k++) e[k] = sentinel;
  aniso_cache_ellipse_span(&c, 10, 5, 0, e);
  aniso_cache_ellipse_span(&c, 10, 5, -3, e);
  aniso_cache_ellipse_span(&c, 10, 5, INT_MIN, e);
  aniso_cache_ellipse_span_d(&c, 10, 5, -1, NULL);
  aniso_cache_ellipse_span(&c, 10, 5, 4, NULL);
  CHECK(memcmp(&e[0], &sentinel, sizeof(sentinel)) == 0);
  {
    int starts[4] = {INT_MIN, INT_MAX, INT_MAX - 2, -2}, invalid = 1, s;
    for (s = 0; s < 4; s++) {
      aniso_cache_ellipse_span(&c, 40, starts[s], 4, e);
      for (k = 0; k < 4; k++) {
        int inside = (long long)starts[s] + k >= 0 && (long long)starts[s] + k < 64;
        if (!inside && (e[k].A != 0 || e[k].F != 0)) invalid = 0;
        if (inside && !(e[k].F > 0)) invalid = 0;
      }
    }
    aniso_cache_ellipse_span(&c, INT_MIN, 0, 4, e);
    for (k = 0; k < 4; k++) if (e[k].F != 0) invalid = 0;
    aniso_cache_ellipse_span(NULL, 0, 0, 4, e);
    for (k = 0; k < 4; k++) if (e[k].F != 0) invalid = 0;
    CHECK_MSG(invalid, "spans at the int limits or outside the cache are not the invalid ellipse");
  }
  aniso_cache_free(&c);
  aniso_cache_ellipse(&c, 3, 3, &e[0]); /* a freed cache: invalid, no crash */
  CHECK(e[0].F == 0 && e[0].A == 0);
  aniso_cache_free(NULL);
  CHECK(aniso_cache_last_rebuild(NULL) == 0);
  CHECK_MSG(alloc_live == 0, "%d allocations leaked", alloc_live);
}

int main(void) {
  test_map_from_quad();
  test_map_from_quad_not_convex();
  test_map_from_plane();
  test_map_uv();
  test_cache_bytes();
  test_methods_against_reference();
  test_update();
  test_rect();
  test_bad_input();
  return test_summary("test_core");
}

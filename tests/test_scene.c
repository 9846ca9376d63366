/* The examples' camera code (examples/scene.h), which every rendered picture relies on:
   the map it builds must send the screen position of a plane point back to that
   point's texture coordinates, see nothing where the plane is behind the eye, and its
   near-plane clipping must give polygons that share an edge the same crossing point. */
#include <math.h>
#include <string.h>
/* the implementation: tests/aniso_impl.c, linked (one object per configuration) */
#include "aniso_cache.h"
#include "tests/test.h"
#include "examples/scene.h"

static unsigned seed = 99u;
static double uniform(double lo, double hi) {
  seed = seed * 1664525u + 1013904223u;
  return lo + (hi - lo) * ((seed >> 8) * (1.0 / 16777216.0));
}

/* A random plane: the ground turned by some angle, or an upright wall. */
static void random_plane(scene_plane *pl) {
  if (uniform(0.0, 1.0) < 0.5) {
    scene_ground(pl, uniform(0.5, 4.0), uniform(-3.0, 3.0));
  } else {
    double a = uniform(-3.0, 3.0), s = uniform(0.5, 4.0);
    memset(pl, 0, sizeof *pl);
    pl->origin[0] = uniform(-5.0, 5.0);
    pl->origin[1] = uniform(5.0, 10.0);
    pl->axis_u[0] = s * cos(a);
    pl->axis_u[1] = s * sin(a);
    pl->axis_v[2] = -s;
  }
}

static void test_map_round_trip(void) {
  int t, checked = 0, worst_ok = 1;
  for (t = 0; t < 2000; t++) {
    scene_camera cam;
    scene_plane pl;
    aniso_map map;
    double u = uniform(-20.0, 20.0), v = uniform(-20.0, 20.0), p[3], x, y, mu, mv;
    int k;
    scene_camera_init(&cam, 640, 360, uniform(0.5, 2.0));
    cam.pos[0] = uniform(-3.0, 3.0);
    cam.pos[1] = uniform(-3.0, 3.0);
    cam.pos[2] = uniform(0.2, 3.0);
    cam.yaw = uniform(-3.0, 3.0);
    cam.pitch = uniform(-1.0, 1.0);
    random_plane(&pl);
    if (!scene_plane_map(&cam, &pl, &map)) continue;
    for (k = 0; k < 3; k++) p[k] = pl.origin[k] + u * pl.axis_u[k] + v * pl.axis_v[k];
    if (!scene_project(&cam, p, 1e-3, &x, &y)) {
      /* Behind the eye: the ray through (x, y) cannot meet this point. Nothing to check. */
      continue;
    }
    if (!aniso_map_uv(&map, x, y, &mu, &mv)) {
      worst_ok = 0;
      continue;
    }
    checked++;
    if (!(fabs(mu - u) <= 1e-7 * (1.0 + fabs(u)) && fabs(mv - v) <= 1e-7 * (1.0 + fabs(v)))) worst_ok = 0;
  }
  CHECK_MSG(checked > 500, "only %d points in front of the eye", checked);
  CHECK_MSG(worst_ok, "the map does not send a projected point back to its texture coordinates");
}

static void test_horizon(void) {
  /* Level camera over the ground: rows above the centre see the sky (no footprint),
     rows below see the ground. */
  scene_camera cam;
  scene_plane ground;
  aniso_map map;
  double u, v;
  scene_camera_init(&cam, 200, 100, 1.0);
  cam.pos[2] = 1.0;
  scene_ground(&ground, 1.0, 0.3);
  CHECK(scene_plane_map(&cam, &ground, &map));
  CHECK(aniso_map_uv(&map, 100.5, 20.5, &u, &v) == 0);
  CHECK(aniso_map_uv(&map, 100.5, 80.5, &u, &v) == 1);
  /* The demonstration view puts the horizon at 30 % of the height. */
  scene_ground_view(&cam, &ground, 640, 360);
  CHECK(scene_plane_map(&cam, &ground, &map));
  CHECK(aniso_map_uv(&map, 320.5, 0.3 * 360 - 0.5, &u, &v) == 0);
  CHECK(aniso_map_uv(&map, 320.5, 0.3 * 360 + 0.5, &u, &v) == 1);
  /* An eye on the plane has no map. */
  cam.pos[2] = 0.0;
  CHECK(scene_plane_map(&cam, &ground, &map) == 0);
}

static void test_clip(void) {
  /* Two quads of the ground sharing the edge x = 0, both crossing the near plane of a
     camera at the origin: the crossings on the shared edge must be bit-identical. */
  static const double left[12] = {-2, -1, 0, 0, -1, 0, 0, 5, 0, -2, 5, 0};
  static const double right[12] = {0, -1, 0, 2, -1, 0, 2, 5, 0, 0, 5, 0};
  scene_camera cam;
  double a[10], b[10];
  int na, nb, i, j, shared = 0;
  scene_camera_init(&cam, 320, 200, 1.2);
  cam.pos[2] = 1.0;
  cam.pitch = 0.4;
  na = scene_clip_project(&cam, left, 4, 0.5, a);
  nb = scene_clip_project(&cam, right, 4, 0.5, b);
  CHECK(na >= 3 && na <= 5 && nb >= 3 && nb <= 5);
  for (i = 0; i < na; i++)
    for (j = 0; j < nb; j++) shared += memcmp(a + 2 * i, b + 2 * j, 2 * sizeof(double)) == 0;
  CHECK_MSG(shared == 2, "the two clipped quads share %d points, expected 2", shared);
  /* Entirely behind the eye: nothing. */
  cam.yaw = 3.14159265358979;
  cam.pitch = 0.0;
  cam.pos[1] = -2.0;
  CHECK(scene_clip_project(&cam, right, 4, 0.5, a) == 0);
}

int main(void) {
  int k;
  test_map_round_trip();
  test_horizon();
  test_clip();
  for (k = 0; scene_filter_name(k); k++) CHECK(scene_lookup(scene_filter_name, scene_filter_name(k)) == k);
  for (k = 0; scene_method_name(k); k++) CHECK(scene_lookup(scene_method_name, scene_method_name(k)) == k);
  CHECK(k == ANISO_METHOD_COUNT);
  CHECK(scene_lookup(scene_filter_name, "sharp") == -1);
  return test_summary("test_scene");
}

/* corridor.c - several planes: a corridor's floor, ceiling and two walls, each cut into
   segments (convex polygons) and drawn by a small span rasterizer.

   The paper's caches assume that every polygon shares one projective map. That holds
   per plane with one continuous texture mapping, not per scene: here each of the four
   planes has its own map, hence its own cache, and that one cache serves every polygon
   of its plane, whichever screen rows and columns they cover. The rasterizer's
   top-left rule gives every pixel along a shared edge (between two segments, or
   between a wall and the floor) to exactly one polygon. With the corridor's far end
   closed by a plain dark polygon, the polygons tile the whole screen: the program
   counts how often each pixel was drawn and fails unless it is exactly once.
   Usage: corridor [output.ppm (default corridor.ppm)] */
#define ANISO_CACHE_IMPLEMENTATION
#include "aniso_cache.h"
#include <stdio.h>
#include <stdlib.h>
#include "ppm.h"
#include "raster.h"
#include "scene.h"

#define W 640
#define H 360
#define PLANES 4
#define SEGMENTS 11      /* polygons per plane, along the corridor */
#define SEGMENT_LENGTH 4.0
#define HALF_WIDTH 2.0
#define HEIGHT 3.0
#define NEAR_Z 0.05

/* What the rasterizer's callback needs to shade one run of pixels. */
typedef struct target {
  const aniso_cache *cache;  /* NULL: a plain dark polygon (the far end) */
  const aniso_texture *tex;
  const aniso_sampler *sampler;
  unsigned char *rgba;
  unsigned char *coverage; /* how many polygons covered each pixel */
  long pixels;             /* shaded through this plane's cache */
} target;

static void shade_run(void *user, int y, int x0, int count) {
  target *t = (target *)user;
  size_t first = (size_t)y * W + (size_t)x0;
  int k;
  if (t->cache) aniso_shade_span_rgba8(t->cache, t->tex, t->sampler, y, x0, count, t->rgba + 4 * first, 1);
  for (k = 0; k < count; k++) {
    unsigned char *px = t->rgba + 4 * (first + (size_t)k);
    if (!t->cache) px[0] = px[1] = px[2] = 20;
    t->coverage[first + (size_t)k]++;
  }
  t->pixels += count;
}

/* Corner k (0..3) of segment s of plane p, in world coordinates. The four planes meet
   in the corridor's four long edges, so neighbouring polygons share corners exactly. */
static void corner(int p, int s, int k, double out[3]) {
  double y = -1.0 + SEGMENT_LENGTH * (s + (k == 1 || k == 2)); /* k = 0, 3 near; 1, 2 far */
  double side = (k == 2 || k == 3) ? 1.0 : -1.0;               /* across the plane */
  out[1] = y;
  switch (p) {
    case 0: out[0] = side * HALF_WIDTH; out[2] = 0.0; break;             /* floor */
    case 1: out[0] = side * HALF_WIDTH; out[2] = HEIGHT; break;          /* ceiling */
    case 2: out[0] = -HALF_WIDTH; out[2] = side > 0 ? HEIGHT : 0.0; break; /* left wall */
    default: out[0] = HALF_WIDTH; out[2] = side > 0 ? HEIGHT : 0.0; break; /* right wall */
  }
}

/* Each plane's texture mapping: where (u, v) = (0, 0) and the world steps of u and v. */
static void plane_mapping(int p, scene_plane *pl) {
  static const double planes[PLANES][9] = {
      {0, 0, 0, 2, 0, 0, 0, 2, 0},                     /* floor: checkerboard, 2 units a texture */
      {0, 0, HEIGHT, 4, 0, 0, 0, 4, 0},                /* ceiling: grid, 4 units */
      {-HALF_WIDTH, 0, HEIGHT, 0, HEIGHT, 0, 0, 0, -HEIGHT}, /* walls: grid, upright */
      {HALF_WIDTH, 0, HEIGHT, 0, -HEIGHT, 0, 0, 0, -HEIGHT}};
  int k;
  for (k = 0; k < 3; k++) {
    pl->origin[k] = planes[p][k];
    pl->axis_u[k] = planes[p][3 + k];
    pl->axis_v[k] = planes[p][6 + k];
  }
}

int main(int argc, char **argv) {
  static const char *const names[PLANES] = {"floor", "ceiling", "left wall", "right wall"};
  const char *output = argc > 1 ? argv[1] : "corridor.ppm";
  scene_camera cam;
  aniso_cache caches[PLANES];
  aniso_texture checker, grid;
  aniso_sampler sampler;
  target targets[PLANES], far_end;
  unsigned char *rgba = (unsigned char *)malloc((size_t)W * H * 4);
  unsigned char *coverage = (unsigned char *)calloc((size_t)W * H, 1);
  long wrong = 0;
  size_t k;
  int p, s, status = 0;

  if (!rgba || !coverage || scene_texture(&checker, "checker", 256, 8) != ANISO_OK ||
      scene_texture(&grid, "grid", 256, 4) != ANISO_OK) {
    fprintf(stderr, "corridor: cannot set up (out of memory?)\n");
    return 1;
  }
  scene_camera_init(&cam, W, H, 1.3);
  cam.pos[0] = 0.6;
  cam.pos[1] = 0.0;
  cam.pos[2] = 1.4;
  cam.yaw = 0.15;
  cam.pitch = 0.06;
  aniso_sampler_default(&sampler); /* EWA */
  scene_fill(rgba, W, H, 255, 0, 255); /* any pixel left undrawn would show magenta */

  for (p = 0; p < PLANES; p++) {
    scene_plane pl;
    aniso_map map;
    aniso_result r;
    plane_mapping(p, &pl);
    scene_plane_map(&cam, &pl, &map);
    /* One cache per plane, covering the whole screen: its polygons land anywhere. */
    r = aniso_cache_init(&caches[p], ANISO_CACHE_SEPARABLE, ANISO_FLOAT, &map, W, H);
    if (r != ANISO_OK) {
      fprintf(stderr, "corridor: %s cache: %s\n", names[p], aniso_result_string(r));
      return 1;
    }
    targets[p].cache = &caches[p];
    targets[p].tex = p == 0 ? &checker : &grid;
    targets[p].sampler = &sampler;
    targets[p].rgba = rgba;
    targets[p].coverage = coverage;
    targets[p].pixels = 0;
  }

  /* Draw every polygon of every plane, each through its own plane's cache. */
  for (p = 0; p < PLANES; p++)
    for (s = 0; s < SEGMENTS; s++) {
      double world[4 * 3], screen[5 * 2];
      int c, n;
      for (c = 0; c < 4; c++) corner(p, s, c, world + 3 * c);
      n = scene_clip_project(&cam, world, 4, NEAR_Z, screen);
      raster_convex(screen, n, W, H, shade_run, &targets[p]);
    }
  {
    /* The far end: the last floor and ceiling segments' far corners. */
    double world[4 * 3], screen[5 * 2];
    int n;
    corner(0, SEGMENTS - 1, 1, world);
    corner(0, SEGMENTS - 1, 2, world + 3);
    corner(1, SEGMENTS - 1, 2, world + 6);
    corner(1, SEGMENTS - 1, 1, world + 9);
    far_end = targets[0];
    far_end.cache = NULL;
    far_end.pixels = 0;
    n = scene_clip_project(&cam, world, 4, NEAR_Z, screen);
    raster_convex(screen, n, W, H, shade_run, &far_end);
  }

  for (k = 0; k < (size_t)W * H; k++) wrong += coverage[k] != 1;
  printf("corridor: %dx%d, %d planes x %d polygons, EWA, one separable float cache per plane\n", W, H, PLANES, SEGMENTS);
  for (p = 0; p < PLANES; p++)
    printf("  %-10s  one cache (%lu bytes) shaded %6ld pixels of %d polygons\n", names[p],
           (unsigned long)aniso_cache_bytes(ANISO_CACHE_SEPARABLE, ANISO_FLOAT, W, H), targets[p].pixels, SEGMENTS);
  printf("  far end     a plain polygon covering %ld pixels\n", far_end.pixels);
  printf("  pixels not drawn exactly once: %ld of %d\n", wrong, W * H);
  if (wrong != 0) status = 1;
  if (ppm_write_file(output, W, H, rgba, 4, 0) != PPM_OK) {
    fprintf(stderr, "corridor: cannot write %s\n", output);
    status = 1;
  } else {
    printf("  -> %s\n", output);
  }
  for (p = 0; p < PLANES; p++) aniso_cache_free(&caches[p]);
  aniso_texture_free(&checker);
  aniso_texture_free(&grid);
  free(rgba);
  free(coverage);
  return status;
}

/* mesh.h - a textured triangle mesh drawn through the library, for examples/mesh.c and
   tests/test_mesh.c. Not part of the library. Include aniso_cache.h, raster.h and
   scene.h first. Every function is static.

   The mesh is a heightfield terrain (a grid of gx x gy squares, two triangles each) with
   texture coordinates per vertex (u, v) = (x, y) / MESH_TILE. Each triangle is clipped
   against the camera's near plane (in camera space, u and v interpolated with the
   point), projected, and drawn as one convex polygon through its own projective map,
   aniso_map_from_triangle: u/z, v/z and 1/z are affine on the screen, so the map's
   denominator is 1/z itself, which is also the z-buffer's key (larger is nearer).
   A triangle covering at least break_even pixels gets a rectangle cache over its
   bounding box (ANISO_CACHE_SEPARABLE: rows and columns, cheap to build); a smaller
   one is shaded live (ANISO_ACCELERATED, nothing built). mesh_break_even measures
   where the two cost the same on this machine. */
#ifndef ANISO_EXAMPLES_MESH_H
#define ANISO_EXAMPLES_MESH_H

#include <float.h>
#include <stdio.h>

#define MESH_TILE 4.0    /* world units per texture repeat */
#define MESH_NEAR_Z 0.05 /* the near plane, world units in front of the eye */

typedef struct mesh_terrain {
  int gx, gy, vertices, triangles;
  double *pos; /* 3 per vertex */
  double *uv;  /* 2 per vertex */
  int *tri;    /* 3 vertex indices per triangle */
} mesh_terrain;

/* The frame: linear RGBA floats, the z-buffer (1/z, 0 = nothing drawn), which triangle
   drew each pixel (-1: none) and each triangle's map; counts of what was drawn how. */
typedef struct mesh_frame {
  int w, h;
  float *rgba, *depth;
  int *owner;
  aniso_map *maps;
  long cached_triangles, live_triangles, cached_pixels, live_pixels;
} mesh_frame;

static double mesh__height(double x, double y) {
  return 0.9 * sin(0.31 * x) * cos(0.23 * y) + 0.35 * sin(0.71 * x + 0.53 * y) + 0.02 * y;
}

/* A gx x gy grid over x in [-w/2, w/2], y in [y0, y0 + depth]; 0 when out of memory. */
SCENE__API int mesh_terrain_init(mesh_terrain *m, int gx, int gy, double width, double y0, double depth) {
  int i, j, k = 0;
  memset(m, 0, sizeof *m);
  m->gx = gx;
  m->gy = gy;
  m->vertices = (gx + 1) * (gy + 1);
  m->triangles = 2 * gx * gy;
  m->pos = (double *)malloc(sizeof(double) * 3 * (size_t)m->vertices);
  m->uv = (double *)malloc(sizeof(double) * 2 * (size_t)m->vertices);
  m->tri = (int *)malloc(sizeof(int) * 3 * (size_t)m->triangles);
  if (!m->pos || !m->uv || !m->tri) return 0;
  for (j = 0; j <= gy; j++)
    for (i = 0; i <= gx; i++, k++) {
      double x = -0.5 * width + width * i / gx, y = y0 + depth * j / gy;
      m->pos[3 * k] = x;
      m->pos[3 * k + 1] = y;
      m->pos[3 * k + 2] = mesh__height(x, y);
      m->uv[2 * k] = x / MESH_TILE;
      m->uv[2 * k + 1] = y / MESH_TILE;
    }
  for (j = 0, k = 0; j < gy; j++)
    for (i = 0; i < gx; i++) {
      int a = j * (gx + 1) + i, b = a + 1, c = a + gx + 1, d = c + 1;
      m->tri[k++] = a; m->tri[k++] = b; m->tri[k++] = d;
      m->tri[k++] = a; m->tri[k++] = d; m->tri[k++] = c;
    }
  return 1;
}

SCENE__API void mesh_terrain_free(mesh_terrain *m) {
  free(m->pos);
  free(m->uv);
  free(m->tri);
  memset(m, 0, sizeof *m);
}

/* A low eye over the terrain's near edge, looking along it at a grazing angle. */
SCENE__API void mesh_view(scene_camera *cam, int w, int h) {
  scene_camera_init(cam, w, h, 1.3);
  cam->pos[0] = 0.0;
  cam->pos[1] = -3.0;
  cam->pos[2] = 1.6;
  cam->pitch = 0.12;
}

SCENE__API int mesh_frame_init(mesh_frame *f, int w, int h, int triangles) {
  memset(f, 0, sizeof *f);
  f->w = w;
  f->h = h;
  f->rgba = (float *)malloc(sizeof(float) * 4 * (size_t)w * (size_t)h);
  f->depth = (float *)malloc(sizeof(float) * (size_t)w * (size_t)h);
  f->owner = (int *)malloc(sizeof(int) * (size_t)w * (size_t)h);
  f->maps = (aniso_map *)malloc(sizeof(aniso_map) * (size_t)triangles);
  return f->rgba && f->depth && f->owner && f->maps;
}

SCENE__API void mesh_frame_free(mesh_frame *f) {
  free(f->rgba);
  free(f->depth);
  free(f->owner);
  free(f->maps);
  memset(f, 0, sizeof *f);
}

/* One triangle after clipping: at most 4 points, screen (x, y), 1/z and (u, v). */
typedef struct mesh__polygon {
  int n;
  double xy[8], inv_z[4], uv[8];
} mesh__polygon;

/* Clips triangle t to z > MESH_NEAR_Z in camera space and projects it. Each crossing
   is computed from the edge's lower-numbered vertex, so the two triangles sharing the
   edge get the very same point (raster.h's shared-edge rule then still holds). */
static void mesh__clip_project(const mesh_terrain *m, int t, const scene_camera *cam, mesh__polygon *out) {
  double right[3], down[3], fwd[3], cs[3][3];
  int k, j;
  scene_camera_basis(cam, right, down, fwd);
  for (k = 0; k < 3; k++) {
    const double *p = m->pos + 3 * m->tri[3 * t + k];
    double q[3];
    for (j = 0; j < 3; j++) q[j] = p[j] - cam->pos[j];
    cs[k][0] = scene__dot(q, right);
    cs[k][1] = scene__dot(q, down);
    cs[k][2] = scene__dot(q, fwd);
  }
  out->n = 0;
  for (k = 0; k < 3; k++) {
    int a = k, b = (k + 1) % 3, ia = m->tri[3 * t + a], ib = m->tri[3 * t + b];
    double point[5]; /* camera x, y, z, u, v */
    int emit[2] = {cs[a][2] > MESH_NEAR_Z, (cs[a][2] > MESH_NEAR_Z) != (cs[b][2] > MESH_NEAR_Z)}, e;
    for (e = 0; e < 2; e++) {
      if (!emit[e]) continue;
      if (e == 0) {
        for (j = 0; j < 3; j++) point[j] = cs[a][j];
        point[3] = m->uv[2 * ia];
        point[4] = m->uv[2 * ia + 1];
      } else {
        int s = ia < ib ? a : b, d = ia < ib ? b : a, is = ia < ib ? ia : ib, id = ia < ib ? ib : ia;
        double f = (MESH_NEAR_Z - cs[s][2]) / (cs[d][2] - cs[s][2]);
        for (j = 0; j < 3; j++) point[j] = cs[s][j] + f * (cs[d][j] - cs[s][j]);
        point[2] = MESH_NEAR_Z; /* exactly on the plane */
        point[3] = m->uv[2 * is] + f * (m->uv[2 * id] - m->uv[2 * is]);
        point[4] = m->uv[2 * is + 1] + f * (m->uv[2 * id + 1] - m->uv[2 * is + 1]);
      }
      out->xy[2 * out->n] = 0.5 * cam->w + cam->focal * point[0] / point[2];
      out->xy[2 * out->n + 1] = 0.5 * cam->h + cam->focal * point[1] / point[2];
      out->inv_z[out->n] = 1.0 / point[2];
      out->uv[2 * out->n] = point[3];
      out->uv[2 * out->n + 1] = point[4];
      out->n++;
    }
  }
}

/* What the rasterizer's callback needs: the triangle's map and cache, the frame. */
typedef struct mesh__target {
  mesh_frame *f;
  const aniso_cache *cache;
  const aniso_map *map;
  const aniso_texture *tex;
  const aniso_sampler *sampler;
  int triangle;
  long pixels;
} mesh__target;

/* A covered run: the pixels nearer than what the z-buffer holds are shaded, in runs. */
static void mesh__shade_run(void *user, int y, int x0, int count) {
  mesh__target *t = (mesh__target *)user;
  mesh_frame *f = t->f;
  const aniso_map *m = t->map;
  size_t row = (size_t)y * (size_t)f->w;
  int x = x0, end = x0 + count;
  while (x < end) {
    int first;
    while (x < end && !((float)(m->g * (x + 0.5) + m->h * (y + 0.5) + m->i) > f->depth[row + (size_t)x])) x++;
    first = x;
    while (x < end && (float)(m->g * (x + 0.5) + m->h * (y + 0.5) + m->i) > f->depth[row + (size_t)x]) {
      f->depth[row + (size_t)x] = (float)(m->g * (x + 0.5) + m->h * (y + 0.5) + m->i);
      f->owner[row + (size_t)x] = t->triangle;
      x++;
    }
    if (x > first) aniso_shade_span(t->cache, t->tex, t->sampler, y, first, x - first, f->rgba + 4 * (row + (size_t)first));
    t->pixels += x - first;
  }
}

/* Twice the polygon's signed area, in pixels. */
static double mesh__area2(const mesh__polygon *p) {
  double a = 0.0;
  int k;
  for (k = 0; k < p->n; k++) {
    const double *s = p->xy + 2 * k, *e = p->xy + 2 * ((k + 1) % p->n);
    a += s[0] * e[1] - e[0] * s[1];
  }
  return a;
}

/* Draws the mesh into f (cleared to the sky first); triangles covering at least
   break_even pixels on screen get a rectangle cache, smaller ones are shaded live.
   Returns 0 when a cache cannot be built (out of memory). */
SCENE__API int mesh_render(const mesh_terrain *m, const scene_camera *cam, const aniso_texture *tex,
                           const aniso_sampler *sampler, double break_even, mesh_frame *f) {
  static const float sky[4] = {0.45f, 0.6f, 0.85f, 1.0f};
  size_t k, pixels = (size_t)f->w * (size_t)f->h;
  int t;
  for (k = 0; k < pixels; k++) {
    memcpy(f->rgba + 4 * k, sky, sizeof sky);
    f->depth[k] = 0.0f;
    f->owner[k] = -1;
  }
  f->cached_triangles = f->live_triangles = f->cached_pixels = f->live_pixels = 0;
  for (t = 0; t < m->triangles; t++) {
    mesh__polygon p;
    mesh__target target;
    aniso_cache cache;
    double x_lo = DBL_MAX, x_hi = -DBL_MAX, y_lo = DBL_MAX, y_hi = -DBL_MAX, area;
    int j, x0, y0, x1, y1, cached;
    mesh__clip_project(m, t, cam, &p);
    if (p.n < 3 || aniso_map_from_triangle(&f->maps[t], p.xy, p.inv_z, p.uv) != ANISO_OK) continue;
    for (j = 0; j < p.n; j++) {
      x_lo = fmin(x_lo, p.xy[2 * j]); x_hi = fmax(x_hi, p.xy[2 * j]);
      y_lo = fmin(y_lo, p.xy[2 * j + 1]); y_hi = fmax(y_hi, p.xy[2 * j + 1]);
    }
    /* the bounding box's pixels, clipped to the screen */
    x0 = (int)fmax(0.0, floor(x_lo)); x1 = (int)fmin((double)f->w, ceil(x_hi));
    y0 = (int)fmax(0.0, floor(y_lo)); y1 = (int)fmin((double)f->h, ceil(y_hi));
    if (x1 <= x0 || y1 <= y0) continue;
    area = 0.5 * fabs(mesh__area2(&p));
    cached = area >= break_even;
    if (aniso_cache_init_rect(&cache, cached ? ANISO_CACHE_SEPARABLE : ANISO_ACCELERATED, ANISO_FLOAT, &f->maps[t],
                              x0, y0, x1 - x0, y1 - y0) != ANISO_OK)
      return 0;
    target.f = f;
    target.cache = &cache;
    target.map = &f->maps[t];
    target.tex = tex;
    target.sampler = sampler;
    target.triangle = t;
    target.pixels = 0;
    raster_convex(p.xy, p.n, f->w, f->h, mesh__shade_run, &target);
    aniso_cache_free(&cache);
    if (cached) {
      f->cached_triangles++;
      f->cached_pixels += target.pixels;
    } else {
      f->live_triangles++;
      f->live_pixels += target.pixels;
    }
  }
  return 1;
}

/* Seconds for one triangle's coefficients (init_rect, the ellipses of its rows, free)
   by method, the best of a few runs of reps triangles: a right triangle of the given
   area on a receding floor. The filtering after it costs the same for both methods. */
static double mesh__triangle_seconds(aniso_method method, double area, int reps) {
  int leg = (int)ceil(sqrt(2.0 * area)), run, r, y;
  double best = 1e30, xy[6], inv_z[3] = {1.0, 0.8, 0.5}, uv[6] = {0, 0, 2, 0, 0, 3};
  aniso_map map;
  aniso_ellipse row[512];
  volatile float sink = 0.0f;
  if (leg > 512) leg = 512;
  xy[0] = 10; xy[1] = 10; xy[2] = 10 + leg; xy[3] = 10; xy[4] = 10; xy[5] = 10 + leg;
  if (aniso_map_from_triangle(&map, xy, inv_z, uv) != ANISO_OK) return 0.0;
  for (run = 0; run < 5; run++) {
    double t0 = scene_seconds(), t;
    for (r = 0; r < reps; r++) {
      aniso_cache c;
      if (aniso_cache_init_rect(&c, method, ANISO_FLOAT, &map, 10, 10, leg, leg) != ANISO_OK) return 0.0;
      for (y = 0; y < leg; y++) { /* the triangle's part of row y */
        aniso_cache_ellipse_span(&c, 10 + y, 10, leg - y, row);
        sink = sink + row[0].A;
      }
      aniso_cache_free(&c);
    }
    t = (scene_seconds() - t0) / reps;
    if (t < best) best = t;
  }
  (void)sink;
  return best;
}

/* The triangle area (pixels, powers of 4 from 16 to 65536) from which a rectangle
   cache is faster than the live method, and a table of both to report (NULL: none). */
SCENE__API double mesh_break_even(FILE *report) {
  double area, found = 0.0;
  if (report) fprintf(report, "  area px    live ns/px   rect cache ns/px\n");
  for (area = 16.0; area <= 65536.0; area *= 4.0) {
    int reps = (int)(200000.0 / area) + 1;
    double live = mesh__triangle_seconds(ANISO_ACCELERATED, area, reps) / area;
    double rect = mesh__triangle_seconds(ANISO_CACHE_SEPARABLE, area, reps) / area;
    if (report) fprintf(report, "  %7.0f    %9.2f    %9.2f\n", area, 1e9 * live, 1e9 * rect);
    if (found == 0.0 && rect < live) found = area;
  }
  return found > 0.0 ? found : 65536.0;
}

#endif /* ANISO_EXAMPLES_MESH_H */

/* scene.h - what the examples share: a pinhole camera, the projective map it gives a
   textured plane, procedural textures, and a frame loop that shades whole rows.
   Not part of the library. Include aniso_cache.h (with the implementation, in one file)
   before this file. Every function is static.

   World: z up, units are arbitrary (say metres). A plane is given by a point where
   (u, v) = (0, 0) and the two world vectors that take u and v one texture size
   further: a point p of the plane has texture coordinates (u, v) when
       p = origin + u * axis_u + v * axis_v.
   Camera: x right, y down, z forward (so screen y grows downwards, as the library's
   convention says), pinhole at the centre of the screen. */
#ifndef ANISO_EXAMPLES_SCENE_H
#define ANISO_EXAMPLES_SCENE_H

#include <ctype.h>
#include <math.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>
#include "aniso_cache.h"

#if defined(__GNUC__) || defined(__clang__)
#define SCENE__API static __attribute__((unused))
#else
#define SCENE__API static
#endif

typedef struct scene_camera {
  double pos[3];    /* the eye, in world units */
  double yaw;       /* radians: 0 looks along +y, positive turns to the left (towards -x) */
  double pitch;     /* radians: positive looks down */
  double focal;     /* focal length in pixels */
  int w, h;         /* screen size; the optical axis goes through (w/2, h/2) */
} scene_camera;

typedef struct scene_plane {
  double origin[3], axis_u[3], axis_v[3];
} scene_plane;

static double scene__dot(const double a[3], const double b[3]) { return a[0] * b[0] + a[1] * b[1] + a[2] * b[2]; }
static void scene__cross(const double a[3], const double b[3], double out[3]) {
  out[0] = a[1] * b[2] - a[2] * b[1];
  out[1] = a[2] * b[0] - a[0] * b[2];
  out[2] = a[0] * b[1] - a[1] * b[0];
}

/* The camera's right, down and forward unit vectors in world coordinates. */
SCENE__API void scene_camera_basis(const scene_camera *cam, double right[3], double down[3], double fwd[3]) {
  double cy = cos(cam->yaw), sy = sin(cam->yaw), cp = cos(cam->pitch), sp = sin(cam->pitch);
  /* Level and looking along +y: right = +x, down = -z, forward = +y; then pitch
     (forward dips towards down), then yaw about z. */
  fwd[0] = -sy * cp;  fwd[1] = cy * cp;  fwd[2] = -sp;
  down[0] = sy * sp;  down[1] = -cy * sp; down[2] = -cp;
  right[0] = cy;      right[1] = sy;      right[2] = 0.0;
}

/* A camera of the given field of view (horizontal, radians) for a w x h screen. */
SCENE__API void scene_camera_init(scene_camera *cam, int w, int h, double fov_x) {
  memset(cam, 0, sizeof *cam);
  cam->w = w;
  cam->h = h;
  cam->focal = 0.5 * w / tan(0.5 * fov_x);
}

/* The projective map from screen (x, y) to the plane's (u, v) as this camera sees it.
   The ray through screen point (x, y) is d = M (x, y, 1) with M linear, and the ray
   meets the plane where eye + t d = origin + u axis_u + v axis_v; Cramer's rule gives
   u, v and t as ratios of expressions linear in d, hence in (x, y, 1): that is the
   library's map. The sign is chosen so that the denominator is positive where t > 0,
   i.e. where the plane lies in front of the eye. Returns 0 (map unusable) when the
   eye lies on the plane. */
SCENE__API int scene_plane_map(const scene_camera *cam, const scene_plane *pl, aniso_map *map) {
  double right[3], down[3], fwd[3], col_x[3], col_y[3], col_1[3], w[3];
  double nu[3], nv[3], nd[3];
  double cx = 0.5 * cam->w, cy = 0.5 * cam->h, f = cam->focal, sign;
  int k;
  scene_camera_basis(cam, right, down, fwd);
  for (k = 0; k < 3; k++) {
    col_x[k] = right[k] / f;                                   /* d = col_x x + col_y y + col_1 */
    col_y[k] = down[k] / f;
    col_1[k] = fwd[k] - (cx / f) * right[k] - (cy / f) * down[k];
    w[k] = pl->origin[k] - cam->pos[k];
  }
  scene__cross(pl->axis_v, w, nu);       /* u = d.(axis_v x w) / d.(axis_u x axis_v) */
  scene__cross(w, pl->axis_u, nv);       /* v = d.(w x axis_u) / d.(axis_u x axis_v) */
  scene__cross(pl->axis_u, pl->axis_v, nd);
  sign = scene__dot(w, nd);              /* t = w.(axis_u x axis_v) / d.(axis_u x axis_v) */
  if (sign == 0.0) return 0;
  sign = sign > 0.0 ? 1.0 : -1.0;
  map->a = sign * scene__dot(nu, col_x); map->b = sign * scene__dot(nu, col_y); map->c = sign * scene__dot(nu, col_1);
  map->d = sign * scene__dot(nv, col_x); map->e = sign * scene__dot(nv, col_y); map->f = sign * scene__dot(nv, col_1);
  map->g = sign * scene__dot(nd, col_x); map->h = sign * scene__dot(nd, col_y); map->i = sign * scene__dot(nd, col_1);
  return 1;
}

/* A horizontal ground plane z = 0, one texture per 'tile' world units, the texture's
   axes turned by 'angle' radians against the world's (so that, seen by a camera
   looking along y, the footprints are not axis-aligned ellipses). */
SCENE__API void scene_ground(scene_plane *pl, double tile, double angle) {
  memset(pl, 0, sizeof *pl);
  pl->axis_u[0] = tile * cos(angle);
  pl->axis_u[1] = tile * sin(angle);
  pl->axis_v[0] = -tile * sin(angle);
  pl->axis_v[1] = tile * cos(angle);
}

/* The classic demonstration view: an eye 1 unit above the ground, looking along +y
   and a little down, so that the horizon crosses the screen at 30 % of its height. */
SCENE__API void scene_ground_view(scene_camera *cam, scene_plane *ground, int w, int h) {
  scene_camera_init(cam, w, h, 1.2);  /* about 69 degrees across */
  cam->pos[2] = 1.0;
  cam->pitch = atan((0.5 - 0.3) * h / cam->focal);
  scene_ground(ground, 2.0, 0.5);
}

/* Screen position of world point p, given the camera's basis; 0 unless p lies more
   than near_z in front of the eye. */
static int scene__to_screen(const scene_camera *cam, const double right[3], const double down[3], const double fwd[3],
                            const double p[3], double near_z, double *sx, double *sy) {
  double q[3], z;
  int k;
  for (k = 0; k < 3; k++) q[k] = p[k] - cam->pos[k];
  z = scene__dot(q, fwd);
  if (!(z > near_z)) return 0;
  *sx = 0.5 * cam->w + cam->focal * scene__dot(q, right) / z;
  *sy = 0.5 * cam->h + cam->focal * scene__dot(q, down) / z;
  return 1;
}

/* World point to screen. Returns 0 (nothing written) when the point is not more than
   near_z in front of the eye. */
SCENE__API int scene_project(const scene_camera *cam, const double p[3], double near_z, double *sx, double *sy) {
  double right[3], down[3], fwd[3];
  scene_camera_basis(cam, right, down, fwd);
  return scene__to_screen(cam, right, down, fwd, p, near_z, sx, sy);
}

static int scene__before(const double a[3], const double b[3]) {
  return a[0] != b[0] ? a[0] < b[0] : a[1] != b[1] ? a[1] < b[1] : a[2] < b[2];
}

/* Clips the convex world polygon p[0..n-1] (3 doubles a point) to the part more than
   near_z in front of the eye and projects it: writes at most n + 1 screen points
   (2 doubles each) to xy and returns how many. Where an edge crosses the near plane
   the crossing is computed from the edge's endpoints in a fixed order, so that two
   polygons sharing the edge get the very same point, and the rasterizer's
   shared-edge rule still holds after clipping. */
SCENE__API int scene_clip_project(const scene_camera *cam, const double *p, int n, double near_z, double *xy) {
  double right[3], down[3], fwd[3];
  int k, m = 0;
  scene_camera_basis(cam, right, down, fwd);
  for (k = 0; k < n; k++) {
    const double *a = p + 3 * k, *b = p + 3 * ((k + 1) % n);
    double qa[3], qb[3], za, zb;
    int j;
    for (j = 0; j < 3; j++) {
      qa[j] = a[j] - cam->pos[j];
      qb[j] = b[j] - cam->pos[j];
    }
    za = scene__dot(qa, fwd);
    zb = scene__dot(qb, fwd);
    if (za > near_z && scene__to_screen(cam, right, down, fwd, a, near_z, &xy[2 * m], &xy[2 * m + 1])) m++;
    if ((za > near_z) != (zb > near_z)) {
      const double *s = a, *e = b;
      double zs = za, ze = zb, t, cross[3];
      if (scene__before(b, a)) {
        s = b; e = a; zs = zb; ze = za;
      }
      t = (near_z - zs) / (ze - zs);
      for (j = 0; j < 3; j++) cross[j] = s[j] + t * (e[j] - s[j]);
      /* The crossing lies on the near plane, up to rounding: accept it at half the distance. */
      if (scene__to_screen(cam, right, down, fwd, cross, 0.5 * near_z, &xy[2 * m], &xy[2 * m + 1])) m++;
    }
  }
  return m;
}

/* ---- procedural textures (RGBA8, size x size, tiling seamlessly) ---- */

/* A black and white checkerboard of cells x cells squares: the hardest case for
   aliasing, a square wave at the texture's full contrast. */
SCENE__API void scene_checker(unsigned char *rgba, int size, int cells) {
  int x, y;
  for (y = 0; y < size; y++) {
    for (x = 0; x < size; x++) {
      int on = ((x * cells / size) + (y * cells / size)) & 1;
      unsigned char *p = rgba + 4 * ((size_t)y * (size_t)size + (size_t)x);
      p[0] = p[1] = p[2] = (unsigned char)(on ? 235 : 20);
      p[3] = 255;
    }
  }
}

/* Thin dark lines (2 texels) on a light, slightly tinted ground: cells x cells tiles. */
SCENE__API void scene_grid(unsigned char *rgba, int size, int cells) {
  int x, y, period = size / cells > 0 ? size / cells : 1;
  for (y = 0; y < size; y++) {
    for (x = 0; x < size; x++) {
      int line = (x % period) < 2 || (y % period) < 2;
      unsigned char *p = rgba + 4 * ((size_t)y * (size_t)size + (size_t)x);
      p[0] = (unsigned char)(line ? 30 : 230);
      p[1] = (unsigned char)(line ? 30 : 220);
      p[2] = (unsigned char)(line ? 60 : 190);
      p[3] = 255;
    }
  }
}

/* A texture of the named pattern ("checker" or "grid"), size x size texels in
   cells x cells tiles, as sRGB bytes (what aniso_texture_init_rgba8 returns, or
   ANISO_ERROR_BAD_ENUM for another name). */
SCENE__API aniso_result scene_texture(aniso_texture *tex, const char *pattern, int size, int cells) {
  unsigned char *texels;
  aniso_result r;
  int checker = strcmp(pattern, "checker") == 0;
  if (!checker && strcmp(pattern, "grid") != 0) return ANISO_ERROR_BAD_ENUM;
  texels = (unsigned char *)malloc((size_t)size * (size_t)size * 4u);
  if (!texels) return ANISO_ERROR_OUT_OF_MEMORY;
  if (checker) scene_checker(texels, size, cells);
  else scene_grid(texels, size, cells);
  r = aniso_texture_init_rgba8(tex, texels, size, size, 0, 1);
  free(texels);
  return r;
}

/* Fills a w x h RGBA8 frame with one colour (the sky: the library leaves pixels with
   no footprint untouched). */
SCENE__API void scene_fill(unsigned char *rgba, int w, int h, unsigned char r, unsigned char g, unsigned char b) {
  size_t k, n = (size_t)w * (size_t)h;
  for (k = 0; k < n; k++) {
    rgba[4 * k] = r;
    rgba[4 * k + 1] = g;
    rgba[4 * k + 2] = b;
    rgba[4 * k + 3] = 255;
  }
}

/* Shades the row blocks first, first + step, first + 2 step, ... (SCENE_ROW_BLOCK rows
   each) of a w x h RGBA8 frame through one cache: one aniso_shade_span_rgba8 call per
   row. Several threads may run this at once on one cache and texture with different
   'first' (the cache is read-only). Blocks rather than alternate rows: neighbouring
   rows read the same texels, so a block stays in one core's caches (make bench, two
   threads, anisotropic: 1.47x to 1.64x with alternate rows, 1.73x to 1.92x with
   blocks of 8). */
#define SCENE_ROW_BLOCK 8
SCENE__API void scene_shade_rows(const aniso_cache *cache, const aniso_texture *tex, const aniso_sampler *sampler,
                                 int w, int h, int first, int step, unsigned char *rgba) {
  int y;
  for (y = 0; y < h; y++)
    if ((y / SCENE_ROW_BLOCK) % step == first)
      aniso_shade_span_rgba8(cache, tex, sampler, y, 0, w, rgba + (size_t)y * (size_t)w * 4u, 1);
}

/* ---- names on the command line, timing ---- */

/* "nearest", "bilinear", ... for the filters; NULL past the last one. */
SCENE__API const char *scene_filter_name(int filter) {
  switch (filter) {
    case ANISO_FILTER_NEAREST: return "nearest";
    case ANISO_FILTER_BILINEAR: return "bilinear";
    case ANISO_FILTER_TRILINEAR: return "trilinear";
    case ANISO_FILTER_ANISOTROPIC: return "anisotropic";
    case ANISO_FILTER_EWA: return "ewa";
    case ANISO_FILTER_EWA_FAST: return "ewa-fast";
    default: return NULL;
  }
}

/* "classic", ..., "separable" for the coefficient methods; NULL past the last one. */
SCENE__API const char *scene_method_name(int method) {
  switch (method) {
    case ANISO_CLASSIC: return "classic";
    case ANISO_ACCELERATED: return "accelerated";
    case ANISO_CACHE_ELLIPSE: return "ellipse";
    case ANISO_CACHE_NUMERATORS: return "numerators";
    case ANISO_CACHE_NUMERATORS_DENOMINATORS: return "numerators-denominators";
    case ANISO_CACHE_SEPARABLE: return "separable";
    default: return NULL;
  }
}

/* The index whose name (by one of the two functions above) is s, or -1. */
/* Names on a command line match whatever their case ("EWA" is "ewa"). */
SCENE__API int scene_same_name(const char *a, const char *b) {
  for (; *a && tolower((unsigned char)*a) == tolower((unsigned char)*b); a++, b++) {}
  return tolower((unsigned char)*a) == tolower((unsigned char)*b);
}

SCENE__API int scene_lookup(const char *(*name)(int), const char *s) {
  int k;
  for (k = 0; name(k); k++)
    if (scene_same_name(name(k), s)) return k;
  return -1;
}

/* Wall-clock seconds from an arbitrary origin (CPU seconds where the build lacks POSIX
   clocks: define _POSIX_C_SOURCE before the first #include to get the wall clock). */
SCENE__API double scene_seconds(void) {
#if defined(CLOCK_MONOTONIC)
  struct timespec ts;
  clock_gettime(CLOCK_MONOTONIC, &ts);
  return (double)ts.tv_sec + 1e-9 * (double)ts.tv_nsec;
#else
  return (double)clock() / CLOCKS_PER_SEC;
#endif
}

#endif /* ANISO_EXAMPLES_SCENE_H */

/* animate.c - a camera flying over the ground plane, one cache kept across frames with
   aniso_cache_update (the paper's dynamic caching). Writes frame_000.ppm, frame_001.ppm,
   ... and reports per frame what the update had to rebuild.

   Four phases:
   - the camera glides straight ahead at a constant height: seen from the camera, the
     ground only slides, which is a texture scroll (aniso_map_scroll): u and v move,
     every derivative stays, so nothing is rebuilt;
   - the camera turns, then climbs: the projection changes and the row and column
     numerators are rebuilt, but not the per-pixel denominators: the denominator is
     the ray's vertical component, which neither the heading nor the height changes;
   - the camera tilts (looks further down): now the denominators change too.
   Run `animate --help`. */
#define _POSIX_C_SOURCE 200809L /* mkdir under -std=c99 */
#define ANISO_CACHE_IMPLEMENTATION
#include "aniso_cache.h"
#include <errno.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>
#include "ppm.h"
#include "scene.h"

#define W 320
#define H 180

/* Texture coordinates of ground point (x, y): solve (x, y) = du axis_u + dv axis_v for
   the ground's (orthogonal) axes. */
static void ground_coords(const scene_plane *g, double x, double y, double *du, double *dv) {
  double uu = g->axis_u[0] * g->axis_u[0] + g->axis_u[1] * g->axis_u[1];
  double vv = g->axis_v[0] * g->axis_v[0] + g->axis_v[1] * g->axis_v[1];
  *du = (x * g->axis_u[0] + y * g->axis_u[1]) / uu;
  *dv = (x * g->axis_v[0] + y * g->axis_v[1]) / vv;
}

static void usage(FILE *f) {
  fprintf(f, "usage: animate [FOLDER [FRAMES]]\n"
             "Flies a camera over the ground plane, one cache kept across frames with\n"
             "aniso_cache_update, and writes FOLDER/frame_000.ppm, ... (%dx%d, 4 phases of FRAMES\n"
             "frames: glide, turn, climb, tilt), saying per frame what the update rebuilt.\n"
             "  FOLDER      where the frames go (default build/animate; made if missing)\n"
             "  FRAMES      frames per phase, 1..1000 (default 6)\n"
             "  -h, --help  this text\n",
          W, H);
}

/* mkdir -p: each folder of path in turn; one that exists is fine. 0 and errno if not. */
static int make_folders(const char *path) {
  char part[1024];
  size_t n = strlen(path), k;
  if (n == 0 || n >= sizeof part) {
    errno = ENAMETOOLONG;
    return 0;
  }
  for (k = 1; k <= n; k++)
    if (k == n || path[k] == '/') {
      memcpy(part, path, k);
      part[k] = '\0';
      if (mkdir(part, 0777) != 0 && errno != EEXIST) return 0;
    }
  return 1;
}

int main(int argc, char **argv) {
  const char *dir = "build/animate";
  int per_phase = 6;
  scene_camera cam;
  scene_plane ground;
  aniso_cache cache;
  aniso_texture tex;
  aniso_sampler sampler;
  unsigned char *rgba = (unsigned char *)malloc((size_t)W * H * 4);
  double x = 0.0, y = 0.0;
  int frame, frames, scroll_rebuilds = 0;
  aniso_result r;

  if (argc > 1 && (!strcmp(argv[1], "-h") || !strcmp(argv[1], "--help"))) {
    usage(stdout);
    free(rgba);
    return 0;
  }
  if (argc > 3 || (argc > 1 && argv[1][0] == '-')) {
    fprintf(stderr, "animate: expected at most a folder and a number of frames (see animate --help)\n");
    free(rgba);
    return 2;
  }
  if (argc > 1) dir = argv[1];
  if (argc > 2) {
    char *end = argv[2];
    long n = argv[2][0] >= '0' && argv[2][0] <= '9' ? strtol(argv[2], &end, 10) : 0;
    if (n < 1 || n > 1000 || *end != '\0') {
      fprintf(stderr, "animate: frames per phase '%s': expected a whole number from 1 to 1000\n", argv[2]);
      free(rgba);
      return 2;
    }
    per_phase = (int)n;
  }
  if (!make_folders(dir)) {
    fprintf(stderr, "animate: folder '%s': %s\n", dir, strerror(errno));
    free(rgba);
    return 1;
  }
  if (!rgba) {
    fprintf(stderr, "animate: out of memory\n");
    return 1;
  }
  r = scene_texture(&tex, "checker", 512, 8);
  if (r != ANISO_OK) {
    fprintf(stderr, "animate: texture: %s\n", aniso_result_string(r));
    return 1;
  }
  aniso_sampler_default(&sampler);
  scene_ground_view(&cam, &ground, W, H);
  frames = 4 * per_phase;

  printf("animate: %d frames of %dx%d, one cache (numerators-denominators, float), updated per frame\n", frames, W, H);
  for (frame = 0; frame < frames; frame++) {
    int phase = frame / per_phase, rows, columns;
    size_t pixels;
    unsigned bits;
    aniso_map map;
    double du, dv;
    char path[1024];
    static const char *const what_names[4] = {"glides ahead", "turns", "climbs", "tilts"};
    const char *what = what_names[phase];

    if (frame > 0) {
      if (phase == 1) cam.yaw += 0.03;
      if (phase == 2) cam.pos[2] += 0.05;
      if (phase == 3) cam.pitch += 0.01;
      x -= 0.1 * sin(cam.yaw); /* a step of 0.1 along the view direction */
      y += 0.1 * cos(cam.yaw);
    }
    /* The camera's map at the origin, then the ground slid under it: moving the eye
       parallel to the plane changes (u, v) by a constant and nothing else. */
    cam.pos[0] = cam.pos[1] = 0.0;
    scene_plane_map(&cam, &ground, &map);
    ground_coords(&ground, x, y, &du, &dv);
    aniso_map_scroll(&map, du, dv);

    r = frame == 0 ? aniso_cache_init(&cache, ANISO_CACHE_NUMERATORS_DENOMINATORS, ANISO_FLOAT, &map, W, H)
                   : aniso_cache_update(&cache, &map, W, H);
    if (r != ANISO_OK) {
      fprintf(stderr, "animate: frame %d: %s\n", frame, aniso_result_string(r));
      if (frame > 0) aniso_cache_free(&cache);
      aniso_texture_free(&tex);
      free(rgba);
      return 1;
    }
    bits = aniso_cache_last_rebuild(&cache);
    aniso_cache_last_rebuild_counts(&cache, &rows, &columns, &pixels);
    if (bits == 0)
      printf("  frame %3d: camera %-12s rebuilt nothing\n", frame, what);
    else
      printf("  frame %3d: camera %-12s rebuilt %3d rows, %3d columns, %6lu pixels%s\n", frame, what, rows, columns,
             (unsigned long)pixels, (bits & ANISO_REBUILT_RESIZED) ? " (new memory)" : "");
    if (phase == 0 && frame > 0 && bits != 0) scroll_rebuilds++;

    scene_fill(rgba, W, H, 150, 180, 220);
    scene_shade_rows(&cache, &tex, &sampler, W, H, 0, 1, rgba);
    snprintf(path, sizeof path, "%s/frame_%03d.ppm", dir, frame);
    if (ppm_write_file(path, W, H, rgba, 4, 0) != PPM_OK) {
      fprintf(stderr, "animate: cannot write %s\n", path);
      aniso_cache_free(&cache);
      aniso_texture_free(&tex);
      free(rgba);
      return 1;
    }
  }
  printf("  -> %s/frame_000.ppm .. frame_%03d.ppm\n", dir, frames - 1);
  if (scroll_rebuilds) fprintf(stderr, "animate: %d scroll frames rebuilt something (expected none)\n", scroll_rebuilds);
  aniso_cache_free(&cache);
  aniso_texture_free(&tex);
  free(rgba);
  return scroll_rebuilds != 0;
}

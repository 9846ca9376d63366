/* mesh.c - a textured triangle mesh: a heightfield terrain of a few hundred triangles
   seen at a grazing angle, each triangle drawn through its own projective map
   (aniso_map_from_triangle), clipped against the near plane, with a z-buffer. Large
   triangles get a rectangle cache over their bounding box, small ones are shaded live:
   the threshold is the break-even area measured first (printed). Then the frame is
   drawn with every filter and timed; the EWA frame is written as a PPM.
   Usage: mesh [output.ppm (default mesh.ppm)] */
#define _POSIX_C_SOURCE 199309L /* clock_gettime, for scene_seconds */
#define ANISO_CACHE_IMPLEMENTATION
#include "aniso_cache.h"
#include <stdio.h>
#include <stdlib.h>
#include "ppm.h"
#include "raster.h"
#include "scene.h"
#include "mesh.h"

#define W 640
#define H 360

static unsigned char srgb_byte(float linear) {
  double c = linear <= 0.0f ? 0.0 : linear >= 1.0f ? 1.0 : (double)linear;
  c = c <= 0.0031308 ? 12.92 * c : 1.055 * pow(c, 1.0 / 2.4) - 0.055;
  return (unsigned char)(c * 255.0 + 0.5);
}

int main(int argc, char **argv) {
  const char *output = argc > 1 ? argv[1] : "mesh.ppm";
  mesh_terrain terrain;
  mesh_frame frame;
  scene_camera cam;
  aniso_texture tex;
  aniso_sampler sampler;
  unsigned char *rgb8 = (unsigned char *)malloc((size_t)W * H * 3);
  double break_even;
  int filter, status = 0;
  size_t k;

  if (!rgb8 || !mesh_terrain_init(&terrain, 20, 10, 40.0, -6.0, 60.0) ||
      !mesh_frame_init(&frame, W, H, terrain.triangles) || scene_texture(&tex, "checker", 256, 8) != ANISO_OK) {
    fprintf(stderr, "mesh: cannot set up (out of memory?)\n");
    return 1;
  }
  printf("mesh: %d triangles, %dx%d; break-even of a rectangle cache (init_rect + ellipses + free, per pixel):\n",
         terrain.triangles, W, H);
  break_even = mesh_break_even(stdout);
  printf("mesh: triangles of %.0f px and more get a rectangle cache (ANISO_CACHE_SEPARABLE), smaller ones are live "
         "(ANISO_ACCELERATED)\n", break_even);
  mesh_view(&cam, W, H);
  for (filter = ANISO_FILTER_NEAREST; filter <= ANISO_FILTER_EWA_FAST; filter++) {
    double best = 1e30;
    int run;
    aniso_sampler_default(&sampler);
    sampler.filter = (aniso_filter)filter;
    for (run = 0; run < 3; run++) {
      double t0 = scene_seconds();
      if (!mesh_render(&terrain, &cam, &tex, &sampler, break_even, &frame)) {
        fprintf(stderr, "mesh: out of memory\n");
        return 1;
      }
      best = fmin(best, scene_seconds() - t0);
    }
    printf("mesh: %-11s %7.2f ms a frame (%ld triangles cached, %ld pixels; %ld live, %ld pixels)\n",
           scene_filter_name(filter), 1e3 * best, frame.cached_triangles, frame.cached_pixels, frame.live_triangles,
           frame.live_pixels);
  }
  for (k = 0; k < (size_t)W * H; k++) {
    rgb8[3 * k] = srgb_byte(frame.rgba[4 * k]);
    rgb8[3 * k + 1] = srgb_byte(frame.rgba[4 * k + 1]);
    rgb8[3 * k + 2] = srgb_byte(frame.rgba[4 * k + 2]);
  }
  if (ppm_write_file(output, W, H, rgb8, 3, 0) != PPM_OK) {
    fprintf(stderr, "mesh: cannot write %s\n", output);
    status = 1;
  } else {
    printf("mesh: ewa -> %s\n", output);
  }
  free(rgb8);
  mesh_frame_free(&frame);
  mesh_terrain_free(&terrain);
  aniso_texture_free(&tex);
  return status;
}

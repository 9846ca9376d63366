/* tests/left_out_unit.c's frame and probe, built with every filter, method and precision (render_all,
   probe_all), with only NEAREST and BILINEAR (render_cheap), and with only NEAREST, BILINEAR,
   ANISO_ACCELERATED in float and no pyramid builder (render_lean, probe_lean). */
#ifndef LEFT_OUT_UNIT_H
#define LEFT_OUT_UNIT_H
#include <stddef.h>
#ifdef __cplusplus
extern "C" {
#endif
typedef struct left_out_how {
  int filter, mag; /* the sampler's filter and mag_filter */
  int method;      /* the cache's */
  int row;         /* the row aniso_sample reads */
} left_out_how;
int render_all(const float *px, int tw, int th, const double screen[8], const double uv[8], int w, int h,
               const left_out_how *how, float *out, unsigned char *bytes, float *sampled);
int render_cheap(const float *px, int tw, int th, const double screen[8], const double uv[8], int w, int h,
                 const left_out_how *how, float *out, unsigned char *bytes, float *sampled);
int render_lean(const float *px, int tw, int th, const double screen[8], const double uv[8], int w, int h,
                const left_out_how *how, float *out, unsigned char *bytes, float *sampled);

/* What a build gives the calls that the lean build leaves out (LEFT_OUT_PROBE_*: the sizes asked). */
enum { LEFT_OUT_PROBE_W = 20, LEFT_OUT_PROBE_H = 12 };
typedef struct left_out_probe {
  int init[6][2];        /* aniso_cache_init's result per method and precision (float, double) */
  int untouched;         /* every init that failed left the cache as it was */
  size_t cache_bytes[6][2]; /* aniso_cache_bytes(method, precision, W, H) */
  int chosen[3];         /* aniso_choose_method: ESTIMATE with budgets 0 and 1 MB, and in double */
  int levels, chain_levels; /* aniso_texture_init_rgba8's levels (W x H); _mips_as_with's given two */
  size_t texture_bytes, storage_bytes; /* the first's allocation, aniso_texture_storage_bytes(RGBA16, W, H) */
} left_out_probe;
void probe_all(left_out_probe *p);
void probe_lean(left_out_probe *p);
#ifdef __cplusplus
}
#endif
#endif

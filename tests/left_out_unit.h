/* tests/left_out_unit.c's frame, built with every filter (render_all) and with only NEAREST
   and BILINEAR (render_cheap). */
#ifndef LEFT_OUT_UNIT_H
#define LEFT_OUT_UNIT_H
#ifdef __cplusplus
extern "C" {
#endif
typedef struct left_out_how {
  int filter, mag; /* the sampler's filter and mag_filter */
  int row;         /* the row aniso_sample reads */
} left_out_how;
int render_all(const float *px, int tw, int th, const double screen[8], const double uv[8], int w, int h,
               const left_out_how *how, float *out, unsigned char *bytes, float *sampled);
int render_cheap(const float *px, int tw, int th, const double screen[8], const double uv[8], int w, int h,
                 const left_out_how *how, float *out, unsigned char *bytes, float *sampled);
#ifdef __cplusplus
}
#endif
#endif

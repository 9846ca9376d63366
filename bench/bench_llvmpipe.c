/* Our trilinear frame beside Mesa's llvmpipe drawing the same one through OSMesa, in one
   run: the bench scene at 1280x720 (bench.h: the ground plane, the 1024 x 1024 sRGB RGBA8
   texture), llvmpipe on one thread (LP_NUM_THREADS=0), GL_LINEAR_MIPMAP_LINEAR over a
   pyramid from glGenerateMipmap, no anisotropy, repeat wrap. Its frame is a clear, one
   quad from the horizon down and a glFinish; ours is bench_units.h's frame of each of make bench's columns
   (its builds: scalar, portable = SSE2 alone, avx2, the default build dispatched at run time, native; and the
   dispatched one capped at each other path, "dispatched-avx2" as a processor without AVX-512 runs it). The
   rounds alternate between llvmpipe and each column; the medians and ranges are printed, and the
   mean difference of llvmpipe's frame from ours (linear bytes: OSMesa's framebuffer is
   not sRGB), which shows both drew the same scene.

   The quad's vertices carry (u Dn, v Dn, 0, Dn) from the map's numerators and denominator:
   with an orthographic projection GL interpolates them linearly in screen space and
   divides per fragment, at the pixel centres, so every fragment gets the map's (u, v).

   make bench-llvmpipe (needs Debian's libosmesa6-dev; skipped where OSMesa is missing).
   Not part of make test. */
#include "bench.h"
#include "bench_units.h"
#include <GL/osmesa.h>

#define ROUNDS_MAX 64

typedef void (*generate_mipmap_fn)(GLenum target);

/* The bench scene in llvmpipe: 0, or 1 if OSMesa could not give a context. */
static int gl_setup(const unsigned char *px, int w, int h, unsigned char *frame, OSMesaContext *ctx) {
  generate_mipmap_fn generate_mipmap;
  GLuint tex;
  setenv("LP_NUM_THREADS", "0", 1); /* read when the context is made */
  setenv("GALLIUM_DRIVER", "llvmpipe", 0);
  *ctx = OSMesaCreateContextExt(OSMESA_RGBA, 0, 0, 0, NULL);
  if (!*ctx || !OSMesaMakeCurrent(*ctx, frame, GL_UNSIGNED_BYTE, w, h)) return 1;
  OSMesaPixelStore(OSMESA_Y_UP, 0); /* row 0 at the top, as ours */
  generate_mipmap = (generate_mipmap_fn)OSMesaGetProcAddress("glGenerateMipmap");
  if (!generate_mipmap) return 1;
  glGenTextures(1, &tex);
  glBindTexture(GL_TEXTURE_2D, tex);
  glTexImage2D(GL_TEXTURE_2D, 0, GL_SRGB8_ALPHA8, BENCH_TEX, BENCH_TEX, 0, GL_RGBA, GL_UNSIGNED_BYTE, px);
  generate_mipmap(GL_TEXTURE_2D);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_LINEAR_MIPMAP_LINEAR);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_LINEAR);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_S, GL_REPEAT);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_T, GL_REPEAT);
  glEnable(GL_TEXTURE_2D);
  glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_REPLACE);
  glViewport(0, 0, w, h);
  glMatrixMode(GL_PROJECTION);
  glLoadIdentity();
  glOrtho(0.0, (double)w, (double)h, 0.0, -1.0, 1.0); /* (x, y) in pixels, y down */
  glMatrixMode(GL_MODELVIEW);
  glLoadIdentity();
  glClearColor(0.0f, 0.0f, 0.0f, 0.0f);
  return glGetError() != GL_NO_ERROR;
}

static void gl_vertex(const aniso_map *m, double x, double y) {
  glTexCoord4d(m->a * x + m->b * y + m->c, m->d * x + m->e * y + m->f, 0.0, m->g * x + m->h * y + m->i);
  glVertex2d(x, y);
}

/* One frame: the screen below the horizon (the level scene's map has g = 0: Dn = h y + i). */
static double gl_frame_ms(const aniso_map *m, int w, int h) {
  double t0 = bench_now_ms(), top = -m->i / m->h + 1e-3;
  glClear(GL_COLOR_BUFFER_BIT);
  glBegin(GL_QUADS);
  gl_vertex(m, 0.0, top);
  gl_vertex(m, (double)w, top);
  gl_vertex(m, (double)w, (double)h);
  gl_vertex(m, 0.0, (double)h);
  glEnd();
  glFinish();
  return bench_now_ms() - t0;
}

static double our_frame_ms(const bench_column *c, int output) {
  double t0;
  bench_column_select(c);
  t0 = bench_now_ms();
  c->unit->rows(2 /* trilinear */, 8.0f, 0, 1, output);
  return bench_now_ms() - t0;
}

int main(int argc, char **argv) {
  const int w = 1280, h = 720;
  bench_column cols[BENCH_MAX_COLUMNS];
  const bench_column *native;
  const int outputs[2] = {BENCH_OUT_FLOAT, BENCH_OUT_SRGB8};
  int rounds = argc > 1 ? atoi(argv[1]) : 11, r, k, o, first_row = (int)ceil(0.3 * h), n;
  unsigned char *px = (unsigned char *)malloc((size_t)BENCH_TEX * BENCH_TEX * 4);
  unsigned char *frame = (unsigned char *)calloc((size_t)w * (size_t)h, 4);
  static double ms[1 + BENCH_MAX_COLUMNS * 2][ROUNDS_MAX];
  double diff = 0.0;
  OSMesaContext ctx = NULL;
  aniso_map map;
  bench_stats s;
  n = bench_columns(cols);
  if (rounds < 1) rounds = 1;
  if (rounds > ROUNDS_MAX) rounds = ROUNDS_MAX;
  if (!px || !frame || n == 0) return 1;
  native = bench_column_named(cols, n, "native");
  if (!native) native = &cols[n - 1];
  bench_texture_pixels(px);
  bench_scene_map(&map, w, h, 0.0);
  if (gl_setup(px, w, h, frame, &ctx)) {
    fprintf(stderr, "bench_llvmpipe: no OSMesa context\n");
    return 1;
  }
  for (k = 0; k < n; k++)
    if (k == 0 || cols[k].unit != cols[k - 1].unit) cols[k].unit->setup(px, BENCH_TEX, &map, w, h);
  gl_frame_ms(&map, w, h); /* warm-up: the texture's upload, the shader's compilation */
  for (k = 0; k < n; k++) our_frame_ms(&cols[k], BENCH_OUT_FLOAT);
  for (r = 0; r < rounds; r++) {
    ms[0][r] = gl_frame_ms(&map, w, h);
    for (k = 0; k < n; k++)
      for (o = 0; o < 2; o++) ms[1 + 2 * k + o][r] = our_frame_ms(&cols[(k + r) % n], outputs[o]);
  }
  /* the rounds rotate the columns' order: put each column's times back under its own row */
  for (r = 0; r < rounds; r++) {
    double row[2 * BENCH_MAX_COLUMNS];
    for (k = 0; k < n; k++)
      for (o = 0; o < 2; o++) row[2 * ((k + r) % n) + o] = ms[1 + 2 * k + o][r];
    for (k = 0; k < 2 * n; k++) ms[1 + k][r] = row[k];
  }
  our_frame_ms(native, BENCH_OUT_LINEAR8);
  for (k = first_row * w * 4; k < w * h * 4; k++)
    diff += fabs((double)frame[k] - (double)native->unit->frame_rgba8()[k]);
  diff /= (double)((h - first_row) * w * 4);
  printf("trilinear, %dx%d, one thread, %d rounds alternating; ms: median [fastest-slowest]\n", w, h, rounds);
  printf("%-38s %8s %18s %12s\n", "", "median", "range", "/ llvmpipe");
  s = bench_summarize(ms[0], rounds);
  printf("%-38s %8.2f [%6.2f-%6.2f]\n", "llvmpipe (Mesa, OSMesa)", s.median, ms[0][0], ms[0][rounds - 1]);
  {
    double gl = s.median;
    for (k = 0; k < n; k++)
      for (o = 0; o < 2; o++) {
        char name[64];
        snprintf(name, sizeof name, "%s (%s), %s out", cols[k].name, cols[k].simd, bench_output_names[outputs[o]]);
        s = bench_summarize(ms[1 + 2 * k + o], rounds);
        printf("%-38s %8.2f [%6.2f-%6.2f] %12.2f\n", name, s.median, ms[1 + 2 * k + o][0],
               ms[1 + 2 * k + o][rounds - 1], s.median / gl);
      }
  }
  printf("llvmpipe's frame against ours (%s, linear bytes), below the horizon: %.2f codes a channel on average\n",
         native->name, diff);
  OSMesaDestroyContext(ctx);
  for (k = 0; k < n; k++)
    if (k == 0 || cols[k].unit != cols[k - 1].unit) cols[k].unit->release();
  free(px);
  free(frame);
  return 0;
}

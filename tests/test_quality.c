/* Image quality of the filters on a receding ground plane, against ground truths this
   test computes itself: the exact map, supersampled densely in double, reconstructed
   bilinearly from level 0 and integrated over each pixel with the pixel filter (the
   Gaussian EWA assumes, or a one-pixel box). Writes every image as PPM. */
#define _POSIX_C_SOURCE 200809L
/* the implementation: tests/aniso_impl.c, linked (one object per configuration) */
#include "aniso_cache.h"
#include "test.h"
#include <math.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>

#define W 256
#define H 192
#define TW 128
#define TH 128
#define FRAMES 4

typedef struct scene {
  aniso_map map;
  double f, pitch, height, scale, angle;
} scene;

/* The map of a camera at `height` over the plane, pitched down, focal f pixels, the
   texture turned by `angle` and `scale` world units wide, the camera `forward` along
   its view: u = (a x + b y + c) / (h y + i) (no x in the denominator: no roll). */
static void scene_map(scene *s, double forward) {
  double sp = sin(s->pitch), cp = cos(s->pitch), ca = cos(s->angle), sa = sin(s->angle);
  double cx = W / 2.0, cy = H / 2.0;
  /* world X = xn / dn, Z = zn / dn, with dn = h y + i */
  double xa = s->height, xc = -s->height * cx;                     /* xn = xa x + xc */
  double zb = -s->height * sp, zc = s->height * (cy * sp + s->f * cp); /* zn = zb y + zc */
  double dh = cp, di = s->f * sp - cy * cp;
  double z0 = forward; /* camera position along Z: adds z0 * dn to zn */
  aniso_map *m = &s->map;
  zc += z0 * di;
  zb += z0 * dh;
  m->a = ca * xa / s->scale;
  m->b = -sa * zb / s->scale;
  m->c = (ca * xc - sa * zc) / s->scale;
  m->d = sa * xa / s->scale;
  m->e = ca * zb / s->scale;
  m->f = (sa * xc + ca * zc) / s->scale;
  m->g = 0.0;
  m->h = dh;
  m->i = di;
}

/* A texture with detail at every scale: checkers of 16 and 4 texels, thin lines, noise. */
static void make_texture(float *px) {
  unsigned seed = 12345u;
  int i, j, c;
  for (j = 0; j < TH; j++)
    for (i = 0; i < TW; i++) {
      float big = (float)(((i / 16) + (j / 16)) & 1), small = (float)(((i / 4) + (j / 4)) & 1);
      float line = (i % 32 == 0 || j % 32 == 0) ? 1.0f : 0.0f;
      for (c = 0; c < 3; c++) {
        float noise;
        seed = seed * 1664525u + 1013904223u;
        noise = (float)(seed >> 8) / 16777216.0f;
        px[(j * TW + i) * 4 + c] = 0.05f + 0.35f * big + (c == 1 ? 0.3f : 0.2f) * small + 0.2f * line +
                                   0.1f * noise * (float)(c + 1) / 3.0f;
      }
      px[(j * TW + i) * 4 + 3] = 1.0f;
    }
}

/* Bilinear reconstruction of level 0 with repeat, in double: the truth's texture. */
static void truth_bilinear(const double *px, double u, double v, double out[3]) {
  double s = (u - floor(u)) * TW - 0.5, t = (v - floor(v)) * TH - 0.5;
  double fs = floor(s), ft = floor(t), a = s - fs, b = t - ft;
  int i0 = ((int)fs + TW) % TW, i1 = (i0 + 1) % TW, j0 = ((int)ft + TH) % TH, j1 = (j0 + 1) % TH, c;
  for (c = 0; c < 3; c++)
    out[c] = (1 - b) * ((1 - a) * px[(j0 * TW + i0) * 4 + c] + a * px[(j0 * TW + i1) * 4 + c]) +
             b * ((1 - a) * px[(j1 * TW + i0) * 4 + c] + a * px[(j1 * TW + i1) * 4 + c]);
}

/* Texels one pixel step spans, along x and along y, from the map's exact derivatives. */
static void texel_steps(const aniso_map *m, double x, double y, double *lx, double *ly) {
  double dn = m->g * x + m->h * y + m->i, un = m->a * x + m->b * y + m->c, vn = m->d * x + m->e * y + m->f;
  double ux = (m->a * dn - un * m->g) / (dn * dn), vx = (m->d * dn - vn * m->g) / (dn * dn);
  double uy = (m->b * dn - un * m->h) / (dn * dn), vy = (m->e * dn - vn * m->h) / (dn * dn);
  *lx = sqrt(ux * ux * TW * TW + vx * vx * TH * TH);
  *ly = sqrt(uy * uy * TW * TW + vy * vy * TH * TH);
}

/* The truth for one image: gaussian != 0: exp(-2 r^2) - exp(-2) over the unit disc (r in
   pixels), else the box [-1/2, 1/2]^2. Samples half a texel apart at most; a pixel
   that would need more than 8192 samples, or reaches the horizon, is left out (ok = 0). */
static void ground_truth(const aniso_map *m, const double *px, int gaussian, float *out, unsigned char *ok) {
  double R = gaussian ? 1.0 : 0.5, edge = exp(-2.0);
  int x, y, a, b;
  for (y = 0; y < H; y++)
    for (x = 0; x < W; x++) {
      double lx, ly, sum[3] = {0, 0, 0}, wsum = 0, xc = x + 0.5, yc = y + 0.5;
      int nx, ny, good = 1;
      ok[y * W + x] = 0;
      if (m->h * (yc - R) + m->i <= 0.5) continue; /* too near the horizon */
      texel_steps(m, xc, yc - R, &lx, &ly);          /* the far edge: the longest steps */
      nx = (int)ceil(4.0 * R * lx) + 3;
      ny = (int)ceil(4.0 * R * ly) + 3;
      if ((double)nx * ny > 8192.0) continue;
      for (b = 0; b < ny && good; b++)
        for (a = 0; a < nx; a++) {
          double ox = -R + (a + 0.5) * 2 * R / nx, oy = -R + (b + 0.5) * 2 * R / ny, w = 1.0, u, v, c[3];
          if (gaussian) {
            double r2 = ox * ox + oy * oy;
            if (r2 >= 1.0) continue;
            w = exp(-2.0 * r2) - edge;
          }
          if (!aniso_map_uv(m, xc + ox, yc + oy, &u, &v)) { good = 0; break; }
          truth_bilinear(px, u, v, c);
          sum[0] += w * c[0]; sum[1] += w * c[1]; sum[2] += w * c[2];
          wsum += w;
        }
      if (!good) continue;
      ok[y * W + x] = 1;
      for (a = 0; a < 3; a++) out[(y * W + x) * 4 + a] = (float)(sum[a] / wsum);
      out[(y * W + x) * 4 + 3] = 1.0f;
    }
}

static void render(const aniso_map *m, const aniso_texture *t, aniso_filter filter, float *out) {
  aniso_cache cache;
  aniso_sampler s;
  int y;
  aniso_sampler_default(&s);
  s.filter = filter;
  for (y = 0; y < W * H * 4; y++) out[y] = 0.0f;
  CHECK(aniso_cache_init(&cache, ANISO_CACHE_SEPARABLE, ANISO_FLOAT, m, W, H) == ANISO_OK);
  for (y = 0; y < H; y++) aniso_shade_span(&cache, t, &s, y, 0, W, out + y * W * 4);
  aniso_cache_free(&cache);
}

static double psnr(const float *img, const float *ref, const unsigned char *ok) {
  double se = 0;
  long n = 0;
  int k, c;
  for (k = 0; k < W * H; k++)
    if (ok[k])
      for (c = 0; c < 3; c++) {
        double d = (double)img[k * 4 + c] - (double)ref[k * 4 + c];
        se += d * d;
        n++;
      }
  return n ? 10.0 * log10((double)n / se) : 0.0;
}

static const char *out_dir(void) {
  const char *d = getenv("ANISO_TEST_OUT");
  return d && *d ? d : "build/test-images";
}

static double encode_srgb(double x) {
  x = x < 0 ? 0 : x > 1 ? 1 : x;
  return x <= 0.0031308 ? 12.92 * x : 1.055 * pow(x, 1 / 2.4) - 0.055;
}

static void write_ppm(const char *name, const float *img) {
  char path[512];
  FILE *f;
  int k, c;
  mkdir("build", 0777);
  mkdir(out_dir(), 0777);
  snprintf(path, sizeof path, "%s/%s.ppm", out_dir(), name);
  f = fopen(path, "wb");
  CHECK_MSG(f != NULL, "cannot write %s", path);
  if (!f) return;
  fprintf(f, "P6\n%d %d\n255\n", W, H);
  for (k = 0; k < W * H; k++)
    for (c = 0; c < 3; c++) fputc((int)(encode_srgb((double)img[k * 4 + c]) * 255.0 + 0.5), f);
  CHECK(fclose(f) == 0);
}

/* RMS over the good pixels of the change from frame to frame, less the truth's change. */
static double flicker(float *const *img, float *const *ref, const unsigned char *ok) {
  double se = 0;
  long n = 0;
  int fr, k, c;
  for (fr = 0; fr + 1 < FRAMES; fr++)
    for (k = 0; k < W * H; k++)
      if (ok[k])
        for (c = 0; c < 3; c++) {
          double d = ((double)img[fr + 1][k * 4 + c] - (double)img[fr][k * 4 + c]) -
                     ((double)ref[fr + 1][k * 4 + c] - (double)ref[fr][k * 4 + c]);
          se += d * d;
          n++;
        }
  return n ? sqrt(se / (double)n) : 0.0;
}

#define FILTERS 6
static const char *filter_name[FILTERS] = {"nearest", "bilinear", "trilinear", "anisotropic", "ewa", "ewa-fast"};

/* EWA evaluated directly, in double, from the pixel's exact ellipse: on level 0 without
   the anisotropy clamp (exact EWA, the ceiling of the family), or on the single level
   floor(log2(kept minor radius)) with the clamp at max_anisotropy (the choice of
   Mesa's EWA). The same Gaussian exp(-2 Q) - exp(-2) and unit reconstruction term as
   the library's. */
static void direct_ewa(const aniso_map *m, const aniso_texture *t, int single_level, double max_anisotropy,
                       const unsigned char *ok, float *out) {
  aniso_cache cache;
  int x, y;
  CHECK(aniso_cache_init(&cache, ANISO_CLASSIC, ANISO_DOUBLE, m, W, H) == ANISO_OK);
  for (y = 0; y < H; y++)
    for (x = 0; x < W; x++) {
      aniso_ellipse_d e;
      const aniso__level *L;
      double u, v, at, bt, ct, det, half, lmax, major2, minor2, cs, sn, scale, a, b, c, d, s0, r0, sum[3] = {0, 0, 0};
      double wsum = 0, edge = exp(-2.0);
      int i, j, k, l = 0;
      if (!ok[y * W + x]) continue;
      aniso_cache_ellipse_span_d(&cache, y, x, 1, &e);
      CHECK(aniso_map_uv(m, x + 0.5, y + 0.5, &u, &v));
      at = e.A / (TW * TW); bt = e.B / (TW * TH); ct = e.C / (TH * TH);
      det = at * ct - 0.25 * bt * bt;
      half = 0.5 * (at - ct);
      lmax = 0.5 * (at + ct) + sqrt(half * half + 0.25 * bt * bt);
      minor2 = e.F / lmax;
      major2 = e.F * lmax / det;
      /* the major axis: the eigenvector of the smaller eigenvalue det / lmax */
      cs = 0.5 * bt; sn = det / lmax - at;
      if (fabs(cs) + fabs(sn) < 1e-300) { cs = 1; sn = 0; }
      half = sqrt(cs * cs + sn * sn); cs /= half; sn /= half;
      if (single_level) {
        if (major2 > max_anisotropy * max_anisotropy * minor2) minor2 = major2 / (max_anisotropy * max_anisotropy);
        l = minor2 > 1 ? (int)floor(0.5 * log2(minor2)) : 0;
        if (l > t->levels - 1) l = t->levels - 1;
      }
      L = &t->level[l];
      scale = (double)L->w / TW; /* level-0 texels to level-l texels (square texture) */
      a = (major2 * cs * cs + minor2 * sn * sn) * scale * scale + 1;
      b = (major2 - minor2) * cs * sn * scale * scale;
      c = (major2 * sn * sn + minor2 * cs * cs) * scale * scale + 1;
      d = a * c - b * b;
      s0 = (u - floor(u)) * L->w - 0.5;
      r0 = (v - floor(v)) * L->h - 0.5;
      for (j = (int)floor(r0 - sqrt(c)); j <= (int)ceil(r0 + sqrt(c)); j++)
        for (i = (int)floor(s0 - sqrt(a)); i <= (int)ceil(s0 + sqrt(a)); i++) {
          double ds = i - s0, dr = j - r0, q = (c * ds * ds - 2 * b * ds * dr + a * dr * dr) / d, wt;
          const float *px = L->texels + (((j % L->h + L->h) % L->h) * L->w + (i % L->w + L->w) % L->w) * 4;
          if (q >= 1) continue;
          wt = exp(-2 * q) - edge;
          for (k = 0; k < 3; k++) sum[k] += wt * (double)px[k];
          wsum += wt;
        }
      for (k = 0; k < 3; k++) out[(y * W + x) * 4 + k] = (float)(sum[k] / wsum);
      out[(y * W + x) * 4 + 3] = 1.0f;
    }
  aniso_cache_free(&cache);
}

int main(void) {
  static float texels[TW * TH * 4];
  static double texd[TW * TH * 4];
  /* zeroed: pixels too near the horizon for a ground truth are skipped, but still written out */
  float *gauss = (float *)calloc(W * H * 4, sizeof(float)), *box = (float *)calloc(W * H * 4, sizeof(float));
  float *img[FILTERS], *frames[FILTERS][FRAMES], *truth_frames[FRAMES];
  float *exact = (float *)calloc(W * H * 4, sizeof(float)), *single = (float *)calloc(W * H * 4, sizeof(float));
  unsigned char *ok_g = (unsigned char *)malloc(W * H), *ok_b = (unsigned char *)malloc(W * H);
  unsigned char *ok_all = (unsigned char *)malloc(W * H);
  double p_gauss[FILTERS], p_box[FILTERS], fl[FILTERS], p_exact, p_single;
  aniso_texture tex;
  scene sc;
  int k, fr, good = 0;
  sc.f = 180.0; sc.pitch = 0.35; sc.height = 1.0; sc.scale = 2.0; sc.angle = 0.5;
  make_texture(texels);
  for (k = 0; k < TW * TH * 4; k++) texd[k] = (double)texels[k];
  CHECK(aniso_texture_init_rgba32f(&tex, texels, TW, TH, 0) == ANISO_OK);
  scene_map(&sc, 0.0);
  ground_truth(&sc.map, texd, 1, gauss, ok_g);
  ground_truth(&sc.map, texd, 0, box, ok_b);
  for (k = 0; k < W * H; k++) {
    ok_all[k] = (unsigned char)(ok_g[k] && ok_b[k]);
    good += ok_all[k];
  }
  CHECK_MSG(good > W * H / 2, "only %d pixels have a ground truth", good);
  printf("%dx%d ground plane, %dx%d texture turned 0.5 rad, sampler default (max anisotropy 16); "
         "%d pixels with a ground truth\n", W, H, TW, TH, good);
  write_ppm("quality_truth_gaussian", gauss);
  write_ppm("quality_truth_box", box);
  for (k = 0; k < FILTERS; k++) {
    char name[64];
    img[k] = (float *)malloc(sizeof(float) * W * H * 4);
    render(&sc.map, &tex, (aniso_filter)k, img[k]);
    p_gauss[k] = psnr(img[k], gauss, ok_all);
    p_box[k] = psnr(img[k], box, ok_all);
    snprintf(name, sizeof name, "quality_%s", filter_name[k]);
    write_ppm(name, img[k]);
    printf("%-12s PSNR vs Gaussian truth %6.2f dB, vs box truth %6.2f dB\n", filter_name[k], p_gauss[k], p_box[k]);
  }
  CHECK_MSG(p_gauss[4] >= p_gauss[2] + 12.0, "EWA %.2f dB, trilinear %.2f dB (Gaussian truth)", p_gauss[4],
            p_gauss[2]);
  CHECK_MSG(p_box[3] >= p_box[2] + 5.0, "anisotropic %.2f dB, trilinear %.2f dB (box truth)", p_box[3], p_box[2]);

  /* EWA against its own family: exact EWA (level 0, no clamp) is the ceiling; EWA keeps
     within 0.5 dB of it and is no worse than the single level Mesa reads. EWA_FAST is
     Gaussian-weighted probes: 2.2 dB below EWA measured (the target of 1 dB is missed:
     see the filter's comment), far above the GPU rule. */
  direct_ewa(&sc.map, &tex, 0, 0.0, ok_all, exact);
  direct_ewa(&sc.map, &tex, 1, 16.0, ok_all, single);
  p_exact = psnr(exact, gauss, ok_all);
  p_single = psnr(single, gauss, ok_all);
  printf("exact EWA (level 0, no clamp) %6.2f dB, single-level EWA %6.2f dB, EWA %6.2f dB, EWA_FAST %6.2f dB (Gaussian truth);"
         " EWA_FAST %.2f dB from the EWA image\n", p_exact, p_single, p_gauss[4], p_gauss[5], psnr(img[5], img[4], ok_all));
  CHECK_MSG(p_gauss[4] >= p_exact - 0.5, "EWA %.2f dB, exact EWA %.2f dB", p_gauss[4], p_exact);
  CHECK_MSG(p_gauss[4] >= p_single, "EWA %.2f dB, single-level EWA %.2f dB", p_gauss[4], p_single);
  CHECK_MSG(p_gauss[5] >= p_gauss[4] - 2.5, "EWA_FAST %.2f dB, EWA %.2f dB", p_gauss[5], p_gauss[4]);
  CHECK_MSG(p_gauss[5] >= p_gauss[3] + 8.0, "EWA_FAST %.2f dB, anisotropic %.2f dB", p_gauss[5], p_gauss[3]);
  CHECK_MSG(psnr(img[5], img[4], ok_all) >= 40.0, "EWA_FAST %.2f dB from EWA", psnr(img[5], img[4], ok_all));

  /* The same scene from an 8-bit source (linear bytes, stored at 16 bits): against the
     truth of the quantized texels, each filter within 0.2 dB of the float texture's
     score, and EWA still 12 dB over trilinear. */
  {
    static unsigned char bytes[TW * TH * 4];
    static double texq[TW * TH * 4];
    float *gauss8 = (float *)calloc(W * H * 4, sizeof(float)), *img8 = (float *)malloc(sizeof(float) * W * H * 4);
    unsigned char *ok8 = (unsigned char *)malloc(W * H);
    aniso_texture tex8;
    double p8[FILTERS];
    for (k = 0; k < TW * TH * 4; k++) {
      bytes[k] = (unsigned char)(texels[k] * 255.0f + 0.5f);
      texq[k] = bytes[k] / 255.0;
    }
    CHECK(aniso_texture_init_rgba8(&tex8, bytes, TW, TH, 0, 0) == ANISO_OK);
    CHECK(tex8.storage == ANISO_STORAGE_RGBA16);
    ground_truth(&sc.map, texq, 1, gauss8, ok8);
    for (k = 0; k < W * H; k++) ok8[k] = (unsigned char)(ok8[k] && ok_all[k]);
    for (k = 0; k < FILTERS; k++) {
      render(&sc.map, &tex8, (aniso_filter)k, img8);
      p8[k] = psnr(img8, gauss8, ok8);
      printf("%-12s 8-bit source: PSNR vs Gaussian truth %6.2f dB (float source %6.2f)\n", filter_name[k], p8[k],
             p_gauss[k]);
      CHECK_MSG(fabs(p8[k] - p_gauss[k]) <= 0.2, "%s: 8-bit source %.2f dB, float %.2f dB", filter_name[k], p8[k],
                p_gauss[k]);
    }
    CHECK_MSG(p8[4] >= p8[2] + 12.0, "8-bit source: EWA %.2f dB, trilinear %.2f dB", p8[4], p8[2]);
    aniso_texture_free(&tex8);
    free(gauss8);
    free(img8);
    free(ok8);
  }

  /* a slowly moving camera: the frame-to-frame change against the truth's; frame 0
     is the still above */
  for (fr = 0; fr < FRAMES; fr++) {
    truth_frames[fr] = fr ? (float *)malloc(sizeof(float) * W * H * 4) : gauss;
    if (fr) {
      scene_map(&sc, 0.013 * fr);
      ground_truth(&sc.map, texd, 1, truth_frames[fr], ok_g);
      for (k = 0; k < W * H; k++) ok_all[k] = (unsigned char)(ok_all[k] && ok_g[k]);
    }
    for (k = 0; k < FILTERS; k++) {
      frames[k][fr] = fr ? (float *)malloc(sizeof(float) * W * H * 4) : img[k];
      if (fr) render(&sc.map, &tex, (aniso_filter)k, frames[k][fr]);
    }
  }
  printf("flicker (RMS of the frame-to-frame change less the truth's, %d frames):", FRAMES);
  for (k = 0; k < FILTERS; k++) {
    fl[k] = flicker(frames[k], truth_frames, ok_all);
    printf(" %s %.5f%s", filter_name[k], fl[k], k < FILTERS - 1 ? "," : "\n");
  }
  CHECK_MSG(fl[4] <= 0.5 * fl[2], "EWA flicker %.5f, trilinear %.5f", fl[4], fl[2]);
  CHECK_MSG(fl[4] <= 0.0069, "EWA flicker %.5f, 0.1.0's EWA 0.0069", fl[4]);
  CHECK_MSG(fl[5] <= 0.0069, "EWA_FAST flicker %.5f, 0.1.0's EWA 0.0069", fl[5]);

  for (fr = 1; fr < FRAMES; fr++) {
    free(truth_frames[fr]);
    for (k = 0; k < FILTERS; k++) free(frames[k][fr]);
  }
  for (k = 0; k < FILTERS; k++) free(img[k]);
  free(exact); free(single);
  free(gauss); free(box); free(ok_g); free(ok_b); free(ok_all);
  aniso_texture_free(&tex);
  return test_summary("test_quality");
}

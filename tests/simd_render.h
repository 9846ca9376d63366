/* One image of one case, shaded span by span with the library as the including file
   compiled it: tests/test_simd.c (this build's SIMD, if any) and tests/simd_scalar.c
   (ANISO_NO_SIMD) both include this after the library, so the test can compare the two
   in one process. Define SIMD_RENDER to the function's name first. */
#ifndef SIMD_CASE_DEFINED
#define SIMD_CASE_DEFINED
typedef struct simd_case {
  double map[9];          /* a..i */
  int method, precision;  /* of the cache */
  int tex_w, tex_h;
  const unsigned char *bytes; /* an 8-bit source (srgb says how), or NULL: */
  const float *floats;        /* a float source */
  int srgb;
  int filter, wrap_u, wrap_v;
  float max_anisotropy;
  float lod_bias, min_lod, max_lod, border[4]; /* as aniso_sampler's */
  int w, h;               /* the screen */
  unsigned char *rgba8;    /* where not NULL, every row also into sRGB bytes (w * h * 4) */
  unsigned short *rgb565;  /* and into sRGB RGB565 values (w * h) */
} simd_case;
#endif

/* Shades every row into out (w * h * 4 floats, left as they were where nothing is
   drawn): even rows by aniso_shade_span, odd rows by aniso_sample_n from the map's
   (u, v) rounded to float (NaN where it has none) and the cache's ellipses; returns
   the library's aniso_simd_name(), or NULL if a set-up failed. */
const char *SIMD_RENDER(const simd_case *sc, float *out);
const char *SIMD_RENDER(const simd_case *sc, float *out) {
  aniso_map m;
  aniso_cache c;
  aniso_texture t;
  aniso_sampler s;
  aniso_result r;
  aniso_ellipse *e = (aniso_ellipse *)malloc((size_t)sc->w * sizeof(*e));
  float *u = (float *)malloc((size_t)sc->w * sizeof(float)), *v = (float *)malloc((size_t)sc->w * sizeof(float));
  int y, x, ok = e && u && v;
  memcpy(&m, sc->map, sizeof m);
  r = sc->bytes ? aniso_texture_init_rgba8(&t, sc->bytes, sc->tex_w, sc->tex_h, 0, sc->srgb)
                : aniso_texture_init_rgba32f(&t, sc->floats, sc->tex_w, sc->tex_h, 0);
  if (r == ANISO_OK && aniso_cache_init(&c, (aniso_method)sc->method, (aniso_precision)sc->precision, &m, sc->w, sc->h) != ANISO_OK) {
    aniso_texture_free(&t);
    r = ANISO_ERROR_NOT_INITIALIZED;
  }
  if (r != ANISO_OK || !ok) {
    if (r == ANISO_OK) {
      aniso_cache_free(&c);
      aniso_texture_free(&t);
    }
    free(e); free(u); free(v);
    return NULL;
  }
  aniso_sampler_default(&s);
  s.filter = (aniso_filter)sc->filter;
  s.wrap_u = (aniso_wrap)sc->wrap_u;
  s.wrap_v = (aniso_wrap)sc->wrap_v;
  s.max_anisotropy = sc->max_anisotropy;
  s.lod_bias = sc->lod_bias;
  s.min_lod = sc->min_lod;
  s.max_lod = sc->max_lod;
  memcpy(s.border, sc->border, sizeof s.border);
  for (y = 0; y < sc->h; y++) {
    float *row = out + (size_t)y * (size_t)sc->w * 4;
    if (sc->rgba8) aniso_shade_span_rgba8(&c, &t, &s, y, 0, sc->w, sc->rgba8 + (size_t)y * (size_t)sc->w * 4, 1);
    if (sc->rgb565)
      aniso_shade_span_rgb565(&c, &t, &s, y, 0, sc->w, sc->rgb565 + (size_t)y * (size_t)sc->w, ANISO_RGB565_SRGB);
    if (y % 2 == 0) {
      aniso_shade_span(&c, &t, &s, y, 0, sc->w, row);
      continue;
    }
    aniso_cache_ellipse_span(&c, y, 0, sc->w, e);
    for (x = 0; x < sc->w; x++) {
      double du, dv;
      int in = aniso_map_uv(&m, x + 0.5, y + 0.5, &du, &dv);
      u[x] = in ? (float)du : (float)NAN;
      v[x] = in ? (float)dv : (float)NAN;
    }
    aniso_sample_n(&t, &s, sc->w, u, v, e, row);
  }
  aniso_cache_free(&c);
  aniso_texture_free(&t);
  free(e); free(u); free(v);
  return aniso_simd_name();
}

/* plane.c - renders a textured ground plane receding to the horizon, with every choice
   the library offers on the command line. Run `plane --help`.
   Build: cc -std=c99 -O2 -I. examples/plane.c -lm -lpthread */
#define _POSIX_C_SOURCE 200809L /* clock_gettime and pthreads under -std=c99 */
#define ANISO_CACHE_IMPLEMENTATION
#include "aniso_cache.h"
#include <errno.h>
#include <math.h>
#include <pthread.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include "ppm.h"
#include "scene.h"

#define MAX_THREADS 64

typedef struct options {
  const char *output, *texture;
  int w, h, threads;
  aniso_filter filter;
  aniso_method method;
  aniso_precision precision;
  double max_anisotropy, angle;
} options;

static void usage(FILE *f) {
  fprintf(f,
          "usage: plane [options]\n"
          "Renders a textured ground plane receding to the horizon and writes it as PPM.\n"
          "  -o, --output FILE       output image (default plane.ppm)\n"
          "  -t, --texture NAME      checker, grid, or a PPM/PGM file (default checker)\n"
          "  -s, --size WxH          output size in pixels (default 800x450)\n"
          "  -f, --filter NAME       nearest, bilinear, trilinear, anisotropic, ewa, ewa-fast\n"
          "                          (default ewa; names in any case)\n"
          "  -m, --method NAME       classic, accelerated, ellipse, numerators,\n"
          "                          numerators-denominators, separable (default separable)\n"
          "  -p, --precision NAME    float or double (default float)\n"
          "  -a, --max-aniso N       largest anisotropy the filter keeps, 1..64 (default 16)\n"
          "  -r, --angle DEGREES     the texture's turn against the screen (default 28.6)\n"
          "  -j, --threads N         rows are shared among N threads, 1..%d (default 1)\n"
          "  -h, --help              this text\n"
          "Options take their value as the next argument or after '=' (--size=640x360).\n",
          MAX_THREADS);
}

/* Every bad argument ends here: one line saying what and why, exit status 2. */
static int bad(const char *option, const char *value, const char *why) {
  fprintf(stderr, "plane: %s '%s': %s (see plane --help)\n", option, value, why);
  return 2;
}

/* Whole-string number parsing: "12abc", "", " 5" and out-of-range values are refused. */
static int parse_long(const char *s, long lo, long hi, long *out) {
  char *end;
  long v;
  if (*s < '0' || *s > '9') return 0; /* no sign, no space */
  errno = 0;
  v = strtol(s, &end, 10);
  if (errno != 0 || *end != '\0' || v < lo || v > hi) return 0;
  *out = v;
  return 1;
}

static int parse_double(const char *s, double lo, double hi, double *out) {
  char *end;
  double v;
  if (*s == '\0' || *s == ' ') return 0;
  errno = 0;
  v = strtod(s, &end);
  /* ERANGE also flags an underflow (1e-320, a denormal or 0: a number); an overflow is
     infinite, which the range refuses, as it refuses NaN */
  if ((errno != 0 && errno != ERANGE) || *end != '\0' || !(v >= lo && v <= hi)) return 0;
  *out = v;
  return 1;
}

static int parse_size(const char *s, int *w, int *h) {
  char part[32];
  const char *x = strchr(s, 'x');
  long a, b;
  size_t n = x ? (size_t)(x - s) : 0;
  if (!x || n == 0 || n >= sizeof part) return 0;
  memcpy(part, s, n);
  part[n] = '\0';
  if (!parse_long(part, 1, ANISO_MAX_DIMENSION, &a) || !parse_long(x + 1, 1, ANISO_MAX_DIMENSION, &b)) return 0;
  *w = (int)a;
  *h = (int)b;
  return 1;
}

/* Returns 0 to go on, 1 after --help (exit 0), 2 after an error (exit 2). */
static int parse_args(int argc, char **argv, options *o) {
  int k;
  o->output = "plane.ppm";
  o->texture = "checker";
  o->w = 800;
  o->h = 450;
  o->threads = 1;
  o->filter = ANISO_FILTER_EWA;
  o->method = ANISO_CACHE_SEPARABLE;
  o->precision = ANISO_FLOAT;
  o->max_anisotropy = 16.0;
  o->angle = 28.6;
  for (k = 1; k < argc; k++) {
    char name[32];
    const char *arg = argv[k], *eq = strchr(arg, '='), *value;
    size_t n = eq && arg[0] == '-' && arg[1] == '-' ? (size_t)(eq - arg) : strlen(arg);
    long l;
    int i;
    if (n >= sizeof name) return bad("option", arg, "unknown option");
    memcpy(name, arg, n);
    name[n] = '\0';
    if (!strcmp(name, "-h") || !strcmp(name, "--help")) {
      usage(stdout);
      return 1;
    }
#define IS(short_name, long_name) (!strcmp(name, short_name) || !strcmp(name, long_name))
    if (!(IS("-o", "--output") || IS("-t", "--texture") || IS("-s", "--size") || IS("-f", "--filter") ||
          IS("-m", "--method") || IS("-p", "--precision") || IS("-a", "--max-aniso") || IS("-r", "--angle") ||
          IS("-j", "--threads")))
      return bad("option", arg, name[0] == '-' ? "unknown option" : "unexpected argument");
    if (n < strlen(arg)) {
      value = arg + n + 1;
    } else if (k + 1 < argc) {
      value = argv[++k];
    } else {
      return bad("option", name, "needs a value");
    }
    if (IS("-o", "--output")) {
      if (!*value) return bad(name, value, "empty file name");
      o->output = value;
    } else if (IS("-t", "--texture")) {
      if (!*value) return bad(name, value, "empty texture name");
      o->texture = value;
    } else if (IS("-s", "--size")) {
      if (!parse_size(value, &o->w, &o->h)) return bad(name, value, "expected WxH, each side from 1 to 16384");
    } else if (IS("-f", "--filter")) {
      if ((i = scene_lookup(scene_filter_name, value)) < 0) return bad(name, value, "unknown filter");
      o->filter = (aniso_filter)i;
    } else if (IS("-m", "--method")) {
      if ((i = scene_lookup(scene_method_name, value)) < 0) return bad(name, value, "unknown method");
      o->method = (aniso_method)i;
    } else if (IS("-p", "--precision")) {
      if (scene_same_name(value, "float")) o->precision = ANISO_FLOAT;
      else if (scene_same_name(value, "double")) o->precision = ANISO_DOUBLE;
      else return bad(name, value, "expected float or double");
    } else if (IS("-a", "--max-aniso")) {
      if (!parse_double(value, 1.0, 64.0, &o->max_anisotropy)) return bad(name, value, "expected a number from 1 to 64");
    } else if (IS("-r", "--angle")) {
      if (!parse_double(value, -360.0, 360.0, &o->angle)) return bad(name, value, "expected degrees, -360..360");
    } else {
      if (!parse_long(value, 1, MAX_THREADS, &l)) return bad(name, value, "expected a whole number from 1 to 64");
      o->threads = (int)l;
    }
#undef IS
  }
  return 0;
}

/* A built-in texture by name, or a PPM file; sRGB bytes either way. */
static int load_texture(const char *name, aniso_texture *tex) {
  ppm_image img;
  aniso_result r;
  if (!strcmp(name, "checker") || !strcmp(name, "grid")) {
    r = scene_texture(tex, name, 512, 8);
  } else {
    ppm_result pr = ppm_read_file(name, &img);
    int why = errno; /* the system's reason, where opening or reading failed */
    if (pr == PPM_ERROR_OPEN || pr == PPM_ERROR_READ) {
      fprintf(stderr, "plane: texture '%s': %s: %s\n", name, ppm_result_string(pr), strerror(why));
      return 0;
    }
    if (pr != PPM_OK) {
      fprintf(stderr, "plane: texture '%s': %s", name, ppm_result_string(pr));
      if (pr == PPM_ERROR_PIXELS) fprintf(stderr, " (%lu)", (unsigned long)PPM_MAX_PIXELS);
      fputc('\n', stderr);
      return 0;
    }
    r = aniso_texture_init_rgba8(tex, img.rgba, img.w, img.h, 0, 1);
    ppm_free(&img);
  }
  if (r != ANISO_OK) {
    fprintf(stderr, "plane: texture '%s': %s\n", name, aniso_result_string(r));
    return 0;
  }
  return 1;
}

/* One thread's share of the frame: row blocks first, first + step, ... (scene_shade_rows) */
typedef struct job {
  const aniso_cache *cache;
  const aniso_texture *tex;
  const aniso_sampler *sampler;
  int w, h, first, step;
  unsigned char *rgba;
} job;

static void *run_job(void *arg) {
  const job *j = (const job *)arg;
  scene_shade_rows(j->cache, j->tex, j->sampler, j->w, j->h, j->first, j->step, j->rgba);
  return NULL;
}

/* Interleaved blocks of rows balance the work: rows near the horizon cost more than
   rows near the eye. A thread that cannot be started leaves its share to this one. */
static void render(const job *base, int threads) {
  pthread_t tid[MAX_THREADS];
  job jobs[MAX_THREADS];
  int started[MAX_THREADS], k;
  for (k = 0; k < threads; k++) {
    jobs[k] = *base;
    jobs[k].first = k;
    jobs[k].step = threads;
    started[k] = k > 0 && pthread_create(&tid[k], NULL, run_job, &jobs[k]) == 0;
  }
  for (k = 0; k < threads; k++)
    if (!started[k]) run_job(&jobs[k]);
  for (k = 1; k < threads; k++)
    if (started[k]) pthread_join(tid[k], NULL);
}

int main(int argc, char **argv) {
  options o;
  scene_camera cam;
  scene_plane ground;
  aniso_map map;
  aniso_cache cache;
  aniso_texture tex;
  aniso_sampler sampler;
  aniso_result r;
  ppm_result pr;
  job base;
  unsigned char *rgba;
  double t0, t1;
  int status = parse_args(argc, argv, &o);
  if (status == 1) return 0;
  if (status != 0) return status;

  if (!load_texture(o.texture, &tex)) return 1;
  rgba = (unsigned char *)malloc((size_t)o.w * (size_t)o.h * 4u);
  if (!rgba) {
    fprintf(stderr, "plane: out of memory for a %dx%d image\n", o.w, o.h);
    aniso_texture_free(&tex);
    return 1;
  }
  scene_ground_view(&cam, &ground, o.w, o.h);
  scene_ground(&ground, 2.0, o.angle * 3.14159265358979323846 / 180.0);
  scene_plane_map(&cam, &ground, &map);
  r = aniso_cache_init(&cache, o.method, o.precision, &map, o.w, o.h);
  if (r != ANISO_OK) {
    fprintf(stderr, "plane: cache: %s\n", aniso_result_string(r));
    free(rgba);
    aniso_texture_free(&tex);
    return 1;
  }
  aniso_sampler_default(&sampler);
  sampler.filter = o.filter;
  sampler.max_anisotropy = (float)o.max_anisotropy;

  scene_fill(rgba, o.w, o.h, 150, 180, 220); /* sky: pixels with no footprint */
  base.cache = &cache;
  base.tex = &tex;
  base.sampler = &sampler;
  base.w = o.w;
  base.h = o.h;
  base.first = 0;
  base.step = 1;
  base.rgba = rgba;
  t0 = scene_seconds();
  render(&base, o.threads);
  t1 = scene_seconds();

  pr = ppm_write_file(o.output, o.w, o.h, rgba, 4, 0);
  if (pr == PPM_OK)
    printf("plane: %dx%d, %s filter, %s method (%s, %lu bytes of cache), %d thread%s: %.1f ms -> %s\n", o.w, o.h,
           scene_filter_name((int)o.filter), scene_method_name((int)o.method), o.precision == ANISO_FLOAT ? "float" : "double",
           (unsigned long)aniso_cache_bytes(o.method, o.precision, o.w, o.h), o.threads, o.threads > 1 ? "s" : "",
           1000.0 * (t1 - t0), o.output);
  else
    fprintf(stderr, "plane: output '%s': %s\n", o.output, ppm_result_string(pr));
  aniso_cache_free(&cache);
  aniso_texture_free(&tex);
  free(rgba);
  return pr == PPM_OK ? 0 : 1;
}

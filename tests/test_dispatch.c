/* The run-time dispatch of a default x86-64 build (see SIMD in the header): it picks the best path the
   processor has (checked against the compiler's own __builtin_cpu_supports), aniso_simd_cap selects a path
   or refuses with a clear result and changes nothing, and each forced path shades the same frames (floats,
   sRGB bytes, RGB565) as the single-path build it stands for (tests/dispatch_unit.c, built with that path's
   flags): bit for bit where
   both are compiled without contraction of a * b + c (DISPATCH_EXACT: the Makefile builds them with
   -ffp-contract=off); otherwise within the tolerances of tests/test_simd.c, since the passes' code then
   contracts as the single-path build's does but the code outside them (the textures' pyramids) is the
   baseline's. A path the processor lacks is skipped, and said so. */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#ifndef ANISO_CACHE_STATIC
#define ANISO_CACHE_STATIC
#endif
#define ANISO_CACHE_IMPLEMENTATION
#include "aniso_cache.h"
#include "test.h"
#define SIMD_RENDER render_dispatched
#include "simd_render.h"

const char *render_sse2(const simd_case *sc, float *out);
const char *render_avx2(const simd_case *sc, float *out);
const char *render_avx512(const simd_case *sc, float *out);

#define W 96
#define H 72
#define PATHS 3
static const char *const paths[PATHS] = {"sse2", "avx2", "avx512"};

#if !defined(ANISO__DISPATCH)
/* A single-path build: aniso_simd_cap takes its own path's name alone. */
int main(void) {
  static const char *const others[3] = {"neon", "scalar", "avx1024"};
  const char *mine = aniso_simd_name();
  int k;
  for (k = 0; k < PATHS + 3; k++) {
    const char *name = k < PATHS ? paths[k] : others[k - PATHS];
    aniso_result r = aniso_simd_cap(name), want = strcmp(name, mine) == 0 ? ANISO_OK : ANISO_ERROR_BAD_ENUM;
    CHECK_MSG(r == want, "aniso_simd_cap of name %d in the %s build: %s", k, mine, aniso_result_string(r));
    CHECK(strcmp(aniso_simd_name(), mine) == 0);
  }
  CHECK(aniso_simd_cap(NULL) == ANISO_ERROR_NULL_POINTER);
  return test_summary("test_dispatch");
}
#else
/* After the passes the header's macros are the baseline's again (the push and pop lists of the passes): */
#if ANISO__VD != 2 || ANISO__VF != 4 || defined(ANISO__AVX2) || defined(ANISO__AVX512) || \
    (defined(ANISO__FMA) && !defined(__FMA__)) || defined(ANISO__EWA_LISTED) || defined(ANISO__EWA_LISTS) || \
    defined(ANISO__PASS)
#error "a dispatched build's passes left their macros defined"
#endif
/* Whether the processor and its operating system run path k, by the compiler's runtime (libgcc's or
   compiler-rt's cpu model), not the header's cpuid. */
static int cpu_runs(int k) {
  __builtin_cpu_init();
  if (k == 0) return 1;
  if (!__builtin_cpu_supports("avx2") || !__builtin_cpu_supports("fma")) return 0;
  return k == 1 || (__builtin_cpu_supports("avx512f") && __builtin_cpu_supports("avx512bw") &&
                    __builtin_cpu_supports("avx512dq") && __builtin_cpu_supports("avx512vl"));
}

static void check_cap(int best) {
  static const char *const unknown[5] = {"avx1024", "", "scalar", "neon", "AVX2"};
  int k;
  for (k = 0; k < 5; k++) {
    aniso_result r = aniso_simd_cap(unknown[k]);
    CHECK_MSG(r == ANISO_ERROR_BAD_ENUM, "aniso_simd_cap(\"%s\") gave %s", unknown[k], aniso_result_string(r));
    CHECK_MSG(strcmp(aniso_simd_name(), paths[best]) == 0, "a refused cap changed the path to %s", aniso_simd_name());
  }
  CHECK(aniso_simd_cap(NULL) == ANISO_ERROR_NULL_POINTER && strcmp(aniso_simd_name(), paths[best]) == 0);
  for (k = 0; k < PATHS; k++) {
    aniso_result r = aniso_simd_cap(paths[k]);
    if (k <= best) {
      CHECK_MSG(r == ANISO_OK && strcmp(aniso_simd_name(), paths[k]) == 0, "aniso_simd_cap(\"%s\"): %s, runs %s",
                paths[k], aniso_result_string(r), aniso_simd_name());
    } else {
      CHECK_MSG(r == ANISO_ERROR_UNSUPPORTED && strcmp(aniso_simd_name(), paths[best]) == 0,
                "aniso_simd_cap(\"%s\") on a processor without it: %s, runs %s", paths[k], aniso_result_string(r),
                aniso_simd_name());
    }
    CHECK(aniso_simd_cap(paths[best]) == ANISO_OK);
  }
}

static unsigned rng = 20261224u;
static double rnd(void) {
  rng = rng * 1664525u + 1013904223u;
  return (double)(rng >> 8) / 16777216.0;
}

int main(void) {
  static unsigned char bytes[128 * 128 * 4];
  static float floats[64 * 64 * 4];
  static const double tex[2][8] = {{0.1, 0.1, 2.3, 0.2, 3.1, 5.7, -0.4, 4.9},
                                   {-1.3, -0.7, 2.7, -1.1, 1.9, 2.4, -0.9, 1.6}};
  static const double screen[8] = {-20, 30, W + 30, 5, W + 10, H + 20, -5, H - 5};
  /* For builds that contract a * b + c: test_simd's tolerances of the paths (the textures are built by the
     baseline's code, which a contracting single-path build fuses; clang 14: every frame identical all the same) */
  static const double tolerance[PATHS][6] = {{0.0, 0.0, 3e-5, 1e-5, 0.0, 1e-5}, {1e-5, 1e-5, 3e-5, 1e-5, 1e-5, 1e-5},
                                             {1e-5, 1e-5, 3e-5, 1e-5, 4e-3, 1e-5}};
  const char *(*const unit[PATHS])(const simd_case *, float *) = {render_sse2, render_avx2, render_avx512};
  float *a = (float *)malloc(sizeof(float) * W * H * 4), *b = (float *)malloc(sizeof(float) * W * H * 4);
  static unsigned char bytes_a[W * H * 4], bytes_b[W * H * 4];
  static unsigned short rgb565_a[W * H], rgb565_b[W * H];
  int best = 0, k, f, m, wr, i;
  const char *forced = getenv("ANISO_SIMD");
  for (k = 1; k < PATHS; k++)
    if (cpu_runs(k)) best = k;
  if (forced) { /* the environment's cap: at most the path it names */
    for (k = 0; k < PATHS && strcmp(forced, paths[k]) != 0; k++) {}
    if (k < best) best = k;
  }
  CHECK_MSG(strcmp(aniso_simd_name(), paths[best]) == 0, "runs %s, the processor's best is %s", aniso_simd_name(),
            paths[best]);
  check_cap(best);
  for (i = 0; i < 128 * 128 * 4; i++) bytes[i] = (unsigned char)(255.0 * rnd());
  for (i = 0; i < 64 * 64 * 4; i++) floats[i] = (float)(3.0 * rnd());
  for (k = 0; k < PATHS; k++) {
    int frames = 0, identical = 0;
    double worst = 0.0;
    if (k > best) {
      printf("  %s: skipped, this processor does not run it\n", paths[k]);
      continue;
    }
    CHECK(aniso_simd_cap(paths[k]) == ANISO_OK);
    for (m = 0; m < 2; m++)
      for (f = 0; f < 6; f++)
        for (wr = 0; wr < 4; wr++) {
          simd_case sc;
          aniso_map map;
          const char *got_a, *got_b;
          double diff = 0.0;
          memset(&sc, 0, sizeof sc);
          CHECK(aniso_map_from_quad(&map, screen, tex[m]) == ANISO_OK);
          memcpy(sc.map, &map, sizeof sc.map);
          sc.method = f % 2 ? ANISO_CACHE_SEPARABLE : ANISO_ACCELERATED;
          sc.precision = wr % 2 ? ANISO_DOUBLE : ANISO_FLOAT;
          sc.tex_w = sc.tex_h = m ? 64 : 128;
          sc.bytes = m ? NULL : bytes;
          sc.floats = m ? floats : NULL;
          sc.srgb = 1;
          sc.filter = f;
          sc.wrap_u = wr;
          sc.wrap_v = (wr + 1) % 4;
          sc.max_anisotropy = 16.0f;
          sc.max_lod = 1000.0f;
          sc.border[0] = sc.border[3] = 0.5f;
          sc.w = W;
          sc.h = H;
          for (i = 0; i < W * H * 4; i++) a[i] = b[i] = -1.0f;
          memset(bytes_a, 0, sizeof bytes_a);
          memset(bytes_b, 0, sizeof bytes_b);
          memset(rgb565_a, 0, sizeof rgb565_a);
          memset(rgb565_b, 0, sizeof rgb565_b);
          sc.rgba8 = bytes_a;
          sc.rgb565 = rgb565_a;
          got_a = render_dispatched(&sc, a);
          sc.rgba8 = bytes_b;
          sc.rgb565 = rgb565_b;
          got_b = unit[k](&sc, b);
          CHECK_MSG(got_a && got_b && strcmp(got_a, paths[k]) == 0 && strcmp(got_b, paths[k]) == 0,
                    "forced %s ran %s, its single-path build %s", paths[k], got_a ? got_a : "(failed)",
                    got_b ? got_b : "(failed)");
          for (i = 0; i < W * H * 4; i++) {
            double d = fabs((double)a[i] - (double)b[i]) / (m ? 3.0 : 1.0);
            if ((a[i] == -1.0f) != (b[i] == -1.0f)) d = 1.0; /* drawn by one only */
            if (d > diff) diff = d;
          }
          identical += memcmp(a, b, sizeof(float) * W * H * 4) == 0;
#if defined(DISPATCH_EXACT) /* the encoders of every path give every float its exactly rounded byte */
          CHECK_MSG(memcmp(bytes_a, bytes_b, sizeof bytes_a) == 0 && memcmp(rgb565_a, rgb565_b, sizeof rgb565_a) == 0,
                    "%s, filter %d wrap %d texture %d: the sRGB bytes or RGB565 values differ", paths[k], f, wr, m);
#endif
          CHECK_MSG(diff <= tolerance[k][f], "%s, filter %d wrap %d texture %d: %.3g from the single-path build",
                    paths[k], f, wr, m, diff);
          if (diff > worst) worst = diff;
          frames++;
        }
#if defined(DISPATCH_EXACT)
    CHECK_MSG(identical == frames, "%s: %d of %d frames differ from the single-path build's", paths[k],
              frames - identical, frames);
#endif
    printf("  %s: %d of %d frames bit-identical to its single-path build; largest difference %.3g\n", paths[k],
           identical, frames, worst);
  }
  CHECK(aniso_simd_cap(paths[best]) == ANISO_OK);
  free(a);
  free(b);
  return test_summary("test_dispatch");
}
#endif

/* The scalar reference for tests/test_simd.c: the library built with ANISO_NO_SIMD (in
   double, also where the test is built with ANISO_FLOAT_ONLY), private to this file,
   linked beside the SIMD or float-only build of the test. */
#include <math.h>
#include <stdlib.h>
#include <string.h>
#ifndef ANISO_NO_SIMD
#define ANISO_NO_SIMD
#endif
#undef ANISO_FLOAT_ONLY /* the double reference, also for the float-only build of the test */
#ifndef ANISO_CACHE_STATIC
#define ANISO_CACHE_STATIC
#endif
#define ANISO_CACHE_IMPLEMENTATION
#include "aniso_cache.h"
#define SIMD_RENDER render_scalar
#include "simd_render.h"

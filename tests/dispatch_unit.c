/* A single-path build for tests/test_dispatch.c: the library private to this file, compiled with the flags
   of one of the dispatched build's paths (the Makefile's DISPATCH_UNIT_*: no dispatch, SSE2; -mavx2 -mfma;
   AVX-512 F, BW, DQ, VL), its renderer named by UNIT_RENDER. */
#include <math.h>
#include <stdlib.h>
#include <string.h>
#ifndef ANISO_CACHE_STATIC
#define ANISO_CACHE_STATIC
#endif
#define ANISO_CACHE_IMPLEMENTATION
#include "aniso_cache.h"
#define SIMD_RENDER UNIT_RENDER
#include "simd_render.h"

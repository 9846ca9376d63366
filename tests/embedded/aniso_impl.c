/* The library's implementation, alone in its object: what the size report measures
   (arm-none-eabi-size of this object is the implementation's code) and what every Cortex-M
   program links. */
#define ANISO_CACHE_IMPLEMENTATION
#include "aniso_cache.h"

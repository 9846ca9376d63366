/* Two translation units linked together: this one holds the implementation, the
   other only the declarations. A duplicate or missing symbol fails the link. */
#define ANISO_CACHE_IMPLEMENTATION
#include "aniso_cache.h"
#include "aniso_cache.h" /* a second include must be harmless */

int link_two_units_a_bytes(void);
int link_two_units_a_bytes(void) {
  return (int)aniso_cache_bytes(ANISO_CACHE_NUMERATORS, ANISO_FLOAT, 640, 480);
}

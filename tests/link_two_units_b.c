/* The declarations-only side of the two-unit link test; main is here. */
#include <stdio.h>
#include <string.h>
#include "aniso_cache.h"

int link_two_units_a_bytes(void);

int main(void) {
  int passed = 0, failed = 0;
  /* Paper, method 2 in float: 8 (w + h) bytes. */
  if (link_two_units_a_bytes() == 8 * (640 + 480)) passed++; else failed++;
  if (aniso_cache_bytes(ANISO_CACHE_SEPARABLE, ANISO_DOUBLE, 10, 20) == 24 * 30) passed++; else failed++;
  if (strcmp(aniso_result_string(ANISO_OK), aniso_result_string(ANISO_ERROR_OUT_OF_MEMORY)) != 0) passed++; else failed++;
  printf("link_two_units: %d passed, %d failed\n", passed, failed);
  return failed != 0;
}

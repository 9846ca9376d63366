/* The texture's memory through ANISO_MALLOC / ANISO_FREE: exactly one allocation of
   aniso_texture_rgba32f_bytes() per texture, freed once; a failing allocator gives
   ANISO_ERROR_OUT_OF_MEMORY and leaves the texture as it was. */
#include <stdlib.h>
#include <string.h>
#include "alloc_hook.h"
#define ANISO_CACHE_IMPLEMENTATION
#include "aniso_cache.h"
#include "test.h"

int main(void) {
  static unsigned char px[37 * 23 * 4];
  aniso_texture t, before;
  int k;
  for (k = 0; k < 37 * 23 * 4; k++) px[k] = (unsigned char)k;
  memset(&t, 0x33, sizeof t);
  before = t;
  alloc_fail_at = 1;
  CHECK(aniso_texture_init_rgba8(&t, px, 37, 23, 0, 1) == ANISO_ERROR_OUT_OF_MEMORY);
  CHECK(alloc_calls == 1 && alloc_live == 0);
  CHECK_MSG(memcmp(&t, &before, sizeof t) == 0, "a failed allocation changed the texture");
  CHECK(aniso_texture_init_rgba8(&t, px, 37, 23, 0, 1) == ANISO_OK);
  CHECK(alloc_calls == 2 && alloc_live == 1 && alloc_last_size == aniso_texture_storage_bytes(ANISO_STORAGE_RGBA16, 37, 23) && t.bytes == alloc_last_size);
  aniso_texture_free(&t);
  aniso_texture_free(&t);
  CHECK(alloc_live == 0);
  alloc_fail_at = alloc_calls + 1;
  CHECK(aniso_texture_init_rgba32f(&t, (const float *)(const void *)px, 5, 5, 0) == ANISO_ERROR_OUT_OF_MEMORY);
  CHECK(t.memory == NULL && t.levels == 0);
  return test_summary("test_filters_alloc");
}

/* libFuzzer entry for fuzz_mesh (tests/fuzz/fuzz_targets.h); built by make fuzz. */
#define ANISO_CACHE_IMPLEMENTATION
#include "aniso_cache.h"
#include "tests/fuzz/fuzz_targets.h"

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size);
int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size) { return fuzz_mesh(data, size); }

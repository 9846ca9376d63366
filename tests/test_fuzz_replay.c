/* Replays the fuzz corpus (tests/fuzz/corpus/<target>/: seeds, and every input that
   once broke a promise) through the same target bodies libFuzzer runs (make fuzz), with
   a plain driver, so that make test needs no fuzzer (run from the repository root).
   ANISO_FUZZ_CORPUS names another folder of <target>/ folders (make fuzz-pending). */
#ifndef _POSIX_C_SOURCE
#define _POSIX_C_SOURCE 200809L /* opendir */
#endif
#include <dirent.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

static int fuzz_failures;
#define FUZZ_FAIL(text) (fprintf(stderr, "%s:%d: fuzz check failed: %s\n", __FILE__, __LINE__, text), fuzz_failures++)

/* the implementation: tests/aniso_impl.c, linked (one object per configuration) */
#include "aniso_cache.h"
#include "test.h"
#include "fuzz/fuzz_targets.h"

typedef int (*fuzz_target)(const uint8_t *data, size_t size);

/* The whole file in a buffer of exactly its size (so the sanitizers see any overread). */
static unsigned char *read_all(const char *path, size_t *size) {
  FILE *f = fopen(path, "rb");
  unsigned char *data = NULL;
  long n;
  if (!f) return NULL;
  if (fseek(f, 0, SEEK_END) == 0 && (n = ftell(f)) >= 0 && fseek(f, 0, SEEK_SET) == 0) {
    data = (unsigned char *)malloc((size_t)n + 1);
    if (data && fread(data, 1, (size_t)n, f) != (size_t)n) {
      free(data);
      data = NULL;
    }
    *size = (size_t)n;
  }
  fclose(f);
  if (data && *size > 0) { /* move to the end of its block: nothing after the last byte */
    unsigned char *exact = (unsigned char *)malloc(*size);
    if (exact) memcpy(exact, data, *size);
    free(data);
    data = exact;
  }
  return data;
}

/* Every file of one target's folder; returns how many were replayed. */
static int replay(const char *root, const char *name, fuzz_target target) {
  char dir[1024], path[2048];
  DIR *d;
  struct dirent *entry;
  int files = 0;
  snprintf(dir, sizeof(dir), "%s/%s", root, name);
  d = opendir(dir);
  if (!d) return 0;
  while ((entry = readdir(d)) != NULL) {
    size_t size = 0;
    unsigned char *data;
    int before = fuzz_failures;
    if (entry->d_name[0] == '.') continue;
    snprintf(path, sizeof(path), "%s/%s", dir, entry->d_name);
    data = read_all(path, &size);
    CHECK_MSG(data != NULL || size == 0, "cannot read %s", path);
    target(data ? data : (const uint8_t *)"", size);
    free(data);
    CHECK_MSG(fuzz_failures == before, "%s: %d fuzz checks failed", path, fuzz_failures - before);
    files++;
  }
  closedir(d);
  return files;
}

int main(void) {
  const char *root = getenv("ANISO_FUZZ_CORPUS");
  int least = root ? 0 : 1; /* the repository's corpus has inputs for every target */
  if (!root) root = "tests/fuzz/corpus";
  CHECK_MSG(replay(root, "fuzz_map_cache", fuzz_map_cache) >= least, "fuzz_map_cache: empty corpus");
  CHECK_MSG(replay(root, "fuzz_texture", fuzz_texture) >= least, "fuzz_texture: empty corpus");
  CHECK_MSG(replay(root, "fuzz_sample", fuzz_sample) >= least, "fuzz_sample: empty corpus");
  CHECK_MSG(replay(root, "fuzz_ppm", fuzz_ppm) >= least, "fuzz_ppm: empty corpus");
  CHECK_MSG(replay(root, "fuzz_mesh", fuzz_mesh) >= least, "fuzz_mesh: empty corpus");
  return test_summary("fuzz_replay");
}

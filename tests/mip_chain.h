/* The sizes of a full mip chain for the tests: level 0 is w x h, each next level half
   the one before (rounded down, at least 1) to 1 x 1, every level reading pixels (NULL:
   set them after) with packed rows. Returns the number of levels, at most max. */
#ifndef ANISO_TEST_MIP_CHAIN_H
#define ANISO_TEST_MIP_CHAIN_H

static int test_mip_chain_sizes(aniso_mip_level *chain, int max, int w, int h, const void *pixels) {
  int n = 0;
  while (n < max) {
    chain[n].pixels = pixels;
    chain[n].w = w;
    chain[n].h = h;
    chain[n++].stride = 0;
    if (w == 1 && h == 1) break;
    w = w > 1 ? w / 2 : 1;
    h = h > 1 ? h / 2 : 1;
  }
  return n;
}
#endif

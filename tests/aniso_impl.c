/* The library's implementation, compiled once per configuration of the suite and linked into
   the tests that use the header's declarations only (the Makefile's LINKED_TESTS), as a program
   that includes the header in one file would. */
#define ANISO_CACHE_IMPLEMENTATION
#include "aniso_cache.h"

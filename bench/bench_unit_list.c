/* make bench's builds as bench_units (bench_units.h): the Makefile's table of builds (BENCH_BUILDS) comes in
   as BENCH_UNIT_LIST, BENCH_UNIT(scalar) BENCH_UNIT(portable) ..., one unit-NAME.o linked beside this each. */
#include "bench_units.h"
#ifndef BENCH_UNIT_LIST
#define BENCH_UNIT_LIST /* none: a syntax check of this file alone (tests/bench_warnings.sh) */
#endif

#define BENCH_UNIT(build) BENCH_UNIT_DECLARE(build)
BENCH_UNIT_LIST
#undef BENCH_UNIT
#define BENCH_UNIT(build) &bench_unit_##build,
const bench_unit *const bench_units[] = {BENCH_UNIT_LIST NULL};

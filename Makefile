# aniso_cache: make test (the whole suite), make demo, make bench, make fuzz, make valgrind;
# make help lists every target. Nothing here needs more than a C compiler and make; clang
# builds run where clang exists.

# CC builds every configuration not named after a compiler (static, asan, scalar, noclock, floatonly,
# avx2, avx512, fma) and the examples; CXX the cxx configuration (make build/cxx/TEST; not in make test, where
# g++ and clang++ run). make's own defaults are cc and g++; the ?= lines serve make -R.
CC     ?= cc
CXX    ?= g++
CLANG  ?= clang
BUILD  ?= build
WARN    = -Wall -Wextra -Wpedantic -Wconversion -Wsign-conversion -Wshadow -Wdouble-promotion -Werror
CSTD    = -std=c99
CXXSTD  = -x c++ -std=c++11
OPT     = -O2 -g1 # line tables (backtraces, sanitizer reports): -g took a third longer to build
LIBS    = -lm
SAN     = -fsanitize=address,undefined,float-cast-overflow -fno-sanitize-recover=all -fno-omit-frame-pointer

TESTS   = $(filter-out test_dispatch,$(patsubst tests/%.c,%,$(wildcard tests/test_*.c))) # test_dispatch: below
HEADERS = aniso_cache.h $(wildcard tests/*.h) $(wildcard tests/fuzz/*.h) $(wildcard examples/*.h)

# One folder per configuration of the suite; each builds every tests/test_*.c. The
# x86-64 builds use SSE2 (the header's SIMD gates follow the compiler's flags); scalar
# is the portable reference (ANISO_NO_SIMD); avx2, avx512 and fma (SSE2 with FMA) run
# where this processor has them. tests/test_simd.c checks each build against the scalar
# code in-process.
CONFIGS = gcc gxx static asan scalar noclock floatonly floatasan native3
HAVE_CLANG := $(shell command -v $(CLANG) >/dev/null 2>&1 && echo yes)
ifeq ($(HAVE_CLANG),yes)
CONFIGS += clang clangxx
endif
CPU_FLAGS := $(shell grep -m 1 '^flags' /proc/cpuinfo 2>/dev/null)
ifneq ($(filter avx2,$(CPU_FLAGS)),)
ifneq ($(filter fma,$(CPU_FLAGS)),)
CONFIGS += avx2
endif
endif
ifneq ($(filter avx512f,$(CPU_FLAGS)),)
CONFIGS += avx512
endif
ifneq ($(filter fma,$(CPU_FLAGS)),)
CONFIGS += fma
endif
# The build switches on a native build: noavx512 (ANISO_NO_AVX512: AVX2 kernels), noavx2 (ANISO_NO_AVX2 and
# ANISO_NO_FMA, the compiler's contraction off: SSE2 kernels, unfused, as the gcc configuration's).
ifneq ($(filter avx512f,$(CPU_FLAGS)),)
CONFIGS += noavx512
endif
ifneq ($(filter avx2,$(CPU_FLAGS)),)
CONFIGS += noavx2
endif
# The default build as a program ships it (no -m flags, x86-64): it dispatches at run time (see SIMD in the
# header). dispatch (gcc), dispatchxx (g++, test_dispatch only) and clangdispatch run test_simd and test_filters
# (dispatch also test_core) with each path the processor has forced (ANISO_SIMD), and test_dispatch; the other
# configurations test one path each and are built with ANISO_NO_DISPATCH (a dispatched build compiles the lane
# code three times).
IS_X86_64 := $(filter x86_64 amd64,$(shell uname -m 2>/dev/null))
DISPATCH_ISAS = sse2
ifneq ($(filter avx2,$(CPU_FLAGS)),)
ifneq ($(filter fma,$(CPU_FLAGS)),)
DISPATCH_ISAS += avx2
ifneq ($(filter avx512f,$(CPU_FLAGS)),)
ifneq ($(filter avx512bw,$(CPU_FLAGS)),)
ifneq ($(filter avx512dq,$(CPU_FLAGS)),)
ifneq ($(filter avx512vl,$(CPU_FLAGS)),)
DISPATCH_ISAS += avx512
endif
endif
endif
endif
endif
endif
DISPATCH_SKIPPED = $(filter-out $(DISPATCH_ISAS),sse2 avx2 avx512)
DISPATCH_CONFIGS = $(if $(IS_X86_64),dispatch dispatchxx $(if $(filter yes,$(HAVE_CLANG)),clangdispatch))
CONFIGS += $(DISPATCH_CONFIGS)

# The FMA targets' configurations keep a * b + c in two roundings, as gcc's -std=c99 does by default and clang's
# default does not: test_simd compares some of their lanes with the scalar code bit for bit, for any CC.
NOCONTRACT  = -ffp-contract=off
ONEPATH     = -DANISO_NO_DISPATCH
CMD_gcc     = gcc $(CSTD) $(OPT) $(WARN) $(ONEPATH)
CMD_gxx     = g++ $(CXXSTD) $(OPT) $(WARN) $(ONEPATH)
CMD_clang   = $(CLANG) $(CSTD) $(OPT) $(WARN) $(ONEPATH)
CMD_clangxx = $(CLANG) $(CXXSTD) $(OPT) $(WARN) $(ONEPATH)
CMD_cxx     = $(CXX) $(CXXSTD) $(OPT) $(WARN) $(ONEPATH)
CMD_static  = $(CC) $(CSTD) $(OPT) $(WARN) $(ONEPATH) -DANISO_CACHE_STATIC
CMD_asan    = $(CC) $(CSTD) -O1 -g1 $(WARN) $(ONEPATH) $(SAN)
CMD_dispatch = gcc $(CSTD) $(OPT) $(WARN) $(NOCONTRACT)
CMD_dispatchxx = g++ $(CXXSTD) $(OPT) $(WARN) $(NOCONTRACT)
CMD_clangdispatch = $(CLANG) $(CSTD) $(OPT) $(WARN) $(NOCONTRACT)
CMD_scalar  = $(CC) $(CSTD) $(OPT) $(WARN) -DANISO_NO_SIMD
CMD_avx2    = $(CC) $(CSTD) $(OPT) $(WARN) $(NOCONTRACT) -mavx2 -mfma
CMD_avx512  = $(CC) $(CSTD) $(OPT) $(WARN) $(NOCONTRACT) -march=native
CMD_fma     = $(CC) $(CSTD) $(OPT) $(WARN) $(NOCONTRACT) $(ONEPATH) -mavx -mfma
CMD_noclock = $(CC) $(CSTD) $(OPT) $(WARN) $(ONEPATH) -DANISO_NO_CLOCK
CMD_floatonly = $(CC) $(CSTD) $(OPT) $(WARN) -DANISO_FLOAT_ONLY
CMD_noavx512 = $(CC) $(CSTD) $(OPT) $(WARN) $(NOCONTRACT) -march=native -DANISO_NO_AVX512
CMD_noavx2  = $(CC) $(CSTD) $(OPT) $(WARN) $(NOCONTRACT) -march=native -DANISO_NO_AVX2 -DANISO_NO_FMA
CMD_native3 = $(CC) $(CSTD) -O3 -g1 $(WARN) $(NOCONTRACT) -march=native
CMD_floatasan = $(CC) $(CSTD) -O1 -g1 $(WARN) $(SAN) -DANISO_FLOAT_ONLY

.PHONY: all test test-binaries demo bench fuzz valgrind clean help
all: test

# make help: every target, what it does, and about how long it takes from a clean tree on
# the 2-core machine of the measurements (builds included).
help:
	@echo "make all                  the same as make test (the default)"
	@echo "make test                 the suite in every configuration (all of it in gcc, asan, clang; a part in"
	@echo "                          g++, clang++, static, scalar, floatonly, floatasan, native3 (-O3 -march=native), and"
	@echo "                          avx2/avx512/fma/noavx512/noavx2 where the CPU has them; dispatch, dispatchxx and"
	@echo "                          clangdispatch: the default build's run-time dispatch, each path forced), plane's and"
	@echo "                          animate's command lines, the README's code; one line 'N passed, M failed'."
	@echo "                          It builds on every core unless -j is given, then runs the tests on every core:"
	@echo "                          7.4 min on 2 cores (sh .ci/run on a clean clone, measured: 1.5 min of it the tests)"
	@echo "make test-binaries        make test's builds alone, without running them: about 5.9 min on 2 cores"
	@echo "make build/CONFIG/TEST    one test of one configuration (e.g. build/asan/test_core; build/cxx/TEST"
	@echo "                          builds with \$$CXX): seconds"
	@echo "make examples             builds examples/ (minimal, plane, corridor, mesh, animate, demo, rgb565) into build/examples: 12 s"
	@echo "make demo                 the examples, then every picture into build/demo: 13 s (1 s once built)"
	@echo "make bench                the benchmarks: the coefficient bench and the pipeline in each build of"
	@echo "                          BENCH_BUILDS (scalar, portable, avx2, dispatched, native_o2, native; the"
	@echo "                          dispatched one capped at each other path too), each output kind, the report,"
	@echo "                          SVG charts, docs/BENCHMARKS.md (BENCH_ROUNDS, 5: fewer for a quick look): 3 to 4 min"
	@echo "                          (estimated from 95 to 155 s measured with four builds and no output kinds)"
	@echo "make bench-ab REF=commit  this tree's filters against that commit's header, bench and rolled scenes,"
	@echo "                          rounds alternating, each frame in a fresh process (AB_FLAGS, default"
	@echo "                          -O3 -march=native; AB_ROUNDS, 7; AB_OUTPUT, float: srgb8, linear8,"
	@echo "                          rgb565-srgb or all, each filter into each output): 50 s (all: about 4x)"
	@echo "make bench-llvmpipe       the trilinear frame of make bench's builds beside Mesa's llvmpipe (OSMesa, one"
	@echo "                          thread), rounds alternating; skipped without libosmesa6-dev: about 40 s"
	@echo "make fuzz                 each libFuzzer target for FUZZ_SECONDS (default 60) on its corpus, then those of"
	@echo "                          the per-pixel calls built float-only; needs clang's libFuzzer: 1.5 min of builds,"
	@echo "                          then 8 x FUZZ_SECONDS (9.5 min)"
	@echo "make fuzz-check           whether clang's libFuzzer links (make fuzz's first step): 1 s"
	@echo "make fuzz-merge           minimizes tests/fuzz/corpus with what make fuzz found (rewrites it): 4 s once"
	@echo "                          the fuzz targets are built (1 min)"
	@echo "make fuzz-pending         replays tests/fuzz/pending (reported, unfixed bugs) with checks on: 5 s"
	@echo "make determinism-builds   test_determinism in four builds (-O0, -O3 native gcc and clang, gnu99),"
	@echo "                          each compared with the first: 9 s"
	@echo "make valgrind             the gcc configuration's tests under memcheck (quick workloads), on every core"
	@echo "                          (8 min when they ran one at a time)"
	@echo "make embedded             the Cortex-M suite (tests/embedded) under qemu-system-arm on a Cortex-M4F and a"
	@echo "                          Cortex-M7 board: the checks, instructions per pixel per filter, software double"
	@echo "                          calls per call, code size and stack of a span call (needs arm-none-eabi-gcc,"
	@echo "                          libnewlib-arm-none-eabi, qemu-system-arm; part of make test where they exist): 25 s"
	@echo "make embedded-sizes       the code of make embedded's -Os builds per section of the header and function: 5 s"
	@echo "make neon                 the suite cross-built for AArch64 and run under qemu (needs"
	@echo "                          gcc-aarch64-linux-gnu and qemu-user): a few minutes (not measured)"
	@echo "make clean                removes build/: instant"
	@echo "make help                 this text"

# Only NEAREST and BILINEAR kept: test_left_out's second unit (its first has every filter), make embedded's sizes.
LEFT_OUT_CHEAP = -DANISO_NO_TRILINEAR -DANISO_NO_ANISOTROPIC -DANISO_NO_EWA_FAST -DANISO_NO_EWA
# test_left_out's third unit: those two filters, ANISO_ACCELERATED in float alone, no pyramid builder.
LEFT_OUT_LEAN = $(LEFT_OUT_CHEAP) -DANISO_NO_CLASSIC -DANISO_NO_CACHE_ELLIPSE -DANISO_NO_CACHE_NUMERATORS \
                -DANISO_NO_CACHE_NUMERATORS_DENOMINATORS -DANISO_NO_CACHE_SEPARABLE -DANISO_NO_DOUBLE_CACHE -DANISO_NO_PYRAMID
# The tests that use the header's declarations alone link one object of the implementation per configuration
# (tests/aniso_impl.c), as a program would: the header's implementation compiles once per configuration, not once
# per test (most of make test's time). The static configuration, whose functions no other file sees, compiles it
# into each test instead.
LINKED_TESTS = test_determinism test_extremes test_filters test_fuzz_replay test_mag test_mesh test_quality \
               test_sampler test_scene
define config_rules
$(BUILD)/$(1)/%: tests/%.c $(HEADERS)
	@mkdir -p $(BUILD)/$(1)
	$(CMD_$(1)) -I. -o $$@ $$< $(LIBS)
$(BUILD)/$(1)/aniso_impl.o: tests/aniso_impl.c aniso_cache.h
	@mkdir -p $(BUILD)/$(1)
	$(CMD_$(1)) -I. -c -o $$@ $$<
$(addprefix $(BUILD)/$(1)/,$(LINKED_TESTS)): $(BUILD)/$(1)/%: tests/%.c $(HEADERS) \
  $(if $(filter static,$(1)),,$(BUILD)/$(1)/aniso_impl.o)
	@mkdir -p $(BUILD)/$(1)
	$(if $(filter static,$(1)),$(CMD_$(1)) -DANISO_CACHE_IMPLEMENTATION -I. -o $$@ $$< $(LIBS),
	$(CMD_$(1)) -I. -c -o $$@.o $$<
	$(subst -x c++,,$(CMD_$(1))) -o $$@ $$@.o $(BUILD)/$(1)/aniso_impl.o $(LIBS))
$(BUILD)/$(1)/link_two_units: tests/link_two_units_a.c tests/link_two_units_b.c aniso_cache.h
	@mkdir -p $(BUILD)/$(1)
	$(CMD_$(1)) -I. -c -o $(BUILD)/$(1)/link_a.o tests/link_two_units_a.c
	$(CMD_$(1)) -I. -c -o $(BUILD)/$(1)/link_b.o tests/link_two_units_b.c
	$(subst -x c++,,$(CMD_$(1))) -o $$@ $(BUILD)/$(1)/link_a.o $(BUILD)/$(1)/link_b.o $(LIBS)
$(BUILD)/$(1)/test_simd: tests/test_simd.c tests/simd_scalar.c tests/simd_render.h $(HEADERS)
	@mkdir -p $(BUILD)/$(1)
	$(CMD_$(1)) -I. -c -o $(BUILD)/$(1)/simd_scalar.o tests/simd_scalar.c
	$(CMD_$(1)) -I. -c -o $(BUILD)/$(1)/test_simd.o tests/test_simd.c
	$(subst -x c++,,$(CMD_$(1))) -o $$@ $(BUILD)/$(1)/test_simd.o $(BUILD)/$(1)/simd_scalar.o $(LIBS)
$(BUILD)/$(1)/test_left_out: tests/test_left_out.c tests/left_out_unit.c tests/left_out_unit.h $(HEADERS)
	@mkdir -p $(BUILD)/$(1)
	$(CMD_$(1)) -DUNIT_RENDER=render_all -DUNIT_PROBE=probe_all -I. -c -o $(BUILD)/$(1)/left_out_all.o tests/left_out_unit.c
	$(CMD_$(1)) -DUNIT_RENDER=render_cheap $(LEFT_OUT_CHEAP) -I. -c -o $(BUILD)/$(1)/left_out_cheap.o tests/left_out_unit.c
	$(CMD_$(1)) -DUNIT_RENDER=render_lean -DUNIT_PROBE=probe_lean $(LEFT_OUT_LEAN) -I. -c \
	  -o $(BUILD)/$(1)/left_out_lean.o tests/left_out_unit.c
	$(CMD_$(1)) -I. -c -o $(BUILD)/$(1)/test_left_out.o tests/test_left_out.c
	$(subst -x c++,,$(CMD_$(1))) -o $$@ \
	  $(addprefix $(BUILD)/$(1)/,test_left_out.o left_out_all.o left_out_cheap.o left_out_lean.o) $(LIBS)
endef
$(foreach c,$(CONFIGS) cxx,$(eval $(call config_rules,$(c))))

# test_dispatch: the dispatched build beside a single-path build of each path (tests/dispatch_unit.c), all
# without contraction (as every configuration of an FMA path: NOCONTRACT above), so that each forced path
# must give its single-path build's frames bit for bit.
DISPATCH_UNITS = sse2 avx2 avx512
DISPATCH_UNIT_sse2 = -DANISO_NO_DISPATCH
DISPATCH_UNIT_avx2 = -mavx2 -mfma
DISPATCH_UNIT_avx512 = -mavx512f -mavx512bw -mavx512dq -mavx512vl -mavx2 -mfma
define dispatch_rules
$(BUILD)/$(1)/test_dispatch: tests/test_dispatch.c tests/dispatch_unit.c tests/simd_render.h $(HEADERS)
	@mkdir -p $(BUILD)/$(1)
	$(foreach u,$(DISPATCH_UNITS),$(CMD_$(1)) $(DISPATCH_UNIT_$(u)) -DUNIT_RENDER=render_$(u) -I. -c \
	  -o $(BUILD)/$(1)/dispatch_$(u).o tests/dispatch_unit.c &&) true
	$(CMD_$(1)) -DDISPATCH_EXACT -I. -c -o $(BUILD)/$(1)/test_dispatch.o tests/test_dispatch.c
	$(subst -x c++,,$(CMD_$(1))) -o $$@ $(BUILD)/$(1)/test_dispatch.o \
	  $(foreach u,$(DISPATCH_UNITS),$(BUILD)/$(1)/dispatch_$(u).o) $(LIBS)
$(foreach i,$(DISPATCH_UNITS),$(BUILD)/$(1)/run-%-$(i): $(BUILD)/$(1)/%
	@printf '#!/bin/sh\nANISO_SIMD=$(i) exec %s\n' $$< >$$@ && chmod +x $$@
)
.SECONDARY: $(addprefix $(BUILD)/$(1)/,$(DISPATCH_FORCED))
endef
$(foreach c,$(DISPATCH_CONFIGS),$(eval $(call dispatch_rules,$(c))))

# gcc, asan and clang build every test; the others a part, to keep make test short (a
# serial run is mostly compiling the header, once per test and configuration):
# - the instruction-set configurations (scalar, avx2, avx512) the tests that run the
#   filters and spans (the rest is the same code in every build); fma (SSE2 kernels
#   with FMA, no AVX2), noavx512 and noavx2 test_simd only;
# - g++ and clang++ the tests that reach every function and every header the examples
#   share (the header's C++ warnings show in any one of them);
# - static (every function static, marked unused) three, for its linkage;
# - noclock (ANISO_NO_CLOCK: no <time.h>, MEASURE acts as ESTIMATE) test_choose only;
# - floatonly (ANISO_FLOAT_ONLY: the per-pixel work in float, as on a Cortex-M4F) the
#   tests of the filters and caches; its test_simd compares it with the double scalar
#   build within the tolerances stated there;
# - native3 (-O3 -march=native, the benches' flags) the tests that split rows into spans of
#   every length: gcc 12's vectorizer at -O3 has miscompiled lane code the -O2 builds ran;
# - floatasan (floatonly under asan's sanitizers) the tests that drive hostile input
#   (non-finite and huge values, the fuzz corpus).
# The two-unit link test needs extern linkage, so static skips it.
SIMD_CONFIGS = scalar avx2 avx512 fma
SIMD_TESTS   = test_simd test_filters test_sampler test_determinism test_quality test_extremes test_fuzz_replay test_mesh \
               test_storage test_mag test_lean
TESTS_scalar = $(SIMD_TESTS) test_dispatch # (a single path: aniso_simd_cap takes its name only)
CXX_TESTS    = test_core test_filters test_simd test_sampler test_mesh test_allocator test_choose test_raster test_scene \
               test_ppm test_mag
TESTS_fma    = test_simd
TESTS_noavx512 = test_simd
TESTS_noavx2 = test_simd
TESTS_native3 = test_filters test_mag test_lean
TESTS_noclock = test_choose
TESTS_floatonly = test_simd test_core test_filters test_sampler test_quality test_extremes test_determinism \
                  test_storage test_fuzz_replay test_mesh test_mag test_lean
TESTS_floatasan = test_extremes test_fuzz_replay test_sampler test_lean
TESTS_static = test_core test_filters test_mesh
DISPATCH_FORCED = test_simd test_filters test_core # run with each path forced (test_core: the passes' ellipse
                                                   # kernels, in dispatch only; its SSE2 is the gcc configuration's)
TESTS_dispatch = test_dispatch $(foreach t,test_simd test_filters,$(foreach i,$(DISPATCH_ISAS),run-$(t)-$(i))) \
                 $(foreach i,$(filter-out sse2,$(DISPATCH_ISAS)),run-test_core-$(i))
TESTS_clangdispatch = test_dispatch $(foreach t,test_simd test_filters,$(foreach i,$(DISPATCH_ISAS),run-$(t)-$(i)))
TESTS_dispatchxx = test_dispatch
TESTS_gxx    = $(CXX_TESTS)
TESTS_clangxx = $(CXX_TESTS)
LIMITED_CONFIGS = $(SIMD_CONFIGS) noavx512 noavx2 native3 noclock static gxx clangxx floatonly floatasan \
                  $(DISPATCH_CONFIGS)
TEST_BINS = $(foreach c,$(filter-out $(LIMITED_CONFIGS),$(CONFIGS)),$(addprefix $(BUILD)/$(c)/,$(TESTS))) \
            $(foreach c,$(filter $(LIMITED_CONFIGS),$(CONFIGS)),$(addprefix $(BUILD)/$(c)/,$(or $(TESTS_$(c)),$(SIMD_TESTS)))) \
            $(foreach c,$(filter-out static noclock floatonly floatasan noavx512 noavx2 native3 $(SIMD_CONFIGS) \
                                     $(DISPATCH_CONFIGS),$(CONFIGS)), \
              $(BUILD)/$(c)/link_two_units)

# Builds every configuration, runs each binary, prints one closing line "N passed, M failed".
# Asked alone (make, make test), make test builds its binaries on every core (a serial
# make test is mostly compiling the header) unless the caller chose with -j; with other
# goals they are plain prerequisites, so that one make builds each file once. Then the
# tests run, as many at once as there are cores (tests/run.sh: each in its own output folder),
# the scripts that compile first, as they take longest.
# The Cortex-M suite joins make test where its tools exist (the embedded section below).
EMB_CC   ?= arm-none-eabi-gcc
EMB_QEMU ?= qemu-system-arm
HAVE_EMB := $(shell command -v $(EMB_CC) >/dev/null 2>&1 && command -v $(EMB_QEMU) >/dev/null 2>&1 && echo yes)
EMB_DIR   = $(BUILD)/embedded
# make test runs the Cortex-M4F and the Cortex-M7 on the double path (m7d); make embedded adds the Cortex-M7 as
# it builds by default (m7: float-only, as the Cortex-M4F's but for the FPU's instructions).
EMB_TESTS = $(foreach b,m4 m7d,$(EMB_DIR)/run-test_embedded_$(b) $(EMB_DIR)/run-test_doubles_$(b))
EMB_TESTS_ALL = $(EMB_TESTS) $(EMB_DIR)/run-test_embedded_m7 $(EMB_DIR)/run-test_doubles_m7
EMB_TEST_BINS = $(if $(HAVE_EMB),$(EMB_TESTS))

# The scripts' make, named without $(MAKE): a line that names $(MAKE) runs even under make -n,
# and a dry run must run no test.
TEST_MAKE = $(MAKE)
NPROC := $(shell nproc 2>/dev/null || getconf _NPROCESSORS_ONLN 2>/dev/null || echo 1)
TEST_ALONE := $(if $(filter-out all test,$(MAKECMDGOALS)),,yes)
test-binaries: $(TEST_BINS) $(EMB_TEST_BINS) $(BUILD)/examples/plane $(BUILD)/examples/animate
test: $(if $(TEST_ALONE),,test-binaries)
	$(if $(TEST_ALONE),@$(MAKE) --no-print-directory -f $(firstword $(MAKEFILE_LIST)) $(if $(filter -j%,$(MAKEFLAGS)),,-j$(NPROC)) test-binaries)
	$(if $(HAVE_EMB),,@echo "make test: skipped the Cortex-M suite (tests/embedded): $(EMB_CC) or $(EMB_QEMU) not found")
	$(if $(IS_X86_64),,@echo "make test: skipped the dispatched builds: not an x86-64 machine")
	$(if $(and $(IS_X86_64),$(DISPATCH_SKIPPED)),@echo "make test: the dispatched builds skipped forcing \
	  $(DISPATCH_SKIPPED): this processor does not have it")
	@PLANE=$(BUILD)/examples/plane ANIMATE=$(BUILD)/examples/animate ANISO_TEST_OUT=$(BUILD)/test-images MAKE="$(TEST_MAKE)" \
	  ANISO_TEST_JOBS=$(NPROC) sh tests/run.sh tests/debug_builds.sh tests/bench_warnings.sh $(TEST_BINS) \
	  $(EMB_TEST_BINS) tests/plane_args.sh tests/readme_code.sh tests/make_help.sh

clean:
	rm -rf $(BUILD)

# ---- examples and demo (make demo) ----
# The examples build with the suite's warnings; plane uses pthreads.
EXAMPLES     = minimal plane corridor animate demo mesh rgb565
EXAMPLE_BINS = $(addprefix $(BUILD)/examples/,$(EXAMPLES))
DEMO_OUT     = $(BUILD)/demo

$(BUILD)/examples/%: examples/%.c $(HEADERS)
	@mkdir -p $(BUILD)/examples
	$(CC) $(CSTD) $(OPT) $(WARN) -I. -o $@ $< $(LIBS) -lpthread

examples: $(EXAMPLE_BINS)

# Renders every example into $(DEMO_OUT) and says where.
demo: $(EXAMPLE_BINS)
	@mkdir -p $(DEMO_OUT)/animate
	@$(BUILD)/examples/demo $(DEMO_OUT)
	@echo
	@$(BUILD)/examples/minimal $(DEMO_OUT)/minimal.ppm && echo "minimal: -> $(DEMO_OUT)/minimal.ppm"
	@$(BUILD)/examples/plane -o $(DEMO_OUT)/plane.ppm -j 2
	@echo
	@$(BUILD)/examples/corridor $(DEMO_OUT)/corridor.ppm
	@echo
	@$(BUILD)/examples/animate $(DEMO_OUT)/animate 4
	@echo
	@$(BUILD)/examples/mesh $(DEMO_OUT)/mesh.ppm
	@echo
	@$(BUILD)/examples/rgb565 $(DEMO_OUT)/rgb565.ppm && echo "rgb565: -> $(DEMO_OUT)/rgb565.ppm"
	@echo
	@echo "demo: the images are in $(DEMO_OUT)/ (comparison.ppm side by side; one PPM per filter)"

.PHONY: examples
# ---- end of examples and demo ----

# ---- benchmarks (make bench) ----
# make bench's builds, one table: BENCH_BUILDS names them (scalar first, the reference of the images; native,
# the reference of the times), BENCH_<name> gives each one's flags. Each is built as the coefficient bench
# (coeffs-NAME, run each) and as a unit of the pipeline (unit-NAME.o from bench/bench_build_unit.c) that
# bench_builds.c links with the others (units.o lists them), timing every filter in every build; a build that
# dispatches at run time is timed once more at each other path it runs, capped there (bench_units.h). The
# report and docs/BENCHMARKS.md take the names and flags from here. The pipeline bench runs native (one and
# two threads, then the rolled scene against the bench scene on one thread it pins to core 1); the report
# compares the builds, judges the targets and draws the SVG charts. Everything lands in build/bench/.
# BENCH_ROUNDS: the rounds of bench_builds and the frames of bench_pipeline a config (fewer for a quick look).
BENCH_DIR        = $(BUILD)/bench
BENCH_CC         = gcc
BENCH_FLAGS      = -std=c99 -g $(WARN) -I.
BENCH_BUILDS     = scalar portable avx2 dispatched native_o2 native
BENCH_scalar     = -O2 -DANISO_NO_SIMD
BENCH_portable   = -O2 -DANISO_NO_DISPATCH
BENCH_avx2       = -O2 -mavx2 -mfma
BENCH_dispatched = -O2
BENCH_native_o2  = -O2 -march=native
BENCH_native     = -O3 -march=native
BENCH_ROUNDS    ?= 5
BENCH_DEPS       = aniso_cache.h bench/bench.h
BENCH_UNIT_OBJS  = $(addprefix $(BENCH_DIR)/unit-,$(addsuffix .o,$(BENCH_BUILDS))) $(BENCH_DIR)/units.o
BENCH_BINS       = $(addprefix $(BENCH_DIR)/coeffs-,$(BENCH_BUILDS)) $(BENCH_DIR)/pipeline $(BENCH_DIR)/report \
                   $(BENCH_DIR)/builds

$(BENCH_DIR)/coeffs-%: bench/bench_coeffs.c $(BENCH_DEPS)
	@mkdir -p $(BENCH_DIR)
	$(BENCH_CC) $(BENCH_FLAGS) $(BENCH_$*) -o $@ $< -lm
$(BENCH_DIR)/pipeline: bench/bench_pipeline.c $(BENCH_DEPS)
	@mkdir -p $(BENCH_DIR)
	$(BENCH_CC) $(BENCH_FLAGS) $(BENCH_native) -pthread -o $@ $< -lm
$(BENCH_DIR)/unit-%.o: bench/bench_build_unit.c bench/bench_units.h aniso_cache.h
	@mkdir -p $(BENCH_DIR)
	$(BENCH_CC) $(BENCH_FLAGS) $(BENCH_$*) -DBUILD=$* -c -o $@ $<
$(BENCH_DIR)/units.o: bench/bench_unit_list.c bench/bench_units.h Makefile
	@mkdir -p $(BENCH_DIR)
	$(BENCH_CC) $(BENCH_FLAGS) -O2 -D'BENCH_UNIT_LIST=$(foreach b,$(BENCH_BUILDS),BENCH_UNIT($(b)))' -c -o $@ $<
$(BENCH_DIR)/builds: bench/bench_builds.c $(BENCH_DEPS) bench/bench_units.h $(BENCH_UNIT_OBJS)
	$(BENCH_CC) $(BENCH_FLAGS) -O2 -pthread -o $@ $< $(BENCH_UNIT_OBJS) -lm
$(BENCH_DIR)/report: bench/bench_report.c $(BENCH_DEPS)
	@mkdir -p $(BENCH_DIR)
	$(BENCH_CC) $(BENCH_FLAGS) -O2 -o $@ $< -lm

bench: $(BENCH_BINS)
	@echo "date:     $$(date -u '+%Y-%m-%d %H:%M UTC')"; \
	 echo "compiler: $$($(BENCH_CC) --version | head -n 1)"; \
	 echo "cpu:      $$(grep -m 1 'model name' /proc/cpuinfo 2>/dev/null | sed 's/.*: //'), $$(nproc 2>/dev/null) cores"; \
	 echo "load:     $$(cat /proc/loadavg 2>/dev/null)"
	@for b in $(BENCH_BUILDS); do $(BENCH_DIR)/coeffs-$$b $$b $(BENCH_DIR) || exit 1; done
	@$(BENCH_DIR)/pipeline $(BENCH_DIR) $(BENCH_ROUNDS)
	@$(BENCH_DIR)/builds $(BENCH_DIR) $(BENCH_ROUNDS)
	@$(BENCH_DIR)/report $(BENCH_DIR) $(BENCH_BUILDS)
	@CC=$(BENCH_CC) BENCH_TABLE='$(foreach b,$(BENCH_BUILDS),$(b):$(strip $(BENCH_$(b)));)' \
	  sh bench/benchmarks_md.sh $(BENCH_DIR) > docs/BENCHMARKS.md && echo "bench: docs/BENCHMARKS.md written"

# make bench-ab REF=<commit>: this tree's pipeline against that commit's header (0.2.0 or
# later), both with AB_FLAGS, on the bench scene and the rolled one (public API only, so
# any such commit builds), in one program (bench/bench_ab.c) that times each frame in
# a child process; the ref's header is put first on the include path, so its unit sees
# it instead of ours. AB_OUTPUT: what the frames are shaded into: float (the default),
# srgb8, linear8, rgb565-srgb (n/a for refs before 0.3.0) or all (each in turn).
AB_FLAGS  ?= -O3 -march=native
AB_ROUNDS ?= 7
AB_OUTPUT ?= float
bench-ab: bench/bench_ab.c bench/bench_build_unit.c $(BENCH_DEPS) bench/bench_units.h
	@test -n "$(REF)" || { echo "make bench-ab: name the commit to compare with, REF=<commit>"; exit 1; }
	@mkdir -p $(BENCH_DIR)/ref
	git show $(REF):aniso_cache.h > $(BENCH_DIR)/ref/aniso_cache.h
	$(BENCH_CC) -I$(BENCH_DIR)/ref $(BENCH_FLAGS) $(AB_FLAGS) -DBUILD=ref -c -o $(BENCH_DIR)/ab-ref.o bench/bench_build_unit.c
	$(BENCH_CC) $(BENCH_FLAGS) $(AB_FLAGS) -DBUILD=now -c -o $(BENCH_DIR)/ab-now.o bench/bench_build_unit.c
	$(BENCH_CC) $(BENCH_FLAGS) -O2 -o $(BENCH_DIR)/ab bench/bench_ab.c $(BENCH_DIR)/ab-ref.o $(BENCH_DIR)/ab-now.o -lm
	@if command -v taskset >/dev/null; then taskset -c 1 $(BENCH_DIR)/ab $(AB_ROUNDS) $(AB_OUTPUT); \
	 else $(BENCH_DIR)/ab $(AB_ROUNDS) $(AB_OUTPUT); fi
.PHONY: bench-ab

# make bench-llvmpipe: the trilinear frame of make bench's builds beside Mesa's llvmpipe
# through OSMesa (bench/bench_llvmpipe.c), one thread, rounds alternating; skipped where
# OSMesa is missing (Debian: apt-get install libosmesa6-dev). Not part of make test.
LLVMPIPE_ROUNDS ?= 11
bench-llvmpipe: bench/bench_llvmpipe.c $(BENCH_DEPS) bench/bench_units.h $(BENCH_UNIT_OBJS)
	@if ! pkg-config --exists osmesa 2>/dev/null; then echo "make bench-llvmpipe: skipped, OSMesa is missing"; else \
	  $(BENCH_CC) $(BENCH_FLAGS) -O2 -o $(BENCH_DIR)/llvmpipe $< $(BENCH_UNIT_OBJS) \
	    $$(pkg-config --cflags --libs osmesa) -lm && \
	  if command -v taskset >/dev/null; then taskset -c 1 $(BENCH_DIR)/llvmpipe $(LLVMPIPE_ROUNDS); \
	  else $(BENCH_DIR)/llvmpipe $(LLVMPIPE_ROUNDS); fi; fi
.PHONY: bench-llvmpipe
# ---- end of benchmarks ----

# ---- hardening (make fuzz, make valgrind) ----

# make fuzz: each libFuzzer target (tests/fuzz/fuzz_*.c, bodies in fuzz_targets.h) runs
# FUZZ_SECONDS on the corpus tests/fuzz/corpus/<target>/ (read only; what it grows goes
# to $(BUILD)/fuzz/work/<target>), then the targets of the per-pixel calls again built
# float-only (<target>_float: ANISO_FLOAT_ONLY, the Cortex-M4F's path) on the same corpus.
# A crash is saved in tests/fuzz/crashes/<target>/ (a float-only one as float-crash-*) and
# make fuzz fails: turn it into a regression input in the corpus once fixed. Needs
# clang's libFuzzer runtime (Debian: apt-get install clang libclang-rt-14-dev).
# make fuzz-merge: minimizes each corpus with what the runs found (libFuzzer -merge=1 on
# edge coverage alone, -use_counters=0, which keeps a few dozen inputs per target);
# regression inputs, the files with a name of words rather than a hash, always stay.
FUZZ_SECONDS ?= 60
FUZZ_TARGETS  = fuzz_map_cache fuzz_texture fuzz_sample fuzz_ppm fuzz_mesh
FUZZ_FLOAT    = fuzz_map_cache fuzz_sample fuzz_mesh
FUZZ_CMD      = $(CLANG) -std=c99 -g -O1 -fsanitize=fuzzer,address,undefined -fno-sanitize-recover=all -I.
FUZZ_BINS     = $(addprefix $(BUILD)/fuzz/,$(FUZZ_TARGETS))
FUZZ_RUNS     = $(FUZZ_TARGETS) $(addsuffix _float,$(FUZZ_FLOAT))

.PHONY: fuzz-check fuzz-merge fuzz-pending
fuzz-check:
	@mkdir -p $(BUILD)
	@printf 'int LLVMFuzzerTestOneInput(const char *d, unsigned long n) { (void)d; (void)n; return 0; }\n' >$(BUILD)/fuzz-probe.c
	@$(FUZZ_CMD) -Wno-missing-prototypes -o $(BUILD)/fuzz-probe $(BUILD)/fuzz-probe.c 2>/dev/null || { \
	  echo "make fuzz: '$(CLANG) -fsanitize=fuzzer' does not link: install clang and its libFuzzer"; \
	  echo "runtime (Debian 12: apt-get install clang libclang-rt-14-dev), or set CLANG=clang-NN."; exit 1; }

$(BUILD)/fuzz/%: tests/fuzz/%.c tests/fuzz/fuzz_targets.h $(HEADERS) | fuzz-check
	@mkdir -p $(BUILD)/fuzz
	$(FUZZ_CMD) -o $@ $< $(LIBS)
$(BUILD)/fuzz/%_float: tests/fuzz/%.c tests/fuzz/fuzz_targets.h $(HEADERS) | fuzz-check
	@mkdir -p $(BUILD)/fuzz
	$(FUZZ_CMD) -DANISO_FLOAT_ONLY -o $@ $< $(LIBS)

fuzz: $(addprefix $(BUILD)/fuzz/,$(FUZZ_RUNS))
	@for t in $(FUZZ_RUNS); do c=$${t%_float}; \
	  mkdir -p $(BUILD)/fuzz/work/$$t tests/fuzz/crashes/$$c; \
	  echo "== $$t: $(FUZZ_SECONDS) s"; \
	  $(BUILD)/fuzz/$$t -max_total_time=$(FUZZ_SECONDS) -rss_limit_mb=1024 -timeout=10 -print_final_stats=1 \
	    -artifact_prefix=tests/fuzz/crashes/$$c/$$(test $$t = $$c || echo float-) $(BUILD)/fuzz/work/$$t \
	    tests/fuzz/corpus/$$c 2>$(BUILD)/fuzz/$$t.log; rc=$$?; \
	  grep -E '^(stat::number_of_executed_units|stat::average_exec_per_sec|stat::new_units_added)' $(BUILD)/fuzz/$$t.log; \
	  if [ $$rc -ne 0 ]; then tail -n 40 $(BUILD)/fuzz/$$t.log; echo "$$t: FOUND A CRASH (tests/fuzz/crashes/$$c/)"; exit 1; fi; \
	done; echo "make fuzz: no crash"

fuzz-merge: $(FUZZ_BINS)
	@for t in $(FUZZ_TARGETS); do \
	  rm -rf $(BUILD)/fuzz/merged/$$t; mkdir -p $(BUILD)/fuzz/merged/$$t $(BUILD)/fuzz/work/$$t; \
	  $(BUILD)/fuzz/$$t -merge=1 -use_counters=0 $(BUILD)/fuzz/merged/$$t tests/fuzz/corpus/$$t $(BUILD)/fuzz/work/$$t 2>/dev/null || exit 1; \
	  find tests/fuzz/corpus/$$t -type f ! -regex '.*/[0-9a-f]*' -exec cp {} $(BUILD)/fuzz/merged/$$t/ \; ; \
	  rm -f tests/fuzz/corpus/$$t/*; cp $(BUILD)/fuzz/merged/$$t/* tests/fuzz/corpus/$$t/; \
	  echo "$$t: $$(ls tests/fuzz/corpus/$$t | wc -l) inputs"; \
	done

# make fuzz-pending: replays tests/fuzz/pending/ (inputs of reported, unfixed bugs)
# with their checks on; fails until every fix has landed (see its README).
fuzz-pending: tests/test_fuzz_replay.c tests/fuzz/fuzz_targets.h $(HEADERS)
	@mkdir -p $(BUILD)/fuzz
	$(CLANG) $(CSTD) -O1 -g $(WARN) $(SAN) -DFUZZ_PENDING=1 -I. -o $(BUILD)/fuzz/replay_pending tests/test_fuzz_replay.c \
	  tests/aniso_impl.c $(LIBS)
	ANISO_FUZZ_CORPUS=tests/fuzz/pending $(BUILD)/fuzz/replay_pending

# make determinism-builds: tests/test_determinism.c built unoptimized, vectorized for
# this machine (AVX2, and FMA where the compiler contracts a*b+c: clang, gcc's gnu
# modes), each run comparing its values with the first build's.
DETERMINISM_BUILDS = "gcc $(CSTD) -O0" "gcc $(CSTD) -O3 -march=native" "$(CLANG) $(CSTD) -O3 -march=native" \
                     "gcc -std=gnu99 -O3 -march=native"
.PHONY: determinism-builds
determinism-builds:
	@rm -rf $(BUILD)/determinism && mkdir -p $(BUILD)/determinism
	@n=0; for cc in $(DETERMINISM_BUILDS); do n=$$((n + 1)); echo "== $$cc"; \
	  $$cc -I. -o $(BUILD)/determinism/build$$n tests/test_determinism.c tests/aniso_impl.c $(LIBS) -lpthread || exit 1; \
	  ANISO_TEST_OUT=$(BUILD)/determinism $(BUILD)/determinism/build$$n || exit 1; done

# make neon: the suite built for AArch64 (NEON) and run under qemu, for correctness only
# (Debian: apt-get install gcc-aarch64-linux-gnu qemu-user). A few minutes.
NEON_CC   ?= aarch64-linux-gnu-gcc
NEON_RUN  ?= qemu-aarch64
NEON_CMD   = $(NEON_CC) $(CSTD) $(OPT) $(WARN) -static
# Debian 12's aarch64-linux-gnu-gcc 12.2 stops with an internal compiler error (in
# vect_transform_reduction) on test_storage.c's compare, with 0.3.0's header too.
NEON_ICE   = -fno-tree-vectorize
.PHONY: neon
neon:
	@command -v $(NEON_CC) >/dev/null && command -v $(NEON_RUN) >/dev/null || { \
	  echo "make neon: needs $(NEON_CC) and $(NEON_RUN) (apt-get install gcc-aarch64-linux-gnu qemu-user)"; exit 1; }
	@mkdir -p $(BUILD)/neon
	@$(NEON_CMD) -I. -c -o $(BUILD)/neon/aniso_impl.o tests/aniso_impl.c
	@for t in $(filter-out test_simd test_left_out,$(TESTS)); do \
	  $(NEON_CMD) $$(test $$t = test_storage && echo $(NEON_ICE)) -I. -o $(BUILD)/neon/$$t tests/$$t.c \
	    $$(case " $(LINKED_TESTS) " in *" $$t "*) echo $(BUILD)/neon/aniso_impl.o;; esac) $(LIBS) || exit 1; done
	@$(NEON_CMD) -I. -c -o $(BUILD)/neon/simd_scalar.o tests/simd_scalar.c
	@$(NEON_CMD) -I. -o $(BUILD)/neon/test_simd tests/test_simd.c $(BUILD)/neon/simd_scalar.o $(LIBS)
	@$(NEON_CMD) -DUNIT_RENDER=render_all -DUNIT_PROBE=probe_all -I. -c -o $(BUILD)/neon/left_out_all.o \
	  tests/left_out_unit.c
	@$(NEON_CMD) -DUNIT_RENDER=render_cheap $(LEFT_OUT_CHEAP) -I. -c -o $(BUILD)/neon/left_out_cheap.o \
	  tests/left_out_unit.c
	@$(NEON_CMD) -DUNIT_RENDER=render_lean -DUNIT_PROBE=probe_lean $(LEFT_OUT_LEAN) -I. -c \
	  -o $(BUILD)/neon/left_out_lean.o tests/left_out_unit.c
	@$(NEON_CMD) -I. -o $(BUILD)/neon/test_left_out tests/test_left_out.c \
	  $(addprefix $(BUILD)/neon/,left_out_all.o left_out_cheap.o left_out_lean.o) $(LIBS)
	@for t in $(TESTS); do printf '#!/bin/sh\nexec $(NEON_RUN) %s "$$@"\n' $(BUILD)/neon/$$t >$(BUILD)/neon/run-$$t; \
	  chmod +x $(BUILD)/neon/run-$$t; done
	@ANISO_TEST_QUICK=1 ANISO_TEST_OUT=$(BUILD)/test-images ANISO_TEST_JOBS=$(NPROC) \
	  sh tests/run.sh $(addprefix $(BUILD)/neon/run-,$(TESTS))

# make valgrind: the gcc configuration of the suite under memcheck, zero errors and
# zero leaks, and the scalar build's test_filters (its spans take the scalar code,
# whose reads of unset values SSE2's lanes hide). ANISO_TEST_QUICK=1 asks the tests
# that read it for a smaller workload.
VALGRIND = valgrind -q --error-exitcode=1 --leak-check=full --errors-for-leak-kinds=definite,indirect
# run.sh takes programs: one small script per test binary runs it under valgrind.
$(BUILD)/valgrind/%: $(BUILD)/gcc/%
	@mkdir -p $(BUILD)/valgrind
	@printf '#!/bin/sh\nexec $(VALGRIND) %s "$$@"\n' $< >$@ && chmod +x $@
$(BUILD)/valgrind/scalar-%: $(BUILD)/scalar/%
	@mkdir -p $(BUILD)/valgrind
	@printf '#!/bin/sh\nexec $(VALGRIND) %s "$$@"\n' $< >$@ && chmod +x $@

valgrind: $(addprefix $(BUILD)/valgrind/,$(TESTS) link_two_units) $(BUILD)/valgrind/scalar-test_filters
	@command -v valgrind >/dev/null || { echo "make valgrind: valgrind is not installed (apt-get install valgrind)"; exit 1; }
	@ANISO_TEST_QUICK=1 ANISO_TEST_OUT=$(BUILD)/test-images ANISO_TEST_JOBS=$(NPROC) sh tests/run.sh $^

# ---- end of hardening ----

# ---- the Cortex-M suite (make embedded; in make test where the tools exist) ----
# tests/embedded/ builds the library for two of QEMU's Cortex-M boards with semihosting and a
# 192 KB RAM limit (link.ld): mps2-an386, a Cortex-M4F (single-precision FPU, as STM32F4), and
# mps2-an500, a Cortex-M7 with a double FPU. Per board: test_embedded (the checks against the
# host's reference values, which gen_ref.c computes in the double scalar build into
# $(EMB_DIR)/ref.h; the instructions-per-pixel table; the stack of a span call) and
# test_doubles (the software double calls of each per-pixel call, every routine of
# tests/embedded/double_routines.h wrapped at link time). Each runs through
# tests/embedded/qemu.sh, which stops a hung program after EMB_TIMEOUT seconds.
# make embedded also prints the code size (arm-none-eabi-size text) of the implementation at
# -Os and -O2 and of a minimal program, and the largest stack frames (-fstack-usage).
comma := ,
EMB_SIZE   ?= arm-none-eabi-size
EMB_NM     ?= arm-none-eabi-nm
EMB_WARN    = -std=c99 -Wall -Wextra -Wpedantic -Wshadow -Werror
EMB_FLAGS   = $(EMB_WARN) -O2
EMB_CPU_m4  = -mcpu=cortex-m4 -mthumb -mfloat-abi=hard -mfpu=fpv4-sp-d16
EMB_CPU_m7  = -mcpu=cortex-m7 -mthumb -mfloat-abi=hard -mfpu=fpv5-d16
EMB_CPU_m7d = $(EMB_CPU_m7) -DANISO_NO_FLOAT_ONLY # the Cortex-M7 on the double per-pixel path
EMB_BOARD_m4 = mps2-an386
EMB_BOARD_m7 = mps2-an500
EMB_BOARD_m7d = mps2-an500
EMB_LINK    = -nostartfiles -T tests/embedded/link.ld --specs=rdimon.specs
EMB_WRAP    = $(addprefix -Wl$(comma)--wrap=,$(shell sed -n 's/^EMB_DOUBLE.\([A-Za-z0-9_]*\),.*/\1/p' tests/embedded/double_routines.h))
EMB_HEADERS = aniso_cache.h tests/test.h $(wildcard tests/embedded/*.h)

$(EMB_DIR)/gen_ref: tests/embedded/gen_ref.c tests/embedded/scene.h aniso_cache.h
	@mkdir -p $(EMB_DIR)
	gcc $(CSTD) $(OPT) $(WARN) -DANISO_NO_SIMD -I. -o $@ $< $(LIBS)
$(EMB_DIR)/ref.h: $(EMB_DIR)/gen_ref
	$< > $@.tmp && mv $@.tmp $@

define emb_rules
$(EMB_DIR)/$(1)/aniso_impl.o: tests/embedded/aniso_impl.c aniso_cache.h
	@mkdir -p $(EMB_DIR)/$(1)
	$(EMB_CC) $(EMB_FLAGS) $(EMB_CPU_$(1)) -fstack-usage -I. -c -o $$@ $$<
$(EMB_DIR)/$(1)/%.o: tests/embedded/%.c $(EMB_HEADERS) $(EMB_DIR)/ref.h
	@mkdir -p $(EMB_DIR)/$(1)
	$(EMB_CC) $(EMB_FLAGS) $(EMB_CPU_$(1)) -DEMB_BOARD='"$(1)"' -I. -I$(EMB_DIR) -c -o $$@ $$<
$(EMB_DIR)/$(1)/test_embedded.elf: $(addprefix $(EMB_DIR)/$(1)/,start.o test_embedded.o aniso_impl.o) tests/embedded/link.ld
	$(EMB_CC) $(EMB_CPU_$(1)) $(EMB_LINK) -o $$@ $$(filter %.o,$$^) -lm
$(EMB_DIR)/$(1)/test_doubles.elf: $(addprefix $(EMB_DIR)/$(1)/,start.o test_doubles.o double_wrap.o aniso_impl.o) \
                                  tests/embedded/link.ld tests/embedded/double_routines.h
	$(EMB_CC) $(EMB_CPU_$(1)) $(EMB_LINK) $(EMB_WRAP) -o $$@ $$(filter %.o,$$^) -lm
$(EMB_DIR)/run-%_$(1): $(EMB_DIR)/$(1)/%.elf tests/embedded/qemu.sh
	@printf '#!/bin/sh\nexec sh tests/embedded/qemu.sh $(EMB_BOARD_$(1)) %s\n' $$< >$$@ && chmod +x $$@
endef
$(foreach b,m4 m7 m7d,$(eval $(call emb_rules,$(b))))

# The size report's builds, Cortex-M4F: the implementation at -Os (-O2 is the suite's), and a
# minimal program at -Os with unused sections dropped and newlib-nano, as a firmware links; each
# with every part (all), NEAREST and BILINEAR alone (cheap), and those with the rest an embedded
# user can leave out too (lean: one cache method in float, no pyramid builder, no clock).
EMB_MIN = -Os -ffunction-sections -fdata-sections
EMB_LEAN = $(LEFT_OUT_CHEAP) -DANISO_NO_CLASSIC -DANISO_NO_ACCELERATED -DANISO_NO_CACHE_ELLIPSE \
           -DANISO_NO_CACHE_NUMERATORS -DANISO_NO_CACHE_NUMERATORS_DENOMINATORS -DANISO_NO_DOUBLE_CACHE \
           -DANISO_NO_PYRAMID -DANISO_NO_CLOCK
EMB_LEFT_all =
EMB_LEFT_cheap = $(LEFT_OUT_CHEAP)
EMB_LEFT_lean = $(EMB_LEAN)
EMB_SIZES = all cheap lean
define emb_size_rules
$(EMB_DIR)/m4/aniso_impl_Os_$(1).o: tests/embedded/aniso_impl.c aniso_cache.h
	@mkdir -p $(EMB_DIR)/m4
	$(EMB_CC) $(EMB_WARN) -Os $(EMB_CPU_m4) $(EMB_LEFT_$(1)) -I. -c -o $$@ $$<
$(EMB_DIR)/m4/aniso_impl_Os_$(1)_g.o: tests/embedded/aniso_impl.c aniso_cache.h
	@mkdir -p $(EMB_DIR)/m4
	$(EMB_CC) $(EMB_WARN) -Os -g $(EMB_CPU_m4) $(EMB_LEFT_$(1)) -I. -c -o $$@ $$<
$(EMB_DIR)/m4/minimal_$(1).elf: tests/embedded/minimal.c tests/embedded/start.c tests/embedded/board.h \
                                tests/embedded/link.ld aniso_cache.h
	@mkdir -p $(EMB_DIR)/m4
	$(EMB_CC) $(EMB_WARN) $(EMB_MIN) $(EMB_CPU_m4) $(EMB_LEFT_$(1)) -I. -Itests/embedded -nostartfiles \
	  -T tests/embedded/link.ld --specs=nano.specs --specs=rdimon.specs -Wl,--gc-sections -o $$@ \
	  tests/embedded/start.c tests/embedded/minimal.c -lm
endef
$(foreach b,$(EMB_SIZES),$(eval $(call emb_size_rules,$(b))))

.PHONY: embedded embedded-sizes
ifeq ($(HAVE_EMB),yes)
embedded-sizes: $(foreach b,$(EMB_SIZES),$(EMB_DIR)/m4/aniso_impl_Os_$(b)_g.o)
	@for b in $(EMB_SIZES); do echo "== $$b: the implementation at -Os, Cortex-M4F, per section and function (bytes)"; \
	   sh tests/embedded/size_table.sh $(EMB_DIR)/m4/aniso_impl_Os_$${b}_g.o $(EMB_NM); done
embedded: $(EMB_TESTS_ALL) $(foreach b,$(EMB_SIZES),$(EMB_DIR)/m4/aniso_impl_Os_$(b).o $(EMB_DIR)/m4/minimal_$(b).elf)
	@fail=0; for t in $(EMB_TESTS_ALL); do echo; echo "== $$t"; $$t || fail=1; done; \
	 for b in $(EMB_SIZES); do sh tests/embedded/qemu.sh $(EMB_BOARD_m4) $(EMB_DIR)/m4/minimal_$$b.elf || fail=1; done; \
	 text() { $(EMB_SIZE) $$1 | awk 'NR == 2 { print $$1 }'; }; \
	 pulled() { $(EMB_NM) -S -t d $$1 | awk '$$4 ~ /^aniso/ { s += $$2 } END { print s + 0 }'; }; echo; \
	 echo "code size, Cortex-M4F (arm-none-eabi-size, text bytes):"; \
	 echo "  the implementation (tests/embedded/aniso_impl.c), -O2: $$(text $(EMB_DIR)/m4/aniso_impl.o)"; \
	 echo "  the implementation at -Os, and a minimal program (tests/embedded/minimal.c: start-up, newlib-nano," \
	      "libm; -Os, --gc-sections) with the library's part of it (its aniso* symbols):"; \
	 for b in $(EMB_SIZES); do \
	   printf '    %-6s %6s; the minimal program %6s, the library %6s\n' $$b: \
	     $$(text $(EMB_DIR)/m4/aniso_impl_Os_$$b.o) $$(text $(EMB_DIR)/m4/minimal_$$b.elf) \
	     $$(pulled $(EMB_DIR)/m4/minimal_$$b.elf); done; \
	 echo "    cheap: $(LEFT_OUT_CHEAP)"; echo "    lean: cheap and $(filter-out $(LEFT_OUT_CHEAP),$(EMB_LEAN))"; \
	 echo "stack, Cortex-M4F -O2: the largest frames (-fstack-usage, bytes; a span call's chain is painted above):"; \
	 sort -t '	' -k2 -n -r $(EMB_DIR)/m4/aniso_impl.su | head -n 6 | sed 's/^.*:\([a-z_0-9.]*\)	\([0-9]*\).*/  \2 \1/'; \
	 [ $$fail -eq 0 ] && echo "make embedded: passed" || { echo "make embedded: FAILED"; exit 1; }
else
embedded embedded-sizes:
	@echo "make embedded: needs $(EMB_CC) and $(EMB_QEMU) (Debian: apt-get install gcc-arm-none-eabi libnewlib-arm-none-eabi qemu-system-arm)"; exit 1
endif
# ---- end of the Cortex-M suite ----

# aniso_cache: make test (the whole suite), make demo, make bench, make fuzz, make valgrind.
# Nothing here needs more than a C compiler and make; clang builds run where clang exists.

CC     ?= cc
CLANG  ?= clang
BUILD  ?= build
WARN    = -Wall -Wextra -Wpedantic -Wconversion -Wsign-conversion -Wshadow -Wdouble-promotion -Werror
CSTD    = -std=c99
CXXSTD  = -x c++ -std=c++11
OPT     = -O2 -g
LIBS    = -lm
SAN     = -fsanitize=address,undefined -fno-sanitize-recover=all -fno-omit-frame-pointer

TESTS   = $(patsubst tests/%.c,%,$(wildcard tests/test_*.c))
HEADERS = aniso_cache.h tests/test.h $(wildcard examples/*.h)

# One folder per configuration of the suite; each builds every tests/test_*.c.
CONFIGS = gcc gxx static asan
HAVE_CLANG := $(shell command -v $(CLANG) >/dev/null 2>&1 && echo yes)
ifeq ($(HAVE_CLANG),yes)
CONFIGS += clang clangxx
endif

CMD_gcc     = gcc $(CSTD) $(OPT) $(WARN)
CMD_gxx     = g++ $(CXXSTD) $(OPT) $(WARN)
CMD_static  = gcc $(CSTD) $(OPT) $(WARN) -DANISO_CACHE_STATIC
CMD_asan    = gcc $(CSTD) -O1 -g $(WARN) $(SAN)
CMD_clang   = $(CLANG) $(CSTD) $(OPT) $(WARN)
CMD_clangxx = $(CLANG) $(CXXSTD) $(OPT) $(WARN)

.PHONY: all test demo bench fuzz valgrind clean
all: test

define config_rules
$(BUILD)/$(1)/%: tests/%.c $(HEADERS)
	@mkdir -p $(BUILD)/$(1)
	$(CMD_$(1)) -I. -o $$@ $$< $(LIBS)
$(BUILD)/$(1)/link_two_units: tests/link_two_units_a.c tests/link_two_units_b.c aniso_cache.h
	@mkdir -p $(BUILD)/$(1)
	$(CMD_$(1)) -I. -c -o $(BUILD)/$(1)/link_a.o tests/link_two_units_a.c
	$(CMD_$(1)) -I. -c -o $(BUILD)/$(1)/link_b.o tests/link_two_units_b.c
	$(subst -x c++,,$(CMD_$(1))) -o $$@ $(BUILD)/$(1)/link_a.o $(BUILD)/$(1)/link_b.o $(LIBS)
endef
$(foreach c,$(CONFIGS),$(eval $(call config_rules,$(c))))

# The two-unit link test needs extern linkage, so the static configuration skips it.
TEST_BINS = $(foreach c,$(CONFIGS),$(addprefix $(BUILD)/$(c)/,$(TESTS))) \
            $(foreach c,$(filter-out static,$(CONFIGS)),$(BUILD)/$(c)/link_two_units)

# Builds every configuration, runs each binary, prints one closing line "N passed, M failed".
test: $(TEST_BINS) $(BUILD)/examples/plane
	@PLANE=$(BUILD)/examples/plane ANISO_TEST_OUT=$(BUILD)/test-images sh tests/run.sh $(TEST_BINS) tests/plane_args.sh tests/readme_code.sh

clean:
	rm -rf $(BUILD)

# ---- examples and demo (make demo) ----
# The examples build with the suite's warnings; plane uses pthreads.
EXAMPLES     = minimal plane corridor animate demo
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
	@echo "demo: the images are in $(DEMO_OUT)/ (comparison.ppm side by side; one PPM per filter)"

.PHONY: examples
# ---- end of examples and demo ----

# ---- benchmarks (make bench) ----
# The coefficient bench is built three ways (no vectorization, as on a small core;
# the portable -O2; native -O3 -march=native) and each is run; the pipeline bench
# runs native; the report compares the builds, judges the targets and draws the
# SVG charts. Everything lands in build/bench/. A few minutes on two cores.
BENCH_DIR      = $(BUILD)/bench
BENCH_CC       = gcc
BENCH_FLAGS    = -std=c99 -g $(WARN) -I.
BENCH_BUILDS   = scalar portable native
BENCH_scalar   = -O2 -fno-tree-vectorize -fno-tree-slp-vectorize -fno-tree-loop-distribute-patterns
BENCH_portable = -O2
BENCH_native   = -O3 -march=native
BENCH_DEPS     = aniso_cache.h bench/bench.h
BENCH_BINS     = $(addprefix $(BENCH_DIR)/coeffs-,$(BENCH_BUILDS)) $(BENCH_DIR)/pipeline $(BENCH_DIR)/report

$(BENCH_DIR)/coeffs-%: bench/bench_coeffs.c $(BENCH_DEPS)
	@mkdir -p $(BENCH_DIR)
	$(BENCH_CC) $(BENCH_FLAGS) $(BENCH_$*) -o $@ $< -lm
$(BENCH_DIR)/pipeline: bench/bench_pipeline.c $(BENCH_DEPS)
	@mkdir -p $(BENCH_DIR)
	$(BENCH_CC) $(BENCH_FLAGS) $(BENCH_native) -pthread -o $@ $< -lm
$(BENCH_DIR)/report: bench/bench_report.c $(BENCH_DEPS)
	@mkdir -p $(BENCH_DIR)
	$(BENCH_CC) $(BENCH_FLAGS) -O2 -o $@ $< -lm

bench: $(BENCH_BINS)
	@echo "date:     $$(date -u '+%Y-%m-%d %H:%M UTC')"; \
	 echo "compiler: $$($(BENCH_CC) --version | head -n 1)"; \
	 echo "cpu:      $$(grep -m 1 'model name' /proc/cpuinfo 2>/dev/null | sed 's/.*: //'), $$(nproc 2>/dev/null) cores"; \
	 echo "load:     $$(cat /proc/loadavg 2>/dev/null)"
	@for b in $(BENCH_BUILDS); do $(BENCH_DIR)/coeffs-$$b $$b $(BENCH_DIR) || exit 1; done
	@$(BENCH_DIR)/pipeline $(BENCH_DIR)
	@$(BENCH_DIR)/report $(BENCH_DIR) $(BENCH_BUILDS)
# ---- end of benchmarks ----

# ---- hardening (make fuzz, make valgrind) ----

# ---- end of hardening ----

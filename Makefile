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

# ---- end of benchmarks ----

# ---- hardening (make fuzz, make valgrind) ----

# ---- end of hardening ----

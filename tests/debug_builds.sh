#!/bin/sh
# A debug build (-O0) of a program that includes the header compiles as warning-free as the
# suite's optimised ones: the default build (run-time dispatch on x86-64), as C and as C++, with
# gcc and (where they exist) clang. An object each, not run (seconds). Prints
# "debug_builds: N passed, M failed" for tests/run.sh.
WARN="-Wall -Wextra -Wpedantic -Wconversion -Wsign-conversion -Wshadow -Wdouble-promotion -Werror"
out=${TMPDIR:-/tmp}/aniso_debug_build.$$.o
passed=0; failed=0
for cc in "gcc -std=c99" "g++ -std=c++11 -x c++" "${CLANG:-clang} -std=c99" "${CLANGXX:-clang++} -std=c++11 -x c++"; do
  set -- $cc
  command -v "$1" >/dev/null 2>&1 || continue
  if $cc -O0 $WARN -I. -c -o "$out" tests/test_core.c 2>/dev/null; then passed=$((passed + 1)); else
    failed=$((failed + 1)); echo "$cc -O0: tests/test_core.c has warnings:"; $cc -O0 $WARN -I. -c -o "$out" tests/test_core.c 2>&1 | head -5; fi
done
rm -f "$out"
echo "debug_builds: $passed passed, $failed failed"
[ $failed -eq 0 ]

#!/bin/sh
# The benches compile as warning-free as the header, with gcc and (where it exists) clang:
# each bench/*.c checked with the suite's warnings, syntax only (seconds). Prints
# "bench_warnings: N passed, M failed" for tests/run.sh.
WARN="-std=c99 -Wall -Wextra -Wpedantic -Wconversion -Wsign-conversion -Wshadow -Wdouble-promotion -Werror"
passed=0; failed=0
for cc in gcc ${CLANG:-clang}; do
  command -v "$cc" >/dev/null 2>&1 || continue
  for f in bench/*.c; do
    case $f in *llvmpipe*) echo "#include <GL/osmesa.h>" | "$cc" -E -x c - >/dev/null 2>&1 || continue;; esac
    if "$cc" $WARN -fsyntax-only -I. "$f" 2>/dev/null; then passed=$((passed + 1)); else
      failed=$((failed + 1)); echo "$cc: $f has warnings:"; "$cc" $WARN -fsyntax-only -I. "$f" 2>&1 | head -5; fi
  done
done
echo "bench_warnings: $passed passed, $failed failed"
[ $failed -eq 0 ]

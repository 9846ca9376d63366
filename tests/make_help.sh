#!/bin/sh
# make help must list every target the Makefile defines (each rule whose name is a plain
# word, such as test, fuzz-merge or neon), each with its line. Prints
# "make_help: N passed, M failed" for tests/run.sh. It also checks that make -n test runs no test.
MAKE=${MAKE:-make}
passed=0; failed=0
help=$($MAKE -s --no-print-directory help) || { echo "make help failed"; echo "make_help: 0 passed, 1 failed"; exit 1; }
for target in $(sed -n 's/^\([a-z][a-z-]*\):\([^=].*\)\{0,1\}$/\1/p' Makefile | sort -u); do
  if echo "$help" | grep -q "^make $target "; then
    passed=$((passed + 1))
  else
    failed=$((failed + 1)); echo "make help does not list '$target'"
  fi
done
[ $passed -ge 10 ] || { failed=$((failed + 1)); echo "make help: only $passed targets found in the Makefile"; }
# A dry run of make test runs no test: no line of a test's summary in what it prints.
if $MAKE -n --no-print-directory test 2>&1 | grep -Eq '^[A-Za-z0-9_]+: [0-9]+ passed, [0-9]+ failed$'; then
  failed=$((failed + 1)); echo "make -n test ran tests"
else
  passed=$((passed + 1))
fi
echo "make_help: $passed passed, $failed failed"
[ $failed -eq 0 ]

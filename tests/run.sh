#!/bin/sh
# Runs each test binary given, adds up their "name: N passed, M failed" lines and
# prints the total as the last line. Exits non-zero if any check or binary failed.
passed=0; failed=0; broken=0
mkdir -p "${ANISO_TEST_OUT:-build/test-images}"
for bin in "$@"; do
  log=$(mktemp)
  "$bin" >"$log" 2>&1; rc=$?
  line=$(grep -E '^[A-Za-z0-9_]+: [0-9]+ passed, [0-9]+ failed$' "$log" | tail -n 1)
  if [ -z "$line" ] || [ $rc -ne 0 ]; then
    cat "$log"
  fi
  if [ -z "$line" ]; then
    echo "$bin: exited $rc without a summary"
    broken=$((broken + 1))
  else
    p=$(echo "$line" | sed -E 's/.*: ([0-9]+) passed, ([0-9]+) failed/\1/')
    f=$(echo "$line" | sed -E 's/.*: ([0-9]+) passed, ([0-9]+) failed/\2/')
    passed=$((passed + p)); failed=$((failed + f))
    [ $rc -ne 0 ] && [ "$f" -eq 0 ] && broken=$((broken + 1))
    echo "$bin: $p passed, $f failed"
  fi
  rm -f "$log"
done
failed=$((failed + broken))
echo "$passed passed, $failed failed"
[ $failed -eq 0 ]

#!/bin/sh
# Runs each test program given, ANISO_TEST_JOBS of them at a time (default 1), adds up their
# "name: N passed, M failed" lines, printed in the order given, and prints the total as the last
# line. Exits non-zero if any check or program failed.
# Each program writes its files into its own folder, ANISO_TEST_OUT/<the name of the program's
# folder> (the same test of two builds, run at once, shares no file); ANISO_TEST_SHARED names
# ANISO_TEST_OUT itself, for what the builds compare across (test_determinism's record).
base=${ANISO_TEST_OUT:-build/test-images}
work=$(mktemp -d) || exit 1
passed=0; failed=0; broken=0
i=0
for bin in "$@"; do
  i=$((i + 1))
  out=$base/$(basename "$(dirname "$bin")")
  mkdir -p "$out" || exit 1
  printf '%s %s %s\n' "$work/$i" "$out" "$bin"
done | ANISO_TEST_SHARED=$base xargs -n 3 -P "${ANISO_TEST_JOBS:-1}" \
  sh -c 'ANISO_TEST_OUT=$1 "$2" >"$0.log" 2>&1; echo $? >"$0.rc"'
i=0
for bin in "$@"; do
  i=$((i + 1))
  log=$work/$i.log
  rc=$(cat "$work/$i.rc" 2>/dev/null || echo 127)
  line=$(grep -E '^[A-Za-z0-9_]+: [0-9]+ passed, [0-9]+ failed$' "$log" 2>/dev/null | tail -n 1)
  if [ -z "$line" ] || [ "$rc" -ne 0 ]; then
    cat "$log" 2>/dev/null
  fi
  if [ -z "$line" ]; then
    echo "$bin: exited $rc without a summary"
    broken=$((broken + 1))
  else
    p=$(echo "$line" | sed -E 's/.*: ([0-9]+) passed, ([0-9]+) failed/\1/')
    f=$(echo "$line" | sed -E 's/.*: ([0-9]+) passed, ([0-9]+) failed/\2/')
    passed=$((passed + p)); failed=$((failed + f))
    [ "$rc" -ne 0 ] && [ "$f" -eq 0 ] && broken=$((broken + 1))
    echo "$bin: $p passed, $f failed"
  fi
done
rm -rf "$work"
failed=$((failed + broken))
echo "$passed passed, $failed failed"
[ $failed -eq 0 ]

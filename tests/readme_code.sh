#!/bin/sh
# README.md shows main() of examples/minimal.c: the two must stay the same, line for line.
# Prints "readme_code: N passed, M failed" for tests/run.sh.
cd "$(dirname "$0")/.." || exit 1
tmp=$(mktemp -d) || exit 1
trap 'rm -rf "$tmp"' EXIT
sed -n '/^int main(/,/^}/p' examples/minimal.c >"$tmp/code"
# The README's C block that starts with "int main(".
awk '/^```c$/ { inblock = 1; n = 0; next } /^```$/ { inblock = 0; next }
     inblock && n == 0 && /^int main\(/ { show = 1 } inblock { n++; if (show) print } !inblock { show = 0 }' \
  README.md >"$tmp/readme"
if [ -s "$tmp/code" ] && cmp -s "$tmp/code" "$tmp/readme"; then
  echo "readme_code: 1 passed, 0 failed"
else
  diff "$tmp/code" "$tmp/readme"
  echo "README.md's code differs from main() in examples/minimal.c"
  echo "readme_code: 0 passed, 1 failed"
  exit 1
fi

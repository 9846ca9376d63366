#!/bin/sh
# The plane renderer's command line: every bad argument and every bad texture file must
# end with a one-line message on stderr and a non-zero exit status (not a crash), and
# the good forms must work; the same for animate's few arguments. Prints
# "plane_args: N passed, M failed" for tests/run.sh.
# Usage: tests/plane_args.sh [path to the plane binary (default build/examples/plane)]
# (animate: $ANIMATE, default the animate next to plane)
PLANE=${1:-${PLANE:-build/examples/plane}}
passed=0; failed=0
tmp=$(mktemp -d) || exit 1
trap 'rm -rf "$tmp"' EXIT

# expect_error ARGS...: non-zero status below 128 (128 and up: killed by a signal)
# and a message that starts with "plane:".
expect_error() {
  "$PLANE" "$@" >"$tmp/out" 2>"$tmp/err"; rc=$?
  if [ $rc -ne 0 ] && [ $rc -lt 128 ] && grep -q '^plane: ' "$tmp/err"; then
    passed=$((passed + 1))
  else
    failed=$((failed + 1))
    echo "plane $*: expected an error message and a non-zero exit, got status $rc:"
    cat "$tmp/err"
  fi
}

# expect_message TEXT ARGS...: an error (as above) whose message contains TEXT.
expect_message() {
  text=$1; shift
  "$PLANE" "$@" >"$tmp/out" 2>"$tmp/err"; rc=$?
  if [ $rc -ne 0 ] && [ $rc -lt 128 ] && grep -q '^plane: ' "$tmp/err" && grep -qF -- "$text" "$tmp/err"; then
    passed=$((passed + 1))
  else
    failed=$((failed + 1))
    echo "plane $*: expected an error saying '$text', got status $rc:"
    cat "$tmp/err"
  fi
}

expect_ok() {
  "$PLANE" "$@" >"$tmp/out" 2>"$tmp/err"; rc=$?
  if [ $rc -eq 0 ] && [ ! -s "$tmp/err" ]; then
    passed=$((passed + 1))
  else
    failed=$((failed + 1))
    echo "plane $*: expected success, got status $rc:"
    cat "$tmp/err"
  fi
}

out="$tmp/o.ppm"
small="-s 16x9 -o $out"

# Options and their values.
expect_error --bogus
expect_error -x 3
expect_error stray
expect_error --sizes=16x9
for v in 0x0 0x9 16x0 -5x5 16 16x x9 16x9x 16x9junk abcx9 16xabc 99999x9 16385x1 1x16385 '' ' 16x9' 99999999999999999999x9; do
  expect_error -s "$v" -o "$out"
done
expect_error -s
expect_error $small -f
expect_error $small -f sharp
expect_error $small -f ''
expect_error $small -m fastest
expect_error $small -p half
for v in 0 0.5 -1 65 1e999 nan inf abc '' 4x; do expect_error $small -a "$v"; done
for v in 0 65 -1 2.5 abc '' 99999999999999999999 +2; do expect_error $small -j "$v"; done
for v in nan 1000 -1e9 deg; do expect_error $small -r "$v"; done
expect_error $small -o ''
expect_error $small -t ''
expect_error -s 16x9 -o "$tmp/no/such/dir/o.ppm"

# Texture files that are missing, unreadable or malformed: the system's reason where
# there is one; a device that never ends is judged by its first bytes.
expect_message 'No such file or directory' $small -t "$tmp/missing.ppm"
expect_message 'Is a directory' $small -t "$tmp"
expect_message 'not a PPM' $small -t /dev/zero
printf 'P6\n2' >"$tmp/cut.ppm";                          expect_message 'truncated header' $small -t "$tmp/cut.ppm"
printf 'P6\n2 2 25' >"$tmp/cut2.ppm";                    expect_message 'truncated header' $small -t "$tmp/cut2.ppm"
: >"$tmp/empty.ppm";                                   expect_error $small -t "$tmp/empty.ppm"
printf 'GIF89a\001\000\001\000' >"$tmp/gif.ppm";        expect_error $small -t "$tmp/gif.ppm"
printf 'P4\n1 1\n\000' >"$tmp/p4.ppm";                   expect_error $small -t "$tmp/p4.ppm"
printf 'P6\n2 2\n255\n\001\002\003' >"$tmp/short.ppm";   expect_error $small -t "$tmp/short.ppm"
printf 'P6\n2 2 255\n' >"$tmp/noraster.ppm";             expect_error $small -t "$tmp/noraster.ppm"
printf 'P6\n0 2\n255\n' >"$tmp/zero.ppm";                expect_error $small -t "$tmp/zero.ppm"
printf 'P6\n2 0\n255\n' >"$tmp/zero2.ppm";               expect_error $small -t "$tmp/zero2.ppm"
printf 'P6\n100000 100000\n255\n' >"$tmp/huge.ppm";      expect_error $small -t "$tmp/huge.ppm"
printf 'P6\n16384 16384\n255\n' >"$tmp/big.ppm";         expect_message 'PPM_MAX_PIXELS' $small -t "$tmp/big.ppm"
printf 'P6\n8000 8000\n255\n\001' >"$tmp/bigshort.ppm";  expect_error $small -t "$tmp/bigshort.ppm"
printf 'P6\n1 1\n0\n\000\000\000' >"$tmp/max0.ppm";      expect_error $small -t "$tmp/max0.ppm"
printf 'P6\n1 1\n65536\n\000\000\000\000\000\000' >"$tmp/max65536.ppm"; expect_error $small -t "$tmp/max65536.ppm"
printf 'P6\n1 1\n-1\n\000\000\000' >"$tmp/maxneg.ppm";   expect_error $small -t "$tmp/maxneg.ppm"
printf 'P3\n1 1\n255\n1 2 300\n' >"$tmp/sample.ppm";     expect_error $small -t "$tmp/sample.ppm"
printf 'P6 1 1 255x\001\002\003' >"$tmp/nosep.ppm";      expect_error $small -t "$tmp/nosep.ppm"

# What must work: help, defaults on a small frame, every filter, method and precision,
# '=' values, threads, 16-bit and plain textures.
"$PLANE" --help >"$tmp/help" 2>&1 && grep -q '^usage: plane' "$tmp/help" && passed=$((passed + 1)) || {
  failed=$((failed + 1)); echo "plane --help: expected usage and status 0"; }
expect_ok $small
for f in nearest bilinear trilinear anisotropic ewa EWA Bilinear; do expect_ok $small -f $f; done
expect_ok $small -m SEPARABLE -p DOUBLE
expect_ok $small -r 1e-320
expect_ok $small -r -4.9e-324
for m in classic accelerated ellipse numerators numerators-denominators separable; do
  expect_ok $small -m $m -p double
done
expect_ok --size=24x12 --output="$out" --filter=ewa --max-aniso=4 --threads=3 --angle=-10
printf 'P6\n2 2\n65535\n\377\377\000\000\000\000\000\000\000\000\377\377\200\000\200\000\200\000\000\000\000\000\000\000' >"$tmp/deep.ppm"
expect_ok $small -t "$tmp/deep.ppm"
printf 'P3\n# a comment\n2 1\n255\n255 0 0 0 0 255\n' >"$tmp/plain.ppm"
expect_ok $small -t "$tmp/plain.ppm" -t grid
expect_ok $small -t "$tmp/plain.ppm"
# Reading stops at the declared raster: an endless stream after a whole image is fine.
{ printf 'P6\n1 1\n255\n\001\002\003'; cat /dev/zero 2>/dev/null; } | "$PLANE" $small -t /dev/stdin >"$tmp/out" 2>"$tmp/err" &&
  [ ! -s "$tmp/err" ] && passed=$((passed + 1)) || {
  failed=$((failed + 1)); echo "plane -t /dev/stdin (an image, then endless zeros): expected success:"; cat "$tmp/err"; }

# animate (built next to plane): documented arguments, frames into a folder of their own.
ANIMATE=${ANIMATE:-$(dirname "$PLANE")/animate}
case $ANIMATE in /*) ;; *) ANIMATE=$(pwd)/$ANIMATE ;; esac
expect_animate() { # expect_animate STATUS(0 or error) ARGS...
  want=$1; shift
  (cd "$tmp/cwd" && "$ANIMATE" "$@") >"$tmp/out" 2>"$tmp/err"; rc=$?
  if { [ "$want" = 0 ] && [ $rc -eq 0 ]; } || { [ "$want" = error ] && [ $rc -ne 0 ] && [ $rc -lt 128 ] && grep -q '^animate: ' "$tmp/err"; }; then
    passed=$((passed + 1))
  else
    failed=$((failed + 1)); echo "animate $*: expected $want, got status $rc:"; cat "$tmp/err"
  fi
}
mkdir -p "$tmp/cwd"
expect_animate 0 --help
grep -q '^usage: animate' "$tmp/out" && grep -q 'FRAMES' "$tmp/out" && passed=$((passed + 1)) || {
  failed=$((failed + 1)); echo "animate --help: no usage text"; }
for v in 0 1001 abc 2x '' -3; do expect_animate error "$tmp/frames" "$v"; done
expect_animate error --bogus
expect_animate error "$tmp/frames" 1 extra
: >"$tmp/file"; expect_animate error "$tmp/file/frames" 1 # a folder inside a file
expect_animate 0 "$tmp/frames" 1
[ -s "$tmp/frames/frame_003.ppm" ] && [ ! -e "$tmp/frames/frame_004.ppm" ] && passed=$((passed + 1)) || {
  failed=$((failed + 1)); echo "animate FOLDER 1: expected frames 000..003 in FOLDER"; }
expect_animate 0 # the default: build/animate, not the current folder
[ -s "$tmp/cwd/build/animate/frame_023.ppm" ] && [ ! -e "$tmp/cwd/frame_000.ppm" ] && passed=$((passed + 1)) || {
  failed=$((failed + 1)); echo "animate: expected its default frames in build/animate, not in the current folder"; }

echo "plane_args: $passed passed, $failed failed"
[ $failed -eq 0 ]

#!/bin/sh
# Writes docs/BENCHMARKS.md (to stdout) from what make bench left in $1 (build/bench):
# every table as the bench programs wrote it, under the date, machine and compiler of
# this run. Nothing here is typed by hand.
dir=${1:-build/bench}
cat <<HEAD
# aniso_cache benchmarks

Written by \`make bench\` ($(date -u '+%Y-%m-%d %H:%M UTC')); do not edit: run it again.

- cpu: $(grep -m 1 'model name' /proc/cpuinfo 2>/dev/null | sed 's/.*: //'), $(nproc 2>/dev/null) cores
- compiler: $(${CC:-gcc} --version | head -n 1)
- scene of every pipeline figure: a receding ground plane (bench/bench.h), 1024 x 1024
  RGBA8 texture (16-bit storage), float ANISO_CACHE_SEPARABLE cache, max anisotropy 8;
  times are medians of interleaved rounds. The rolled scene is the same camera rolled
  0.3 radians about its axis (\`bench_scene_map\`): its horizon is tilted and its rows
  are not at one depth (the map's g != 0), where the bench scene's rows each are.
- texels read are not counted (the library has no counter): bench/bench.h
  (\`bench_estimate_texels\`) estimates them from each drawn pixel's ellipse by each
  filter's stated rule, one model for both scenes: nearest 1, bilinear 4, trilinear 8
  (4 where it reads one level), anisotropic its probes times 8 or 4, EWA the texel
  centres in the clamped ellipse (its area in the read level's texels, with Heckbert's
  unit term) on each level it reads, EWA_FAST its probes times 8 or 4; a degenerate
  footprint reads the 1 x 1 level. Per-texel figures are that model's: good for
  comparing the scenes, not a count.

HEAD
if [ -n "$BENCH_TABLE" ]; then
  printf -- '- builds (the Makefile'"'"'s BENCH_BUILDS, gcc; the coefficient bench and the pipeline in each):\n'
  echo "$BENCH_TABLE" | tr ';' '\n' | sed -n 's/^ *\([^:]*\):\(.*\)$/  - `\1`: `\2`/p'
  printf -- '  - `dispatched-PATH` (avx2, sse2 on an AVX-512 machine): the dispatched build capped at run time at\n'
  printf '    that path (`aniso_simd_cap`), as a processor without AVX-512 (or without AVX2) runs it\n'
fi
printf '\n## The pipeline in each build (bench/bench_builds.c: builds.md)\n\n'
printf 'ms: median frame; each column'"'"'s time over the native build'"'"'s beside.\n\n'
cat "$dir/builds.md"
printf '\n## Coefficients and pipeline (bench/bench_coeffs.c, bench/bench_pipeline.c, bench/bench_report.c: summary.md)\n\n'
cat "$dir/summary.md"
printf '\n## Targets (bench/bench_report.c: targets.txt; bench/bench_builds.c: builds_targets.txt)\n\n```\n'
cat "$dir/targets.txt"
[ -f "$dir/builds_targets.txt" ] && cat "$dir/builds_targets.txt"
printf '```\n'
if [ -f "$dir/outputs.md" ]; then
  printf '\n## Each output kind, 1280x720, one thread (bench/bench_builds.c: outputs.md)\n\n'
  printf 'Every filter into floats (`aniso_shade_span`), sRGB bytes and linear bytes (`aniso_shade_span_rgba8`)\n'
  printf 'and RGB565 with sRGB (`aniso_shade_span_rgb565`): ms, median, and in brackets over the float frame of\n'
  printf 'the same filter and column.\n\n'
  cat "$dir/outputs.md"
fi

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
  times are medians of interleaved rounds.

## The pipeline in four builds (bench/bench_builds.c: builds.md)

HEAD
cat "$dir/builds.md"
printf '\n## Coefficients and pipeline (bench/bench_coeffs.c, bench/bench_pipeline.c, bench/bench_report.c: summary.md)\n\n'
cat "$dir/summary.md"
printf '\n## Targets (bench/bench_report.c: targets.txt)\n\n```\n'
cat "$dir/targets.txt"
printf '```\n'

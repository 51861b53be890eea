#!/usr/bin/env bash
# Runs every benchmark program the build produced (build/bench/*/bench_*) and keeps their output
# in build/bench-results/. Figures, not pass/fail; the reports in docs/ quote them.
set -u
source "$(dirname "${BASH_SOURCE[0]}")/lib.sh"
out=$LECOSIM_BUILD/bench-results
mkdir -p "$out"
found=0
for exe in "$LECOSIM_BUILD"/bench/*/bench_*; do
  [ -x "$exe" ] || continue
  found=1
  name=$(basename "$exe")
  say "benchmark $name"
  "$exe" "$@" | tee "$out/$name.txt" || die "$name failed"
done
[ $found -eq 1 ] || die "no benchmark programs in $LECOSIM_BUILD/bench (is libbenchmark-dev installed?)"
say "results in $out"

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
  if [ "$name" = bench_resting_bed ]; then  # needs a LIGGGHTS data file: docs/collision.md, section 7
    say "skipping $name (run it by hand on a data file: $exe FILE.data --compare)"
    continue
  fi
  say "benchmark $name"
  if [ "$name" = bench_collision ]; then  # JSON and the machine's latency as well, for the figures below
    "$exe" --latency | tee "$out/${name}_latency.txt" || die "$name --latency failed"
    "$exe" --benchmark_out="$out/$name.json" --benchmark_out_format=json "$@" | tee "$out/$name.txt" \
      || die "$name failed"
  else
    "$exe" "$@" | tee "$out/$name.txt" || die "$name failed"
  fi
done
if [ -s "$out/bench_collision.json" ]; then
  "$(lecosim_python)" "$LECOSIM_ROOT/bench/collision/plot_scaling.py" "$out/bench_collision.json" \
    -o "$out/collision_scaling.png" --latency "$out/bench_collision_latency.txt" \
    || die "plot_scaling.py failed on $out/bench_collision.json"
fi
[ $found -eq 1 ] || die "no benchmark programs in $LECOSIM_BUILD/bench (is libbenchmark-dev installed?)"
say "results in $out"

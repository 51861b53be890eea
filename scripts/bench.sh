#!/usr/bin/env bash
# Runs every benchmark program the build produced (build/bench/*/bench_*) and keeps their output
# in build/bench-results/, then the coupled 3D column in its short windows
# (bench/bed/run_bed_benchmark --strategy 3D --short: that the benchmark runs, a minute or two;
# the published figures take the long command of bench/bed/README.md). Figures, not pass/fail;
# the reports in docs/ quote them. Arguments go to the Google Benchmark programs.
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
# The coupled column needs the solver and LIGGGHTS (./lecosim bench builds the benchmark programs).
say "building the solver for the coupled benchmark (target lecosim-run)"
cmake --build "$LECOSIM_BUILD" -j "${LECOSIM_JOBS:-$(nproc 2>/dev/null || echo 2)}" --target lecosim-run \
  || die "could not build lecosim-run for bench/bed/run_bed_benchmark"
say "benchmark the 3D column, short windows (bench/bed/run_bed_benchmark --strategy 3D --short)"
"$LECOSIM_ROOT/bench/bed/run_bed_benchmark" --strategy 3D --short --out "$out/bed-3d-short" \
  | tee "$out/bed-3d-short.txt"
[ "${PIPESTATUS[0]}" -eq 0 ] || die "bench/bed/run_bed_benchmark --strategy 3D --short failed (see $out/bed-3d-short/)"
say "results in $out"

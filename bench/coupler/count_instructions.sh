#!/usr/bin/env bash
# Instructions per particle of one row of bench_coupler_exchange, counted by callgrind (repeatable
# whatever the machine's load): count_instructions.sh ROW N [REPEATS] [BUILD_DIR]
# e.g. bench/coupler/count_instructions.sh Exchange2D_Paper 100000 3
set -eu
row=${1:?row, e.g. Exchange2D_Paper}; n=${2:?particle count}; repeats=${3:-3}
build=${4:-${LECOSIM_BUILD:-$(cd "$(dirname "$0")/../.." && pwd)/build}}
exe=$build/bench/coupler/bench_coupler_exchange
out=$(mktemp /tmp/callgrind.XXXXXX)
valgrind --tool=callgrind --instr-atstart=no --callgrind-out-file="$out" \
  "$exe" --instructions "$row" "$n" "$repeats" >/dev/null 2>&1
total=$(sed -n 's/^totals: *//p' "$out" | tail -1)
awk -v t="$total" -v n="$n" -v r="$repeats" -v row="$row" -v f="$out" \
  'BEGIN { printf "%s N=%d: %.1f instructions per particle (%d exchanges; %s)\n", row, n, t / (n * r), r, f }'

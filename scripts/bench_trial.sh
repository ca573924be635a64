#!/usr/bin/env bash
# A trial end to end as two processes (simulate --no-figures, then calibrate --no-figures)
# against its compute in memory (bench_trial's BM_TrialInMemory), measured in one run, and
# the ratio (docs/performance.md "A trial end to end"). Needs a release build.
set -euo pipefail
cd "$(dirname "$0")/.."
bin=build/release/app/gyrorig
bench=build/release/bench/bench_trial
runs="${1:-10}"
dir="$(mktemp -d)"
trap 'rm -rf "$dir"' EXIT
times=()
for _ in $(seq "$runs"); do
  rm -rf "$dir/trial"
  start=$(date +%s%N)
  "$bin" simulate --no-figures --out "$dir/trial" >/dev/null
  "$bin" calibrate "$dir/trial" --no-figures -q >/dev/null
  end=$(date +%s%N)
  times+=($(((end - start) / 1000000)))
done
process_ms=$(printf '%s\n' "${times[@]}" | sort -n | awk '{a[NR]=$1} END {print a[int((NR+1)/2)]}')
compute_ms=$("$bench" --benchmark_filter=BM_TrialInMemory --benchmark_repetitions=5 \
               --benchmark_report_aggregates_only=true --benchmark_format=csv 2>/dev/null |
             awk -F, '/_median"/ {printf "%.0f", $3}')
echo "two processes, median of $runs: ${process_ms} ms; compute in memory, median of 5: ${compute_ms} ms"
awk -v p="$process_ms" -v c="$compute_ms" 'BEGIN {printf "ratio: %.2f (target at most 1.5)\n", p / c}'

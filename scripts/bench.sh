#!/usr/bin/env bash
# Builds the release preset and runs every benchmark in bench/ (docs/performance.md records
# what they measured). Extra arguments go to each benchmark, e.g.
#   bash scripts/bench.sh --benchmark_repetitions=3 --benchmark_report_aggregates_only=true
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/setup.sh
cmake --preset release >/dev/null
cmake --build --preset release -j "$(nproc)"
for b in build/release/bench/bench_*; do
  [ -x "$b" ] || continue
  echo "== $(basename "$b")"
  "$b" "$@"
done

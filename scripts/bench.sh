#!/usr/bin/env bash
# Builds the release preset, runs every benchmark in bench/ and a few whole-process runs, then
# prints each of issue 23's figures beside its target, as ratios of figures measured in this
# same run where a peer exists (scripts/bench_table.py; docs/performance.md records what they
# measured and on which machine). Extra arguments go to each benchmark, e.g.
#   bash scripts/bench.sh --benchmark_repetitions=3 --benchmark_report_aggregates_only=true
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/setup.sh all
cmake --preset release >/dev/null
cmake --build --preset release -j "$(nproc)"
bin=build/release/app/gyrorig
results="$(mktemp -d)"
trap 'rm -rf "$results"' EXIT
for b in build/release/bench/bench_*; do
  [ -x "$b" ] || continue
  echo "== $(basename "$b")"
  "$b" --benchmark_out="$results/$(basename "$b").json" --benchmark_out_format=json "$@"
done

# Wall milliseconds of one command, its output discarded; a failing command fails the script.
wall_ms() {
  local start end
  start=$(date +%s%N)
  "$@" >/dev/null
  end=$(date +%s%N)
  echo $(((end - start) / 1000000))
}

echo "== whole processes"
# The 80-case sensor-only sweep with its figures and report, on every core.
echo "sweep_ms $(wall_ms "$bin" sweep bench/sensor_sweep_80.yaml --out "$results/sweep")" \
  >>"$results/process.txt"
echo "sweep_cases $(($(wc -l <"$results/sweep/results.csv") - 1))" >>"$results/process.txt"
# 300 frames at 640x480 (the default render: 10 s at 30 fps), the simulation included.
echo "render_ms $(wall_ms "$bin" render --out "$results/render")" >>"$results/process.txt"
echo "render_frames $(find "$results/render/frames" -name 'frame_*.png' | wc -l)" \
  >>"$results/process.txt"
# Issue 21's campaign: 6 mountings x 20 steps x 3 repeats, simulated, calibrated and certified.
echo "campaign_ms $(wall_ms "$bin" campaign scenes/campaigns/rate_table_idg300.yaml \
  --out "$results/campaign")" >>"$results/process.txt"
# A trial as a user runs it: simulate, then calibrate, numbers only; the median of 5, as a
# third of a second is within one other process's reach on a shared machine.
for _ in 1 2 3 4 5; do
  rm -rf "$results/trial"
  wall_ms bash -c "'$bin' simulate --no-figures --out '$results/trial' &&
                   '$bin' calibrate '$results/trial' --no-figures -q"
done | sort -n | sed -n 3p | sed 's/^/trial_ms /' >>"$results/process.txt"
# Its peer, a numpy/scipy script of the same trial, where the repository has one and this
# python3 can run it; otherwise bench_table.py says which of the two is missing.
# Debian's interpreter, where setup.sh installed python3-numpy, python3-scipy and python3-yaml
# (a python3 earlier on PATH, a virtualenv's or pyenv's, may have none of them).
scipy_script=bench/trial_scipy.py
py=/usr/bin/python3
[ -x "$py" ] || py=python3
if [ -f "$scipy_script" ] && "$py" -c "import numpy, scipy, yaml" 2>/dev/null; then
  echo "scipy_ms $(wall_ms "$py" "$scipy_script" --out "$results/scipy")" >>"$results/process.txt"
elif [ -f "$scipy_script" ]; then
  echo "scipy_missing $py cannot import numpy, scipy and yaml (Debian's python3-numpy, python3-scipy, python3-yaml)" \
    >>"$results/process.txt"
else
  echo "scipy_missing the repository has no scipy script of the trial ($scipy_script)" \
    >>"$results/process.txt"
fi
cat "$results/process.txt"
echo
python3 scripts/bench_table.py "$results"

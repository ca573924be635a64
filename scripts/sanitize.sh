#!/usr/bin/env bash
# The sanitizer run of CI (docs/reliability.md, "Sanitizers"): the debug preset (-O0,
# AddressSanitizer + UBSan, UBSan not recovering) builds only the unit tests of core, sensors,
# calib, scene, io and batch (the journals' file written from several threads) and the
# pipeline's, and runs them and one short trial end to end. Any
# report (an out-of-bounds access, a use after free, a leak, undefined behaviour) aborts its
# test program, so this script fails. The slow statistical tests (Monte Carlo over hundreds of
# seeds) stay with the release suite: under ASan at -O0 they alone would take minutes.
set -euo pipefail
cd "$(dirname "$0")/.."
root="$PWD"
jobs="$(nproc)"
targets=(core_tests sensors_tests calib_tests scene_tests io_tests batch_tests pipeline_tests)
# -g1: line tables are enough for the sanitizers' stack traces, and build 10-20 % faster.
cmake --preset debug -DCMAKE_CXX_FLAGS_DEBUG=-g1 >/dev/null
cmake --build --preset debug -j "$jobs" --target "${targets[@]}"

export ASAN_OPTIONS="halt_on_error=1:abort_on_error=1:detect_leaks=1:strict_string_checks=1"
export UBSAN_OPTIONS="halt_on_error=1:print_stacktrace=1"
export LSAN_OPTIONS="suppressions=$root/tests/lsan.supp:print_suppressions=0"
# Each program with what it skips: the Monte Carlo suites (100 to 200 seeds, 300 camera trials;
# the budget's one-source checks took calib_tests from 12 to 17 minutes when their zero-rate
# runs were added) and
# the optical tracker's tests on 320 x 240 synthetic frames (each 1 to 3 minutes under ASan at
# -O0, nearly all of it in the test's own supersampled drawing; the tracker itself runs under
# the sanitizers in SaysWhichMarkerIsMissing and RejectsBadInput); of the pipeline one trial
# only (30 s of swing from the paper scene, simulated fresh and shared across two threads).
declare -A filter=(
  [core_tests]="*"
  [sensors_tests]="*"
  [calib_tests]="-CalibrateMonteCarlo.*:OutputFilterMonteCarlo.*:ZeroRateScaleMonteCarlo.*:UncertaintyBudgetMonteCarlo.*:CameraReference.IntervalCovers*:OpticalTracker.AngleAndCentroids*:OpticalTracker.IgnoresOtherHues*:OpticalTracker.RefusesAPartlyHidden*"
  [scene_tests]="*"
  [io_tests]="*"
  [batch_tests]="*"
  [pipeline_tests]="RunTrial.SharedPhysicsAndThreadsGiveTheSameNumbers"
)
logs="$root/build/debug/sanitize-logs"
mkdir -p "$logs"
run() {
  local t=$1 start
  start=$(date +%s)
  if ! "$root/build/debug/tests/$t" --gtest_filter="${filter[$t]}" --gtest_brief=1 \
      >"$logs/$t.log" 2>&1; then
    tail -n 60 "$logs/$t.log" >&2
    echo "sanitize: $t failed (a test, or a sanitizer report above)" >&2
    return 1
  fi
  echo "sanitize: $t: $(grep -oE '[0-9]+ tests? from [0-9]+ test suites? ran' "$logs/$t.log" |
    head -1), $(($(date +%s) - start)) s, no report"
}
# calib_tests, the longest, on one core; the rest one after another on the other.
run calib_tests &
calib=$!
status=0
for t in core_tests sensors_tests scene_tests io_tests batch_tests pipeline_tests; do run "$t" || status=1; done
wait "$calib" || status=1
exit $status

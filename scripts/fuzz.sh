#!/usr/bin/env bash
# Builds the libFuzzer harnesses of fuzz/ with clang in build/fuzz and runs each one.
#   scripts/fuzz.sh                       the CI run: 2000 inputs each from the committed seed
#                                         corpus, fixed seed, a few seconds in all
#   scripts/fuzz.sh SECONDS [HARNESS...]  fuzz each (default: all) for SECONDS or to its first
#                                         bug; new inputs go to build/fuzz/corpus/HARNESS,
#                                         this run's bug inputs to build/fuzz/artifacts/HARNESS
# Logs: build/fuzz/logs/HARNESS.log. Exit status is non-zero if any harness found a crash, a
# hang, a leak or an allocation over the limit (fuzz/README.md says what counts as a bug).
set -euo pipefail
cd "$(dirname "$0")/.."
root="$PWD"
build="$root/build/fuzz"
seconds="${1:-}"
shift || true

launcher=()
if command -v ccache >/dev/null; then launcher=(-DCMAKE_CXX_COMPILER_LAUNCHER=ccache); fi
# Warnings are the release build's job (GYRORIG_WERROR there); here clang's own would only
# stop the fuzzing of code that g++ builds cleanly.
# -O1 and line tables: what libFuzzer's documentation suggests, and half the compile time of -O2
# -g in CI; assertions stay on (no NDEBUG), so Eigen's index checks guard the fuzzing too.
CC=clang-14 CXX=clang++-14 cmake -S "$root" -B "$build" -DCMAKE_BUILD_TYPE=Fuzz \
  -DCMAKE_CXX_FLAGS_FUZZ="-O1 -gline-tables-only" \
  -DGYRORIG_FUZZ=ON -DGYRORIG_WERROR=OFF -DGYRORIG_BUILD_TESTS=OFF -DGYRORIG_BUILD_BENCH=OFF \
  -DGYRORIG_BUILD_EXAMPLES=OFF "${launcher[@]}" >/dev/null
cmake --build "$build" --target fuzzers -j "$(nproc)"

harnesses=("$@")
if [ ${#harnesses[@]} -eq 0 ]; then
  for d in "$root"/fuzz/corpus/*/; do harnesses+=("$(basename "$d")"); done
fi

# A hang is an input taking over 5 s; a parse of a few KB needs no allocation of 512 MB.
limits=(-timeout=5 -rss_limit_mb=2048 -malloc_limit_mb=512 -max_len=16384
        -dict="$root/fuzz/numbers.dict")
export ASAN_OPTIONS="abort_on_error=1:detect_leaks=1:allocator_may_return_null=0"
export UBSAN_OPTIONS="halt_on_error=1:print_stacktrace=1"
export LSAN_OPTIONS="suppressions=$root/tests/lsan.supp:print_suppressions=0"
# The harnesses' scratch files (fuzz/fuzz_input.hpp) stay in the build folder.
export TMPDIR="$build/tmp"
mkdir -p "$TMPDIR" "$build/logs"

status=0
for h in "${harnesses[@]}"; do
  bin="$build/fuzz/fuzz_$h"
  seeds="$root/fuzz/corpus/$h"
  [ -x "$bin" ] && [ -d "$seeds" ] || { echo "fuzz: no harness or corpus for '$h'" >&2; exit 1; }
  rm -rf "$build/artifacts/$h" && mkdir -p "$build/artifacts/$h"  # this run's findings only
  log="$build/logs/$h.log"
  if [ -z "$seconds" ]; then
    # libFuzzer adds what it finds to its first folder: a scratch one, never the seeds.
    rm -rf "$build/ci_corpus/$h" && mkdir -p "$build/ci_corpus/$h"
    args=(-runs=2000 -seed=1 "$build/ci_corpus/$h" "$seeds")
  else
    mkdir -p "$build/corpus/$h"
    # One process, stopping at the first bug (fix it and fuzz again): fork mode (-fork=1
    # -ignore_crashes=1) goes on after a crash, but ran at a fraction of the speed here.
    args=(-max_total_time="$seconds" "$build/corpus/$h" "$seeds")
  fi
  start=$(date +%s)
  rc=0
  "$bin" "${limits[@]}" -artifact_prefix="$build/artifacts/$h/" "${args[@]}" >"$log" 2>&1 || rc=$?
  found=$(find "$build/artifacts/$h" -type f | wc -l)
  if [ $rc -ne 0 ] || [ "$found" -gt 0 ]; then
    tail -n 30 "$log" >&2
    echo "fuzz: $h: $found bug input(s) in $build/artifacts/$h/ (log: $log)" >&2
    status=1
  fi
  # The last status line's count (#N) is the number of inputs run.
  runs=$(grep -oE '^#[0-9]+' "$log" | tail -n 1 | tr -d '#')
  echo "fuzz: $h: ${runs:-?} inputs in $(( $(date +%s) - start )) s, $found bug input(s)"
done
exit $status

#!/usr/bin/env bash
# One hand-made mutation (docs/reliability.md, "Mutation testing"): applies a sed expression
# to one line of a source file, rebuilds the test program (in build/mutate), runs it, and
# says which tests caught the mutation, or that it survived. The file is restored whatever
# happens (the trap), so a mutation is never left behind, let alone committed.
#   scripts/mutate.sh FILE LINE SED_EXPR [TESTS [GTEST_FILTER]]
#   e.g. scripts/mutate.sh calib/src/verdict.cpp 52 's/ \&\& hi <= band_hi//'
# TESTS is the test program (default calib_tests); GTEST_FILTER narrows what runs (default:
# everything but the 200-seed Monte Carlo, which is run on its own when a mutation survives).
# It builds in build/mutate (release flags, ccache when present), so build/release is left as
# it was and can be used meanwhile.
# Exit status: 0 caught, 1 survived, 2 the mutation did not apply or did not compile.
set -euo pipefail
cd "$(dirname "$0")/.."
file=$1 line=$2 expr=$3 tests=${4:-calib_tests} filter=${5:--CalibrateMonteCarlo.*}
backup=$(mktemp)
cp -p "$file" "$backup"
# Restored with a new time stamp (not cp -p), so every build recompiles the original.
trap 'cp "$backup" "$file"; rm -f "$backup"' EXIT
trap 'exit 3' INT TERM HUP PIPE  # a signal exits through the EXIT trap too
sed -i "${line}${expr}" "$file"
if cmp -s "$file" "$backup"; then
  echo "mutate: '$expr' changes nothing on $file:$line" >&2
  exit 2
fi
before=$(sed -n "${line}p" "$backup" | sed 's/^ *//')
after=$(sed -n "${line}p" "$file" | sed 's/^ *//')
echo "mutate: $file:$line: $before  ->  $after"
build=build/mutate
log=$(mktemp)
launcher=()
if command -v ccache >/dev/null; then launcher=(-DCMAKE_CXX_COMPILER_LAUNCHER=ccache); fi
if ! { cmake --preset release -B "$build" "${launcher[@]}" &&
       cmake --build "$build" --target "$tests" -j 2; } >"$log" 2>&1; then
  grep -m 3 'error' "$log" >&2 || true
  echo "mutate: does not compile" >&2
  rm -f "$log"
  exit 2
fi
rm -f "$log"
# A mutation that makes a loop endless is caught by the timeout.
out=$(timeout 600 "$build/tests/$tests" --gtest_filter="$filter" --gtest_brief=1 2>&1) && rc=0 || rc=$?
failed=$(grep -oE '^\[  FAILED  \] [A-Za-z0-9_]+\.[A-Za-z0-9_/]+' <<<"$out" | sed 's/.*\] //' | sort -u)
if [ $rc -ne 0 ]; then
  echo "mutate: caught (exit $rc) by: ${failed:-a crash or timeout}" | tr '\n' ' '
  echo
  exit 0
fi
echo "mutate: SURVIVED"
exit 1

#!/usr/bin/env bash
# Sets up (installs every missing Debian package: `setup.sh all`, the main job's set and the
# test and benchmark tools), builds the release preset with warnings as errors and runs the
# whole validation suite, then the sanitizer subset (the debug preset: ASan + UBSan) and a
# short fuzzing run of every parser (docs/reliability.md). Exit status is non-zero if any test
# fails or any sanitizer or fuzzer reports.
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/setup.sh all
cmake --preset release >/dev/null
cmake --build --preset release -j "$(nproc)"
ctest --preset release -j "$(nproc)"
bash scripts/sanitize.sh
bash scripts/fuzz.sh

#!/usr/bin/env bash
# Sets up (installs missing Debian packages), builds the release preset with warnings as
# errors and runs the whole validation suite. Exit status is non-zero if any test fails.
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/setup.sh
cmake --preset release >/dev/null
cmake --build --preset release -j "$(nproc)"
ctest --preset release -j "$(nproc)"

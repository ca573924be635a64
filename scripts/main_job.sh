#!/usr/bin/env bash
# Sets up (installs the missing Debian packages of the main set only: no test, benchmark or
# Python tools), builds the gyrorig command alone (the `main` preset: build/release without
# the tests, benchmarks, examples and module) and runs the main job: the paper's two boards
# simulated, recorded, calibrated and compared with Table 1. Outputs go to runs/paper/ (or the
# folder given as the first argument). scripts/test.sh later adds the rest to the same build.
set -euo pipefail
cd "$(dirname "$0")/.."
out="${1:-runs/paper}"
bash scripts/setup.sh main
cmake --preset main >/dev/null
cmake --build --preset main -j "$(nproc)" --target gyrorig
./build/release/app/gyrorig run scenes/paper_idg300.yaml scenes/paper_idg500.yaml --out "$out"

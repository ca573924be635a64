#!/usr/bin/env bash
# Sets up (installs missing Debian packages), builds the release preset and runs the main
# job: the paper's two boards simulated, recorded, calibrated and compared with Table 1.
# Outputs go to runs/paper/ (or the folder given as the first argument).
set -euo pipefail
cd "$(dirname "$0")/.."
out="${1:-runs/paper}"
bash scripts/setup.sh
cmake --preset release >/dev/null
cmake --build --preset release -j "$(nproc)" --target gyrorig
./build/release/app/gyrorig run scenes/paper_idg300.yaml scenes/paper_idg500.yaml --out "$out"

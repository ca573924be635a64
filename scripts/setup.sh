#!/usr/bin/env bash
# Installs every Debian package gyrorig's build, tests and benchmarks need.
# Run as root on Debian 12. Does nothing when everything is already present.
set -euo pipefail

packages=(
  build-essential cmake pkg-config clang-format
  clang-14 libclang-rt-14-dev  # the fuzz build (scripts/fuzz.sh): clang, libFuzzer's runtime
  libsimbody-dev libeigen3-dev
  libosmesa6-dev
  libyaml-cpp-dev libcli11-dev libfmt-dev nlohmann-json3-dev
  libpng-dev libgif-dev libplplot-dev plplot-driver-cairo
  libtbb-dev libssl-dev
  libboost-math-dev  # the normal, t and chi-square distributions (header-only at build time)
  chromium
  libopenmpi-dev openmpi-bin
  libhdf5-dev libdeflate-dev python3-h5py python3-pandas
  libgtest-dev libgmock-dev libbenchmark-dev
  qemu-user  # RunBytes.AnOlderCpuWritesThePromisedOutputsToo: the binary as a CPU without AVX or FMA
  # The Python module (python/) and its tests, and validate's external calibrator test (numpy):
  # Debian's interpreter and packages.
  python3-dev pybind11-dev python3-numpy python3-pytest python3-matplotlib
  # examples/design_exploration.ipynb, run by python/tests/test_notebook.py
  python3-nbclient python3-nbformat python3-ipykernel
)

missing=()
for p in "${packages[@]}"; do
  if ! dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed"; then
    missing+=("$p")
  fi
done

if [ ${#missing[@]} -eq 0 ]; then
  exit 0
fi

if [ "$(id -u)" -ne 0 ]; then
  echo "setup: missing packages: ${missing[*]}; run this script as root" >&2
  exit 1
fi

echo "setup: installing ${missing[*]}"
export DEBIAN_FRONTEND=noninteractive
apt-get update -qq
apt-get install -y -qq --no-install-recommends "${missing[@]}"

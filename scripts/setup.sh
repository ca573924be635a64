#!/usr/bin/env bash
# Installs every Debian package gyrorig's build, tests and benchmarks need.
# Run as root on Debian 12. Does nothing when everything is already present.
set -euo pipefail

packages=(
  build-essential cmake pkg-config clang-format
  libsimbody-dev libeigen3-dev
  libosmesa6-dev
  libyaml-cpp-dev libcli11-dev libfmt-dev nlohmann-json3-dev
  libpng-dev libgif-dev libplplot-dev plplot-driver-cairo
  libtbb-dev libssl-dev
  chromium
  libopenmpi-dev openmpi-bin
  libgtest-dev libgmock-dev libbenchmark-dev
  # the tests: an external calibrator in Python (gyrorig validate --calibrator), JUnit parsing
  python3-numpy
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

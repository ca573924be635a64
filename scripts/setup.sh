#!/usr/bin/env bash
# Installs the Debian packages gyrorig needs. Run as root on Debian 12. Does nothing when
# everything asked for is already present.
#   bash scripts/setup.sh main   what the main job needs: configure (the `main` preset), build
#                                the gyrorig command and run it (scripts/main_job.sh)
#   bash scripts/setup.sh all    that and the rest: tests, benchmarks, fuzzing, the Python
#                                module and the notebook (scripts/test.sh, scripts/bench.sh)
#   bash scripts/setup.sh        the same as `all`
#   bash scripts/setup.sh SET --list   prints the set's packages, one a line, installs nothing
# The two sets are kept apart so a first run downloads a fraction of the packages
# (docs/performance.md, "The first run").
set -euo pipefail

# The gyrorig binary's own build and run: each one is a find_package/pkg_check_modules of the
# top CMakeLists.txt that gyrorig's libraries link, or a run-time piece of `gyrorig run`.
main_packages=(
  build-essential cmake pkg-config
  libsimbody-dev libeigen3-dev
  libosmesa6-dev  # the frames (renders/gl); llvmpipe draws them with no display
  libyaml-cpp-dev libcli11-dev libfmt-dev nlohmann-json3-dev
  libpng-dev libgif-dev libplplot-dev plplot-driver-cairo  # cairo: the PNG figures at run time
  libtbb-dev libssl-dev
  libboost-math-dev  # the normal, t and chi-square distributions (header-only at build time)
  libhdf5-dev libdeflate-dev  # `gyrorig dataset` is in the binary: dataset.h5 and its chunks
  libnlopt-cxx-dev  # `gyrorig design` is in the binary: NLopt's global and local searches
)

# Everything else: asked for by the test command and the benchmarks only.
rest_packages=(
  clang-format
  clang-14 libclang-rt-14-dev  # the fuzz build (scripts/fuzz.sh): clang, libFuzzer's runtime
  chromium  # the report pages as a reader sees them (tests/support/chromium.hpp)
  libopenmpi-dev openmpi-bin  # `gyrorig sweep --mpi`: optional in the binary, tested
  python3-h5py python3-pandas  # dataset.h5 and the CSV layout read back by the tests
  libgtest-dev libgmock-dev libbenchmark-dev
  qemu-user  # RunBytes.AnOlderCpuWritesThePromisedOutputsToo: the binary as a CPU without AVX or FMA
  # The Python module (python/) and its tests, and validate's external calibrator test (numpy):
  # Debian's interpreter and packages.
  python3-dev pybind11-dev python3-numpy python3-pytest python3-matplotlib
  python3-scipy python3-yaml  # bench/trial_scipy.py, the scipy peer scripts/bench.sh times
  # examples/design_exploration.ipynb, run by python/tests/test_notebook.py
  python3-nbclient python3-nbformat python3-ipykernel
)

case "${1:-all}" in
  main) packages=("${main_packages[@]}") ;;
  all) packages=("${main_packages[@]}" "${rest_packages[@]}") ;;
  *)
    echo "setup: unknown package set '$1' (expected main or all)" >&2
    exit 2
    ;;
esac

if [ "${2:-}" = --list ]; then
  printf '%s\n' "${packages[@]}"
  exit 0
elif [ $# -gt 1 ]; then
  echo "setup: unknown option '$2' (expected --list)" >&2
  exit 2
fi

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

#!/usr/bin/env bash
# The first run installs only what the gyrorig command needs (docs/performance.md, "The first
# run"): scripts/setup.sh's main set leaves the test and benchmark tools out, the `main` preset
# configures with them absent, and every system header the command's objects included and
# every library it links comes from a package the main set installs (the set or its
# dependencies).
# Usage: first_run_test.sh BUILD_DIR SOURCE_DIR (BUILD_DIR: a build of the gyrorig target)
set -euo pipefail
build="$1"
src="$2"
scratch="$(mktemp -d)"
trap 'rm -rf "$scratch"' EXIT
fail() {
  echo "first run: $*" >&2
  exit 1
}

main_set="$(bash "$src/scripts/setup.sh" main --list)"
all_set="$(bash "$src/scripts/setup.sh" all --list)"
for tool in chromium qemu-user clang-14 clang-format libgtest-dev libgmock-dev libbenchmark-dev \
            libopenmpi-dev python3-dev pybind11-dev python3-pytest python3-nbclient python3-h5py; do
  grep -qx "$tool" <<<"$main_set" && fail "the main set installs $tool, which only the tests need"
  grep -qx "$tool" <<<"$all_set" || fail "the full set lacks $tool"
done
while read -r p; do
  grep -qx "$p" <<<"$all_set" || fail "the full set lacks the main set's $p"
done <<<"$main_set"

# The main preset configures with the test, benchmark, MPI and Python packages hidden, and
# makes no test or benchmark target.
(cd "$src" && cmake --preset main -B "$scratch/main" -DCMAKE_DISABLE_FIND_PACKAGE_GTest=ON \
   -DCMAKE_DISABLE_FIND_PACKAGE_benchmark=ON -DCMAKE_DISABLE_FIND_PACKAGE_MPI=ON \
   -DCMAKE_DISABLE_FIND_PACKAGE_Python3=ON -DCMAKE_DISABLE_FIND_PACKAGE_pybind11=ON \
   >"$scratch/configure.log" 2>&1) || { cat "$scratch/configure.log"; fail "the main preset failed to configure"; }
[ -e "$scratch/main/app" ] || fail "the main preset configured no app/"
for dir in tests bench python examples; do
  [ -e "$scratch/main/$dir" ] && fail "the main preset configured $dir/"
done

# What the command's objects included (the compiler's depfiles, or ninja's record of them),
# but for batch's mpi_farm.cpp, the one unit that sees MPI and only when this build found it
# (a main-set machine has none, and the unit then includes no MPI header)...
objects='CMakeFiles/gyrorig(_[a-z_]+)?[.]dir/'
if [ -f "$build/build.ninja" ]; then
  ninja -C "$build" -t deps |
    awk -v re="$objects" '/^[^ ]/ {keep = $0 ~ re && $0 !~ /gyrorig_python|mpi_farm/} keep && /^ / {print $1}'
else
  find "$build" -name '*.o.d' | grep -E "$objects" | grep -Ev 'gyrorig_python|mpi_farm' | xargs cat
fi | tr ' \\' '\n\n' | grep -E '^/(usr|lib)/' | sort -u >"$scratch/used"
[ -s "$scratch/used" ] || fail "no depfiles under $build: build the gyrorig target first"
# ...and what the command links as the main preset configured it, without MPI or Python.
if [ -f "$scratch/main/build.ninja" ]; then
  ninja -C "$scratch/main" -t commands gyrorig | tail -1
else
  cat "$scratch/main/app/CMakeFiles/gyrorig.dir/link.txt"
fi >"$scratch/link"
for word in $(cat "$scratch/link"); do
  case "$word" in
    /usr/*.so* | /usr/*.a) echo "$word" ;;
    -l*) gcc -print-file-name="lib${word#-l}.so" ;;
  esac
done | grep -E '^/' | sort -u >>"$scratch/used"
grep -q libhdf5 "$scratch/used" || fail "no HDF5 on gyrorig's link line: the link line was not read"

# Each file's package, looked up at once (dpkg knows /lib and /usr/lib apart on a merged /usr).
xargs realpath -m <"$scratch/used" | sort -u >"$scratch/files"
owners() { xargs dpkg -S 2>/dev/null | sed -E 's/^([^:,]+)[^ ]*: (\/.*)$/\2 \1/' || true; }
owners <"$scratch/files" | sort -u >"$scratch/owned"
cut -d' ' -f1 "$scratch/owned" | sort -u | comm -23 "$scratch/files" - | sed 's|^/usr||' |
  owners | sed 's|^|/usr|' >>"$scratch/owned"
unowned="$(cut -d' ' -f1 "$scratch/owned" | sort -u | comm -23 "$scratch/files" -)"
[ -z "$unowned" ] || fail "files of no Debian package: $(tr '\n' ' ' <<<"$unowned")"
closure="$(apt-cache depends --recurse --no-recommends --no-suggests --no-conflicts --no-breaks \
             --no-replaces --no-enhances $main_set 2>/dev/null | grep -v '^ ' | sort -u)"
while read -r f owner; do
  grep -qx "$owner" <<<"$closure" || fail "$f comes from $owner, which the main set does not install"
done <"$scratch/owned"
echo "the gyrorig command's $(wc -l <"$scratch/files") system files come from these packages:"
cut -d' ' -f2 "$scratch/owned" | sort | uniq -c | sort -rn

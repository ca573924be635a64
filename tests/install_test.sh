#!/usr/bin/env bash
# Installs the build into a scratch prefix, builds examples/calibrate_in_memory.cpp as another
# project would (find_package(gyrorig), gyrorig::pipeline) and runs it on the installed
# scenes; then makes the Debian package and checks what it holds and declares.
# Usage: install_test.sh BUILD_DIR SOURCE_DIR
set -euo pipefail
build="$1"
src="$2"
scratch="$(mktemp -d)"
trap 'rm -rf "$scratch"' EXIT
cmake --install "$build" --prefix "$scratch/prefix" >/dev/null
for f in bin/gyrorig include/gyrorig/pipeline/trial.hpp lib/cmake/gyrorig/gyrorigConfig.cmake \
         share/gyrorig/scenes/paper_idg300.yaml; do
  [ -e "$scratch/prefix/$f" ] || { echo "install: $f missing"; exit 1; }
done
cmake -S "$src/tests/install_consumer" -B "$scratch/consumer" -DCMAKE_BUILD_TYPE=Release \
      -DCMAKE_PREFIX_PATH="$scratch/prefix" -DEXAMPLE_SOURCE="$src/examples/calibrate_in_memory.cpp" \
      >/dev/null
cmake --build "$scratch/consumer" -j2 >/dev/null
# The installed copy's scenes, as a user of the package would have them.
out="$("$scratch/consumer/calibrate_in_memory" "$scratch/prefix/share/gyrorig/scenes/paper_idg500.yaml")"
echo "$out"
grep -q "idg500_gyro_y: Kc = -0\.8[0-9]* mV" <<<"$out" || { echo "install: unexpected output"; exit 1; }
GYRORIG_SCENES_DIR="$scratch/prefix/share/gyrorig/scenes" "$scratch/prefix/bin/gyrorig" \
  simulate --no-figures --out "$scratch/run" >/dev/null
[ -s "$scratch/run/recording.csv" ] || { echo "install: the installed command wrote no recording"; exit 1; }

# The Python module, when built: installed beside Debian python3's own dist-packages, imported
# from there by the interpreter it was built for, and that folder (under /usr, the package's
# prefix) is on that interpreter's path without PYTHONPATH.
if [ -e "$build/python" ] && ls "$build"/python/gyrorig*.so >/dev/null 2>&1; then
  python=/usr/bin/python3
  pydir="$($python -c 'import sys; print("lib/python%d.%d/dist-packages" % sys.version_info[:2])')"
  ls "$scratch/prefix/$pydir"/gyrorig*.so >/dev/null 2>&1 ||
    { echo "install: no Python module in $pydir"; exit 1; }
  where="$(cd "$scratch" && PYTHONPATH="$scratch/prefix/$pydir" $python -c "
import gyrorig
s = gyrorig.load_scene('$scratch/prefix/share/gyrorig/scenes/paper_idg300.yaml')
print(gyrorig.__file__)
")"
  grep -q "^$scratch/prefix/$pydir/gyrorig" <<<"$where" ||
    { echo "install: python3 imported gyrorig from elsewhere: $where"; exit 1; }
  env -u PYTHONPATH $python -c "import sys; sys.exit(0 if '/usr/$pydir' in sys.path else 1)" ||
    { echo "install: /usr/$pydir is not on $python's path"; exit 1; }
  python_module="/usr/$pydir/gyrorig"
fi

(cd "$build" && cpack -G DEB -B "$scratch/deb" >/dev/null)
deb="$(ls "$scratch"/deb/gyrorig_*.deb)"
depends="$(dpkg-deb -f "$deb" Depends)"
echo "Depends: $depends"
for d in libsimbody-dev libyaml-cpp-dev libeigen3-dev libssl-dev libhdf5-dev libdeflate-dev libc6; do
  grep -q "$d" <<<"$depends" || { echo "install: the package does not depend on $d"; exit 1; }
done
# Listed into a variable first: grep -q closing the pipe early would fail under pipefail.
files="$(dpkg-deb -c "$deb")"
grep -q "\./usr/bin/gyrorig$" <<<"$files" || { echo "install: no /usr/bin/gyrorig in $deb"; exit 1; }
grep -q "\./usr/lib/.*cmake/gyrorig/gyrorigTargets.cmake" <<<"$files" ||
  { echo "install: no CMake package in $deb"; exit 1; }
grep -q "\./usr/share/gyrorig/scenes/paper_idg300.yaml" <<<"$files" ||
  { echo "install: no scenes in $deb"; exit 1; }
if [ -n "${python_module:-}" ]; then
  grep -q "\.$python_module\.cpython-.*\.so$" <<<"$files" ||
    { echo "install: no $python_module*.so in $deb"; exit 1; }
  grep -q "python3-numpy" <<<"$depends" || { echo "install: the package does not depend on python3-numpy"; exit 1; }
fi
echo "install: ok"

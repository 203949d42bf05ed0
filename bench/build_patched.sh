#!/bin/bash
# Build a second lmp with the proposed hot-path patches of bench/patches/ applied, without
# touching the source tree: copies CMakeLists.txt, cmake/ and src/ to build-patched/tree,
# applies every bench/patches/*.patch there and builds build-patched/tree/build/lmp
# (LAMMPS objects come from ccache when the main build exists).
#   bench/build_patched.sh [LAMMPS_SOURCE_DIR]
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
src_dir=${1:-/root/.cache/spherocyl/lammps-20250204}
tree=$root/build-patched/tree
rm -rf "$tree"
mkdir -p "$tree"
cp -r "$root/CMakeLists.txt" "$root/cmake" "$root/src" "$tree/"
mkdir -p "$tree/tests"
for p in "$root"/bench/patches/*.patch; do
  echo "applying $(basename "$p")"
  patch -s -d "$tree" -p1 < "$p"
done
export CCACHE_BASEDIR=${CCACHE_BASEDIR:-/work}
cmake -S "$tree" -B "$tree/build" -G Ninja -D LAMMPS_SOURCE_DIR="$src_dir" \
  -D SPHEROCYL_TESTS=OFF > "$tree/cmake.log"
cmake --build "$tree/build" -j2 > "$tree/build.log"
echo "$tree/build/lmp"

#!/usr/bin/env bash
# Configure and build LAMMPS with the SPHEROCYL package into ./build (executable build/lmp).
# Extra arguments go to cmake (e.g. -D LAMMPS_SOURCE_DIR=/path/to/lammps).
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/install_deps.sh
# ccache: compiler output cached outside the repository; paths made relative so that
# several checkouts share hits.
export CCACHE_BASEDIR=${CCACHE_BASEDIR:-$(dirname "$PWD")}
jobs=${SPHEROCYL_JOBS:-$(nproc)}
cmake -S . -B build -G Ninja "$@"
cmake --build build -j "$jobs"

#!/usr/bin/env bash
# The GPU main job: build LAMMPS + SPHEROCYL with Kokkos (CUDA) into build-gpu/, then run the
# paper's case on one GPU: N = 32768 rods (xi = 3, e_n = 0.88) with the /kk styles and LAMMPS's
# gran/hooke/history/kk spheres from the same start, one after the other; writes the plots and
# the summary of the main job into out/main-gpu/.
#
#   bash scripts/main_job_gpu.sh --kokkos-root DIR        # an installed Kokkos built with CUDA
#   bash scripts/main_job_gpu.sh --lammps-tree DIR [--arch HOPPER90]
#                                                         # a LAMMPS tree with lib/kokkos
#   bash scripts/main_job_gpu.sh --lmp PATH               # a Kokkos LAMMPS built already
#
# --arch is the Kokkos architecture of the GPU for the bundled lib/kokkos (HOPPER90 for H100 and
# H200, AMPERE80 for A100, ...); an installed Kokkos knows its own. --build-dir DIR (default
# build-gpu), --cmake ARG (repeatable) for more cmake arguments, --build-only to stop after the
# build. Every other argument goes to tools/run_main_job.py (e.g. --n 8000 --xi 4 --out DIR).
# Needs cmake, ninja, a C++ compiler and the CUDA toolkit; on Debian 12 as root the other
# packages are installed first (SPHEROCYL_SKIP_DEPS=1: not).
set -euo pipefail
cd "$(dirname "$0")/.."

kokkos_root="" tree="" arch=HOPPER90 lmp="" build=build-gpu build_only=0
cmake_args=() job_args=()
while [ $# -gt 0 ]; do
  case "$1" in
    --kokkos-root) kokkos_root=$(realpath "$2"); shift 2 ;;
    --lammps-tree) tree=$(realpath "$2"); shift 2 ;;
    --arch) arch=$2; shift 2 ;;
    --lmp) lmp=$(realpath "$2"); shift 2 ;;
    --build-dir) build=$2; shift 2 ;;
    --cmake) cmake_args+=("$2"); shift 2 ;;
    --build-only) build_only=1; shift ;;
    *) job_args+=("$1"); shift ;;
  esac
done
if [ -z "$lmp$kokkos_root$tree" ]; then
  echo "main_job_gpu: give --kokkos-root DIR, --lammps-tree DIR or --lmp PATH (see the head" \
       "of $0)" >&2
  exit 2
fi

if [ -z "$lmp" ]; then
  if [ "${SPHEROCYL_SKIP_DEPS:-0}" != 1 ] && [ "$(id -u)" = 0 ] && command -v apt-get >/dev/null
  then
    bash scripts/install_deps.sh
  fi
  export CCACHE_BASEDIR=${CCACHE_BASEDIR:-$(dirname "$PWD")}
  args=(-D PKG_KOKKOS=on -D PKG_GRANULAR=on -D PKG_BODY=off -D PKG_ASPHERE=off
        -D SPHEROCYL_TESTS=off)
  if [ -n "$kokkos_root" ]; then
    # Kokkos 5 needs the 2026 LAMMPS (KOKKOS package API 2); Kokkos 4 builds with either
    major=$(sed -n 's/.*set(PACKAGE_VERSION "\([0-9]*\)\..*/\1/p' \
            "$kokkos_root"/lib*/cmake/Kokkos/KokkosConfigVersion.cmake 2>/dev/null | head -1)
    [ "${major:-4}" -ge 5 ] && args+=(-D SPHEROCYL_LAMMPS_VERSION=20260704)
    args+=(-D Kokkos_ROOT="$kokkos_root")
    [ -x "$kokkos_root/bin/nvcc_wrapper" ] &&
      args+=(-D CMAKE_CXX_COMPILER="$kokkos_root/bin/nvcc_wrapper")
  else
    [ -f "$tree/lib/kokkos/CMakeLists.txt" ] ||
      { echo "main_job_gpu: $tree has no lib/kokkos (an upstream LAMMPS release has it)" >&2
        exit 2; }
    args+=(-D LAMMPS_SOURCE_DIR="$tree" -D Kokkos_ENABLE_CUDA=on -D Kokkos_ENABLE_SERIAL=on
           -D "Kokkos_ARCH_${arch}=on"
           -D CMAKE_CXX_COMPILER="$tree/lib/kokkos/bin/nvcc_wrapper")
  fi
  cmake -S . -B "$build" -G Ninja "${args[@]}" "${cmake_args[@]}"
  cmake --build "$build" -j "${SPHEROCYL_JOBS:-$(nproc)}"
  lmp=$PWD/$build/lmp
  [ "$build_only" = 1 ] && { echo "main_job_gpu: built $lmp"; exit 0; }
fi

# the analysis needs numpy (the plots matplotlib: without it they are skipped, and a later
# run of tools/run_main_job.py with the same --out where matplotlib is draws them)
py=${SPHEROCYL_PYTHON:-/usr/bin/python3}
"$py" -c "import numpy" 2>/dev/null || py=python3
export PYTHONDONTWRITEBYTECODE=1
exec "$py" tools/run_main_job.py --lmp "$lmp" --kokkos --n 32768 --out out/main-gpu "${job_args[@]}"

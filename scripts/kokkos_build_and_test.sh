#!/usr/bin/env bash
# Configure, build and test SPHEROCYL with LAMMPS 4Jul2026 + KOKKOS (an installed Kokkos >= 5,
# found by CMake, e.g. Debian's libkokkos-dev in /usr) + GRANULAR into build-kokkos/, then run
# the whole ctest suite there. CI stage 2 runs this inside the Debian sid root
# (scripts/run_tests_kokkos.sh); it works on any machine with such a Kokkos and the build tools.
#
#   kokkos_build_and_test.sh [CMAKE_ARG]...      e.g. -D PKG_KOKKOS=off, -D Kokkos_ROOT=DIR
#
# SPHEROCYL_REQUIRE_KOKKOS=1 (the default here) makes a kokkos test fail, not skip, when its
# lmp has no KOKKOS package. SPHEROCYL_BUILD_DIR overrides build-kokkos. SPHEROCYL_KEEP_GOING=1
# compiles everything it can before failing (all compile errors at once, a full ccache).
set -euo pipefail
cd "$(dirname "$0")/.."
build=${SPHEROCYL_BUILD_DIR:-build-kokkos}
jobs=${SPHEROCYL_JOBS:-$(nproc)}
export CCACHE_BASEDIR=${CCACHE_BASEDIR:-$(dirname "$PWD")}
export SPHEROCYL_REQUIRE_KOKKOS=${SPHEROCYL_REQUIRE_KOKKOS:-1}
export OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1

# Only the packages the styles and tests need: no BODY or ASPHERE (peers of the benchmarks).
cmake -S . -B "$build" -G Ninja -D SPHEROCYL_LAMMPS_VERSION=20260704 \
      -D PKG_KOKKOS=on -D PKG_GRANULAR=on -D PKG_BODY=off -D PKG_ASPHERE=off "$@"
keep_going=()
[ "${SPHEROCYL_KEEP_GOING:-0}" = 1 ] && keep_going=(-- -k 0)     # Ninja
cmake --build "$build" -j "$jobs" "${keep_going[@]}"
ctest --test-dir "$build" --output-on-failure -j "${SPHEROCYL_TEST_JOBS:-2}"

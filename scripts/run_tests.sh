#!/usr/bin/env bash
# Build everything and run all SPHEROCYL tests (ctest; labels unit, physics, mpi, restart,
# input, kokkos).
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/build.sh "$@"
export OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1
ctest --test-dir build --output-on-failure -j "${SPHEROCYL_TEST_JOBS:-2}"

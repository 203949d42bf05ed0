#!/usr/bin/env bash
# Build everything and run all SPHEROCYL tests (ctest; labels unit, physics, mpi, restart,
# input, build, kokkos), in two stages:
#   1. on this machine (Debian 12): LAMMPS 4Feb2025 + GRANULAR, BODY, ASPHERE + SPHEROCYL in
#      build/; the kokkos tests report themselves skipped (no Kokkos here)
#   2. in a Debian sid root: LAMMPS 4Jul2026 + KOKKOS (Debian's Kokkos 5.2.2, OpenMP) +
#      GRANULAR + SPHEROCYL in build-kokkos/, the whole suite with the /kk styles tested for
#      real (scripts/run_tests_kokkos.sh)
# Stage 2 runs after stage 1 even if stage 1's tests failed; the exit status is non-zero if
# either failed. SPHEROCYL_STAGE2=0 skips stage 2 (quick local runs); CI runs both.
# Arguments go to stage 1's cmake (e.g. -D LAMMPS_SOURCE_DIR=/path/to/lammps).
set -euo pipefail
cd "$(dirname "$0")/.."
export OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1

start=$SECONDS
bash scripts/build.sh "$@"
stage1=passed
SPHEROCYL_REQUIRE_KOKKOS=0 ctest --test-dir build --output-on-failure \
  -j "${SPHEROCYL_TEST_JOBS:-2}" || stage1=FAILED
t1=$((SECONDS - start))

stage2="skipped (SPHEROCYL_STAGE2=0)"
if [ "${SPHEROCYL_STAGE2:-1}" != 0 ]; then
  stage2=passed
  bash scripts/run_tests_kokkos.sh || stage2=FAILED
fi
t2=$((SECONDS - start - t1))

echo "run_tests.sh: stage 1 (host, LAMMPS 4Feb2025, build/):" \
     "$stage1 ($((t1 / 60)) min $((t1 % 60)) s)"
echo "run_tests.sh: stage 2 (sid root, LAMMPS 4Jul2026 + Kokkos 5.2.2 OpenMP, build-kokkos/):" \
     "$stage2 ($((t2 / 60)) min $((t2 % 60)) s)"
[ "$stage1" = passed ] && [ "$stage2" != FAILED ]

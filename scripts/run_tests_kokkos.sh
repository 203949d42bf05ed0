#!/usr/bin/env bash
# CI stage 2: the whole test suite, /kk styles included, against LAMMPS 4Jul2026 with Debian's
# Kokkos 5.2.2 (OpenMP backend). That Kokkos is only in Debian sid (it needs GLIBC 2.38), so
# the build runs in a sid root made with debootstrap and cached outside the repository
# (scripts/sid_root.sh); this checkout, the LAMMPS tree and the ccache directory are bound into
# it at their own paths; the build goes to build-kokkos/ (scripts/kokkos_build_and_test.sh).
#
#   bash scripts/run_tests_kokkos.sh [CMAKE_ARG]...     e.g. -D PKG_KOKKOS=off
#
# Environment: SPHEROCYL_CACHE_DIR (default ~/.cache/spherocyl: LAMMPS tarball and tree,
# sid-root/, ccache-sid/), SPHEROCYL_JOBS, SPHEROCYL_TEST_JOBS, SPHEROCYL_REQUIRE_KOKKOS
# (default 1: kokkos tests fail when their lmp has no Kokkos), SPHEROCYL_BUILD_DIR (default
# build-kokkos, relative to the checkout), SPHEROCYL_KEEP_GOING (1: compile all that compiles).
set -euo pipefail
cd "$(dirname "$0")/.."
repo=$PWD

fail() {
  echo "run_tests_kokkos.sh: $*" >&2
  echo "run_tests_kokkos.sh: CI stage 2 cannot run here (SPHEROCYL_STAGE2=0 skips it in" \
       "scripts/run_tests.sh)" >&2
  exit 1
}
[ "$(id -u)" = 0 ] || fail "must run as root (debootstrap, chroot and mounts need it)"
unshare --mount --propagation private true 2>/dev/null \
  || fail "cannot create a private mount namespace (unshare --mount needs CAP_SYS_ADMIN;" \
          "in a container, run it privileged)"

cache=${SPHEROCYL_CACHE_DIR:-$HOME/.cache/spherocyl}
root=$cache/sid-root
ccache_dir=$cache/ccache-sid
bash scripts/install_deps.sh debootstrap
lammps=$(bash cmake/fetch_lammps.sh "$cache" 20260704 | tail -n 1)
bash scripts/sid_root.sh "$root" || fail "the Debian sid root $root could not be built (see above)"
mkdir -p "$ccache_dir"

echo "run_tests_kokkos.sh: building and testing in the sid root $root"
bash scripts/sid_chroot.sh "$root" -b "$repo" -b "$lammps" -b "$ccache_dir" -- \
  env CCACHE_DIR="$ccache_dir" CCACHE_BASEDIR="${CCACHE_BASEDIR:-$(dirname "$repo")}" \
      SPHEROCYL_JOBS="${SPHEROCYL_JOBS:-$(nproc)}" SPHEROCYL_TEST_JOBS="${SPHEROCYL_TEST_JOBS:-2}" \
      SPHEROCYL_REQUIRE_KOKKOS="${SPHEROCYL_REQUIRE_KOKKOS:-1}" \
      SPHEROCYL_BUILD_DIR="${SPHEROCYL_BUILD_DIR:-build-kokkos}" \
      SPHEROCYL_KEEP_GOING="${SPHEROCYL_KEEP_GOING:-0}" \
  bash "$repo/scripts/kokkos_build_and_test.sh" -D SPHEROCYL_CACHE_DIR="$cache" "$@"

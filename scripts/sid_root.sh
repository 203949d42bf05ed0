#!/usr/bin/env bash
# Make sure the Debian sid root of CI stage 2 exists and is complete; build it if not.
#
#   sid_root.sh DIR        DIR is ready (complete) when this exits 0
#
# Stage 2 needs Debian's libkokkos-dev 5.2.2 (OpenMP backend), which is only in sid and needs
# GLIBC 2.38, so it builds inside a sid root made with debootstrap from this machine's Debian
# mirror (cmake/debian_mirror.sh). The root is reused while its marker file
# DIR/.spherocyl-root lists exactly the packages below and dpkg reports them all installed;
# otherwise it is rebuilt from scratch (about 2 minutes). Delete DIR to force a rebuild.
set -euo pipefail

dir=${1:?usage: sid_root.sh DIR}
here=$(cd "$(dirname "$0")" && pwd)
packages=(g++ cmake ninja-build libkokkos-dev libopenmpi-dev openmpi-bin libgtest-dev libfftw3-dev
          pkg-config python3-numpy ccache)
# The recipe's revision is part of the marker: bump it when the steps below change.
want="spherocyl sid root r1: ${packages[*]}"
marker="$dir/.spherocyl-root"

# Never delete a tree that has something mounted inside it (rm would descend into /dev, /proc
# or a bound repository).
assert_no_mounts() {
  local d
  d=$(realpath -m "$1")
  if awk '{print $5}' /proc/self/mountinfo | grep -qE "^$d(/|$)"; then
    echo "sid_root.sh: something is mounted under $d; unmount it first:" >&2
    awk '{print $5}' /proc/self/mountinfo | grep -E "^$d(/|$)" >&2
    exit 1
  fi
}

complete() {
  [ -f "$marker" ] && [ "$(cat "$marker")" = "$want" ] || return 1
  local status
  status=$(chroot "$dir" dpkg-query -W -f='${Status}\n' "${packages[@]}" 2>/dev/null) || return 1
  [ "$(grep -c '^install ok installed$' <<<"$status")" = "${#packages[@]}" ]
}

if [ -d "$dir" ] && complete; then
  echo "sid_root.sh: reusing $dir"
  exit 0
fi

[ "$(id -u)" = 0 ] || { echo "sid_root.sh: must run as root (debootstrap, chroot)" >&2; exit 1; }
command -v debootstrap >/dev/null || {
  echo "sid_root.sh: debootstrap is not installed (scripts/install_deps.sh debootstrap)" >&2
  exit 1
}
[ -f /usr/share/keyrings/debian-archive-keyring.gpg ] || {
  echo "sid_root.sh: /usr/share/keyrings/debian-archive-keyring.gpg missing" \
       "(apt-get install debian-archive-keyring)" >&2
  exit 1
}
mirror=$(bash "$here/../cmake/debian_mirror.sh")
new="$dir.new"
for d in "$dir" "$new"; do
  assert_no_mounts "$d"
done
[ -d "$dir" ] && echo "sid_root.sh: $dir is incomplete or from another recipe; rebuilding it"
rm -rf --one-file-system "$new"
mkdir -p "$(dirname "$dir")"

echo "sid_root.sh: debootstrap --variant=minbase sid $new $mirror"
debootstrap --variant=minbase sid "$new" "$mirror" > "$dir.debootstrap.log" 2>&1 || {
  tail -n 30 "$dir.debootstrap.log" >&2
  echo "sid_root.sh: debootstrap of sid from $mirror failed (log above)" >&2
  exit 1
}

# sid's Release file on the mirror can be past its Valid-Until date.
echo "sid_root.sh: installing ${packages[*]}"
log="$dir.apt.log"
bash "$here/sid_chroot.sh" "$new" -- env DEBIAN_FRONTEND=noninteractive bash -c '
  set -euo pipefail
  apt-get -o Acquire::Check-Valid-Until=false update -qq
  apt-get -o Acquire::Check-Valid-Until=false install -y -qq --no-install-recommends "$@"
  apt-get clean
  # Debian libkokkos-dev 5.2.2-2: its CMake targets name static archives it does not ship
  # (libkokkosalgorithms.a, libkokkossimd.a); empty ones let find_package(Kokkos) succeed.
  targets=$(ls /usr/lib/*/cmake/Kokkos/KokkosTargets-*.cmake)
  for lib in $(sed -n "s|.*IMPORTED_LOCATION[A-Z_]* \"\${_IMPORT_PREFIX}\(/[^\"]*\.a\)\".*|/usr\1|p" $targets); do
    [ -e "$lib" ] || { echo "sid_root.sh: creating empty $lib (missing from libkokkos-dev)"; ar rcs "$lib"; }
  done' sid-root "${packages[@]}" > "$log" 2>&1 || {
  tail -n 30 "$log" >&2
  echo "sid_root.sh: installing the packages in the sid root failed (log above, all of it in $log)" >&2
  exit 1
}
grep "^sid_root.sh:" "$log" || true

echo "$want" > "$new/.spherocyl-root"
assert_no_mounts "$dir"
rm -rf --one-file-system "$dir"
mv "$new" "$dir"
complete || { echo "sid_root.sh: $dir still incomplete after the build" >&2; exit 1; }
echo "sid_root.sh: $dir ready"

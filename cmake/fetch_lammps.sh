#!/usr/bin/env bash
# Fetch and unpack a pinned LAMMPS source (a Debian source tarball, SHA256- and size-checked)
# into a cache directory outside the repository.
#
#   fetch_lammps.sh CACHE_DIR [VERSION]    prints the unpacked source directory on its last line
#
#   VERSION 20250204 (default)  LAMMPS 4Feb2025, Debian lammps 20250204+dfsg.1 (trixie)
#           20260704            LAMMPS 4Jul2026, Debian lammps 20260704+dfsg (sid)
#
# The Debian mirror is read from this machine's own apt configuration (debian_mirror.sh); a
# private apt configuration adds a deb-src entry for the suite without touching the system's
# apt setup.
set -euo pipefail

usage="usage: fetch_lammps.sh CACHE_DIR [20250204|20260704]"
cache=${1:?$usage}
version=${2:-20250204}
here=$(cd "$(dirname "$0")" && pwd)

case "$version" in
  20250204)
    tarball=lammps_20250204+dfsg.1.orig.tar.xz
    size=132367436
    sha256=3671165bd52fad36734e0a9136c5bc5ecb225e03988f8c89aa13366a8b53b1c7
    suite=trixie
    strip=1          # one top-level directory in the tarball
    ;;
  20260704)
    tarball=lammps_20260704+dfsg.orig.tar.gz
    size=213748522
    sha256=cddbc45a047416bd48a4a0b87f24a5b61b3446982b74d18cafe619c22b17eb62
    suite=sid
    strip=0          # files at the archive root
    ;;
  *)
    echo "fetch_lammps.sh: unknown LAMMPS version '$version' ($usage)" >&2
    exit 2
    ;;
esac
srcdir="$cache/lammps-$version"

mkdir -p "$cache"
if [ -f "$srcdir/.unpacked" ]; then
  echo "$srcdir"
  exit 0
fi

have_good_tarball() {
  [ -f "$cache/$tarball" ] && [ "$(stat -c %s "$cache/$tarball")" = "$size" ] \
    && echo "$sha256  $cache/$tarball" | sha256sum -c --status -
}

if ! have_good_tarball; then
  rm -f "$cache/$tarball"
  uri=$(bash "$here/debian_mirror.sh")
  apt_dir=$(mktemp -d)
  trap 'rm -rf "$apt_dir"' EXIT
  mkdir -p "$apt_dir/sources" "$apt_dir/lists/partial"
  cat > "$apt_dir/sources/$suite-src.sources" <<SRC
Types: deb-src
URIs: $uri
Suites: $suite
Components: main
Signed-By: /usr/share/keyrings/debian-archive-keyring.gpg
SRC
  # sid's Release file on the mirror can be past its Valid-Until date: accept it (the
  # tarball itself is pinned by SHA256 below).
  opts=(-o Dir::Etc::SourceParts="$apt_dir/sources" -o Dir::Etc::SourceList=/dev/null
        -o Dir::State::Lists="$apt_dir/lists" -o APT::Sandbox::User=root
        -o Acquire::Check-Valid-Until=false)
  apt-get "${opts[@]}" update >&2
  # The .dsc (and debian.tar) may be missing on the mirror: apt then fails after the tarball
  # has arrived, so its exit status is ignored and the tarball itself is checked.
  (cd "$cache" && apt-get "${opts[@]}" source --download-only lammps >&2) || true
  have_good_tarball || {
    echo "fetch_lammps.sh: $cache/$tarball missing, or its size/SHA256 differ from" \
         "$size bytes / $sha256" >&2
    exit 1
  }
fi

rm -rf "$srcdir.tmp"
mkdir -p "$srcdir.tmp"
tar -xf "$cache/$tarball" -C "$srcdir.tmp" --strip-components="$strip"
[ -f "$srcdir.tmp/src/version.h" ] || {
  echo "fetch_lammps.sh: $tarball did not unpack into a LAMMPS tree (no src/version.h)" >&2
  exit 1
}
rm -rf "$srcdir"
mv "$srcdir.tmp" "$srcdir"
touch "$srcdir/.unpacked"
echo "$srcdir"

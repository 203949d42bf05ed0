#!/usr/bin/env bash
# Fetch and unpack the pinned LAMMPS source (Debian source package lammps 20250204+dfsg.1,
# LAMMPS 4Feb2025) into a cache directory outside the repository.
#
#   fetch_lammps.sh CACHE_DIR      prints the unpacked source directory on its last line
#
# The Debian mirror is read from this machine's own apt configuration; a private apt
# configuration adds a deb-src entry for trixie without touching the system's apt setup.
set -euo pipefail

cache=${1:?usage: fetch_lammps.sh CACHE_DIR}
tarball=lammps_20250204+dfsg.1.orig.tar.xz
sha256=3671165bd52fad36734e0a9136c5bc5ecb225e03988f8c89aa13366a8b53b1c7
srcdir="$cache/lammps-20250204"

mkdir -p "$cache"
if [ -f "$srcdir/.unpacked" ]; then
  echo "$srcdir"
  exit 0
fi

have_good_tarball() {
  [ -f "$cache/$tarball" ] && echo "$sha256  $cache/$tarball" | sha256sum -c --status -
}

if ! have_good_tarball; then
  rm -f "$cache/$tarball"
  # Mirror URI of the machine's Debian main archive (deb822 .sources or one-line lists).
  uri=$(grep -hs '^URIs:' /etc/apt/sources.list.d/*.sources 2>/dev/null \
          | awk '{print $2}' | grep -v -- '-security' | grep -i debian | head -n 1 || true)
  if [ -z "$uri" ]; then
    uri=$(grep -hsE '^deb(-src)? ' /etc/apt/sources.list /etc/apt/sources.list.d/*.list 2>/dev/null \
            | awk '{for (i = 2; i <= NF; i++) if ($i ~ /^[a-z]+:\/\//) {print $i; exit}}' \
            | grep -v -- '-security' | head -n 1 || true)
  fi
  [ -n "$uri" ] || { echo "fetch_lammps.sh: no Debian mirror found in the apt configuration" >&2; exit 1; }

  apt_dir=$(mktemp -d)
  trap 'rm -rf "$apt_dir"' EXIT
  mkdir -p "$apt_dir/sources" "$apt_dir/lists/partial"
  cat > "$apt_dir/sources/trixie-src.sources" <<EOF
Types: deb-src
URIs: $uri
Suites: trixie
Components: main
Signed-By: /usr/share/keyrings/debian-archive-keyring.gpg
EOF
  opts=(-o Dir::Etc::SourceParts="$apt_dir/sources" -o Dir::Etc::SourceList=/dev/null
        -o Dir::State::Lists="$apt_dir/lists" -o APT::Sandbox::User=root)
  apt-get "${opts[@]}" update >&2
  # The .dsc may be missing on the mirror: apt then fails after the tarball has arrived,
  # so its exit status is ignored and the tarball itself is checked.
  (cd "$cache" && apt-get "${opts[@]}" source --download-only lammps >&2) || true
  have_good_tarball || { echo "fetch_lammps.sh: $tarball missing or SHA256 mismatch" >&2; exit 1; }
fi

rm -rf "$srcdir.tmp"
mkdir -p "$srcdir.tmp"
tar -xJf "$cache/$tarball" -C "$srcdir.tmp" --strip-components=1
rm -rf "$srcdir"
mv "$srcdir.tmp" "$srcdir"
touch "$srcdir/.unpacked"
echo "$srcdir"

#!/usr/bin/env bash
# Print the URI of this machine's Debian main archive mirror, read from its own apt
# configuration (deb822 /etc/apt/sources.list.d/*.sources, else one-line sources.list files).
# Used by fetch_lammps.sh (source tarballs) and scripts/sid_root.sh (debootstrap).
set -euo pipefail

uri=$(grep -hs '^URIs:' /etc/apt/sources.list.d/*.sources 2>/dev/null \
        | awk '{print $2}' | grep -v -- '-security' | grep -i debian | head -n 1 || true)
if [ -z "$uri" ]; then
  uri=$(grep -hsE '^deb(-src)? ' /etc/apt/sources.list /etc/apt/sources.list.d/*.list 2>/dev/null \
          | awk '{for (i = 2; i <= NF; i++) if ($i ~ /^[a-z]+:\/\//) {print $i; exit}}' \
          | grep -v -- '-security' | head -n 1 || true)
fi
if [ -z "$uri" ]; then
  echo "debian_mirror.sh: no Debian mirror found in /etc/apt/sources.list.d/*.sources or" \
       "/etc/apt/sources.list" >&2
  exit 1
fi
echo "$uri"

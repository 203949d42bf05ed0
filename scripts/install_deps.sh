#!/usr/bin/env bash
# Install the Debian 12 packages SPHEROCYL builds, tests and analyses with (run as root).
# Skips apt entirely when everything is already installed.
#
#   install_deps.sh [EXTRA_PACKAGE]...     e.g. debootstrap for CI stage 2
set -euo pipefail

packages=(build-essential cmake ninja-build ccache git xz-utils ca-certificates pkg-config
          libopenmpi-dev openmpi-bin libgtest-dev libfftw3-dev
          python3-numpy python3-matplotlib "$@")

missing=()
for p in "${packages[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
if [ ${#missing[@]} -gt 0 ]; then
  echo "install_deps: installing ${missing[*]}"
  export DEBIAN_FRONTEND=noninteractive
  apt-get update -qq
  apt-get install -y -qq --no-install-recommends "${missing[@]}"
fi

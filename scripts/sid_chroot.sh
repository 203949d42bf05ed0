#!/usr/bin/env bash
# Run a command inside a Debian root (the CI stage-2 sid root) as root.
#
#   sid_chroot.sh ROOT [-b DIR]... -- COMMAND [ARG]...
#
# The root gets its own /proc and sysfs (read-only), the host's /dev and /dev/pts (bound, not
# recursive) and a private /dev/shm, and each -b DIR bound at the same path. All mounts are made in a private
# mount namespace (unshare): the host never sees them, and they vanish when the command ends,
# whatever the exit path; the trap below also unmounts them in order. COMMAND runs with a clean
# environment (PATH, HOME=/root, LC_ALL=C.UTF-8); pass variables with `env NAME=VALUE ...`.
set -euo pipefail

usage="usage: sid_chroot.sh ROOT [-b DIR]... -- COMMAND [ARG]..."
[ $# -ge 1 ] || { echo "$usage" >&2; exit 2; }
[ "$(id -u)" = 0 ] || { echo "sid_chroot.sh: must run as root (chroot, mount)" >&2; exit 1; }

if [ "${SPHEROCYL_PRIVATE_MOUNTS:-}" != "$$-ns" ]; then
  command -v unshare >/dev/null || { echo "sid_chroot.sh: unshare (util-linux) not found" >&2; exit 1; }
  # Re-run this script in a new mount namespace; the marker names the namespace's first shell.
  exec unshare --mount --propagation private \
       bash -c 'export SPHEROCYL_PRIVATE_MOUNTS=$$-ns; exec bash "$0" "$@"' "$0" "$@"
fi

root=$(realpath -e "$1") || { echo "sid_chroot.sh: no root directory '$1'" >&2; exit 1; }
shift
[ "$root" != / ] || { echo "sid_chroot.sh: refusing ROOT=/" >&2; exit 1; }
[ -x "$root/bin/sh" ] || { echo "sid_chroot.sh: $root is not a Debian root (no bin/sh)" >&2; exit 1; }
binds=()
while [ $# -gt 0 ] && [ "$1" != -- ]; do
  case "$1" in
    -b) [ $# -ge 2 ] || { echo "$usage" >&2; exit 2; }
        d=$(realpath -e "$2") || { echo "sid_chroot.sh: no directory '$2'" >&2; exit 1; }
        case "$d/" in
          // | "$root"/*) echo "sid_chroot.sh: will not bind '$d' (/ or inside the root)" >&2; exit 1 ;;
        esac
        case "$root/" in
          "$d"/*) echo "sid_chroot.sh: will not bind '$d' (it contains the root)" >&2; exit 1 ;;
        esac
        binds+=("$d")
        shift 2 ;;
    *)  echo "$usage" >&2; exit 2 ;;
  esac
done
[ "${1:-}" = -- ] && [ $# -ge 2 ] || { echo "$usage" >&2; exit 2; }
shift

mounted=()
cleanup() {
  local k
  for ((k = ${#mounted[@]} - 1; k >= 0; k--)); do
    umount "${mounted[k]}" 2>/dev/null || umount -l "${mounted[k]}" 2>/dev/null || true
  done
}
trap cleanup EXIT
mount_at() {    # mount_at TARGET mount-arguments...
  local target=$1
  shift
  mkdir -p "$target"
  mount "$@" "$target"
  mounted+=("$target")
}
mount_at "$root/proc" -t proc proc
mount_at "$root/sys" -t sysfs -o ro sysfs
mount_at "$root/dev" --bind /dev
mount_at "$root/dev/pts" --bind /dev/pts
mount_at "$root/dev/shm" -t tmpfs -o mode=1777 shm
for d in "${binds[@]}"; do
  mount_at "$root$d" --bind "$d"
done
cp -L /etc/resolv.conf "$root/etc/resolv.conf" 2>/dev/null || true

# The command runs in its own session so that INT/TERM reach all of it (a build, mpirun);
# the mounts go once it has ended.
setsid chroot "$root" /usr/bin/env -i PATH=/usr/local/sbin:/usr/local/bin:/usr/sbin:/usr/bin:/sbin:/bin \
  HOME=/root LC_ALL=C.UTF-8 TERM=dumb "$@" &
child=$!
trap 'kill -TERM -- "-$child" 2>/dev/null || true' INT TERM HUP
rc=0
while :; do
  wait "$child" && rc=0 || rc=$?
  kill -0 "$child" 2>/dev/null || break      # still running: wait was cut short by a signal
done
exit "$rc"

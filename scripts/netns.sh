#!/bin/sh
# Runs a command inside a private network namespace that has only lo, set up for multicast, so
# that what it sends (LCM multicast and its IGMP join, DDS discovery and data) can never leave this
# host or meet another program on it. Where a namespace cannot be made, exits 77 (ctest's
# SKIP_RETURN_CODE) with the reason. The command's exit status is the script's.
#
# usage: netns.sh COMMAND [ARGS...]
set -u
skip() { echo "netns.sh: skipped: $*"; exit 77; }
[ $# -ge 1 ] || { echo "usage: netns.sh COMMAND [ARGS...]" >&2; exit 2; }

if [ "${PAMOR_NETNS_INSIDE:-}" != 1 ]; then
  command -v unshare >/dev/null || skip "unshare not found (util-linux)"
  command -v ip >/dev/null || skip "ip not found (iproute2)"
  if unshare -n true 2>/dev/null; then ns="unshare -n"
  elif unshare -r -n true 2>/dev/null; then ns="unshare -r -n"
  else skip "cannot make a private network namespace here (unshare -n is not permitted)"; fi
  exec env PAMOR_NETNS_INSIDE=1 $ns sh "$0" "$@"
fi

ip link set lo up && ip link set lo multicast on && ip route add 224.0.0.0/4 dev lo ||
  skip "cannot set up lo for multicast in the namespace"
if [ "$(ip -o link show | grep -vc ': lo:')" -ne 0 ]; then
  echo "netns.sh: FAILED: the namespace has an interface besides lo"; exit 1
fi
exec "$@"

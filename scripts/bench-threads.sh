#!/bin/sh
# The worker pool on a machine shared with other work: per-primitive time of the small preset with
# 1 and 2 threads, on an idle machine and with a busy loop pinned to the second core, for one pamor
# binary or, to compare, two measured in the same run (docs/performance.md, "Threads on a shared
# machine").
#   scripts/bench-threads.sh [BEFORE_PAMOR] AFTER_PAMOR [PRIMITIVES]
set -eu
if [ $# -ge 2 ] && [ -x "$2" ]; then BINS="$1 $2"; shift 2; else BINS="${1:-build/tools/pamor}"; shift $(( $# > 0 ? 1 : 0 )); fi
N=${1:-30}
command -v taskset >/dev/null || { echo "bench-threads: needs taskset (util-linux)" >&2; exit 2; }
[ "$(nproc)" -ge 2 ] || { echo "bench-threads: needs 2 cores" >&2; exit 2; }
run() { # binary threads label
  "$1" bench --preset small --threads "$2" --primitives "$N" --json | /usr/bin/python3 -c "import json, sys
j = json.load(sys.stdin); m = j['ms_per_primitive']
print('%-40s threads %s: min %5.1f  median %5.1f  max %6.1f ms  (floor %.2f ms)' % (sys.argv[1], sys.argv[2], m['min'], m['median'], m['max'], j['floor_ms']))" "$3" "$2"
}
HOG=
trap 'if [ -n "$HOG" ]; then kill "$HOG" 2>/dev/null; fi' EXIT
for mode in idle busy; do
  if [ $mode = busy ]; then taskset -c 1 sh -c 'while :; do :; done' & HOG=$!; fi
  for bin in $BINS; do
    run "$bin" 1 "$mode $bin"
    run "$bin" 2 "$mode $bin"
  done
  if [ -n "$HOG" ]; then kill "$HOG"; HOG=; fi
done

#!/bin/bash
# The CPU variants of a dispatching pamor (PAMOR_CPU_DISPATCH=ON; each forced with PAMOR_CPU) and,
# optionally, a pamor compiled for this machine (-march=native), back to back in rounds: what the
# one-binary build costs against a native one, per variant. One JSON object per run, then a summary
# (median of the runs' medians, range, ratio to each run's own floor). Variants the CPU lacks are
# refused by the launcher and reported as skipped. With --before, each variant of another
# dispatching pamor (e.g. the previous commit's build) runs right after the same variant of this
# one, as "<variant>-before": a change measured back to back, variant by variant.
#
#   bench/variants.sh [--rounds N] [--configs "PRESET THREADS PRECISION,..."] [--before DISPATCH_PAMOR] DISPATCH_PAMOR [NATIVE_PAMOR]
#   e.g. bench/variants.sh --rounds 3 build-dispatch/tools/pamor build/tools/pamor
#        bench/variants.sh --configs "paper 1 int8,paper 1 bf16" build-vnni/tools/pamor
#        bench/variants.sh --configs "paper 1 int8" --before ../old/build-d512/tools/pamor build-d512/tools/pamor
set -euo pipefail
rounds=3
configs="paper 1 fp32,small 1 fp32"
before=""
usage='usage: bench/variants.sh [--rounds N] [--configs "PRESET THREADS PRECISION,..."] [--before DISPATCH_PAMOR] DISPATCH_PAMOR [NATIVE_PAMOR]'
while [ $# -gt 0 ]; do
  case $1 in
    --rounds) rounds=$2; shift 2 ;;
    --configs) configs=$2; shift 2 ;;
    --before) before=$2; shift 2 ;;
    *) break ;;
  esac
done
dispatch=${1:?$usage}
native=${2:-}
variants=$(ls "$(dirname "$dispatch")"/pamor-cli-*.so 2>/dev/null | sed 's/.*pamor-cli-//; s/\.so$//' | sort)
[ -n "$variants" ] || { echo "variants.sh: no pamor-cli-*.so beside $dispatch (configure with -DPAMOR_CPU_DISPATCH=ON)" >&2; exit 2; }
out=$(mktemp)
trap 'rm -f "$out"' EXIT
echo "# $(grep -m1 'model name' /proc/cpuinfo | cut -d: -f2 | sed 's/^ //'), $(nproc) CPUs"
for round in $(seq 1 "$rounds"); do
  IFS=, read -r -a cfgs <<< "$configs"
  for cfg in "${cfgs[@]}"; do
    read -r preset threads precision <<< "$cfg"
    builds=()
    for v in $variants; do
      builds+=("$v")
      if [ -n "$before" ]; then builds+=("$v-before"); fi
    done
    if [ -n "$native" ]; then builds+=(native); fi
    for v in "${builds[@]}"; do
      case $v in
        native) cmd=("$native") ;;
        *-before) cmd=(env PAMOR_CPU="${v%-before}" "$before") ;;
        *) cmd=(env PAMOR_CPU="$v" "$dispatch") ;;
      esac
      if ! json=$("${cmd[@]}" bench --preset "$preset" --threads "$threads" --precision "$precision" --primitives 10 --json 2>/dev/null | tail -1); then
        echo "# $v: skipped (this CPU lacks it)"; continue
      fi
      echo "{\"round\": $round, \"build\": \"$v\", \"utc\": \"$(date -u +%H:%M:%S)\", \"load\": $(cut -d' ' -f1 /proc/loadavg), \"bench\": $json}" | tee -a "$out"
    done
  done
done
/usr/bin/python3 "$(dirname "$0")/summarize.py" "$out"

#!/bin/bash
# The issue-3 benchmark table in rounds: every configuration of docs/performance.md, once per round,
# with an optional second `pamor` binary (e.g. the previous commit's) run right before each one, so
# every pair is measured back to back. Prints one JSON object per run (the bench's own, wrapped with
# round, build, UTC time and load), then a summary over the rounds (median of the runs' medians,
# range, ratio to each run's floor).
#
#   bench/rounds.sh [--rounds N] [--baseline OTHER_PAMOR] [PAMOR]      (default: build/tools/pamor, 3 rounds)
#
# Needs /usr/bin/python3 for the summary. This machine is shared: compare only rows of one call.
set -euo pipefail
rounds=3
baseline=""
while [ $# -gt 0 ]; do
  case "$1" in
    --rounds) rounds="$2"; shift 2 ;;
    --baseline) baseline="$2"; shift 2 ;;
    -h|--help) sed -n 2,10p "$0"; exit 0 ;;
    *) break ;;
  esac
done
pamor="${1:-build/tools/pamor}"
[ -x "$pamor" ] || { echo "rounds.sh: no pamor binary at $pamor (build it first: ./scripts/demo.sh)" >&2; exit 2; }
[ -z "$baseline" ] || [ -x "$baseline" ] || { echo "rounds.sh: no baseline binary at $baseline" >&2; exit 2; }

out=$(mktemp)
trap 'rm -f "$out"' EXIT
configs=("paper 1 fp32" "paper 1 bf16" "paper 1 int8" "paper 2 fp32" "small 1 fp32" "small 2 fp32")
for round in $(seq 1 "$rounds"); do
  for cfg in "${configs[@]}"; do
    read -r preset threads precision <<< "$cfg"
    for build in ${baseline:+baseline} current; do
      bin="$pamor"; [ "$build" = baseline ] && bin="$baseline"
      json=$("$bin" bench --preset "$preset" --threads "$threads" --precision "$precision" --primitives 10 --json 2>/dev/null | tail -1)
      echo "{\"round\": $round, \"build\": \"$build\", \"utc\": \"$(date -u +%H:%M:%S)\", \"load\": $(cut -d' ' -f1 /proc/loadavg), \"bench\": $json}" | tee -a "$out"
    done
  done
done

/usr/bin/python3 "$(dirname "$0")/summarize.py" "$out"

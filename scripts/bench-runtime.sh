#!/bin/sh
# The runtime's timing over LCM (docs/runtime.md, "Measured"): `pamor serve` on one core (taskset
# -c 0) streams the model at --rate for --minutes while a client sends a command every 5 s
# (valence and arousal alternating between two corners, a new prompt every 30 s) and lcm-logger
# records everything. Reported: command-to-effect latency (logger time of the command to logger
# time of the first frame whose command counter includes it), frame jitter (intervals of the
# frames' publish times against 1 / rate), serve's CPU use, deadline misses.
#
# Runs inside a private network namespace with only lo (as the tests do): no packet leaves it.
#   scripts/bench-runtime.sh [--minutes N] [--rate HZ] [--model DIR] [--pamor EXE] [--out DIR]
set -eu
cd "$(dirname "$0")/.."
minutes=10 rate=50 model=weights/pamor-small pamor=build/tools/pamor out=build/bench-runtime
while [ $# -gt 0 ]; do
  case $1 in
    --minutes) minutes=$2; shift 2 ;;
    --rate) rate=$2; shift 2 ;;
    --model) model=$2; shift 2 ;;
    --pamor) pamor=$2; shift 2 ;;
    --out) out=$2; shift 2 ;;
    *) echo "usage: $0 [--minutes N] [--rate HZ] [--model DIR] [--pamor EXE] [--out DIR]" >&2; exit 2 ;;
  esac
done
if [ "${PAMOR_BENCH_INSIDE:-}" != 1 ]; then
  command -v lcm-logger >/dev/null || { echo "bench-runtime: needs lcm-logger (scripts/setup-debian.sh lcm)" >&2; exit 1; }
  [ -x "$pamor" ] || { echo "bench-runtime: no $pamor (build first)" >&2; exit 1; }
  exec env PAMOR_BENCH_INSIDE=1 sh "$(dirname "$0")/netns.sh" sh "$0" --minutes "$minutes" --rate "$rate" --model "$model" --pamor "$pamor" --out "$out"
fi
URL='udpm://239.255.76.67:7667?ttl=0'
rm -rf "$out" && mkdir -p "$out"
lcm-logger -f --lcm-url="$URL" "$out/run.lcmlog" >"$out/logger.out" 2>&1 &
logger=$!
sleep 0.5
seconds=$(awk "BEGIN { print $minutes * 60 }")
taskset -c 0 "$pamor" serve --model "$model" --transport lcm --lcm-url "$URL" --rate "$rate" --prompt "walk forward" >"$out/serve.out" 2>&1 &
serve=$!
until grep -q '^primitive' "$out/serve.out" 2>/dev/null; do kill -0 $serve || { cat "$out/serve.out"; exit 1; }; sleep 0.1; done
start=$(date +%s)
k=0
prompts="walk forward|wave right hand|bow|dance"
while [ $(( $(date +%s) - start )) -lt "${seconds%.*}" ]; do
  sleep 5
  k=$((k + 1))
  if [ $((k % 2)) -eq 0 ]; then v=0.7 a=0.6; else v=-0.7 a=-0.6; fi
  if [ $((k % 6)) -eq 0 ]; then
    p=$(echo "$prompts" | cut -d'|' -f$(( (k / 6) % 4 + 1 )))
    taskset -c 1 "$pamor" send --lcm-url "$URL" --valence $v --arousal $a --prompt "$p" >/dev/null
  else
    taskset -c 1 "$pamor" send --lcm-url "$URL" --valence $v --arousal $a >/dev/null
  fi
done
sleep 1.5  # the last command takes effect before the end
cpu_ticks=$(awk '{ print $14 + $15 }' /proc/$serve/stat)
wall=$(( $(date +%s) - start ))
kill -TERM $serve; wait $serve || true
sleep 0.3
kill -INT $logger; wait $logger || true
"$pamor" log2csv "$out/run.lcmlog" --out "$out/motion.csv" --stream "$out/stream.csv" >"$out/log2csv.out"
/usr/bin/python3 scripts/bench_runtime_report.py "$out" "$rate" "$cpu_ticks" "$(getconf CLK_TCK)" "$wall"

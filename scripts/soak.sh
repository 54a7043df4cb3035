#!/usr/bin/env bash
# The soak run (docs/reliability.md): for N minutes, inside a private network namespace (only lo),
#   - `pamor serve` (the shipped small model, one thread, 50 Hz over LCM, the web view on, recording
#     its commands) while a client sends a random command every 0.5-5 s with `pamor send`: prompts,
#     affect, guidance, hold/resume, reset;
#   - `pamor g1 --mode lowcmd` driving `pamor sim` (the MuJoCo G1, held by its band) over DDS at
#     500 Hz, taking the same commands;
#   - lcm-logger recording serve's stream.
# Every 5 s it samples each program's resident memory. At the end (SIGTERM to all) it checks:
# exit status 0 everywhere; resident memory flat after the warm-up (the first 60 s, or a fifth of a
# shorter run): growth at most 2 MiB per program; no non-finite frame; no gap in the frame sequence
# and its rate within 1 % of 50 Hz; every command sent was applied or refused, none lost; g1 sent
# at least 98 % of its 500 Hz lowcmd messages and the simulator rejected none. Deadline misses,
# g1's late ticks and state timeouts are counted, each deadline miss listed with the generation
# time of the late primitive.
#
#   scripts/soak.sh [--minutes N] [--build DIR] [--out DIR]     (default 5 minutes, build/, soak/)
# Prints the figures and writes them to OUT/report.txt; exit 1 on a failed check.
set -euo pipefail
cd "$(dirname "$0")/.."
minutes=5 build=build out=soak
while [ $# -gt 0 ]; do
  case $1 in
    --minutes) minutes=$2; shift 2 ;;
    --build) build=$2; shift 2 ;;
    --out) out=$2; shift 2 ;;
    *) echo "usage: scripts/soak.sh [--minutes N] [--build DIR] [--out DIR]" >&2; exit 2 ;;
  esac
done
if [ "${PAMOR_NETNS_INSIDE:-}" != 1 ]; then
  exec sh scripts/netns.sh bash "$0" --minutes "$minutes" --build "$build" --out "$out"
fi
case $build in /*) ;; *) build=$PWD/$build ;; esac
PAMOR=$build/tools/pamor
MODEL=$PWD/weights/pamor-small
LOGGER=$(command -v lcm-logger || true)
[ -x "$PAMOR" ] || { echo "soak: $PAMOR not built (scripts/test.sh builds it)"; exit 1; }
[ -n "$LOGGER" ] || { echo "soak: lcm-logger not found (scripts/setup-debian.sh lcm)"; exit 1; }
seconds=$(awk -v m="$minutes" 'BEGIN { printf "%d", m * 60 }')
[ "$seconds" -ge 60 ] || { echo "soak: --minutes must give at least 60 s"; exit 2; }
warmup=$((seconds / 5 < 60 ? seconds / 5 : 60))
URL='udpm://239.255.76.67:7667?ttl=0'
rm -rf "$out" && mkdir -p "$out"
failures=0
check() { if eval "$2"; then echo "ok:   $1"; else echo "FAIL: $1"; failures=$((failures + 1)); fi; }

"$LOGGER" -f --lcm-url="$URL" "$out/stream.lcmlog" >"$out/logger.out" 2>&1 &
logger=$!
sleep 0.5
"$PAMOR" serve --model "$MODEL" --transport lcm --lcm-url "$URL" --rate 50 --threads 1 --prompt walk \
  --http 127.0.0.1:8790 --record "$out/commands.jsonl" >"$out/serve.out" 2>&1 &
serve=$!
"$PAMOR" sim --domain 9 --iface lo --band --duration $((seconds + 30)) --model "$MODEL" >"$out/sim.out" 2>&1 &
sim=$!
sleep 1
"$PAMOR" g1 --model "$MODEL" --prompt walk --mode lowcmd --domain 9 --iface lo --lcm-url "$URL" --threads 1 \
  </dev/null >"$out/g1.out" 2>&1 &
g1=$!
for i in $(seq 1 300); do grep -q '^primitive' "$out/serve.out" && break; sleep 0.1; done

# The client and the memory sampler, until the time is up.
prompts=("walk" "walk backward" "turn left" "wave right hand" "wave both hands" "raise left hand" "bow" "dance" "guide" "run")
rand() { awk -v seed="$RANDOM$RANDOM" -v lo="$1" -v hi="$2" 'BEGIN { srand(seed); printf "%.3f", lo + (hi - lo) * rand() }'; }
rss() { awk '/^VmRSS/ { print $2 }' "/proc/$1/status" 2>/dev/null || echo 0; }
echo "t_s,serve_kib,g1_kib,sim_kib" >"$out/rss.csv"
sent=0 send_failed=0 start=$SECONDS next_sample=0 next_command=0
while [ $((SECONDS - start)) -lt "$seconds" ]; do
  now=$((SECONDS - start))
  if [ "$now" -ge "$next_sample" ]; then
    echo "$now,$(rss $serve),$(rss $g1),$(rss $sim)" >>"$out/rss.csv"
    next_sample=$((next_sample + 5))
  fi
  if [ "$now" -ge "$next_command" ]; then
    case $((RANDOM % 8)) in
      0 | 1) args=(--valence "$(rand -1 1)" --arousal "$(rand -1 1)") ;;  # (send refuses values beyond [-1, 1] itself)
      2) args=(--prompt "${prompts[$((RANDOM % ${#prompts[@]}))]}") ;;
      3) args=(--prompt "${prompts[$((RANDOM % ${#prompts[@]}))]}" --valence "$(rand -1 1)") ;;
      4) args=(--guidance "$(rand 0 6),$(rand 0 4),$(rand 0 4)") ;;
      5) args=(--hold) ;;
      6) args=(--resume) ;;
      7) args=(--reset) ;;
    esac
    if "$PAMOR" send --lcm-url "$URL" "${args[@]}" >>"$out/send.out" 2>&1; then sent=$((sent + 1)); else send_failed=$((send_failed + 1)); fi
    next_command=$((now + $(awk -v s="$(rand 0.5 5)" 'BEGIN { printf "%d", s + 0.5 }')))
  fi
  sleep 0.25
done
"$PAMOR" send --lcm-url "$URL" --resume >>"$out/send.out" 2>&1 && sent=$((sent + 1))  # end playing
sleep 1
kill -TERM $serve $g1
serve_rc=0 g1_rc=0 sim_rc=0
wait $serve || serve_rc=$?
wait $g1 || g1_rc=$?
kill -TERM $sim
wait $sim || sim_rc=$?
sleep 0.3
kill -INT $logger
wait $logger || true

report() {
  echo "soak: $minutes min on $(lscpu | sed -n 's/^Model name: *//p' | head -1), $(nproc) cores, $(date -u +%Y-%m-%dT%H:%MZ)"
  check "serve exited 0 on SIGTERM (rc $serve_rc)" '[ $serve_rc -eq 0 ]'
  check "g1 exited 0 on SIGTERM (rc $g1_rc)" '[ $g1_rc -eq 0 ]'
  check "sim exited 0 on SIGTERM (rc $sim_rc)" '[ $sim_rc -eq 0 ]'
  line=$(grep '^stopped' "$out/serve.out" || echo "")
  echo "serve: $line"
  frames=$(sed -n 's/.*: \([0-9]*\) frames.*/\1/p' <<<"$line")
  misses=$(sed -n 's/.* \([0-9]*\) deadline misses.*/\1/p' <<<"$line")
  nonfinite=$(sed -n 's/.* \([0-9]*\) non-finite frames.*/\1/p' <<<"$line")
  applied=$(sed -n 's/.*commands \([0-9]*\) applied, \([0-9]*\) rejected, \([0-9]*\) dropped.*/\1 \2 \3/p' <<<"$line")
  read -r n_applied n_rejected n_dropped <<<"${applied:-x x x}"
  check "no non-finite frame (${nonfinite:-?} replaced)" '[ "${nonfinite:-1}" -eq 0 ]'
  check "every command sent ($sent, $send_failed failed to send) was applied ($n_applied) or refused ($n_rejected), none dropped ($n_dropped)" \
    '[ "$send_failed" -eq 0 ] && [ $((n_applied + n_rejected)) -eq "$sent" ] && [ "$n_dropped" -eq 0 ]'
  echo "deadline misses: ${misses:-?} in ${frames:-?} frames"
  if [ "${misses:-0}" -gt 0 ]; then
    awk '/^primitive/ { m = $(NF - 2); if (m > prev) printf "  miss before primitive %d: it took %s ms to generate (load average then: see rss.csv times)\n", $2, $3; prev = m }' "$out/serve.out"
  fi
  awk '/^primitive/ { n++; s += $3; if ($3 > mx) mx = $3 } END { printf "generation: %d primitives, mean %.1f ms, max %.1f ms (the budget: 400 ms, the lead 200 ms)\n", n, s / n, mx }' "$out/serve.out"
  "$PAMOR" log2csv "$out/stream.lcmlog" --out "$out/motion.csv" --stream "$out/stream.csv" >"$out/log2csv.out" 2>&1 || echo "log2csv failed: $(cat "$out/log2csv.out")"
  check "the logged stream has no gap in its sequence ($(grep '^gaps' "$out/log2csv.out" || echo 'no log2csv'))" "grep -q '^gaps: 0 ' '$out/log2csv.out'"
  rate=$(awk -F, 'NR == 2 { s0 = $1; u0 = $2 } NR > 1 { s = $1; u = $2 } END { if (u > u0) printf "%.3f", (s - s0) * 1e6 / (u - u0); else print 0 }' "$out/stream.csv")
  check "the frame rate from the senders' time stamps, $rate Hz, is within 1 % of 50 Hz" "awk -v r=$rate 'BEGIN { exit !(r > 49.5 && r < 50.5) }'"
  bad=$(awk -F, 'NR > 1 { for (i = 1; i <= NF; i++) if ($i !~ /^-?[0-9.e+-]+$/) { n++; break } } END { print n + 0 }' "$out/motion.csv")
  check "every logged frame's values are finite numbers ($bad rows are not)" '[ "$bad" -eq 0 ]'
  # Resident memory: growth after the warm-up, per program.
  for col in 2:serve 3:g1 4:sim; do
    c=${col%%:*} name=${col#*:}
    g=$(awk -F, -v c="$c" -v w="$warmup" 'NR > 1 && $1 >= w { if (!base) { base = $c; t0 = $1 }; if ($c > mx) mx = $c; t = $1 }
      END { printf "%d %d %d %.0f", base, mx, mx - base, (t > t0) ? (mx - base) * 3600 / (t - t0) : 0 }' "$out/rss.csv")
    read -r base mx growth per_hour <<<"$g"
    check "$name resident memory flat after ${warmup} s: $((base / 1024)) MiB, at most $((mx / 1024)) MiB, growth $growth KiB ($per_hour KiB an hour; bound 2048 KiB)" '[ "$growth" -le 2048 ]'
  done
  g1line=$(grep -E '^stopped' "$out/g1.out" | tail -1 || echo "")
  echo "g1: $g1line"
  simline=$(grep 'sim stopped' "$out/sim.out" || echo "")
  echo "sim: $simline"
  # The 500 Hz loops. g1's schedule slips when a tick is late and is not made up twice, so its tick
  # count says whether the rate held; the simulator takes the newest command each step, so its
  # count of fresh commands also depends on how late its own steps were (reported, not checked).
  ticks=$(sed -n 's/^stopped ([a-z ]*): \([0-9]*\) ticks.*/\1/p' <<<"$g1line")
  check "g1 sent ${ticks:-0} rt/lowcmd messages: at least 98 % of 500 Hz x ${seconds} s" '[ "${ticks:-0}" -ge $((seconds * 490)) ]'
  lowcmd=$(sed -n 's|.*rt/lowcmd \([0-9]*\) ok, \([0-9]*\) rejected.*|\1 \2|p' <<<"$simline")
  read -r ok rejected <<<"${lowcmd:-0 1}"
  steps=$(sed -n 's/^sim stopped ([a-z ]*): \([0-9]*\) steps.*/\1/p' <<<"$simline")
  check "the simulator rejected none of the rt/lowcmd messages ($rejected); it had a fresh one in $ok of its ${steps:-?} steps" '[ "$rejected" -eq 0 ] && [ "$ok" -gt 0 ]'
  sed -n 's/.*\(holds [0-9]*, damps [0-9]*\).*\(state timeouts [0-9]*\).*\(late ticks [0-9]* (worst [0-9.]* ms)\).*/g1: \1 (the last of each at the final stop), \2, \3/p' <<<"$g1line"
  commands_logged=$(grep -c '"step"' "$out/commands.jsonl" 2>/dev/null || echo 0)
  check "serve --record logged the $n_applied applied commands ($commands_logged)" '[ "$commands_logged" -eq "$n_applied" ]'
  echo "soak: $failures failed check(s)"
  [ "$failures" -eq 0 ]
}
report | tee "$out/report.txt"   # pipefail: the report's status

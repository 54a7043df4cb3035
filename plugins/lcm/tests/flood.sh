#!/bin/sh
# A command source flooding `pamor serve` (docs/reliability.md): lcm_flood publishes 10,000
# messages a second on PAMOR_COMMAND for 3 s (half valid affect commands, the rest NaN affect,
# random bytes and truncated messages) while serve streams at 50 Hz and lcm-logger records the
# stream. The stream must not notice: no gap in its sequence, its rate within 1 % of 50 Hz, exit 0
# on SIGTERM. The flood is counted (received, bad, commands dropped for a full queue), and a
# command sent after it still takes effect.
#
# Inside a private network namespace (scripts/netns.sh). usage: flood.sh PAMOR LCM_FLOOD LCM_LOGGER MODEL_DIR WORK_DIR
set -u
. "$(dirname "$0")/common.sh"
PAMOR=$1 FLOOD=$2 LOGGER=$3 MODEL=$4 WORK=$5
fail() { echo "flood: FAILED: $*"; [ -f "$WORK/serve.out" ] && grep -v '^primitive' "$WORK/serve.out" | sed 's/^/  serve| /' | tail -12; exit 1; }
[ "${PAMOR_NETNS_INSIDE:-}" = 1 ] || { echo "flood: skipped: run me through scripts/netns.sh"; exit 77; }
URL='udpm://239.255.76.67:7667?ttl=0'
rm -rf "$WORK" && mkdir -p "$WORK" || fail "cannot make $WORK"
"$LOGGER" -f -c PAMOR_FRAME --lcm-url="$URL" "$WORK/stream.lcmlog" >"$WORK/logger.out" 2>&1 &
logger=$!
sleep 0.5
"$PAMOR" serve --model "$MODEL" --transport lcm --lcm-url "$URL" --rate 50 --prompt walk >"$WORK/serve.out" 2>"$WORK/serve.err" &
serve=$!
wait_streaming "$WORK/serve.out" $serve || fail "$why"
sleep 1
"$FLOOD" "$URL" 10000 3 >"$WORK/flood.out" 2>&1 || fail "lcm_flood: $(cat "$WORK/flood.out")"
cat "$WORK/flood.out"
sleep 1
"$PAMOR" send --lcm-url "$URL" --valence 0.9 --arousal -0.9 >/dev/null || fail "pamor send after the flood"
sleep 1.5
kill -TERM $serve
wait $serve || fail "serve exited $? after SIGTERM"
sleep 0.3
kill -INT $logger
wait $logger
line=$(grep '^stopped' "$WORK/serve.out")
echo "serve: $line"
lines=$(wc -l <"$WORK/serve.err")
echo "serve's stderr: $lines lines for the refused messages (at most 5 a second, and a count of the rest)"
[ "$lines" -le 60 ] || fail "serve wrote $lines lines to stderr in a 3 s flood (at most 5 a second, plus the counts)"
grep -q 'more dropped messages on PAMOR_COMMAND' "$WORK/serve.err" || fail "no count of the messages not shown"
grep -q 'commanded v +0.90 a -0.90' "$WORK/serve.out" || fail "the command sent after the flood did not take effect"
sent=$(sed -n 's/^lcm_flood: \([0-9]*\) messages.*/\1/p' "$WORK/flood.out")
received=$(echo "$line" | sed -n 's/.*LCM messages \([0-9]*\) received, \([0-9]*\) bad.*/\1/p')
bad=$(echo "$line" | sed -n 's/.*LCM messages [0-9]* received, \([0-9]*\) bad.*/\1/p')
[ "${sent:-0}" -ge 25000 ] || fail "the flood sent only ${sent:-0} messages in 3 s"
[ "${received:-0}" -ge $((sent / 2)) ] || fail "serve received ${received:-0} of $sent messages"
[ "${bad:-0}" -ge $((received / 4)) ] || fail "only ${bad:-0} of ${received:-0} counted bad (half of the flood is malformed)"
"$PAMOR" log2csv "$WORK/stream.lcmlog" --out "$WORK/motion.csv" --stream "$WORK/stream.csv" >"$WORK/log2csv.out" 2>&1 || fail "log2csv: $(cat "$WORK/log2csv.out")"
grep -q '^gaps: 0 ' "$WORK/log2csv.out" || fail "the stream has gaps under the flood: $(grep '^gaps' "$WORK/log2csv.out")"
awk -F, 'NR == 2 { s0 = $1; u0 = $2 } NR > 1 { s = $1; u = $2 } END { r = (s - s0) * 1e6 / (u - u0); printf "stream: %d frames at %.3f Hz through the flood\n", s - s0 + 1, r; exit !(r > 49.5 && r < 50.5) }' \
  "$WORK/stream.csv" || fail "the frame rate left 50 Hz +- 1 %"
echo "flood: passed"

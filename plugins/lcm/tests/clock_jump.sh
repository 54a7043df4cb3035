#!/bin/sh
# The wall clock jumping while `pamor serve` streams (docs/reliability.md): libfaketime moves the
# process's CLOCK_REALTIME (what NTP stepping the clock does; the monotonic clock is left alone,
# as the kernel does) 1 h forward 2 s into the stream and 2 h back 2 s later. Everything that
# schedules uses the monotonic clock, so the stream must not notice: 300 frames at 50 Hz in 6 s of
# the test's own (real) clock, no gap in the sequence, and the senders' time stamps, which are
# wall-clock, show the two jumps and nothing else (every other step 20 ms).
#
# Inside a private network namespace (scripts/netns.sh). usage: clock_jump.sh PAMOR LCM_LOGGER MODEL_DIR WORK_DIR
set -u
. "$(dirname "$0")/common.sh"
PAMOR=$1 LOGGER=$2 MODEL=$3 WORK=$4
fail() { echo "clock_jump: FAILED: $*"; [ -f "$WORK/serve.out" ] && grep -v '^primitive' "$WORK/serve.out" | sed 's/^/  serve| /' | tail -8; exit 1; }
skip() { echo "clock_jump: skipped: $*"; exit 77; }
[ "${PAMOR_NETNS_INSIDE:-}" = 1 ] || skip "run me through scripts/netns.sh"
FT=$(ls /usr/lib/*/faketime/libfaketimeMT.so.1 2>/dev/null | head -1)
[ -n "$FT" ] || skip "libfaketime not found (apt-get install faketime; scripts/setup-debian.sh lcm)"
URL='udpm://239.255.76.67:7667?ttl=0'
rm -rf "$WORK" && mkdir -p "$WORK" || fail "cannot make $WORK"
echo "+0" >"$WORK/offset"
"$LOGGER" -f -c PAMOR_FRAME --lcm-url="$URL" "$WORK/stream.lcmlog" >"$WORK/logger.out" 2>&1 &
logger=$!
sleep 0.5
FAKETIME_TIMESTAMP_FILE="$WORK/offset" FAKETIME_NO_CACHE=1 FAKETIME_DONT_FAKE_MONOTONIC=1 LD_PRELOAD="$FT" \
  "$PAMOR" serve --model "$MODEL" --transport lcm --lcm-url "$URL" --rate 50 --prompt walk --duration 6 >"$WORK/serve.out" 2>&1 &
serve=$!
wait_streaming "$WORK/serve.out" $serve || fail "$why"
t0=$(date +%s.%N)
sleep 2
echo "+3600" >"$WORK/offset"
sleep 2
echo "-3600" >"$WORK/offset"
wait $serve || fail "serve exited $?"
t1=$(date +%s.%N)
sleep 0.3
kill -INT $logger
wait $logger
grep -q '^stopped (duration): 300 frames' "$WORK/serve.out" || fail "not 300 frames: $(grep '^stopped' "$WORK/serve.out")"
"$PAMOR" log2csv "$WORK/stream.lcmlog" --fps 50 --out "$WORK/motion.csv" --stream "$WORK/stream.csv" >"$WORK/log2csv.out" 2>&1 || fail "log2csv: $(cat "$WORK/log2csv.out")"
grep -q '^gaps: 0 ' "$WORK/log2csv.out" || fail "the stream has gaps: $(grep '^gaps' "$WORK/log2csv.out")"
awk -v t0="$t0" -v t1="$t1" 'BEGIN { w = t1 - t0; printf "streamed for %.2f s of real time after the first primitive line\n", w; exit !(w > 5.2 && w < 6.6) }' ||
  fail "the stream did not take 6 s of real time"
awk -F, 'NR > 2 { d = ($2 - u) / 1e6; if (d > 3000) fw++; else if (d < -3000) bw++; else { n++; if (d < 0.015 || d > 0.025) odd++ } } NR > 1 { u = $2 }
  END { printf "time stamps: %d steps of 20 ms (%d outside 15-25 ms), %d jump forward, %d back\n", n, odd, fw, bw; exit !(fw == 1 && bw == 1 && odd <= 3) }' \
  "$WORK/stream.csv" || fail "the senders' time stamps"
echo "clock_jump: passed"

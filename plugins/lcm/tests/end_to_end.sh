#!/bin/sh
# End-to-end over UDP multicast (docs/lcm.md, "Testing"): lcm-logger records while `pamor serve`
# streams the shipped small model at 50 Hz for about 4 s and `pamor send` changes the valence
# half-way; serve is ended with SIGTERM, the logger with SIGINT; `pamor log2csv` reads the log
# back. Checks: the frame rate from utime within 1 % of 50 Hz, no gap in the sequence, the
# command's effect (the frames' command counter goes up, the commanded valence changes from some
# frame on, for good, and the measured valence, from the primitive after, rises by at least 0.3), and serve's exit status 0 on SIGTERM. Then a second run at 20 Hz whose
# frames must equal `pamor generate`'s for the same seed and conditions.
#
# All of it runs inside a private network namespace (scripts/netns.sh: unshare -n, only lo, set up
# for multicast), so not a packet reaches a real network, not even the IGMP join; where a namespace
# cannot be made the test is skipped (exit 77) with the reason.
#
# usage: end_to_end.sh PAMOR LCM_LOGGER MODEL_DIR WORK_DIR
set -u
PAMOR=$1 LOGGER=$2 MODEL=$3 WORK=$4
skip() { echo "lcm_end_to_end: skipped: $*"; exit 77; }
fail() { echo "lcm_end_to_end: FAILED: $*"; [ -f "$WORK/serve.out" ] && sed 's/^/  serve| /' "$WORK/serve.out" | tail -20; exit 1; }

# Inside the namespace scripts/netns.sh made: lo only, with the multicast route on it.
[ "${PAMOR_NETNS_INSIDE:-}" = 1 ] || skip "run me through scripts/netns.sh (a private network namespace)"
URL='udpm://239.255.76.67:7667?ttl=0'
rm -rf "$WORK" && mkdir -p "$WORK" || fail "cannot make $WORK"
LOG=$WORK/stream.lcmlog

"$LOGGER" -f --lcm-url="$URL" "$LOG" >"$WORK/logger.out" 2>&1 &
logger_pid=$!
sleep 0.5
"$PAMOR" serve --model "$MODEL" --transport lcm --lcm-url "$URL" --rate 50 --prompt "walk forward" --valence -0.5 --arousal 0 \
  >"$WORK/serve.out" 2>&1 &
serve_pid=$!
# Model loading takes a moment: count the 4 s from the first primitive printed.
i=0
until grep -q '^primitive' "$WORK/serve.out" 2>/dev/null; do
  if ! kill -0 $serve_pid 2>/dev/null; then
    wait $serve_pid; rc=$?
    kill -INT $logger_pid; wait $logger_pid
    grep -q 'no runtime player' "$WORK/serve.out" && skip "this pamor has no 'serve' (no runtime player when configured)"
    fail "serve exited with $rc before streaming"
  fi
  i=$((i + 1)); [ $i -lt 600 ] || { kill -KILL $serve_pid; fail "no primitive within 60 s"; }
  sleep 0.1
done
sleep 2
"$PAMOR" send --lcm-url "$URL" --valence 0.8 >"$WORK/send.out" 2>&1 || fail "pamor send failed: $(cat "$WORK/send.out")"
sleep 2
kill -TERM $serve_pid
wait $serve_pid; serve_rc=$?
sleep 0.3
kill -INT $logger_pid
wait $logger_pid
[ $serve_rc -eq 0 ] || fail "serve exited with $serve_rc on SIGTERM (expected 0)"
grep -q '^stopped (signal)' "$WORK/serve.out" || fail "serve did not report a stop by signal"
grep -qE '^kernel (panels|rows)' "$WORK/serve.out" || fail "serve did not say which Linear kernel it runs"

"$PAMOR" log2csv "$LOG" --out "$WORK/motion.csv" --stream "$WORK/stream.csv" >"$WORK/log2csv.out" 2>&1 ||
  fail "log2csv: $(cat "$WORK/log2csv.out")"
cat "$WORK/log2csv.out"
grep -q '^gaps: 0 ' "$WORK/log2csv.out" || fail "the sequence has gaps: $(grep '^gaps' "$WORK/log2csv.out")"
[ "$(wc -l <"$WORK/motion.csv")" -ge 60 ] || fail "the motion CSV has fewer than 60 frames at 20 Hz"

# stream.csv: sequence,utime,primitive,state,valence,arousal,valence_measured,arousal_measured,command
awk -F, 'NR == 1 { next }
  NR == 2 { s0 = $1; u0 = $2; v0 = $5; c0 = $9 }
  NR > 2 && $1 != prev + 1 { printf "gap after sequence %d\n", prev; bad = 1 }
  { if (NR > 2 && changed && ($5 < 0.79 || $5 > 0.81)) { printf "valence went back at sequence %d\n", $1; bad = 1 }
    if (!changed && $5 > 0.79 && $5 < 0.81) { changed = 1; at = $1 }
    if (!changed) { mb += $7; nb++ } else if ($1 >= at + 25) { ma += $7; na++ }  # measured, from a primitive after the change
    prev = $1; u = $2; c = $9; n++ }
  END {
    rate = (prev - s0) * 1e6 / (u - u0)
    printf "frames %d, rate from utime %.3f Hz, valence %.2f -> 0.8 from sequence %s, command counter %d -> %d\n", n, rate, v0, at, c0, c
    if (n < 150) { print "fewer than 150 frames"; bad = 1 }
    if (rate < 49.5 || rate > 50.5) { print "rate not within 1 % of 50 Hz"; bad = 1 }
    if (v0 > -0.49 || v0 < -0.51) { print "first frame not at valence -0.5"; bad = 1 }
    if (!changed) { print "the commanded valence never became 0.8"; bad = 1 }
    if (c <= c0) { print "the command counter did not go up"; bad = 1 }
    if (nb > 0 && na > 0) printf "measured valence %.2f before the command, %.2f after\n", mb / nb, ma / na
    if (nb == 0 || na < 25 || ma / na < mb / nb + 0.3) { print "the measured valence did not follow the command"; bad = 1 }
    exit bad }' "$WORK/stream.csv" || fail "the recorded stream"

# What is streamed is what `pamor generate` writes: at 20 Hz the player's frames are the
# generator's poses (after the first primitive, which fades in from the standing pose), so the
# logged stream, read back at its own rate, equals a generate run with the same seed and conditions.
LOG2=$WORK/rate20.lcmlog
"$LOGGER" -f --lcm-url="$URL" "$LOG2" >"$WORK/logger2.out" 2>&1 &
logger_pid=$!
sleep 0.5
"$PAMOR" serve --model "$MODEL" --transport lcm --lcm-url "$URL" --rate 20 --seed 7 --prompt "walk forward" --valence -0.5 --arousal 0.3 \
  --duration 4 >"$WORK/serve20.out" 2>&1 || fail "serve --rate 20 --duration 4: $(tail -3 "$WORK/serve20.out")"
sleep 0.3
kill -INT $logger_pid
wait $logger_pid
"$PAMOR" log2csv "$LOG2" --fps 20 --out "$WORK/served20.csv" >"$WORK/log2csv20.out" 2>&1 || fail "log2csv: $(cat "$WORK/log2csv20.out")"
"$PAMOR" generate --model "$MODEL" --prompt "walk forward" --valence -0.5 --arousal 0.3 --seed 7 --seconds 3.2 \
  --out "$WORK/generated.csv" >"$WORK/generate.out" 2>&1 || fail "generate: $(cat "$WORK/generate.out")"
paste -d, "$WORK/served20.csv" "$WORK/generated.csv" | awk -F, '
  NR > 8 && NF == 72 { for (i = 1; i <= 36; i++) { d = $i - $(i + 36); if (d < 0) d = -d; if (d > worst) worst = d }; n++ }
  END { printf "served vs generated at 20 Hz: %d frames compared, largest difference %.2g\n", n, worst
        if (n < 50) { print "fewer than 50 frames to compare"; exit 1 }
        if (worst > 1e-4) { print "the stream is not the generated motion"; exit 1 } }' || fail "served vs generated"
echo "lcm_end_to_end: passed"

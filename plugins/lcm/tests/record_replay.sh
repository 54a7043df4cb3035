#!/bin/sh
# Record and replay (docs/runtime.md): `pamor serve --record` at 20 Hz while `pamor send` changes the
# affect, the prompt and the guidance, holds, resumes and resets at moments of the wall clock; then
# `pamor serve --replay` of that log with nobody sending. lcm-logger records both streams and
# `pamor log2csv` reads them back: the two motions must be the same, byte for byte, frame for frame.
# A log cut short (no end line) replays as far as it goes; a log of another preset, and a --seed
# that contradicts the log, are refused.
#
# Inside a private network namespace (scripts/netns.sh), like the other LCM tests.
# usage: record_replay.sh PAMOR LCM_LOGGER MODEL_DIR WORK_DIR
set -u
. "$(dirname "$0")/common.sh"
PAMOR=$1 LOGGER=$2 MODEL=$3 WORK=$4
skip() { echo "record_replay: skipped: $*"; exit 77; }
fail() { echo "record_replay: FAILED: $*"; for f in serve1.out serve2.out; do [ -f "$WORK/$f" ] && sed "s/^/  $f| /" "$WORK/$f" | tail -12; done; exit 1; }
[ "${PAMOR_NETNS_INSIDE:-}" = 1 ] || skip "run me through scripts/netns.sh (a private network namespace)"
URL='udpm://239.255.76.67:7667?ttl=0'
rm -rf "$WORK" && mkdir -p "$WORK" || fail "cannot make $WORK"

# serve_logged N ARGS...: serve at 20 Hz for 8 s with the logger running; the log is $WORK/runN.lcmlog.
start_logged() {
  n=$1; shift
  "$LOGGER" -f --lcm-url="$URL" "$WORK/run$n.lcmlog" >"$WORK/logger$n.out" 2>&1 &
  logger_pid=$!
  sleep 0.5
  "$PAMOR" serve --model "$MODEL" --transport lcm --lcm-url "$URL" --rate 20 --duration 8 "$@" >"$WORK/serve$n.out" 2>&1 &
  serve_pid=$!
  wait_streaming "$WORK/serve$n.out" $serve_pid || { kill -INT $logger_pid; fail "serve $n: $why"; }
}
finish_logged() {
  wait $serve_pid || fail "serve $n exited with $?"
  sleep 0.3
  kill -INT $logger_pid
  wait $logger_pid
  "$PAMOR" log2csv "$WORK/run$n.lcmlog" --fps 20 --out "$WORK/motion$n.csv" >"$WORK/log2csv$n.out" 2>&1 || fail "log2csv $n: $(cat "$WORK/log2csv$n.out")"
  grep -q ' 0 deadline misses' "$WORK/serve$n.out" ||
    fail "run $n missed deadlines ($(grep -o '[0-9]* deadline misses' "$WORK/serve$n.out")): its frames hold, so the comparison would not be of the generated motion"
}

start_logged 1 --seed 5 --prompt "walk forward" --valence -0.4 --record "$WORK/commands.jsonl"
send() { "$PAMOR" send --lcm-url "$URL" "$@" >>"$WORK/send.out" 2>&1 || fail "send $*"; sleep 0.7; }
send --valence 0.8
send --prompt "wave both hands" --arousal 0.6
send --guidance 3,1.5,1.5
send --hold
send --valence -0.8
send --resume
send --reset
send --arousal -0.7
finish_logged
[ -f "$WORK/commands.jsonl" ] && [ ! -f "$WORK/commands.jsonl.partial" ] || fail "no finished commands.jsonl"
commands=$(grep -c '"step"' "$WORK/commands.jsonl")
[ "$commands" -eq 8 ] || fail "the log holds $commands commands, 8 were sent: $(cat "$WORK/commands.jsonl")"
tail -1 "$WORK/commands.jsonl" | grep -q '"end":true' || fail "the log has no end line"

start_logged 2 --replay "$WORK/commands.jsonl"
finish_logged
grep -q '^replayed .*: 8 commands$' "$WORK/serve2.out" || fail "serve --replay did not report its 8 commands"
frames=$(($(wc -l <"$WORK/motion1.csv") - 1))
[ "$frames" -ge 150 ] || fail "only $frames frames recorded"
cmp -s "$WORK/motion1.csv" "$WORK/motion2.csv" || fail "the replayed motion differs from the recorded one: $(cmp "$WORK/motion1.csv" "$WORK/motion2.csv")"
echo "recorded and replayed: $frames frames at 20 Hz, byte for byte the same, through 8 commands"

# The refusals: a contradicting --seed, a log of another preset, a cut-short log replays.
"$PAMOR" serve --model "$MODEL" --transport lcm --lcm-url memq:// --replay "$WORK/commands.jsonl" --seed 9 --duration 1 >"$WORK/seed.out" 2>&1 &&
  fail "--seed 9 against a log of seed 5 was accepted"
grep -q -- '--seed differs from the replayed log' "$WORK/seed.out" || fail "contradicting --seed: $(cat "$WORK/seed.out")"
sed 's/"preset":"[a-z]*"/"preset":"paper"/' "$WORK/commands.jsonl" >"$WORK/paper.jsonl"
"$PAMOR" serve --model "$MODEL" --transport lcm --lcm-url memq:// --replay "$WORK/paper.jsonl" --duration 1 >"$WORK/preset.out" 2>&1 &&
  fail "a paper-preset log was replayed on the small model"
grep -q 'recorded with a paper model' "$WORK/preset.out" || fail "other preset: $(cat "$WORK/preset.out")"
awk '/"step"/ { n++ } { print } n == 3 { exit }' "$WORK/commands.jsonl" >"$WORK/cut.jsonl"
printf '{"step":99,"val' >>"$WORK/cut.jsonl"
"$PAMOR" serve --model "$MODEL" --transport lcm --lcm-url memq:// --replay "$WORK/cut.jsonl" --duration 1 >"$WORK/cut.out" 2>&1 ||
  fail "a cut-short log was refused: $(cat "$WORK/cut.out")"
grep -q 'replayed .*: 3 commands (the log was cut short' "$WORK/cut.out" || fail "cut-short log: $(tail -2 "$WORK/cut.out")"
echo "record_replay: passed"

#!/bin/sh
# A full disk while writing outputs (docs/reliability.md): inside a private mount namespace, a
# 96 KiB tmpfs that the outputs do not fit. Each command must fail with a message that names the
# file and leave nothing behind (no truncated file, no .partial), and a file of the same name
# that was there before must still hold its old contents. Then the same commands on a roomy tmpfs
# succeed (so the failures are the disk's).
#   full_disk.sh PAMOR MODEL_DIR CLIP_CSV        (run as root or in a user namespace: unshare -m)
set -u
PAMOR=$1 MODEL=$2 CLIP=$3
fail() { echo "full_disk: FAILED: $*"; exit 1; }
skip() { echo "full_disk: skipped: $*"; exit 77; }
if [ "${PAMOR_MOUNTNS_INSIDE:-}" != 1 ]; then
  if unshare -m true 2>/dev/null; then exec env PAMOR_MOUNTNS_INSIDE=1 unshare -m sh "$0" "$@"; fi
  if unshare -r -m true 2>/dev/null; then exec env PAMOR_MOUNTNS_INSIDE=1 unshare -r -m sh "$0" "$@"; fi
  skip "cannot make a private mount namespace here"
fi
D=$(mktemp -d)
mount -t tmpfs -o size=96k tmpfs "$D" 2>/dev/null || skip "cannot mount a tmpfs in the namespace"
# An 84 KiB filler leaves about 12 KiB: room for small files, not for the outputs.
head -c 86016 /dev/zero >"$D/filler"

# expect_full NAME OUTPUT COMMAND...: the command fails, says why naming OUTPUT, leaves no partial
expect_full() {
  name=$1 output=$2; shift 2
  "$@" >"$D.out" 2>&1 && fail "$name succeeded on a full disk"
  grep -q "$output" "$D.out" || fail "$name's message does not name $output: $(cat "$D.out")"
  left=$(find "$D" -name '*.partial*' | head -3)
  [ -z "$left" ] || fail "$name left $left behind"
  echo "ok: $name on a full disk: $(tail -1 "$D.out")"
}
echo "old contents" >"$D/motion.csv"
expect_full "generate --out" motion.csv "$PAMOR" generate --model "$MODEL" --prompt walk --seconds 6 --out "$D/motion.csv"
[ "$(cat "$D/motion.csv")" = "old contents" ] || fail "generate overwrote motion.csv with something else"
echo "ok: the earlier motion.csv is intact"
expect_full "label --out" labels.csv "$PAMOR" label --in "$CLIP" --fps 60 --out "$D/labels.csv"
[ ! -e "$D/labels.csv" ] || fail "label left labels.csv"
expect_full "quantize --out" int8 "$PAMOR" quantize --model "$MODEL" --precision int8 --out "$D/int8"
[ ! -e "$D/int8" ] || fail "quantize left a folder"
expect_full "study make --out" stimuli "$PAMOR" study make --model "$MODEL" --actions walk --seconds 2 --video off --out "$D/stimuli"
[ ! -e "$D/stimuli" ] || fail "study make left a folder"
# Quite full: serve --record cannot even write its log's first line; it refuses to start. (Only
# where the tool has serve: a build without the LCM plugin, like the sanitizer stage's, says so.)
if "$PAMOR" serve 2>&1 | grep -q 'no LCM plugin'; then
  echo "skipped: serve --record on a full disk (this pamor has no LCM plugin, so no serve)"
else
  head -c 65536 /dev/zero >"$D/filler2" 2>/dev/null
  expect_full "serve --record" commands.jsonl "$PAMOR" serve --model "$MODEL" --transport lcm --lcm-url memq:// --prompt walk \
    --duration 1 --record "$D/commands.jsonl"
  [ ! -e "$D/commands.jsonl" ] || fail "serve left commands.jsonl"
  rm -f "$D/filler2"
fi

# The same on a roomy disk: they work.
umount "$D" && mount -t tmpfs -o size=64m tmpfs "$D" || fail "remount"
"$PAMOR" generate --model "$MODEL" --prompt walk --seconds 6 --out "$D/motion.csv" >/dev/null 2>&1 || fail "generate on a roomy disk"
"$PAMOR" label --in "$CLIP" --fps 60 --out "$D/labels.csv" >/dev/null 2>&1 || fail "label on a roomy disk"
"$PAMOR" quantize --model "$MODEL" --precision int8 --out "$D/int8" >/dev/null 2>&1 || fail "quantize on a roomy disk"
echo "ok: with room, the same commands write their outputs"
umount "$D"
echo "full_disk: passed"

#!/bin/sh
# The user-study kit end to end: `pamor study make` (2 actions, 2 s clips, small videos), `pamor study serve` on
# loopback (inside the private network namespace ctest runs this in), a scripted rater in headless
# Chromium (tests/study_test.mjs), then `pamor study score` on the saved answers.
#   study_test.sh PAMOR MODEL_DIR UI_DIR OUT_DIR        (exit 77: skipped, with the reason)
set -u
pamor=$1 model=$2 ui=$3 out=$4
skip() { echo "study_test: skipped: $*"; exit 77; }
command -v node >/dev/null || skip "node not found (Node.js: the test drives Chromium with playwright-core)"
[ -x "${PAMOR_CHROMIUM:-/usr/bin/chromium}" ] || skip "chromium not found (scripts/setup-debian.sh web)"
[ -f "$ui/node_modules/playwright-core/package.json" ] || skip "playwright-core not installed (npm ci --prefix $ui)"
rm -rf "$out"
mkdir -p "$out"
"$pamor" study make --model "$model" --actions "wave both hands,walk forward" --seconds 2 \
  --video on --video-size 160x200 --video-fps 10 --out "$out/stimuli" > "$out/make.out" 2>&1 ||
  { cat "$out/make.out"; echo "FAIL: study make"; exit 1; }
port=8766
"$pamor" study serve --stimuli "$out/stimuli" --http 127.0.0.1:$port --duration 540 > "$out/serve.out" 2>&1 &
serve=$!
for i in $(seq 1 100); do
  grep -q "^study page http" "$out/serve.out" && break
  kill -0 $serve 2>/dev/null || { cat "$out/serve.out"; echo "FAIL: study serve exited early"; exit 1; }
  sleep 0.1
done
node "$(dirname "$0")/study_test.mjs" "http://127.0.0.1:$port/" "$out" "$(cd "$ui" && pwd)"
rc=$?
kill -TERM $serve
wait $serve || { echo "FAIL: study serve exited $? after SIGTERM"; rc=1; }
if [ -f "$out/stimuli/answers/test01.json" ]; then
  "$pamor" study score "$out/stimuli/answers/test01.json" --out "$out/scores" || { echo "FAIL: study score"; rc=1; }
  grep -q '"trials": 5' "$out/scores/scores.json" || { echo "FAIL: the scores do not count 5 trials"; rc=1; }
else
  echo "FAIL: no answers/test01.json"; rc=1
fi
exit $rc

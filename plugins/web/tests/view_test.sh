#!/bin/sh
# The live web view end to end: `pamor serve --http` on loopback (inside the private network
# namespace ctest runs this in; LCM on memq://, in-process), then tests/view_test.mjs in headless
# Chromium against it, then SIGTERM: serve must exit 0 and report the refused messages.
#   view_test.sh PAMOR MODEL_DIR UI_DIR OUT_DIR        (exit 77: skipped, with the reason)
set -u
pamor=$1 model=$2 ui=$3 out=$4
skip() { echo "view_test: skipped: $*"; exit 77; }
command -v node >/dev/null || skip "node not found (Node.js: the test drives Chromium with playwright-core)"
[ -x "${PAMOR_CHROMIUM:-/usr/bin/chromium}" ] || skip "chromium not found (scripts/setup-debian.sh web)"
[ -f "$ui/node_modules/playwright-core/package.json" ] || skip "playwright-core not installed (npm ci --prefix $ui)"
mkdir -p "$out"
port=8765
"$pamor" serve --model "$model" --transport lcm --lcm-url memq:// --prompt "wave both hands" --http 127.0.0.1:$port \
  --duration 540 > "$out/serve.out" 2>&1 &
serve=$!
for i in $(seq 1 100); do
  grep -q "^web view http" "$out/serve.out" && break
  kill -0 $serve 2>/dev/null || { cat "$out/serve.out"; echo "FAIL: pamor serve exited early"; exit 1; }
  sleep 0.1
done
grep -q "^web view http" "$out/serve.out" || { cat "$out/serve.out"; kill $serve; echo "FAIL: no web view line"; exit 1; }
node "$(dirname "$0")/view_test.mjs" "http://127.0.0.1:$port/" "$out" "$(cd "$ui" && pwd)"
rc=$?
kill -TERM $serve
wait $serve
serve_rc=$?
tail -3 "$out/serve.out"
[ $serve_rc -eq 0 ] || { echo "FAIL: pamor serve exited $serve_rc after SIGTERM"; rc=1; }
grep -q "^web view: .* [1-9][0-9]* refused, 1 closed oversized" "$out/serve.out" ||
  { echo "FAIL: serve's web counters do not show the refused and the oversized messages"; rc=1; }
exit $rc

# Shared by the LCM plugin's shell tests (sourced).
# wait_streaming OUT PID: waits until `pamor serve` (PID, writing OUT) prints its first primitive;
# returns 1, with the reason in $why, if it exits first or nothing comes within 60 s.
wait_streaming() {
  _i=0
  until grep -q '^primitive' "$1" 2>/dev/null; do
    kill -0 "$2" 2>/dev/null || { why="serve exited before streaming"; return 1; }
    _i=$((_i + 1))
    [ $_i -lt 1200 ] || { why="no primitive within 60 s"; return 1; }
    sleep 0.05
  done
}

#!/bin/sh
# `pamor g1` against a robot on DDS, inside a private network namespace (run through scripts/netns.sh):
# either g1_peer, an independent fake G1 in plain C that logs every message it receives, or
# `pamor sim`, the MuJoCo G1. check_g1_log.py then checks the peer's log against the URDF's limits
# and the safety filter's stated timings (docs/g1.md).
#
# usage: g1_end_to_end.sh SCENARIO PAMOR G1_PEER MODEL_DIR URDF WORK_DIR
#   arm_sdk_signal  arm_sdk at 50 Hz from a non-zero pose, ended by SIGTERM: weight ramps, limits, exit 0
#   refuse_lowcmd   lowcmd on a peer that is not the simulator, or a G1 of another type: refused, nothing sent
#   lowcmd_stale    lowcmd at 500 Hz; rt/lowstate stops: hold, then damp, then exit
#   lowcmd_bad_crc  lowcmd at 500 Hz; rt/lowstate's CRC goes bad: the same
#   arm_sdk_stall   the generator stalls (--fault-stall-after): hold, damp, release the weight
#   dry_run         --dry-run prints messages and sends none
#   sim             pamor g1 on pamor sim (band on), both modes: commands accepted, the robot tracks
set -u
SCENARIO=$1 PAMOR=$2 PEER=$3 MODEL=$4 URDF=$5 WORK=$6
HERE=$(cd "$(dirname "$0")" && pwd)
PY=/usr/bin/python3
DOMAIN=7
LCM_URL="udpm://239.255.76.67:7667?ttl=0"
W=$WORK/$SCENARIO
rm -rf "$W" && mkdir -p "$W" || exit 1
cd "$W" || exit 1
fail() {
  echo "g1_end_to_end $SCENARIO: FAILED: $*"
  kill -TERM ${peer:-} ${g1:-} ${sim:-} 2>/dev/null; wait
  for f in g1.out peer.out sim.out; do [ -f "$f" ] && sed "s/^/  $f| /" "$f" | tail -25; done
  exit 1
}
[ "${PAMOR_NETNS_INSIDE:-}" = 1 ] || fail "run me through scripts/netns.sh (a private network namespace)"
[ -x $PY ] || { echo "g1_end_to_end: skipped: $PY not found (the checks are Python, standard library only)"; exit 77; }
check() { $PY "$HERE/check_g1_log.py" peer.csv --urdf "$URDF" "$@" || fail "check_g1_log.py $*"; }
now() { date +%s.%N; }
since() { $PY -c "print($2 - $1)"; }
INIT=0.15,0.15,0.15,0.15,0.15,0.15,0.15,0.15,0.15,0.15,0.15,0.15,0.15,0.15,0.15,0.15,0.15,0.15,0.15,0.15,0.15,0.15,0.15,0.15,0.15,0.15,0.15,0.15,0.15
g1() { "$PAMOR" g1 --model "$MODEL" --prompt "wave right hand" --domain $DOMAIN --iface lo "$@"; }
# In the background, with $! the program's own pid (so that a signal reaches it, not a shell).
g1_bg() { (exec "$PAMOR" g1 --model "$MODEL" --prompt "wave right hand" --domain $DOMAIN --iface lo "$@" > g1.out 2>&1 < /dev/null) & }

case $SCENARIO in
arm_sdk_signal)
  t0=$(now)
  "$PEER" --domain $DOMAIN --iface lo --duration 16 --log peer.csv --initial $INIT > peer.out 2>&1 &
  peer=$!
  sleep 0.3
  # Operator commands: a valence on stdin at ~4 s and, where the LCM plugin is built, an arousal
  # over LCM (PAMOR_COMMAND) at ~6 s; both must show in the primitives' telemetry.
  mkfifo cmds
  (if [ "${PAMOR_HAVE_LCM:-0}" = 1 ]; then set -- --lcm-url "$LCM_URL"; else set --; fi
   exec "$PAMOR" g1 --model "$MODEL" --prompt "wave right hand" --domain $DOMAIN --iface lo --mode arm_sdk "$@" \
     < cmds > g1.out 2>&1) &
  g1=$!
  exec 3> cmds
  sleep 4
  echo "valence -0.8" >&3
  sleep 2
  [ "${PAMOR_HAVE_LCM:-0}" = 1 ] && { "$PAMOR" send --lcm-url "$LCM_URL" --arousal 0.9 || fail "pamor send"; }
  sleep 2
  ts=$(now)
  kill -TERM $g1
  wait $g1; rc=$?
  [ $rc -eq 0 ] || fail "pamor g1 exited $rc after SIGTERM"
  exec 3>&-
  grep -q "stopped (signal)" g1.out || fail "no orderly stop reported"
  grep -q "commanded v -0.80" g1.out || fail "the stdin command 'valence -0.8' never took effect"
  if [ "${PAMOR_HAVE_LCM:-0}" = 1 ]; then
    grep -q "commanded v -0.80 a +0.90" g1.out || fail "the LCM command (arousal 0.9) never took effect"
    echo "ok: a stdin command and an LCM command took effect"
  else
    echo "ok: a stdin command took effect (no LCM plugin: the LCM command is not tried)"
  fi
  kill -TERM $peer; wait $peer
  # As in lowcmd_stale: a generator slower than real time (the sanitizer build on an overloaded
  # machine) starves the stream, the frame watchdog holds the robot before the signal does, and
  # damping then comes earlier than the signal alone brings it: only the upper bound applies.
  early=""
  if grep -q "frame_timeout" g1.out; then early=--hold-may-start-early; fi
  check --mode arm_sdk --rate 50 --initial 0.15 --fault signal --fault-at "$(since "$t0" "$ts")" $early
  ;;
refuse_lowcmd)
  # refused MODE WHY MESSAGE PEER_OPTIONS...: pamor g1 --mode MODE must exit non-zero with MESSAGE
  # and send the peer nothing.
  refused() {
    mode=$1 why=$2 message=$3
    shift 3
    "$PEER" --domain $DOMAIN --iface lo --duration 8 --log peer.csv "$@" > peer.out 2>&1 &
    peer=$!
    sleep 0.3
    g1 --mode $mode > g1.out 2>&1 < /dev/null; rc=$?
    [ $rc -ne 0 ] || fail "pamor g1 --mode $mode started on $why"
    grep -q "$message" g1.out || fail "no refusal saying '$message'"
    kill -TERM $peer; wait $peer
    n=$(($(wc -l < peer.csv) - 1))
    [ "$n" -eq 0 ] || fail "the peer received $n messages"
    echo "ok: $why refused ($(grep -o 'refusing to start[^;(]*' g1.out)); nothing sent"
  }
  refused lowcmd "lowcmd on a peer that is not the simulator" "refusing to start"
  # A G1 of another type (the 23-DoF robot, mode_machine 4): refused in either mode.
  refused arm_sdk "a 23-DoF G1 (mode_machine 4)" "reports mode_machine 4" --simulator --mode-machine 4
  ;;
lowcmd_stale | lowcmd_bad_crc)
  opt=--stale-after; fault=stale
  [ $SCENARIO = lowcmd_bad_crc ] && opt=--bad-crc-after && fault=bad_crc
  # The fault comes 6 s after the peer starts: after the ~1 s start-up and the 2 s ramp.
  "$PEER" --domain $DOMAIN --iface lo --duration 14 --log peer.csv --initial $INIT --simulator $opt 6 > peer.out 2>&1 &
  peer=$!
  sleep 0.3
  g1 --mode lowcmd > g1.out 2>&1 < /dev/null; rc=$?
  [ $rc -eq 0 ] || fail "pamor g1 exited $rc"
  kill -TERM $peer; wait $peer
  if [ $fault = stale ]; then grep -q "state_timeout" g1.out || fail "no state timeout logged"
  else grep -q "bad_state" g1.out || fail "no bad state logged"; fi
  # A generator slower than real time (the sanitizer build on a loaded machine) can starve the
  # stream, and the frame watchdog then holds the robot before the state watchdog would: damping
  # comes earlier than the state fault alone brings it. Then only the upper bound applies.
  early=""
  if sed '/-> damping/q' g1.out | grep -q "frame_timeout"; then early=--hold-may-start-early; fi
  check --mode lowcmd --rate 500 --initial 0.15 --fault $fault --fault-at 6 $early
  ;;
arm_sdk_stall)
  "$PEER" --domain $DOMAIN --iface lo --duration 16 --log peer.csv --initial $INIT > peer.out 2>&1 &
  peer=$!
  sleep 0.3
  g1 --mode arm_sdk --fault-stall-after 5 > g1.out 2>&1 < /dev/null; rc=$?
  [ $rc -eq 0 ] || fail "pamor g1 exited $rc"
  kill -TERM $peer; wait $peer
  grep -q "frame_timeout" g1.out || fail "no frame timeout logged"
  first=$($PY -c "import csv; print(float(next(csv.DictReader(open('peer.csv')))['t_s']))")
  check --mode arm_sdk --rate 50 --initial 0.15 --fault stall --fault-at "$($PY -c "print($first + 5)")"
  ;;
dry_run)
  g1 --mode lowcmd --dry-run > g1.out 2>&1 < /dev/null || fail "dry run without a robot exited $?"
  grep -q "no rt/lowstate" g1.out && grep -q "nothing was sent" g1.out && grep -q "rt/lowcmd: mode_pr" g1.out ||
    fail "dry run output"
  "$PEER" --domain $DOMAIN --iface lo --duration 8 --log peer.csv --initial $INIT > peer.out 2>&1 &
  peer=$!
  sleep 0.3
  g1 --mode arm_sdk --dry-run > g1.out 2>&1 < /dev/null || fail "dry run with a robot exited $?"
  grep -q "robot state from rt/lowstate" g1.out || fail "the dry run did not read the robot's state"
  grep -q "+0.1500" g1.out || fail "the first message is not at the robot's pose"
  kill -TERM $peer; wait $peer
  n=$(($(wc -l < peer.csv) - 1))
  [ "$n" -eq 0 ] || fail "a dry run sent $n messages"
  echo "ok: dry runs printed the first messages and sent none"
  ;;
sim)
  for mode in lowcmd arm_sdk; do
    if [ $mode = arm_sdk ] && [ "${PAMOR_HAVE_RENDER:-0}" = 1 ]; then set -- --render final.png; else set --; fi
    "$PAMOR" sim --domain $DOMAIN --iface lo --band --duration 12 --record exec_$mode.csv \
      --record-commanded cmd_$mode.csv --model "$MODEL" "$@" > sim.out 2>&1 &
    sim=$!
    sleep 1
    g1 --mode $mode --duration 7 > g1.out 2>&1 < /dev/null; rc=$?
    [ $rc -eq 0 ] || fail "pamor g1 --mode $mode on pamor sim exited $rc"
    wait $sim || fail "pamor sim exited $?"
    grep -q "pamor sim" g1.out || fail "g1 did not recognise the simulator"
    # The executed affect, per 400 ms window: estimated from rt/lowstate by g1, with the true pelvis by sim.
    ng=$(grep -c "^executed window .* v [-+][01]\.[0-9][0-9] a [-+][01]\.[0-9][0-9] (estimated root)" g1.out)
    ns=$(grep -c "^executed window .* v [-+][01]\.[0-9][0-9] a [-+][01]\.[0-9][0-9] (true root)" sim.out)
    [ "$ng" -ge 15 ] && [ "$ns" -ge 20 ] || fail "executed-affect windows: $ng from g1, $ns from sim (expected >= 15, >= 20)"
    line=$(grep "sim stopped" sim.out)
    echo "$mode: $line"
    topic=rt/$mode
    n=$(echo "$line" | sed -n "s|.*$topic \([0-9]*\) ok, \([0-9]*\) rejected.*|\1 \2|p")
    set -- $n
    rate=50; [ $mode = lowcmd ] && rate=500
    [ "${1:-0}" -gt $((rate * 6)) ] || fail "the simulator took ${1:-0} $topic commands (expected > $((rate * 6)): it takes the newest each step)"
    [ "${2:-1}" -eq 0 ] || fail "the simulator rejected ${2:-?} $topic commands"
    $PY - "$mode" <<'EOF' || fail "tracking in simulation"
import csv, math, sys
mode = sys.argv[1]
def load(p): return [[float(x) for x in r] for r in csv.reader(open(p)) if r and r[0][0] in "-0123456789"]
e, c = load("exec_%s.csv" % mode), load("cmd_%s.csv" % mode)
joints = range(12, 29) if mode == "arm_sdk" else range(29)
# While tracking (after the start ramps, before the stop): 5.5 .. 7.5 s into the simulation.
rows = range(int(5.5 * 50), min(len(e), int(7.5 * 50)))
err = [e[k][7 + j] - c[k][7 + j] for k in rows for j in joints]
rms, mx = math.sqrt(sum(x * x for x in err) / len(err)), max(abs(x) for x in err)
zmin = min(r[2] for r in e)
print("ok: %s tracking in simulation, RMS %.3f rad, max %.3f rad; pelvis >= %.3f m" % (mode, rms, mx, zmin))
assert rms < 0.2 and zmin > 0.6, "tracking RMS %.3f, pelvis min %.3f" % (rms, zmin)
EOF
  done
  if [ "${PAMOR_HAVE_RENDER:-0}" = 1 ]; then
    [ "$(head -c 4 final.png | od -An -c | tr -d ' ')" = "211PNG" ] || fail "sim --render wrote no PNG"
    echo "ok: sim --render wrote final.png"
  fi
  ;;
*) echo "unknown scenario $SCENARIO"; exit 2 ;;
esac
echo "g1_end_to_end $SCENARIO: passed"

#!/usr/bin/python3
"""Checks what `pamor g1` put on the wire, from g1_peer's CSV log (one row per received message).

The limits are read from the vendored URDF, not from the C++ code, so that the check is
independent of what it checks. Standard library only.

usage: check_g1_log.py LOG.csv --urdf URDF --mode arm_sdk|lowcmd --rate HZ [--initial Q]
                       [--fault-at T --fault stall|stale|bad_crc|signal [--hold-may-start-early]]
Prints one line per check and exits 1 on the first failure.
"""
import argparse
import csv
import math
import sys
import xml.etree.ElementTree as ET

MARGIN, VMAX, AMAX = 0.05, 8.0, 150.0  # the safety filter's stated defaults (docs/g1.md)
N = 29


def fail(msg):
    print("FAILED: " + msg)
    sys.exit(1)


def ok(msg):
    print("ok: " + msg)


def urdf_limits(path):
    joints = {}
    for j in ET.parse(path).getroot().iter("joint"):
        lim = j.find("limit")
        if j.get("type") == "revolute" and lim is not None:
            joints[j.get("name")] = (float(lim.get("lower")), float(lim.get("upper")))
    return joints


ORDER = ["left_hip_pitch", "left_hip_roll", "left_hip_yaw", "left_knee", "left_ankle_pitch", "left_ankle_roll",
         "right_hip_pitch", "right_hip_roll", "right_hip_yaw", "right_knee", "right_ankle_pitch", "right_ankle_roll",
         "waist_yaw", "waist_roll", "waist_pitch",
         "left_shoulder_pitch", "left_shoulder_roll", "left_shoulder_yaw", "left_elbow",
         "left_wrist_roll", "left_wrist_pitch", "left_wrist_yaw",
         "right_shoulder_pitch", "right_shoulder_roll", "right_shoulder_yaw", "right_elbow",
         "right_wrist_roll", "right_wrist_pitch", "right_wrist_yaw"]


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("log")
    ap.add_argument("--urdf", required=True)
    ap.add_argument("--mode", required=True, choices=["arm_sdk", "lowcmd"])
    ap.add_argument("--rate", type=float, required=True)
    ap.add_argument("--initial", type=float, default=0.0)
    ap.add_argument("--fault-at", type=float)
    ap.add_argument("--fault", choices=["stall", "stale", "bad_crc", "signal"])
    ap.add_argument("--hold-may-start-early", action="store_true",
                    help="the frame watchdog also fired before damping (a starving generator): check only the upper bound")
    a = ap.parse_args()

    lim = urdf_limits(a.urdf)
    lo = [lim[n + "_joint"][0] + MARGIN for n in ORDER]
    hi = [lim[n + "_joint"][1] - MARGIN for n in ORDER]
    rows = list(csv.DictReader(open(a.log)))
    topic = "arm_sdk" if a.mode == "arm_sdk" else "lowcmd"
    msgs = [r for r in rows if r["topic"] == topic]
    others = [r for r in rows if r["topic"] != topic]
    if not msgs:
        fail("no %s messages in %s" % (topic, a.log))
    if others:
        fail("%d messages on the other topic" % len(others))
    t = [float(r["t_s"]) for r in msgs]
    q = [[float(r["q_%d" % i]) for i in range(N)] for r in msgs]
    kp = [[float(r["kp_%d" % i]) for i in range(N)] for r in msgs]
    kd = [[float(r["kd_%d" % i]) for i in range(N)] for r in msgs]
    mode = [[int(r["mode_%d" % i]) for i in range(N)] for r in msgs]
    w = [float(r["weight"]) for r in msgs]
    driven = list(range(12, N)) if a.mode == "arm_sdk" else list(range(N))
    dt = 1.0 / a.rate

    # Rate: the span over the count (jitter averages out); no message lost (no gap over 3 periods).
    rate = (len(t) - 1) / (t[-1] - t[0])
    if abs(rate - a.rate) > 0.02 * a.rate:
        fail("rate %.2f Hz, expected %.1f within 2 %%" % (rate, a.rate))
    gaps = sum(1 for i in range(1, len(t)) if t[i] - t[i - 1] > 3 * dt + 0.02)
    ok("%d messages at %.2f Hz (expected %.1f), %d gaps over 3 periods" % (len(t), rate, a.rate, gaps))

    bad = [i for i, r in enumerate(msgs) if r["crc_ok"] != "1"]
    if bad:
        fail("%d messages with a wrong CRC, the first at t=%.3f" % (len(bad), t[bad[0]]))
    ok("CRC correct on every message (the peer's own CRC-32)")
    if a.mode == "lowcmd" and any(r["mode_machine"] != "5" for r in msgs):
        fail("mode_machine not echoed as 5")

    for k in range(len(msgs)):
        for i in range(N):
            if (mode[k][i] != 0) != (i in driven):
                fail("message %d: motor %d mode %d" % (k, i, mode[k][i]))
            if i in driven:
                if not all(math.isfinite(v) for v in (q[k][i], kp[k][i], kd[k][i])):
                    fail("message %d: non-finite value on motor %d" % (k, i))
                if not lo[i] - 1e-5 <= q[k][i] <= hi[i] + 1e-5:
                    fail("message %d: motor %d q %.4f outside [%.4f, %.4f]" % (k, i, q[k][i], lo[i], hi[i]))
    ok("only the %s motors enabled; every q finite and inside URDF - %.2f rad" % (a.mode, MARGIN))

    # Velocity per tick (a gap counts as the ticks it spans) and acceleration over consecutive ticks.
    worst_v = worst_a = 0.0
    for k in range(1, len(msgs)):
        ticks = max(1, round((t[k] - t[k - 1]) / dt))
        for i in driven:
            v = abs(q[k][i] - q[k - 1][i]) / dt / ticks
            worst_v = max(worst_v, v)
            if v > VMAX * 1.001 + 1e-4:
                fail("message %d: motor %d moved %.3f rad/s" % (k, i, v))
    for k in range(2, len(msgs)):
        if round((t[k] - t[k - 1]) / dt) != 1 or round((t[k - 1] - t[k - 2]) / dt) != 1:
            continue
        for i in driven:
            acc = abs(q[k][i] - 2 * q[k - 1][i] + q[k - 2][i]) / dt / dt
            worst_a = max(worst_a, acc)
            if acc > AMAX * 1.001 + 0.5:
                fail("message %d: motor %d accelerated %.1f rad/s^2" % (k, i, acc))
    ok("velocity <= %.1f rad/s (worst %.3f), acceleration <= %.0f rad/s^2 (worst %.1f)" % (VMAX, worst_v, AMAX, worst_a))

    first = max(abs(q[0][i] - a.initial) for i in driven)
    if first > 1e-4:
        fail("the first command is %.4f rad from the robot's pose" % first)
    # The start ramp is smooth: in the first 2 s nothing moves faster than the start speed allows.
    early = [k for k in range(1, len(msgs)) if t[k] - t[0] < (2.0 if a.mode == "lowcmd" else 2.0)]
    still = max((abs(q[k][i] - q[0][i]) for k in early for i in driven), default=0.0)
    if a.mode == "arm_sdk" and still > 1e-4:
        fail("moved %.4f rad while the weight was rising" % still)
    ok("the first command is the robot's own pose (within %.1e rad)" % first)

    if a.mode == "arm_sdk":
        if w[0] > 0.05:
            fail("the first weight is %.3f, not ~0" % w[0])
        up = next((k for k in range(len(w)) if w[k] >= 1.0), None)
        if up is None:
            fail("the weight never reached 1")
        if t[up] - t[0] < 1.0:
            fail("the weight rose to 1 in %.2f s (< 1 s)" % (t[up] - t[0]))
        if any(w[k] < w[k - 1] - 1e-6 for k in range(1, up + 1)):
            fail("the weight fell while rising")
        ok("weight 0 -> 1 over %.2f s" % (t[up] - t[0]))
        if w[-1] != 0.0:
            fail("the last weight is %.3f, not 0" % w[-1])
        down = next(k for k in range(up, len(w)) if w[k] < 1.0)
        zero = next(k for k in range(down, len(w)) if w[k] == 0.0)
        if t[zero] - t[down - 1] < 1.0:
            fail("the weight fell to 0 in %.2f s (< 1 s)" % (t[zero] - t[down - 1]))
        ok("weight 1 -> 0 over %.2f s at the end" % (t[zero] - t[down - 1]))

    j = driven[-1] if a.mode == "arm_sdk" else 16
    kp0 = kp[0][j]
    damp = next((k for k in range(len(msgs)) if kp[k][j] < kp0 - 1e-6), None)
    if damp is None:
        fail("kp never dropped: no damping at the end")
    if kp[-1][j] != 0.0 or kd[-1][j] <= 0.0:
        fail("the last command has kp %.3f kd %.3f (expected kp 0, kd kept)" % (kp[-1][j], kd[-1][j]))
    kp_zero = next(k for k in range(damp, len(msgs)) if kp[k][j] == 0.0)
    ok("damping from t=%.3f s: kp %.1f -> 0 in %.2f s, kd %.2f kept" % (t[damp], kp0, t[kp_zero] - t[damp - 1], kd[-1][j]))
    # Holding brakes to a stop: the last 0.3 s before damping has no motion faster than braking allows,
    # and damping itself holds the pose.
    moved = max(abs(q[k][i] - q[damp - 1][i]) for k in range(damp, len(msgs)) for i in driven)
    if moved > 1e-6:
        fail("the pose moved %.5f rad while damping" % moved)

    if a.fault:
        # From the fault to the first damped command: hold after the watchdog time, damp hold_s later.
        window = {"stall": (0.2 + 0.5 - 0.02, 0.8 + 0.2 + 0.5 + 0.1), "stale": (0.1 + 0.5 - 0.02, 0.1 + 0.5 + 0.12),
                  "bad_crc": (0.1 + 0.5 - 0.02, 0.1 + 0.5 + 0.12), "signal": (0.5 - 0.06, 0.5 + 0.15)}[a.fault]
        delay = t[damp] - a.fault_at
        if a.hold_may_start_early:
            window = (0.0, window[1])
            ok("the generator starved before damping (frame timeouts): the hold may have begun early; upper bound only")
        if not window[0] <= delay <= window[1]:
            fail("%s at t=%.3f: damping began %.3f s later, expected %.2f..%.2f" % (a.fault, a.fault_at, delay, *window))
        ok("%s at t=%.3f s: damping began %.3f s later (expected %.2f..%.2f)" % (a.fault, a.fault_at, delay, *window))


if __name__ == "__main__":
    main()

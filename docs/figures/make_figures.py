#!/usr/bin/python3
"""Draws the README's figures from the `pamor` command line's own output.

  /usr/bin/python3 docs/figures/make_figures.py [build/tools/pamor]

keypoints.png: the 14 keypoints (docs/design.md §3) of the G1 from `pamor fk`, at the zero pose and at a
frame of the shipped B_HandsUp clip. demo_va.png: what `scripts/demo.sh` prints, as a picture:
the clip's per-primitive arm expansiveness, valence and arousal from `pamor label`.
Needs python3-matplotlib (docs only; nothing else uses it).
"""
import csv
import math
import os
import subprocess
import sys
import tempfile

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402

ROOT = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))
PAMOR = sys.argv[1] if len(sys.argv) > 1 else os.path.join(ROOT, "build", "tools", "pamor")
CLIP = os.path.join(ROOT, "assets", "motions", "g1-moves", "B_HandsUp.csv")
OUT = os.path.dirname(os.path.abspath(__file__))
NAMES = ["pelvis", "chest", "L hip", "R hip", "L knee", "R knee", "L ankle", "R ankle",
         "L shoulder", "R shoulder", "L elbow", "R elbow", "L wrist", "R wrist"]
BONES = [(0, 1), (0, 2), (0, 3), (2, 4), (3, 5), (4, 6), (5, 7), (1, 8), (1, 9), (8, 10), (9, 11), (10, 12), (11, 13)]


def read(path):
    with open(path) as f:
        rows = list(csv.reader(f))
    return rows[0], [[float(x) for x in r] for r in rows[1:]]


def run(*args):
    subprocess.run([PAMOR, *args], check=True, stdout=subprocess.DEVNULL)


def keypoints_figure(tmp):
    zero = os.path.join(tmp, "zero.csv")
    with open(zero, "w") as f:
        f.write(",".join(["0", "0", "0.793", "0", "0", "0", "1"] + ["0"] * 29) + "\n")
    run("fk", "--in", zero, "--fps", "20", "--out", os.path.join(tmp, "zero_k.csv"))
    run("fk", "--in", CLIP, "--fps", "60", "--out", os.path.join(tmp, "clip_k.csv"))
    _, z = read(os.path.join(tmp, "zero_k.csv"))
    _, c = read(os.path.join(tmp, "clip_k.csv"))
    # The clip's frame seen from the robot's own front: undo its root position and yaw.
    with open(CLIP) as f:
        rows = list(csv.reader(f))
    qx, qy, qz, qw = (float(v) for v in rows[180][3:7])
    yaw = math.atan2(2 * (qw * qz + qx * qy), 1 - 2 * (qy * qy + qz * qz))
    px, py = c[180][0], c[180][1]
    local = []
    for i in range(14):
        dx, dy = c[180][3 * i] - px, c[180][3 * i + 1] - py
        local += [math.cos(yaw) * dx + math.sin(yaw) * dy, -math.sin(yaw) * dx + math.cos(yaw) * dy, c[180][3 * i + 2]]
    poses = [("zero pose (q = 0), front", z[0], 1, 2, True), ("zero pose, side", z[0], 0, 2, False),
             ("B_HandsUp at t = 3.0 s, front", local, 1, 2, True)]
    fig, axes = plt.subplots(1, 3, figsize=(13, 6))
    for ax, (title, row, a, b, labels) in zip(axes, poses):
        p = [(row[3 * i + a], row[3 * i + b]) for i in range(14)]
        for i, j in BONES:
            ax.plot([p[i][0], p[j][0]], [p[i][1], p[j][1]], color="0.6", lw=2)
        ax.scatter([x for x, _ in p], [y for _, y in p], s=40, color="tab:blue", zorder=3)
        for i, (x, y) in enumerate(p if labels else []):
            ax.annotate(f"{i} {NAMES[i]}", (x, y), textcoords="offset points", xytext=(5, 3), fontsize=7)
        ax.set_title(title, fontsize=10)
        ax.set_aspect("equal")
        ax.set_xlabel("y (m)" if a == 1 else "x (m)")
        ax.set_ylabel("z (m)")
        ax.grid(alpha=0.3)
    fig.suptitle("The 14 keypoints of `pamor fk` (world frame, z up; the ground is z = 0)")
    fig.tight_layout()
    fig.savefig(os.path.join(OUT, "keypoints.png"), dpi=90)


def va_figure(tmp):
    stats = os.path.join(tmp, "stats.json")
    clips = [CLIP, os.path.join(ROOT, "assets", "motions", "g1-moves", "M_ShortMove14.csv")]
    run("stats", "--fps", "60", "--out", stats, *clips)
    run("label", "--in", CLIP, "--fps", "60", "--stats", stats, "--out", os.path.join(tmp, "l.csv"),
        "--primitives", os.path.join(tmp, "p.csv"))
    h, frames = read(os.path.join(tmp, "l.csv"))
    hp, prims = read(os.path.join(tmp, "p.csv"))
    t = [r[0] / 20 for r in frames]
    fig, (a1, a2) = plt.subplots(2, 1, figsize=(10, 6), sharex=True)
    a1.plot(t, [r[h.index("s")] for r in frames], color="tab:green", label="arm expansiveness s (m)")
    a1.plot(t, [r[h.index("speed")] for r in frames], color="tab:orange", label="mean keypoint speed (m/s)")
    a1.legend(fontsize=8)
    a1.grid(alpha=0.3)
    a1.set_title("B_HandsUp (g1-moves): per-frame cues and per-primitive labels from `pamor label`", fontsize=10)
    mid = [(r[hp.index("first_frame")] + 2 + 4) / 20 for r in prims]
    a2.plot(t, [r[h.index("v")] for r in frames], color="tab:blue", alpha=0.35, label="valence, per frame")
    a2.plot(t, [r[h.index("a")] for r in frames], color="tab:red", alpha=0.35, label="arousal, per frame")
    a2.step(mid, [r[hp.index("v")] for r in prims], where="mid", color="tab:blue", lw=2, label="valence, per primitive")
    a2.step(mid, [r[hp.index("a")] for r in prims], where="mid", color="tab:red", lw=2, label="arousal, per primitive")
    a2.set_ylim(-1.1, 1.1)
    a2.set_xlabel("time (s)")
    a2.legend(fontsize=8, ncol=2)
    a2.grid(alpha=0.3)
    fig.tight_layout()
    fig.savefig(os.path.join(OUT, "demo_va.png"), dpi=90)


if __name__ == "__main__":
    with tempfile.TemporaryDirectory() as tmp:
        keypoints_figure(tmp)
        va_figure(tmp)
    print("wrote docs/figures/keypoints.png and docs/figures/demo_va.png")

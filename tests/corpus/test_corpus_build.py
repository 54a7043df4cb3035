#!/usr/bin/python3
"""Builds a miniature corpus from the vendored clips (the same dataset layouts a user downloads) and
checks it against the pamor tool: per-frame labels equal `pamor label`, window labels at stride 8
equal `pamor label --primitives`, the statistics equal `pamor stats` over the training segments,
every take lies on one side of the split, chains hold their segments' frames.

usage: test_corpus_build.py PAMOR_EXE ASSETS_DIR [--skip-mujoco-check]
"""
import glob
import json
import os
import shutil
import subprocess
import sys
import tempfile

import numpy as np

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "..", "training"))
from pamor_train.corpus import store  # noqa: E402


def fail(msg):
    print(f"FAIL: {msg}")
    sys.exit(1)


def check(cond, msg):
    if not cond:
        fail(msg)


def make_data(assets, root):
    """The upstream layouts, by symlinks to the vendored files."""
    g1 = os.path.join(assets, "motions", "g1-moves")
    for name, cat in (("B_HandsUp", "bonus"), ("M_ShortMove14", "karate")):
        d = os.path.join(root, "g1-moves", cat, name, "retarget")
        os.makedirs(d)
        os.symlink(os.path.join(g1, name + ".csv"), os.path.join(d, name + ".csv"))
    os.makedirs(os.path.join(root, "g1-moves", "dance"))
    bandai = os.path.join(assets, "motions", "bandai")
    n = 0
    for ds in (1, 2):
        src = os.path.join(bandai, f"dataset-{ds}")
        if not os.path.isdir(src):
            continue
        dst = os.path.join(root, f"Bandai-Namco-Research-Motiondataset-{ds}")
        os.makedirs(os.path.join(dst, "data"))
        shutil.copytree(os.path.join(src, "cfg"), os.path.join(dst, "cfg"))
        for f in sorted(glob.glob(os.path.join(bandai, f"dataset-{ds}_*.bvh"))):
            os.symlink(f, os.path.join(dst, "data", os.path.basename(f)))
            shutil.copy(os.path.join(src, os.path.basename(f)[:-4] + ".json"), os.path.join(dst, "data"))
            n += 1
    return n


def pamor(exe, *args):
    p = subprocess.run([exe, *args], stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True)
    check(p.returncode == 0, f"pamor {' '.join(args)}: {p.stderr}")


def main():
    exe, assets = os.path.abspath(sys.argv[1]), os.path.abspath(sys.argv[2])
    extra = sys.argv[3:]
    tmp = tempfile.mkdtemp(prefix="pamor-corpus-test-")
    try:
        data = os.path.join(tmp, "data")
        n_bandai = make_data(assets, data)
        out, work = os.path.join(tmp, "corpus"), os.path.join(tmp, "work")
        cmd = [sys.executable, "-m", "pamor_train.corpus", "--data", data, "--out", out, "--work", work,
               "--pamor", exe, "--threads", "2", "--chains", "1", "--figure", os.path.join(tmp, "styles.png"), *extra]
        p = subprocess.run(cmd, stdout=subprocess.PIPE, stderr=subprocess.STDOUT, text=True)
        print(p.stdout[-3000:])
        check(p.returncode == 0, "corpus build failed")
        c = store.load(out)
        check(not os.path.exists(out + ".partial"), "partial folder left behind")
        segs = [s for s in c.sequences if s["kind"] == "segment" and "tempo" not in s]
        warped = [s for s in c.sequences if "tempo" in s]
        chains = [s for s in c.sequences if s["kind"] == "chain"]
        # Time-warped copies: training segments only, two each, at a tempo in 0.6..1.5 away from 1,
        # with the original's length divided by the tempo (resampled back to 20 Hz).
        by_seg = {s["id"]: s for s in segs}
        check(len(warped) > 0, "no time-warped copies")
        for w in warped:
            src = by_seg.get(w["warped_from"])
            check(src is not None and src["split"] == "train" == w["split"], f"{w['id']}: not a copy of a training segment")
            check(0.6 <= w["tempo"] <= 1.5 and abs(w["tempo"] - 1) >= 0.1, f"{w['id']}: tempo {w['tempo']}")
            check(abs(w["frames"] - (src["frames"] - 1) / w["tempo"] - 1) <= 1.5, f"{w['id']}: {w['frames']} frames from {src['frames']}")
        check(all(sum(1 for w in warped if w["warped_from"] == s["id"]) <= 2 for s in segs), "more than two copies of a segment")
        check(len(segs) >= 2 + n_bandai // 2, f"only {len(segs)} segments")
        check(len(chains) >= 1, "no chains")
        sources = {s["source"] for s in segs}
        check("g1-moves" in sources, "g1-moves missing")
        if n_bandai:
            check(any(s["source"].startswith("bandai") for s in segs), "no Bandai segment survived")

        # Statistics = pamor stats over the training segments, exactly.
        train = [os.path.join(work, "segments", s["id"] + ".csv") for s in segs if s["split"] == "train"]
        mine = os.path.join(tmp, "stats.json")
        pamor(exe, "stats", "--fps", "20", "--out", mine, *train)
        with open(mine) as f:
            check(json.load(f) == c.va_stats, "va_stats.json differs from pamor stats over the training segments")

        # Labels = pamor label, per frame and per primitive (stride 8), at float32 precision.
        stats = os.path.join(out, "va_stats.json")
        for i, s in enumerate(c.sequences):
            csv = os.path.join(work, "tempo" if "tempo" in s else "segments" if s["kind"] == "segment" else "chains", s["id"] + ".csv")
            lab, prim = os.path.join(tmp, "l.csv"), os.path.join(tmp, "p.csv")
            pamor(exe, "label", "--in", csv, "--fps", "20", "--stats", stats, "--out", lab, "--primitives", prim)
            L = np.loadtxt(lab, delimiter=",", skiprows=1, ndmin=2)
            va = c.va[s["row"]:s["row"] + s["frames"]]
            check(np.all(np.isnan(va[:2])), f"{s['id']}: first two frames should have no label")
            check(np.allclose(va[L[:, 0].astype(int)], L[:, 6:8], rtol=0, atol=1e-6), f"{s['id']}: per-frame labels differ")
            P = np.loadtxt(prim, delimiter=",", skiprows=1, ndmin=2)
            w = c.windows[c.windows[:, 0] == i]
            wl = c.window_va[c.windows[:, 0] == i]
            check(len(w) == max(s["frames"] - 9, 0), f"{s['id']}: {len(w)} windows for {s['frames']} frames")
            for row in P:
                k = int(row[0])
                j = np.nonzero(w[:, 1] == 8 * k)[0]
                check(len(j) == 1, f"{s['id']}: no window at primitive {k}")
                check(np.allclose(wl[j[0]], row[-2:], rtol=0, atol=1e-6), f"{s['id']}: primitive {k} label differs")
            # The stored motion is the sequence, at float32.
            m = np.loadtxt(csv, delimiter=",", ndmin=2)
            check(np.allclose(c.sequence_motion(i), m, rtol=0, atol=1e-5), f"{s['id']}: motion differs")

        # Split by take; chains stay inside one split and hold their segments' joint angles.
        side = {}
        for s in segs:
            check(side.setdefault(s["take"], s["split"]) == s["split"], f"take {s['take']} on both sides")
        by_id = {s["id"]: (i, s) for i, s in enumerate(c.sequences)}
        for ch in chains:
            for part in ch["segments"]:
                j, seg = by_id[part["segment"]]
                check(seg["split"] == ch["split"], "a chain mixes splits")
                a = c.sequence_motion(by_id[ch["id"]][0])[part["start"]:part["end"], 7:]
                check(np.allclose(a, c.sequence_motion(j)[:, 7:], atol=1e-6), "chain segment differs from its source")
        check(os.path.getsize(os.path.join(tmp, "styles.png")) > 1000 or not n_bandai, "style picture missing")
        print(f"OK: {len(segs)} segments, {len(chains)} chains, {len(c.motion)} frames, {len(c.windows)} windows")
    finally:
        shutil.rmtree(tmp, ignore_errors=True)


if __name__ == "__main__":
    main()

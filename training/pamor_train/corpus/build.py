"""Builds the corpus: catalogue -> retarget / resample to 20 Hz -> segments -> MuJoCo check ->
split -> V-A statistics (training split) -> chains -> labels -> arrays + report. See docs/corpus.md."""
import argparse
import json
import os
import sys
import time
from collections import Counter, defaultdict
from concurrent.futures import ThreadPoolExecutor
from typing import Dict, List

import numpy as np

from . import actions as actions_mod
from . import motion as mo
from . import report as report_mod
from . import sources, split, store
from .tools import Pamor, ToolError
from ..kinematics import JOINT_ORDER, lowest_sole_point

FPS = 20.0
MIN_SEGMENT = store.WINDOW          # one whole window
G1_SEGMENT_MAX = 160                # g1-moves clips are cut into pieces of at most 8 s ...
G1_SEGMENT_MIN = 40                 # ... and a remainder under 2 s is dropped
TRANSITION = 10                     # 0.5 s between chained segments
TEMPO_RANGE = (0.6, 1.5)            # time-warp augmentation: playback speed factors drawn from here ...
TEMPO_GAP = 0.1                     # ... at least this far from 1 (a copy at 1.0 adds nothing)


def log(msg: str) -> None:
    print(f"[corpus] {msg}", file=sys.stderr, flush=True)


_last_progress = [0.0]


def progress(done: int, total: int, t0: float, what: str) -> None:
    """One line per second at most (and the last one), with the rate and the time left."""
    now = time.time()
    if done != total and now - _last_progress[0] < 1.0:
        return
    _last_progress[0] = now
    el = now - t0
    rate = done / el if el > 0 else 0.0
    eta = (total - done) / rate if rate > 0 else 0.0
    end = "\r" if sys.stderr.isatty() and done != total else "\n"
    print(f"[corpus] {what}: {done}/{total}  {rate:.1f}/s  ETA {eta:.0f} s", end=end, file=sys.stderr, flush=True)


def parallel(fn, items, threads: int, what: str):
    t0, out = time.time(), [None] * len(items)
    with ThreadPoolExecutor(max_workers=threads) as ex:
        futs = {ex.submit(fn, it): i for i, it in enumerate(items)}
        for k, f in enumerate(futs):
            out[futs[f]] = f.result()
            progress(k + 1, len(items), t0, what)
    return out


def retarget_bandai(pamor: Pamor, clips: List[sources.Clip], work: str, threads: int, drops: Dict[str, dict]):
    """BVH -> 20 Hz G1 CSV through `pamor retarget --batch`; clips failing its quality checks are dropped."""
    out_dir = os.path.join(work, "retarget")
    os.makedirs(out_dir, exist_ok=True)
    todo = [c for c in clips if not (os.path.exists(os.path.join(out_dir, c.id + ".csv"))
                                     and os.path.exists(os.path.join(out_dir, c.id + ".report.json")))]
    t0 = time.time()
    if todo:
        lst = os.path.join(work, "retarget-list.txt")
        with open(lst, "w", encoding="utf-8") as f:
            f.write("".join(c.path + "\n" for c in todo))
        log(f"retargeting {len(todo)} BVH clips ({len(clips) - len(todo)} already done)")
        pamor.run(["retarget", "--batch", lst, "--out-dir", out_dir, "--fps-out", repr(FPS), "--threads", str(threads)],
                  ok=(0, 1, 3), capture=False)
    wall = time.time() - t0
    kept, reports = [], {}
    for c in clips:
        rp = os.path.join(out_dir, c.id + ".report.json")
        csv = os.path.join(out_dir, c.id + ".csv")
        if not (os.path.exists(rp) and os.path.exists(csv)):
            drops[c.id] = {"stage": "retarget", "reasons": ["retargeting failed (see the batch log)"]}
            continue
        with open(rp, encoding="utf-8") as f:
            rep = json.load(f)
        reports[c.id] = rep
        if not rep.get("pass", False):
            drops[c.id] = {"stage": "retarget", "reasons": list(rep.get("failed", rep.get("failures", ["quality"])))}
            continue
        kept.append((c, csv))
    return kept, reports, wall


def resample_g1(pamor: Pamor, clips: List[sources.Clip], work: str, threads: int):
    out_dir = os.path.join(work, "g1-20hz")
    os.makedirs(out_dir, exist_ok=True)

    def one(c):
        out = os.path.join(out_dir, c.id + ".csv")
        if not os.path.exists(out):
            pamor.resample(c.path, c.fps, FPS, out, ground=True)
        return c, out
    return parallel(one, clips, threads, "resampling g1-moves")


def make_segments(bandai, g1, work: str, drops: Dict[str, dict]) -> List[dict]:
    seg_dir = os.path.join(work, "segments")
    os.makedirs(seg_dir, exist_ok=True)
    segs = []
    for c, csv in bandai + g1:
        m = mo.read_csv(csv)
        pieces = [m] if c.source != "g1-moves" else mo.cut_segments(m, G1_SEGMENT_MAX, G1_SEGMENT_MIN)
        if not pieces or len(pieces[0]) < MIN_SEGMENT:
            drops[c.id] = {"stage": "segment", "reasons": [f"too short: {len(m)} frames at 20 Hz < {MIN_SEGMENT}"]}
            continue
        for k, p in enumerate(pieces):
            sid = c.id if len(pieces) == 1 else f"{c.id}_s{k:02d}"
            path = os.path.join(seg_dir, sid + ".csv")
            mo.write_csv(path, p)
            segs.append({"id": sid, "clip": c, "path": path, "frames": len(p)})
    return segs


def check(pamor: Pamor, items: List[dict], work: str, name: str, drops: Dict[str, dict], skip: bool, threads: int = 1) -> List[dict]:
    """Kinematic replay in MuJoCo (`pamor check --batch`); implausible sequences are dropped."""
    if skip:
        return items
    lst = os.path.join(work, f"check-{name}.txt")
    out = os.path.join(work, f"check-{name}.json")
    with open(lst, "w", encoding="utf-8") as f:
        f.write("".join(it["path"] + "\n" for it in items))
    log(f"MuJoCo check of {len(items)} {name}")
    pamor.run(["check", "--batch", lst, "--fps", repr(FPS), "--json", out, "--threads", str(threads)], ok=(0, 3), capture=False)
    with open(out, encoding="utf-8") as f:
        res = json.load(f)
    by_path = {r["path"]: r for r in res["files"]}
    kept = []
    for it in items:
        r = by_path.get(it["path"])
        if r is None:
            drops[it["id"]] = {"stage": f"check-{name}", "reasons": ["missing from the check's output"]}
        elif not r.get("pass", False):
            drops[it["id"]] = {"stage": f"check-{name}", "reasons": [x.get("check", str(x)) if isinstance(x, dict) else str(x)
                                                                     for x in r.get("reasons", [])]}
        else:
            kept.append(it)
    return kept


def time_warp(pamor: Pamor, segs: List[dict], copies: int, seed: int, work: str, threads: int) -> List[dict]:
    """Tempo-warped copies of training segments: each segment played `copies` times at speed factors
    drawn uniformly from TEMPO_RANGE (seeded per segment id, so a rebuild draws the same ones), and
    resampled back to 20 Hz by `pamor resample` (a 20 Hz clip declared as 20 * tempo Hz). The poses
    are the original's, so the plausibility check still holds; speed and acceleration, and with them
    the labeller's arousal, change by construction, and the labels are recomputed like any other
    sequence's. Held-out segments are never warped (they stay real motion)."""
    out_dir = os.path.join(work, "tempo")
    os.makedirs(out_dir, exist_ok=True)
    jobs = []
    for s in segs:
        rng = split._rng(seed, "tempo:" + s["id"])
        drawn = []
        while len(drawn) < copies:
            t = round(float(rng.uniform(*TEMPO_RANGE)), 3)
            # Distinct copies (two equal draws would also be two writers of one file).
            if abs(t - 1.0) >= TEMPO_GAP and all(abs(t - d) >= 0.05 for d in drawn):
                drawn.append(t)
        jobs += [(s, t) for t in drawn]

    def one(job):
        s, t = job
        wid = f"{s['id']}@x{t:.3f}"
        path = os.path.join(out_dir, wid + ".csv")
        if not os.path.exists(path):
            pamor.resample(s["path"], FPS * t, FPS, path, ground=False)
        frames = len(mo.read_csv(path))
        return {"id": wid, "clip": s["clip"], "path": path, "frames": frames, "split": s["split"], "tempo": t, "of": s["id"]}
    warped = parallel(one, jobs, threads, "time-warping training segments")
    return [w for w in warped if w["frames"] >= MIN_SEGMENT]


def make_chains(segs: List[dict], n: int, num_classes: int, seed: int, work: str, tag: str) -> List[dict]:
    """n chains of three segments; each segment's class is drawn uniformly over the classes present,
    then a segment uniformly within the class."""
    rng = np.random.default_rng(seed)
    by_class = defaultdict(list)
    for s in segs:
        by_class[s["clip"].action].append(s)
    classes = sorted(by_class)
    chain_dir = os.path.join(work, "chains")
    os.makedirs(chain_dir, exist_ok=True)
    chains = []
    for k in range(n):
        parts = []
        for _ in range(3):
            cls = classes[int(rng.integers(len(classes)))]
            parts.append(by_class[cls][int(rng.integers(len(by_class[cls])))])
        m, ranges = mo.chain([mo.read_csv(p["path"]) for p in parts], TRANSITION, lowest_sole_point)
        cid = f"chain_{tag}_{k:05d}"
        path = os.path.join(chain_dir, cid + ".csv")
        mo.write_csv(path, m)
        chains.append({"id": cid, "path": path, "frames": len(m), "parts": parts, "ranges": ranges})
    return chains


def main(argv=None) -> int:
    ap = argparse.ArgumentParser(prog="python3 -m pamor_train.corpus", description=__doc__)
    ap.add_argument("--data", required=True, help="folder holding the datasets (see pamor_train/corpus/sources.py)")
    ap.add_argument("--out", required=True, help="corpus folder to write (replaced atomically)")
    ap.add_argument("--work", help="intermediate files, reused by later runs (default: <out>-work)")
    ap.add_argument("--pamor", default=os.path.join(os.path.dirname(__file__), "..", "..", "..", "build", "tools", "pamor"))
    ap.add_argument("--actions", default=actions_mod.DEFAULT_PATH)
    ap.add_argument("--threads", type=int, default=os.cpu_count() or 2)
    ap.add_argument("--seed", type=int, default=20261214)
    ap.add_argument("--held-out", type=float, default=0.2)
    ap.add_argument("--chains", type=float, default=1 / 3, help="chains per segment in each split (default 1/3)")
    ap.add_argument("--limit", type=int, default=0, help="use only every k-th Bandai clip (quick builds, tests)")
    ap.add_argument("--no-bandai", action="store_true")
    ap.add_argument("--no-g1-moves", action="store_true")
    ap.add_argument("--skip-mujoco-check", action="store_true",
                    help="for builds without the MuJoCo plugin: nothing is replayed, the manifest says so")
    ap.add_argument("--figure", help="also write the per-style affect picture (PNG) here")
    ap.add_argument("--tempo-copies", type=int, default=2,
                    help="time-warped copies of every training segment (0: none; see time_warp)")
    ap.add_argument("--coverage-figure", help="also write the per-action valence-arousal coverage picture (PNG) here")
    a = ap.parse_args(argv)
    t_start = time.time()
    pamor = Pamor(os.path.abspath(a.pamor))
    actions = actions_mod.load(a.actions)
    work = a.work or a.out.rstrip("/") + "-work"
    os.makedirs(work, exist_ok=True)

    clips: List[sources.Clip] = []
    found = {}
    if not a.no_bandai:
        for n in (1, 2):
            root = sources.locate_bandai(a.data, work, n)
            found[f"bandai-{n}"] = root
            if root:
                cs = sources.bandai_clips(root, n, actions)
                clips += cs[::a.limit] if a.limit > 1 else cs
    if not a.no_g1_moves:
        root = sources.locate_g1_moves(a.data, work)
        found["g1-moves"] = root
        if root:
            clips += sources.g1_moves_clips(root, actions)
    missing = [k for k, v in found.items() if v is None]
    if not clips:
        raise SystemExit(f"no datasets found under {a.data} (see docs/corpus.md for where to get them)")
    if missing:
        log(f"not found under {a.data}: {', '.join(missing)} (building without them)")
    drops: Dict[str, dict] = {}
    for c in clips:
        if c.action is None:
            drops[c.id] = {"stage": "catalogue", "reasons": [f"label '{c.label}' not used (actions.json 'dropped')"]}
    used = [c for c in clips if c.action is not None]
    log(f"{len(clips)} clips catalogued, {len(used)} with a class")

    bandai_in = [c for c in used if c.source.startswith("bandai")]
    g1_in = [c for c in used if c.source == "g1-moves"]
    for cmd in ["resample", "label", "stats"] + (["retarget"] if bandai_in else []) + ([] if a.skip_mujoco_check else ["check"]):
        if not pamor.has_command(cmd):
            raise ToolError(f"{pamor.exe} has no '{cmd}' command" + (" (built without the MuJoCo plugin? use --skip-mujoco-check)" if cmd == "check" else ""))
    retarget_reports, retarget_wall = {}, 0.0
    bandai = []
    if bandai_in:
        bandai, retarget_reports, retarget_wall = retarget_bandai(pamor, bandai_in, work, a.threads, drops)
    g1 = resample_g1(pamor, g1_in, work, a.threads) if g1_in else []
    segs = make_segments(bandai, g1, work, drops)
    segs = check(pamor, segs, work, "segments", drops, a.skip_mujoco_check, a.threads)
    log(f"{len(segs)} segments kept")

    sides = split.split_takes({(s["clip"].take, s["clip"].group, s["clip"].style) for s in segs}, a.held_out, a.seed)
    for s in segs:
        s["split"] = sides[s["clip"].take]
    train = [s for s in segs if s["split"] == "train"]
    stats_path = os.path.join(work, "va_stats.json")
    va_stats = pamor.stats([s["path"] for s in train], FPS, stats_path)

    chains = []
    for side, tag in (("train", "tr"), ("held_out", "ho")):
        pool = [s for s in segs if s["split"] == side]
        if pool:
            cs = make_chains(pool, int(round(a.chains * len(pool))), len(actions.names), a.seed + (side == "held_out"), work, tag)
            for c in cs:
                c["split"] = side
            chains += cs
    chains = check(pamor, chains, work, "chains", drops, a.skip_mujoco_check, a.threads)
    log(f"{len(chains)} chains kept")

    warped = time_warp(pamor, [s for s in segs if s["split"] == "train"], a.tempo_copies, a.seed, work, a.threads) \
        if a.tempo_copies > 0 else []
    log(f"{len(warped)} time-warped copies of training segments")

    seqs = segs + chains + warped
    label_dir = os.path.join(work, "labels")
    os.makedirs(label_dir, exist_ok=True)
    labels = parallel(lambda s: pamor.label(s["path"], FPS, stats_path, os.path.join(label_dir, s["id"] + ".csv")),
                      seqs, a.threads, "labelling")

    records, motions, vas, wins, win_va = [], [], [], [], []
    row = 0
    for i, (s, lab) in enumerate(zip(seqs, labels)):
        m = mo.read_csv(s["path"])
        va = np.full((len(m), 2), np.nan)
        frames = lab[:, 0].astype(int)
        va[frames] = lab[:, 6:8]
        starts, wl = store.window_labels(va, len(m))
        rec = {"id": s["id"], "kind": "chain" if "parts" in s else "segment", "split": s["split"], "row": row, "frames": len(m)}
        if "parts" in s:
            rec["segments"] = [{"start": r[0], "end": r[1], "action": p["clip"].action, "action_name": actions.names[p["clip"].action],
                                "text": actions.prompts[p["clip"].action][0], "style": p["clip"].style, "source": p["clip"].source,
                                "segment": p["id"]} for p, r in zip(s["parts"], s["ranges"])]
            rec["licence"] = sorted({p["clip"].licence for p in s["parts"]})
        else:
            c = s["clip"]
            rec.update({"action": c.action, "action_name": actions.names[c.action], "text": actions.prompts[c.action][0],
                        "style": c.style, "source": c.source, "clip": c.id, "take": c.take, "licence": [c.licence]})
            if "tempo" in s:
                rec.update({"tempo": s["tempo"], "warped_from": s["of"]})
        records.append(rec)
        motions.append(m)
        vas.append(va)
        wins.append(np.stack([np.full(len(starts), i), starts], axis=1))
        win_va.append(wl)
        row += len(m)
    motion = np.concatenate(motions)
    va_all = np.concatenate(vas)
    windows = np.concatenate(wins).astype(np.int64)
    window_va = np.concatenate(win_va)

    report = report_mod.build_report(records, va_all, window_va, windows, actions, drops, retarget_reports, clips)
    counts = report["counts"]
    manifest = {
        "format": store.FORMAT, "version": store.VERSION, "fps": FPS, "columns": "root x,y,z (m), root quaternion x,y,z,w, 29 joint angles (rad)",
        "joint_order": list(JOINT_ORDER),
        "history": store.HISTORY, "future": store.FUTURE,
        "actions": [{"index": i, "name": n, "prompts": p} for i, (n, p) in enumerate(zip(actions.names, actions.prompts))],
        "counts": counts,
        "sources": {k: {"found": bool(v), "licence": {"bandai-1": sources.BANDAI_LICENCE, "bandai-2": sources.BANDAI_LICENCE,
                                                       "g1-moves": sources.G1_LICENCE}[k],
                        "attribution": sources.G1_ATTRIBUTION if k == "g1-moves" else sources.BANDAI_ATTRIBUTION} for k, v in found.items()},
        "licence": "CC BY-NC 4.0 (the Bandai-derived parts; g1-moves parts alone are CC-BY-4.0)" if any(k.startswith("bandai") and v for k, v in found.items()) else "CC-BY-4.0",
        "split": {"unit": "take", "held_out_fraction": a.held_out, "seed": a.seed, "stratified_by": "dataset action x style (g1-moves: category)"},
        "mujoco_checked": not a.skip_mujoco_check,
        "segments": {"g1_moves_max_frames": G1_SEGMENT_MAX, "g1_moves_min_frames": G1_SEGMENT_MIN, "min_frames": MIN_SEGMENT},
        "chains": {"segments_per_chain": 3, "transition_frames": TRANSITION, "per_segment": a.chains},
        "time_warp": {"copies_per_training_segment": a.tempo_copies, "tempo_range": list(TEMPO_RANGE), "min_distance_from_1": TEMPO_GAP},
        "built": {"seconds": round(time.time() - t_start, 1), "retarget_seconds": round(retarget_wall, 1), "threads": a.threads,
                  "date": time.strftime("%Y-%m-%dT%H:%M:%SZ", time.gmtime()), "limit": a.limit},
    }
    store.write(a.out, manifest, records, motion, va_all, windows, window_va, va_stats, report)
    if a.figure:
        report_mod.style_figure(report, a.figure)
    if a.coverage_figure:
        report_mod.coverage_figure(records, windows, window_va, actions.names, a.coverage_figure)
    log(f"wrote {a.out}: {counts['sequences']} sequences, {counts['frames']} frames, {counts['windows']} windows "
        f"in {time.time() - t_start:.0f} s")
    return 0

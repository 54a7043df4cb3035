"""Evaluation of a trained model through the shipped C++ generator (`pamor generate`), as in
docs/results.md. Not a test: it measures and reports, whatever the numbers are.

  /usr/bin/python3 -m pamor_train.evaluate --pamor build/tools/pamor --model weights/pamor-small \
      --corpus corpus --out eval [--jobs 2] [--seeds 3] [--grid 7] [--seconds 4] [--guidance T,V,A] \
      [--prompts-split held_out|train]

1. Affect control: every held-out (or, with --prompts-split train, training) action class's
   canonical prompt x a grid x grid of commanded (valence, arousal) in [-0.8, 0.8] x seeds, run as
   `pamor generate --batch` in --jobs processes; each rollout is measured back by the labeller
   (`pamor generate` reports the measured label per primitive) over its primitives after the first
   `--skip` (the start from the standing pose). Per axis: least-squares slope of measured on
   commanded, Spearman rho; cross-axis rho (commanded valence vs measured arousal and vice versa),
   pooled over prompts and, as a diagnosis, with each prompt's mean removed.
2. Plausibility of 60 s rollouts with prompt and affect edits every 6 s (one per seed): non-finite
   values, joint values clamped to the URDF limits (counted before clamping by the generator), root
   height range, foot sliding while in contact, joint jerk.
3. Speed of `pamor generate` per primitive (its own min/median/max) beside `pamor bench` for the
   same preset in the same run (floor = weight bytes / read bandwidth).

--guidance T,V,A is passed to every rollout (default: the model's own weights).

With --metrics it runs the text-to-motion evaluation of docs/evaluation.md instead (eval_metrics.py:
the standard metrics on the G1 evaluator's embeddings, real held-out motion beside the model's, and
with --single DIR the single-prior ablation), writing OUT/metrics.json, OUT/metrics.md and
OUT/metrics_accuracy.png and OUT/metrics_affect_cost.png (--guidance T,V,A replaces the model's weights):

  /usr/bin/python3 -m pamor_train.evaluate --metrics --pamor build/tools/pamor --model weights/pamor-small \
      --evaluator weights/evaluator-small --corpus corpus --out eval-metrics \
      [--single weights/ablation-single-prior] [--motion-space RUN/model] \
      [--per-class 32] [--replications 3] [--jobs 2]

Writes OUT/results.json, OUT/results.md (the tables), OUT/affect_control.png (pooled) and
OUT/affect_per_prompt.png (the commanded-to-measured plane of every prompt)."""
import argparse
import concurrent.futures as cf
import json
import math
import os
import re
import subprocess
import sys
import tempfile
from typing import List

import numpy as np

from . import kinematics as K

ROW = re.compile(r"^\s*(\d+)\s+([\d.]+)\s+([+-][\d.]+) / ([+-][\d.]+|nan)\s+([+-][\d.]+) / ([+-][\d.]+|nan)\s*(.*)$")
SUMMARY = re.compile(r"^(\d+) primitives .*?, (\d+) joint values clamped .*?min ([\d.]+) / median ([\d.]+) / max ([\d.]+)")
FPS = 20.0
# Passed to every `pamor generate` (--generate-args), e.g. "--no-ground-correction --boundary-blend 0"
# to score the model's raw output.
GENERATE_ARGS: List[str] = []


def run_generate(pamor: str, model: str, prompt: str, valence: float, arousal: float, seed: int, seconds: float,
                 out_csv: str, script: str = None, guidance: List[float] = None) -> dict:
    cmd = [pamor, "generate", "--model", model, *GENERATE_ARGS, "--prompt", prompt, "--valence", f"{valence:.4f}",
           "--arousal", f"{arousal:.4f}", "--seed", str(seed), "--seconds", f"{seconds:g}", "--out", out_csv]
    if script:
        cmd += ["--script", script]
    if guidance:
        cmd += ["--guidance", ",".join(f"{w:g}" for w in guidance)]
    r = subprocess.run(cmd, capture_output=True, text=True)
    if r.returncode != 0:
        raise RuntimeError(f"{' '.join(cmd)} failed ({r.returncode}): {r.stderr.strip()}")
    rows, summary = [], None
    for line in r.stdout.splitlines():
        m = ROW.match(line)
        if m:
            rows.append({"k": int(m[1]), "t": float(m[2]), "v_cmd": float(m[3]), "v": float(m[4]),
                         "a_cmd": float(m[5]), "a": float(m[6]), "prompt": m[7].strip()})
            continue
        m = SUMMARY.match(line)
        if m:
            summary = {"primitives": int(m[1]), "clamped": int(m[2]), "ms": [float(m[3]), float(m[4]), float(m[5])]}
    if summary is None or len(rows) != summary["primitives"]:
        raise RuntimeError(f"{' '.join(cmd)}: unexpected output:\n{r.stdout}")
    return {"rows": rows, **summary}


def run_batch(pamor: str, model: str, jobs: List[dict], jobs_path: str, results_path: str) -> List[dict]:
    """`pamor generate --batch`: one rollout per job on one loaded model; its results, in job order.
    Its progress goes to stderr as it runs."""
    with open(jobs_path, "w", encoding="utf-8") as f:
        f.writelines(json.dumps(j) + "\n" for j in jobs)
    cmd = [pamor, "generate", "--model", model, *GENERATE_ARGS, "--batch", jobs_path, "--results", results_path]
    r = subprocess.run(cmd, stdout=subprocess.DEVNULL)
    if r.returncode != 0:
        raise RuntimeError(f"{' '.join(cmd)} failed ({r.returncode}); its message is above")
    with open(results_path, encoding="utf-8") as f:
        results = [json.loads(line) for line in f]
    if len(results) != len(jobs):
        raise RuntimeError(f"{results_path}: {len(results)} results for {len(jobs)} jobs")
    return results


def spearman(x, y) -> float:
    def ranks(a):
        a = np.asarray(a, dtype=np.float64)
        order = np.argsort(a, kind="mergesort")
        r = np.empty(len(a))
        r[order] = np.arange(len(a))
        # average ties
        for v in np.unique(a):
            sel = a == v
            if sel.sum() > 1:
                r[sel] = r[sel].mean()
        return r
    rx, ry = ranks(x), ranks(y)
    if rx.std() == 0 or ry.std() == 0:
        return math.nan
    return float(np.corrcoef(rx, ry)[0, 1])


def slope(x, y) -> float:
    x, y = np.asarray(x, dtype=np.float64), np.asarray(y, dtype=np.float64)
    xc = x - x.mean()
    return float((xc * (y - y.mean())).sum() / (xc * xc).sum())


def canonical_prompts(corpus_dir: str, split: str = "held_out") -> List[str]:
    """The first prompt of every action class with segments in `split` (held_out or train)."""
    with open(os.path.join(corpus_dir, "manifest.json"), encoding="utf-8") as f:
        actions = json.load(f)["actions"]
    with open(os.path.join(corpus_dir, "sequences.json"), encoding="utf-8") as f:
        seqs = json.load(f)
    present = sorted({s["action"] for s in seqs if s["split"] == split and s["kind"] == "segment"})
    return [actions[a]["prompts"][0] for a in present]


def run_jobs(a, jobs, tmp, tag: str):
    """Runs rollout jobs through `pamor generate --batch` in --jobs processes, each a contiguous
    chunk, so the results stay in job order."""
    bounds = np.linspace(0, len(jobs), max(1, min(a.jobs, len(jobs))) + 1).astype(int)

    def chunk(c):
        return run_batch(a.pamor, a.model, jobs[bounds[c]:bounds[c + 1]], os.path.join(tmp, f"{tag}{c}.jsonl"),
                         os.path.join(tmp, f"{tag}{c}.results.jsonl"))

    with cf.ThreadPoolExecutor(len(bounds) - 1) as ex:
        return [r for rs in ex.map(chunk, range(len(bounds) - 1)) for r in rs]


def affect_summary(results: List[dict], prompts: List[str]) -> dict:
    """results: {"prompt", "v_cmd", "a_cmd", "v", "a"} per rollout -> pooled, within-prompt and
    per-prompt rank correlations, slopes, cross-axis correlations and spans (the measured mean at
    the highest commanded level minus that at the lowest)."""
    vc, ac = np.array([r["v_cmd"] for r in results]), np.array([r["a_cmd"] for r in results])
    vm, am = np.array([r["v"] for r in results]), np.array([r["a"] for r in results])
    # Within-prompt: each prompt's mean measured value removed (the action's own posture and energy).
    pid = np.array([prompts.index(r["prompt"]) for r in results])
    vw, aw = vm.copy(), am.copy()
    for i in range(len(prompts)):
        vw[pid == i] -= vm[pid == i].mean()
        aw[pid == i] -= am[pid == i].mean()

    def span(cmd, meas):
        return float(meas[np.isclose(cmd, cmd.max())].mean() - meas[np.isclose(cmd, cmd.min())].mean())

    per_prompt = []
    for i, p in enumerate(prompts):
        s = pid == i
        if not s.any():
            continue
        per_prompt.append({"prompt": p, "valence_rho": spearman(vc[s], vm[s]), "valence_slope": slope(vc[s], vm[s]),
                           "arousal_rho": spearman(ac[s], am[s]), "arousal_slope": slope(ac[s], am[s]),
                           "valence_mean": float(vm[s].mean()), "arousal_mean": float(am[s].mean()),
                           "valence_span": span(vc[s], vm[s]), "arousal_span": span(ac[s], am[s]),
                           "cross_vcmd_arousal_rho": spearman(vc[s], am[s]), "cross_acmd_valence_rho": spearman(ac[s], vm[s])})
    worst = {k: float(np.nanmin([p[k] for p in per_prompt])) for k in ("valence_rho", "arousal_rho", "valence_span", "arousal_span")}
    return {
        "pooled": {"valence_rho": spearman(vc, vm), "valence_slope": slope(vc, vm),
                   "arousal_rho": spearman(ac, am), "arousal_slope": slope(ac, am),
                   "cross_vcmd_arousal_rho": spearman(vc, am), "cross_acmd_valence_rho": spearman(ac, vm)},
        "within_prompt": {"valence_rho": spearman(vc, vw), "valence_slope": slope(vc, vw),
                          "arousal_rho": spearman(ac, aw), "arousal_slope": slope(ac, aw),
                          "cross_vcmd_arousal_rho": spearman(vc, aw), "cross_acmd_valence_rho": spearman(ac, vw)},
        "worst_prompt": worst,
        "per_prompt": per_prompt,
    }


def affect_grid(a, prompts, tmp) -> dict:
    levels = np.linspace(-0.8, 0.8, a.grid)
    jobs = [{"prompt": p, "valence": float(v), "arousal": float(ar), "seed": s, "seconds": a.seconds}
            for p in prompts for v in levels for ar in levels for s in range(1, a.seeds + 1)]
    if a.guidance:
        for j in jobs:
            j["guidance"] = a.guidance
    measured = run_jobs(a, jobs, tmp, "grid")
    print(f"[evaluate] affect grid {len(jobs)}/{len(jobs)}", file=sys.stderr, flush=True)
    results = []
    for j, m in zip(jobs, measured):
        kept = m["primitives"][a.skip:]
        results.append({"prompt": j["prompt"], "v_cmd": j["valence"], "a_cmd": j["arousal"], "seed": j["seed"],
                        "v": float(np.mean([p["v"] for p in kept])), "a": float(np.mean([p["a"] for p in kept]))})
    summary = affect_summary(results, prompts)
    per_prompt = summary.pop("per_prompt")
    return {"levels": levels.tolist(), "rollouts": results, "summary": summary, "per_prompt": per_prompt}


def foot_metrics(m: np.ndarray, contact_height: float = 0.03):
    """m [N, 36] motion at 20 Hz -> (sliding speeds in contact [m/s], lowest sole z per frame)."""
    pos, quat, q = m[:, 0:3], m[:, 3:7], m[:, 7:]
    import torch
    R = K.quat_xyzw_to_matrix(torch.as_tensor(quat, dtype=torch.float64))
    Rl, pl = K.link_frames(torch.as_tensor(pos, dtype=torch.float64), R, torch.as_tensor(q, dtype=torch.float64))
    joints = K.load_joints()
    index = {j.child: i for i, j in enumerate(joints)}
    c = torch.as_tensor(K.SOLE_POINTS, dtype=torch.float64)
    slides, lowest = [], []
    for link in ("left_ankle_roll_link", "right_ankle_roll_link"):
        i = index[link]
        pts = pl[i][:, None, :] + (Rl[i][:, None, :, :] @ c[..., None])[..., 0]   # [N, 4, 3]
        z = (pts[..., 2].amin(dim=1) - K.SOLE_RADIUS).numpy()
        centre = pts.mean(dim=1).numpy()
        lowest.append(z)
        v = np.linalg.norm(np.diff(centre[:, :2], axis=0), axis=1) * FPS
        both = (z[1:] < contact_height) & (z[:-1] < contact_height)
        slides.append(v[both])
    return np.concatenate(slides), np.minimum(lowest[0], lowest[1])


def plausibility(a, prompts, tmp) -> dict:
    rng = np.random.default_rng(7)
    runs = []
    for s in range(1, a.seeds + 1):
        edits = []
        for t in np.arange(6.0, 60.0, 6.0):
            e = {"t": float(t), "valence": float(np.round(rng.uniform(-0.8, 0.8), 2)),
                 "arousal": float(np.round(rng.uniform(-0.8, 0.8), 2))}
            if int(t) % 12 == 0:
                e["prompt"] = prompts[int(rng.integers(len(prompts)))]
            edits.append(e)
        script = os.path.join(tmp, f"edits{s}.json")
        with open(script, "w", encoding="utf-8") as f:
            json.dump(edits, f)
        csv = os.path.join(tmp, f"long{s}.csv")
        out = run_generate(a.pamor, a.model, prompts[(s - 1) % len(prompts)], 0.0, 0.0, s, 60.0, csv, script, a.guidance)
        m = np.loadtxt(csv, delimiter=",", ndmin=2)
        finite = bool(np.all(np.isfinite(m)))
        q = m[:, 7:]
        jerk = np.abs(np.diff(q, n=3, axis=0)) * FPS ** 3
        slide, lowest = foot_metrics(m)
        runs.append({"seed": s, "frames": int(len(m)), "finite": finite, "clamped_joint_values": out["clamped"],
                     "joint_values": int(q.size), "root_z_min": float(m[:, 2].min()), "root_z_max": float(m[:, 2].max()),
                     "lowest_sole_min": float(lowest.min()), "lowest_sole_max": float(lowest.max()),
                     "slide_mean_mps": float(slide.mean()) if slide.size else math.nan,
                     "slide_p95_mps": float(np.percentile(slide, 95)) if slide.size else math.nan,
                     "contact_fraction": float(slide.size / (2 * (len(m) - 1))),
                     "jerk_median": float(np.median(jerk)), "jerk_p95": float(np.percentile(jerk, 95)),
                     "jerk_max": float(jerk.max()), "ms": out["ms"], "edits": edits})
        print(f"[evaluate] 60 s rollout seed {s}: done", file=sys.stderr, flush=True)
    return {"runs": runs}


def reference(corpus_dir: str) -> dict:
    """The same plausibility measures on the held-out corpus segments (retargeted human motion):
    what real motion scores under them."""
    from .corpus import store
    c = store.load(corpus_dir)
    slides, jerks, root_z, lowest = [], [], [], []
    for i, s in enumerate(c.sequences):
        if s["split"] != "held_out" or s["kind"] != "segment" or s["frames"] < 10:
            continue
        m = c.sequence_motion(i).astype(np.float64)
        sl, lo = foot_metrics(m)
        slides.append(sl), lowest.append(lo), root_z.append(m[:, 2])
        jerks.append(np.abs(np.diff(m[:, 7:], n=3, axis=0)).ravel() * FPS ** 3)
    sl, jk, rz, lo = (np.concatenate(x) for x in (slides, jerks, root_z, lowest))
    return {"segments": len(slides), "frames": int(len(rz)), "root_z_min": float(rz.min()), "root_z_max": float(rz.max()),
            "lowest_sole_min": float(lo.min()), "lowest_sole_max": float(lo.max()),
            "slide_mean_mps": float(sl.mean()), "slide_p95_mps": float(np.percentile(sl, 95)),
            "contact_fraction": float(sl.size / (2 * len(rz))), "jerk_median": float(np.median(jk)),
            "jerk_p95": float(np.percentile(jk, 95)), "jerk_max": float(jk.max())}


def speed(a, tmp) -> dict:
    r = subprocess.run([a.pamor, "bench", "--preset", a.preset, "--threads", "1", "--primitives", "50", "--json"],
                       capture_output=True, text=True, check=True)
    bench = json.loads(r.stdout)
    g = run_generate(a.pamor, a.model, "wave right hand", 0.5, 0.5, 1, 40.0, os.path.join(tmp, "speed.csv"), guidance=a.guidance)
    return {"bench": bench, "generate_ms": g["ms"], "generate_ratio_to_floor": g["ms"][1] / bench["floor_ms"]}


def plot(grid: dict, path: str) -> None:
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    R = grid["rollouts"]
    lv = np.array(grid["levels"])
    fig, axes = plt.subplots(1, 3, figsize=(13, 4.2))
    for ax, key, name in ((axes[0], "v", "valence"), (axes[1], "a", "arousal")):
        cmd = np.array([r[key + "_cmd"] for r in R])
        meas = np.array([r[key] for r in R])
        means = [meas[np.isclose(cmd, x)].mean() for x in lv]
        lo = [np.percentile(meas[np.isclose(cmd, x)], 10) for x in lv]
        hi = [np.percentile(meas[np.isclose(cmd, x)], 90) for x in lv]
        ax.scatter(cmd + np.random.default_rng(0).uniform(-0.03, 0.03, len(cmd)), meas, s=2, alpha=0.15, color="tab:gray")
        ax.fill_between(lv, lo, hi, alpha=0.25, color="tab:blue", label="10-90 %")
        ax.plot(lv, means, "o-", color="tab:blue", label="mean")
        ax.plot([-1, 1], [-1, 1], "k--", lw=0.8, label="measured = commanded")
        ax.set_xlim(-1, 1), ax.set_ylim(-1.05, 1.05)
        ax.set_xlabel(f"commanded {name}"), ax.set_ylabel(f"measured {name}")
        p = grid["summary"]["pooled"]
        ax.set_title(f"{name}: rho {p[name + '_rho']:+.2f}, slope {p[name + '_slope']:+.2f}", fontsize=10)
        ax.legend(fontsize=7, loc="upper left")
    ax = axes[2]
    vm = np.array([[np.mean([r["v"] for r in R if np.isclose(r["v_cmd"], v) and np.isclose(r["a_cmd"], ar)]) for v in lv] for ar in lv])
    am = np.array([[np.mean([r["a"] for r in R if np.isclose(r["v_cmd"], v) and np.isclose(r["a_cmd"], ar)]) for v in lv] for ar in lv])
    V, A = np.meshgrid(lv, lv)
    ax.scatter(V, A, s=10, color="k", label="commanded")
    ax.quiver(V, A, vm - V, am - A, angles="xy", scale_units="xy", scale=1, width=0.004, color="tab:red", alpha=0.7)
    ax.scatter(vm, am, s=10, color="tab:red", label="measured (mean over prompts, seeds)")
    ax.set_xlim(-1.05, 1.05), ax.set_ylim(-1.05, 1.05), ax.set_aspect("equal")
    ax.set_xlabel("valence"), ax.set_ylabel("arousal"), ax.legend(fontsize=7, loc="lower left")
    ax.set_title("commanded -> measured", fontsize=10)
    fig.tight_layout()
    fig.savefig(path, dpi=110)
    plt.close(fig)


def plot_per_prompt(grid: dict, path: str) -> None:
    """One panel per prompt: the commanded (valence, arousal) grid and, for each point, the measured
    mean over seeds, joined by an arrow (a perfect model draws dots only)."""
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    R = grid["rollouts"]
    lv = np.array(grid["levels"])
    prompts = [p["prompt"] for p in grid["per_prompt"]]
    cols = 6
    rows = (len(prompts) + cols - 1) // cols
    fig, axes = plt.subplots(rows, cols, figsize=(2.4 * cols, 2.5 * rows), squeeze=False)
    V, A = np.meshgrid(lv, lv)
    for k, (p, pp) in enumerate(zip(prompts, grid["per_prompt"])):
        ax = axes[k // cols][k % cols]
        mine = [r for r in R if r["prompt"] == p]
        vm = np.array([[np.mean([r["v"] for r in mine if np.isclose(r["v_cmd"], v) and np.isclose(r["a_cmd"], a)]) for v in lv] for a in lv])
        am = np.array([[np.mean([r["a"] for r in mine if np.isclose(r["v_cmd"], v) and np.isclose(r["a_cmd"], a)]) for v in lv] for a in lv])
        ax.scatter(V, A, s=4, color="k")
        ax.quiver(V, A, vm - V, am - A, angles="xy", scale_units="xy", scale=1, width=0.006, color="tab:red", alpha=0.6)
        ax.scatter(vm, am, s=5, color="tab:red")
        ax.set_xlim(-1.05, 1.05), ax.set_ylim(-1.05, 1.05), ax.set_aspect("equal")
        ax.set_title(f"{p}\nV rho {pp['valence_rho']:+.2f}, A rho {pp['arousal_rho']:+.2f}", fontsize=7)
        ax.tick_params(labelsize=6)
    for k in range(len(prompts), rows * cols):
        axes[k // cols][k % cols].axis("off")
    fig.suptitle("Commanded (black) -> measured (red, mean over seeds), per prompt; x valence, y arousal", fontsize=10)
    fig.tight_layout()
    fig.savefig(path, dpi=100)
    plt.close(fig)


def fmt(x: float) -> str:
    return "nan" if x is None or (isinstance(x, float) and math.isnan(x)) else f"{x:+.2f}"


def markdown(res: dict) -> str:
    g = res["affect"]
    out = ["### Affect control", "",
           f"{len(g['per_prompt'])} {res['args']['prompts_split'].replace('_', '-')} prompts x {len(g['levels'])} x {len(g['levels'])} commanded (valence, arousal) "
           f"in [-0.8, 0.8] x {res['args']['seeds']} seeds = {len(g['rollouts'])} rollouts of {res['args']['seconds']:g} s, "
           f"measured over primitives {res['args']['skip']}+.", "",
           "| | valence rho | valence slope | arousal rho | arousal slope | cross rho (V cmd, A meas) | cross rho (A cmd, V meas) |",
           "|---|---|---|---|---|---|---|"]
    for k, name in (("pooled", "pooled"), ("within_prompt", "within prompt (prompt mean removed)")):
        s = g["summary"][k]
        out.append(f"| {name} | {fmt(s['valence_rho'])} | {fmt(s['valence_slope'])} | {fmt(s['arousal_rho'])} | "
                   f"{fmt(s['arousal_slope'])} | {fmt(s['cross_vcmd_arousal_rho'])} | {fmt(s['cross_acmd_valence_rho'])} |")
    out.append("| target | >= 0.90 | 0.8 .. 1.2 | >= 0.90 | 0.8 .. 1.2 | \\|rho\\| <= 0.1 | \\|rho\\| <= 0.1 |")
    out += ["", "Per prompt (span: measured mean at commanded +0.8 minus at -0.8; target within every prompt: "
            "rho >= 0.8 and span >= 0.8 on each axis):", "",
            "| prompt | mean V | V rho | V slope | V span | mean A | A rho | A slope | A span |", "|---|---|---|---|---|---|---|---|---|"]
    for p in g["per_prompt"]:
        out.append(f"| {p['prompt']} | {fmt(p['valence_mean'])} | {fmt(p['valence_rho'])} | {fmt(p['valence_slope'])} | "
                   f"{fmt(p.get('valence_span'))} | {fmt(p['arousal_mean'])} | {fmt(p['arousal_rho'])} | "
                   f"{fmt(p['arousal_slope'])} | {fmt(p.get('arousal_span'))} |")
    out += ["", "### 60 s rollouts with edits", "",
            "| seed | finite | clamped joint values | root z (m) | lowest sole z (m) | contact | slide mean / p95 (m/s) | jerk median / p95 / max (rad/s^3) |",
            "|---|---|---|---|---|---|---|---|"]
    for r in res["plausibility"]["runs"]:
        out.append(f"| {r['seed']} | {'yes' if r['finite'] else 'NO'} | {r['clamped_joint_values']} of {r['joint_values']} | "
                   f"{r['root_z_min']:.3f} .. {r['root_z_max']:.3f} | {r['lowest_sole_min']:+.3f} .. {r['lowest_sole_max']:+.3f} | "
                   f"{100 * r['contact_fraction']:.0f} % | {r['slide_mean_mps']:.3f} / {r['slide_p95_mps']:.3f} | "
                   f"{r['jerk_median']:.1f} / {r['jerk_p95']:.1f} / {r['jerk_max']:.0f} |")
    if "reference" in res:
        r = res["reference"]
        out.append(f"| held-out corpus ({r['segments']} segments, {r['frames']} frames) | — | — | "
                   f"{r['root_z_min']:.3f} .. {r['root_z_max']:.3f} | {r['lowest_sole_min']:+.3f} .. {r['lowest_sole_max']:+.3f} | "
                   f"{100 * r['contact_fraction']:.0f} % | {r['slide_mean_mps']:.3f} / {r['slide_p95_mps']:.3f} | "
                   f"{r['jerk_median']:.1f} / {r['jerk_p95']:.1f} / {r['jerk_max']:.0f} |")
    s = res["speed"]
    b = s["bench"]
    out += ["", "### Speed (one thread)", "",
            "| | min | median | max (ms per primitive) | floor (ms) | median / floor |", "|---|---|---|---|---|---|",
            f"| `pamor generate` (this model) | {s['generate_ms'][0]:.1f} | {s['generate_ms'][1]:.1f} | {s['generate_ms'][2]:.1f} | "
            f"{b['floor_ms']:.2f} | {s['generate_ratio_to_floor']:.2f} |",
            f"| `pamor bench --preset {b['preset']}` (random weights) | {b['ms_per_primitive']['min']:.1f} | "
            f"{b['ms_per_primitive']['median']:.1f} | {b['ms_per_primitive']['max']:.1f} | {b['floor_ms']:.2f} | "
            f"{b['ms_per_primitive']['median'] / b['floor_ms']:.2f} |",
            "", f"Read bandwidth in the same run: {b['read_bandwidth_gbs']:.1f} GB/s; weights streamed per primitive "
            f"{b['weight_bytes_per_primitive'] / 1e6:.1f} MB."]
    return "\n".join(out) + "\n"


def guidance_weights(text: str) -> List[float]:
    try:
        w = [float(x) for x in text.split(",")]
    except ValueError:
        w = []
    if len(w) != 3 or not all(0.0 <= x <= 20.0 for x in w):
        raise argparse.ArgumentTypeError(f"needs 3 weights in [0, 20] separated by commas, got '{text}'")
    return w


def main(argv=None) -> int:
    ap = argparse.ArgumentParser(prog="python3 -m pamor_train.evaluate", description=__doc__,
                                 formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--pamor", required=True, help="the pamor executable")
    ap.add_argument("--model", required=True)
    ap.add_argument("--corpus", required=True, help="for the canonical prompts")
    ap.add_argument("--out", required=True)
    ap.add_argument("--preset", default="small", help="for the bench beside it")
    ap.add_argument("--jobs", type=int, default=2)
    ap.add_argument("--seeds", type=int, default=3)
    ap.add_argument("--grid", type=int, default=7)
    ap.add_argument("--seconds", type=float, default=4.0)
    ap.add_argument("--skip", type=int, default=2, help="primitives not measured at the start of a rollout")
    ap.add_argument("--prompts", type=int, default=0, help="only the first N prompts (quick runs)")
    ap.add_argument("--prompts-split", choices=("held_out", "train"), default="held_out",
                    help="the split whose action classes give the canonical prompts")
    ap.add_argument("--guidance", type=guidance_weights, default=None, metavar="T,V,A",
                    help="the composer's weights for every rollout, each in [0, 20] (default: the model's)")
    ap.add_argument("--generate-args", default="", help="more options for every pamor generate, e.g. "
                    "'--no-ground-correction --boundary-blend 0' (the model's raw output)")
    ap.add_argument("--metrics", action="store_true", help="the text-to-motion metrics (docs/evaluation.md) instead")
    ap.add_argument("--evaluator", help="with --metrics: the evaluator folder (weights/evaluator-small)")
    ap.add_argument("--single", help="with --metrics: a single-prior ablation model folder (PyTorch rows)")
    ap.add_argument("--motion-space", help="with --metrics: a motion-space ablation model folder (PyTorch rows)")
    ap.add_argument("--per-class", type=int, default=32, help="with --metrics: windows per class and set")
    ap.add_argument("--replications", type=int, default=3, help="with --metrics: independent draws")
    a = ap.parse_args(argv)
    if a.metrics:
        return metrics_main(a, ap)
    import shlex
    GENERATE_ARGS[:] = shlex.split(a.generate_args)
    os.makedirs(a.out, exist_ok=True)
    prompts = canonical_prompts(a.corpus, a.prompts_split)
    if a.prompts:
        prompts = prompts[:a.prompts]
    with tempfile.TemporaryDirectory() as tmp:
        res = {"args": vars(a), "prompts": prompts}
        res["affect"] = affect_grid(a, prompts, tmp)
        res["plausibility"] = plausibility(a, prompts, tmp)
        res["reference"] = reference(a.corpus)
        res["speed"] = speed(a, tmp)
    tmp_json = os.path.join(a.out, "results.json.partial")
    with open(tmp_json, "w", encoding="utf-8") as f:
        json.dump(res, f, indent=1)
    os.replace(tmp_json, os.path.join(a.out, "results.json"))
    plot(res["affect"], os.path.join(a.out, "affect_control.png"))
    plot_per_prompt(res["affect"], os.path.join(a.out, "affect_per_prompt.png"))
    md = markdown(res)
    with open(os.path.join(a.out, "results.md"), "w", encoding="utf-8") as f:
        f.write(md)
    print(md)
    return 0


def metrics_main(a, ap) -> int:
    from . import eval_metrics
    if not a.evaluator:
        ap.error("--metrics needs --evaluator DIR (weights/evaluator-small)")
    if a.per_class < 10 or a.replications < 1:
        ap.error("--per-class must be at least 10 (MultiModality pairs) and --replications at least 1")
    if a.generate_args:
        ap.error("--metrics scores pamor generate's own post-processing: --generate-args does not apply")
    os.makedirs(a.out, exist_ok=True)
    with tempfile.TemporaryDirectory() as tmp:
        res = eval_metrics.run(a, run_jobs, tmp)
    res["args"] = {k: v for k, v in vars(a).items() if k in ("pamor", "model", "evaluator", "single", "corpus",
                                                             "motion_space", "per_class", "replications", "jobs", "guidance")}
    tmp_json = os.path.join(a.out, "metrics.json.partial")
    with open(tmp_json, "w", encoding="utf-8") as f:
        json.dump(res, f, indent=1)
    os.replace(tmp_json, os.path.join(a.out, "metrics.json"))
    eval_metrics.plot(res, os.path.join(a.out, "metrics_accuracy.png"))
    eval_metrics.plot_affect_cost(res, os.path.join(a.out, "metrics_affect_cost.png"))
    md = eval_metrics.markdown(res)
    with open(os.path.join(a.out, "metrics.md"), "w", encoding="utf-8") as f:
        f.write(md)
    print(md)
    return 0


if __name__ == "__main__":
    sys.exit(main())

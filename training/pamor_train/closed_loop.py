"""The executed-affect experiments of docs/closed-loop.md, through `pamor affect-sim` (the robot
bridge of `pamor g1` and a MuJoCo G1 in one process, on simulated time). Not a test: it measures and
reports, whatever the numbers are.

  /usr/bin/python3 -m pamor_train.closed_loop --pamor build/tools/pamor --model weights/pamor-small \
      --out OUT [--jobs 2] [--seeds 3] [--grid 5] [--hold 6] [--prompts "wave right hand;walk forward"] \
      [--kp-scales 0.5,2] [--loop-kp K --loop-ki K] [--root follow|fixed] [--reuse]
  /usr/bin/python3 -m pamor_train.closed_loop --margins   # the loop's stability limits, and exit

Per prompt and seed, one rollout holds each target of a grid x grid of (valence, arousal) in
[-0.8, 0.8] for --hold seconds, in an order shuffled by the seed, after 4 s at (0, 0); once open
loop and once with --affect-loop. Per held target, the steady value is the mean of the windows in
the second half of its hold. Scored against the target, pooled over prompts, seeds and targets:
Spearman rho and least-squares slope per axis, cross-axis rho (target valence vs executed arousal
and the reverse), the mean |steady-state error| (all targets, and those the closed loop reached
without its command at +-1), and the settling time after a step: the first window after which the
mean over steps of |executed - target| stays within 0.1 of its mean over the second half. The same
for the generator's own label of the motion it made (generated-measured). With --kp-scales, the
open-loop runs again with the tracking stiffness scaled.

Writes OUT/closed_loop.json, OUT/closed_loop.md (the tables), OUT/closed_loop_plane.png (target
vs steady executed, open and closed loop, per prompt), OUT/closed_loop_steps.png (error after a
step) and OUT/closed_loop_kp.png (executed arousal vs tracking stiffness)."""
import argparse
import concurrent.futures as cf
import csv
import json
import math
import os
import random
import subprocess
import sys
from typing import Dict, List

import numpy as np

from .evaluate import slope, spearman

WARMUP_S = 4.0
DEFAULT_PROMPTS = ["wave right hand", "walk forward", "raise both hands", "bow"]


def schedule(grid: int, hold: float, seed: int) -> List[tuple]:
    levels = np.linspace(-0.8, 0.8, grid)
    targets = [(float(v), float(a)) for v in levels for a in levels]
    random.Random(1000 + seed).shuffle(targets)
    return [(WARMUP_S + k * hold, v, a) for k, (v, a) in enumerate(targets)]


def run_one(a, prompt: str, seed: int, closed: bool, kp_scale: float, out_csv: str) -> dict:
    sch = schedule(a.grid, a.hold, seed)
    duration = sch[-1][0] + a.hold
    cmd = [a.pamor, "affect-sim", "--model", a.model, "--prompt", prompt, "--seed", str(seed), "--duration", f"{duration:g}",
           "--schedule", ";".join(f"{t:g}:{v:.4f},{ar:.4f}" for t, v, ar in sch), "--kp-scale", f"{kp_scale:g}",
           "--root", a.root, "--csv", out_csv]
    if closed:
        cmd += ["--affect-loop", "--loop-kp", f"{a.loop_kp:g}", "--loop-ki", f"{a.loop_ki:g}"]
    summary_path = out_csv[:-4] + ".summary.txt"
    if not (a.reuse and os.path.exists(out_csv) and os.path.exists(summary_path)):
        r = subprocess.run(cmd, capture_output=True, text=True)
        if r.returncode != 0:
            raise RuntimeError(f"{' '.join(cmd)} failed ({r.returncode}): {r.stderr.strip()}")
        with open(summary_path, "w") as f:
            f.write(" ".join(cmd) + "\n" + r.stdout)
    with open(out_csv, newline="") as f:
        rows = [{k: (v if k == "safety_state" else float(v)) for k, v in row.items()} for row in csv.DictReader(f)]
    with open(summary_path) as f:
        last = [l for l in f.read().splitlines() if l.startswith("affect-sim:")][-1]
    return {"prompt": prompt, "seed": seed, "closed": closed, "kp_scale": kp_scale, "schedule": sch, "rows": rows,
            "summary": last}


def segments(run: dict, hold: float) -> List[dict]:
    """Per held target: the windows of its hold (times relative to its start), the steady values."""
    out = []
    rows = run["rows"]
    for t0, v, ar in run["schedule"]:
        seg = [r for r in rows if t0 < r["t_end"] <= t0 + hold]
        late = [r for r in seg if r["t_end"] > t0 + hold / 2]
        if not late:
            continue
        mean = lambda key, rs=late: float(np.mean([r[key] for r in rs]))
        out.append({"prompt": run["prompt"], "t0": t0, "target_v": v, "target_a": ar, "exec_v": mean("executed_v"), "exec_a": mean("executed_a"),
                    "gen_v": mean("generated_v"), "gen_a": mean("generated_a"),
                    "sat_v": mean("saturated_v"), "sat_a": mean("saturated_a"),
                    "err_v": [r["executed_v"] - v for r in seg], "err_a": [r["executed_a"] - ar for r in seg],
                    "cmd_v": mean("loop_v") if run["closed"] else v, "cmd_a": mean("loop_a") if run["closed"] else ar})
    return out


def scores(segs: List[dict], key: str, windows_per_hold: int) -> dict:
    """key: 'exec' or 'gen'."""
    tv = np.array([s["target_v"] for s in segs]); ta = np.array([s["target_a"] for s in segs])
    mv = np.array([s[key + "_v"] for s in segs]); ma = np.array([s[key + "_a"] for s in segs])
    out = {"n": len(segs),
           "v_rho": spearman(tv, mv), "v_slope": slope(tv, mv), "a_rho": spearman(ta, ma), "a_slope": slope(ta, ma),
           "cross_v_to_a": spearman(tv, ma), "cross_a_to_v": spearman(ta, mv),
           "v_sse": float(np.mean(np.abs(mv - tv))), "a_sse": float(np.mean(np.abs(ma - ta)))}
    reach_v = np.array([s["sat_v"] < 0.5 for s in segs]); reach_a = np.array([s["sat_a"] < 0.5 for s in segs])
    out["v_sse_reachable"] = float(np.mean(np.abs(mv - tv)[reach_v])) if reach_v.any() else math.nan
    out["a_sse_reachable"] = float(np.mean(np.abs(ma - ta)[reach_a])) if reach_a.any() else math.nan
    out["v_reachable"] = float(reach_v.mean()); out["a_reachable"] = float(reach_a.mean())
    both = reach_v & reach_a
    out["cross_v_to_a_reachable"] = spearman(tv[both], ma[both]) if both.sum() > 2 else math.nan
    out["cross_a_to_v_reachable"] = spearman(ta[both], mv[both]) if both.sum() > 2 else math.nan
    # The steady-state error as a bias: per prompt and target, the steady value averaged over the
    # seeds first (a single hold's mean still carries the windows' noise).
    by = {}
    for s in segs:
        by.setdefault((s["prompt"], s["target_v"], s["target_a"]), []).append(s)
    for ax, t_key in (("v", "target_v"), ("a", "target_a")):
        errs, errs_r = [], []
        for (_, tv_, ta_), ss in by.items():
            e = abs(np.mean([x[key + "_" + ax] for x in ss]) - (tv_ if ax == "v" else ta_))
            errs.append(e)
            if np.mean([x["sat_" + ax] for x in ss]) < 0.5:
                errs_r.append(e)
        out[ax + "_bias"] = float(np.mean(errs))
        out[ax + "_bias_reachable"] = float(np.mean(errs_r)) if errs_r else math.nan
    if key == "exec":
        for ax in ("v", "a"):
            curves = [s["err_" + ax] for s in segs if len(s["err_" + ax]) >= windows_per_hold]
            e = np.mean(np.abs(np.array([c[:windows_per_hold] for c in curves])), axis=0)
            floor = float(e[windows_per_hold // 2:].mean())
            settle = next((k + 1 for k in range(len(e)) if np.all(e[k:] <= floor + 0.1)), len(e))
            out[ax + "_error_curve"] = [float(x) for x in e]
            out[ax + "_settle_windows"] = int(settle)
    return out


def stability_limit(kp: float, ki: float, delay: int, target: float = 0.3) -> float:
    """The smallest plant gain (executed = gain x the command of `delay` windows before) from which
    the loop of include/pamor/runtime/affect_loop.hpp no longer settles within 0.05 of the target
    in 200 windows; nan if it settles up to a gain of 4."""
    for g in np.arange(0.5, 4.0001, 0.05):
        pipe, i, xs = [], 0.0, []
        for _ in range(200):
            c = pipe[-1 - delay] if len(pipe) > delay else 0.0
            x = float(np.clip(g * c, -1.0, 1.0))
            e = target - x
            i_new = float(np.clip(i + ki * e, -1.5, 1.5))
            p = target + kp * e
            if e > 0 and p + i_new > 1.0:
                i_new = max(i, min(i_new, 1.0 - p))
            if e < 0 and p + i_new < -1.0:
                i_new = min(i, max(i_new, -1.0 - p))
            i = i_new
            pipe.append(float(np.clip(p + i, -1.0, 1.0)))
            xs.append(x)
        if np.max(np.abs(np.array(xs[-40:]) - target)) > 0.05:
            return float(round(g, 2))
    return math.nan


def fmt(x, plus=True):
    return "n/a" if x is None or (isinstance(x, float) and math.isnan(x)) else (f"{x:+.2f}" if plus else f"{x:.2f}")


def main(argv=None):
    p = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    p.add_argument("--margins", action="store_true", help="only print the loop's stability limits for a few gains, and exit")
    p.add_argument("--pamor")
    p.add_argument("--model")
    p.add_argument("--out")
    p.add_argument("--jobs", type=int, default=2)
    p.add_argument("--seeds", type=int, default=3)
    p.add_argument("--grid", type=int, default=5)
    p.add_argument("--hold", type=float, default=6.0)
    p.add_argument("--prompts", default=";".join(DEFAULT_PROMPTS))
    p.add_argument("--kp-scales", default="0.5,2")
    p.add_argument("--loop-kp", type=float, default=0.1)
    p.add_argument("--loop-ki", type=float, default=0.2)
    p.add_argument("--root", default="follow", choices=["follow", "fixed"])
    p.add_argument("--reuse", action="store_true", help="read the rollouts OUT already has instead of running them again")
    a = p.parse_args(argv)
    if a.margins:
        print("| kp, ki | the loop no longer settles from a plant gain of (delay 2 / 3 windows) |\n|---|---|")
        for kp, ki in ((0.1, 0.2), (0.15, 0.3), (0.2, 0.4)):
            print(f"| {kp:g}, {ki:g} | {stability_limit(kp, ki, 2):.1f} / {stability_limit(kp, ki, 3):.1f} |")
        return
    if not (a.pamor and a.model and a.out):
        p.error("--pamor, --model and --out are required")
    os.makedirs(a.out, exist_ok=True)
    prompts = [x.strip() for x in a.prompts.split(";") if x.strip()]
    kp_scales = [float(x) for x in a.kp_scales.split(",") if x.strip()]
    windows_per_hold = int(round(a.hold / 0.4))

    tasks = []
    for prompt in prompts:
        for seed in range(1, a.seeds + 1):
            tasks.append((prompt, seed, False, 1.0))
            tasks.append((prompt, seed, True, 1.0))
            for k in kp_scales:
                tasks.append((prompt, seed, False, k))

    def go(t):
        prompt, seed, closed, k = t
        loop = f"closed_kp{a.loop_kp:g}_ki{a.loop_ki:g}" if closed else "open"
        name = f"{prompt.replace(' ', '_')}_s{seed}_{a.root}_{loop}_kp{k:g}.csv"
        r = run_one(a, prompt, seed, closed, k, os.path.join(a.out, name))
        print(f"{prompt!r} seed {seed} {'closed' if closed else 'open'} kp x{k:g}: {r['summary']}", file=sys.stderr, flush=True)
        return r

    with cf.ThreadPoolExecutor(a.jobs) as ex:
        runs = list(ex.map(go, tasks))

    def pick(closed, k, prompt=None):
        return [s for r in runs if r["closed"] == closed and r["kp_scale"] == k and (prompt is None or r["prompt"] == prompt)
                for s in segments(r, a.hold)]

    res = {"args": vars(a), "pooled": {}, "per_prompt": {}, "kp": {}, "safety": {}}
    res["pooled"]["generated"] = scores(pick(False, 1.0), "gen", windows_per_hold)
    res["pooled"]["open"] = scores(pick(False, 1.0), "exec", windows_per_hold)
    res["pooled"]["closed"] = scores(pick(True, 1.0), "exec", windows_per_hold)
    for prompt in prompts:
        res["per_prompt"][prompt] = {"generated": scores(pick(False, 1.0, prompt), "gen", windows_per_hold),
                                     "open": scores(pick(False, 1.0, prompt), "exec", windows_per_hold),
                                     "closed": scores(pick(True, 1.0, prompt), "exec", windows_per_hold)}
    for k in [1.0] + kp_scales:
        segs = pick(False, k)
        res["kp"][f"{k:g}"] = {"scores": scores(segs, "exec", windows_per_hold),
                               "mean_exec_a": float(np.mean([s["exec_a"] for s in segs])),
                               "mean_gen_a": float(np.mean([s["gen_a"] for s in segs]))}
    for r in runs:
        key = f"{'closed' if r['closed'] else 'open'} kp x{r['kp_scale']:g}"
        last = r["rows"][-1]
        tracking = [row for row in r["rows"] if row["t_end"] > WARMUP_S]
        d = res["safety"].setdefault(key, {"runs": 0, "seconds": 0.0, "position_clamps": 0, "velocity_limits": 0,
                                           "acceleration_limits": 0, "holds_before_the_end": 0})
        d["runs"] += 1
        d["seconds"] += tracking[-1]["t_end"] - WARMUP_S if tracking else 0.0
        for c in ("position_clamps", "velocity_limits", "acceleration_limits"):
            d[c] += int(last[c])
        end = r["schedule"][-1][0] + a.hold
        d["holds_before_the_end"] += int(max([row["holds"] for row in r["rows"] if row["t_end"] <= end] or [0]))
    res["samples"] = {"runs": len(runs)}
    with open(os.path.join(a.out, "closed_loop.json"), "w") as f:
        json.dump({**res, "runs": [{k: v for k, v in r.items() if k != "rows"} for r in runs]}, f, indent=1)
    write_md(a, res, prompts, kp_scales)
    plots(a, runs, res, prompts, kp_scales, windows_per_hold)


def write_md(a, res, prompts, kp_scales):
    L = ["| | V rho | V slope | A rho | A slope | cross V->A | cross A->V | reachable: cross V->A / A->V | steady error V / A | "
         "reachable (share): steady error V / A | seed-mean error, reachable: V / A | settle V / A (windows) |",
         "|---|---|---|---|---|---|---|---|---|---|---|---|"]

    def row(name, s):
        settle = f"{s['v_settle_windows']} / {s['a_settle_windows']}" if "v_settle_windows" in s else "—"
        return (f"| {name} | {fmt(s['v_rho'])} | {fmt(s['v_slope'])} | {fmt(s['a_rho'])} | {fmt(s['a_slope'])} | "
                f"{fmt(s['cross_v_to_a'])} | {fmt(s['cross_a_to_v'])} | {fmt(s['cross_v_to_a_reachable'])} / "
                f"{fmt(s['cross_a_to_v_reachable'])} | {fmt(s['v_sse'], False)} / {fmt(s['a_sse'], False)} | "
                f"({100 * s['v_reachable']:.0f} % / {100 * s['a_reachable']:.0f} %) {fmt(s['v_sse_reachable'], False)} / "
                f"{fmt(s['a_sse_reachable'], False)} | {fmt(s['v_bias_reachable'], False)} / {fmt(s['a_bias_reachable'], False)} | "
                f"{settle} |")
    out = ["## Pooled", ""] + L
    for k, name in (("generated", "(a) generated-measured"), ("open", "(b) executed, open loop"), ("closed", "(c) executed, closed loop")):
        out.append(row(name, res["pooled"][k]))
    out += ["", "## Per prompt", ""] + L
    for prompt in prompts:
        for k, name in (("generated", "generated"), ("open", "open"), ("closed", "closed")):
            out.append(row(f"{prompt}: {name}", res["per_prompt"][prompt][k]))
    out += ["", "## Tracking stiffness (open loop)", "",
            "| kp x | A rho | A slope | mean executed A | mean generated A | V rho | V slope |", "|---|---|---|---|---|---|---|"]
    for k, d in res["kp"].items():
        s = d["scores"]
        out.append(f"| {k} | {fmt(s['a_rho'])} | {fmt(s['a_slope'])} | {fmt(d['mean_exec_a'])} | {fmt(d['mean_gen_a'])} | "
                   f"{fmt(s['v_rho'])} | {fmt(s['v_slope'])} |")
    out += ["", "## Safety layer", "", "| runs | simulated s | position clamps | velocity limits | acceleration limits | holds before the end |",
            "|---|---|---|---|---|---|"]
    for k, d in res["safety"].items():
        out.append(f"| {k}: {d['runs']} | {d['seconds']:.0f} | {d['position_clamps']} | {d['velocity_limits']} | "
                   f"{d['acceleration_limits']} | {d['holds_before_the_end']} |")
    with open(os.path.join(a.out, "closed_loop.md"), "w") as f:
        f.write("\n".join(out) + "\n")
    print("\n".join(out))


def plots(a, runs, res, prompts, kp_scales, windows_per_hold):
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    def steady(closed, prompt, k=1.0):
        segs = [s for r in runs if r["closed"] == closed and r["prompt"] == prompt and r["kp_scale"] == k for s in segments(r, a.hold)]
        by = {}
        for s in segs:
            by.setdefault((s["target_v"], s["target_a"]), []).append(s)
        return {t: (np.mean([s["exec_v"] for s in ss]), np.mean([s["exec_a"] for s in ss]),
                    np.mean([s["gen_v"] for s in ss]), np.mean([s["gen_a"] for s in ss])) for t, ss in by.items()}

    fig, axes = plt.subplots(1, len(prompts), figsize=(3.6 * len(prompts), 3.9), squeeze=False)
    for ax, prompt in zip(axes[0], prompts):
        o, c = steady(False, prompt), steady(True, prompt)
        for t in o:
            ax.plot([t[0], o[t][0]], [t[1], o[t][1]], color="tab:blue", lw=0.6, alpha=0.6)
            ax.plot([t[0], c[t][0]], [t[1], c[t][1]], color="tab:red", lw=0.6, alpha=0.6)
        ax.scatter([t[0] for t in o], [t[1] for t in o], s=14, color="black", label="target", zorder=3)
        ax.scatter([o[t][0] for t in o], [o[t][1] for t in o], s=10, color="tab:blue", label="executed, open loop", zorder=2)
        ax.scatter([c[t][0] for t in c], [c[t][1] for t in c], s=10, color="tab:red", label="executed, closed loop", zorder=2)
        ax.set_title(prompt, fontsize=9)
        ax.set_xlim(-1.05, 1.05); ax.set_ylim(-1.05, 1.05); ax.set_aspect("equal"); ax.grid(alpha=0.3)
        ax.set_xlabel("valence")
    axes[0][0].set_ylabel("arousal")
    axes[0][0].legend(fontsize=7, loc="lower left")
    fig.suptitle(f"target -> executed (mean of {a.seeds} seeds, second half of each {a.hold:g} s hold)", fontsize=10)
    fig.tight_layout()
    fig.savefig(os.path.join(a.out, "closed_loop_plane.png"), dpi=110)
    plt.close(fig)

    fig, axes = plt.subplots(1, 2, figsize=(9, 3.4))
    t = (np.arange(windows_per_hold) + 1) * 0.4
    for ax, axis, name in zip(axes, ("v", "a"), ("valence", "arousal")):
        for mode, color in (("open", "tab:blue"), ("closed", "tab:red")):
            ax.plot(t, res["pooled"][mode][axis + "_error_curve"], color=color, label=f"{mode} loop")
        ax.axvline(2.0, color="gray", ls=":", lw=1)
        ax.set_xlabel("time after the target changed (s)"); ax.set_ylabel(f"mean |executed - target| ({name})")
        ax.grid(alpha=0.3); ax.set_ylim(bottom=0)
    axes[0].legend(fontsize=8)
    fig.tight_layout()
    fig.savefig(os.path.join(a.out, "closed_loop_steps.png"), dpi=110)
    plt.close(fig)

    fig, ax = plt.subplots(figsize=(4.6, 3.4))
    ks = sorted(float(k) for k in res["kp"])
    levels = sorted({s["target_a"] for r in runs for s in segments(r, a.hold)})
    for k in ks:
        segs = [s for r in runs if not r["closed"] and r["kp_scale"] == k for s in segments(r, a.hold)]
        ax.plot(levels, [np.mean([s["exec_a"] for s in segs if s["target_a"] == l]) for l in levels], marker="o", label=f"kp x {k:g}")
    segs = [s for r in runs if not r["closed"] and r["kp_scale"] == 1.0 for s in segments(r, a.hold)]
    ax.plot(levels, [np.mean([s["gen_a"] for s in segs if s["target_a"] == l]) for l in levels], color="gray", ls="--", label="generated")
    ax.plot([-0.8, 0.8], [-0.8, 0.8], color="black", lw=0.6)
    ax.set_xlabel("commanded arousal (open loop)"); ax.set_ylabel("executed arousal"); ax.grid(alpha=0.3)
    ax.legend(fontsize=8)
    fig.tight_layout()
    fig.savefig(os.path.join(a.out, "closed_loop_kp.png"), dpi=110)
    plt.close(fig)


if __name__ == "__main__":
    main()

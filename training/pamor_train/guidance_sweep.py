"""Guidance calibration through the shipped C++ generator (`pamor generate --batch`): every point of
a grid of composer weights (text, valence, arousal) is scored on the *training* split's canonical
prompts x a grid of commanded (valence, arousal) x seeds, by the labeller, as docs/results.md scores
the held-out prompts, plus the motion's joint jerk. Not a test: it measures and reports.

  /usr/bin/python3 -m pamor_train.guidance_sweep --pamor build/tools/pamor --model weights/pamor-small \
      --corpus corpus --out sweep [--text 3,5,8] [--valence 2,5,8,12] [--arousal 2,5,8,12] \
      [--variants 5:0,7:0,10:0.5,10:0.7,5:0.7] [--grid 3] [--seeds 1]

Two passes. (1) Every (text, valence, arousal) weight point with the guidance applied on all 10
steps and no rescaling. (2) The variants at the best admissible point of (1): "K:PHI" = valence and
arousal guidance on the first K denoising steps only, guidance rescaling PHI.

Choice (stated, applied in this order): points whose pooled cross-axis |rho| are both <= 0.10 and
whose median joint jerk is <= 1.25 x that of the model's current default are admissible; among
them the highest score = min(valence rho, arousal rho) - 0.25 (|valence slope - 1| + |arousal
slope - 1|) wins, except that points within TIE (0.05) of the best score count as equal and the one
with the largest text weight among them wins (how well the motion follows the prompt is not scored
here, so the text guidance is not traded for a gain this small). Writes OUT/sweep.json, OUT/sweep.md and OUT/sweep.png (the trade-off)."""
import argparse
import json
import os
import sys
import tempfile

import numpy as np

from . import evaluate as E

FPS = 20.0


def numbers(text: str):
    return [float(x) for x in text.split(",") if x.strip()]


def jerk_median(csv: str, skip_frames: int) -> float:
    m = np.loadtxt(csv, delimiter=",", ndmin=2)[skip_frames:]
    return float(np.median(np.abs(np.diff(m[:, 7:], n=3, axis=0)) * FPS ** 3))


def score(s: dict) -> float:
    p = s["pooled"]
    return min(p["valence_rho"], p["arousal_rho"]) - 0.25 * (abs(p["valence_slope"] - 1) + abs(p["arousal_slope"] - 1))


def admissible(s: dict, jerk_limit: float) -> bool:
    p = s["pooled"]
    return abs(p["cross_vcmd_arousal_rho"]) <= 0.10 and abs(p["cross_acmd_valence_rho"]) <= 0.10 and s["jerk_median"] <= jerk_limit


TIE = 0.05


def choose(points, limit: float):
    """The stated rule above: admissible points, best score, ties (within TIE) to the larger text weight
    (then the higher score)."""
    ok = [p for p in points if admissible(p["summary"], limit)]
    if not ok:
        return None
    top = max(p["score"] for p in ok)
    near = [p for p in ok if p["score"] >= top - TIE]
    return max(near, key=lambda p: (p["guidance"][0], p["score"]))


def plot(points, default, chosen, path: str) -> None:
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    fig, axes = plt.subplots(1, 3, figsize=(14, 4.2))
    g = np.array([p["guidance"] for p in points])
    for ax, (key, name) in zip(axes[:2], (("valence", "valence"), ("arousal", "arousal"))):
        w = g[:, 1 if key == "valence" else 2]
        for t in sorted(set(g[:, 0])):
            sel = g[:, 0] == t
            ax.scatter(w[sel] + (t - 5) * 0.08, [p["summary"]["pooled"][key + "_rho"] for p, s in zip(points, sel) if s],
                       s=14, label=f"rho, text {t:g}")
            ax.scatter(w[sel] + (t - 5) * 0.08, [p["summary"]["pooled"][key + "_slope"] for p, s in zip(points, sel) if s],
                       s=14, marker="x", label=f"slope, text {t:g}")
        ax.axhspan(0.8, 1.2, color="0.9", zorder=0)
        ax.axhline(0.9, color="k", lw=0.6, ls="--")
        ax.set_xlabel(f"{name} guidance weight")
        ax.set_title(f"{name}: pooled rho (o) and slope (x)", fontsize=10)
        ax.legend(fontsize=6, ncol=2)
    ax = axes[2]
    cross = [max(abs(p["summary"]["pooled"]["cross_vcmd_arousal_rho"]), abs(p["summary"]["pooled"]["cross_acmd_valence_rho"]))
             for p in points]
    jerk = [p["summary"]["jerk_median"] for p in points]
    sc = [p["score"] for p in points]
    h = ax.scatter(cross, jerk, c=sc, cmap="viridis", s=18)
    fig.colorbar(h, ax=ax, label="score")
    for p, mark, label in ((default, "s", "previous default"), (chosen, "*", "chosen")):
        if p:
            c = max(abs(p["summary"]["pooled"]["cross_vcmd_arousal_rho"]), abs(p["summary"]["pooled"]["cross_acmd_valence_rho"]))
            ax.scatter([c], [p["summary"]["jerk_median"]], marker=mark, s=120, facecolors="none", edgecolors="r",
                       label=f"{label} {tuple(p['guidance'])}")
    ax.axvline(0.10, color="k", lw=0.6, ls="--")
    ax.set_xlabel("worst pooled cross-axis |rho|")
    ax.set_ylabel("median joint jerk (rad/s^3)")
    ax.legend(fontsize=7)
    ax.set_title("cost of guidance", fontsize=10)
    fig.tight_layout()
    fig.savefig(path, dpi=100)
    plt.close(fig)


def main(argv=None) -> int:
    ap = argparse.ArgumentParser(prog="python3 -m pamor_train.guidance_sweep", description=__doc__,
                                 formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--pamor", required=True)
    ap.add_argument("--model", required=True)
    ap.add_argument("--corpus", required=True, help="for the training split's prompts")
    ap.add_argument("--out", required=True)
    ap.add_argument("--text", default="3,5,8")
    ap.add_argument("--valence", default="2,5,8,12")
    ap.add_argument("--arousal", default="2,5,8,12")
    ap.add_argument("--variants", default="5:0,7:0,10:0.5,10:0.7,5:0.7",
                    help="K:PHI pairs tried at the best weight point (affect guidance steps, rescale); empty: none")
    ap.add_argument("--grid", type=int, default=3, help="commanded levels per axis in [-0.8, 0.8]")
    ap.add_argument("--seeds", type=int, default=1)
    ap.add_argument("--seconds", type=float, default=4.0)
    ap.add_argument("--skip", type=int, default=2)
    ap.add_argument("--jobs", type=int, default=2)
    a = ap.parse_args(argv)
    os.makedirs(a.out, exist_ok=True)
    with open(os.path.join(a.model, "manifest.json"), encoding="utf-8") as f:
        g0 = json.load(f)["diffusion"]["guidance"]
    default_g = [g0["text"], g0["valence"], g0["arousal"]]
    prompts = E.canonical_prompts(a.corpus, "train")
    levels = np.linspace(-0.8, 0.8, a.grid)
    grid_points = [[t, v, ar] for t in numbers(a.text) for v in numbers(a.valence) for ar in numbers(a.arousal)]
    if default_g not in grid_points:
        grid_points.append(default_g)
    def run(settings, tag):
        """settings: [(weights [t, v, a], affect_steps, rescale)] -> scored points."""
        out = []
        with tempfile.TemporaryDirectory() as tmp:
            jobs, owner = [], []
            for gi, (g, k, phi) in enumerate(settings):
                for p in prompts:
                    for v in levels:
                        for ar in levels:
                            for s in range(1, a.seeds + 1):
                                jobs.append({"prompt": p, "valence": float(v), "arousal": float(ar), "seed": s,
                                             "seconds": a.seconds, "guidance": g, "guidance_steps": k, "guidance_rescale": phi,
                                             "out": os.path.join(tmp, f"g{gi}_{len(jobs)}.csv")})
                                owner.append(gi)
            print(f"[sweep] {tag}: {len(settings)} settings x {len(prompts)} prompts x {a.grid}x{a.grid} x {a.seeds} seeds "
                  f"= {len(jobs)} rollouts", file=sys.stderr, flush=True)
            measured = E.run_jobs(a, jobs, tmp, "sweep")
            for gi, (g, k, phi) in enumerate(settings):
                rows, jerks = [], []
                for j, m, o in zip(jobs, measured, owner):
                    if o != gi:
                        continue
                    kept = m["primitives"][a.skip:]
                    rows.append({"prompt": j["prompt"], "v_cmd": j["valence"], "a_cmd": j["arousal"],
                                 "v": float(np.mean([q["v"] for q in kept])), "a": float(np.mean([q["a"] for q in kept]))})
                    jerks.append(jerk_median(j["out"], a.skip * 8))
                s = E.affect_summary(rows, prompts)
                s["jerk_median"] = float(np.median(jerks))
                out.append({"guidance": g, "affect_steps": k, "rescale": phi, "summary": s, "score": score(s), "pass": tag})
        return out

    points = run([(g, 10, 0.0) for g in grid_points], "weights")
    default = next(p for p in points if p["guidance"] == default_g)
    limit = 1.25 * default["summary"]["jerk_median"]
    best = choose(points, limit)
    variants = [(int(k), float(phi)) for k, phi in (v.split(":") for v in a.variants.split(",") if v.strip())]
    if best is not None and variants:
        points += run([(best["guidance"], k, phi) for k, phi in variants], "variants")
    chosen = choose(points, limit)
    res = {"args": vars(a), "prompts": prompts, "default": default_g, "jerk_limit": limit,
           "chosen": {"weights": chosen["guidance"], "affect_steps": chosen["affect_steps"], "rescale": chosen["rescale"]}
           if chosen else None, "points": points}
    tmp_json = os.path.join(a.out, "sweep.json.partial")
    with open(tmp_json, "w", encoding="utf-8") as f:
        json.dump(res, f, indent=1)
    os.replace(tmp_json, os.path.join(a.out, "sweep.json"))
    plot(points, default, chosen, os.path.join(a.out, "sweep.png"))
    lines = ["| guidance (T, V, A), steps, rescale | V rho | V slope | A rho | A slope | cross V->A | cross A->V | worst prompt V / A rho | "
             "jerk median | score | admissible |", "|---|---|---|---|---|---|---|---|---|---|---|"]
    for p in sorted(points, key=lambda p: -p["score"]):
        s, q = p["summary"], p["summary"]["pooled"]
        mark = " **chosen**" if chosen is p else (" (previous default)" if p is default else "")
        lines.append(f"| {p['guidance'][0]:g}, {p['guidance'][1]:g}, {p['guidance'][2]:g}; {p['affect_steps']}; {p['rescale']:g}{mark} | "
                     f"{q['valence_rho']:+.2f} | "
                     f"{q['valence_slope']:+.2f} | {q['arousal_rho']:+.2f} | {q['arousal_slope']:+.2f} | "
                     f"{q['cross_vcmd_arousal_rho']:+.2f} | {q['cross_acmd_valence_rho']:+.2f} | "
                     f"{s['worst_prompt']['valence_rho']:+.2f} / {s['worst_prompt']['arousal_rho']:+.2f} | "
                     f"{s['jerk_median']:.0f} | {p['score']:+.3f} | {'yes' if admissible(s, limit) else 'no'} |")
    md = "\n".join(lines) + "\n"
    with open(os.path.join(a.out, "sweep.md"), "w", encoding="utf-8") as f:
        f.write(md)
    print(md)
    print(f"chosen: {res['chosen']}", file=sys.stderr)
    return 0


if __name__ == "__main__":
    sys.exit(main())

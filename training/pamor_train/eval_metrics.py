"""The text-to-motion evaluation of docs/evaluation.md: the standard metrics (metrics.py) on the
embeddings of the G1 evaluator (evaluator.py), for real held-out motion and for a model's motion,
row by row. Run through `python3 -m pamor_train.evaluate --metrics` (its --help lists the options).

Protocol, per replication r = 0 .. R-1 (every row sees the same draws):
- Real reference set: `per_class` random 2 s crops (40 feature frames) of held-out segments of
  every action class, interleaved one per class (item j * C + c is crop j of class c).
- Prompts and affect: each item's prompt is its class's canonical prompt (the first of the
  class); its commanded valence and arousal are drawn uniformly from [-0.8, 0.8]; its seed is
  1 + r * per_class + j.
- Generated rows: a 2.8 s rollout (7 primitives) per item from the standing pose; the last 41
  frames (2 s, after the first 0.8 s that leaves the start) are the window scored. Its measured
  valence and arousal are the labeller's (`pamor label`) mean over those frames.
- Metrics: FID against the reference set; R-precision top-1/2/3 in groups of one item per class
  (each group's texts are the C distinct prompts; chance is k / C); MM-Distance; Diversity (300
  pairs); MultiModality (10 pairs per prompt); action accuracy of the evaluator's action head; and,
  for generated rows, the rank correlation and least-squares slope of measured on commanded
  valence / arousal and the cross-axis rank correlations. Median joint jerk (rad/s^3) of the windows.
Each figure is reported as the mean over the R replications with a 95 % interval
(mean +- 1.96 sd / sqrt(R)).

Rows: "real (held-out)" (a second, independent draw of held-out crops: the floor every generated
figure is read against), "real (training split)", the model through `pamor generate` with its
default settings (or --guidance), the same with the valence and arousal priors off (guidance text
weight only), and, with --single DIR, the ablation pair through the PyTorch reference rollout (no
post-processing: no blend, smoothing or foot correction, on both rows alike): the model's three
composed priors and the single-prior ablation (configs/small-single-prior.json); with
--motion-space DIR, the motion-space ablation (configs/small-motion-space.json) beside them.
"""
from __future__ import annotations

import json
import math
import os
import sys
import time
from typing import Dict, List, Optional

import numpy as np
import torch

from . import config as C
from . import evaluator as E
from . import features as F
from . import metrics as M

SECONDS = 2.8            # 7 primitives; the window is the last 41 motion frames
START = (0.0, 0.0, 0.793)  # the generator's nominal standing pose: root height, zero joint angles


class Clock:
    """Progress lines with elapsed time and an ETA from the stages' expected shares of the work."""

    def __init__(self, total_units: float):
        self.t0, self.total, self.done = time.time(), total_units, 0.0

    def step(self, units: float, what: str) -> None:
        self.done += units
        el = time.time() - self.t0
        eta = el / self.done * (self.total - self.done) if self.done > 0 else float("nan")
        print(f"[metrics] {what} | {self.done / self.total:5.1%}, {el / 60:.1f} min, ETA {eta / 60:.1f} min",
              file=sys.stderr, flush=True)


def window_features(motion: np.ndarray, window: int) -> np.ndarray:
    """The last window + 1 frames of a motion [N, 36] -> [window, 69] features."""
    if len(motion) < window + 1 or not np.all(np.isfinite(motion)):
        raise ValueError(f"a rollout of {len(motion)} frames (or with a non-finite value) cannot give a {window}-frame window")
    m = motion[-(window + 1):]
    return F.encode(m[:, 0:3], m[:, 3:7], m[:, 7:], float(C.FPS)).astype(np.float32)


def jerk_median(windows: np.ndarray) -> float:
    """Median |third difference| of the joint angles (feature columns of q) x fps^3."""
    q = windows[:, :, F.Q]
    return float(np.median(np.abs(np.diff(q, n=3, axis=1)))) * C.FPS ** 3


def measured_va(pamor, csv: str, stats: str, frames: int) -> np.ndarray:
    """The labeller's mean valence and arousal over the last `frames` frames of a motion CSV."""
    lab = pamor.label(csv, float(C.FPS), stats, csv + ".va.csv")
    return np.nanmean(lab[-frames:, 6:8], axis=0)


def score(ev: E.Evaluator, feats: np.ndarray, labels: np.ndarray, text_of_class: Dict[int, np.ndarray],
          ref: np.ndarray, classes: List[int], rng: np.random.Generator, va=None) -> dict:
    """Every metric of one set of windows (interleaved one per class), against the reference embeddings."""
    e = ev.embed_motion(feats)
    t = np.stack([text_of_class[c] for c in labels])
    rp = M.r_precision(e, t, (1, 2, 3), group=len(classes))
    out = {"fid": M.fid(ref, e), "r1": rp[1], "r2": rp[2], "r3": rp[3], "mm_dist": M.matching_distance(e, t),
           "diversity": M.diversity(e, min(300, len(e)), rng),  # 300 pairs in the protocol; fewer in quick runs
           "multimodality": M.multimodality([e[labels == c] for c in classes], 10, rng),
           "jerk": jerk_median(feats)}
    pred = ev.classify(e)
    out["accuracy"] = M.accuracy(pred, labels)
    out["accuracy_per_class"] = {int(c): float(np.mean(pred[labels == c] == c)) for c in classes}
    out["predicted"] = pred.tolist()
    if va is not None:
        from .evaluate import slope, spearman
        cmd, meas = va
        out.update(v_rho=spearman(cmd[:, 0], meas[:, 0]), a_rho=spearman(cmd[:, 1], meas[:, 1]),
                   v_slope=slope(cmd[:, 0], meas[:, 0]), a_slope=slope(cmd[:, 1], meas[:, 1]),
                   cross_v_to_a=spearman(cmd[:, 0], meas[:, 1]), cross_a_to_v=spearman(cmd[:, 1], meas[:, 0]))
    return out


# --- the PyTorch reference rollout, batched ---------------------------------------------------

def standing_history(mvae, history: int) -> torch.Tensor:
    """Normalised history of the robot standing still at the nominal pose (as Generator::reset)."""
    pos = np.tile(np.asarray(START), (2, 1))
    quat = np.tile([0.0, 0.0, 0.0, 1.0], (2, 1))
    f = torch.as_tensor(F.encode(pos, quat, np.zeros((2, 29)), float(C.FPS)), dtype=torch.float32)
    return mvae.norm.normalize(f.repeat(history, 1))


@torch.no_grad()
def compose(priors: Dict[str, torch.nn.Module], conds: Dict[str, torch.Tensor], guidance, rescale: float,
            affect: bool, step: int, hist: torch.Tensor, z: torch.Tensor) -> torch.Tensor:
    """diffusion.Composer's formula for a batch: z0_text^u + sum_i lambda_i (z0_i^c - z0_i^u), then the
    guidance rescaling per item. `priors["text"]` may be the joint prior, its condition [B, 514]."""
    b = z.shape[0]
    steps = torch.full((2 * b,), step, dtype=torch.int64)
    uncond = torch.cat([torch.zeros(b, dtype=torch.bool), torch.ones(b, dtype=torch.bool)])
    base = ref = None
    total = torch.zeros_like(z)
    for name, lam in zip(("text", "valence", "arousal"), guidance):
        if name != "text" and (lam == 0.0 or not affect):
            continue
        prior = priors[name]
        if lam == 0.0:
            base = ref = prior(None, steps[:b], hist, z)
            continue
        c = conds[name]
        out = prior(torch.cat([c, c]), steps, torch.cat([hist, hist]), torch.cat([z, z]), uncond=uncond)
        if name == "text":
            base, ref = out[b:], out[:b]
        total = total + lam * (out[:b] - out[b:])
    zc = base + total
    if rescale == 0.0:
        return zc
    s = zc.std(dim=1, unbiased=False, keepdim=True)
    scaled = torch.where(s > 0, zc * ref.std(dim=1, unbiased=False, keepdim=True) / s.clamp_min(1e-30), zc)
    return rescale * scaled + (1.0 - rescale) * zc


@torch.no_grad()
def torch_rollout(bundle, prompts: List[str], va: np.ndarray, seed: int, primitives: int, guidance, affect_steps: int,
                  rescale: float) -> np.ndarray:
    """One rollout per item, all items as one batch -> motion [B, 1 + primitives * 8, 36] (the
    standing start frame first). Prompts embed with the model's own text encoder; with a joint
    prior in bundle["priors"]["text"], its condition is [text embedding, valence, arousal]."""
    from .diffusion import default_schedule
    from .tokenizer import ClipTokenizer
    cfg, mvae, priors, enc = bundle["config"], bundle["mvae"], bundle["priors"], bundle["text_encoder"]
    if C.JOINT_CONDITION in priors:  # the single-prior ablation takes the text prior's place
        priors = {"text": priors[C.JOINT_CONDITION]}
    sched = default_schedule(cfg.diffusion)
    K = len(sched.timesteps)
    first = next(iter(priors.values())).cfg
    motion_space, L = first.space == "motion", first.latent
    ids = torch.as_tensor(ClipTokenizer().tokenize(prompts, enc.cfg.context), dtype=torch.long)
    text = enc(ids).float()
    v = torch.as_tensor(va[:, 0:1], dtype=torch.float32)
    a = torch.as_tensor(va[:, 1:2], dtype=torch.float32)
    joint = priors["text"].cfg.condition == C.JOINT_CONDITION
    conds = {"text": torch.cat([text, v, a], 1) if joint else text, "valence": v, "arousal": a}
    b, H = len(prompts), cfg.mvae.history
    hist = standing_history(mvae, H)[None].expand(b, -1, -1).contiguous()
    g = torch.Generator().manual_seed(seed)
    frames = []
    for _ in range(primitives):
        z = torch.randn(b, L, generator=g)
        eps = torch.randn(K, b, L, generator=g)
        for k in range(K - 1, -1, -1):
            affect = k >= K - affect_steps
            z0 = compose(priors, conds, guidance, rescale, affect, int(sched.timesteps[k]), hist, z)
            mean = float(sched.coef_x0[k]) * z0 + float(sched.coef_xt[k]) * z
            z = mean + float(sched.sigma[k]) * eps[k] if k > 0 else mean
        # Motion space (the ablation): the sample is the 8 normalised frames themselves.
        out = z.reshape(b, cfg.mvae.future, -1) if motion_space else mvae.decode(mvae.from_diffusion(z), hist)
        frames.append(out)
        hist = out[:, -H:]
    feats = mvae.norm.denormalize(torch.cat(frames, 1)).double().numpy()
    motion = []
    for f in feats:
        pos, quat, q = F.decode(f, np.asarray(START), np.asarray(0.0))
        start = np.concatenate([START, [0.0, 0.0, 0.0, 1.0], np.zeros(29)])
        motion.append(np.concatenate([start[None], np.concatenate([pos, quat, q], 1)]))
    return np.stack(motion)


# --- the single-prior ablation's folder ------------------------------------------------------------

ABLATION_FORMAT = "pamor-prior-ablation"


def pack_single(run_model: str, out: str) -> None:
    """A trained single-prior run's export (RUN/model) -> a small folder holding only its joint
    prior, the guidance it runs with and the digests of the base model's MVAE and text encoder it
    was trained with (weights/ablation-single-prior); `load_single` puts it back together."""
    import shutil
    from . import safetensors_io
    with open(os.path.join(run_model, "manifest.json"), encoding="utf-8") as f:
        m = json.load(f)
    prior = m["components"]["priors"].get(C.JOINT_CONDITION)
    if prior is None:
        raise ValueError(f"{run_model}: no joint prior (train it with configs/small-single-prior.json)")
    os.makedirs(out, exist_ok=True)
    shutil.copyfile(os.path.join(run_model, prior), os.path.join(out, prior))
    base = {k: m["sha256"][m["components"][k]] for k in ("mvae", "text_encoder")}
    manifest = {"format": ABLATION_FORMAT, "format_version": 1, "prior": prior,
                "sha256": {prior: safetensors_io.sha256_file(os.path.join(out, prior))},
                "base_model": m["training"].get("from_model"), "base_sha256": base,
                "guidance": m["diffusion"]["guidance"], "training": m["training"]}
    with open(os.path.join(out, "manifest.json.partial"), "w", encoding="utf-8") as f:
        json.dump(manifest, f, indent=1)
        f.write("\n")
    os.replace(os.path.join(out, "manifest.json.partial"), os.path.join(out, "manifest.json"))


def load_single(folder: str, model_dir: str):
    """The single-prior ablation as a model bundle: a full model folder (a run's export), or a
    pack_single folder joined to the base model `model_dir`, refused unless that model's MVAE and
    text encoder are the ones the prior was trained with."""
    from . import safetensors_io
    from .diffusion import cosine_alphas_cumprod
    from .export import load_model, load_prior
    path = os.path.join(folder, "manifest.json")
    try:
        with open(path, encoding="utf-8") as f:
            m = json.load(f)
    except (OSError, ValueError) as e:
        raise ValueError(f"{path}: cannot read the manifest ({e})") from None
    if m.get("format") != ABLATION_FORMAT:
        bundle = load_model(folder)
    else:
        bundle = load_model(model_dir)
        with open(os.path.join(model_dir, "manifest.json"), encoding="utf-8") as f:
            bm = json.load(f)
        for k, digest in m["base_sha256"].items():
            if bm["sha256"].get(bm["components"][k]) != digest:
                raise ValueError(f"{folder}: trained with another {k} than {model_dir}'s (SHA-256 differs)")
        ppath = os.path.join(folder, m["prior"])
        if safetensors_io.sha256_file(ppath) != m["sha256"][m["prior"]]:
            raise ValueError(f"{ppath}: SHA-256 differs from {path} (changed or corrupted)")
        d = bundle["config"].diffusion
        prior = load_prior(ppath, C.JOINT_CONDITION, cosine_alphas_cumprod(d.steps, d.cosine_s, d.max_beta))
        bundle["priors"] = {C.JOINT_CONDITION: prior.eval()}
        g = m["guidance"]
        bundle["config"].diffusion.guidance = (g["text"], g["valence"], g["arousal"])
        bundle["config"].diffusion.affect_steps = int(g["affect_steps"])
        bundle["config"].diffusion.rescale = float(g["rescale"])
    if C.JOINT_CONDITION not in bundle["priors"]:
        raise ValueError(f"{folder}: has no joint prior (not a single-prior ablation)")
    return bundle


# --- the protocol ------------------------------------------------------------------------------

def run(a, run_jobs, tmp: str) -> dict:
    """a: the evaluate command's arguments (pamor, model, corpus, evaluator, single, per_class,
    replications, jobs); run_jobs: evaluate.run_jobs. Returns the JSON-able result."""
    from .corpus import store
    from .corpus.tools import Pamor
    from .export import load_model
    corpus = store.load(a.corpus)
    ev = E.load(a.evaluator)
    W = ev.cfg.window
    held = E.load_segments(corpus, "held_out", W)
    train = E.load_segments(corpus, "train", W)
    classes = sorted(held.by_class())
    prompts = {c: held.prompts[c][0] for c in classes}
    text_e = dict(zip(classes, ev.embed_text([prompts[c] for c in classes])))
    stats = os.path.join(a.corpus, "va_stats.json")
    pamor = Pamor(a.pamor)
    with open(os.path.join(a.model, "manifest.json"), encoding="utf-8") as f:
        g = json.load(f)["diffusion"]["guidance"]
    guidance = tuple(a.guidance) if a.guidance else (g["text"], g["valence"], g["arousal"])
    bundles = {}
    if a.single or a.motion_space:  # the ablations, each beside the model, all through the PyTorch reference
        bundles["composed (PyTorch, raw)"] = load_model(a.model)
        if a.guidance:
            bundles["composed (PyTorch, raw)"]["config"].diffusion.guidance = guidance
    if a.single:
        bundles["single prior (PyTorch, raw)"] = load_single(a.single, a.model)
    if a.motion_space:
        ms = load_model(a.motion_space)
        if any(p.cfg.space != "motion" for p in ms["priors"].values()):
            raise ValueError(f"{a.motion_space}: its priors are not motion-space priors")
        bundles["motion space (PyTorch, raw)"] = ms
    for bnd in bundles.values():
        for m in [bnd["mvae"], bnd["text_encoder"], *bnd["priors"].values()]:
            m.eval()
    n = a.per_class * len(classes)
    clock = Clock(a.replications * (2 + 2 + 3 * len(bundles)))
    rows: Dict[str, List[dict]] = {}
    samples: Dict[str, dict] = {}  # replication 0, item by item: commanded and measured affect, predicted class

    def keep(name, r, labels, va, meas=None):
        if r == 0:
            rec = {"class": labels.tolist(), "predicted": rows[name][-1]["predicted"]}
            if meas is not None:
                rec.update(v_cmd=va[:, 0].tolist(), a_cmd=va[:, 1].tolist(), v=meas[:, 0].round(4).tolist(),
                           a=meas[:, 1].round(4).tolist())
            samples[name] = rec
    frames = int(round(SECONDS * C.FPS))
    for r in range(a.replications):
        rng = np.random.default_rng(1000 + r)
        ref_x, ref_y = E.draw_windows(held, a.per_class, W, np.random.default_rng(2000 + r), classes)
        ref = ev.embed_motion(ref_x)
        va = np.round(np.random.default_rng(3000 + r).uniform(-0.8, 0.8, (n, 2)), 4)
        seeds = 1 + r * a.per_class + np.arange(n) // len(classes)
        labels = np.asarray([classes[i % len(classes)] for i in range(n)])
        x, y = E.draw_windows(held, a.per_class, W, np.random.default_rng(4000 + r), classes)
        rows.setdefault("real (held-out)", []).append(score(ev, x, y, text_e, ref, classes, rng))
        x, y = E.draw_windows(train, a.per_class, W, np.random.default_rng(5000 + r), classes)
        rows.setdefault("real (training split)", []).append(score(ev, x, y, text_e, ref, classes, rng))
        clock.step(1, f"replication {r + 1}/{a.replications}: real rows")
        settings = {"PAMoR (pamor generate)": list(guidance) if a.guidance else None,
                    "text only (pamor generate, valence and arousal priors off)": [guidance[0], 0.0, 0.0]}
        for name, gw in settings.items():
            jobs = []
            for i in range(n):
                j = {"prompt": prompts[labels[i]], "valence": float(va[i, 0]), "arousal": float(va[i, 1]),
                     "seed": int(seeds[i]), "seconds": SECONDS, "out": os.path.join(tmp, f"r{r}_{len(rows)}_{i}.csv")}
                if gw is not None:
                    j["guidance"] = gw
                jobs.append(j)
            run_jobs(a, jobs, tmp, f"m{r}_{len(rows)}_")
            feats = np.stack([window_features(np.loadtxt(j["out"], delimiter=",", ndmin=2), W) for j in jobs])
            meas = np.stack([measured_va(pamor, j["out"], stats, W + 1) for j in jobs])
            rows.setdefault(name, []).append(score(ev, feats, labels, text_e, ref, classes, rng, (va, meas)))
            keep(name, r, labels, va, meas)
            clock.step(2 if name.startswith("PAMoR") else 1, f"replication {r + 1}: {name}")
        for name, bnd in bundles.items():
            gw = tuple(bnd["config"].diffusion.guidance)
            motion = torch_rollout(bnd, [prompts[c] for c in labels], va, 77 + r, frames // C.FUTURE, gw,
                                   bnd["config"].diffusion.affect_steps, bnd["config"].diffusion.rescale)
            feats, meas = [], []
            for i, m in enumerate(motion):
                csv = os.path.join(tmp, f"t{r}_{i}.csv")
                np.savetxt(csv, m, delimiter=",", fmt="%.7g")
                feats.append(window_features(m, W))
                meas.append(measured_va(pamor, csv, stats, W + 1))
            rows.setdefault(name, []).append(score(ev, np.stack(feats), labels, text_e, ref, classes, rng,
                                                   (va, np.stack(meas))))
            keep(name, r, labels, va, np.stack(meas))
            clock.step(3, f"replication {r + 1}: {name}")
    return {"protocol": {"per_class": a.per_class, "classes": len(classes), "samples_per_set": n,
                         "replications": a.replications, "window_frames": W, "seconds": SECONDS,
                         "evaluator": os.path.basename(os.path.normpath(a.evaluator)),
                         "model": os.path.basename(os.path.normpath(a.model)),
                         "single": os.path.basename(os.path.normpath(a.single)) if a.single else None,
                         "motion_space": os.path.basename(os.path.normpath(a.motion_space)) if a.motion_space else None,
                         "minutes": round((time.time() - clock.t0) / 60, 1)},
            "guidance": list(guidance),
            "class_names": {int(c): held.names[c] for c in classes},
            "rows": {k: summarize(v) for k, v in rows.items()},
            "samples": samples}


METRICS = ("fid", "r1", "r2", "r3", "mm_dist", "diversity", "multimodality", "accuracy", "jerk",
           "v_rho", "a_rho", "v_slope", "a_slope", "cross_v_to_a", "cross_a_to_v")


def summarize(reps: List[dict]) -> dict:
    out = {}
    for k in METRICS:
        vals = [r[k] for r in reps if k in r]
        if vals:
            v = np.asarray(vals, dtype=np.float64)
            half = 1.96 * v.std(ddof=1) / math.sqrt(len(v)) if len(v) > 1 else math.nan
            out[k] = {"mean": float(v.mean()), "ci95": float(half), "values": v.tolist()}
    pc = [r["accuracy_per_class"] for r in reps]
    out["accuracy_per_class"] = {c: float(np.mean([p[c] for p in pc])) for c in pc[0]}
    return out


def markdown(res: dict) -> str:
    p = res["protocol"]
    cols = [("FID ↓", "fid", 3), ("R@1 ↑", "r1", 3), ("R@2 ↑", "r2", 3), ("R@3 ↑", "r3", 3), ("MM-Dist ↓", "mm_dist", 3),
            ("Diversity", "diversity", 3), ("MModality", "multimodality", 3), ("Acc. ↑", "accuracy", 3),
            ("V ρ", "v_rho", 2), ("A ρ", "a_rho", 2), ("V slope", "v_slope", 2), ("A slope", "a_slope", 2),
            ("jerk", "jerk", 0)]
    lines = [f"{p['samples_per_set']} windows per set ({p['per_class']} per class x {p['classes']} classes), "
             f"{p['replications']} replications (mean ± 95 % interval); chance R@1 = {1 / p['classes']:.3f}.", "",
             "| row | " + " | ".join(c[0] for c in cols) + " |", "|---|" + "---|" * len(cols)]
    for name, row in res["rows"].items():
        cells = []
        for _, k, d in cols:
            if k not in row:
                cells.append("")
                continue
            m, h = row[k]["mean"], row[k]["ci95"]
            cells.append(f"{m:.{d}f}" + (f" ± {h:.{d}f}" if k not in ("jerk",) and math.isfinite(h) else ""))
        lines.append(f"| {name} | " + " | ".join(cells) + " |")
    return "\n".join(lines) + "\n"


def plot(res: dict, path: str) -> None:
    """Per-class action accuracy of every row (the evaluator's action head)."""
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    names = res["class_names"]
    classes = sorted(names, key=int)
    fig, ax = plt.subplots(figsize=(12, 3.6))
    rows = list(res["rows"].items())
    w = 0.8 / len(rows)
    for i, (name, row) in enumerate(rows):
        acc = [row["accuracy_per_class"][c] for c in classes]
        ax.bar(np.arange(len(classes)) + (i - (len(rows) - 1) / 2) * w, acc, w, label=name)
    ax.set_xticks(np.arange(len(classes)))
    ax.set_xticklabels([names[c] for c in classes], rotation=35, ha="right", fontsize=8)
    ax.set_ylabel("action accuracy"), ax.set_ylim(0, 1.05)
    ax.legend(fontsize=7, ncol=3, loc="lower left")
    ax.set_title("action accuracy per class (evaluator's action head)", fontsize=10)
    fig.tight_layout()
    fig.savefig(path, dpi=110)
    plt.close(fig)


def plot_affect_cost(res: dict, path: str) -> None:
    """Action accuracy of the generated rows against the commanded valence and arousal (replication
    0, five bins over [-0.8, 0.8]): where following the affect costs text alignment."""
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    edges = np.linspace(-0.8, 0.8, 6)
    mid = (edges[1:] + edges[:-1]) / 2
    fig, axes = plt.subplots(1, 2, figsize=(10, 3.4), sharey=True)
    for ax, axis in zip(axes, ("v_cmd", "a_cmd")):
        for name, rec in res["samples"].items():
            if axis not in rec:
                continue
            x = np.asarray(rec[axis])
            ok = np.asarray(rec["predicted"]) == np.asarray(rec["class"])
            b = np.clip(np.digitize(x, edges) - 1, 0, len(mid) - 1)
            ax.plot(mid, [ok[b == i].mean() for i in range(len(mid))], "o-", label=name)
        for name in ("real (held-out)",):
            if name in res["rows"]:
                ax.axhline(res["rows"][name]["accuracy"]["mean"], color="k", ls="--", lw=0.8, label=name)
        ax.set_xlabel("commanded " + ("valence" if axis == "v_cmd" else "arousal"))
        ax.set_ylim(0, 1)
    axes[0].set_ylabel("action accuracy")
    axes[1].legend(fontsize=7, loc="lower center")
    fig.suptitle("action accuracy of generated windows by commanded affect (one replication)", fontsize=10)
    fig.tight_layout()
    fig.savefig(path, dpi=110)
    plt.close(fig)


def main(argv=None) -> int:
    import argparse
    ap = argparse.ArgumentParser(prog="python3 -m pamor_train.eval_metrics",
                                 description="pack RUN/model: keep a single-prior run's joint prior as a small folder "
                                             "(weights/ablation-single-prior) for evaluate --metrics --single")
    ap.add_argument("cmd", choices=("pack",))
    ap.add_argument("run_model")
    ap.add_argument("--out", required=True)
    a = ap.parse_args(argv)
    pack_single(a.run_model, a.out)
    print(f"{a.out}: packed")
    return 0


if __name__ == "__main__":
    sys.exit(main())

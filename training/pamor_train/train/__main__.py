"""python3 -m pamor_train.train --config configs/small.json --corpus CORPUS --out RUN [--export DIR]

Runs the stages in order, each resumable from its checkpoint in RUN (re-run the same command after
an interruption): the MVAE, then the text encoder, then the text, valence and arousal priors; then
exports the model folder (DESIGN 2.8) to --export (default RUN/model)."""
import argparse
import json
import os
import sys
import time

import torch

from .. import config as C
from ..corpus import store
from ..export import export_model
from ..mvae import MotionVAE
from ..text_encoder import compact_vocabulary
from . import data as data_mod
from . import mvae_stage, prior_stage, text_stage

STAGES = ("mvae", "text", "prior_text", "prior_valence", "prior_arousal", "export")


def set_affect_stats(mvae: MotionVAE, va_stats: dict) -> None:
    cues = ("s", "bz", "theta", "speed", "accel")
    mvae.va.mean.copy_(torch.tensor([va_stats["mean"][c] for c in cues]))
    mvae.va.std.copy_(torch.tensor([va_stats["std"][c] for c in cues]))
    mvae.va.q_v.copy_(torch.tensor(va_stats["q_v"]))
    mvae.va.q_a.copy_(torch.tensor(va_stats["q_a"]))


def main(argv=None) -> int:
    ap = argparse.ArgumentParser(prog="python3 -m pamor_train.train", description=__doc__,
                                 formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--config", required=True)
    ap.add_argument("--corpus", required=True)
    ap.add_argument("--out", required=True, help="run folder: checkpoints, loss logs and curves")
    ap.add_argument("--export", help="model folder to write (default RUN/model)")
    ap.add_argument("--threads", type=int, default=None, help="torch threads (default: torch's choice)")
    ap.add_argument("--steps-scale", type=float, default=1.0, help="multiply every stage's steps (smoke runs)")
    a = ap.parse_args(argv)
    with open(a.config, encoding="utf-8") as f:
        tc = json.load(f)
    cfg = C.preset(tc["preset"])
    for k in ("mvae", "text", "prior"):
        tc[k]["seed"] = tc["seed"]
        tc[k]["steps"] = max(1, int(round(tc[k]["steps"] * a.steps_scale)))
    os.makedirs(a.out, exist_ok=True)
    t0 = time.time()
    corpus = store.load(a.corpus)
    timings = {}

    t = time.time()
    mvae = mvae_stage.train(cfg, tc["mvae"], corpus, a.out, a.threads)
    set_affect_stats(mvae, corpus.va_stats)
    timings["mvae"] = time.time() - t
    windows = data_mod.load_windows(corpus, "train")

    t = time.time()
    enc = text_stage.train(cfg, tc["text"], mvae, windows, a.out, a.threads)
    # Only the corpus prompts' tokens were learned: ship those rows (the rest share one row).
    tok = text_stage.ClipTokenizer()
    enc = compact_vocabulary(enc.cpu(), [i for ps in windows.prompts for p in ps for i in tok.encode(p)]).eval()
    cfg.text_encoder = enc.cfg
    table = text_stage.embed_prompts(enc, text_stage.ClipTokenizer(), windows.prompts, next(enc.parameters()).device).cpu()
    timings["text"] = time.time() - t

    priors = {}
    for cond in C.PRIOR_CONDITIONS:
        t = time.time()
        priors[cond] = prior_stage.train(cfg, cond, tc["prior"], mvae, windows, table, a.out, a.threads)
        timings[f"prior_{cond}"] = time.time() - t

    out = a.export or os.path.join(a.out, "model")
    bundle = {"config": cfg, "mvae": mvae.cpu(), "text_encoder": enc.cpu(), "priors": {k: v.cpu() for k, v in priors.items()}}
    sources = [v for v in corpus.manifest.get("sources", {}).values() if v.get("found", True)]
    extra = {"licence": corpus.manifest.get("licence", "see the corpus"),
             "attribution": "; ".join(dict.fromkeys(v["attribution"] for v in sources if "attribution" in v)),
             "training": {"config": os.path.basename(a.config), "seed": tc["seed"],
                          "steps": {k: tc[k]["steps"] for k in ("mvae", "text", "prior")},
                          "corpus_built": corpus.manifest.get("built")}}
    export_model(bundle, out, source=f"trained ({os.path.basename(a.config)})", extra=extra)
    timings["total"] = time.time() - t0
    # One entry per invocation (a resumed or re-exported run appends), seconds per stage.
    path = os.path.join(a.out, "timings.json")
    runs = []
    if os.path.exists(path):
        with open(path, encoding="utf-8") as f:
            old = json.load(f)
        runs = old["runs"] if isinstance(old, dict) and "runs" in old else [old]
    runs.append({k: round(v, 1) for k, v in timings.items()})
    with open(path + ".partial", "w", encoding="utf-8") as f:
        json.dump({"runs": runs}, f, indent=1)
    os.replace(path + ".partial", path)
    print(f"[train] exported {out}; {timings['total'] / 60:.1f} min in this run: " +
          ", ".join(f"{k} {v / 60:.1f}" for k, v in timings.items() if k != "total"), file=sys.stderr)
    return 0


if __name__ == "__main__":
    sys.exit(main())

"""python3 -m pamor_train.train --config configs/small.json --corpus CORPUS --out RUN [--export DIR]
                               [--from-model DIR [--init-priors | --keep-priors]]

Runs the stages in order, each resumable from its checkpoint in RUN (re-run the same command after
an interruption): the MVAE, then (if the config has a "decoder" section) the decoder's smoothing,
then the text encoder, then the text, valence and arousal priors; then exports the model folder
(docs/weights-format.md) to --export (default RUN/model).

--from-model DIR takes the MVAE and the text encoder of an existing model folder (frozen, as they
would be after their own stages) and trains only the priors; --init-priors also starts each prior
from that folder's (continued training, e.g. on a re-built corpus); --keep-priors takes the priors
as they are (with a "decoder" section: only the decoder is trained, in the same latent space).

Distributed: `torchrun --nproc_per_node N -m pamor_train.train ...` runs the same command in N
processes (gloo on CPU, NCCL with one GPU per process); each takes 1/N of every batch, rank 0 writes
checkpoints, logs and the export."""
import argparse
import json
import os
import sys
import time

import torch

from .. import config as C
from ..corpus import store
from ..export import export_model, load_model
from ..mvae import MotionVAE
from ..text_encoder import compact_vocabulary
from . import common, data as data_mod
from . import decoder_stage, mvae_stage, prior_stage, text_stage

STAGES = ("mvae", "decoder", "text", "prior_text", "prior_valence", "prior_arousal", "export")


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
    ap.add_argument("--from-model", help="model folder whose MVAE and text encoder are reused (only the priors train)")
    ap.add_argument("--init-priors", action="store_true", help="with --from-model: start the priors from that folder's")
    ap.add_argument("--keep-priors", action="store_true", help="with --from-model: take that folder's priors untrained")
    a = ap.parse_args(argv)
    if (a.init_priors or a.keep_priors) and not a.from_model:
        ap.error("--init-priors and --keep-priors need --from-model")
    if a.init_priors and a.keep_priors:
        ap.error("--init-priors and --keep-priors exclude each other")
    distributed = common.init_distributed()
    rank, world = common.dist_info()
    with open(a.config, encoding="utf-8") as f:
        tc = json.load(f)
    cfg = C.training_preset(tc, a.config)
    for k in ("mvae", "decoder", "text", "prior"):
        if k not in tc:
            continue
        tc[k]["seed"] = tc["seed"]
        tc[k]["steps"] = max(1, int(round(tc[k]["steps"] * a.steps_scale)))
    os.makedirs(a.out, exist_ok=True)
    t0 = time.time()
    corpus = store.load(a.corpus)
    timings = {}

    base = load_model(a.from_model) if a.from_model else None
    t = time.time()
    if base is not None:
        mvae = base["mvae"]
        if base["config"].preset != cfg.preset:
            raise SystemExit(f"--from-model {a.from_model} is preset {base['config'].preset!r}, the config says {cfg.preset!r}")
        cfg.mvae = mvae.cfg
    else:
        mvae = mvae_stage.train(cfg, tc["mvae"], corpus, a.out, a.threads)
    # The labeller statistics are the corpus's (a re-built corpus brings its own).
    set_affect_stats(mvae, corpus.va_stats)
    timings["mvae"] = time.time() - t
    if "decoder" in tc:
        t = time.time()
        mvae = decoder_stage.train(mvae, tc["decoder"], corpus, a.out, a.threads)
        timings["decoder"] = time.time() - t
    windows = data_mod.load_windows(corpus, "train")
    held = data_mod.load_windows(corpus, "held_out") if any(s["split"] == "held_out" for s in corpus.sequences) else None

    t = time.time()
    if base is not None:
        enc = base["text_encoder"]
    else:
        enc = text_stage.train(cfg, tc["text"], mvae, windows, a.out, a.threads)
        # Only the corpus prompts' tokens were learned: ship those rows (the rest share one row).
        tok = text_stage.ClipTokenizer()
        enc = compact_vocabulary(enc.cpu(), [i for ps in windows.prompts for p in ps for i in tok.encode(p)]).eval()
    cfg.text_encoder = enc.cfg
    table = text_stage.embed_prompts(enc, text_stage.ClipTokenizer(), windows.prompts, next(enc.parameters()).device).cpu()
    timings["text"] = time.time() - t

    priors = {}
    conditions = tuple(tc["prior"].get("conditions", C.PRIOR_CONDITIONS))
    if not conditions or any(c not in C.ALL_PRIOR_CONDITIONS for c in conditions):
        raise SystemExit(f"{a.config}: prior.conditions must list some of {list(C.ALL_PRIOR_CONDITIONS)}, got {list(conditions)}")
    for cond in conditions:
        if a.keep_priors:
            priors[cond] = base["priors"][cond]
            continue
        t = time.time()
        pc = dict(tc["prior"])
        if cond in pc.get("steps_by_condition", {}):
            pc["steps"] = max(1, int(round(pc["steps_by_condition"][cond] * a.steps_scale)))
        if a.init_priors and cond == C.JOINT_CONDITION:
            # The single-prior ablation starts where the model's text prior is (docs/evaluation.md).
            pc["init"] = prior_stage.joint_init_from_text(base["priors"]["text"].state_dict())
        elif a.init_priors:
            pc["init"] = base["priors"][cond].state_dict()
        priors[cond] = prior_stage.train(cfg, cond, pc, mvae, windows, table, a.out, a.threads, held=held)
        timings[f"prior_{cond}"] = time.time() - t
    if rank != 0:
        common.barrier()
        return 0

    out = a.export or os.path.join(a.out, "model")
    bundle = {"config": cfg, "mvae": mvae.cpu(), "text_encoder": enc.cpu(), "priors": {k: v.cpu() for k, v in priors.items()}}
    sources = [v for v in corpus.manifest.get("sources", {}).values() if v.get("found", True)]
    steps_done = {c: _steps_done(a.out, c) for c in priors}
    if a.keep_priors:  # the priors' own training, as the folder they came from records it
        with open(os.path.join(a.from_model, "manifest.json"), encoding="utf-8") as f:
            steps_done = json.load(f).get("training", {}).get("prior_steps_done", steps_done)
    extra = {"licence": corpus.manifest.get("licence", "see the corpus"),
             "attribution": "; ".join(dict.fromkeys(v["attribution"] for v in sources if "attribution" in v)),
             "training": {"config": os.path.basename(a.config), "seed": tc["seed"],
                          "steps": {k: tc[k]["steps"] for k in ("mvae", "decoder", "text", "prior") if k in tc},
                          "prior_steps_done": steps_done,
                          "processes": world,
                          "from_model": os.path.basename(os.path.normpath(a.from_model)) if a.from_model else None,
                          "init_priors": a.init_priors,
                          "keep_priors": a.keep_priors,
                          "corpus_built": corpus.manifest.get("built")},
             "actions": [{"name": x["name"], "prompts": x["prompts"]} for x in corpus.manifest["actions"]]}
    if "guidance" in tc:
        # The composer's defaults the model ships with (docs/results.md: how they were chosen).
        g = tc["guidance"]
        cfg.diffusion.guidance = (float(g["text"]), float(g["valence"]), float(g["arousal"]))
        cfg.diffusion.affect_steps = int(g.get("affect_steps", cfg.diffusion.affect_steps))
        cfg.diffusion.rescale = float(g.get("rescale", cfg.diffusion.rescale))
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
    if distributed:
        common.barrier()
    print(f"[train] exported {out}; {timings['total'] / 60:.1f} min in this run: " +
          ", ".join(f"{k} {v / 60:.1f}" for k, v in timings.items() if k != "total"), file=sys.stderr)
    return 0


def _steps_done(run: str, condition: str) -> int:
    ck = common.load_checkpoint(os.path.join(run, f"prior_{condition}.ckpt"))
    return int(ck["step"]) if ck else 0


if __name__ == "__main__":
    sys.exit(main())

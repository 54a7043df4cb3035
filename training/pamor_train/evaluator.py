"""The G1 text-motion evaluator (docs/evaluation.md): a TMR-style pair of encoders that map a 2 s
motion window and an action prompt into one 64-d unit sphere, trained contrastively on the
training split only, then frozen. The standard metrics (metrics.py) are computed on its embeddings.

It is independent of the model it scores: its own motion and text encoders, trained from scratch
on real (retargeted) corpus motion, never on generated motion, and never reading the MVAE.

    motion: 40 feature frames [40, 69] (docs/design.md §4; 41 motion frames at 20 Hz), normalised by
            the training windows' mean / std -> Linear(69, 128) + learned positions, a CLS token,
            3 pre-norm Transformer layers (128 wide, 4 heads, FF 256) -> LayerNorm(CLS) ->
            Linear(128, 64) -> unit length
    text:   CLIP BPE ids of the prompt, compacted to the training prompts' tokens (others share
            row 0) -> embedding 128 + positions, 2 pre-norm layers -> mean over the tokens ->
            LayerNorm -> Linear(128, 64) -> unit length
    action: Linear(64, classes) on the motion embedding (action accuracy)

Training (`python3 -m pamor_train.evaluator train`): each step draws `per_class` windows of every
action class (a random training segment of the class, a random 40-frame crop) and a random
paraphrase of each window's class prompt; the loss is the symmetric InfoNCE over the batch with
the usual negative filtering (pairs of the same class are not negatives of each other: their
logits are removed), plus the cross-entropy of the action head.
"""
from __future__ import annotations

import argparse
import json
import math
import os
import sys
import time
from dataclasses import dataclass
from typing import Dict, List, Optional, Sequence

import numpy as np
import torch
import torch.nn.functional as Fn
from torch import nn

from . import config as C
from . import features as F
from . import safetensors_io
from .tokenizer import ClipTokenizer
from .transformer import make_layers, run_layers

FORMAT = "pamor-evaluator"
FORMAT_VERSION = 1
WEIGHTS = "evaluator.safetensors"


@dataclass
class EvaluatorConfig:
    window: int = 40          # feature frames (2 s at 20 Hz)
    width: int = 128
    heads: int = 4
    ff: int = 256
    motion_layers: int = 3
    text_layers: int = 2
    embed: int = 64
    context: int = 16         # BPE tokens per prompt (the corpus's longest has 8)
    classes: int = 18
    token_rows: int = 1       # compact vocabulary rows (row 0: every token not in the training prompts)
    dropout: float = 0.1


class MotionEncoder(nn.Module):
    def __init__(self, cfg: EvaluatorConfig):
        super().__init__()
        self.register_buffer("mean", torch.zeros(C.NUM_FEATURES))
        self.register_buffer("std", torch.ones(C.NUM_FEATURES))
        self.frame_in = nn.Linear(C.NUM_FEATURES, cfg.width)
        self.cls = nn.Parameter(torch.randn(cfg.width) * 0.02)
        self.pos = nn.Parameter(torch.randn(cfg.window + 1, cfg.width) * 0.02)
        self.layers = make_layers(cfg.width, cfg.heads, cfg.ff, cfg.motion_layers, cfg.dropout, norm_first=True)
        self.final_norm = nn.LayerNorm(cfg.width)
        self.out = nn.Linear(cfg.width, cfg.embed)

    def forward(self, feats: torch.Tensor) -> torch.Tensor:
        """feats [B, window, 69] raw features -> [B, embed] unit vectors."""
        x = self.frame_in((feats - self.mean) / self.std)
        x = torch.cat([self.cls.expand(x.shape[0], 1, -1), x], dim=1) + self.pos[: x.shape[1] + 1]
        x = self.final_norm(run_layers(self.layers, x)[:, 0])
        return Fn.normalize(self.out(x), dim=-1)


class PromptEncoder(nn.Module):
    def __init__(self, cfg: EvaluatorConfig):
        super().__init__()
        self.register_buffer("token_ids", torch.zeros(max(cfg.token_rows - 1, 0), dtype=torch.int64))
        self.embedding = nn.Embedding(cfg.token_rows, cfg.width)
        self.pos = nn.Parameter(torch.randn(cfg.context, cfg.width) * 0.02)
        self.layers = make_layers(cfg.width, cfg.heads, cfg.ff, cfg.text_layers, cfg.dropout, norm_first=True)
        self.final_norm = nn.LayerNorm(cfg.width)
        self.out = nn.Linear(cfg.width, cfg.embed)
        self.context = cfg.context
        self.tokenizer = ClipTokenizer()

    def rows(self, prompt: str) -> List[int]:
        """The prompt's BPE ids as compact rows (1 + index in token_ids; 0 for unknown), cut to context."""
        ids = torch.as_tensor(self.tokenizer.encode(prompt)[: self.context], dtype=torch.int64)
        if len(ids) == 0:
            raise ValueError(f"prompt {prompt!r} has no tokens")
        pos = torch.searchsorted(self.token_ids, ids).clamp(max=max(len(self.token_ids) - 1, 0))
        known = (self.token_ids[pos] == ids) if len(self.token_ids) else torch.zeros_like(ids, dtype=torch.bool)
        return torch.where(known, pos + 1, torch.zeros_like(pos)).tolist()

    def forward(self, prompts: Sequence[str]) -> torch.Tensor:
        rows = [self.rows(p) for p in prompts]
        n = max(len(r) for r in rows)
        ids = torch.zeros(len(rows), n, dtype=torch.int64)
        mask = torch.zeros(len(rows), n, dtype=torch.bool)
        for i, r in enumerate(rows):
            ids[i, : len(r)] = torch.as_tensor(r)
            mask[i, : len(r)] = True
        x = self.embedding(ids.to(self.pos.device)) + self.pos[:n]
        pad = ~mask.to(x.device)
        for layer in self.layers:
            x = layer(x, src_key_padding_mask=pad)
        keep = mask.to(x.device, x.dtype)[..., None]
        x = self.final_norm((x * keep).sum(1) / keep.sum(1))
        return Fn.normalize(self.out(x), dim=-1)


class Evaluator(nn.Module):
    def __init__(self, cfg: EvaluatorConfig):
        super().__init__()
        self.cfg = cfg
        self.motion = MotionEncoder(cfg)
        self.text = PromptEncoder(cfg)
        self.action = nn.Linear(cfg.embed, cfg.classes)
        self.log_scale = nn.Parameter(torch.tensor(math.log(1 / 0.07)))

    @torch.no_grad()
    def embed_motion(self, feats, batch: int = 256) -> np.ndarray:
        """[N, window, 69] raw features -> [N, embed] float64 (eval mode)."""
        self.eval()
        x = torch.as_tensor(np.asarray(feats), dtype=torch.float32)
        return torch.cat([self.motion(x[i:i + batch]) for i in range(0, len(x), batch)]).double().numpy()

    @torch.no_grad()
    def embed_text(self, prompts: Sequence[str]) -> np.ndarray:
        self.eval()
        return self.text(list(prompts)).double().numpy()

    @torch.no_grad()
    def classify(self, embeddings: np.ndarray) -> np.ndarray:
        """Predicted action class of motion embeddings."""
        self.eval()
        return self.action(torch.as_tensor(embeddings, dtype=torch.float32)).argmax(1).numpy()


def contrastive_loss(motion: torch.Tensor, text: torch.Tensor, classes: torch.Tensor, scale: torch.Tensor) -> torch.Tensor:
    """Symmetric InfoNCE over a batch of matched (motion i, text i) unit vectors, with negative
    filtering: the logits of other pairs of the same class are removed (set to -inf), so a motion
    is never pushed away from a paraphrase of its own action."""
    logits = scale * motion @ text.T
    same = classes[:, None] == classes[None, :]
    off = same & ~torch.eye(len(classes), dtype=torch.bool, device=same.device)
    logits = logits.masked_fill(off, float("-inf"))
    target = torch.arange(len(classes), device=logits.device)
    return 0.5 * (Fn.cross_entropy(logits, target) + Fn.cross_entropy(logits.T, target))


# --- data ------------------------------------------------------------------------------------

@dataclass
class Segments:
    """Feature frames of the corpus's action segments of one split, grouped by class."""
    features: List[np.ndarray]   # per segment [frames - 1, 69]
    action: np.ndarray           # per segment class
    prompts: List[List[str]]     # per class
    names: List[str]

    def by_class(self) -> Dict[int, np.ndarray]:
        return {c: np.nonzero(self.action == c)[0] for c in np.unique(self.action)}


def load_segments(corpus, split: str, window: int) -> Segments:
    feats, acts = [], []
    for i, s in enumerate(corpus.sequences):
        if s["split"] != split or s["kind"] != "segment" or s["frames"] < window + 1:
            continue
        m = corpus.sequence_motion(i).astype(np.float64)
        feats.append(F.encode(m[:, 0:3], m[:, 3:7], m[:, 7:], float(C.FPS)).astype(np.float32))
        acts.append(s["action"])
    if not feats:
        raise ValueError(f"{corpus.root}: no {split} segments of at least {window + 1} frames")
    actions = corpus.manifest["actions"]
    return Segments(feats, np.asarray(acts), [a["prompts"] for a in actions], [a["name"] for a in actions])


def draw_windows(seg: Segments, per_class: int, window: int, rng: np.random.Generator, classes=None):
    """per_class random crops of every class (a uniformly drawn segment of the class, a uniform
    offset), interleaved: item j * C + c is crop j of the c-th class. -> ([N, window, 69], [N])."""
    groups = seg.by_class()
    classes = sorted(groups) if classes is None else classes
    out = np.zeros((per_class * len(classes), window, C.NUM_FEATURES), np.float32)
    labels = np.zeros(per_class * len(classes), np.int64)
    for j in range(per_class):
        for ci, c in enumerate(classes):
            f = seg.features[rng.choice(groups[c])]
            o = rng.integers(len(f) - window + 1)
            out[j * len(classes) + ci] = f[o:o + window]
            labels[j * len(classes) + ci] = c
    return out, labels


# --- files -----------------------------------------------------------------------------------

def save(model: Evaluator, out_dir: str, extra: Optional[dict] = None) -> None:
    """The evaluator folder: evaluator.safetensors (config in its metadata) + manifest.json with its
    SHA-256 and self-check vectors (embeddings of fixed inputs) that `load` verifies."""
    os.makedirs(out_dir, exist_ok=True)
    tensors = {k: v.detach().cpu().numpy() for k, v in model.state_dict().items()}
    meta = {"format": FORMAT, "format_version": str(FORMAT_VERSION), "config": json.dumps(model.cfg.__dict__, sort_keys=True)}
    path = os.path.join(out_dir, WEIGHTS)
    safetensors_io.save(path + ".partial", tensors, meta)
    os.replace(path + ".partial", path)
    manifest = {"format": FORMAT, "format_version": FORMAT_VERSION, "weights": WEIGHTS,
                "sha256": {WEIGHTS: safetensors_io.sha256_file(path)}, "selfcheck": _selfcheck(model), **(extra or {})}
    with open(os.path.join(out_dir, "manifest.json.partial"), "w", encoding="utf-8") as f:
        json.dump(manifest, f, indent=1)
        f.write("\n")
    os.replace(os.path.join(out_dir, "manifest.json.partial"), os.path.join(out_dir, "manifest.json"))


SELFCHECK_PROMPTS = ("wave right hand", "walk forward", "an unknown word")


def _selfcheck(model: Evaluator) -> dict:
    g = torch.Generator().manual_seed(5)
    x = (torch.randn(2, model.cfg.window, C.NUM_FEATURES, generator=g) * model.motion.std.cpu() + model.motion.mean.cpu())
    return {"motion_seed": 5, "motion": model.embed_motion(x.numpy()).round(6).tolist(),
            "prompts": list(SELFCHECK_PROMPTS), "text": model.embed_text(SELFCHECK_PROMPTS).round(6).tolist()}


def load(folder: str, verify: bool = True) -> Evaluator:
    """Loads an evaluator folder, refusing a wrong format, a changed file (SHA-256) or weights whose
    outputs differ from the stored self-check vectors."""
    mpath = os.path.join(folder, "manifest.json")
    try:
        with open(mpath, encoding="utf-8") as f:
            manifest = json.load(f)
    except (OSError, ValueError) as e:
        raise ValueError(f"{mpath}: not a readable evaluator manifest ({e})") from None
    if manifest.get("format") != FORMAT or manifest.get("format_version") != FORMAT_VERSION:
        raise ValueError(f"{mpath}: format {manifest.get('format')!r} v{manifest.get('format_version')!r}, "
                         f"expected {FORMAT!r} v{FORMAT_VERSION}")
    path = os.path.join(folder, manifest.get("weights", WEIGHTS))
    if safetensors_io.sha256_file(path) != manifest["sha256"].get(os.path.basename(path)):
        raise ValueError(f"{path}: SHA-256 differs from manifest.json (changed or corrupted)")
    try:
        tensors, meta = safetensors_io.load(path)
        if meta.get("format") != FORMAT:
            raise ValueError(f"metadata format {meta.get('format')!r}")
        cfg = EvaluatorConfig(**json.loads(meta["config"]))
    except (safetensors_io.SafetensorsError, ValueError, KeyError, TypeError) as e:
        raise ValueError(f"{path}: not an evaluator weights file ({e})") from None
    model = Evaluator(cfg)
    state = {k: torch.as_tensor(np.asarray(v)) for k, v in tensors.items()}
    missing = set(model.state_dict()) ^ set(state)
    if missing:
        raise ValueError(f"{path}: tensors do not match the evaluator's ({sorted(missing)[:4]} ...)")
    model.load_state_dict(state)
    model.eval()
    if verify:
        check = manifest["selfcheck"]
        got = _selfcheck(model)
        err = max(float(np.max(np.abs(np.asarray(got[k]) - np.asarray(check[k])))) for k in ("motion", "text"))
        if not err <= 2e-6:
            raise ValueError(f"{folder}: self-check embeddings differ from the stored ones by {err:.3g}")
    return model


# --- training --------------------------------------------------------------------------------

def train(corpus_dir: str, out_dir: str, steps: int = 4000, per_class: int = 4, lr: float = 3e-4, seed: int = 20261222,
          threads: Optional[int] = None, log=print) -> dict:
    from .corpus import store
    torch.manual_seed(seed)
    if threads:
        torch.set_num_threads(threads)
    rng = np.random.default_rng(seed)
    corpus = store.load(corpus_dir)
    cfg = EvaluatorConfig()
    train_seg = load_segments(corpus, "train", cfg.window)
    held_seg = load_segments(corpus, "held_out", cfg.window)
    classes = sorted(train_seg.by_class())
    cfg.classes = len(train_seg.prompts)
    tok = ClipTokenizer()
    vocab = sorted({i for ps in train_seg.prompts for p in ps for i in tok.encode(p)})
    cfg.token_rows = 1 + len(vocab)
    model = Evaluator(cfg)
    model.text.token_ids.copy_(torch.as_tensor(vocab, dtype=torch.int64))
    allf = np.concatenate(train_seg.features)
    model.motion.mean.copy_(torch.as_tensor(allf.mean(0)))
    model.motion.std.copy_(torch.as_tensor(np.maximum(allf.std(0), 1e-3)))
    opt = torch.optim.AdamW(model.parameters(), lr=lr, weight_decay=0.01)
    held_x, held_y = draw_windows(held_seg, 20, cfg.window, np.random.default_rng(1), classes)
    history = []
    t0 = time.time()
    for step in range(1, steps + 1):
        for g in opt.param_groups:
            g["lr"] = lr * min(1.0, step / 100) * 0.5 * (1 + math.cos(math.pi * step / steps))
        model.train()
        x, y = draw_windows(train_seg, per_class, cfg.window, rng, classes)
        prompts = [train_seg.prompts[c][rng.integers(len(train_seg.prompts[c]))] for c in y]
        yt = torch.as_tensor(y)
        m = model.motion(torch.as_tensor(x))
        t = model.text(prompts)
        scale = model.log_scale.clamp(max=math.log(100.0)).exp()
        nce = contrastive_loss(m, t, yt, scale)
        ce = Fn.cross_entropy(model.action(m), yt)
        loss = nce + ce
        opt.zero_grad(set_to_none=True)
        loss.backward()
        torch.nn.utils.clip_grad_norm_(model.parameters(), 1.0)
        opt.step()
        if step % 250 == 0 or step == steps:
            s = sanity(model, held_x, held_y, held_seg.prompts, classes)
            row = {"step": step, "loss": round(loss.item(), 4), "nce": round(nce.item(), 4), "ce": round(ce.item(), 4), **s}
            history.append(row)
            el = time.time() - t0
            log(f"[evaluator] {step}/{steps} loss {loss.item():.3f} held-out R@1 {s['r1']:.3f} acc {s['accuracy']:.3f} "
                f"| {step / el:.1f} it/s, ETA {(steps - step) / (step / el) / 60:.1f} min")
    model.eval()
    return {"model": model, "history": history, "minutes": (time.time() - t0) / 60, "config": cfg,
            "train_segments": len(train_seg.features), "held_segments": len(held_seg.features)}


def sanity(model: Evaluator, x: np.ndarray, y: np.ndarray, prompts: List[List[str]], classes: Sequence[int]) -> dict:
    """Retrieval of real windows (interleaved one per class, as draw_windows makes them) against the
    classes' canonical prompts: text -> motion and motion -> text R@1 / R@3 in groups of one window per
    class, and the action head's accuracy."""
    from . import metrics
    e = model.embed_motion(x)
    canon = model.embed_text([prompts[c][0] for c in classes])
    index = {c: i for i, c in enumerate(classes)}
    t = canon[[index[c] for c in y]]
    m2t = metrics.r_precision(e, t, (1, 3), group=len(classes))
    t2m = metrics.r_precision(t, e, (1, 3), group=len(classes))
    return {"r1": m2t[1], "r3": m2t[3], "t2m_r1": t2m[1], "t2m_r3": t2m[3],
            "accuracy": metrics.accuracy(model.classify(e), y)}


def main(argv=None) -> int:
    ap = argparse.ArgumentParser(prog="python3 -m pamor_train.evaluator", description=__doc__,
                                 formatter_class=argparse.RawDescriptionHelpFormatter)
    sub = ap.add_subparsers(dest="cmd", required=True)
    t = sub.add_parser("train", help="train an evaluator on a corpus's training split")
    t.add_argument("--corpus", required=True)
    t.add_argument("--out", required=True, help="evaluator folder to write")
    t.add_argument("--steps", type=int, default=4000)
    t.add_argument("--threads", type=int, default=None)
    c = sub.add_parser("check", help="load a folder (SHA-256 and self-check) and print its sanity figures")
    c.add_argument("folder")
    c.add_argument("--corpus", help="also score its held-out retrieval on this corpus")
    a = ap.parse_args(argv)
    if a.cmd == "train":
        r = train(a.corpus, a.out, a.steps, threads=a.threads, log=lambda s: print(s, file=sys.stderr, flush=True))
        last = r["history"][-1]
        save(r["model"], a.out, {"training": {"steps": a.steps, "per_class": 4, "minutes": round(r["minutes"], 1),
                                              "train_segments": r["train_segments"], "corpus": os.path.basename(os.path.normpath(a.corpus))},
                                 "held_out_sanity": {k: v for k, v in last.items() if k not in ("loss", "nce", "ce", "step")},
                                 "history": r["history"]})
        print(json.dumps({k: v for k, v in last.items()}, indent=1))
        return 0
    model = load(a.folder)
    print(f"{a.folder}: SHA-256 and self-check ok ({sum(p.numel() for p in model.parameters())} values)")
    if a.corpus:
        from .corpus import store
        seg = load_segments(store.load(a.corpus), "held_out", model.cfg.window)
        classes = sorted(seg.by_class())
        x, y = draw_windows(seg, 20, model.cfg.window, np.random.default_rng(1), classes)
        print(json.dumps(sanity(model, x, y, seg.prompts, classes), indent=1))
    return 0


if __name__ == "__main__":
    sys.exit(main())

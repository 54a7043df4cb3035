"""The project's text encoder (CLIP's text-tower architecture, docs/design.md §6), trained contrastively
against motion: each step takes one window of every action class, one random paraphrase of each
class's prompts, and pulls matching (text, motion) pairs together with a symmetric InfoNCE loss over
the batch. The motion side is the frozen MVAE's posterior mean through a small head that is thrown
away afterwards. Then frozen; the priors see only its embeddings.

The documented alternative is real CLIP ViT-B/32 weights converted with `pamor_train.convert_clip`
(paper preset)."""
import os
import time
from collections import defaultdict

import torch
import torch.nn as nn
import torch.nn.functional as Fn

from ..text_encoder import TextEncoder
from ..tokenizer import ClipTokenizer
from . import common


def embed_prompts(encoder: TextEncoder, tokenizer: ClipTokenizer, prompts, dev) -> torch.Tensor:
    """[classes, P, 512] for the classes' prompts, each class's list cycled to the longest."""
    p = max(len(x) for x in prompts)
    texts = [x[k % len(x)] for x in prompts for k in range(p)]
    ids = torch.as_tensor(tokenizer.tokenize(texts, encoder.cfg.context), dtype=torch.long, device=dev)
    with torch.no_grad():
        out = encoder(ids)
    return out.reshape(len(prompts), p, -1)


def train(cfg, tcfg: dict, mvae, windows, out_dir: str, threads=None, log_every=25) -> TextEncoder:
    dev = common.setup(tcfg["seed"] + 5, threads)
    tok = ClipTokenizer()
    enc = TextEncoder(cfg.text_encoder).to(dev)
    head = nn.Sequential(nn.Linear(cfg.mvae.latent, 512), nn.GELU(), nn.Linear(512, cfg.text_encoder.embed_dim)).to(dev)
    log_scale = nn.Parameter(torch.tensor(2.659, device=dev))  # CLIP's initial temperature 1/0.07
    mvae = mvae.to(dev).eval()
    by_class = defaultdict(list)
    for i, a in enumerate(windows.action.tolist()):
        by_class[a].append(i)
    classes = sorted(by_class)
    index = {c: torch.as_tensor(v) for c, v in by_class.items()}
    ids = {c: torch.as_tensor(tok.tokenize(windows.prompts[c], cfg.text_encoder.context), dtype=torch.long) for c in classes}
    params = list(enc.parameters()) + list(head.parameters()) + [log_scale]
    opt = torch.optim.AdamW(params, lr=tcfg["lr"], weight_decay=tcfg.get("weight_decay", 0.01))
    steps, groups = tcfg["steps"], tcfg.get("groups", 4)
    ck_path = os.path.join(out_dir, "text_encoder.ckpt")
    gen = torch.Generator().manual_seed(tcfg["seed"] + 29)
    step, log, ck = common.resume(ck_path, {"model": enc, "head": head}, opt, gen, "text")
    if ck:
        log_scale.data.fill_(ck["log_scale"])
    bar = common.Progress(steps, "text", start=step)
    enc.train()
    t_start = time.time()
    while step < steps:
        for g in opt.param_groups:
            g["lr"] = common.cosine_lr(step, steps, tcfg["lr"], tcfg.get("warmup", 50))
        loss, acc = 0.0, 0.0
        for _ in range(groups):
            widx = torch.stack([index[c][torch.randint(len(index[c]), (1,), generator=gen)][0] for c in classes])
            tids = torch.stack([ids[c][torch.randint(len(ids[c]), (1,), generator=gen)][0] for c in classes]).to(dev)
            with torch.no_grad():
                mu, _ = mvae.encode(mvae.norm.normalize(windows.batch(widx).to(dev)))
            m = Fn.normalize(head(mu), dim=-1)
            t = enc(tids)
            logits = log_scale.clamp(max=4.6052).exp() * t @ m.T
            target = torch.arange(len(classes), device=dev)
            loss = loss + 0.5 * (Fn.cross_entropy(logits, target) + Fn.cross_entropy(logits.T, target)) / groups
            acc += (logits.argmax(1) == target).float().mean().item() / groups
        opt.zero_grad(set_to_none=True)
        loss.backward()
        torch.nn.utils.clip_grad_norm_(params, 1.0)
        opt.step()
        step += 1
        info = {"loss": loss.item(), "text_to_motion_acc": acc}
        bar.update(step, info)
        if step % log_every == 0 or step == steps:
            log.add(step, **info)
        if step % tcfg.get("checkpoint_every", 200) == 0 or step == steps:
            common.checkpoint(ck_path, {"model": enc, "head": head}, opt, gen, step, log, log_scale=log_scale.item())
            log.write(out_dir, "text_encoder")
    enc.eval()
    print(f"[text] done: {steps} steps, {(time.time() - t_start) / 60:.1f} min this run", flush=True)
    return enc

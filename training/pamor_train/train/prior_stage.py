"""Stage 2: one prior (text, valence or arousal), trained on its own (DESIGN 2.6-2.7) on latents of
the frozen MVAE: x0-prediction at a uniformly drawn step of the cosine schedule, the condition
replaced by the null token with probability 0.1, Huber loss on z0 plus the reconstruction,
forward-kinematic and temporal terms on the motion the frozen decoder makes of the prediction
(on a random `decode_batch` of the batch's samples, to keep two-core training inside its budget)."""
import os
import time

import torch
import torch.nn.functional as Fn

from ..diffusion import cosine_alphas_cumprod, q_sample
from ..prior import LatentPrior
from . import common, data as data_mod
from .losses import motion_terms


def condition_batch(condition: str, windows, idx, text_table, gen):
    """text: a random paraphrase's embedding of each window's class; valence / arousal: the label."""
    if condition == "text":
        cls = windows.action[idx]
        k = torch.randint(text_table.shape[1], (len(idx),), generator=gen)
        return text_table[cls, k]
    return windows.va[idx, 0 if condition == "valence" else 1][:, None]


def train(cfg, condition: str, tcfg: dict, mvae, windows, text_table, out_dir: str, threads=None, log_every=25):
    """text_table: [classes, prompts, 512] frozen text embeddings (paraphrases cycled to equal count)."""
    dev = common.setup(tcfg["seed"] + {"text": 0, "valence": 1, "arousal": 2}[condition], threads)
    pcfg = cfg.prior_config(condition)
    prior = LatentPrior(pcfg).to(dev)
    mvae = mvae.to(dev).eval()
    for p in mvae.parameters():
        p.requires_grad_(False)
    abar = cosine_alphas_cumprod(cfg.diffusion.steps, cfg.diffusion.cosine_s, cfg.diffusion.max_beta)
    opt = torch.optim.AdamW(prior.parameters(), lr=tcfg["lr"], weight_decay=tcfg.get("weight_decay", 0.01))
    steps, batch, H = tcfg["steps"], tcfg["batch"], cfg.mvae.history
    ck_path = os.path.join(out_dir, f"prior_{condition}.ckpt")
    gen = torch.Generator().manual_seed(tcfg["seed"] + 17)
    step, log, _ = common.resume(ck_path, {"model": prior}, opt, gen, f"prior {condition}")
    w = tcfg["weights"]
    bar = common.Progress(steps, f"prior {condition}", start=step)
    prior.train()
    t_start = time.time()
    while step < steps:
        for g in opt.param_groups:
            g["lr"] = common.cosine_lr(step, steps, tcfg["lr"], tcfg.get("warmup", 100))
        idx = torch.randint(len(windows), (batch,), generator=gen)
        x = mvae.norm.normalize(windows.batch(idx).to(dev))
        with torch.no_grad():
            mu, _ = mvae.encode(x)
            z0 = mvae.to_diffusion(mu)
        hist, target = x[:, :H], x[:, H:]
        cond = condition_batch(condition, windows, idx, text_table, gen).to(dev)
        uncond = (torch.rand(batch, generator=gen) < tcfg.get("cond_dropout", 0.1)).to(dev)
        t = torch.randint(cfg.diffusion.steps, (batch,), generator=gen).to(dev)
        z_t = q_sample(z0, t, torch.randn(z0.shape, generator=gen).to(dev), abar)
        z0_hat = prior(cond, t, hist, z_t, uncond=uncond)
        huber = Fn.smooth_l1_loss(z0_hat, z0)
        # The decoded-motion terms back-propagate through the frozen decoder, which costs more than
        # the prior itself: they see the first `decode_batch` samples (already random) of the batch.
        d = min(batch, tcfg.get("decode_batch", batch))
        rec = mvae.decode(mvae.from_diffusion(z0_hat[:d]), hist[:d])
        recon = ((rec - target[:d]) ** 2).mean()
        terms = motion_terms(rec, target[:d], hist[:d], mvae.norm)
        loss = huber + w["recon"] * recon + w["fk"] * terms["fk"] + w["tdiff"] * terms["tdiff"]
        opt.zero_grad(set_to_none=True)
        loss.backward()
        torch.nn.utils.clip_grad_norm_(prior.parameters(), 1.0)
        opt.step()
        step += 1
        info = {"loss": loss.item(), "huber": huber.item(), "recon": recon.item(), "fk": terms["fk"].item()}
        bar.update(step, info)
        if step % log_every == 0 or step == steps:
            log.add(step, **info)
        if step % tcfg.get("checkpoint_every", 200) == 0 or step == steps:
            common.checkpoint(ck_path, {"model": prior}, opt, gen, step, log)
            log.write(out_dir, f"prior_{condition}")
    prior.eval()
    print(f"[prior {condition}] done: {steps} steps, {(time.time() - t_start) / 60:.1f} min this run", flush=True)
    return prior

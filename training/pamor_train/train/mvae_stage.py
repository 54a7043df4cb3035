"""Stage 1: the MVAE on corpus windows — reconstruction + forward-kinematic + temporal-difference
terms + a small KL — then frozen; the latent scale (std of the posterior means over the training
windows) is recorded for the priors' diffusion space."""
import os
import time

import torch

from ..mvae import MotionVAE
from . import common, data as data_mod
from .losses import motion_terms


def train(cfg, tcfg: dict, corpus, out_dir: str, threads=None, log_every: int = 25, stop_at=None) -> MotionVAE:
    """stop_at: leave the loop after that step (as an interrupted run would; the checkpoint holds it).
    Under torchrun each process takes its contiguous 1/N of every batch (as the priors do)."""
    rank, world = common.dist_info()
    dev = common.setup(tcfg["seed"], threads)
    os.makedirs(out_dir, exist_ok=True)
    train_w = data_mod.load_windows(corpus, "train")
    held_w = data_mod.load_windows(corpus, "held_out") if any(s["split"] == "held_out" for s in corpus.sequences) else None
    model = MotionVAE(cfg.mvae).to(dev)
    mean, std = data_mod.feature_stats(train_w)
    model.norm.set_stats(mean.to(dev), std.to(dev))
    opt = torch.optim.AdamW(model.parameters(), lr=tcfg["lr"], weight_decay=tcfg.get("weight_decay", 0.01))
    steps, batch = tcfg["steps"], tcfg["batch"]
    ck_path = os.path.join(out_dir, "mvae.ckpt")
    gen = torch.Generator().manual_seed(tcfg["seed"])
    step, log, _ = common.resume(ck_path, {"model": model}, opt, gen, "mvae")
    if batch % world:
        raise ValueError(f"mvae batch {batch} is not divisible by the {world} processes")
    mine = slice(rank * (batch // world), (rank + 1) * (batch // world))
    net = torch.nn.parallel.DistributedDataParallel(model) if world > 1 else model
    w = tcfg["weights"]
    bar = common.Progress(steps, "mvae", start=step) if rank == 0 else None
    model.train()
    t_start = time.time()
    while step < steps:
        for g in opt.param_groups:
            g["lr"] = common.cosine_lr(step, steps, tcfg["lr"], tcfg.get("warmup", 100))
        idx = torch.randint(len(train_w), (batch,), generator=gen)[mine]
        x = model.norm.normalize(train_w.batch(idx).to(dev))
        rec, mu, logvar = net(x)
        target, hist = x[:, cfg.mvae.history:], x[:, :cfg.mvae.history]
        recon = ((rec - target) ** 2).mean()
        terms = motion_terms(rec, target, hist, model.norm)
        kl = (-0.5 * (1 + logvar - mu ** 2 - logvar.exp()).sum(-1)).mean()
        loss = recon + w["fk"] * terms["fk"] + w["tdiff"] * terms["tdiff"] + w["kl"] * kl
        opt.zero_grad(set_to_none=True)
        loss.backward()
        torch.nn.utils.clip_grad_norm_(model.parameters(), 1.0)
        opt.step()
        step += 1
        info = {"loss": loss.item(), "recon": recon.item(), "fk": terms["fk"].item(), "kl": kl.item()}
        if bar:
            bar.update(step, info)
        if step % log_every == 0 or step == steps:
            if held_w is not None:
                info["held_out_recon"] = evaluate(model, held_w, dev, cfg)
            log.add(step, **info)
        if step % tcfg.get("checkpoint_every", 200) == 0 or step == steps:
            common.checkpoint(ck_path, {"model": model}, opt, gen, step, log)
            log.write(out_dir, "mvae")
        if stop_at is not None and step >= stop_at:
            return model
    model.eval()
    model.latent_scale.fill_(latent_scale(model, train_w, dev))
    print(f"[mvae] done: {steps} steps, latent scale {model.latent_scale.item():.4g}, "
          f"{(time.time() - t_start) / 60:.1f} min this run", flush=True)
    return model


@torch.no_grad()
def evaluate(model, windows, dev, cfg, n: int = 512) -> float:
    was = model.training
    model.eval()
    g = torch.Generator().manual_seed(0)
    idx = torch.randint(len(windows), (min(n, len(windows)),), generator=g)
    x = model.norm.normalize(windows.batch(idx).to(dev))
    rec, _, _ = model(x, sample=False)
    model.train(was)
    return ((rec - x[:, cfg.mvae.history:]) ** 2).mean().item()


@torch.no_grad()
def latent_scale(model, windows, dev, n: int = 4096) -> float:
    g = torch.Generator().manual_seed(1)
    idx = torch.randint(len(windows), (min(n, len(windows)),), generator=g)
    mu, _ = model.encode(model.norm.normalize(windows.batch(idx).to(dev)))
    return float(mu.std().clamp_min(1e-6))

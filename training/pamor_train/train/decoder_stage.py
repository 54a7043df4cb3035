"""Stage 1b: smooth the MVAE's decoder. The encoder, the latent scale and therefore the priors'
diffusion space stay as they are; only the decoder is trained further, with the MVAE's own terms
plus a jerk term (docs/design.md §6) that compares the third differences of the decoded joint angles
with the data's over the whole window, history included, so that the frames across a primitive
boundary count as much as those inside it. The decoder sees latents with noise added (a fraction of
the latent scale), as it will from the priors, whose samples are never exactly an encoder's mean.

Why a stage of its own: the reconstruction of held-out windows by the MVAE alone had joint jerk ~1.7 x
the data's inside a primitive and ~7 x across its first frames (docs/results.md), and this is the
part of the roughness of generated motion that no prior can remove."""
import os
import time

import torch

from .. import features as F
from . import common, data as data_mod
from .losses import motion_terms


def jerk_term(pred_norm: torch.Tensor, target_norm: torch.Tensor, history_norm: torch.Tensor, norm) -> torch.Tensor:
    """Squared error of the third differences of the joint angles over history + future frames,
    relative to the data's mean squared third difference (so the weight is scale-free; 1 means an
    error as large as the data's own jerk)."""
    hist = norm.denormalize(history_norm)[..., F.Q]
    qp = torch.cat([hist, norm.denormalize(pred_norm)[..., F.Q]], dim=1)
    qt = torch.cat([hist, norm.denormalize(target_norm)[..., F.Q]], dim=1)
    jp, jt = torch.diff(qp, n=3, dim=1), torch.diff(qt, n=3, dim=1)
    return ((jp - jt) ** 2).mean() / (jt ** 2).mean().detach().clamp_min(1e-12)


def train(mvae, tcfg: dict, corpus, out_dir: str, threads=None, log_every: int = 25):
    """Trains mvae.decoder in place (resumable from RUN/decoder.ckpt) and returns mvae, frozen."""
    rank, world = common.dist_info()
    dev = common.setup(tcfg["seed"], threads)
    os.makedirs(out_dir, exist_ok=True)
    train_w = data_mod.load_windows(corpus, "train")
    held_w = data_mod.load_windows(corpus, "held_out") if any(s["split"] == "held_out" for s in corpus.sequences) else None
    mvae = mvae.to(dev)
    for p in mvae.parameters():
        p.requires_grad_(False)
    for p in mvae.decoder.parameters():
        p.requires_grad_(True)
    dec = mvae.decoder
    opt = torch.optim.AdamW(dec.parameters(), lr=tcfg["lr"], weight_decay=tcfg.get("weight_decay", 0.01))
    steps, batch = tcfg["steps"], tcfg["batch"]
    ck_path = os.path.join(out_dir, "decoder.ckpt")
    gen = torch.Generator().manual_seed(tcfg["seed"])
    step, log, _ = common.resume(ck_path, {"decoder": dec}, opt, gen, "decoder")
    if batch % world:
        raise ValueError(f"decoder batch {batch} is not divisible by the {world} processes")
    mine = slice(rank * (batch // world), (rank + 1) * (batch // world))
    net = torch.nn.parallel.DistributedDataParallel(dec) if world > 1 else dec
    w = tcfg["weights"]
    noise = float(tcfg.get("latent_noise", 0.0)) * float(mvae.latent_scale)
    h = mvae.cfg.history
    bar = common.Progress(steps, "decoder", start=step) if rank == 0 else None
    mvae.eval()
    dec.train()
    t_start = time.time()
    while step < steps:
        for g in opt.param_groups:
            g["lr"] = common.cosine_lr(step, steps, tcfg["lr"], tcfg.get("warmup", 50))
        idx = torch.randint(len(train_w), (batch,), generator=gen)[mine]
        x = mvae.norm.normalize(train_w.batch(idx).to(dev))
        with torch.no_grad():
            mu, _ = mvae.encode(x)
        z = mu + noise * torch.randn(mu.shape, generator=gen).to(dev) if noise > 0 else mu
        target, hist = x[:, h:], x[:, :h]
        rec = net(z, hist)
        recon = ((rec - target) ** 2).mean()
        terms = motion_terms(rec, target, hist, mvae.norm)
        jerk = jerk_term(rec, target, hist, mvae.norm)
        loss = recon + w["fk"] * terms["fk"] + w["tdiff"] * terms["tdiff"] + w["jerk"] * jerk
        opt.zero_grad(set_to_none=True)
        loss.backward()
        torch.nn.utils.clip_grad_norm_(dec.parameters(), 1.0)
        opt.step()
        step += 1
        info = {"loss": loss.item(), "recon": recon.item(), "fk": terms["fk"].item(), "jerk": jerk.item()}
        if bar:
            bar.update(step, info)
        if step % log_every == 0 or step == steps:
            if held_w is not None:
                info.update(evaluate(mvae, held_w, dev))
            log.add(step, **info)
        if step % tcfg.get("checkpoint_every", 200) == 0 or step == steps:
            common.checkpoint(ck_path, {"decoder": dec}, opt, gen, step, log)
            log.write(out_dir, "decoder")
    for p in mvae.parameters():
        p.requires_grad_(False)
    mvae.eval()
    print(f"[decoder] done: {steps} steps, {(time.time() - t_start) / 60:.1f} min this run", flush=True)
    return mvae


@torch.no_grad()
def evaluate(mvae, windows, dev, n: int = 512) -> dict:
    """Held-out reconstruction error and the joint jerk (median |third difference| in rad/s^3 at
    20 Hz) of the reconstruction over history + future, beside the data's."""
    was = mvae.decoder.training
    mvae.decoder.eval()
    g = torch.Generator().manual_seed(0)
    idx = torch.randint(len(windows), (min(n, len(windows)),), generator=g)
    x = mvae.norm.normalize(windows.batch(idx).to(dev))
    h = mvae.cfg.history
    mu, _ = mvae.encode(x)
    rec = mvae.decode(mu, x[:, :h])
    mvae.decoder.train(was)
    hist = mvae.norm.denormalize(x[:, :h])[..., F.Q]
    q_rec = torch.cat([hist, mvae.norm.denormalize(rec)[..., F.Q]], dim=1)
    q_dat = mvae.norm.denormalize(x)[..., F.Q]
    fps3 = 20.0 ** 3
    return {"held_out_recon": ((rec - x[:, h:]) ** 2).mean().item(),
            "held_out_jerk": torch.diff(q_rec, n=3, dim=1).abs().median().item() * fps3,
            "held_out_jerk_data": torch.diff(q_dat, n=3, dim=1).abs().median().item() * fps3}

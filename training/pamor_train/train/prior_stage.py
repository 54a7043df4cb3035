"""Stage 2: one prior (text, valence or arousal), trained on its own (docs/training.md,
stages) on latents of the frozen MVAE: x0-prediction at a uniformly drawn step of the cosine
schedule, the condition replaced by the null token with probability 0.1, Huber loss on z0 plus the
reconstruction, forward-kinematic, temporal and floor terms on the motion the frozen decoder makes
of the prediction (on every k-th sample of the batch, k = batch / decode_batch, to keep two-core
training inside its budget).

Speed: each window's clean latent is encoded once, the first time it is drawn (`LatentCache`),
instead of on every batch. Balance: with "balance" in the stage config, windows are drawn
with `data.balanced_weights` (equal chances per action x valence-arousal cell) instead of uniformly.

Distributed: under `torchrun --nproc_per_node N` (gloo on CPU, NCCL on GPUs) every process draws the
same global batch from the same seeded generator and trains on its own contiguous 1/N of it; the
gradients are averaged by DistributedDataParallel, so N processes take the same steps as one
process with the whole batch (tests/test_train.py checks this with 2 processes).

Motion space (the ablation of docs/evaluation.md, "space": "motion" in the stage config): the
diffusion variable is the window's 8 normalised future feature frames (552 numbers) instead of
the MVAE latent; the prediction is the motion itself, and the motion terms apply to it directly."""
import dataclasses
import os
import time

import torch
import torch.nn.functional as Fn

from ..diffusion import cosine_alphas_cumprod, q_sample
from ..prior import LatentPrior
from . import common, data as data_mod
from .losses import motion_terms


def condition_batch(condition: str, windows, idx, text_table, gen):
    """text: a random paraphrase's embedding of each window's class; valence / arousal: the label;
    joint (the single-prior ablation): [text embedding, valence, arousal]."""
    if condition in ("text", "joint"):
        cls = windows.action[idx]
        k = torch.randint(text_table.shape[1], (len(idx),), generator=gen)
        text = text_table[cls, k]
        return text if condition == "text" else torch.cat([text, windows.va[idx]], dim=1)
    return windows.va[idx, 0 if condition == "valence" else 1][:, None]


def joint_init_from_text(text_state: dict) -> dict:
    """A joint prior's starting state from a text prior's: every tensor copied, cond_in given two
    zero columns for valence and arousal, so the joint prior starts as exactly the text prior."""
    out = dict(text_state)
    w = text_state["cond_in.weight"]
    out["cond_in.weight"] = torch.cat([w, torch.zeros(w.shape[0], 2, dtype=w.dtype)], dim=1)
    return out


class LatentCache:
    """The frozen MVAE's clean latent of every window, encoded the first time a batch draws it and
    kept: the encoder then runs once per window instead of once per draw. (Encoding all of a
    corpus's ~0.9 M training windows up front takes ~15 minutes on two cores, as long as the draws
    of ~3,500 steps; lazily, a run pays only for the windows it draws.) The encoder is in eval mode
    and deterministic, so a cached latent is the one it would compute again."""

    def __init__(self, mvae, windows, device):
        self.mvae, self.windows, self.device = mvae, windows, device
        self.z = torch.zeros(len(windows), mvae.cfg.latent, dtype=torch.float32)
        self.have = torch.zeros(len(windows), dtype=torch.bool)
        self.encoded = 0

    @torch.no_grad()
    def __call__(self, idx: torch.Tensor, x_norm: torch.Tensor) -> torch.Tensor:
        """idx [B] window indices, x_norm their normalised features [B, 10, 69] -> z0 [B, latent]."""
        pos = torch.nonzero(~self.have[idx]).flatten()
        if len(pos):
            # One encode per missing window, even when a batch draws it twice.
            order = torch.sort(idx[pos], stable=True).indices
            ids = idx[pos][order]
            first = pos[order][torch.cat([torch.tensor([True]), ids[1:] != ids[:-1]])]
            z = self.mvae.to_diffusion(self.mvae.encode(x_norm[first.to(x_norm.device)])[0]).float().cpu()
            self.z[idx[first]] = z
            self.have[idx[first]] = True
            self.encoded += len(first)
        return self.z[idx].to(self.device)


class HeldOut:
    """A fixed held-out probe: n held-out windows with fixed diffusion steps, noise and conditions
    (never dropped), scored by the Huber loss on z0 — the convergence criterion's signal."""

    def __init__(self, condition, windows, mvae, text_table, dev, n: int = 1024, steps: int = 100,
                 motion_space: bool = False):
        g = torch.Generator().manual_seed(99)
        self.idx = torch.randint(len(windows), (min(n, len(windows)),), generator=g)
        with torch.no_grad():
            x = mvae.norm.normalize(windows.batch(self.idx).to(dev))
            H = mvae.cfg.history
            self.z0 = x[:, H:].reshape(len(self.idx), -1) if motion_space else mvae.to_diffusion(mvae.encode(x)[0])
        self.hist = x[:, :mvae.cfg.history]
        self.cond = condition_batch(condition, windows, self.idx, text_table, g).to(dev)
        self.t = torch.randint(steps, (len(self.idx),), generator=g).to(dev)
        self.noise = torch.randn(self.z0.shape, generator=g).to(dev)

    @torch.no_grad()
    def loss(self, prior, abar) -> float:
        was = prior.training
        prior.eval()
        z_t = q_sample(self.z0, self.t, self.noise, abar)
        out = Fn.smooth_l1_loss(prior(self.cond, self.t, self.hist, z_t), self.z0).item()
        prior.train(was)
        return out


def converged(log, patience: int, min_delta: float) -> bool:
    """True when the held-out loss has not improved on its best by more than min_delta (relative)
    over the last `patience` evaluations."""
    vals = [r["held_out"] for r in log.rows if "held_out" in r]
    if len(vals) <= patience:
        return False
    best_before = min(vals[:-patience])
    return min(vals[-patience:]) > best_before * (1 - min_delta)


def train(cfg, condition: str, tcfg: dict, mvae, windows, text_table, out_dir: str, threads=None, log_every=25,
          stop_at=None, held=None):
    """text_table: [classes, prompts, 512] frozen text embeddings (paraphrases cycled to equal count).
    tcfg["init"] (optional): a LatentPrior state dict to start from (continued training).
    held: held-out windows; with tcfg["early_stop"] = {"every", "patience", "min_delta"} training
    ends before tcfg["steps"] once the held-out loss is flat (`converged`)."""
    rank, world = common.dist_info()
    dev = common.setup(tcfg["seed"] + {"text": 0, "valence": 1, "arousal": 2, "joint": 3}[condition], threads)
    pcfg = cfg.prior_config(condition)
    motion_space = tcfg.get("space", "latent") == "motion"
    if motion_space:  # the ablation: the 8 normalised future frames themselves are the diffusion variable
        pcfg = dataclasses.replace(pcfg, space="motion", latent=cfg.mvae.future * cfg.mvae.features)
    prior = LatentPrior(pcfg).to(dev)
    if tcfg.get("init") is not None:
        prior.load_state_dict(tcfg["init"])
    mvae = mvae.to(dev).eval()
    for p in mvae.parameters():
        p.requires_grad_(False)
    abar = cosine_alphas_cumprod(cfg.diffusion.steps, cfg.diffusion.cosine_s, cfg.diffusion.max_beta)
    opt = torch.optim.AdamW(prior.parameters(), lr=tcfg["lr"], weight_decay=tcfg.get("weight_decay", 0.01))
    steps, batch, H = tcfg["steps"], tcfg["batch"], cfg.mvae.history
    if batch % world:
        raise ValueError(f"prior batch {batch} is not divisible by the {world} processes")
    local = batch // world
    every = max(1, batch // tcfg.get("decode_batch", batch))   # decode every k-th sample ...
    if local % every:
        raise ValueError(f"each process's batch ({local}) must be a multiple of batch / decode_batch ({every})")
    ck_path = os.path.join(out_dir, f"prior_{condition}.ckpt")
    gen = torch.Generator().manual_seed(tcfg["seed"] + 17)
    step, log, ck = common.resume(ck_path, {"model": prior}, opt, gen, f"prior {condition}")
    done = bool(ck.get("converged"))   # a resumed run whose held-out loss had gone flat stays stopped
    model = torch.nn.parallel.DistributedDataParallel(prior) if world > 1 else prior
    cache = LatentCache(mvae, windows, dev) if tcfg.get("cache_latents", True) and not motion_space else None
    weights = data_mod.balanced_weights(windows, tcfg.get("balance_bins", 5), tcfg.get("balance_min", 50)) \
        if tcfg.get("balance") else None
    w = tcfg["weights"]
    es = tcfg.get("early_stop")
    probe = HeldOut(condition, held, mvae, text_table, dev, motion_space=motion_space) if held is not None and es else None
    bar = common.Progress(steps, f"prior {condition}", start=step) if rank == 0 else None
    prior.train()
    t_start, first = time.time(), step
    mine = slice(rank * local, (rank + 1) * local)
    while not done and step < (stop_at or steps):
        for g in opt.param_groups:
            g["lr"] = common.cosine_lr(step, steps, tcfg["lr"], tcfg.get("warmup", 100))
        # Every draw is made for the whole batch on every process, then sliced: the union of the
        # processes' work is exactly the one-process step.
        idx = torch.multinomial(weights, batch, replacement=True, generator=gen) if weights is not None \
            else torch.randint(len(windows), (batch,), generator=gen)
        cond = condition_batch(condition, windows, idx, text_table, gen)
        uncond = torch.rand(batch, generator=gen) < tcfg.get("cond_dropout", 0.1)
        t = torch.randint(cfg.diffusion.steps, (batch,), generator=gen)
        noise = torch.randn(batch, pcfg.latent, generator=gen)
        idx, cond, uncond, t, noise = idx[mine], cond[mine].to(dev), uncond[mine].to(dev), t[mine].to(dev), noise[mine].to(dev)
        x = mvae.norm.normalize(windows.batch(idx).to(dev))
        if motion_space:
            z0 = x[:, H:].reshape(len(idx), -1)
        elif cache is not None:
            z0 = cache(idx, x)
        else:
            with torch.no_grad():
                z0 = mvae.to_diffusion(mvae.encode(x)[0])
        hist, target = x[:, :H], x[:, H:]
        z_t = q_sample(z0, t, noise, abar)
        z0_hat = model(cond, t, hist, z_t, uncond=uncond)
        huber = Fn.smooth_l1_loss(z0_hat, z0)
        # The decoded-motion terms back-propagate through the frozen decoder, which costs more than
        # the prior itself: they see every `every`-th sample.
        d = slice(0, local, every)
        rec = z0_hat[d].reshape(-1, cfg.mvae.future, cfg.mvae.features) if motion_space \
            else mvae.decode(mvae.from_diffusion(z0_hat[d]), hist[d])
        recon = ((rec - target[d]) ** 2).mean()
        terms = motion_terms(rec, target[d], hist[d], mvae.norm, floor=w.get("floor", 0.0) > 0)
        loss = huber + w["recon"] * recon + w["fk"] * terms["fk"] + w["tdiff"] * terms["tdiff"]
        if "floor" in terms:
            loss = loss + w["floor"] * terms["floor"]
        opt.zero_grad(set_to_none=True)
        loss.backward()
        torch.nn.utils.clip_grad_norm_(prior.parameters(), 1.0)
        opt.step()
        step += 1
        info = {"loss": loss.item(), "huber": huber.item(), "recon": recon.item(), "fk": terms["fk"].item()}
        if "floor" in terms:
            info["floor"] = terms["floor"].item()
        if cache is not None and (step % log_every == 0 or step == steps):
            info["cached"] = float(cache.have.float().mean())
        if bar:
            bar.update(step, info)
        stop = False
        if probe is not None and step % es["every"] == 0:
            info["held_out"] = probe.loss(prior, abar)
        if step % log_every == 0 or step == steps or "held_out" in info:
            log.add(step, **info)
        if probe is not None and "held_out" in info:
            stop = converged(log, es["patience"], es["min_delta"])
        if stop or step % tcfg.get("checkpoint_every", 200) == 0 or step == steps:
            common.checkpoint(ck_path, {"model": prior}, opt, gen, step, log, converged=stop)
            log.write(out_dir, f"prior_{condition}")
        if stop:
            if rank == 0:
                print(f"[prior {condition}] held-out loss flat (no gain > {es['min_delta']:.1%} over {es['patience']} "
                      f"evaluations every {es['every']} steps): stopped at step {step}", flush=True)
            break
    prior.eval()
    if rank == 0:
        el = time.time() - t_start
        print(f"[prior {condition}] {step} of {steps} steps, {el / 60:.1f} min this run "
              f"({(step - first) / max(el, 1e-9):.2f} steps/s)", flush=True)
    return prior

"""Cosine-schedule DDPM with x0-prediction, 10-step respacing and the guidance composer (docs/design.md §7).

All schedule arithmetic is float64 (numpy); tensors are cast to the model dtype only where they
multiply latents.
"""
from __future__ import annotations

import math
from dataclasses import dataclass
from typing import Callable, Dict, List, Optional, Sequence

import numpy as np

from .config import DiffusionConfig


def cosine_alphas_cumprod(steps: int = 100, s: float = 0.008, max_beta: float = 0.999) -> np.ndarray:
    """Nichol & Dhariwal: f(u) = cos^2((u + s)/(1 + s) * pi/2), beta_i = min(1 - f((i+1)/T)/f(i/T), max_beta),
    alphas_cumprod_i = prod_{j<=i} (1 - beta_j), for i = 0..T-1."""
    f = lambda u: math.cos((u + s) / (1.0 + s) * math.pi / 2.0) ** 2
    betas = np.array([min(1.0 - f((i + 1) / steps) / f(i / steps), max_beta) for i in range(steps)], dtype=np.float64)
    return np.cumprod(1.0 - betas)


def respaced_timesteps(steps: int = 100, sample_steps: int = 10) -> np.ndarray:
    """Evenly spaced over [0, T-1] with both ends kept: {0, 11, ..., 99} for T = 100, 10 steps."""
    if sample_steps < 2 or (steps - 1) % (sample_steps - 1) != 0:
        raise ValueError(f"{sample_steps} sampling steps do not divide [0, {steps - 1}] evenly")
    stride = (steps - 1) // (sample_steps - 1)
    return np.arange(0, steps, stride, dtype=np.int64)


@dataclass
class RespacedSchedule:
    """Per respaced step k (0..K-1): the original index s_k, and the posterior q(z_{k-1} | z_k, z0)."""

    timesteps: np.ndarray  # s_k, int64
    alphas_cumprod: np.ndarray  # abar_{s_k}
    alphas_cumprod_prev: np.ndarray  # abar_{s_{k-1}}, 1 for k = 0
    betas: np.ndarray  # beta'_k = 1 - abar_{s_k} / abar_{s_{k-1}}
    coef_x0: np.ndarray  # posterior mean = coef_x0 * z0 + coef_xt * z_k
    coef_xt: np.ndarray
    variance: np.ndarray  # fixed-small: beta'_k (1 - abar_prev) / (1 - abar_k)

    @property
    def sigma(self) -> np.ndarray:
        return np.sqrt(self.variance)


def respace(alphas_cumprod: np.ndarray, timesteps: Sequence[int]) -> RespacedSchedule:
    abar_full = np.asarray(alphas_cumprod, dtype=np.float64)
    ts = np.asarray(timesteps, dtype=np.int64)
    abar = abar_full[ts]
    prev = np.concatenate([[1.0], abar[:-1]])
    betas = 1.0 - abar / prev
    alphas = 1.0 - betas
    coef_x0 = betas * np.sqrt(prev) / (1.0 - abar)
    coef_xt = (1.0 - prev) * np.sqrt(alphas) / (1.0 - abar)
    variance = betas * (1.0 - prev) / (1.0 - abar)
    return RespacedSchedule(ts, abar, prev, betas, coef_x0, coef_xt, variance)


def default_schedule(cfg: Optional[DiffusionConfig] = None) -> RespacedSchedule:
    cfg = cfg or DiffusionConfig()
    return respace(cosine_alphas_cumprod(cfg.steps, cfg.cosine_s, cfg.max_beta),
                   respaced_timesteps(cfg.steps, cfg.sample_steps))


def q_sample(z0, step, noise, alphas_cumprod: np.ndarray):
    """Forward process for training: sqrt(abar_t) z0 + sqrt(1 - abar_t) noise (torch tensors)."""
    import torch

    abar = torch.as_tensor(alphas_cumprod, dtype=torch.float64, device=z0.device)[step].to(z0.dtype)
    abar = abar.reshape(-1, *([1] * (z0.dim() - 1)))
    return abar.sqrt() * z0 + (1.0 - abar).sqrt() * noise


# --- composer --------------------------------------------------------------------------------

PRIOR_ORDER = ("text", "valence", "arousal")


class Composer:
    """z0_hat = z0_text^u + sum_i lambda_i (z0_i^c - z0_i^u) over i in (text, valence, arousal).

    Each prior runs its conditional and unconditional inputs as one batch of 2; a prior with
    lambda_i = 0 is not evaluated, except the text prior's unconditional half, which is the base
    (with lambda_text = 0 it runs at batch 1). `calls` records (prior, batch) for tests.

    The guidance variants (docs/weights-format.md, manifest.json; the C++ composer is the same formula):
    - affect_steps K in 1..sample_steps: the valence and arousal terms apply only on the first K
      denoising steps counted from the noisiest (respaced k = sample_steps - 1 down to
      sample_steps - K); on the later steps their lambda is 0 and those priors are not evaluated.
    - rescale phi in [0, 1] (Lin et al. 2024, eq. 15-16, on the x0 prediction): with z the composed
      prediction and z_ref = z0_text^c (z0_text^u when lambda_text = 0),
      z_rs = z * std(z_ref) / std(z) (population std over the latent; z unchanged when std(z) = 0),
      z0_hat = phi z_rs + (1 - phi) z. phi = 0 skips it.
    """

    def __init__(self, priors: Dict[str, "object"], guidance: Sequence[float] = (5.0, 2.0, 2.0),
                 affect_steps: int = 10, rescale: float = 0.0, sample_steps: int = 10):
        self.priors = priors
        self.guidance = tuple(float(g) for g in guidance)
        if len(self.guidance) != 3:
            raise ValueError("guidance needs three weights (text, valence, arousal)")
        if isinstance(affect_steps, bool) or int(affect_steps) != affect_steps or not 1 <= affect_steps <= sample_steps:
            raise ValueError(f"affect_steps must be a whole number in [1, {sample_steps}], got {affect_steps!r}")
        if not 0.0 <= float(rescale) <= 1.0:
            raise ValueError(f"rescale must be in [0, 1], got {rescale!r}")
        self.affect_steps, self.rescale, self.sample_steps = int(affect_steps), float(rescale), int(sample_steps)
        self.calls: List[tuple] = []
        self.trace: Optional[Dict[str, Dict]] = None  # set to {} to collect per-prior traces once

    def affect_applies(self, k: Optional[int]) -> bool:
        """Whether the valence / arousal terms apply at respaced step k (None: the noisiest)."""
        return k is None or k >= self.sample_steps - self.affect_steps

    def __call__(self, conds: Dict[str, "object"], step: int, history, z_t, k: Optional[int] = None):
        """conds: text -> [512] embedding, valence / arousal -> scalar tensors; history [H, 69]; z_t [latent].
        step is the original step the networks see, k its respaced index (None: the noisiest, where
        the affect terms always apply). Returns the composed z0_hat [latent]."""
        import torch

        dev, dtype = z_t.device, z_t.dtype
        base = ref = None
        total = torch.zeros_like(z_t)
        affect = self.affect_applies(k)
        for name, lam in zip(PRIOR_ORDER, self.guidance):
            if (lam == 0.0 or not affect) and name != "text":
                continue
            prior = self.priors[name]
            trace = None
            if self.trace is not None and name not in self.trace:
                trace = self.trace.setdefault(name, {})
            if lam == 0.0:  # text base only
                out = prior(None, torch.tensor([step], device=dev), history[None], z_t[None], trace=trace)
                self.calls.append((name, 1))
                base = ref = out[0]
                continue
            cond = torch.as_tensor(conds[name], dtype=dtype, device=dev).reshape(1, -1).expand(2, -1)
            uncond = torch.tensor([False, True], device=dev)
            out = prior(cond, torch.tensor([step, step], device=dev), history[None].expand(2, -1, -1),
                        z_t[None].expand(2, -1), uncond=uncond, trace=trace)
            self.calls.append((name, 2))
            if trace is not None:
                trace["cond"] = cond.detach()
                trace["output"] = out.detach()
            if name == "text":
                base, ref = out[1], out[0]
            total = total + lam * (out[0] - out[1])
        z = base + total
        if self.rescale == 0.0:
            return z
        z_std = z.std(unbiased=False)
        if z_std == 0:
            return z
        return self.rescale * (z * (ref.std(unbiased=False) / z_std)) + (1.0 - self.rescale) * z


def sample(composer: Callable, conds, history, z_T, eps, schedule: RespacedSchedule,
           record: Optional[Dict[str, list]] = None):
    """Ancestral sampling over the respaced steps k = K-1 .. 0 with injected noise.

    z_T [latent] is the initial noise, eps [K, latent] the per-step noise indexed by k (row 0 is
    never used: no noise at k = 0). Returns the clean latent in the scaled space.
    `record`, if given, gets lists 'z0_hat' and 'z' (after each step), both indexed by k.
    """
    dtype, dev = z_T.dtype, z_T.device
    K = len(schedule.timesteps)
    if record is not None:
        record["z0_hat"] = [None] * K
        record["z"] = [None] * K
    z = z_T
    for k in range(K - 1, -1, -1):
        if isinstance(composer, Composer):  # it needs k (affect_steps); plain callables take the step alone
            z0_hat = composer(conds, int(schedule.timesteps[k]), history, z, k=k)
        else:
            z0_hat = composer(conds, int(schedule.timesteps[k]), history, z)
        mean = float(schedule.coef_x0[k]) * z0_hat + float(schedule.coef_xt[k]) * z
        z = mean + float(schedule.sigma[k]) * eps[k].to(dtype=dtype, device=dev) if k > 0 else mean
        if record is not None:
            record["z0_hat"][k] = z0_hat.detach()
            record["z"][k] = z.detach()
    return z

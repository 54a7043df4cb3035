"""Autoregressive rollout: per primitive, sample a latent with the composer, decode 8 frames;
the last H = 2 decoded (normalised) frames become the next history."""
from __future__ import annotations

from typing import Dict, List, Optional, Sequence

import torch

from .diffusion import Composer, RespacedSchedule, sample


@torch.no_grad()
def rollout(
    mvae,
    priors: Dict[str, torch.nn.Module],
    schedule: RespacedSchedule,
    history_norm: torch.Tensor,
    conditions: Sequence[Dict[str, torch.Tensor]],
    z_T: torch.Tensor,
    eps: torch.Tensor,
    guidance: Sequence[float] = (5.0, 2.0, 2.0),
    record: Optional[List[Dict]] = None,
    affect_steps: int = 10,
    rescale: float = 0.0,
) -> torch.Tensor:
    """history_norm [H, 69]; conditions[p] = {'text': [512], 'valence': scalar, 'arousal': scalar};
    z_T [P, latent], eps [P, K, latent] injected noise. Returns normalised frames [P, F, 69].
    `record`, if a list, receives per primitive {'z0_hat', 'z', 'latent', 'composer', 'calls'}.
    affect_steps and rescale are the composer's guidance variants (diffusion.Composer)."""
    frames = []
    history = history_norm
    H = history_norm.shape[0]
    for p, conds in enumerate(conditions):
        composer = Composer(priors, guidance, affect_steps, rescale, len(schedule.timesteps))
        composer.trace = {} if record is not None else None
        rec: Dict = {}
        latent = sample(composer, conds, history, z_T[p], eps[p], schedule, record=rec)
        out = mvae.decode(mvae.from_diffusion(latent)[None], history[None])[0]
        frames.append(out)
        if record is not None:
            rec.update(latent=latent, calls=list(composer.calls), priors=composer.trace, history=history)
            record.append(rec)
        history = out[-H:]
    return torch.stack(frames)

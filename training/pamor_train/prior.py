"""Latent diffusion prior (docs/design.md §6): a pre-norm Transformer over [c, t, h1, h2, z_t].

c = cond_in(condition) (text: Linear(512, d); valence / arousal: Linear(1, d)), or the learned
null_token when unconditional; t = time_out(SiLU(time_in(sinusoid(step)))) on the ORIGINAL step
index; h1, h2 = history_in (shared) on the normalised history frames; z_t token = latent_in(z_t).
Tokens + pos (5 x d) -> pre-norm layers -> final_norm -> latent_out(token 4) = predicted clean
latent in the scaled (diffusion) space.
"""
from __future__ import annotations

import math
from typing import Dict, List, Optional

import torch
import torch.nn.functional as F
from torch import nn

from .config import PriorConfig
from .transformer import make_layers, run_layers


def timestep_embedding(steps: torch.Tensor, dim: int) -> torch.Tensor:
    """Sinusoidal embedding: freq_i = exp(-ln(10000) i / half), [cos(t freq), sin(t freq)].

    Computed in float64 (exact for integer steps), the caller casts to the model dtype.
    """
    half = dim // 2
    i = torch.arange(half, dtype=torch.float64, device=steps.device)
    freqs = torch.exp(-math.log(10000.0) * i / half)
    args = steps.to(torch.float64)[:, None] * freqs[None]
    return torch.cat([torch.cos(args), torch.sin(args)], dim=-1)


class LatentPrior(nn.Module):
    def __init__(self, cfg: PriorConfig):
        super().__init__()
        self.cfg = cfg
        d = cfg.d_model
        self.cond_in = nn.Linear(cfg.cond_dim, d)
        self.null_token = nn.Parameter(torch.randn(d) * 0.02)
        self.time_in = nn.Linear(d, d)
        self.time_out = nn.Linear(d, d)
        self.history_in = nn.Linear(cfg.features, d)
        self.latent_in = nn.Linear(cfg.latent, d)
        self.pos = nn.Parameter(torch.randn(3 + cfg.history, d) * 0.02)
        self.layers = make_layers(d, cfg.heads, cfg.ff, cfg.layers, cfg.dropout, norm_first=True)
        self.final_norm = nn.LayerNorm(d, eps=1e-5)
        self.latent_out = nn.Linear(d, cfg.latent)

    def forward(
        self,
        cond: Optional[torch.Tensor],
        step: torch.Tensor,
        history: torch.Tensor,
        z_t: torch.Tensor,
        uncond: Optional[torch.Tensor] = None,
        trace: Optional[Dict[str, torch.Tensor]] = None,
    ) -> torch.Tensor:
        """cond [B, cond_dim] (None = all unconditional), step [B] original indices 0..T-1,
        history [B, H, 69] normalised, z_t [B, latent] scaled, uncond [B] bool (True = use null token).
        Returns the predicted clean latent [B, latent] (scaled space)."""
        b, d = z_t.shape[0], self.pos.shape[1]
        dtype = z_t.dtype
        null = self.null_token.expand(b, d)
        if cond is None:
            c = null
        else:
            c = self.cond_in(cond.to(dtype).reshape(b, -1))
            if uncond is not None:
                c = torch.where(uncond.reshape(b, 1), null, c)
        t = self.time_out(F.silu(self.time_in(timestep_embedding(step.to(z_t.device), d).to(dtype))))
        tokens = torch.cat(
            [c[:, None], t[:, None], self.history_in(history), self.latent_in(z_t)[:, None]], dim=1
        ) + self.pos
        layer_outs: Optional[List[torch.Tensor]] = [] if trace is not None else None
        out = run_layers(self.layers, tokens, layer_outs)
        out = self.final_norm(out)
        if trace is not None:
            trace["tokens"] = tokens.detach()
            for i, x in enumerate(layer_outs):
                trace[f"layer{i}"] = x
            trace["final_norm"] = out.detach()
        return self.latent_out(out[:, -1])

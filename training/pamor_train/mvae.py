"""Transformer motion VAE (docs/design.md §6): one 128-d latent per 10-frame window.

Encoder tokens: [mu_token, logvar_token, Linear(69,d)(x_1..x_10)] + pos (12 x d), post-norm layers,
mu = mu_out(out[0]), logvar = logvar_out(out[1]).
Decoder tokens: [latent_in(z), history_in(h1), history_in(h2), queries (8 x d)] + pos (11 x d),
post-norm layers, frame_out on the last 8 tokens -> 8 normalised feature frames.
history_in is one Linear shared by both history frames (the positions tell them apart).

Buffers stored with the model: norm.mean / norm.std (feature normalisation, std floored at 1e-3),
latent_scale (diffusion runs on z / latent_scale) and the valence-arousal statistics va.*.
"""
from __future__ import annotations

from typing import Dict, List, Optional, Tuple

import torch
from torch import nn

from .config import MVAEConfig
from .transformer import make_layers, run_layers

STD_FLOOR = 1e-3
NUM_VA_CUES = 5  # s, bz, theta, speed, accel (docs/design.md §5)


class FeatureNorm(nn.Module):
    def __init__(self, features: int):
        super().__init__()
        self.register_buffer("mean", torch.zeros(features))
        self.register_buffer("std", torch.ones(features))

    def set_stats(self, mean: torch.Tensor, std: torch.Tensor) -> None:
        self.mean.copy_(mean)
        self.std.copy_(torch.clamp(std, min=STD_FLOOR))

    def normalize(self, x: torch.Tensor) -> torch.Tensor:
        return (x - self.mean) / self.std

    def denormalize(self, x: torch.Tensor) -> torch.Tensor:
        return x * self.std + self.mean


class AffectStats(nn.Module):
    """Statistics of the closed-form valence/arousal labeller; they ship with the model."""

    def __init__(self):
        super().__init__()
        self.register_buffer("mean", torch.zeros(NUM_VA_CUES))
        self.register_buffer("std", torch.ones(NUM_VA_CUES))
        self.register_buffer("q_v", torch.tensor([-1.0, 1.0]))  # (q10, q90) of v_raw
        self.register_buffer("q_a", torch.tensor([-1.0, 1.0]))  # (q10, q90) of a_raw


class MVAEEncoder(nn.Module):
    def __init__(self, cfg: MVAEConfig):
        super().__init__()
        d = cfg.d_model
        self.frame_in = nn.Linear(cfg.features, d)
        self.mu_token = nn.Parameter(torch.randn(d) * 0.02)
        self.logvar_token = nn.Parameter(torch.randn(d) * 0.02)
        self.pos = nn.Parameter(torch.randn(2 + cfg.history + cfg.future, d) * 0.02)
        self.layers = make_layers(d, cfg.heads, cfg.ff, cfg.layers, cfg.dropout, norm_first=False)
        self.mu_out = nn.Linear(d, cfg.latent)
        self.logvar_out = nn.Linear(d, cfg.latent)

    def forward(self, x: torch.Tensor, trace: Optional[Dict[str, torch.Tensor]] = None) -> Tuple[torch.Tensor, torch.Tensor]:
        """x: [B, H+F, 69] normalised frames -> (mu, logvar), each [B, latent]."""
        b, d = x.shape[0], self.pos.shape[1]
        special = torch.stack([self.mu_token, self.logvar_token]).expand(b, 2, d)
        tokens = torch.cat([special, self.frame_in(x)], dim=1) + self.pos
        layer_outs: Optional[List[torch.Tensor]] = [] if trace is not None else None
        out = run_layers(self.layers, tokens, layer_outs)
        if trace is not None:
            trace["tokens"] = tokens.detach()
            for i, t in enumerate(layer_outs):
                trace[f"layer{i}"] = t
        return self.mu_out(out[:, 0]), self.logvar_out(out[:, 1])


class MVAEDecoder(nn.Module):
    def __init__(self, cfg: MVAEConfig):
        super().__init__()
        d = cfg.d_model
        self.latent_in = nn.Linear(cfg.latent, d)
        self.history_in = nn.Linear(cfg.features, d)
        self.queries = nn.Parameter(torch.randn(cfg.future, d) * 0.02)
        self.pos = nn.Parameter(torch.randn(1 + cfg.history + cfg.future, d) * 0.02)
        self.layers = make_layers(d, cfg.heads, cfg.ff, cfg.layers, cfg.dropout, norm_first=False)
        self.frame_out = nn.Linear(d, cfg.features)
        self.future = cfg.future

    def forward(self, z: torch.Tensor, history: torch.Tensor, trace: Optional[Dict[str, torch.Tensor]] = None) -> torch.Tensor:
        """z: [B, latent] (unscaled), history: [B, H, 69] normalised -> [B, F, 69] normalised."""
        b = z.shape[0]
        tokens = torch.cat(
            [self.latent_in(z)[:, None], self.history_in(history), self.queries.expand(b, -1, -1)], dim=1
        ) + self.pos
        layer_outs: Optional[List[torch.Tensor]] = [] if trace is not None else None
        out = run_layers(self.layers, tokens, layer_outs)
        if trace is not None:
            trace["tokens"] = tokens.detach()
            for i, t in enumerate(layer_outs):
                trace[f"layer{i}"] = t
        return self.frame_out(out[:, -self.future:])


class MotionVAE(nn.Module):
    def __init__(self, cfg: MVAEConfig):
        super().__init__()
        self.cfg = cfg
        self.encoder = MVAEEncoder(cfg)
        self.decoder = MVAEDecoder(cfg)
        self.norm = FeatureNorm(cfg.features)
        self.va = AffectStats()
        self.register_buffer("latent_scale", torch.ones(1))

    def encode(self, x_norm: torch.Tensor) -> Tuple[torch.Tensor, torch.Tensor]:
        return self.encoder(x_norm)

    def decode(self, z: torch.Tensor, history_norm: torch.Tensor) -> torch.Tensor:
        return self.decoder(z, history_norm)

    def forward(self, x_norm: torch.Tensor, sample: bool = True):
        """Training pass: window [B, H+F, 69] -> (reconstructed future [B, F, 69], mu, logvar)."""
        mu, logvar = self.encode(x_norm)
        z = mu + torch.randn_like(mu) * torch.exp(0.5 * logvar) if sample else mu
        return self.decode(z, x_norm[:, : self.cfg.history]), mu, logvar

    # Diffusion space: the priors see z / latent_scale.
    def to_diffusion(self, z: torch.Tensor) -> torch.Tensor:
        return z / self.latent_scale

    def from_diffusion(self, z_scaled: torch.Tensor) -> torch.Tensor:
        return z_scaled * self.latent_scale

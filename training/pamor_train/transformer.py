"""The Transformer layer stack shared by the MVAE and the priors.

Plain torch.nn.TransformerEncoderLayer (GELU exact erf, batch_first, LayerNorm eps 1e-5) so the
state-dict names are torch's own (`layers.N.self_attn.in_proj_weight`, ...); `run_layers` only adds
optional per-layer tracing for golden vectors.
"""
from __future__ import annotations

from typing import List, Optional

import torch
from torch import nn


def make_layers(d_model: int, heads: int, ff: int, count: int, dropout: float, norm_first: bool) -> nn.ModuleList:
    return nn.ModuleList(
        nn.TransformerEncoderLayer(
            d_model, heads, ff, dropout=dropout, activation="gelu", batch_first=True,
            norm_first=norm_first, layer_norm_eps=1e-5,
        )
        for _ in range(count)
    )


def run_layers(layers: nn.ModuleList, x: torch.Tensor, trace: Optional[List[torch.Tensor]] = None) -> torch.Tensor:
    for layer in layers:
        x = layer(x)
        if trace is not None:
            trace.append(x.detach())
    return x

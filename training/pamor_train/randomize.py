"""Deterministic random initialisation for parity tests and golden vectors.

Every parameter gets its own independent random values, LayerNorm weights and all biases
included (not torch's defaults of 1 and 0), so a C++ loader that reads the wrong tensor,
swaps two layers or transposes a matrix produces a visibly different result.
"""
from __future__ import annotations

import math

import torch
from torch import nn


def _layer_norm_params(module: nn.Module) -> set:
    ids = set()
    for m in module.modules():
        if isinstance(m, nn.LayerNorm):
            ids.update(id(p) for p in m.parameters(recurse=False))
    return ids


@torch.no_grad()
def randomize_(module: nn.Module, seed: int) -> nn.Module:
    """Fills every parameter of `module` from a CPU generator seeded with `seed` (device-agnostic).

    Scales keep activations O(1): matrices ~ N(0, 1/fan_in), biases ~ N(0, 0.1^2),
    LayerNorm weights ~ 1 + N(0, 0.1^2), learned tokens/positions/embeddings ~ N(0, 0.5^2).
    """
    gen = torch.Generator(device="cpu").manual_seed(int(seed))
    norm_ids = _layer_norm_params(module)
    for name, p in module.named_parameters():
        shape = tuple(p.shape)
        noise = torch.randn(shape, generator=gen, dtype=torch.float64)
        leaf = name.rsplit(".", 1)[-1]
        if id(p) in norm_ids:
            values = (1.0 + 0.1 * noise) if leaf == "weight" else 0.1 * noise
        elif leaf.endswith("bias"):
            values = 0.1 * noise
        elif leaf.endswith("weight") and p.dim() == 2 and "embedding" not in name:
            values = noise / math.sqrt(shape[1])  # nn.Linear / in_proj: [out, in]
        elif name.endswith("text_projection"):
            values = noise / math.sqrt(shape[0])  # used as x @ P: [width, embed]
        else:
            values = 0.5 * noise  # tokens, positions, token embedding
        p.copy_(values.to(dtype=p.dtype, device=p.device))
    return module

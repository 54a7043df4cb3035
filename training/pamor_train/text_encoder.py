"""CLIP's text transformer (OpenAI state-dict names), the condition encoder of the text prior.

token_embedding + positional_embedding -> resblocks (pre-norm: ln_1, causal attn, ln_2,
mlp.c_fc, QuickGELU, mlp.c_proj) -> ln_final -> features at the EOT token (highest id)
@ text_projection -> L2-normalised 512-d embedding.
"""
from __future__ import annotations

from collections import OrderedDict
from typing import Dict, Optional

import torch
from torch import nn

from .config import TextEncoderConfig


class QuickGELU(nn.Module):
    def forward(self, x: torch.Tensor) -> torch.Tensor:
        return x * torch.sigmoid(1.702 * x)


class ResidualAttentionBlock(nn.Module):
    def __init__(self, width: int, heads: int):
        super().__init__()
        self.attn = nn.MultiheadAttention(width, heads, batch_first=True)
        self.ln_1 = nn.LayerNorm(width, eps=1e-5)
        self.mlp = nn.Sequential(OrderedDict([
            ("c_fc", nn.Linear(width, 4 * width)),
            ("gelu", QuickGELU()),
            ("c_proj", nn.Linear(4 * width, width)),
        ]))
        self.ln_2 = nn.LayerNorm(width, eps=1e-5)

    def forward(self, x: torch.Tensor, mask: torch.Tensor) -> torch.Tensor:
        y = self.ln_1(x)
        x = x + self.attn(y, y, y, need_weights=False, attn_mask=mask)[0]
        return x + self.mlp(self.ln_2(x))


class TextTransformer(nn.Module):
    def __init__(self, cfg: TextEncoderConfig):
        super().__init__()
        self.resblocks = nn.ModuleList(ResidualAttentionBlock(cfg.width, cfg.heads) for _ in range(cfg.layers))


class TextEncoder(nn.Module):
    def __init__(self, cfg: TextEncoderConfig):
        super().__init__()
        self.cfg = cfg
        self.token_embedding = nn.Embedding(cfg.vocab, cfg.width)
        self.positional_embedding = nn.Parameter(torch.randn(cfg.context, cfg.width) * 0.01)
        self.transformer = TextTransformer(cfg)
        self.ln_final = nn.LayerNorm(cfg.width, eps=1e-5)
        self.text_projection = nn.Parameter(torch.randn(cfg.width, cfg.embed_dim) * cfg.width ** -0.5)
        nn.init.normal_(self.token_embedding.weight, std=0.02)

    def causal_mask(self, n: int, device, dtype) -> torch.Tensor:
        return torch.full((n, n), float("-inf"), device=device, dtype=dtype).triu(1)

    def forward(self, ids: torch.Tensor, trace: Optional[Dict[str, torch.Tensor]] = None) -> torch.Tensor:
        """ids [B, context] int64 (CLIP tokenizer output) -> [B, 512] unit-norm embeddings."""
        if ids.dim() != 2 or ids.shape[1] > self.cfg.context:
            raise ValueError(f"token ids must be [B, <= {self.cfg.context}], got {list(ids.shape)}")
        n = ids.shape[1]
        x = self.token_embedding(ids) + self.positional_embedding[:n]
        if trace is not None:
            trace["tokens"] = x.detach()
        mask = self.causal_mask(n, x.device, x.dtype)
        for i, block in enumerate(self.transformer.resblocks):
            x = block(x, mask)
            if trace is not None:
                trace[f"layer{i}"] = x.detach()
        x = self.ln_final(x)
        features = x[torch.arange(x.shape[0], device=x.device), ids.argmax(dim=-1)] @ self.text_projection
        if trace is not None:
            trace["ln_final"] = x.detach()
            trace["projected"] = features.detach()
        return features / features.norm(dim=-1, keepdim=True)

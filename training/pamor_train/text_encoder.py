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
        self.token_embedding = nn.Embedding(cfg.embedding_rows or cfg.vocab, cfg.width)
        if cfg.embedding_rows:
            self.register_buffer("token_map", torch.zeros(cfg.vocab, dtype=torch.int32))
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
        rows = self.token_map[ids].long() if self.cfg.embedding_rows else ids
        x = self.token_embedding(rows) + self.positional_embedding[:n]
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


@torch.no_grad()
def compact_vocabulary(encoder: TextEncoder, keep_ids) -> TextEncoder:
    """The same encoder with an embedding table holding only `keep_ids` (plus start, end and
    padding). Every other id maps to row 0, the mean of the kept rows: a trained-on-few-prompts
    encoder has learned nothing for them anyway, and the table shrinks from 49,408 rows to a few
    hundred. Embeddings of texts made of kept ids are unchanged."""
    import dataclasses

    cfg = encoder.cfg
    old_rows = encoder.token_map.long() if cfg.embedding_rows else torch.arange(cfg.vocab)
    keep = sorted(set(int(i) for i in keep_ids) | {0, cfg.vocab - 2, cfg.vocab - 1})
    table = encoder.token_embedding.weight[old_rows[torch.tensor(keep)]]
    new_cfg = dataclasses.replace(cfg, embedding_rows=len(keep) + 1)
    out = TextEncoder(new_cfg).to(table.dtype)
    state = {k: v for k, v in encoder.state_dict().items() if k not in ("token_embedding.weight", "token_map")}
    out.load_state_dict(state, strict=False)
    out.token_embedding.weight.copy_(torch.cat([table.mean(0, keepdim=True), table]))
    out.token_map.zero_()
    out.token_map[torch.tensor(keep)] = torch.arange(1, len(keep) + 1, dtype=torch.int32)
    return out

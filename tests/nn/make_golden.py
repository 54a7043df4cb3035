#!/usr/bin/python3
"""Writes the golden files for tests/nn from PyTorch's own modules (the independent reference).

Run from anywhere with Debian's torch:   /usr/bin/python3 tests/nn/make_golden.py
Output: tests/nn/data/*.safetensors (committed; a few hundred KB in all). Every parameter is
re-drawn at random (LayerNorm weights and biases included) so that no identity or zero hides a bug.
Each file holds the module's parameters under their torch state-dict names, the input ("input")
and torch's outputs; the C++ tests load them with pamor's safetensors loader.
Re-running reproduces the inputs and parameters bit for bit; torch's outputs may move by an ulp
(its CPU kernels choose code paths by memory alignment), far inside the tests' 1e-5.
"""
from __future__ import annotations

import math
import os
import sys

import torch
from torch import nn
import torch.nn.functional as F

HERE = os.path.dirname(os.path.abspath(__file__))
sys.path.insert(0, os.path.join(HERE, "..", "..", "training"))
from pamor_train import safetensors_io  # noqa: E402  (numpy-only writer)

DATA = os.path.join(HERE, "data")
META = {"format": "pamor", "format_version": "1", "component": "golden", "producer": "tests/nn/make_golden.py"}


def randomize(module: nn.Module) -> None:
    """Every parameter drawn afresh: weights ~ N(0, 1/fan_in), LayerNorm weight 1 + N(0, 0.3^2)."""
    with torch.no_grad():
        for name, p in module.named_parameters():
            if isinstance(module.get_submodule(name.rsplit(".", 1)[0]) if "." in name else module, nn.LayerNorm):
                base = 1.0 if name.endswith("weight") else 0.0
                p.copy_(base + 0.3 * torch.randn_like(p))
            elif p.dim() >= 2:
                p.copy_(torch.randn_like(p) / math.sqrt(p.shape[-1]))
            else:
                p.copy_(0.5 * torch.randn_like(p))


def state(prefix: str, module: nn.Module) -> dict:
    return {f"{prefix}.{k}": v.detach().clone() for k, v in module.state_dict().items()}


def save(name: str, tensors: dict, **meta: str) -> None:
    tensors = {k: (v.detach().contiguous() if isinstance(v, torch.Tensor) else v) for k, v in tensors.items()}
    safetensors_io.save(os.path.join(DATA, name), tensors, {**META, **meta})


def bf16_round(w: torch.Tensor) -> torch.Tensor:
    return w.to(torch.bfloat16)


def int8_quantize(w: torch.Tensor):
    """Symmetric per-row: scale = max|w| / 127, q = round(w / scale)."""
    scale = w.abs().amax(dim=1).clamp_min(1e-12) / 127.0
    q = torch.round(w / scale[:, None]).clamp(-127, 127).to(torch.int8)
    return q, scale.to(torch.float32)


def linear_cases() -> None:
    # (in, out, rows): a feature-sized input with a scalar tail, an input that is not a whole number
    # of int8 chunks at 11 rows (one full row block plus one row), and the scalar condition Linear(1, d).
    tensors = {}
    for tag, (n_in, n_out, rows) in {"a": (69, 40, 10), "b": (160, 24, 11), "c": (1, 16, 2)}.items():
        lin = nn.Linear(n_in, n_out)
        randomize(lin)
        x = torch.randn(rows, n_in)
        tensors.update(state(tag, lin))
        tensors[f"{tag}.input"] = x
        tensors[f"{tag}.output"] = lin(x)
        tensors[f"{tag}.bf16.weight"] = bf16_round(lin.weight)
        q, s = int8_quantize(lin.weight)
        tensors[f"{tag}.i8.weight"] = q
        tensors[f"{tag}.i8.weight_scale"] = s
    save("linear.safetensors", tensors)


def elementwise_cases() -> None:
    x = torch.linspace(-9.0, 9.0, 1001)
    x = torch.cat([x, torch.randn(200) * 3])
    save("activations.safetensors", {
        "input": x,
        "gelu": F.gelu(x),                       # exact erf
        "quick_gelu": x * torch.sigmoid(1.702 * x),
        "silu": F.silu(x),
    })
    norm = nn.LayerNorm(48, eps=1e-5)
    randomize(norm)
    x = torch.randn(6, 48) * 2.0 + 3.0  # a large mean: catches one-pass variance cancellation
    save("layer_norm.safetensors", {**state("norm", norm), "input": x, "output": norm(x)})


def attention_cases() -> None:
    d, heads, batch, tokens = 32, 4, 2, 5
    mha = nn.MultiheadAttention(d, heads, dropout=0.0, batch_first=True)
    randomize(mha)
    mha.eval()
    x = torch.randn(batch, tokens, d)
    causal = torch.full((tokens, tokens), float("-inf")).triu(1)
    out, _ = mha(x, x, x, need_weights=False)
    out_causal, _ = mha(x, x, x, attn_mask=causal, need_weights=False)
    save("attention.safetensors", {**state("attn", mha), "input": x, "output": out, "output_causal": out_causal},
         config=f'{{"width":{d},"heads":{heads},"batch":{batch},"tokens":{tokens}}}')


def encoder_cases() -> None:
    d, heads, ff = 32, 4, 64
    for norm_first, tokens, name in [(False, 11, "encoder_post.safetensors"), (True, 5, "encoder_pre.safetensors")]:
        layer = nn.TransformerEncoderLayer(d, heads, ff, dropout=0.0, activation="gelu", batch_first=True,
                                           norm_first=norm_first, layer_norm_eps=1e-5)
        randomize(layer)
        layer.eval()
        x = torch.randn(2, tokens, d)
        save(name, {**state("layer", layer), "input": x, "output": layer(x)})

    # Three pre-norm layers, each with its own weights, and every intermediate result.
    layers = nn.ModuleList(nn.TransformerEncoderLayer(d, heads, ff, dropout=0.0, activation="gelu",
                                                      batch_first=True, norm_first=True) for _ in range(3))
    randomize(layers)
    layers.eval()
    x = torch.randn(2, 5, d)
    tensors = {**state("layers", layers), "input": x}
    for i, layer in enumerate(layers):
        x = layer(x)
        tensors[f"output.{i}"] = x
    save("encoder_stack.safetensors", tensors)


class QuickGELU(nn.Module):
    def forward(self, x):
        return x * torch.sigmoid(1.702 * x)


class ClipResidualBlock(nn.Module):
    """OpenAI CLIP's ResidualAttentionBlock (sequence-first, as in the checkpoints)."""

    def __init__(self, width: int, heads: int):
        super().__init__()
        self.attn = nn.MultiheadAttention(width, heads)
        self.ln_1 = nn.LayerNorm(width)
        self.mlp = nn.Sequential()
        self.mlp.add_module("c_fc", nn.Linear(width, width * 4))
        self.mlp.add_module("gelu", QuickGELU())
        self.mlp.add_module("c_proj", nn.Linear(width * 4, width))
        self.ln_2 = nn.LayerNorm(width)

    def forward(self, x, mask):
        y = self.ln_1(x)
        x = x + self.attn(y, y, y, need_weights=False, attn_mask=mask)[0]
        return x + self.mlp(self.ln_2(x))


def clip_case() -> None:
    width, heads, tokens = 32, 4, 8
    block = ClipResidualBlock(width, heads)
    randomize(block)
    block.eval()
    x = torch.randn(1, tokens, width)
    mask = torch.full((tokens, tokens), float("-inf")).triu(1)
    out = block(x.permute(1, 0, 2), mask).permute(1, 0, 2)
    save("clip_block.safetensors", {**state("block", block), "input": x, "output": out})


def timestep_case() -> None:
    d = 32
    steps = torch.tensor([0, 11, 55, 99])
    half = d // 2
    i = torch.arange(half, dtype=torch.float64)
    args = steps.to(torch.float64)[:, None] * torch.exp(-math.log(10000.0) * i / half)[None]
    emb = torch.cat([torch.cos(args), torch.sin(args)], dim=-1).to(torch.float32)
    mlp = nn.Sequential(nn.Linear(d, d), nn.SiLU(), nn.Linear(d, d))
    randomize(mlp)
    save("timestep.safetensors", {
        "steps": steps.to(torch.int64), "embedding": emb, "output": mlp(emb),
        "mlp.first.weight": mlp[0].weight, "mlp.first.bias": mlp[0].bias,
        "mlp.second.weight": mlp[2].weight, "mlp.second.bias": mlp[2].bias,
    })


def main() -> None:
    torch.set_num_threads(1)
    torch.manual_seed(20261214)
    os.makedirs(DATA, exist_ok=True)
    with torch.no_grad():
        linear_cases()
        elementwise_cases()
        attention_cases()
        encoder_cases()
        clip_case()
        timestep_case()
    total = sum(os.path.getsize(os.path.join(DATA, f)) for f in os.listdir(DATA))
    print(f"wrote {len(os.listdir(DATA))} files, {total} bytes, to {DATA}")


if __name__ == "__main__":
    main()

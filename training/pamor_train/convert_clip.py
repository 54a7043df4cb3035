"""Convert public CLIP text-tower weights into the project's text_encoder.safetensors.

docs/design.md §6: the core loads real CLIP ViT-B/32 text weights converted from their public checkpoint.
Nothing is downloaded here; the user fetches the checkpoint and runs

  /usr/bin/python3 -m pamor_train.convert_clip --in ViT-B-32.pt --out MODEL_DIR/text_encoder.safetensors

Inputs (the format is recognised from the file and its tensor names):
  * OpenAI's release: the TorchScript archive `ViT-B-32.pt` (read with torch.jit.load) or a plain
    state dict saved with torch.save (.pt / .pth). Names: token_embedding.weight,
    positional_embedding, transformer.resblocks.N.*, ln_final.*, text_projection [width, embed].
    The visual tower (visual.*) and logit_scale, input_resolution, context_length, vocab_size
    are ignored.
  * Hugging Face CLIPTextModelWithProjection / CLIPModel / CLIPTextModel (model.safetensors or
    pytorch_model.bin, or the folder holding them and config.json). Names: text_model.embeddings.*,
    text_model.encoder.layers.N.{self_attn.{q,k,v,out}_proj, layer_norm1/2, mlp.fc1/fc2},
    text_model.final_layer_norm, text_projection.weight [embed, width]. q, k, v are concatenated
    (in that order) into in_proj; text_projection.weight is transposed. vision_model.*,
    visual_projection.weight, logit_scale and text_model.embeddings.position_ids are ignored.

width, layers, context, vocab and embed_dim come from the tensor shapes; heads = width / 64 as in
CLIP (or --heads, or num_attention_heads from a Hugging Face config.json). A plain CLIPTextModel
has no text_projection: conversion stops with an error, because the project conditions on CLIP's
projected 512-d embedding, unless --identity-projection is given (width must be 512; the result is
the L2-normalised pooled output, which is *not* CLIP's joint text-image embedding space).
"""
from __future__ import annotations

import argparse
import json
import os
import re
import sys
import zipfile
from typing import Dict, Mapping, Optional, Tuple

import numpy as np

from . import config as C
from . import safetensors_io

OPENAI_IGNORED_PREFIXES = ("visual.",)
OPENAI_IGNORED_KEYS = ("logit_scale", "input_resolution", "context_length", "vocab_size")
HF_IGNORED_PREFIXES = ("vision_model.", "visual_projection.")
HF_IGNORED_KEYS = ("logit_scale", "text_model.embeddings.position_ids")

BLOCK_KEYS = (
    "ln_1.weight", "ln_1.bias",
    "attn.in_proj_weight", "attn.in_proj_bias", "attn.out_proj.weight", "attn.out_proj.bias",
    "ln_2.weight", "ln_2.bias",
    "mlp.c_fc.weight", "mlp.c_fc.bias", "mlp.c_proj.weight", "mlp.c_proj.bias",
)
# Hugging Face layer tensor -> OpenAI resblock tensor (q/k/v handled separately).
HF_BLOCK_MAP = {
    "layer_norm1.weight": "ln_1.weight", "layer_norm1.bias": "ln_1.bias",
    "self_attn.out_proj.weight": "attn.out_proj.weight", "self_attn.out_proj.bias": "attn.out_proj.bias",
    "layer_norm2.weight": "ln_2.weight", "layer_norm2.bias": "ln_2.bias",
    "mlp.fc1.weight": "mlp.c_fc.weight", "mlp.fc1.bias": "mlp.c_fc.bias",
    "mlp.fc2.weight": "mlp.c_proj.weight", "mlp.fc2.bias": "mlp.c_proj.bias",
}
HF_QKV = ("q_proj", "k_proj", "v_proj")
HF_TOP_MAP = {
    "text_model.embeddings.token_embedding.weight": "token_embedding.weight",
    "text_model.embeddings.position_embedding.weight": "positional_embedding",
    "text_model.final_layer_norm.weight": "ln_final.weight",
    "text_model.final_layer_norm.bias": "ln_final.bias",
}


class ConversionError(ValueError):
    """The input is not a usable CLIP text tower; the message says why."""


# --------------------------------------------------------------------------- reading inputs

def _to_numpy(name: str, value) -> np.ndarray:
    if isinstance(value, np.ndarray):
        return value
    import torch

    if not isinstance(value, torch.Tensor):
        raise ConversionError(f"'{name}' is a {type(value).__name__}, not a tensor")
    t = value.detach().cpu()
    if t.dtype == torch.bfloat16:
        t = t.float()
    return t.contiguous().numpy()


def _is_torchscript(path: str) -> bool:
    if not zipfile.is_zipfile(path):
        return False
    with zipfile.ZipFile(path) as z:
        names = z.namelist()
    # A TorchScript archive carries its code and constants next to the pickled data.
    return any(n.endswith("/constants.pkl") for n in names) or any("/code/" in n for n in names)


def _read_safetensors(path: str, keep) -> Dict[str, Optional[np.ndarray]]:
    """Reads only the tensors whose name passes `keep` (a full CLIPModel file holds the vision tower
    too; those map to None), bf16 widened to float32."""
    return safetensors_io.load(path, keep=keep, bf16_as_f32=True)[0]


def _keep_text(name: str) -> bool:
    return not (name.startswith(OPENAI_IGNORED_PREFIXES + HF_IGNORED_PREFIXES)
                or name in OPENAI_IGNORED_KEYS + HF_IGNORED_KEYS)


def read_checkpoint(path: str, allow_pickle: bool = False) -> Tuple[Dict[str, Optional[np.ndarray]], Optional[dict], str]:
    """-> (name -> array (None for ignored tensors of a safetensors file), HF config or None, description).

    `path` may be a file or a Hugging Face model folder (model.safetensors / pytorch_model.bin
    and config.json)."""
    hf_config = None
    if os.path.isdir(path):
        cfg_path = os.path.join(path, "config.json")
        if os.path.isfile(cfg_path):
            try:
                with open(cfg_path) as f:
                    hf_config = json.load(f)
            except (OSError, json.JSONDecodeError) as e:
                raise ConversionError(f"{cfg_path}: cannot read ({e})") from None
            if not isinstance(hf_config, dict):
                raise ConversionError(f"{cfg_path}: not a JSON object")
        for name in ("model.safetensors", "pytorch_model.bin"):
            if os.path.isfile(os.path.join(path, name)):
                path = os.path.join(path, name)
                break
        else:
            raise ConversionError(f"{path}: folder holds neither model.safetensors nor pytorch_model.bin")
    else:
        cfg_path = os.path.join(os.path.dirname(os.path.abspath(path)), "config.json")
        if os.path.isfile(cfg_path):
            try:
                with open(cfg_path) as f:
                    cand = json.load(f)
                if isinstance(cand, dict) and ("text_config" in cand or "hidden_act" in cand):
                    hf_config = cand
            except (OSError, json.JSONDecodeError):
                pass
    if not os.path.isfile(path):
        raise ConversionError(f"{path}: no such file")

    with open(path, "rb") as f:
        head = f.read(8)
    if path.endswith(".safetensors") or (len(head) == 8 and not zipfile.is_zipfile(path)
                                         and head[:1] != b"\x80"):
        try:
            return _read_safetensors(path, _keep_text), hf_config, f"safetensors {os.path.basename(path)}"
        except safetensors_io.SafetensorsError as e:
            if path.endswith(".safetensors"):
                raise ConversionError(str(e)) from None
            raise ConversionError(f"{path}: not a TorchScript archive, torch.save file or safetensors file "
                                  f"({e})") from None

    import torch

    if _is_torchscript(path):
        try:
            obj = torch.jit.load(path, map_location="cpu").state_dict()
        except Exception as e:  # noqa: BLE001 - torch.jit raises RuntimeError and others
            raise ConversionError(f"{path}: torch.jit.load failed: {e}") from None
        kind = f"TorchScript archive {os.path.basename(path)}"
    else:
        try:
            obj = torch.load(path, map_location="cpu", weights_only=not allow_pickle)
        except Exception as e:  # noqa: BLE001 - torch raises several types for foreign pickles
            hint = "" if allow_pickle else (" (it may hold more than tensors: re-run with --allow-pickle "
                                            "only if you trust the file)")
            raise ConversionError(f"{path}: torch.load failed: {e}{hint}") from None
        kind = f"state dict {os.path.basename(path)}"
    if isinstance(obj, Mapping) and "state_dict" in obj and isinstance(obj["state_dict"], Mapping):
        obj = obj["state_dict"]
    if not isinstance(obj, Mapping):
        raise ConversionError(f"{path}: expected a state dict (name -> tensor), got {type(obj).__name__}")
    tensors = {}
    for k, v in obj.items():
        tensors[k] = _to_numpy(k, v) if _keep_text(k) else None
    return tensors, hf_config, kind


# --------------------------------------------------------------------------- mapping

def _hf_text_config(hf_config: Optional[dict]) -> Optional[dict]:
    if not hf_config:
        return None
    return hf_config.get("text_config", hf_config) if isinstance(hf_config, dict) else None


def _from_hf(tensors: Mapping[str, np.ndarray]) -> Tuple[Dict[str, np.ndarray], Dict[str, str]]:
    """HF names -> OpenAI names; returns (tensors, OpenAI name -> HF source name for messages)."""
    out: Dict[str, np.ndarray] = {}
    unexpected = []
    qkv: Dict[int, Dict[str, np.ndarray]] = {}
    layer_re = re.compile(r"text_model\.encoder\.layers\.(\d+)\.(.+)$")
    for name, arr in tensors.items():
        if name in HF_TOP_MAP:
            out[HF_TOP_MAP[name]] = arr
        elif name == "text_projection.weight":
            if arr.ndim != 2:
                raise ConversionError(f"'{name}' has shape {list(arr.shape)}, expected [embed_dim, width]")
            out["text_projection"] = np.ascontiguousarray(arr.T)
        else:
            m = layer_re.match(name)
            if m is None:
                unexpected.append(name)
                continue
            i, rest = int(m.group(1)), m.group(2)
            if rest in HF_BLOCK_MAP:
                key = f"transformer.resblocks.{i}.{HF_BLOCK_MAP[rest]}"
                out[key] = arr
                continue
            parts = rest.split(".")
            if len(parts) == 3 and parts[0] == "self_attn" and parts[1] in HF_QKV and parts[2] in ("weight", "bias"):
                qkv.setdefault(i, {})[f"{parts[1]}.{parts[2]}"] = arr
            else:
                unexpected.append(name)
    if unexpected:
        raise ConversionError(f"unexpected tensors in a Hugging Face CLIP text checkpoint: {sorted(unexpected)[:8]}")
    for i, parts in sorted(qkv.items()):
        prefix = f"text_model.encoder.layers.{i}.self_attn."
        for leaf, target in (("weight", "attn.in_proj_weight"), ("bias", "attn.in_proj_bias")):
            names = [f"{p}.{leaf}" for p in HF_QKV]
            missing = [prefix + n for n in names if n not in parts]
            if missing:
                raise ConversionError(f"missing tensors {missing}")
            shapes = [parts[n].shape for n in names]
            if len(set(shapes)) != 1 or (leaf == "weight" and (len(shapes[0]) != 2 or shapes[0][0] != shapes[0][1])) \
                    or (leaf == "bias" and len(shapes[0]) != 1):
                raise ConversionError(f"{prefix}{{q,k,v}}_proj.{leaf} have shapes {[list(s) for s in shapes]}, "
                                      f"expected three equal {'[width, width]' if leaf == 'weight' else '[width]'}")
            key = f"transformer.resblocks.{i}.{target}"
            out[key] = np.concatenate([parts[n] for n in names], axis=0)
    return out


_HF_TOP_INV = {v: k for k, v in HF_TOP_MAP.items()}
_HF_BLOCK_INV = {v: k for k, v in HF_BLOCK_MAP.items()}


def hf_source_name(name: str) -> str:
    """The Hugging Face tensor(s) an OpenAI-named tensor comes from (for error messages)."""
    if name in _HF_TOP_INV:
        return _HF_TOP_INV[name]
    if name == "text_projection":
        return "text_projection.weight (transposed)"
    m = re.match(r"transformer\.resblocks\.(\d+)\.(.+)$", name)
    if m:
        prefix = f"text_model.encoder.layers.{m.group(1)}."
        if m.group(2) in _HF_BLOCK_INV:
            return prefix + _HF_BLOCK_INV[m.group(2)]
        if m.group(2).startswith("attn.in_proj_"):
            return prefix + "self_attn.{q,k,v}_proj." + m.group(2)[len("attn.in_proj_"):] + " (concatenated)"
    return name


def _validate_openai(tensors: Mapping[str, np.ndarray], src, heads: Optional[int],
                     identity_projection: bool) -> Tuple[Dict[str, np.ndarray], C.TextEncoderConfig]:
    unexpected = [k for k in tensors
                  if not (k in ("token_embedding.weight", "positional_embedding", "text_projection",
                                "ln_final.weight", "ln_final.bias") or k.startswith("transformer.resblocks."))]
    if unexpected:
        raise ConversionError(f"unexpected tensors (not part of CLIP's text tower): {sorted(unexpected)[:8]}")
    for k in ("token_embedding.weight", "positional_embedding", "ln_final.weight", "ln_final.bias"):
        if k not in tensors:
            raise ConversionError(f"missing tensor '{src(k)}'")
    tok = tensors["token_embedding.weight"]
    pos = tensors["positional_embedding"]
    if tok.ndim != 2:
        raise ConversionError(f"'{src('token_embedding.weight')}' has shape {list(tok.shape)}, expected [vocab, width]")
    vocab, width = tok.shape
    if pos.ndim != 2 or pos.shape[1] != width:
        raise ConversionError(f"'{src('positional_embedding')}' has shape {list(pos.shape)}, expected [context, {width}]")
    context = pos.shape[0]

    block_re = re.compile(r"transformer\.resblocks\.(\d+)\.(.+)$")
    blocks: Dict[int, set] = {}
    for k in tensors:
        m = block_re.match(k)
        if k.startswith("transformer.") and m is None:
            raise ConversionError(f"unexpected tensor '{src(k)}'")
        if m:
            if m.group(2) not in BLOCK_KEYS:
                raise ConversionError(f"unexpected tensor '{src(k)}' (not one of a resblock's {len(BLOCK_KEYS)} tensors)")
            blocks.setdefault(int(m.group(1)), set()).add(m.group(2))
    if not blocks:
        raise ConversionError("no transformer layers found (transformer.resblocks.N.* / text_model.encoder.layers.N.*)")
    layers = max(blocks) + 1
    for i in range(layers):
        missing = [src(f"transformer.resblocks.{i}.{n}") for n in BLOCK_KEYS if n not in blocks.get(i, ())]
        if missing:
            raise ConversionError(f"layer {i} of {layers} is incomplete: missing {missing[:6]}")

    if "text_projection" in tensors:
        if identity_projection:
            raise ConversionError("the checkpoint has a text_projection; --identity-projection is only for "
                                  "checkpoints without one")
        proj = tensors["text_projection"]
        if proj.ndim != 2 or proj.shape[0] != width:
            raise ConversionError(f"'{src('text_projection')}' has shape {list(proj.shape)}, expected "
                                  f"[{width}, embed_dim] (OpenAI) / [embed_dim, {width}] (Hugging Face)")
        embed_dim = proj.shape[1]
    else:
        if not identity_projection:
            raise ConversionError(
                "the checkpoint has no text_projection (a plain Hugging Face CLIPTextModel?): the project "
                "conditions on CLIP's projected 512-d text embedding. Convert CLIPModel / "
                "CLIPTextModelWithProjection weights (openai/clip-vit-base-patch32's model.safetensors holds "
                "it) or OpenAI's ViT-B-32.pt; --identity-projection uses the pooled output instead (width 512 only)")
        if width != C.TEXT_EMBED_DIM:
            raise ConversionError(f"--identity-projection needs width {C.TEXT_EMBED_DIM}, the checkpoint's is {width}")
        embed_dim = width
        tensors = dict(tensors)
        tensors["text_projection"] = np.eye(width, dtype=np.float32)

    if heads is None:
        if width % 64:
            raise ConversionError(f"width {width} is not a multiple of 64: pass --heads")
        heads = width // 64
    if heads <= 0 or width % heads:
        raise ConversionError(f"width {width} is not divisible by {heads} heads")
    if vocab != C.CLIP_VOCAB:
        raise ConversionError(f"vocabulary of {vocab} tokens; the project's CLIP BPE tokenizer has {C.CLIP_VOCAB}")
    if embed_dim != C.TEXT_EMBED_DIM:
        raise ConversionError(f"text embedding of {embed_dim} dims; the project's priors take {C.TEXT_EMBED_DIM} "
                              "(CLIP ViT-B/32 and ViT-B/16 have 512)")
    if context < 2:
        raise ConversionError(f"context {context} is too short")

    expected = {"token_embedding.weight": (vocab, width), "positional_embedding": (context, width),
                "ln_final.weight": (width,), "ln_final.bias": (width,), "text_projection": (width, embed_dim)}
    block_shapes = {
        "ln_1.weight": (width,), "ln_1.bias": (width,),
        "attn.in_proj_weight": (3 * width, width), "attn.in_proj_bias": (3 * width,),
        "attn.out_proj.weight": (width, width), "attn.out_proj.bias": (width,),
        "ln_2.weight": (width,), "ln_2.bias": (width,),
        "mlp.c_fc.weight": (4 * width, width), "mlp.c_fc.bias": (4 * width,),
        "mlp.c_proj.weight": (width, 4 * width), "mlp.c_proj.bias": (width,),
    }
    for i in range(layers):
        for n, s in block_shapes.items():
            expected[f"transformer.resblocks.{i}.{n}"] = s
    out: Dict[str, np.ndarray] = {}
    for k, shape in expected.items():
        arr = tensors[k]
        if tuple(arr.shape) != shape:
            raise ConversionError(f"'{src(k)}' has shape {list(arr.shape)}, expected {list(shape)} "
                                  f"(width {width}, context {context}, vocab {vocab}, embed {embed_dim})")
        if not np.issubdtype(arr.dtype, np.floating):
            raise ConversionError(f"'{src(k)}' has dtype {arr.dtype}, expected a floating-point type")
        with np.errstate(over="ignore"):
            a32 = np.ascontiguousarray(arr, dtype=np.float32)  # no copy when already float32
        if not np.isfinite(a32).all():
            bad = int((~np.isfinite(a32)).sum())
            raise ConversionError(f"'{src(k)}' has {bad} non-finite values (NaN/inf)"
                                  + (" after conversion to float32" if np.isfinite(arr).all() else ""))
        out[k] = a32
    cfg = C.TextEncoderConfig(width=width, heads=heads, layers=layers, context=context, vocab=vocab,
                              embed_dim=embed_dim)
    return out, cfg


def convert_state_dict(tensors: Mapping[str, Optional[np.ndarray]], heads: Optional[int] = None,
                       identity_projection: bool = False, hf_config: Optional[dict] = None,
                       ) -> Tuple[Dict[str, np.ndarray], C.TextEncoderConfig, str]:
    """name -> array (torch tensors accepted) in OpenAI or HF naming -> (project tensors float32,
    TextEncoderConfig, 'openai' | 'huggingface'). Ignored tensors (visual tower, logit_scale, ...)
    may be present or None. Float32 C-contiguous inputs are not copied: the result may share
    memory with `tensors` (nothing is modified in place)."""
    text = {k: v for k, v in tensors.items() if _keep_text(k)}
    text = {k: _to_numpy(k, v) for k, v in text.items()}
    if any(k.startswith("text_model.") for k in text) or "text_projection.weight" in text:
        kind = "huggingface"
        mapped, namer = _from_hf(text), hf_source_name
        tcfg = _hf_text_config(hf_config)
        if tcfg is not None:
            act = tcfg.get("hidden_act", "quick_gelu")
            if act != "quick_gelu":
                raise ConversionError(f"config.json: hidden_act {act!r}; the project's encoder uses quick_gelu "
                                      "(OpenAI's CLIP)")
            eps = float(tcfg.get("layer_norm_eps", 1e-5))
            if abs(eps - 1e-5) > 1e-12:
                raise ConversionError(f"config.json: layer_norm_eps {eps}; the project's encoder uses 1e-5")
            cfg_heads = tcfg.get("num_attention_heads")
            if cfg_heads is not None:
                if heads is not None and heads != int(cfg_heads):
                    raise ConversionError(f"--heads {heads} but config.json says num_attention_heads {cfg_heads}")
                heads = int(cfg_heads)
    elif "token_embedding.weight" in text or any(k.startswith("transformer.resblocks.") for k in text):
        kind = "openai"
        mapped, namer = text, (lambda k: k)
    else:
        sample = sorted(tensors)[:6]
        raise ConversionError(f"no CLIP text tower found (neither OpenAI nor Hugging Face names); first names: {sample}")
    out, cfg = _validate_openai(mapped, namer, heads, identity_projection)
    tcfg = _hf_text_config(hf_config) if kind == "huggingface" else None
    if tcfg is not None:
        checks = [("num_hidden_layers", tcfg, cfg.layers), ("hidden_size", tcfg, cfg.width),
                  ("max_position_embeddings", tcfg, cfg.context), ("vocab_size", tcfg, cfg.vocab)]
        # CLIPConfig keeps projection_dim at the top level, CLIPTextConfig in itself.
        checks.append(("projection_dim", hf_config if "projection_dim" in hf_config else tcfg, cfg.embed_dim))
        for key, d, value in checks:
            if key in d and int(d[key]) != value and not (key == "projection_dim" and identity_projection):
                raise ConversionError(f"config.json: {key} {d[key]} but the tensors give {value}")
    return out, cfg, kind


# --------------------------------------------------------------------------- writing / loading

def write_text_encoder(path: str, tensors: Mapping[str, np.ndarray], cfg: C.TextEncoderConfig,
                       source: str = "") -> None:
    from .export import _metadata

    meta = _metadata("text_encoder", cfg)
    if source:
        meta["source"] = source
    d = os.path.dirname(os.path.abspath(path))
    os.makedirs(d, exist_ok=True)
    safetensors_io.save(path, tensors, meta)


def load_text_encoder(path: str):
    """Reads a text_encoder.safetensors with the project's loader (export's checks) -> TextEncoder (eval)."""
    from .export import _fill, _load_component
    from .text_encoder import TextEncoder

    tensors, meta = _load_component(path, "text_encoder")
    model = TextEncoder(C.from_json(C.TextEncoderConfig, meta["config"]))
    _fill(model, tensors, path)
    return model.eval()


def output_path(out_path: str) -> str:
    """A folder (existing, or spelled with a trailing /) receives text_encoder.safetensors."""
    if os.path.isdir(out_path) or out_path.endswith(os.sep):
        return os.path.join(out_path, "text_encoder.safetensors")
    return out_path


def convert(in_path: str, out_path: str, heads: Optional[int] = None, identity_projection: bool = False,
            allow_pickle: bool = False) -> C.TextEncoderConfig:
    """Converts the checkpoint at `in_path` (file or HF folder) and writes `output_path(out_path)`."""
    out_path = output_path(out_path)
    tensors, hf_config, kind = read_checkpoint(in_path, allow_pickle=allow_pickle)
    out, cfg, naming = convert_state_dict(tensors, heads=heads, identity_projection=identity_projection,
                                          hf_config=hf_config)
    src_file = in_path
    if os.path.isdir(in_path):
        for name in ("model.safetensors", "pytorch_model.bin"):
            if os.path.isfile(os.path.join(in_path, name)):
                src_file = os.path.join(in_path, name)
                break
    source = (f"clip-{naming} {kind} sha256 {safetensors_io.sha256_file(src_file)}"
              + (" identity-projection" if identity_projection else ""))
    write_text_encoder(out_path, out, cfg, source=source)
    return cfg


def main(argv: Optional[list] = None) -> int:
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--in", dest="inp", required=True,
                    help="ViT-B-32.pt, a state dict .pt/.pth/.bin, a .safetensors file or a HF model folder")
    ap.add_argument("--out", required=True, help="output text_encoder.safetensors (or a folder)")
    ap.add_argument("--heads", type=int, default=None, help="attention heads (default: width / 64, as CLIP)")
    ap.add_argument("--identity-projection", action="store_true",
                    help="for a checkpoint without text_projection (width 512): use the pooled output")
    ap.add_argument("--allow-pickle", action="store_true",
                    help="torch.load a non-TorchScript .pt with full unpickling (only for trusted files)")
    ap.add_argument("--no-check", action="store_true", help="skip reloading the output with the project's loader")
    args = ap.parse_args(argv)
    try:
        import torch

        torch.set_num_threads(min(4, torch.get_num_threads()))
    except ImportError:
        pass
    out_path = output_path(args.out)
    try:
        cfg = convert(args.inp, out_path, heads=args.heads, identity_projection=args.identity_projection,
                      allow_pickle=args.allow_pickle)
    except ConversionError as e:
        print(f"convert_clip: error: {e}", file=sys.stderr)
        return 2
    n = cfg.vocab * cfg.width + cfg.context * cfg.width + 2 * cfg.width + cfg.width * cfg.embed_dim \
        + cfg.layers * (12 * cfg.width * cfg.width + 13 * cfg.width)
    print(f"wrote {out_path}: width {cfg.width}, heads {cfg.heads}, layers {cfg.layers}, context {cfg.context}, "
          f"vocab {cfg.vocab}, embed {cfg.embed_dim}, {n / 1e6:.2f} M parameters")
    if not args.no_check:
        import torch

        from .tokenizer import default_tokenizer

        model = load_text_encoder(out_path)
        ids = torch.from_numpy(default_tokenizer().tokenize(["a person walks happily"], context=cfg.context))
        with torch.no_grad():
            e = model(ids)[0]
        if not torch.isfinite(e).all():
            print("convert_clip: error: the converted encoder produces non-finite embeddings", file=sys.stderr)
            return 3
        print(f"check: reloaded with the project's loader; 'a person walks happily' -> "
              f"[{', '.join(f'{v:.4f}' for v in e[:4].tolist())}, ...] (norm {float(e.norm()):.6f})")
    return 0


if __name__ == "__main__":
    sys.exit(main())

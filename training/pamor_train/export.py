"""Model folder export / import (docs/design.md §8, docs/weights-format.md).

A folder holds manifest.json and one safetensors file per component:
mvae.safetensors, text_encoder.safetensors, prior_text / prior_valence / prior_arousal.safetensors.

  /usr/bin/python3 -m pamor_train.export --preset small --random-seed 7 --out /tmp/model
writes a randomly initialised model (every parameter random, statistics random too).
"""
from __future__ import annotations

import argparse
import json
import os
import shutil
import sys
from typing import Dict, Optional

import numpy as np
import torch

from . import config as C
from . import safetensors_io
from .diffusion import cosine_alphas_cumprod, respaced_timesteps
from .kinematics import JOINT_ORDER
from .mvae import MotionVAE
from .prior import LatentPrior
from .randomize import randomize_
from .text_encoder import TextEncoder

FORMAT = "pamor"
FORMAT_VERSION = "1"
FILES = {
    "mvae": "mvae.safetensors",
    "text_encoder": "text_encoder.safetensors",
    "prior_text": "prior_text.safetensors",
    "prior_valence": "prior_valence.safetensors",
    "prior_arousal": "prior_arousal.safetensors",
    "prior_joint": "prior_joint.safetensors",
}
SCHEDULE_TENSOR = "diffusion.alphas_cumprod"
# The C++ tokenizer's merges travel with every model folder (with CLIP's MIT licence), so a model
# folder is all a robot needs.
TEXT_ASSETS = os.path.normpath(os.path.join(os.path.dirname(__file__), "..", "..", "assets", "text"))
TOKENIZER_FILES = ("clip_bpe_merges.txt", "LICENSE-CLIP")


class ModelBundle(dict):
    """{'mvae': MotionVAE, 'text_encoder': TextEncoder, 'priors': {'text'|'valence'|'arousal': LatentPrior}}
    plus 'config': ModelConfig."""


def _metadata(component: str, cfg) -> Dict[str, str]:
    return {
        "format": FORMAT,
        "format_version": FORMAT_VERSION,
        "component": component,
        "config": C.to_json(cfg),
        "joint_order": ",".join(JOINT_ORDER),
        "fps": str(C.FPS),
    }


def _state(module: torch.nn.Module) -> Dict[str, np.ndarray]:
    # Floating tensors as float32; integer ones (a text encoder's token_map) as int32.
    return {k: v.detach().cpu().to(torch.float32 if v.is_floating_point() else torch.int32).numpy()
            for k, v in module.state_dict().items()}


def export_model(bundle: ModelBundle, out_dir: str, source: str = "trained", extra: Dict = None) -> Dict:
    """extra: more manifest keys (e.g. licence, attribution, training) — never the ones above."""
    cfg: C.ModelConfig = bundle["config"]
    d = cfg.diffusion
    if int(d.affect_steps) != d.affect_steps or not 1 <= d.affect_steps <= d.sample_steps or not 0.0 <= d.rescale <= 1.0:
        raise ValueError(f"export_model: guidance variants affect_steps {d.affect_steps!r} (1..{d.sample_steps}), "
                         f"rescale {d.rescale!r} ([0, 1]) out of range")
    os.makedirs(out_dir, exist_ok=True)
    abar = cosine_alphas_cumprod(cfg.diffusion.steps, cfg.diffusion.cosine_s, cfg.diffusion.max_beta)
    safetensors_io.save(os.path.join(out_dir, FILES["mvae"]), _state(bundle["mvae"]), _metadata("mvae", cfg.mvae))
    safetensors_io.save(os.path.join(out_dir, FILES["text_encoder"]), _state(bundle["text_encoder"]),
                        _metadata("text_encoder", cfg.text_encoder))
    for cond, prior in bundle["priors"].items():
        tensors = _state(prior)
        tensors[SCHEDULE_TENSOR] = abar
        safetensors_io.save(os.path.join(out_dir, FILES["prior_" + cond]), tensors, _metadata("prior", prior.cfg))
    for name in TOKENIZER_FILES:
        shutil.copyfile(os.path.join(TEXT_ASSETS, name), os.path.join(out_dir, name))
    files = {"mvae": FILES["mvae"], "text_encoder": FILES["text_encoder"],
             "priors": {c: FILES["prior_" + c] for c in C.ALL_PRIOR_CONDITIONS if c in bundle["priors"]}}
    all_files = [files["mvae"], files["text_encoder"], *files["priors"].values()]
    manifest = {
        "format": FORMAT,
        "format_version": int(FORMAT_VERSION),
        "preset": cfg.preset,
        "source": source,
        "fps": C.FPS,
        "history": cfg.mvae.history,
        "future": cfg.mvae.future,
        "features": cfg.mvae.features,
        "latent": cfg.mvae.latent,
        "joint_order": list(JOINT_ORDER),
        "tokenizer": {"type": "clip-bpe", "vocab_size": cfg.text_encoder.vocab, "context": cfg.text_encoder.context,
                      "merges": TOKENIZER_FILES[0]},
        "diffusion": {
            "schedule": "cosine",
            "cosine_s": cfg.diffusion.cosine_s,
            "max_beta": cfg.diffusion.max_beta,
            "steps": cfg.diffusion.steps,
            "sample_steps": cfg.diffusion.sample_steps,
            "timesteps": respaced_timesteps(cfg.diffusion.steps, cfg.diffusion.sample_steps).tolist(),
            "prediction": "x0",
            "variance": "fixed_small",
            "guidance": {"text": cfg.diffusion.guidance[0], "valence": cfg.diffusion.guidance[1],
                         "arousal": cfg.diffusion.guidance[2], "affect_steps": int(cfg.diffusion.affect_steps),
                         "rescale": float(cfg.diffusion.rescale)},
        },
        "components": files,
        "sha256": {name: safetensors_io.sha256_file(os.path.join(out_dir, name)) for name in all_files + [TOKENIZER_FILES[0]]},
    }
    for key, value in (extra or {}).items():
        if key in manifest:
            raise ValueError(f"export_model: extra key {key!r} would replace a format key")
        manifest[key] = value
    tmp = os.path.join(out_dir, ".manifest.json.tmp")
    with open(tmp, "w") as f:
        json.dump(manifest, f, indent=2)
        f.write("\n")
    os.replace(tmp, os.path.join(out_dir, "manifest.json"))
    return manifest


def _load_component(path: str, component: str):
    tensors, meta = safetensors_io.load(path)
    for key in ("format", "format_version", "component", "config", "joint_order", "fps"):
        if key not in meta:
            raise ValueError(f"{path}: metadata lacks '{key}'")
    if meta["format"] != FORMAT or meta["format_version"] != FORMAT_VERSION:
        raise ValueError(f"{path}: format {meta['format']!r} version {meta['format_version']!r}, "
                         f"expected {FORMAT!r} version {FORMAT_VERSION!r}")
    if meta["component"] != component:
        raise ValueError(f"{path}: component is {meta['component']!r}, expected {component!r}")
    if meta["joint_order"] != ",".join(JOINT_ORDER):
        raise ValueError(f"{path}: joint order differs from Unitree's G1 order")
    if meta["fps"] != str(C.FPS):
        raise ValueError(f"{path}: fps {meta['fps']}, expected {C.FPS}")
    return tensors, meta


def _fill(module: torch.nn.Module, tensors: Dict[str, np.ndarray], path: str) -> None:
    expected = module.state_dict()
    missing = sorted(set(expected) - set(tensors))
    extra = sorted(set(tensors) - set(expected))
    if missing or extra:
        raise ValueError(f"{path}: missing tensors {missing[:5]}, unexpected tensors {extra[:5]}")
    for name, ref in expected.items():
        if tuple(tensors[name].shape) != tuple(ref.shape):
            raise ValueError(f"{path}: tensor '{name}' has shape {list(tensors[name].shape)}, expected {list(ref.shape)}")
    module.load_state_dict({k: torch.from_numpy(np.array(v, dtype=np.float32 if expected[k].is_floating_point() else np.int32))
                            for k, v in tensors.items()})


def load_prior(path: str, condition: str, abar_ref: np.ndarray) -> LatentPrior:
    """One prior file: its component metadata, its condition and its stored schedule (which must be
    `abar_ref`, the model's) checked, its tensors filled in."""
    tensors, meta = _load_component(path, "prior")
    abar = tensors.pop(SCHEDULE_TENSOR, None)
    if abar is None or abar.dtype != np.float64 or not np.array_equal(abar, abar_ref):
        raise ValueError(f"{path}: '{SCHEDULE_TENSOR}' is missing or differs from the cosine schedule")
    cfg = C.from_json(C.PriorConfig, meta["config"])
    if cfg.condition != condition:
        raise ValueError(f"{path}: prior condition {cfg.condition!r}, manifest says {condition!r}")
    prior = LatentPrior(cfg)
    _fill(prior, tensors, path)
    return prior


def load_model(model_dir: str, device: str = "cpu", dtype: torch.dtype = torch.float32) -> ModelBundle:
    manifest_path = os.path.join(model_dir, "manifest.json")
    try:
        with open(manifest_path) as f:
            manifest = json.load(f)
    except (OSError, json.JSONDecodeError) as e:
        raise ValueError(f"{manifest_path}: cannot read the manifest ({e})") from None
    if manifest.get("format") != FORMAT or str(manifest.get("format_version")) != FORMAT_VERSION:
        raise ValueError(f"{manifest_path}: not a pamor model folder of format version {FORMAT_VERSION}")
    comps = manifest["components"]

    path = os.path.join(model_dir, comps["mvae"])
    tensors, meta = _load_component(path, "mvae")
    mvae = MotionVAE(C.from_json(C.MVAEConfig, meta["config"]))
    _fill(mvae, tensors, path)

    path = os.path.join(model_dir, comps["text_encoder"])
    tensors, meta = _load_component(path, "text_encoder")
    text = TextEncoder(C.from_json(C.TextEncoderConfig, meta["config"]))
    _fill(text, tensors, path)

    priors = {}
    guidance = manifest["diffusion"]["guidance"]
    diffusion_cfg = C.DiffusionConfig(
        steps=manifest["diffusion"]["steps"], sample_steps=manifest["diffusion"]["sample_steps"],
        cosine_s=manifest["diffusion"]["cosine_s"], max_beta=manifest["diffusion"]["max_beta"],
        guidance=tuple(guidance[c] for c in C.PRIOR_CONDITIONS),
        affect_steps=guidance.get("affect_steps", C.DiffusionConfig.affect_steps),
        rescale=guidance.get("rescale", C.DiffusionConfig.rescale))
    # The guidance variants are optional (absent: the defaults), and checked as the C++ loader does.
    steps = diffusion_cfg.affect_steps
    if isinstance(steps, bool) or not isinstance(steps, (int, float)) or steps != int(steps) \
            or not 1 <= steps <= diffusion_cfg.sample_steps:
        raise ValueError(f"{manifest_path}: diffusion.guidance.affect_steps must be a whole number in "
                         f"[1, {diffusion_cfg.sample_steps}], got {steps!r}")
    phi = diffusion_cfg.rescale
    if isinstance(phi, bool) or not isinstance(phi, (int, float)) or not 0.0 <= phi <= 1.0:
        raise ValueError(f"{manifest_path}: diffusion.guidance.rescale must be a number in [0, 1], got {phi!r}")
    diffusion_cfg.affect_steps, diffusion_cfg.rescale = int(steps), float(phi)
    abar_ref = cosine_alphas_cumprod(diffusion_cfg.steps, diffusion_cfg.cosine_s, diffusion_cfg.max_beta)
    prior_cfg = None
    for cond, name in comps["priors"].items():
        priors[cond] = load_prior(os.path.join(model_dir, name), cond, abar_ref)
        prior_cfg = priors[cond].cfg

    cfg = C.ModelConfig(preset=manifest.get("preset", "custom"), mvae=mvae.cfg,
                        prior=prior_cfg or C.preset("small").prior, text_encoder=text.cfg, diffusion=diffusion_cfg)
    bundle = ModelBundle(config=cfg, mvae=mvae, text_encoder=text, priors=priors, manifest=manifest)
    for m in [mvae, text, *priors.values()]:
        m.to(device=device, dtype=dtype).eval()
    return bundle


@torch.no_grad()
def random_model(preset: str, seed: int) -> ModelBundle:
    """Every parameter random (randomize_), and random but valid statistics."""
    cfg = C.preset(preset)
    mvae = randomize_(MotionVAE(cfg.mvae), seed)
    text = randomize_(TextEncoder(cfg.text_encoder), seed + 1)
    priors = {c: randomize_(LatentPrior(cfg.prior_config(c)), seed + 2 + i) for i, c in enumerate(C.PRIOR_CONDITIONS)}
    gen = torch.Generator().manual_seed(seed + 100)
    u = lambda n, lo, hi: lo + (hi - lo) * torch.rand(n, generator=gen, dtype=torch.float64)
    mvae.norm.set_stats(0.3 * torch.randn(cfg.mvae.features, generator=gen, dtype=torch.float64).float(),
                        u(cfg.mvae.features, 0.2, 2.0).float())
    mvae.latent_scale.copy_(u(1, 0.5, 1.5).float())
    mvae.va.mean.copy_(torch.randn(5, generator=gen, dtype=torch.float64).float())
    mvae.va.std.copy_(u(5, 0.1, 1.0).float())
    mvae.va.q_v.copy_(torch.sort(torch.randn(2, generator=gen, dtype=torch.float64))[0].float())
    mvae.va.q_a.copy_(torch.sort(torch.randn(2, generator=gen, dtype=torch.float64))[0].float())
    for m in [mvae, text, *priors.values()]:
        m.eval()
    return ModelBundle(config=cfg, mvae=mvae, text_encoder=text, priors=priors)


def main(argv: Optional[list] = None) -> int:
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--preset", default="small", choices=C.PRESETS)
    ap.add_argument("--random-seed", type=int, required=True, help="write a randomly initialised model")
    ap.add_argument("--out", required=True, help="model folder to write")
    args = ap.parse_args(argv)
    torch.set_num_threads(1)
    bundle = random_model(args.preset, args.random_seed)
    manifest = export_model(bundle, args.out, source=f"random-init seed {args.random_seed}")
    total = sum(os.path.getsize(os.path.join(args.out, n)) for n in manifest["sha256"])
    print(f"wrote {args.out}: preset {args.preset}, {total / 1e6:.1f} MB")
    return 0


if __name__ == "__main__":
    sys.exit(main())

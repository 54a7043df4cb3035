#!/usr/bin/env python3
"""Exports the project's priors and MVAE decoder (random weights) to ONNX for ort_baseline.js.

Writes into --out:
  prior_text.onnx, prior_valence.onnx, prior_arousal.onnx
      inputs  cond [2, cond_dim] f32, step [2] i64 (original step index), history [2, 2, 69] f32,
              z_t [2, 128] f32, uncond [2] bool  ->  z0 [2, 128] f32
      (the batch of 2 that pamor_train.diffusion.Composer feeds each prior: conditional, unconditional)
  decoder.onnx
      inputs  z [1, 128] f32 (unscaled latent), history [1, 2, 69] f32  ->  frames [1, 8, 69] f32
  meta.json
      schedule (respaced timesteps, posterior coefficients, sigma; pamor_train.diffusion.default_schedule),
      guidance, latent_scale, shapes, the conditions, and check vectors: for every model one input and
      torch's output, and one whole primitive (history, z_T, eps -> frames) from
      pamor_train.generate.rollout, so the JavaScript loop is checked end to end.

Every parameter gets its own random values (pamor_train.randomize.randomize_ with the same seeds as
torch_baseline.py), so the exporter cannot pool equal initializers; the exported file sizes are
compared with the parameter bytes and the export fails if they are more than 2 % smaller.

The export traces with autograd on (parameters require grad), which keeps nn.TransformerEncoderLayer
off its fused inference fast path (torch._transformer_encoder_layer_fwd, which has no ONNX symbolic)
so the graph is made of standard ONNX ops. Opset 14.
"""
from __future__ import annotations

import argparse
import json
import os
import sys

HERE = os.path.dirname(os.path.abspath(__file__))
REPO = os.path.dirname(os.path.dirname(HERE))
sys.path.insert(0, os.path.join(REPO, "training"))

import torch  # noqa: E402
import torch.nn.functional as F  # noqa: E402
from torch import nn  # noqa: E402

from pamor_train import config as C  # noqa: E402
from pamor_train.diffusion import default_schedule  # noqa: E402
from pamor_train.generate import rollout  # noqa: E402
from pamor_train.mvae import MotionVAE  # noqa: E402
from pamor_train.prior import LatentPrior  # noqa: E402
from pamor_train.randomize import randomize_  # noqa: E402

OPSET = 14


class PriorGraph(nn.Module):
    """The prior's forward with the composer's positional inputs (no trace dict)."""

    def __init__(self, prior: LatentPrior):
        super().__init__()
        self.prior = prior

    def forward(self, cond, step, history, z_t, uncond):
        return self.prior(cond, step, history, z_t, uncond=uncond)


def tolist(t: torch.Tensor):
    return t.detach().cpu().reshape(-1).tolist()


def export(module: nn.Module, args, names_in, names_out, path: str) -> dict:
    module.eval()
    for p in module.parameters():
        p.requires_grad_(True)  # keeps TransformerEncoderLayer off its fused fast path
    with torch.enable_grad():
        torch.onnx.export(module, args, path, opset_version=OPSET, input_names=names_in,
                          output_names=names_out, do_constant_folding=True)
    param_bytes = sum(p.numel() * 4 for p in module.parameters())
    size = os.path.getsize(path)
    if size < 0.98 * param_bytes:
        raise SystemExit(f"export_onnx: {path} is {size} bytes but the parameters take {param_bytes}: "
                         "the exporter folded weights")
    return {"file": os.path.basename(path), "bytes": size, "param_bytes": param_bytes,
            "params": sum(p.numel() for p in module.parameters())}


def main(argv=None) -> int:
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--preset", default="small", choices=["small", "paper", "tiny"])
    ap.add_argument("--seed", type=int, default=7)
    ap.add_argument("--out", required=True)
    args = ap.parse_args(argv)
    torch.set_num_threads(int(os.environ.get("OMP_NUM_THREADS", "1")))
    os.makedirs(args.out, exist_ok=True)

    cfg = C.preset(args.preset)
    guidance = cfg.diffusion.guidance
    schedule = default_schedule(cfg.diffusion)
    K = len(schedule.timesteps)
    mvae = randomize_(MotionVAE(cfg.mvae), args.seed).eval()
    priors = {c: randomize_(LatentPrior(cfg.prior_config(c)), args.seed + 2 + i).eval()
              for i, c in enumerate(C.PRIOR_CONDITIONS)}
    with torch.no_grad():
        mvae.latent_scale.fill_(0.8)

    gen = torch.Generator().manual_seed(args.seed + 1000)
    text = F.normalize(torch.randn(C.TEXT_EMBED_DIM, generator=gen), dim=0)
    conds = {"text": text, "valence": torch.tensor(0.6), "arousal": torch.tensor(-0.4)}
    history0 = torch.randn(cfg.mvae.history, cfg.mvae.features, generator=gen)

    models, checks = {}, {}
    H, Fe, L = cfg.prior.history, cfg.prior.features, cfg.prior.latent
    for c, p in priors.items():
        cond = torch.as_tensor(conds[c], dtype=torch.float32).reshape(1, -1).expand(2, -1).contiguous()
        ex = (cond, torch.tensor([int(schedule.timesteps[-1])] * 2), history0[None].expand(2, -1, -1).contiguous(),
              torch.randn(2, L, generator=gen), torch.tensor([False, True]))
        models["prior_" + c] = export(PriorGraph(p), ex, ["cond", "step", "history", "z_t", "uncond"], ["z0"],
                                      os.path.join(args.out, f"prior_{c}.onnx"))
        with torch.no_grad():
            out = p(*ex[:4], uncond=ex[4])
        checks["prior_" + c] = {"inputs": {"cond": tolist(ex[0]), "step": tolist(ex[1]), "history": tolist(ex[2]),
                                           "z_t": tolist(ex[3]), "uncond": tolist(ex[4])},
                                "output": tolist(out)}
    zex = torch.randn(1, cfg.mvae.latent, generator=gen)
    models["decoder"] = export(mvae.decoder, (zex, history0[None].clone()), ["z", "history"], ["frames"],
                               os.path.join(args.out, "decoder.onnx"))
    with torch.no_grad():
        out = mvae.decoder(zex, history0[None])
    checks["decoder"] = {"inputs": {"z": tolist(zex), "history": tolist(history0)}, "output": tolist(out)}

    # One whole primitive through the project's rollout, with injected noise.
    z_T = torch.randn(1, L, generator=gen)
    eps = torch.randn(1, K, L, generator=gen)
    frames = rollout(mvae, priors, schedule, history0, [conds], z_T, eps, guidance=guidance)
    checks["primitive"] = {"history": tolist(history0), "z_T": tolist(z_T), "eps": tolist(eps),
                           "frames": tolist(frames)}

    meta = {
        "preset": args.preset, "seed": args.seed, "opset": OPSET, "torch": torch.__version__,
        "history": H, "future": cfg.mvae.future, "features": Fe, "latent": L,
        "guidance": list(guidance), "prior_order": list(C.PRIOR_CONDITIONS),
        "latent_scale": float(mvae.latent_scale),
        "schedule": {"timesteps": [int(t) for t in schedule.timesteps],
                     "coef_x0": [float(x) for x in schedule.coef_x0],
                     "coef_xt": [float(x) for x in schedule.coef_xt],
                     "sigma": [float(x) for x in schedule.sigma]},
        "conds": {"text": tolist(text), "valence": float(conds["valence"]), "arousal": float(conds["arousal"])},
        "models": models,
        "checks": checks,
    }
    with open(os.path.join(args.out, "meta.json"), "w") as f:
        json.dump(meta, f)
    total = sum(m["bytes"] for m in models.values())
    print(f"export_onnx: {args.preset} -> {args.out}: {len(models)} models, {total / 1e6:.1f} MB "
          f"(parameters {sum(m['param_bytes'] for m in models.values()) / 1e6:.1f} MB)", file=sys.stderr)
    return 0


if __name__ == "__main__":
    sys.exit(main())

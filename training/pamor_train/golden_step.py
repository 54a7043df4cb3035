"""Golden vectors for ONE composed denoising step at a given preset (the paper preset in CI).

At paper size a whole model folder is ~600 MB; one step needs only the three priors. This writes the
three prior files (every parameter random, as export.py writes them) and one golden file with the
inputs, each prior's conditional and unconditional prediction, the composed z0_hat and the latent
after the step (the first step of a rollout, k = K-1, with injected noise), evaluated in float64.

  /usr/bin/python3 -m pamor_train.golden_step --preset paper --out-dir DIR
"""
from __future__ import annotations

import argparse
import os
import sys
import time

import numpy as np
import torch

from . import config as C
from . import safetensors_io
from .diffusion import Composer, cosine_alphas_cumprod, default_schedule
from .export import FILES, SCHEDULE_TENSOR, _metadata, _state
from .prior import LatentPrior
from .randomize import randomize_


@torch.no_grad()
def main(argv=None) -> int:
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--preset", choices=C.PRESETS, default="paper")
    ap.add_argument("--random-seed", type=int, default=11)
    ap.add_argument("--seed", type=int, default=4321, help="seed of the inputs and the injected noise")
    ap.add_argument("--out-dir", required=True)
    args = ap.parse_args(argv)
    torch.set_num_threads(1)
    t0 = time.perf_counter()
    cfg = C.preset(args.preset)
    os.makedirs(args.out_dir, exist_ok=True)
    abar = cosine_alphas_cumprod(cfg.diffusion.steps, cfg.diffusion.cosine_s, cfg.diffusion.max_beta)
    priors = {}
    for i, cond in enumerate(C.PRIOR_CONDITIONS):
        prior = randomize_(LatentPrior(cfg.prior_config(cond)), args.random_seed + i).eval()
        tensors = _state(prior)
        tensors[SCHEDULE_TENSOR] = abar
        safetensors_io.save(os.path.join(args.out_dir, FILES["prior_" + cond]), tensors, _metadata("prior", prior.cfg))
        # The golden runs the stored float32 values in float64.
        priors[cond] = prior.to(torch.float64)

    gen = torch.Generator().manual_seed(args.seed)
    randn = lambda *shape: torch.randn(*shape, generator=gen, dtype=torch.float64)
    sched = default_schedule(cfg.diffusion)
    k = len(sched.timesteps) - 1
    step = int(sched.timesteps[k])
    text = randn(C.TEXT_EMBED_DIM)
    text = text / text.norm()
    conds = {"text": text, "valence": torch.tensor(0.6, dtype=torch.float64), "arousal": torch.tensor(-0.3, dtype=torch.float64)}
    history = randn(cfg.prior.history, cfg.prior.features)
    z_t, eps = randn(cfg.prior.latent), randn(cfg.prior.latent)

    out = {"input.text_embedding": text.numpy(), "input.valence": np.array([0.6]), "input.arousal": np.array([-0.3]),
           "input.step": np.array([step], dtype=np.int64), "input.k": np.array([k], dtype=np.int64),
           "input.history": history.numpy(), "input.z_t": z_t.numpy(), "input.eps": eps.numpy(),
           "guidance": np.array(cfg.diffusion.guidance, dtype=np.float64)}
    for name, prior in priors.items():
        cond = conds[name].reshape(1, -1).expand(2, -1)
        pred = prior(cond, torch.tensor([step, step]), history[None].expand(2, -1, -1), z_t[None].expand(2, -1),
                     uncond=torch.tensor([False, True]))
        out[f"prior.{name}.output"] = pred.numpy()
    z0_hat = Composer(priors, cfg.diffusion.guidance)(conds, step, history, z_t)
    z_next = float(sched.coef_x0[k]) * z0_hat + float(sched.coef_xt[k]) * z_t + float(sched.sigma[k]) * eps
    out["z0_hat"] = z0_hat.numpy()
    out["z_next"] = z_next.numpy()
    path = os.path.join(args.out_dir, "step-golden.safetensors")
    safetensors_io.save(path, out, {"format": "pamor-golden-step", "preset": cfg.preset, "dtype": "float64"})
    print(f"wrote {path} and 3 priors ({args.preset}) in {time.perf_counter() - t0:.1f} s")
    return 0


if __name__ == "__main__":
    sys.exit(main())

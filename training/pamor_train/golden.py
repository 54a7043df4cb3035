"""Golden vectors for the C++ parity tests, as one safetensors file (float64 reference).

  /usr/bin/python3 -m pamor_train.golden --model DIR --out golden.safetensors
  /usr/bin/python3 -m pamor_train.golden --preset small --random-seed 7 --out golden.safetensors [--model-out DIR]

The network weights are the float32 values of the model folder; everything is evaluated in
float64 so the file is the exact answer for those weights (a float32 C++ run compares with a
tolerance). Step-indexed arrays are indexed by the respaced step k (row k <-> original step 11 k);
sampling runs k = 9 .. 0 and eps row 0 is drawn but never used (no noise at k = 0).
Names are listed in docs/weights-format.md ("Golden vectors").
"""
from __future__ import annotations

import argparse
import json
import sys
import time
from typing import Dict

import numpy as np
import torch

from . import config as C
from . import safetensors_io
from .diffusion import default_schedule
from .export import export_model, load_model, random_model
from .features import encode, ypr_to_quat_xyzw
from .generate import rollout
from .kinematics import keypoints
from .tokenizer import default_tokenizer

PROMPTS = ("a photo of a cat", "wave right hand", "walk forward and turn left")
PRIMITIVES = (  # (prompt index, valence, arousal): conditions change between primitives
    (1, 0.5, -0.3),
    (1, -0.8, 0.9),
    (2, 0.2, 0.0),
)
ALT_GUIDANCE = ((5.0, 0.0, 0.0), (0.0, 0.0, 2.0))  # affect priors skipped; text base at batch 1
# The composer's guidance variants (diffusion.Composer): (weights, affect_steps, rescale). Affect
# terms on the first 3 steps only; rescaling alone; both, with the unconditional text base as the
# rescaling reference (lambda_text = 0); the extremes (1 step, phi = 1).
VARIANT_GUIDANCE = (((5.0, 2.0, 2.0), 3, 0.0), ((5.0, 2.0, 2.0), 10, 0.7), ((0.0, 2.0, 2.0), 4, 0.5),
                    ((3.0, 2.0, 2.5), 1, 1.0))
VARIANT_PRIMITIVES = 2


def standing_history(mvae, history: int = 2) -> torch.Tensor:
    """Normalised features of a constructed, slightly moving stance: H + 1 frames -> H feature frames."""
    n = history + 1
    t = np.arange(n) / 20.0
    pos = np.stack([0.2 * t, 0.05 * t, 0.78 + 0.01 * t], axis=1)
    yaw, pitch, roll = 0.3 + 0.2 * t, 0.05 + 0.1 * t, -0.02 + 0.05 * t
    quat = ypr_to_quat_xyzw(torch.tensor(yaw), torch.tensor(pitch), torch.tensor(roll)).numpy()
    q = 0.2 * np.sin(0.7 * np.arange(29)[None] + 3.0 * t[:, None])
    feats = torch.from_numpy(encode(pos, quat, q, 20.0))
    return mvae.norm.normalize(feats.to(mvae.norm.mean.dtype))


def feature_motion(n: int = 12) -> np.ndarray:
    """A constructed 36-column clip: yaw crosses +-pi, the pelvis dips and rises so that the feet
    go in and out of contact, and every joint moves."""
    t = np.arange(n) / 20.0
    yaw, pitch, roll = 2.9 + 2.0 * t, 0.1 * np.sin(4 * t), -0.08 * np.cos(3 * t)
    pos = np.stack([0.3 * t, -0.1 * t, 0.793 + 0.06 * np.sin(6 * t)], axis=1)
    quat = ypr_to_quat_xyzw(torch.tensor(yaw), torch.tensor(pitch), torch.tensor(roll)).numpy()
    q = 0.05 * np.sin(0.9 * np.arange(29)[None] + 5.0 * t[:, None])
    return np.concatenate([pos, quat, q], axis=1)


def _np(x: torch.Tensor) -> np.ndarray:
    return x.detach().cpu().numpy()


@torch.no_grad()
def make_golden(bundle, seed: int = 1234) -> Dict[str, np.ndarray]:
    mvae, text, priors = bundle["mvae"], bundle["text_encoder"], bundle["priors"]
    for m in [mvae, text, *priors.values()]:
        m.to(torch.float64).eval()
    cfg = bundle["config"]
    gen = torch.Generator().manual_seed(seed)
    randn = lambda *shape: torch.randn(*shape, generator=gen, dtype=torch.float64)
    out: Dict[str, np.ndarray] = {}

    # Features and keypoints of a constructed clip (docs/design.md §3, §4), at 20 fps.
    rows = feature_motion()
    out["features.motion"] = rows
    out["features.keypoints"] = keypoints(rows[:, :3], rows[:, 3:7], rows[:, 7:])
    out["features.encoded"] = encode(rows[:, :3], rows[:, 3:7], rows[:, 7:], 20.0)

    # Text encoder.
    ids = torch.from_numpy(default_tokenizer().tokenize(PROMPTS, cfg.text_encoder.context))
    trace: Dict[str, torch.Tensor] = {}
    emb = text(ids, trace=trace)
    out["text.ids"] = _np(ids)
    out["text.embedding"] = _np(emb)
    for k, v in trace.items():
        out[f"text.trace.{k}"] = _np(v)

    # Schedule.
    sched = default_schedule(cfg.diffusion)
    out["schedule.timesteps"] = sched.timesteps
    out["schedule.coef_x0"] = sched.coef_x0
    out["schedule.coef_xt"] = sched.coef_xt
    out["schedule.sigma"] = sched.sigma

    # MVAE encoder on one 10-frame window.
    window = randn(1, cfg.mvae.history + cfg.mvae.future, cfg.mvae.features)
    trace = {}
    mu, logvar = mvae.encoder(window, trace=trace)
    out["mvae.encoder.input"] = _np(window)
    out["mvae.encoder.mu"] = _np(mu)
    out["mvae.encoder.logvar"] = _np(logvar)
    for k, v in trace.items():
        out[f"mvae.encoder.trace.{k}"] = _np(v)

    # Rollout: 3 primitives x 10 steps x 3 priors, conditions edited between primitives.
    history0 = standing_history(mvae, cfg.mvae.history)
    P, K, L = len(PRIMITIVES), len(sched.timesteps), cfg.mvae.latent
    z_T, eps = randn(P, L), randn(P, K, L)
    conditions = [{"text": emb[i], "valence": torch.tensor(v, dtype=torch.float64),
                   "arousal": torch.tensor(a, dtype=torch.float64)} for i, v, a in PRIMITIVES]
    record: list = []
    frames_norm = rollout(mvae, priors, sched, history0, conditions, z_T, eps, cfg.diffusion.guidance, record)
    out["rollout.guidance"] = np.array(cfg.diffusion.guidance, dtype=np.float64)
    out["rollout.history"] = _np(history0)
    out["rollout.prompt_index"] = np.array([p[0] for p in PRIMITIVES], dtype=np.int64)
    out["rollout.text_embedding"] = _np(torch.stack([c["text"] for c in conditions]))
    out["rollout.valence"] = np.array([p[1] for p in PRIMITIVES], dtype=np.float64)
    out["rollout.arousal"] = np.array([p[2] for p in PRIMITIVES], dtype=np.float64)
    out["rollout.z_T"] = _np(z_T)
    out["rollout.eps"] = _np(eps)
    out["rollout.z0_hat"] = _np(torch.stack([torch.stack(r["z0_hat"]) for r in record]))
    out["rollout.z"] = _np(torch.stack([torch.stack(r["z"]) for r in record]))
    out["rollout.latent"] = _np(torch.stack([r["latent"] for r in record]))
    out["rollout.frames_norm"] = _np(frames_norm)
    out["rollout.frames"] = _np(mvae.norm.denormalize(frames_norm))

    # Per-layer traces of each prior at the first evaluated step (k = K-1) of primitive 0.
    first = record[0]
    for name, tr in first["priors"].items():
        for k, v in tr.items():
            out[f"prior.{name}.trace.{k}"] = _np(v)
        s = int(sched.timesteps[-1])
        out[f"prior.{name}.input.step"] = np.array([s, s], dtype=np.int64)
        out[f"prior.{name}.input.history"] = _np(history0[None].expand(2, -1, -1))
        out[f"prior.{name}.input.z_t"] = _np(z_T[0][None].expand(2, -1))
        out[f"prior.{name}.input.uncond"] = np.array([0, 1], dtype=np.uint8)

    # Decoder trace of primitive 0's decode.
    z_dec = mvae.from_diffusion(first["latent"])[None]
    trace = {}
    dec = mvae.decoder(z_dec, history0[None], trace=trace)
    out["mvae.decoder.z"] = _np(z_dec)
    out["mvae.decoder.history"] = _np(history0[None])
    out["mvae.decoder.output"] = _np(dec)
    for k, v in trace.items():
        out[f"mvae.decoder.trace.{k}"] = _np(v)

    # One primitive under other guidance weights, same noise as primitive 0 (prior skipping).
    for j, lam in enumerate(ALT_GUIDANCE):
        rec: list = []
        fr = rollout(mvae, priors, sched, history0, conditions[:1], z_T[:1], eps[:1], lam, rec)
        out[f"alt{j}.guidance"] = np.array(lam, dtype=np.float64)
        out[f"alt{j}.z0_hat"] = _np(torch.stack(rec[0]["z0_hat"]))[None]
        out[f"alt{j}.latent"] = _np(rec[0]["latent"])[None]
        out[f"alt{j}.frames_norm"] = _np(fr)

    # The first two primitives under each guidance variant, same noise (variant{j}.*); calls[p, k]
    # is 1 where the valence prior ran at step k of primitive p.
    P2 = VARIANT_PRIMITIVES
    for j, (lam, steps, phi) in enumerate(VARIANT_GUIDANCE):
        rec = []
        fr = rollout(mvae, priors, sched, history0, conditions[:P2], z_T[:P2], eps[:P2], lam, rec,
                     affect_steps=steps, rescale=phi)
        out[f"variant{j}.guidance"] = np.array(lam, dtype=np.float64)
        out[f"variant{j}.affect_steps"] = np.array([steps], dtype=np.int64)
        out[f"variant{j}.rescale"] = np.array([phi], dtype=np.float64)
        out[f"variant{j}.z0_hat"] = _np(torch.stack([torch.stack(r["z0_hat"]) for r in rec]))
        out[f"variant{j}.latent"] = _np(torch.stack([r["latent"] for r in rec]))
        out[f"variant{j}.frames_norm"] = _np(fr)
        out[f"variant{j}.valence_calls"] = np.array([[0] * K for _ in rec], dtype=np.int64)
        for p, r in enumerate(rec):
            names = [name for name, _ in r["calls"]]
            # The calls of one step start with the text prior; k runs 9 .. 0.
            k = K
            for name in names:
                if name == "text":
                    k -= 1
                elif name == "valence":
                    out[f"variant{j}.valence_calls"][p, k] = 1
    return out


def golden_metadata(bundle, seed: int) -> Dict[str, str]:
    return {
        "format": "pamor-golden",
        "format_version": "1",
        "preset": bundle["config"].preset,
        "dtype": "float64",
        "seed": str(seed),
        "prompts": json.dumps(list(PROMPTS)),
        "step_index": "k (respaced step, original step = timesteps[k]); sampling runs k = K-1 .. 0; eps[:, 0] unused",
        "history_rule": "next history = last 2 normalised decoded frames",
    }


SELFTEST_FILE = "selftest.safetensors"
SELFTEST_KEYS = ("text.ids", "text.embedding", "rollout.")


def add_selftest(model_dir: str, seed: int = 1234) -> str:
    """Stores self-test vectors in a model folder (docs/design.md §8): the prompts' embeddings and a
    3-primitive rollout with injected noise, computed in float64 from the folder's float32 weights,
    and lists the file (with its digest) in the manifest. `pamor info --selftest` re-runs them."""
    import hashlib
    import os
    bundle = load_model(model_dir)
    tensors = {k: v for k, v in make_golden(bundle, seed).items() if k.startswith(SELFTEST_KEYS)}
    path = os.path.join(model_dir, SELFTEST_FILE)
    safetensors_io.save(path, tensors, {**golden_metadata(bundle, seed), "format": "pamor-selftest"})
    manifest_path = os.path.join(model_dir, "manifest.json")
    with open(manifest_path) as f:
        manifest = json.load(f)
    manifest["selftest"] = SELFTEST_FILE
    with open(path, "rb") as f:
        manifest["sha256"][SELFTEST_FILE] = hashlib.sha256(f.read()).hexdigest()
    tmp = manifest_path + ".partial"
    with open(tmp, "w") as f:
        json.dump(manifest, f, indent=2)
        f.write("\n")
    os.replace(tmp, manifest_path)
    return path


def check_selftest(model_dir: str, tolerance: float = 1e-9) -> float:
    """Recomputes a model folder's self-test vectors with this PyTorch from the folder's weights and
    returns the worst relative difference to the stored ones (raises when over `tolerance` or when a
    vector is missing): the stored file is then PyTorch's output for exactly these weights, so
    `pamor info --selftest` compares the C++ core with the PyTorch reference."""
    import os
    stored, meta = safetensors_io.load(os.path.join(model_dir, SELFTEST_FILE))
    bundle = load_model(model_dir)
    fresh = {k: v for k, v in make_golden(bundle, int(meta.get("seed", 1234))).items() if k.startswith(SELFTEST_KEYS)}
    if sorted(fresh) != sorted(stored):
        raise ValueError(f"{model_dir}: stored self-test vectors {sorted(stored)} differ in names from {sorted(fresh)}")
    worst = 0.0
    for k, want in stored.items():
        got = fresh[k]
        if got.shape != want.shape:
            raise ValueError(f"{model_dir}: self-test {k}: shape {got.shape}, stored {want.shape}")
        scale = max(float(np.abs(want).max()), 1e-12)
        err = float(np.abs(got.astype(np.float64) - want.astype(np.float64)).max()) / scale
        worst = max(worst, err)
        if not err <= tolerance:
            raise ValueError(f"{model_dir}: self-test {k}: relative difference {err:.3g} > {tolerance:g}")
    return worst


def main(argv=None) -> int:
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--model", help="model folder to read")
    ap.add_argument("--preset", choices=C.PRESETS, help="or: build a random model")
    ap.add_argument("--random-seed", type=int, default=7)
    ap.add_argument("--model-out", help="with --preset: also export the random model here")
    ap.add_argument("--compact-text", action="store_true",
                    help="with --preset: give the text encoder a compact vocabulary of the first two prompts' tokens "
                         "(the third prompt then has unknown words)")
    ap.add_argument("--seed", type=int, default=1234, help="seed of inputs and injected noise")
    ap.add_argument("--out", help="golden file to write")
    ap.add_argument("--selftest", action="store_true", help="with --model: store self-test vectors in the folder instead")
    ap.add_argument("--check-selftest", action="store_true",
                    help="with --model: recompute the folder's stored self-test vectors and fail if they differ")
    args = ap.parse_args(argv)
    if args.selftest or args.check_selftest:
        if not args.model:
            ap.error("--selftest and --check-selftest need --model DIR")
        torch.set_num_threads(1)
        if args.check_selftest:
            print(f"{args.model}: stored self-test vectors reproduced "
                  f"(worst relative difference {check_selftest(args.model):.3g})")
        else:
            print(f"wrote {add_selftest(args.model, args.seed)}")
        return 0
    if not args.out:
        ap.error("--out is required")
    torch.set_num_threads(1)
    t0 = time.perf_counter()
    if args.model:
        bundle = load_model(args.model)
    elif args.preset:
        bundle = random_model(args.preset, args.random_seed)
        if args.compact_text:
            from .text_encoder import compact_vocabulary
            tok = default_tokenizer()
            bundle["text_encoder"] = compact_vocabulary(bundle["text_encoder"], [i for p in PROMPTS[:2] for i in tok.encode(p)])
            bundle["config"].text_encoder = bundle["text_encoder"].cfg
        if args.model_out:
            export_model(bundle, args.model_out, source=f"random-init seed {args.random_seed}")
            bundle = load_model(args.model_out)  # golden from the exported float32 values
    else:
        ap.error("give --model DIR or --preset NAME")
    t1 = time.perf_counter()
    tensors = make_golden(bundle, args.seed)
    safetensors_io.save(args.out, tensors, golden_metadata(bundle, args.seed))
    t2 = time.perf_counter()
    print(f"wrote {args.out}: {len(tensors)} tensors; model {t1 - t0:.2f} s, golden {t2 - t1:.2f} s")
    return 0


if __name__ == "__main__":
    sys.exit(main())

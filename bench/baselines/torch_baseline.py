#!/usr/bin/env python3
"""PyTorch baseline: ms per primitive of the project's own rollout (training/pamor_train).

One primitive = 10 respaced denoising steps x 3 priors (text, valence, arousal), each prior at
batch 2 (conditional + unconditional, default guidance (5, 2, 2)), the composer and the DDPM
posterior update, then one MVAE-decoder pass -- exactly `pamor_train.generate.rollout` for one
primitive (Composer, diffusion.sample, mvae.decode). The text embedding is a fixed random 512-d
vector (the text encoder runs once per prompt, not per primitive, so it is not timed).

Weights are random (`pamor_train.randomize.randomize_`: every parameter its own values, so no
two layers are equal and nothing can be pooled or folded).

Variants:
  eager      rollout() as written (@torch.no_grad; torch's fused encoder-layer fast path applies)
  inference  the same inside torch.inference_mode()
  trace      priors and decoder through torch.jit.trace, run inside inference_mode
  bf16       eager with the modules and latents in bfloat16 (oneDNN, not BLAS), inference_mode

Threads: --threads N sets OMP_NUM_THREADS / OPENBLAS_NUM_THREADS / MKL_NUM_THREADS before torch is
imported, and torch.set_num_threads(N), torch.set_num_interop_threads(1).
BLAS: --blas openblas (default: Debian's libopenblas0-openmp, which shares torch's libgomp),
openblas-pthread, reference (netlib libblas3, what `apt-get install python3-torch` alone gives) or
system (whatever the libblas.so.3 alternative points to). The script re-executes itself with
LD_LIBRARY_PATH set and checks /proc/self/maps for the library actually loaded.
--openblas-coretype auto (default) removes OPENBLAS_CORETYPE from the environment so OpenBLAS picks
its kernels for the CPU as it would for a user (the project's sandboxes export
OPENBLAS_CORETYPE=Haswell, i.e. AVX2 kernels); `env` keeps the variable, a name forces that core.

Prints one JSON object per variant (one line each), or one JSON list with --json.
"""
from __future__ import annotations

import argparse
import json
import os
import statistics
import sys
import time

HERE = os.path.dirname(os.path.abspath(__file__))
REPO = os.path.dirname(os.path.dirname(HERE))
TRAINING = os.path.join(REPO, "training")

LIBDIR = "/usr/lib/x86_64-linux-gnu"
BLAS_DIRS = {
    "openblas": os.path.join(LIBDIR, "openblas-openmp"),
    "openblas-pthread": os.path.join(LIBDIR, "openblas-pthread"),
    "reference": os.path.join(LIBDIR, "blas"),
}
BLAS_PACKAGES = {"openblas": "libopenblas0-openmp", "openblas-pthread": "libopenblas0-pthread",
                 "reference": "libblas3"}
VARIANTS = ("eager", "inference", "trace", "bf16")
MOTION_MS = 400.0  # one primitive = 8 frames at 20 fps


def parse_args(argv=None):
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--preset", default="small", choices=["small", "paper", "tiny"])
    ap.add_argument("--threads", type=int, default=1)
    ap.add_argument("--reps", type=int, default=20, help="timed primitives per variant")
    ap.add_argument("--warmup", type=int, default=3, help="untimed primitives per variant first")
    ap.add_argument("--variants", default="eager,inference,trace",
                    help=f"comma-separated, from {','.join(VARIANTS)} (or 'all')")
    ap.add_argument("--blas", default="openblas", choices=["openblas", "openblas-pthread", "reference", "system"])
    ap.add_argument("--openblas-coretype", default="auto",
                    help="auto: OpenBLAS detects the CPU (OPENBLAS_CORETYPE removed from the environment); "
                         "env: keep the environment's OPENBLAS_CORETYPE; or a core name (Haswell, SkylakeX, ...)")
    ap.add_argument("--seed", type=int, default=7)
    ap.add_argument("--json", action="store_true", help="print one JSON list instead of one object per line")
    args = ap.parse_args(argv)
    args.variants = list(VARIANTS) if args.variants == "all" else [v.strip() for v in args.variants.split(",") if v.strip()]
    bad = [v for v in args.variants if v not in VARIANTS]
    if bad:
        ap.error(f"unknown variant(s) {bad}; choose from {VARIANTS}")
    if args.threads < 1 or args.reps < 1 or args.warmup < 0:
        ap.error("--threads and --reps must be >= 1, --warmup >= 0")
    return args


def fail(msg: str, code: int = 2):
    print(f"torch_baseline: {msg}", file=sys.stderr)
    sys.exit(code)


def ensure_env(args) -> None:
    """Thread variables and LD_LIBRARY_PATH must be set before torch (and its BLAS) is loaded."""
    want = {"OMP_NUM_THREADS": str(args.threads), "OPENBLAS_NUM_THREADS": str(args.threads),
            "MKL_NUM_THREADS": str(args.threads)}
    libdir = BLAS_DIRS.get(args.blas)
    if libdir is not None:
        if not os.path.exists(os.path.join(libdir, "libblas.so.3")):
            fail(f"--blas {args.blas}: {libdir}/libblas.so.3 not found (apt-get install {BLAS_PACKAGES[args.blas]})")
        # liblapack.so.3 (which torch also links) must come from the same family, or the
        # alternatives' OpenBLAS lapack drags libopenblas in beside the reference BLAS.
        dirs = [libdir] + ([os.path.join(LIBDIR, "lapack")] if args.blas == "reference" else [])
        ld = os.environ.get("LD_LIBRARY_PATH", "")
        prefix = ":".join(dirs)
        if not (ld == prefix or ld.startswith(prefix + ":")):
            want["LD_LIBRARY_PATH"] = prefix + (":" + ld if ld else "")
    drop = []
    if args.openblas_coretype == "auto":
        drop.append("OPENBLAS_CORETYPE")
    elif args.openblas_coretype != "env":
        want["OPENBLAS_CORETYPE"] = args.openblas_coretype
    if any(os.environ.get(k) != v for k, v in want.items()) or any(k in os.environ for k in drop):
        if os.environ.get("PAMOR_BASELINE_REEXEC") == "1":
            fail("environment did not take after re-exec")
        env = dict(os.environ, **want, PAMOR_BASELINE_REEXEC="1")
        for k in drop:
            env.pop(k, None)
        os.execve(sys.executable, [sys.executable] + sys.argv, env)


def loaded_blas(expected: str) -> dict:
    """The BLAS actually mapped into this process (after torch is imported and a matmul ran)."""
    import ctypes

    paths = set()
    with open("/proc/self/maps") as f:
        for line in f:
            parts = line.split()
            if len(parts) >= 6 and ("blas" in parts[-1] or "lapack" in parts[-1]):
                paths.add(parts[-1])
    info = {"libs": sorted(paths)}
    ob = sorted(p for p in paths if "libopenblas" in p)
    if ob:
        lib = ctypes.CDLL(ob[0])
        lib.openblas_get_config.restype = ctypes.c_char_p
        parallel = {0: "sequential", 1: "pthread", 2: "openmp"}.get(lib.openblas_get_parallel(), "?")
        info["name"] = f"OpenBLAS ({parallel})"
        info["config"] = lib.openblas_get_config().decode().strip()
        info["kind"] = "openblas" if parallel == "openmp" else f"openblas-{parallel}"
    elif any("/blas/libblas.so" in p for p in paths):
        info["name"] = "reference BLAS (netlib libblas3)"
        info["kind"] = "reference"
    else:
        info["name"] = "unknown"
        info["kind"] = "unknown"
    if expected != "system" and info["kind"] != expected:
        fail(f"asked for --blas {expected} but the process loaded {info['name']}: {info['libs']}")
    return info


def cpu_model() -> str:
    try:
        with open("/proc/cpuinfo") as f:
            names = [l.split(":", 1)[1].strip() for l in f if l.startswith("model name")]
        return f"{names[0]} x{len(names)}" if names else "?"
    except OSError:
        return "?"


def summary(ms):
    return {"min": round(min(ms), 3), "median": round(statistics.median(ms), 3), "max": round(max(ms), 3)}


def main(argv=None) -> int:
    args = parse_args(argv)
    ensure_env(args)

    import contextlib
    import copy

    import torch
    import torch.nn.functional as F

    sys.path.insert(0, TRAINING)
    from pamor_train import config as C
    from pamor_train.diffusion import default_schedule
    from pamor_train.generate import rollout
    from pamor_train.mvae import MotionVAE
    from pamor_train.prior import LatentPrior
    from pamor_train.randomize import randomize_

    torch.set_num_threads(args.threads)
    try:
        torch.set_num_interop_threads(1)
    except RuntimeError:
        pass
    torch.manual_seed(args.seed)
    torch.ones(8, 8) @ torch.ones(8, 8)  # make sure the BLAS is resolved
    blas = loaded_blas(args.blas)

    cfg = C.preset(args.preset)
    guidance = cfg.diffusion.guidance
    if any(g == 0.0 for g in guidance):
        fail("the baseline times all three priors at batch 2: guidance must be non-zero")
    schedule = default_schedule(cfg.diffusion)
    K = len(schedule.timesteps)

    # Same seeds as pamor_train.export.random_model (MVAE seed, priors seed + 2 + i).
    mvae = randomize_(MotionVAE(cfg.mvae), args.seed).eval()
    priors = {c: randomize_(LatentPrior(cfg.prior_config(c)), args.seed + 2 + i).eval()
              for i, c in enumerate(C.PRIOR_CONDITIONS)}
    with torch.no_grad():
        mvae.latent_scale.fill_(0.8)
    # Guard against identical layers (the trap of copied layers): every matrix must be distinct.
    mats = [p for m in [mvae.decoder, *priors.values()] for p in m.parameters() if p.dim() == 2]
    sigs = {(tuple(p.shape), round(float(p.flatten()[:16].sum()), 6)) for p in mats}
    if len(sigs) != len(mats):
        fail("some weight matrices are identical; the baseline would read shared weights")
    n_prior = sum(p.numel() for p in priors["text"].parameters())
    n_dec = sum(p.numel() for p in mvae.decoder.parameters())

    gen = torch.Generator().manual_seed(args.seed + 1000)
    text = F.normalize(torch.randn(C.TEXT_EMBED_DIM, generator=gen), dim=0)
    conds = {"text": text, "valence": torch.tensor(0.6), "arousal": torch.tensor(-0.4)}
    history0 = torch.randn(cfg.mvae.history, cfg.mvae.features, generator=gen)

    class TracedPrior(torch.nn.Module):
        """Composer calls prior(cond, step, history, z_t, uncond=..., trace=...)."""

        def __init__(self, traced):
            super().__init__()
            self.traced = traced

        def forward(self, cond, step, history, z_t, uncond=None, trace=None):
            return self.traced(cond, step, history, z_t, uncond)

    class TracedMVAE:
        def __init__(self, mvae, decoder):
            self.mvae, self.decoder = mvae, decoder

        def decode(self, z, history):
            return self.decoder(z, history)

        def from_diffusion(self, z):
            return self.mvae.from_diffusion(z)

    def build(variant):
        """-> (mvae-like, priors, dtype, context manager factory)"""
        if variant == "eager":
            return mvae, priors, torch.float32, contextlib.nullcontext
        if variant == "inference":
            return mvae, priors, torch.float32, torch.inference_mode
        if variant == "bf16":
            bm = copy.deepcopy(mvae).to(torch.bfloat16)
            bp = {c: copy.deepcopy(p).to(torch.bfloat16) for c, p in priors.items()}
            return bm, bp, torch.bfloat16, torch.inference_mode
        # trace: the exact batch-2 inputs the composer passes
        with torch.no_grad():
            tp = {}
            for c, p in priors.items():
                ex = (torch.randn(2, p.cfg.cond_dim), torch.tensor([99, 99]),
                      torch.randn(2, cfg.prior.history, cfg.prior.features), torch.randn(2, cfg.prior.latent),
                      torch.tensor([False, True]))
                tp[c] = TracedPrior(torch.jit.trace(p, ex, check_trace=False))
                err = float((tp[c](*ex) - p(*ex)).abs().max())
                if not err < 1e-4:
                    fail(f"traced prior {c} differs from eager by {err}")
            dec = torch.jit.trace(mvae.decoder, (torch.randn(1, cfg.mvae.latent),
                                                 torch.randn(1, cfg.mvae.history, cfg.mvae.features)),
                                  check_trace=False)
        return TracedMVAE(mvae, dec), tp, torch.float32, torch.inference_mode

    results = []
    for variant in args.variants:
        m, ps, dtype, ctx = build(variant)
        noise = torch.Generator().manual_seed(args.seed + 2000)
        history = history0.to(dtype)
        wall, cpu = [], []
        for i in range(args.warmup + args.reps):
            z_T = torch.randn(1, cfg.prior.latent, generator=noise).to(dtype)
            eps = torch.randn(1, K, cfg.prior.latent, generator=noise).to(dtype)
            c0, t0 = time.process_time(), time.perf_counter()
            with ctx():
                frames = rollout(m, ps, schedule, history, [conds], z_T, eps, guidance=guidance)
            t1, c1 = time.perf_counter(), time.process_time()
            history = frames[0, -cfg.mvae.history:].clone()
            if i >= args.warmup:
                wall.append((t1 - t0) * 1e3)
                cpu.append((c1 - c0) * 1e3)
        if not bool(torch.isfinite(frames).all()):
            fail(f"variant {variant}: non-finite output")
        med = statistics.median(wall)
        results.append({
            "impl": "torch",
            "version": torch.__version__,
            "blas": blas["name"],
            "blas_config": blas.get("config", ""),
            "preset": args.preset,
            "threads": args.threads,
            "variant": variant,
            "dtype": str(dtype).replace("torch.", ""),
            "ms_per_primitive": summary(wall),
            "cpu_ms_per_primitive_median": round(statistics.median(cpu), 3),
            "rtf": round(MOTION_MS / med, 3),
            "reps": args.reps,
            "warmup": args.warmup,
            "guidance": list(guidance),
            "prior_calls_per_primitive": K * 3,
            "prior_batch": 2,
            "params": {"prior": n_prior, "decoder": n_dec},
            "env": {k: os.environ[k] for k in ("OMP_WAIT_POLICY", "GOMP_SPINCOUNT", "OPENBLAS_CORETYPE", "OPENBLAS_L2_SIZE")
                    if k in os.environ},
            "cpu": cpu_model(),
            "loadavg_1min": round(os.getloadavg()[0], 2),
            "date": time.strftime("%Y-%m-%dT%H:%M:%SZ", time.gmtime()),
        })
        if not args.json:
            print(json.dumps(results[-1]), flush=True)
        del m, ps
    if args.json:
        print(json.dumps(results))
    return 0


if __name__ == "__main__":
    sys.exit(main())

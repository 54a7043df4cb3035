"""What every training stage shares: seeds, threads, progress with rate and ETA, resumable
checkpoints (written atomically), the loss log and its PNG curve."""
import json
import math
import os
import random
import sys
import time
from typing import Dict, List, Optional

import numpy as np
import torch


def dist_info():
    """(rank, world size): (0, 1) unless running under torchrun with an initialised process group."""
    import torch.distributed as dist
    if dist.is_available() and dist.is_initialized():
        return dist.get_rank(), dist.get_world_size()
    return 0, 1


def init_distributed() -> bool:
    """Joins the process group when started by torchrun (WORLD_SIZE > 1): NCCL where each process
    has a GPU, gloo on CPU. Returns whether it did."""
    import torch.distributed as dist
    if int(os.environ.get("WORLD_SIZE", "1")) <= 1 or dist.is_initialized():
        return dist.is_initialized()
    if torch.cuda.is_available():
        torch.cuda.set_device(int(os.environ.get("LOCAL_RANK", "0")))
    dist.init_process_group("nccl" if torch.cuda.is_available() else "gloo")
    return True


def barrier() -> None:
    import torch.distributed as dist
    if dist.is_available() and dist.is_initialized():
        dist.barrier()


def setup(seed: int, threads: Optional[int]) -> torch.device:
    random.seed(seed)
    np.random.seed(seed)
    torch.manual_seed(seed)
    if threads:
        torch.set_num_threads(threads)
    if torch.cuda.is_available():
        return torch.device("cuda", int(os.environ.get("LOCAL_RANK", "0")))
    return torch.device("cpu")


class Progress:
    """A one-line progress bar on stderr: step/total, loss, steps/s, elapsed and ETA."""

    def __init__(self, total: int, what: str, start: int = 0):
        self.total, self.what, self.start = total, what, start
        self.t0 = time.time()
        self.last = 0.0

    def update(self, step: int, info: Dict[str, float], force: bool = False) -> None:
        now = time.time()
        if not force and now - self.last < 2.0 and step != self.total:
            return
        self.last = now
        el = now - self.t0
        rate = (step - self.start) / el if el > 0 else 0.0
        eta = (self.total - step) / rate if rate > 0 else float("nan")
        frac = step / self.total if self.total else 1.0
        bar = "#" * int(30 * frac) + "-" * (30 - int(30 * frac))
        vals = " ".join(f"{k} {v:.4g}" for k, v in info.items())
        end = "\r" if sys.stderr.isatty() and step != self.total else "\n"
        print(f"[{self.what}] [{bar}] {step}/{self.total} {vals} | {rate:.2f} it/s, {el / 60:.1f} min, ETA {eta / 60:.1f} min",
              end=end, file=sys.stderr, flush=True)


def rng_state() -> dict:
    """The global generators (dropout, the VAE's sampling draw from them): saved with a checkpoint so
    a resumed run continues exactly as an uninterrupted one."""
    return {"torch": torch.get_rng_state(), "cuda": torch.cuda.get_rng_state_all() if torch.cuda.is_available() else None}


def set_rng_state(state: dict) -> None:
    torch.set_rng_state(state["torch"])
    if state.get("cuda") is not None and torch.cuda.is_available():
        torch.cuda.set_rng_state_all(state["cuda"])


def save_checkpoint(path: str, state: dict) -> None:
    tmp = path + ".partial"
    torch.save(state, tmp)
    os.replace(tmp, path)


def load_checkpoint(path: str) -> Optional[dict]:
    if not os.path.exists(path):
        return None
    return torch.load(path, map_location="cpu")


def resume(path: str, modules: dict, opt, gen: torch.Generator, what: str):
    """Loads a stage's checkpoint, if there is one, into its modules (state dicts under the same
    keys), optimiser, sampling generator and the global RNGs. Returns (step, LossLog, checkpoint)."""
    ck = load_checkpoint(path)
    if ck is None:
        return 0, LossLog(), {}
    for key, module in modules.items():
        module.load_state_dict(ck[key])
    opt.load_state_dict(ck["opt"])
    gen.set_state(ck["gen"])
    set_rng_state(ck["rng"])
    print(f"[{what}] resumed at step {ck['step']}", flush=True)
    return ck["step"], LossLog(ck["log"]), ck


def checkpoint(path: str, modules: dict, opt, gen: torch.Generator, step: int, log: "LossLog", **extra) -> None:
    """Writes what `resume` reads (atomically); under torchrun only rank 0 writes."""
    if dist_info()[0] != 0:
        return
    save_checkpoint(path, {**{k: m.state_dict() for k, m in modules.items()}, "opt": opt.state_dict(), "step": step,
                           "log": log.rows, "gen": gen.get_state(), "rng": rng_state(), **extra})


class LossLog:
    """Losses per logged step, kept in the checkpoint and written as JSON lines + a PNG curve."""

    def __init__(self, rows: Optional[List[dict]] = None):
        self.rows = rows or []

    def add(self, step: int, **values: float) -> None:
        self.rows.append({"step": step, **{k: float(v) for k, v in values.items()}})

    def write(self, out_dir: str, name: str) -> None:
        if dist_info()[0] != 0:
            return
        with open(os.path.join(out_dir, f"{name}_losses.jsonl.partial"), "w", encoding="utf-8") as f:
            for r in self.rows:
                f.write(json.dumps(r) + "\n")
        os.replace(os.path.join(out_dir, f"{name}_losses.jsonl.partial"), os.path.join(out_dir, f"{name}_losses.jsonl"))
        try:
            import matplotlib
            matplotlib.use("Agg")
            import matplotlib.pyplot as plt
        except ImportError:
            return
        keys = [k for k in self.rows[0] if k != "step"] if self.rows else []
        if not keys:
            return
        fig, axes = plt.subplots(1, len(keys), figsize=(3.2 * len(keys), 2.8), squeeze=False)
        steps = [r["step"] for r in self.rows]
        for ax, k in zip(axes[0], keys):
            v = [r.get(k, math.nan) for r in self.rows]
            ax.plot(steps, v, lw=0.8)
            if all(x > 0 for x in v if not math.isnan(x)):
                ax.set_yscale("log")
            ax.set_title(k, fontsize=9)
            ax.set_xlabel("step", fontsize=8)
            ax.tick_params(labelsize=7)
        fig.suptitle(name, fontsize=10)
        fig.tight_layout()
        tmp = os.path.join(out_dir, f"{name}_losses.partial.png")
        fig.savefig(tmp, dpi=100)
        plt.close(fig)
        os.replace(tmp, os.path.join(out_dir, f"{name}_losses.png"))


def cosine_lr(step: int, total: int, base: float, warmup: int) -> float:
    if step < warmup:
        return base * (step + 1) / warmup
    p = (step - warmup) / max(1, total - warmup)
    return base * (0.1 + 0.9 * 0.5 * (1 + math.cos(math.pi * min(p, 1.0))))

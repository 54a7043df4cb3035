"""The C++ `pamor` tool, run as a subprocess: the corpus uses the project's one implementation of
retargeting, resampling, the MuJoCo check and the labeller rather than a second one in Python."""
import json
import os
import subprocess
from typing import List, Sequence

import numpy as np


class ToolError(RuntimeError):
    pass


class Pamor:
    def __init__(self, exe: str):
        if not (os.path.isfile(exe) and os.access(exe, os.X_OK)):
            raise ToolError(f"pamor tool not found at {exe} (build it: ./scripts/demo.sh or cmake --build build)")
        self.exe = exe

    def run(self, args: Sequence[str], ok=(0,), capture=True) -> subprocess.CompletedProcess:
        p = subprocess.run([self.exe, *args], stdout=subprocess.PIPE if capture else None,
                           stderr=subprocess.PIPE if capture else None, text=True)
        if p.returncode not in ok:
            raise ToolError(f"pamor {' '.join(args)}: exit {p.returncode}: {(p.stderr or '').strip()}")
        return p

    def has_command(self, name: str) -> bool:
        p = subprocess.run([self.exe, name, "--help"], stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True)
        return p.returncode == 0

    def resample(self, src: str, fps: float, fps_out: float, out: str, ground: bool) -> None:
        self.run(["resample", "--in", src, "--fps", repr(fps), "--fps-out", repr(fps_out), "--out", out]
                 + (["--ground"] if ground else []))

    def stats(self, csvs: List[str], fps: float, out: str) -> dict:
        self.run(["stats", "--fps", repr(fps), "--out", out, *csvs])
        with open(out, encoding="utf-8") as f:
            return json.load(f)

    def label(self, csv: str, fps: float, stats: str, out: str) -> np.ndarray:
        """Per-frame rows frame,s,bz,theta,speed,accel,v,a (from frame 2 on)."""
        self.run(["label", "--in", csv, "--fps", repr(fps), "--stats", stats, "--out", out])
        return np.loadtxt(out, delimiter=",", skiprows=1, ndmin=2)

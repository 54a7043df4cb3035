"""The on-disk corpus (docs/corpus.md): numpy arrays plus JSON metadata in one folder.

  manifest.json    format, version, rate, columns, joint order, counts, sizes, sources and licences,
                   split, thresholds, how it was built
  sequences.json   one record per sequence (segment or chain): split, first row in motion.npy, length,
                   action(s), text(s), style, source, licence; a chain lists its segments' frame ranges
  motion.npy       float32 [frames, 36]: every sequence's 20 Hz frames, one after another
  va.npy           float32 [frames, 2]: measured valence, arousal per frame (NaN for a sequence's
                   first 2 frames, which have no differences)
  windows.npy      int32 [windows, 2]: (sequence index, first frame in the sequence) of every window of
                   2 history + 8 future frames
  window_va.npy    float32 [windows, 2]: each window's label, the mean over its 8 future frames
  va_stats.json    the labeller's statistics (training split only), as `pamor stats` writes them
  report.json      what was dropped and why, per-check quality summaries, the per-style affect table
"""
import json
import os
import shutil
from dataclasses import dataclass
from typing import List

import numpy as np

FORMAT = "pamor-corpus"
VERSION = 1
HISTORY, FUTURE = 2, 8
WINDOW = HISTORY + FUTURE


def window_labels(va: np.ndarray, length: int):
    """Start frames and labels of every window of a sequence whose per-frame labels are va [length, 2]."""
    starts = np.arange(0, max(length - WINDOW + 1, 0), dtype=np.int64)
    if len(starts) == 0:
        return starts, np.zeros((0, 2), np.float64)
    c = np.concatenate([np.zeros((1, 2)), np.cumsum(np.nan_to_num(va[HISTORY:], nan=0.0), axis=0)])
    # frames s+2 .. s+9 are rows s .. s+7 of va[HISTORY:]
    return starts, (c[starts + FUTURE] - c[starts]) / FUTURE


@dataclass
class Corpus:
    root: str
    manifest: dict
    sequences: List[dict]
    motion: np.ndarray
    va: np.ndarray
    windows: np.ndarray
    window_va: np.ndarray
    va_stats: dict

    def sequence_motion(self, i: int) -> np.ndarray:
        s = self.sequences[i]
        return self.motion[s["row"]:s["row"] + s["frames"]]


def write(out: str, manifest: dict, sequences: List[dict], motion: np.ndarray, va: np.ndarray,
          windows: np.ndarray, window_va: np.ndarray, va_stats: dict, report: dict) -> None:
    """Writes everything into <out>.partial and renames it to <out> when complete."""
    tmp = out.rstrip("/") + ".partial"
    if os.path.exists(tmp):
        shutil.rmtree(tmp)
    os.makedirs(tmp)
    np.save(os.path.join(tmp, "motion.npy"), motion.astype(np.float32))
    np.save(os.path.join(tmp, "va.npy"), va.astype(np.float32))
    np.save(os.path.join(tmp, "windows.npy"), windows.astype(np.int32))
    np.save(os.path.join(tmp, "window_va.npy"), window_va.astype(np.float32))
    for name, obj in (("sequences.json", sequences), ("va_stats.json", va_stats), ("report.json", report)):
        with open(os.path.join(tmp, name), "w", encoding="utf-8") as f:
            json.dump(obj, f, indent=1)
    manifest = dict(manifest)
    manifest["files"] = {n: os.path.getsize(os.path.join(tmp, n)) for n in sorted(os.listdir(tmp))}
    with open(os.path.join(tmp, "manifest.json"), "w", encoding="utf-8") as f:
        json.dump(manifest, f, indent=1)
    if os.path.exists(out):
        shutil.rmtree(out)
    os.replace(tmp, out)


def load(root: str) -> Corpus:
    with open(os.path.join(root, "manifest.json"), encoding="utf-8") as f:
        manifest = json.load(f)
    if manifest.get("format") != FORMAT or manifest.get("version") != VERSION:
        raise ValueError(f"{root}: not a {FORMAT} v{VERSION} folder")
    with open(os.path.join(root, "sequences.json"), encoding="utf-8") as f:
        sequences = json.load(f)
    with open(os.path.join(root, "va_stats.json"), encoding="utf-8") as f:
        va_stats = json.load(f)
    arr = {n: np.load(os.path.join(root, n + ".npy")) for n in ("motion", "va", "windows", "window_va")}
    n = sum(s["frames"] for s in sequences)
    if arr["motion"].shape != (n, 36) or arr["va"].shape != (n, 2):
        raise ValueError(f"{root}: motion/va shapes {arr['motion'].shape}, {arr['va'].shape} disagree with sequences.json ({n} frames)")
    if arr["windows"].shape[0] != arr["window_va"].shape[0]:
        raise ValueError(f"{root}: windows and window_va differ in length")
    return Corpus(root, manifest, sequences, arr["motion"], arr["va"], arr["windows"], arr["window_va"], va_stats)

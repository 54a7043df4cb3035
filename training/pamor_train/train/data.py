"""Training windows from the corpus: 69-d features of H + F = 10 feature frames (11 motion frames),
their per-primitive valence-arousal label and action class.

Feature frame f of a sequence comes from motion frames f and f+1 (docs/design.md §4), so the feature window
starting at f covers motion frames f .. f+10 and its 8 future feature frames are motion frames
f+3 .. f+10: exactly the future frames of the corpus window starting at motion frame f+1. That
window's label (corpus window_va) is the feature window's label.
"""
from dataclasses import dataclass
from typing import List

import numpy as np
import torch

from .. import features as F
from ..config import FUTURE, HISTORY
from ..corpus import store

WINDOW = HISTORY + FUTURE


@dataclass
class Windows:
    features: torch.Tensor     # [frames, 69] float32, every sequence's feature frames one after another
    starts: torch.Tensor       # [n] int64: row in `features` of each window's first frame
    va: torch.Tensor           # [n, 2] float32 label
    action: torch.Tensor       # [n] int64 class of the window's future frames
    num_actions: int
    prompts: List[List[str]]

    def __len__(self) -> int:
        return len(self.starts)

    def batch(self, idx: torch.Tensor) -> torch.Tensor:
        """[B, 10, 69] raw features of windows idx."""
        rows = self.starts[idx][:, None] + torch.arange(WINDOW)[None]
        return self.features[rows]


def _action_of_frames(seq: dict, last_frame: int) -> int:
    """A window's class: the segment its last future frame falls in; a transition counts as the
    segment it leads to."""
    if seq["kind"] == "segment":
        return seq["action"]
    for part in seq["segments"]:
        if last_frame < part["end"]:
            return part["action"]
    return seq["segments"][-1]["action"]


def load_windows(corpus: store.Corpus, split: str) -> Windows:
    feats, starts, vas, acts = [], [], [], []
    row = 0
    label_of = {}
    for (seq_i, s), lab in zip(corpus.windows.tolist(), corpus.window_va):
        label_of[(seq_i, s)] = lab
    for i, seq in enumerate(corpus.sequences):
        if seq["split"] != split or seq["frames"] < WINDOW + 1:
            continue
        m = corpus.sequence_motion(i).astype(np.float64)
        f = F.encode(m[:, 0:3], m[:, 3:7], m[:, 7:], 20.0)           # [N-1, 69]
        for w in range(len(f) - WINDOW + 1):
            lab = label_of.get((i, w + 1))
            if lab is None or not np.all(np.isfinite(lab)):
                continue
            starts.append(row + w)
            vas.append(lab)
            acts.append(_action_of_frames(seq, w + WINDOW))
        feats.append(f)
        row += len(f)
    if not starts:
        raise ValueError(f"{corpus.root}: no {split} windows")
    actions = corpus.manifest["actions"]
    return Windows(torch.as_tensor(np.concatenate(feats), dtype=torch.float32), torch.as_tensor(starts),
                   torch.as_tensor(np.asarray(vas), dtype=torch.float32), torch.as_tensor(acts),
                   len(actions), [a["prompts"] for a in actions])


def feature_stats(w: Windows, std_floor: float = 1e-3):
    """Per-dimension mean and std over the training feature frames; tiny stds floored (constant
    dimensions such as cos roll near 1 would otherwise blow up)."""
    x = w.features.double()
    return x.mean(0).float(), x.std(0, unbiased=False).clamp_min(std_floor).float()


def balanced_weights(w: Windows, bins: int = 5, min_count: int = 50) -> torch.Tensor:
    """Sampling weights that balance the windows over (action x valence-arousal cell): the plane
    [-1, 1]^2 is cut into bins x bins cells and each window weighs 1 / (windows in its action's
    cell), so every occupied (action, cell) is drawn about equally often. Cells with fewer than
    `min_count` windows are weighted as if they held `min_count`, so that a handful of windows is
    not drawn thousands of times."""
    cell = ((w.va.clamp(-1, 1 - 1e-6) + 1) / 2 * bins).long()
    key = (w.action * bins + cell[:, 0]) * bins + cell[:, 1]
    _, inverse, counts = torch.unique(key, return_inverse=True, return_counts=True)
    return 1.0 / counts[inverse].clamp_min(min_count).double()

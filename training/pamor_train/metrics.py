"""The standard text-to-motion metrics, on embeddings from a text-motion evaluator.

The protocol is the one text-to-motion papers share (Guo et al., CVPR 2022, "Generating Diverse
and Natural 3D Human Motions from Text"; the paper PAMoR comes from reports its figures with it).
Every function takes plain arrays, so each can be checked against values worked by hand
(training/tests/test_metrics.py):

    fid(real, generated)                Frechet distance of two sets of embeddings (N x D each)
    r_precision(motion, text, k, ...)   top-k retrieval accuracy of the matching text in groups of 32
    matching_distance(motion, text)     MM-Distance: mean distance of matched motion and text embeddings
    diversity(motion, pairs, rng)       mean distance between randomly paired motions
    multimodality(groups, pairs, rng)   mean distance between pairs generated for the same text
    accuracy(predicted, labels)         action-recognition accuracy

Distances are Euclidean. The sample sizes follow the protocol: R-precision in groups of 32 (the
matching text and 31 others), Diversity over 300 pairs, MultiModality over 10 pairs per text.
"""
from typing import Sequence

import numpy as np


def _as_2d(x, name: str) -> np.ndarray:
    a = np.asarray(x, dtype=np.float64)
    if a.ndim != 2 or a.shape[0] == 0:
        raise ValueError(f"{name}: expected a non-empty N x D array, got shape {a.shape}")
    if not np.all(np.isfinite(a)):
        raise ValueError(f"{name}: contains a non-finite value")
    return a


def _sqrt_psd(s: np.ndarray) -> np.ndarray:
    """The symmetric square root of a positive semi-definite matrix (negative round-off clipped)."""
    w, v = np.linalg.eigh((s + s.T) / 2)
    return (v * np.sqrt(np.clip(w, 0.0, None))) @ v.T


def fid(real, generated) -> float:
    """Frechet distance between Gaussians fitted to two sets of embeddings:

        |mu_r - mu_g|^2 + tr(S_r + S_g - 2 (S_r^1/2 S_g S_r^1/2)^1/2)

    (tr sqrt(S_r S_g) = tr sqrt(S_r^1/2 S_g S_r^1/2), which is symmetric, so no complex round-off).
    Covariances are the unbiased ones (N - 1), as numpy.cov and the reference implementations use.
    """
    a, b = _as_2d(real, "real"), _as_2d(generated, "generated")
    if a.shape[1] != b.shape[1]:
        raise ValueError(f"fid: dimensions differ ({a.shape[1]} vs {b.shape[1]})")
    if a.shape[0] < 2 or b.shape[0] < 2:
        raise ValueError("fid: each set needs at least 2 samples for a covariance")
    mu_a, mu_b = a.mean(0), b.mean(0)
    s_a, s_b = np.atleast_2d(np.cov(a, rowvar=False)), np.atleast_2d(np.cov(b, rowvar=False))
    root_a = _sqrt_psd(s_a)
    cross = _sqrt_psd(root_a @ s_b @ root_a)
    value = float(np.sum((mu_a - mu_b) ** 2) + np.trace(s_a) + np.trace(s_b) - 2.0 * np.trace(cross))
    return max(value, 0.0)  # a tiny negative is round-off


def _distances(a: np.ndarray, b: np.ndarray) -> np.ndarray:
    """Euclidean distances between every row of a and every row of b (len(a) x len(b))."""
    d2 = np.sum(a * a, 1)[:, None] + np.sum(b * b, 1)[None, :] - 2.0 * a @ b.T
    return np.sqrt(np.clip(d2, 0.0, None))


def r_precision(motion, text, top_k: Sequence[int] = (1, 2, 3), group: int = 32) -> dict:
    """Top-k retrieval accuracy. Row i of `motion` matches row i of `text`. The pairs are taken in
    consecutive groups of `group` (the last incomplete group is left out, as the protocol does);
    within a group, every motion ranks the group's texts by distance and counts a hit at k when
    its own text is among the k nearest. Ties count against the match (a motion equally far from
    every text is not retrieved). Returns {k: accuracy}, in [0, 1]."""
    m, t = _as_2d(motion, "motion"), _as_2d(text, "text")
    if m.shape != t.shape:
        raise ValueError(f"r_precision: motion {m.shape} and text {t.shape} must pair row by row")
    n_groups = m.shape[0] // group
    if n_groups == 0:
        raise ValueError(f"r_precision: needs at least {group} pairs, got {m.shape[0]}")
    hits = {k: 0 for k in top_k}
    for g in range(n_groups):
        d = _distances(m[g * group:(g + 1) * group], t[g * group:(g + 1) * group])
        own = np.diag(d)
        # rank of the own text: how many texts are at least as near, itself excluded
        rank = np.sum(d <= own[:, None], axis=1) - 1
        for k in top_k:
            hits[k] += int(np.sum(rank < k))
    return {k: hits[k] / (n_groups * group) for k in top_k}


def matching_distance(motion, text) -> float:
    """MM-Distance: the mean distance between each motion embedding and its own text's."""
    m, t = _as_2d(motion, "motion"), _as_2d(text, "text")
    if m.shape != t.shape:
        raise ValueError(f"matching_distance: motion {m.shape} and text {t.shape} must pair row by row")
    return float(np.mean(np.linalg.norm(m - t, axis=1)))


def diversity(motion, pairs: int = 300, rng=None) -> float:
    """Diversity: two random subsets of `pairs` motions (without replacement within each), paired
    in order; the mean distance of the pairs."""
    m = _as_2d(motion, "motion")
    if m.shape[0] < pairs:
        raise ValueError(f"diversity: needs at least {pairs} motions, got {m.shape[0]}")
    rng = np.random.default_rng(0) if rng is None else rng
    i = rng.choice(m.shape[0], pairs, replace=False)
    j = rng.choice(m.shape[0], pairs, replace=False)
    return float(np.mean(np.linalg.norm(m[i] - m[j], axis=1)))


def multimodality(groups, pairs: int = 10, rng=None) -> float:
    """MultiModality: for each text, `groups[t]` holds the embeddings of several motions generated
    for it (at least `pairs`); two random subsets of `pairs` of them are paired in order. The mean
    distance over every pair of every text."""
    rng = np.random.default_rng(0) if rng is None else rng
    total, count = 0.0, 0
    for n, g in enumerate(groups):
        e = _as_2d(g, f"groups[{n}]")
        if e.shape[0] < pairs:
            raise ValueError(f"multimodality: text {n} has {e.shape[0]} motions, needs at least {pairs}")
        i = rng.choice(e.shape[0], pairs, replace=False)
        j = rng.choice(e.shape[0], pairs, replace=False)
        total += float(np.sum(np.linalg.norm(e[i] - e[j], axis=1)))
        count += pairs
    if count == 0:
        raise ValueError("multimodality: no texts")
    return total / count


def accuracy(predicted, labels) -> float:
    """The share of predicted class ids equal to the labels."""
    p, y = np.asarray(predicted), np.asarray(labels)
    if p.shape != y.shape or p.ndim != 1 or p.size == 0:
        raise ValueError(f"accuracy: predicted {p.shape} and labels {y.shape} must be equal non-empty vectors")
    return float(np.mean(p == y))

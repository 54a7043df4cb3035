#!/usr/bin/python3
"""Writes data/va_reference.json: an independent NumPy implementation of docs/design.md §5's statistics and
labels (z-scores with the population std, numpy.percentile's default "linear" method, winsorised
rescaling, 8-frame primitive means) on seeded random cue rows. test_va_reference.cpp checks the C++
labeller against it. Run from anywhere: /usr/bin/python3 tests/affect/make_va_reference.py
"""
import json
import os

import numpy as np

CUES = ["s", "bz", "theta", "speed", "accel"]
STD_FLOOR = 1e-8
RANGE_FLOOR = 1e-8

rng = np.random.default_rng(20260214)
n = 203  # 25 whole primitives (200 rows) and a 3-row partial window that must be dropped
rows = np.stack([
    rng.uniform(0.4, 1.6, n),          # s, m
    rng.normal(0.75, 0.04, n),         # bz, m
    rng.normal(-0.05, 0.15, n),        # theta, rad
    rng.gamma(2.0, 0.2, n),            # speed, m/s (skewed, like real motion)
    rng.gamma(1.5, 2.0, n),            # accel, m/s^2
], axis=1)

mean = rows.mean(axis=0)
std = np.maximum(rows.std(axis=0), STD_FLOOR)  # ddof = 0
z = (rows - mean) / std
v_raw = z[:, 0] + z[:, 1] + z[:, 2]
a_raw = z[:, 3] + z[:, 4]
q_v = np.percentile(v_raw, [10, 90])
q_a = np.percentile(a_raw, [10, 90])


def rescale(raw, q):
    return np.clip(2 * (raw - q[0]) / max(q[1] - q[0], RANGE_FLOOR) - 1, -1, 1)


v = rescale(v_raw, q_v)
a = rescale(a_raw, q_a)
k = n // 8
prim_v = v[: 8 * k].reshape(k, 8).mean(axis=1)
prim_a = a[: 8 * k].reshape(k, 8).mean(axis=1)

doc = {
    "generator": "tests/affect/make_va_reference.py (numpy %s)" % np.__version__,
    "rows": rows.tolist(),
    "mean": dict(zip(CUES, mean.tolist())),
    "std": dict(zip(CUES, std.tolist())),
    "q_v": q_v.tolist(),
    "q_a": q_a.tolist(),
    "v": v.tolist(),
    "a": a.tolist(),
    "primitive_v": prim_v.tolist(),
    "primitive_a": prim_a.tolist(),
}
out = os.path.join(os.path.dirname(os.path.abspath(__file__)), "data", "va_reference.json")
with open(out, "w") as f:
    json.dump(doc, f, indent=1)
    f.write("\n")
print("wrote", out, "rows", n, "primitives", k)

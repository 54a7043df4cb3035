"""Train / held-out split by take, stratified: within each group (a dataset's action), every cell (a
style) gives floor(f·n) of its takes to held-out, and the group's remaining quota goes to the cells
with the largest remainders (ties broken by the seeded generator). Takes inside a cell are chosen
by a seeded shuffle. Every take, and so every segment cut from it, lands on one side only."""
import hashlib
from collections import defaultdict
from typing import Dict, Hashable, Iterable, Tuple

import numpy as np


def _rng(seed: int, key: str) -> np.random.Generator:
    digest = hashlib.sha256(f"{seed}:{key}".encode()).digest()
    return np.random.default_rng(int.from_bytes(digest[:8], "little"))


def split_takes(takes: Iterable[Tuple[str, Hashable, Hashable]], held_out: float, seed: int) -> Dict[str, str]:
    """takes: (take_id, group, cell). Returns take_id -> 'train' | 'held_out'."""
    if not 0.0 <= held_out < 1.0:
        raise ValueError("held_out fraction must be in [0, 1)")
    cells: Dict[Hashable, Dict[Hashable, list]] = defaultdict(lambda: defaultdict(list))
    for take, group, cell in takes:
        cells[group][cell].append(take)
    out: Dict[str, str] = {}
    for group in sorted(cells, key=str):
        by_cell = cells[group]
        rng = _rng(seed, f"group/{group}")
        names = sorted(by_cell, key=str)
        total = sum(len(by_cell[c]) for c in names)
        quota = int(round(held_out * total))
        base = {c: int(np.floor(held_out * len(by_cell[c]))) for c in names}
        rest = quota - sum(base.values())
        # Largest remainder first; a random key breaks ties so no style is always favoured.
        order = sorted(names, key=lambda c: (-(held_out * len(by_cell[c]) - base[c]), rng.random()))
        for c in order[:max(rest, 0)]:
            base[c] += 1
        for c in names:
            takes_c = sorted(by_cell[c])
            _rng(seed, f"cell/{group}/{c}").shuffle(takes_c)
            k = min(base[c], len(takes_c))
            for i, t in enumerate(takes_c):
                out[t] = "held_out" if i < k else "train"
    return out

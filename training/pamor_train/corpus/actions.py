"""The action-class map (pamor_train/data/actions.json): classes, their prompts, dataset labels."""
import json
import os
from dataclasses import dataclass
from typing import Dict, List, Optional

DEFAULT_PATH = os.path.join(os.path.dirname(os.path.dirname(os.path.abspath(__file__))), "data", "actions.json")


@dataclass(frozen=True)
class ActionMap:
    names: List[str]                       # class index -> name
    prompts: List[List[str]]               # class index -> prompts (first = canonical)
    sources: Dict[str, Dict[str, Optional[str]]]
    expected_va: Dict[str, Optional[List[float]]]

    def index(self, name: str) -> int:
        return self.names.index(name)

    def lookup(self, source: str, label: str) -> Optional[int]:
        """Class index for a dataset label; None if mapped to null; KeyError if the label is unknown."""
        table = self.sources[source]
        if label not in table:
            raise KeyError(f"actions.json: {source} label '{label}' is not mapped (add it, or map it to null)")
        name = table[label]
        return None if name is None else self.index(name)


def load(path: str = DEFAULT_PATH) -> ActionMap:
    with open(path, encoding="utf-8") as f:
        d = json.load(f)
    if d.get("format") != "pamor-actions" or d.get("version") != 1:
        raise ValueError(f"{path}: not a pamor-actions v1 file")
    names = [c["name"] for c in d["classes"]]
    if len(set(names)) != len(names):
        raise ValueError(f"{path}: duplicate class names")
    prompts = [list(c["prompts"]) for c in d["classes"]]
    for n, p in zip(names, prompts):
        if not p or any(not isinstance(t, str) or not t.strip() for t in p):
            raise ValueError(f"{path}: class '{n}' needs non-empty prompts")
    for src, table in d["sources"].items():
        for label, name in table.items():
            if name is not None and name not in names:
                raise ValueError(f"{path}: {src}/{label} maps to unknown class '{name}'")
    return ActionMap(names, prompts, d["sources"], d["styles"]["expected_va"])

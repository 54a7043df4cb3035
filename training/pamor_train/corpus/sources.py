"""Where the datasets are and what is in them: a catalogue of clips with their labels.

Accepted layouts under --data (any of):
  bandai/bandai-namco-dataset-{1,2}.tar.xz          (archives, extracted into the work folder)
  .../Bandai-Namco-Research-Motiondataset-{1,2}/    (extracted, or inside a clone of the upstream repository)
  g1-moves/g1-moves-retarget-csv.tar.xz             (archive)
  .../g1-moves/{dance,karate,bonus}/<Clip>/retarget/<Clip>.csv   (extracted, or a clone of experientialtech/g1-moves)
"""
import glob
import json
import os
import tarfile
from dataclasses import dataclass, field
from typing import List, Optional

from .actions import ActionMap

BANDAI_LICENCE = "CC BY-NC 4.0"
BANDAI_ATTRIBUTION = ("Bandai-Namco-Research-Motiondataset (c) 2022 Bandai Namco Research Inc., CC BY-NC 4.0; "
                      "Kobayashi et al., arXiv:2306.08861; retargeted to the G1 by PAMoR")
G1_LICENCE = "CC-BY-4.0"
G1_ATTRIBUTION = "G1 Moves (experientialtech/g1-moves), Chaiet 2026, CC-BY-4.0"


@dataclass
class Clip:
    id: str                 # unique, file-name safe
    source: str             # bandai-1 | bandai-2 | g1-moves
    path: str               # BVH or 36-column CSV
    fps: float
    label: str              # the dataset's own action label
    action: Optional[int]   # class index, None = dropped
    style: str              # Bandai style, or "none"
    take: str               # split unit
    group: str              # stratification group (dataset + label / category)
    licence: str
    attribution: str
    extra: dict = field(default_factory=dict)


def _find_dirs(root: str, name: str, depth: int = 4) -> List[str]:
    hits = []
    for d in range(depth + 1):
        hits += [p for p in glob.glob(os.path.join(root, *(["*"] * d), name)) if os.path.isdir(p)]
    return sorted(set(hits))


def _safe_extract(archive: str, dest: str) -> None:
    """Extract, refusing members that would land outside dest (absolute paths, '..', links)."""
    os.makedirs(dest, exist_ok=True)
    root = os.path.realpath(dest)
    with tarfile.open(archive, "r:*") as tf:
        members = []
        for m in tf.getmembers():
            target = os.path.realpath(os.path.join(dest, m.name))
            if not (target == root or target.startswith(root + os.sep)) or m.issym() or m.islnk() or m.isdev():
                raise ValueError(f"{archive}: refusing unsafe member {m.name!r}")
            members.append(m)
        tf.extractall(dest, members=members)


def locate_bandai(data: str, work: str, n: int) -> Optional[str]:
    name = f"Bandai-Namco-Research-Motiondataset-{n}"
    dirs = [d for d in _find_dirs(data, name) if os.path.isdir(os.path.join(d, "data"))]
    if dirs:
        return dirs[0]
    archives = glob.glob(os.path.join(data, "**", f"bandai-namco-dataset-{n}.tar.xz"), recursive=True)
    if not archives:
        return None
    dest = os.path.join(work, "raw")
    if not os.path.isdir(os.path.join(dest, name, "data")):
        _safe_extract(archives[0], dest)
    return os.path.join(dest, name)


def locate_g1_moves(data: str, work: str) -> Optional[str]:
    dirs = [d for d in _find_dirs(data, "g1-moves") if os.path.isdir(os.path.join(d, "dance"))]
    if dirs:
        return dirs[0]
    archives = glob.glob(os.path.join(data, "**", "g1-moves-retarget-csv.tar.xz"), recursive=True)
    if not archives:
        return None
    dest = os.path.join(work, "raw")
    if not os.path.isdir(os.path.join(dest, "g1-moves", "dance")):
        _safe_extract(archives[0], dest)
    return os.path.join(dest, "g1-moves")


def _read_lines(path: str) -> List[str]:
    with open(path, encoding="utf-8") as f:
        return [l.strip() for l in f.read().splitlines() if l.strip()]


def bandai_clips(root: str, n: int, actions: ActionMap) -> List[Clip]:
    source = f"bandai-{n}"
    prefix = f"dataset-{n}_"
    contents = [c[len(prefix):] if c.startswith(prefix) else c for c in _read_lines(os.path.join(root, "cfg", "content_label.txt"))]
    styles = [s[len(prefix):] if s.startswith(prefix) else s for s in _read_lines(os.path.join(root, "cfg", "style_label.txt"))]
    clips = []
    for bvh in sorted(glob.glob(os.path.join(root, "data", "*.bvh"))):
        stem = os.path.splitext(os.path.basename(bvh))[0]
        meta_path = os.path.splitext(bvh)[0] + ".json"
        with open(meta_path, encoding="utf-8") as f:
            meta = json.load(f)
        ci, si = int(meta["content"]), int(meta["style"])
        if not (0 <= ci < len(contents) and 0 <= si < len(styles)):
            raise ValueError(f"{meta_path}: label index out of range of cfg/*_label.txt")
        label, style = contents[ci], styles[si]
        # The file name repeats the labels; a mismatch means the catalogue is wrong, not the motion.
        if not stem.startswith(f"{prefix}{label}_{style}_"):
            raise ValueError(f"{meta_path}: labels ({label}, {style}) disagree with the file name")
        clips.append(Clip(id=stem, source=source, path=bvh, fps=30.0, label=label,
                          action=actions.lookup(source, label), style=style, take=stem,
                          group=f"{source}/{label}", licence=BANDAI_LICENCE, attribution=BANDAI_ATTRIBUTION))
    return clips


def g1_moves_clips(root: str, actions: ActionMap) -> List[Clip]:
    clips = []
    for csv in sorted(glob.glob(os.path.join(root, "*", "*", "retarget", "*.csv"))):
        category = os.path.basename(os.path.dirname(os.path.dirname(os.path.dirname(csv))))
        name = os.path.splitext(os.path.basename(csv))[0]
        table = actions.sources["g1-moves"]
        key = f"{category}/{name}" if f"{category}/{name}" in table else category
        clips.append(Clip(id=f"g1-moves_{category}_{name}", source="g1-moves", path=csv, fps=60.0, label=key,
                          action=actions.lookup("g1-moves", key), style="none", take=f"g1-moves/{name}",
                          group=f"g1-moves/{category}", licence=G1_LICENCE, attribution=G1_ATTRIBUTION))
    return clips

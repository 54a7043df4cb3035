"""Architecture configs and the `small` / `paper` presets (docs/design.md §6).

Each component's config is what goes, as JSON, into the `config` metadata entry of its
safetensors file, so a loader (Python or C++) rebuilds the network from the file alone.
"""
from __future__ import annotations

import dataclasses
import json
from dataclasses import dataclass, field
from typing import Any, Dict, Tuple, Type, TypeVar

NUM_FEATURES = 69
LATENT_DIM = 128
HISTORY = 2
FUTURE = 8
FPS = 20
TEXT_EMBED_DIM = 512
CLIP_VOCAB = 49408

PRIOR_CONDITIONS = ("text", "valence", "arousal")
# The single-prior ablation (docs/evaluation.md): one prior conditioned on [text embedding, valence,
# arousal] at once. Trained and scored by the Python reference only; the C++ runtime composes the three.
JOINT_CONDITION = "joint"
ALL_PRIOR_CONDITIONS = PRIOR_CONDITIONS + (JOINT_CONDITION,)

C = TypeVar("C")


@dataclass
class MVAEConfig:
    d_model: int
    ff: int
    heads: int
    layers: int  # encoder and decoder each
    latent: int = LATENT_DIM
    features: int = NUM_FEATURES
    history: int = HISTORY
    future: int = FUTURE
    dropout: float = 0.1  # training only; inference runs in eval mode


@dataclass
class PriorConfig:
    d_model: int
    ff: int
    heads: int
    layers: int
    condition: str = "text"  # text | valence | arousal | joint (the single-prior ablation)
    latent: int = LATENT_DIM
    features: int = NUM_FEATURES
    history: int = HISTORY
    steps: int = 100  # training diffusion steps T: the step embedding sees 0..T-1
    dropout: float = 0.1
    # "latent": denoises the MVAE's latent (the model). "motion": the motion-space ablation
    # (docs/evaluation.md), denoising the 8 normalised future feature frames directly (latent = 8 x 69).
    space: str = "latent"

    @property
    def cond_dim(self) -> int:
        return {"text": TEXT_EMBED_DIM, JOINT_CONDITION: TEXT_EMBED_DIM + 2}.get(self.condition, 1)

    def __post_init__(self) -> None:
        if self.condition not in ALL_PRIOR_CONDITIONS:
            raise ValueError(f"prior condition must be one of {ALL_PRIOR_CONDITIONS}, got {self.condition!r}")
        if self.space not in ("latent", "motion"):
            raise ValueError(f"prior space must be 'latent' or 'motion', got {self.space!r}")


@dataclass
class TextEncoderConfig:
    width: int
    heads: int
    layers: int
    context: int = 77
    vocab: int = CLIP_VOCAB
    embed_dim: int = TEXT_EMBED_DIM
    # 0: one embedding row per vocabulary id (CLIP). N > 0: a compact table of N rows and a
    # `token_map` [vocab] (int32) sending each id to its row; ids the model never learned share
    # row 0 (see text_encoder.compact_vocabulary). Keeps the shipped small model small.
    embedding_rows: int = 0


@dataclass
class DiffusionConfig:
    steps: int = 100  # T
    sample_steps: int = 10  # respaced steps {0, 11, ..., 99}
    cosine_s: float = 0.008
    max_beta: float = 0.999
    guidance: Tuple[float, float, float] = (5.0, 2.0, 2.0)  # lambda text, valence, arousal
    affect_steps: int = 10  # valence / arousal guidance on the first this many denoising steps (1..sample_steps)
    rescale: float = 0.0  # guidance rescaling phi in [0, 1] (0: off); diffusion.Composer


@dataclass
class ModelConfig:
    preset: str
    mvae: MVAEConfig
    prior: PriorConfig  # shared architecture; `condition` is set per prior
    text_encoder: TextEncoderConfig
    diffusion: DiffusionConfig = field(default_factory=DiffusionConfig)

    def prior_config(self, condition: str) -> PriorConfig:
        return dataclasses.replace(self.prior, condition=condition)


PRESETS = ("small", "paper", "tiny")

# Architecture fields: a preset fixes them (and the C++ build compiles them in,
# pamor/model/architecture.hpp), so a training config (training/configs/*.json) names a preset and
# never sets them itself.
SIZE_FIELDS = frozenset({"d_model", "ff", "heads", "layers", "width", "context", "latent", "features",
                         "history", "future", "vocab", "embed_dim", "embedding_rows"})


def preset(name: str) -> ModelConfig:
    if name == "small":
        return ModelConfig(
            preset="small",
            mvae=MVAEConfig(d_model=256, ff=512, heads=4, layers=5),
            prior=PriorConfig(d_model=256, ff=512, heads=4, layers=4),
            # The project's own small encoder (same architecture as CLIP's text tower).
            text_encoder=TextEncoderConfig(width=256, heads=4, layers=2),
        )
    if name == "tiny":
        # Not a product size: small enough for committed parity-test vectors.
        return ModelConfig(
            preset="tiny",
            mvae=MVAEConfig(d_model=64, ff=128, heads=4, layers=2),
            prior=PriorConfig(d_model=64, ff=128, heads=4, layers=2),
            text_encoder=TextEncoderConfig(width=64, heads=4, layers=2),
        )
    if name == "paper":
        return ModelConfig(
            preset="paper",
            mvae=MVAEConfig(d_model=512, ff=1024, heads=4, layers=9),
            prior=PriorConfig(d_model=512, ff=1024, heads=4, layers=8),
            # Real CLIP ViT-B/32 text tower.
            text_encoder=TextEncoderConfig(width=512, heads=8, layers=12),
        )
    raise ValueError(f"unknown preset {name!r} (expected one of {', '.join(repr(p) for p in PRESETS)})")


def training_preset(tc: Dict[str, Any], source: str) -> ModelConfig:
    """The architecture a training config (the parsed JSON of training/configs/*.json) names.

    The config holds the preset's name and training hyper-parameters only; a network size in it
    (top level or in a stage section) is refused rather than silently ignored.
    """
    name = tc.get("preset")
    if name not in PRESETS:
        raise ValueError(f"{source}: 'preset' must be one of {list(PRESETS)}, got {name!r}")
    sizes = sorted(k for k in tc if k in SIZE_FIELDS)
    sizes += sorted(f"{s}.{k}" for s, v in tc.items() if isinstance(v, dict) for k in v if k in SIZE_FIELDS)
    if sizes:
        raise ValueError(f"{source}: network sizes come from the preset ({name!r}, pamor_train/config.py), "
                         f"not the training config: remove {sizes}")
    return preset(name)


def to_dict(cfg: Any) -> Dict[str, Any]:
    d = dataclasses.asdict(cfg)
    if isinstance(cfg, PriorConfig):
        d["cond_dim"] = cfg.cond_dim  # derived, written for readers that want it spelled out
        if d["space"] == "latent":
            del d["space"]  # the model's own space stays unwritten: its files are as before
    return d


def to_json(cfg: Any) -> str:
    return json.dumps(to_dict(cfg), sort_keys=True, separators=(",", ":"))


def from_dict(cls: Type[C], d: Dict[str, Any]) -> C:
    names = {f.name for f in dataclasses.fields(cls)}
    unknown = set(d) - names - {"cond_dim"}
    if unknown:
        raise ValueError(f"{cls.__name__}: unknown config fields {sorted(unknown)}")
    kwargs = {k: v for k, v in d.items() if k in names}
    if cls is DiffusionConfig and "guidance" in kwargs:
        kwargs["guidance"] = tuple(kwargs["guidance"])
    return cls(**kwargs)


def from_json(cls: Type[C], text: str) -> C:
    return from_dict(cls, json.loads(text))

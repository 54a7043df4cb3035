#!/usr/bin/python3
"""The C++ build's compiled network sizes (pamor/model/architecture.hpp, printed as JSON by the
print_presets program) equal the PyTorch reference's presets (training/pamor_train/config.py), the
one Python source of them: every preset's MVAE, prior and text encoder sizes, and the shared
constants (latent size, features, history / future frames, text embedding, vocabulary, diffusion
steps).

usage: check_presets.py PRINT_PRESETS_EXE
"""
import json
import os
import subprocess
import sys

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "..", "training"))
from pamor_train import config as C  # noqa: E402  (standard library only)


def python_side():
    d = C.DiffusionConfig()
    constants = {"latent": C.LATENT_DIM, "features": C.NUM_FEATURES, "history": C.HISTORY, "future": C.FUTURE,
                 "embed_dim": C.TEXT_EMBED_DIM, "vocab": C.CLIP_VOCAB, "train_steps": d.steps,
                 "sample_steps": d.sample_steps}
    presets = {}
    for name in C.PRESETS:
        cfg = C.preset(name)
        presets[name] = {
            "mvae": {k: getattr(cfg.mvae, k) for k in ("d_model", "ff", "heads", "layers")},
            "prior": {k: getattr(cfg.prior, k) for k in ("d_model", "ff", "heads", "layers")},
            "text_encoder": {k: getattr(cfg.text_encoder, k) for k in ("width", "heads", "layers", "context")},
        }
        # The per-component defaults agree with the module constants (and so with the C++ ones).
        for comp, fields in ((cfg.mvae, ("latent", "features", "history", "future")),
                             (cfg.prior, ("latent", "features", "history", "steps")),
                             (cfg.text_encoder, ("vocab", "embed_dim"))):
            for f in fields:
                want = {"latent": C.LATENT_DIM, "features": C.NUM_FEATURES, "history": C.HISTORY,
                        "future": C.FUTURE, "steps": d.steps, "vocab": C.CLIP_VOCAB,
                        "embed_dim": C.TEXT_EMBED_DIM}[f]
                if getattr(comp, f) != want:
                    raise SystemExit(f"FAIL: config.py preset {name}: {type(comp).__name__}.{f} = {getattr(comp, f)}, "
                                     f"module constant {want}")
    return {"constants": constants, "presets": presets}


def main(exe):
    cpp = json.loads(subprocess.run([exe], check=True, capture_output=True, text=True, timeout=60).stdout)
    py = python_side()
    errors = []
    for k in sorted(set(cpp["constants"]) | set(py["constants"])):
        a, b = cpp["constants"].get(k), py["constants"].get(k)
        if a != b:
            errors.append(f"constant {k}: C++ {a}, config.py {b}")
    if set(cpp["presets"]) != set(py["presets"]):
        errors.append(f"presets: C++ {sorted(cpp['presets'])}, config.py {sorted(py['presets'])}")
    for name in sorted(set(cpp["presets"]) & set(py["presets"])):
        for comp in ("mvae", "prior", "text_encoder"):
            for k, b in py["presets"][name][comp].items():
                a = cpp["presets"][name][comp].get(k)
                if a != b:
                    errors.append(f"preset {name} {comp}.{k}: C++ (architecture.hpp) {a}, config.py {b}")
    if errors:
        print("FAIL: the C++ presets and training/pamor_train/config.py disagree:\n  " + "\n  ".join(errors))
        return 1
    print(f"OK: {len(cpp['presets'])} presets and {len(cpp['constants'])} constants agree")
    return 0


if __name__ == "__main__":
    if len(sys.argv) != 2:
        raise SystemExit(__doc__)
    sys.exit(main(sys.argv[1]))

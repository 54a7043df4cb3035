"""`python3 -m pamor_train.evaluate --metrics` end to end, on a small synthetic corpus: the shipped
model through the real `pamor generate` and `pamor label`, the shipped evaluator, and a single-prior
folder made from the model's own text prior (joint_init_from_text: at step 0 it *is* the text prior).

What it checks beyond "it runs": every row and metric is there and finite and in range; the two
real rows (crops of the same held-out clips) are nearer the reference than any generated row; the
text-only row ignores the commanded affect (|rho| small) while the default row follows it; and the
single-prior folder, which is the text prior with zero affect columns, gives exactly the PyTorch
composed rollout with the affect priors off, so its affect rho is near zero too.

usage: test_metrics_command.py PAMOR REPO_ROOT
"""
import json
import math
import os
import subprocess
import sys
import tempfile

import numpy as np

REPO = os.path.abspath(sys.argv[2])
sys.path.insert(0, os.path.join(REPO, "training"))

from pamor_train.corpus import store  # noqa: E402
from pamor_train.export import export_model, load_model  # noqa: E402
from pamor_train.prior import LatentPrior  # noqa: E402
from pamor_train.train import prior_stage  # noqa: E402
from pamor_train import config as C  # noqa: E402

PAMOR = os.path.abspath(sys.argv[1])
MODEL = os.path.join(REPO, "weights", "pamor-small")
EVALUATOR = os.path.join(REPO, "weights", "evaluator-small")
CLASSES = (0, 7, 12)  # walk, wave right hand, raise both hands


def synthetic_motion(kind: int, n: int, phase: float) -> np.ndarray:
    """A clip the evaluator can tell apart: walking moves the root, waving the right arm, raising
    both arms holds them up."""
    t = np.arange(n) / 20.0
    m = np.zeros((n, 36))
    m[:, 2] = 0.79
    m[:, 6] = 1.0
    q = m[:, 7:]
    if kind == 0:
        m[:, 0] = 0.8 * t
        q[:, 0] = 0.4 * np.sin(2 * np.pi * t + phase)
        q[:, 6] = -0.4 * np.sin(2 * np.pi * t + phase)
    elif kind == 7:
        q[:, 22] = -1.2
        q[:, 25] = 0.6 * np.sin(4 * np.pi * t + phase)
    else:
        q[:, 15] = q[:, 22] = -2.0
    return m


def make_corpus(root: str) -> str:
    with open(os.path.join(REPO, "training", "pamor_train", "data", "actions.json"), encoding="utf-8") as f:
        actions = [{"index": i, **c} for i, c in enumerate(json.load(f)["classes"])]
    seqs, motion = [], []
    row = 0
    for split in ("train", "held_out"):
        for c in CLASSES:
            for k in range(3):
                m = synthetic_motion(c, 70, 0.7 * k + (split == "held_out"))
                seqs.append({"id": f"{split}{c}_{k}", "kind": "segment", "split": split, "row": row, "frames": len(m),
                             "action": c, "action_name": actions[c]["name"], "text": actions[c]["prompts"][0]})
                motion.append(m)
                row += len(m)
    motion = np.concatenate(motion)
    va = np.zeros((len(motion), 2))
    bundle = load_model(MODEL)
    s = bundle["mvae"].va
    cues = ("s", "bz", "theta", "speed", "accel")
    stats = {"mean": dict(zip(cues, s.mean.tolist())), "std": dict(zip(cues, s.std.tolist())),
             "q_v": s.q_v.tolist(), "q_a": s.q_a.tolist()}
    out = os.path.join(root, "corpus")
    store.write(out, {"format": store.FORMAT, "version": store.VERSION, "actions": actions},
                seqs, motion, va, np.zeros((0, 2)), np.zeros((0, 2)), stats, {})
    return out


def make_single(root: str) -> str:
    b = load_model(MODEL)
    joint = LatentPrior(b["config"].prior_config(C.JOINT_CONDITION))
    joint.load_state_dict(prior_stage.joint_init_from_text(b["priors"]["text"].state_dict()))
    b["config"].diffusion.guidance = (b["config"].diffusion.guidance[0], 0.0, 0.0)
    out = os.path.join(root, "single")
    export_model({"config": b["config"], "mvae": b["mvae"], "text_encoder": b["text_encoder"],
                  "priors": {C.JOINT_CONDITION: joint.eval()}}, out, source="test")
    return out


def main() -> int:
    with tempfile.TemporaryDirectory() as tmp:
        corpus, single = make_corpus(tmp), make_single(tmp)
        out = os.path.join(tmp, "out")
        cmd = [sys.executable, "-m", "pamor_train.evaluate", "--metrics", "--pamor", PAMOR, "--model", MODEL,
               "--evaluator", EVALUATOR, "--corpus", corpus, "--single", single, "--out", out,
               "--per-class", "12", "--replications", "2", "--jobs", "1"]
        r = subprocess.run(cmd, cwd=os.path.join(REPO, "training"), capture_output=True, text=True)
        print(r.stdout)
        if r.returncode != 0:
            print(r.stderr, file=sys.stderr)
            return 1
        res = json.load(open(os.path.join(out, "metrics.json")))
        for f in ("metrics.md", "metrics_accuracy.png"):
            assert os.path.getsize(os.path.join(out, f)) > 0, f
        rows = res["rows"]
        want = ["real (held-out)", "real (training split)", "PAMoR (pamor generate)",
                "text only (pamor generate, valence and arousal priors off)", "composed (PyTorch, raw)",
                "single prior (PyTorch, raw)"]
        assert list(rows) == want, list(rows)
        assert res["protocol"]["samples_per_set"] == 36
        for name, row in rows.items():
            for k in ("fid", "r1", "r2", "r3", "mm_dist", "diversity", "multimodality", "accuracy"):
                v = row[k]["mean"]
                assert math.isfinite(v), (name, k, v)
                if k in ("r1", "r2", "r3", "accuracy"):
                    assert 0 <= v <= 1, (name, k, v)
            assert row["r1"]["mean"] <= row["r2"]["mean"] <= row["r3"]["mean"], name
            assert len(row["fid"]["values"]) == 2
        gen = want[2:]
        assert rows["real (held-out)"]["fid"]["mean"] < min(rows[g]["fid"]["mean"] for g in gen), \
            {g: rows[g]["fid"]["mean"] for g in want}
        assert abs(rows[want[3]]["v_rho"]["mean"]) < 0.35 and abs(rows[want[3]]["a_rho"]["mean"]) < 0.35, rows[want[3]]
        assert rows[want[2]]["a_rho"]["mean"] > 0.5, rows[want[2]]["a_rho"]
        assert abs(rows[want[5]]["a_rho"]["mean"]) < 0.35, rows[want[5]]["a_rho"]
        assert rows[want[4]]["a_rho"]["mean"] > 0.5, rows[want[4]]["a_rho"]
    print("metrics command: ok")
    return 0


if __name__ == "__main__":
    sys.exit(main())

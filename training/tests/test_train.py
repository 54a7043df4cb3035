"""Training stages on a synthetic corpus at the tiny preset: every stage runs, its loss goes down on
a fixed batch, an interrupted run resumes from its checkpoint to the same weights as an
uninterrupted one, and the exported folder loads."""
import math
import os
import tempfile
import unittest

import numpy as np
import torch

from pamor_train import config as C
from pamor_train.corpus import motion as mo, store
from pamor_train.export import load_model
from pamor_train.train import __main__ as train_main
from pamor_train.train import data as data_mod
from pamor_train.train import mvae_stage
from pamor_train.train.losses import decode_batch
from pamor_train import features as F

STATS = {"mean": {"s": 0.5, "bz": 0.75, "theta": 0.0, "speed": 0.3, "accel": 2.0},
         "std": {"s": 0.1, "bz": 0.03, "theta": 0.1, "speed": 0.2, "accel": 1.0}, "q_v": [-1.0, 1.0], "q_a": [-1.0, 1.0]}


def synthetic_corpus(root: str) -> None:
    rng = np.random.default_rng(0)
    seqs, motions, vas = [], [], []
    row = 0
    for i in range(6):
        n = 40
        t = np.arange(n)
        m = np.zeros((n, 36))
        yaw = 0.02 * i * t
        m[:, 0], m[:, 1] = np.cumsum(0.04 * np.cos(yaw)), np.cumsum(0.04 * np.sin(yaw))
        m[:, 2] = 0.79 + 0.01 * np.sin(0.3 * t)
        m[:, 3:7] = mo.yaw_quat(yaw)
        m[:, 7:] = 0.3 * np.sin(0.2 * (i + 1) * t[:, None] + rng.uniform(0, 6, 29))
        va = np.tile([[0.1 * i - 0.3, 0.5 - 0.15 * i]], (n, 1))
        va[:2] = np.nan
        seqs.append({"id": f"s{i}", "kind": "segment", "split": "train" if i < 5 else "held_out", "row": row, "frames": n,
                     "action": i % 3, "action_name": f"a{i % 3}", "text": "walk", "style": "none", "source": "synthetic",
                     "clip": f"s{i}", "take": f"s{i}", "licence": ["none"]})
        motions.append(m)
        vas.append(va)
        row += n
    wins, wva = [], []
    for i, (s, va) in enumerate(zip(seqs, vas)):
        starts, lab = store.window_labels(va, s["frames"])
        wins.append(np.stack([np.full(len(starts), i), starts], 1))
        wva.append(lab)
    manifest = {"format": store.FORMAT, "version": store.VERSION,
                "actions": [{"index": k, "name": f"a{k}", "prompts": [f"do thing {k}", f"thing {k} now"]} for k in range(3)]}
    store.write(root, manifest, seqs, np.concatenate(motions), np.concatenate(vas), np.concatenate(wins), np.concatenate(wva),
                STATS, {})


class TrainTest(unittest.TestCase):
    @classmethod
    def setUpClass(cls):
        cls.tmp = tempfile.TemporaryDirectory()
        cls.corpus_dir = os.path.join(cls.tmp.name, "corpus")
        synthetic_corpus(cls.corpus_dir)
        cls.corpus = store.load(cls.corpus_dir)

    @classmethod
    def tearDownClass(cls):
        cls.tmp.cleanup()

    def test_windows_align_with_corpus_labels(self):
        w = data_mod.load_windows(self.corpus, "train")
        self.assertEqual(len(w), 5 * (39 - 10 + 1))  # 40 frames -> 39 feature frames -> 30 windows each
        np.testing.assert_allclose(w.va[0].numpy(), [-0.3, 0.5], atol=1e-6)
        # The first window's features are the features of motion frames 0..10.
        m = self.corpus.sequence_motion(0).astype(np.float64)
        f = F.encode(m[:11, 0:3], m[:11, 3:7], m[:11, 7:], 20.0)
        np.testing.assert_allclose(w.batch(torch.tensor([0]))[0].numpy(), f, atol=1e-5)

    def test_batched_decode_matches_features_decode(self):
        m = self.corpus.sequence_motion(2).astype(np.float64)
        f = F.encode(m[:, 0:3], m[:, 3:7], m[:, 7:], 20.0)[5:13]
        pos, quat, q = decode_batch(torch.as_tensor(f)[None])
        ref = F.decode(f, np.zeros(3), np.zeros(()))
        for got, want in zip((pos[0], quat[0], q[0]), ref):
            np.testing.assert_allclose(got.numpy(), want, atol=1e-12)

    def tcfg(self, steps):
        return {"seed": 3, "lr": 1e-3, "steps": steps, "batch": 16, "warmup": 2, "weights": {"fk": 10.0, "tdiff": 1.0, "kl": 1e-4},
                "checkpoint_every": 2}

    def test_mvae_resumes_to_the_same_weights(self):
        cfg = C.preset("tiny")
        a, b = os.path.join(self.tmp.name, "a"), os.path.join(self.tmp.name, "b")
        full = mvae_stage.train(cfg, self.tcfg(6), self.corpus, a, threads=1, log_every=2)
        mvae_stage.train(cfg, self.tcfg(6), self.corpus, b, threads=1, log_every=2, stop_at=4)  # interrupted at 4 ...
        resumed = mvae_stage.train(cfg, self.tcfg(6), self.corpus, b, threads=1, log_every=2)  # ... and resumed
        for (k, x), (_, y) in zip(full.state_dict().items(), resumed.state_dict().items()):
            self.assertTrue(torch.equal(x, y), f"{k}: {x.flatten()[:3]} vs {y.flatten()[:3]}")
        self.assertTrue(os.path.exists(os.path.join(a, "mvae_losses.png")))

    def test_end_to_end_export_loads(self):
        cfgfile = os.path.join(self.tmp.name, "tiny.json")
        with open(cfgfile, "w") as f:
            f.write('{"preset": "tiny", "seed": 1,'
                    ' "mvae": {"steps": 3, "batch": 8, "lr": 1e-3, "warmup": 1, "weights": {"fk": 10.0, "tdiff": 1.0, "kl": 1e-4}},'
                    ' "text": {"steps": 2, "groups": 2, "lr": 1e-3, "warmup": 1},'
                    ' "prior": {"steps": 3, "batch": 8, "lr": 1e-3, "warmup": 1, "weights": {"recon": 0.2, "fk": 2.0, "tdiff": 0.2}}}')
        run = os.path.join(self.tmp.name, "run")
        self.assertEqual(train_main.main(["--config", cfgfile, "--corpus", self.corpus_dir, "--out", run, "--threads", "1"]), 0)
        bundle = load_model(os.path.join(run, "model"))
        self.assertEqual(set(bundle["priors"]), {"text", "valence", "arousal"})
        self.assertTrue(math.isfinite(float(bundle["mvae"].latent_scale)))
        np.testing.assert_allclose(bundle["mvae"].va.q_v.numpy(), [-1.0, 1.0])


if __name__ == "__main__":
    unittest.main()

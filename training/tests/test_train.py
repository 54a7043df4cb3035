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


class SyntheticCorpusCase(unittest.TestCase):
    """A test case with the synthetic corpus in a temporary folder (cls.corpus_dir, cls.corpus)."""

    @classmethod
    def setUpClass(cls):
        cls.tmp = tempfile.TemporaryDirectory()
        cls.corpus_dir = os.path.join(cls.tmp.name, "corpus")
        synthetic_corpus(cls.corpus_dir)
        cls.corpus = store.load(cls.corpus_dir)

    @classmethod
    def tearDownClass(cls):
        cls.tmp.cleanup()


class TrainTest(SyntheticCorpusCase):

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
        self.assertEqual([a["name"] for a in bundle["manifest"]["actions"]], ["a0", "a1", "a2"])

        # Continued: the priors alone, from that folder (MVAE and text encoder taken as they are).
        cont = os.path.join(self.tmp.name, "cont.json")
        with open(cfgfile) as f, open(cont, "w") as g:
            import json
            c = json.load(f)
            c["prior"].update({"balance": True, "balance_min": 1, "weights": {**c["prior"]["weights"], "floor": 5.0},
                               "steps_by_condition": {"text": 1, "valence": 2, "arousal": 2},
                               "early_stop": {"every": 1, "patience": 1, "min_delta": 0.5}})
            c["guidance"] = {"text": 4.0, "valence": 6.0, "arousal": 7.0}
            json.dump(c, g)
        run2 = os.path.join(self.tmp.name, "run2")
        self.assertEqual(train_main.main(["--config", cont, "--corpus", self.corpus_dir, "--out", run2, "--threads", "1",
                                          "--from-model", os.path.join(run, "model"), "--init-priors"]), 0)
        b2 = load_model(os.path.join(run2, "model"))
        for k, v in bundle["mvae"].state_dict().items():
            if not k.startswith("va."):
                self.assertTrue(torch.equal(v, b2["mvae"].state_dict()[k]), k)
        self.assertEqual(b2["manifest"]["diffusion"]["guidance"], {"text": 4.0, "valence": 6.0, "arousal": 7.0,
                                                                   "affect_steps": 10, "rescale": 0.0})
        self.assertTrue(b2["manifest"]["training"]["init_priors"])
        moved = any(not torch.equal(v, b2["priors"]["valence"].state_dict()[k]) for k, v in bundle["priors"]["valence"].state_dict().items())
        self.assertTrue(moved)


PRIOR_TCFG = {"seed": 5, "lr": 1e-3, "steps": 3, "batch": 8, "warmup": 1, "decode_batch": 4, "cond_dropout": 0.25,
              "weights": {"recon": 0.2, "fk": 2.0, "tdiff": 0.2, "floor": 5.0}, "checkpoint_every": 3, "balance": True,
              "balance_min": 1}

DDP_SCRIPT = r"""
import sys, torch
from pamor_train import config as C
from pamor_train.corpus import store
from pamor_train.train import common, data as data_mod, prior_stage
from pamor_train.mvae import MotionVAE
common.init_distributed()
corpus_dir, out, cond = sys.argv[1], sys.argv[2], sys.argv[3]
cfg = C.preset("tiny")
cfg.prior.dropout = 0.0
torch.manual_seed(0)
mvae = MotionVAE(cfg.mvae).eval()
w = data_mod.load_windows(store.load(corpus_dir), "train")
table = torch.randn(3, 2, 512, generator=torch.Generator().manual_seed(1))
tcfg = %r
prior = prior_stage.train(cfg, cond, tcfg, mvae, w, table, out, threads=1, log_every=1)
torch.save(prior.state_dict(), out + "/final-rank%%d.pt" %% common.dist_info()[0])
"""


class PriorStageTest(SyntheticCorpusCase):
    """The prior stage's sampling, latent cache and balance, and its distributed run."""

    def test_balanced_weights_equalise_action_cells(self):
        w = data_mod.load_windows(self.corpus, "train")
        wt = data_mod.balanced_weights(w, bins=5, min_count=1)
        # Every synthetic sequence is one (action, cell); the weights of each cell sum to the same.
        cell = ((w.va.clamp(-1, 1 - 1e-6) + 1) / 2 * 5).long()
        key = (w.action * 5 + cell[:, 0]) * 5 + cell[:, 1]
        sums = [float(wt[key == k].sum()) for k in torch.unique(key)]
        np.testing.assert_allclose(sums, [1.0] * len(sums), rtol=1e-12)
        # min_count caps the weight of sparse cells.
        self.assertTrue(torch.all(data_mod.balanced_weights(w, 5, min_count=1000) == 1.0 / 1000))

    def test_latent_cache_equals_encoder(self):
        from pamor_train.mvae import MotionVAE
        from pamor_train.train.prior_stage import LatentCache
        cfg = C.preset("tiny")
        torch.manual_seed(0)
        mvae = MotionVAE(cfg.mvae).eval()
        w = data_mod.load_windows(self.corpus, "train")
        with torch.no_grad():
            want = mvae.to_diffusion(mvae.encode(mvae.norm.normalize(w.batch(torch.arange(len(w)))))[0])
        cache = LatentCache(mvae, w, "cpu")
        g = torch.Generator().manual_seed(3)
        for _ in range(6):   # overlapping batches: some windows come from the cache, some are new
            idx = torch.randint(len(w), (40,), generator=g)
            got = cache(idx, mvae.norm.normalize(w.batch(idx)))
            np.testing.assert_allclose(got.numpy(), want[idx].numpy(), rtol=1e-5, atol=1e-6)
        self.assertEqual(cache.encoded, int(cache.have.sum()))     # each window encoded once
        self.assertLess(cache.encoded, 6 * 40)

    def test_motion_space_trains_on_the_future_frames_themselves(self):
        """The motion-space ablation: its diffusion variable is the 8 normalised future frames
        (552 numbers), its prior config says so (and a latent prior's config stays as before), and
        its stage runs and exports a prior of that size."""
        from pamor_train.mvae import MotionVAE
        from pamor_train.train.prior_stage import HeldOut, train
        cfg = C.preset("tiny")
        torch.manual_seed(0)
        mvae = MotionVAE(cfg.mvae).eval()
        w = data_mod.load_windows(self.corpus, "train")
        table = torch.randn(w.num_actions, 2, 512)
        probe = HeldOut("valence", w, mvae, table, "cpu", n=16, motion_space=True)
        x = mvae.norm.normalize(w.batch(probe.idx))
        torch.testing.assert_close(probe.z0, x[:, cfg.mvae.history:].reshape(len(probe.idx), -1))
        tcfg = {"seed": 1, "steps": 3, "batch": 8, "lr": 1e-3, "warmup": 1, "decode_batch": 4, "space": "motion",
                "weights": {"recon": 0.2, "fk": 2.0, "tdiff": 1.0}}
        with tempfile.TemporaryDirectory() as out:
            prior = train(cfg, "arousal", tcfg, mvae, w, table, out, threads=1, log_every=1)
        self.assertEqual((prior.cfg.space, prior.cfg.latent), ("motion", 8 * 69))
        self.assertEqual(tuple(prior.latent_out.weight.shape), (552, cfg.prior.d_model))
        self.assertEqual(C.from_json(C.PriorConfig, C.to_json(prior.cfg)).space, "motion")
        self.assertNotIn("space", C.to_dict(cfg.prior_config("text")))

    def test_converged_detects_a_flat_held_out_loss(self):
        from pamor_train.train import prior_stage
        log = common_log([1.0, 0.8, 0.7, 0.69, 0.70, 0.695, 0.699])
        self.assertTrue(prior_stage.converged(log, patience=3, min_delta=0.02))
        self.assertFalse(prior_stage.converged(common_log([1.0, 0.8, 0.7, 0.69, 0.70, 0.68, 0.699]), patience=3, min_delta=0.001))
        self.assertFalse(prior_stage.converged(common_log([1.0, 0.5, 0.25, 0.12]), patience=2, min_delta=0.01))

    def test_two_processes_take_the_one_process_steps(self):
        """torchrun with 2 gloo processes, each on half of every batch, ends with the weights of one
        process on the whole batch (dropout off so that both see the same network)."""
        import subprocess
        import sys
        script = os.path.join(self.tmp.name, "ddp.py")
        with open(script, "w") as f:
            f.write(DDP_SCRIPT % (PRIOR_TCFG,))
        # Loopback only (gloo otherwise picks the interface of the host name).
        env = dict(os.environ, PYTHONPATH=os.path.dirname(os.path.dirname(os.path.abspath(__file__))), OMP_NUM_THREADS="1",
                   GLOO_SOCKET_IFNAME="lo", MASTER_ADDR="127.0.0.1")
        results = {}
        for n in (1, 2):
            out = os.path.join(self.tmp.name, f"ddp{n}")
            os.makedirs(out)
            # --redirects/--tee given explicitly: torch 1.13 parses its defaults ("0", and "3") to None on Python 3.11.
            cmd = [sys.executable, "-m", "torch.distributed.run", "--standalone", f"--nproc_per_node={n}",
                   "--redirects", "1", "--tee", "1", "--log_dir", os.path.join(out, "logs"), script, self.corpus_dir, out, "valence"]
            r = subprocess.run(cmd, env=env, capture_output=True, text=True, timeout=300)
            self.assertEqual(r.returncode, 0, r.stderr[-3000:])
            results[n] = [torch.load(os.path.join(out, f"final-rank{k}.pt")) for k in range(n)]
        one, (r0, r1) = results[1][0], results[2]
        for k in one:
            torch.testing.assert_close(r0[k], r1[k], rtol=0, atol=0)          # the ranks agree exactly
        # ... and took the one-process steps: the update (final - initial weights) of the two runs agrees
        # to float rounding (the all-reduce adds in another order; Adam can amplify that in single
        # elements whose gradient is ~0, so the whole update is compared, not each element).
        from pamor_train.prior import LatentPrior
        cfg = C.preset("tiny")
        cfg.prior.dropout = 0.0
        torch.manual_seed(PRIOR_TCFG["seed"] + 1)       # the stage builds its prior right after seeding
        start = LatentPrior(cfg.prior_config("valence")).state_dict()
        d1 = torch.cat([(one[k] - start[k]).flatten() for k in one])
        d2 = torch.cat([(r0[k] - start[k]).flatten() for k in one])
        self.assertGreater(float(d1.norm()), 1e-3)      # the steps moved the weights
        self.assertLess(float((d1 - d2).norm() / d1.norm()), 1e-3)


def common_log(values):
    from pamor_train.train.common import LossLog
    log = LossLog()
    for i, v in enumerate(values):
        log.add(i, held_out=v)
    return log


if __name__ == "__main__":
    unittest.main()

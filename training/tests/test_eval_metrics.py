"""The text-to-motion protocol's own pieces (pamor_train/eval_metrics.py): the batched composer and
rollout against the reference ones item by item, the single-prior ablation's start from the text
prior, the standing start, the jerk and interval arithmetic by hand, and refused bad rollouts."""
import math
import os
import unittest

import numpy as np
import torch

from pamor_train import config as C
from pamor_train import eval_metrics as EM
from pamor_train import features as F
from pamor_train.diffusion import Composer, default_schedule
from pamor_train.export import random_model
from pamor_train.generate import rollout
from pamor_train.prior import LatentPrior
from pamor_train.randomize import randomize_
from pamor_train.train import prior_stage


def tiny():
    b = random_model("tiny", 11)
    for m in [b["mvae"], b["text_encoder"], *b["priors"].values()]:
        m.eval()
    return b


class ComposeTest(unittest.TestCase):
    def test_batched_composer_equals_the_reference_item_by_item(self):
        b = tiny()
        g = torch.Generator().manual_seed(2)
        B, L = 3, b["config"].mvae.latent
        hist = torch.randn(B, 2, C.NUM_FEATURES, generator=g)
        z = torch.randn(B, L, generator=g)
        conds = {"text": torch.randn(B, 512, generator=g), "valence": torch.rand(B, 1, generator=g) * 2 - 1,
                 "arousal": torch.rand(B, 1, generator=g) * 2 - 1}
        for guidance, rescale, affect in [((5.0, 2.0, 3.0), 0.7, True), ((5.0, 2.0, 3.0), 0.0, False),
                                          ((0.0, 4.0, 0.0), 0.5, True), ((3.0, 0.0, 0.0), 0.0, True)]:
            got = EM.compose(b["priors"], conds, guidance, rescale, affect, 44, hist, z)
            ref = Composer(b["priors"], guidance, affect_steps=10 if affect else 1, rescale=rescale)
            for i in range(B):
                want = ref({k: v[i] for k, v in conds.items()}, 44, hist[i], z[i], k=9 if affect else 0)
                torch.testing.assert_close(got[i], want, rtol=1e-5, atol=1e-5,
                                           msg=f"guidance {guidance} rescale {rescale} affect {affect} item {i}")


class RolloutTest(unittest.TestCase):
    def test_batched_rollout_equals_the_reference_rollout(self):
        b = tiny()
        prompts = ["walk forward", "wave right hand"]
        va = np.array([[0.5, -0.25], [-0.75, 0.5]])
        guidance, P = (5.0, 2.0, 3.0), 2
        got = EM.torch_rollout(b, prompts, va, 9, P, guidance, 6, 0.7)
        self.assertEqual(got.shape, (2, 1 + P * 8, 36))
        # The same noise, drawn in the same order, fed to the reference rollout one item at a time.
        K, L = len(default_schedule(b["config"].diffusion).timesteps), b["config"].mvae.latent
        g = torch.Generator().manual_seed(9)
        zs, es = [], []
        for _ in range(P):
            zs.append(torch.randn(2, L, generator=g))
            es.append(torch.randn(K, 2, L, generator=g))
        from pamor_train.tokenizer import ClipTokenizer
        enc = b["text_encoder"]
        text = enc(torch.as_tensor(ClipTokenizer().tokenize(prompts, enc.cfg.context), dtype=torch.long))
        hist0 = EM.standing_history(b["mvae"], 2)
        for i in range(2):
            conds = [{"text": text[i], "valence": torch.tensor(va[i, 0]), "arousal": torch.tensor(va[i, 1])}] * P
            frames = rollout(b["mvae"], b["priors"], default_schedule(b["config"].diffusion), hist0, conds,
                             torch.stack([z[i] for z in zs]), torch.stack([e[:, i] for e in es]), guidance,
                             affect_steps=6, rescale=0.7)
            feats = b["mvae"].norm.denormalize(frames.reshape(-1, C.NUM_FEATURES)).double().numpy()
            pos, quat, q = F.decode(feats, np.asarray(EM.START), np.asarray(0.0))
            np.testing.assert_allclose(got[i, 1:], np.concatenate([pos, quat, q], 1), rtol=1e-4, atol=1e-4)
            np.testing.assert_allclose(got[i, 0, :7], [0, 0, 0.793, 0, 0, 0, 1])

    def test_the_standing_start_is_still(self):
        b = tiny()
        f = b["mvae"].norm.denormalize(EM.standing_history(b["mvae"], 2)).numpy()
        self.assertEqual(f.shape, (2, C.NUM_FEATURES))
        np.testing.assert_allclose(f[:, F.ROOT_Z], 0.793, atol=1e-6)
        np.testing.assert_allclose(f[:, F.Q], 0.0, atol=1e-6)
        np.testing.assert_allclose(f[:, F.D_ROOT], 0.0, atol=1e-6)
        np.testing.assert_allclose(f[:, F.D_YAW], 0.0, atol=1e-6)


class SinglePriorTest(unittest.TestCase):
    def test_joint_prior_starts_as_the_text_prior(self):
        cfg = C.preset("tiny")
        text = randomize_(LatentPrior(cfg.prior_config("text")), 4).eval()
        joint = LatentPrior(cfg.prior_config(C.JOINT_CONDITION)).eval()
        self.assertEqual(joint.cfg.cond_dim, 514)
        joint.load_state_dict(prior_stage.joint_init_from_text(text.state_dict()))
        g = torch.Generator().manual_seed(3)
        e = torch.randn(2, 512, generator=g)
        va = torch.tensor([[0.9, -0.9], [-0.4, 0.7]])
        hist, z, t = torch.randn(2, 2, 69, generator=g), torch.randn(2, cfg.prior.latent, generator=g), torch.tensor([5, 80])
        torch.testing.assert_close(joint(torch.cat([e, va], 1), t, hist, z), text(e, t, hist, z))
        # ... and its condition columns for valence and arousal are there to learn.
        self.assertEqual(tuple(joint.cond_in.weight.shape), (cfg.prior.d_model, 514))

    def test_joint_condition_batch_is_text_then_valence_arousal(self):
        class W:
            action = torch.tensor([0, 1, 1])
            va = torch.tensor([[0.1, 0.2], [0.3, 0.4], [0.5, 0.6]])
        table = torch.arange(2 * 3 * 512, dtype=torch.float32).reshape(2, 3, 512)
        idx = torch.tensor([2, 0])
        c = prior_stage.condition_batch("joint", W, idx, table, torch.Generator().manual_seed(0))
        t = prior_stage.condition_batch("text", W, idx, table, torch.Generator().manual_seed(0))
        torch.testing.assert_close(c[:, :512], t)
        torch.testing.assert_close(c[:, 512:], W.va[idx])
        with self.assertRaises(ValueError):
            C.PriorConfig(d_model=8, ff=8, heads=2, layers=1, condition="mood")


class AblationFolderTest(unittest.TestCase):
    """pack_single / load_single on a tiny random model, and the shipped weights/ablation-single-prior."""

    def setUp(self):
        import tempfile
        from pamor_train.export import export_model
        self.tmp = tempfile.mkdtemp()
        b = random_model("tiny", 21)
        self.base = os.path.join(self.tmp, "base")
        export_model(b, self.base, source="test")
        joint = randomize_(LatentPrior(b["config"].prior_config(C.JOINT_CONDITION)), 8).eval()
        self.joint = joint
        b["config"].diffusion.guidance = (4.0, 0.0, 0.0)
        run = os.path.join(self.tmp, "run")
        export_model({**b, "priors": {C.JOINT_CONDITION: joint}}, run, source="test",
                     extra={"training": {"from_model": "base"}})
        self.packed = os.path.join(self.tmp, "packed")
        EM.pack_single(run, self.packed)

    def tearDown(self):
        import shutil
        shutil.rmtree(self.tmp)

    def test_packed_prior_joins_its_base(self):
        b = EM.load_single(self.packed, self.base)
        self.assertEqual(list(b["priors"]), [C.JOINT_CONDITION])
        self.assertEqual(tuple(b["config"].diffusion.guidance), (4.0, 0.0, 0.0))
        for (k, x), y in zip(b["priors"]["joint"].state_dict().items(), self.joint.state_dict().values()):
            torch.testing.assert_close(x, y, msg=k)

    def test_another_base_or_changed_bytes_are_refused(self):
        from pamor_train.export import export_model
        other = os.path.join(self.tmp, "other")
        export_model(random_model("tiny", 22), other, source="test")
        with self.assertRaisesRegex(ValueError, "another mvae"):
            EM.load_single(self.packed, other)
        path = os.path.join(self.packed, "prior_joint.safetensors")
        with open(path, "rb") as f:
            data = bytearray(f.read())
        data[-9] ^= 1
        with open(path, "wb") as f:
            f.write(bytes(data))
        with self.assertRaisesRegex(ValueError, "SHA-256"):
            EM.load_single(self.packed, self.base)
        with self.assertRaisesRegex(ValueError, "no joint prior"):
            EM.load_single(self.base, self.base)

    def test_the_shipped_ablation_loads_with_the_shipped_model(self):
        here = os.path.dirname(__file__)
        b = EM.load_single(os.path.join(here, "..", "..", "weights", "ablation-single-prior"),
                           os.path.join(here, "..", "..", "weights", "pamor-small"))
        self.assertEqual(b["priors"]["joint"].cfg.cond_dim, 514)


class ArithmeticTest(unittest.TestCase):
    def test_jerk_of_a_cubic_by_hand(self):
        # q = c k^3 per frame k: the third difference is 6 c, times fps^3 = 8000.
        k = np.arange(10, dtype=np.float64)
        w = np.zeros((1, 10, C.NUM_FEATURES), np.float32)
        w[0, :, F.Q] = (0.001 * k ** 3)[:, None]
        self.assertAlmostEqual(EM.jerk_median(w), 6 * 0.001 * 8000, places=3)

    def test_interval_is_196_sd_over_root_n(self):
        s = EM.summarize([{"fid": 1.0, "accuracy_per_class": {0: 1.0}}, {"fid": 2.0, "accuracy_per_class": {0: 0.0}},
                          {"fid": 3.0, "accuracy_per_class": {0: 0.5}}])
        self.assertAlmostEqual(s["fid"]["mean"], 2.0)
        self.assertAlmostEqual(s["fid"]["ci95"], 1.96 * 1.0 / math.sqrt(3))
        self.assertAlmostEqual(s["accuracy_per_class"][0], 0.5)

    def test_bad_rollouts_are_refused(self):
        good = np.zeros((41, 36))
        good[:, 6] = 1.0
        good[:, 2] = 0.79
        self.assertEqual(EM.window_features(good, 40).shape, (40, 69))
        with self.assertRaisesRegex(ValueError, "cannot give"):
            EM.window_features(good[:30], 40)
        bad = good.copy()
        bad[20, 9] = np.nan
        with self.assertRaisesRegex(ValueError, "non-finite"):
            EM.window_features(bad, 40)


if __name__ == "__main__":
    unittest.main()

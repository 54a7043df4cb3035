"""Golden-vector file: internal consistency, and a float32 rerun agrees with the float64 reference."""
import os
import subprocess
import sys
import tempfile
import unittest

import numpy as np
import torch

from pamor_train import safetensors_io as st
from pamor_train.diffusion import default_schedule
from pamor_train.export import load_model
from pamor_train.generate import rollout

TRAINING = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))


class GoldenTest(unittest.TestCase):
    @classmethod
    def setUpClass(cls):
        cls.tmp = tempfile.TemporaryDirectory()
        cls.model = os.path.join(cls.tmp.name, "model")
        cls.path = os.path.join(cls.tmp.name, "golden.safetensors")
        r = subprocess.run([sys.executable, "-m", "pamor_train.golden", "--preset", "tiny", "--random-seed", "5",
                            "--model-out", cls.model, "--out", cls.path],
                           cwd=TRAINING, capture_output=True, text=True, timeout=300)
        assert r.returncode == 0, r.stderr
        cls.g, cls.meta = st.load(cls.path)

    @classmethod
    def tearDownClass(cls):
        cls.tmp.cleanup()

    def test_contents(self):
        g = self.g
        self.assertEqual(self.meta["dtype"], "float64")
        self.assertEqual(g["rollout.z0_hat"].shape, (3, 10, 128))
        self.assertEqual(g["rollout.eps"].shape, (3, 10, 128))
        self.assertEqual(g["rollout.frames"].shape, (3, 8, 69))
        self.assertEqual(g["schedule.timesteps"].tolist(), list(range(0, 100, 11)))
        self.assertEqual(g["text.ids"][0, :7].tolist(), [49406, 320, 1125, 539, 320, 2368, 49407])
        self.assertTrue(np.array_equal(g["rollout.latent"], g["rollout.z"][:, 0]))
        # The feature clip exercises both contact states of each foot and a yaw wrap.
        f = g["features.encoded"]
        self.assertEqual((g["features.motion"].shape, g["features.keypoints"].shape, f.shape), ((12, 36), (12, 14, 3), (11, 69)))
        for col in (5, 6):
            self.assertEqual(set(f[:, col].tolist()), {0.0, 1.0})
        # Conditions change between primitives.
        self.assertEqual(len(set(g["rollout.valence"].tolist())), 3)

    def test_steps_follow_the_posterior(self):
        g = self.g
        c0, ct, sig = g["schedule.coef_x0"], g["schedule.coef_xt"], g["schedule.sigma"]
        for p in range(3):
            z = g["rollout.z_T"][p]
            for k in range(9, -1, -1):
                z = c0[k] * g["rollout.z0_hat"][p, k] + ct[k] * z + (sig[k] * g["rollout.eps"][p, k] if k else 0)
                self.assertTrue(np.allclose(z, g["rollout.z"][p, k], rtol=0, atol=1e-12), (p, k))

    def test_first_step_composes_the_traced_priors(self):
        g = self.g
        out = {n: g[f"prior.{n}.trace.output"] for n in ("text", "valence", "arousal")}
        lam = g["rollout.guidance"]
        want = out["text"][1] + sum(l * (out[n][0] - out[n][1]) for l, n in zip(lam, ("text", "valence", "arousal")))
        self.assertTrue(np.allclose(g["rollout.z0_hat"][0, 9], want, atol=1e-12))
        # alt0 = (5, 0, 0): same inputs at step 99, affect priors skipped.
        self.assertEqual(g["alt0.guidance"].tolist(), [5.0, 0.0, 0.0])
        self.assertTrue(np.allclose(g["alt0.z0_hat"][0, 9], out["text"][1] + 5 * (out["text"][0] - out["text"][1]), atol=1e-12))
        # alt1 = (0, 0, 2): text base unconditional only.
        self.assertTrue(np.allclose(g["alt1.z0_hat"][0, 9], out["text"][1] + 2 * (out["arousal"][0] - out["arousal"][1]), atol=1e-12))
        # variant0 = (5, 2, 2) with the affect terms on the first 3 steps: its first step is the
        # rollout's; the valence prior ran on k = 9, 8, 7 only.
        self.assertEqual((g["variant0.affect_steps"].tolist(), g["variant0.rescale"].tolist()), ([3], [0.0]))
        self.assertTrue(np.array_equal(g["variant0.z0_hat"][0, 9], g["rollout.z0_hat"][0, 9]))
        self.assertEqual(g["variant0.valence_calls"].tolist(), [[0] * 7 + [1] * 3] * 2)
        # variant1 = (5, 2, 2) rescaled by phi = 0.7 towards the text prior's conditional spread.
        z, ref = g["rollout.z0_hat"][0, 9], out["text"][0]
        self.assertTrue(np.allclose(g["variant1.z0_hat"][0, 9], 0.7 * z * ref.std() / z.std() + 0.3 * z, rtol=0, atol=1e-12))
        # The decoder trace is primitive 0's decode.
        self.assertTrue(np.allclose(g["mvae.decoder.output"][0], g["rollout.frames_norm"][0], atol=1e-12))

    def test_float32_rerun_matches(self):
        g = self.g
        b = load_model(self.model)
        conds = [{"text": torch.from_numpy(g["rollout.text_embedding"][p]).float(),
                  "valence": torch.tensor(float(g["rollout.valence"][p])),
                  "arousal": torch.tensor(float(g["rollout.arousal"][p]))} for p in range(3)]
        f = lambda k: torch.from_numpy(g[k]).float()
        frames = rollout(b["mvae"], b["priors"], default_schedule(), f("rollout.history"), conds,
                         f("rollout.z_T"), f("rollout.eps"), tuple(g["rollout.guidance"]))
        self.assertLess(np.abs(frames.numpy() - g["rollout.frames_norm"]).max(), 1e-4)
        with torch.no_grad():
            emb = b["text_encoder"](torch.from_numpy(g["text.ids"]))
        self.assertLess(np.abs(emb.numpy() - g["text.embedding"]).max(), 1e-5)

    def test_stored_selftest_is_checked_against_pytorch(self):
        import shutil
        from pamor_train.golden import SELFTEST_FILE, add_selftest, check_selftest
        model = os.path.join(self.tmp.name, "selftest-model")
        shutil.copytree(self.model, model)
        add_selftest(model)
        self.assertEqual(check_selftest(model), 0.0)
        # A stored vector that is not what PyTorch computes from these weights is caught.
        path = os.path.join(model, SELFTEST_FILE)
        tensors, meta = st.load(path)
        tensors["rollout.frames"] = tensors["rollout.frames"].copy()
        tensors["rollout.frames"][1, 2, 3] += 1e-3
        st.save(path, tensors, meta)
        with self.assertRaisesRegex(ValueError, "rollout.frames: relative difference"):
            check_selftest(model)


if __name__ == "__main__":
    unittest.main()

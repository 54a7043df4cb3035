"""Composer and sampler: guidance formula, prior skipping, injected noise, rollout."""
import unittest

import torch

from pamor_train import config as C
from pamor_train.diffusion import Composer, default_schedule, sample
from pamor_train.generate import rollout
from pamor_train.mvae import MotionVAE
from pamor_train.prior import LatentPrior
from pamor_train.randomize import randomize_


class StubPrior(torch.nn.Module):
    """Returns `cond_value` for conditional rows and `uncond_value` for unconditional ones; logs batches."""

    def __init__(self, cond_value, uncond_value):
        super().__init__()
        self.c, self.u = cond_value, uncond_value
        self.batches = []

    def forward(self, cond, step, history, z_t, uncond=None, trace=None):
        b = z_t.shape[0]
        self.batches.append(b)
        if cond is None:
            return torch.full((b, z_t.shape[1]), self.u, dtype=z_t.dtype)
        rows = [torch.full((z_t.shape[1],), self.u if uncond[i] else self.c, dtype=z_t.dtype) for i in range(b)]
        return torch.stack(rows)


def stubs():
    return {"text": StubPrior(3.0, 1.0), "valence": StubPrior(10.0, 4.0), "arousal": StubPrior(-2.0, 5.0)}


CONDS = {"text": torch.zeros(512), "valence": torch.tensor(0.5), "arousal": torch.tensor(-0.5)}


class ComposerTest(unittest.TestCase):
    def compose(self, guidance):
        priors = stubs()
        out = Composer(priors, guidance)(CONDS, 99, torch.zeros(2, 69), torch.zeros(128))
        return out[0].item(), {k: p.batches for k, p in priors.items()}

    def test_formula(self):
        # 1 + 5 (3 - 1) + 2 (10 - 4) + 2 (-2 - 5) = 1 + 10 + 12 - 14 = 9
        value, batches = self.compose((5, 2, 2))
        self.assertEqual(value, 9.0)
        self.assertEqual(batches, {"text": [2], "valence": [2], "arousal": [2]})

    def test_zero_weight_priors_are_skipped(self):
        value, batches = self.compose((5, 0, 2))
        self.assertEqual(value, 1 + 10 - 14)
        self.assertEqual(batches, {"text": [2], "valence": [], "arousal": [2]})
        value, batches = self.compose((5, 0, 0))
        self.assertEqual(value, 11.0)
        self.assertEqual(batches, {"text": [2], "valence": [], "arousal": []})

    def test_text_base_runs_at_batch_one_without_text_guidance(self):
        value, batches = self.compose((0, 2, 0))
        self.assertEqual(value, 1 + 12)  # the text prior's unconditional output is the base
        self.assertEqual(batches, {"text": [1], "valence": [2], "arousal": []})
        value, batches = self.compose((0, 0, 0))
        self.assertEqual(value, 1.0)
        self.assertEqual(batches, {"text": [1], "valence": [], "arousal": []})


class SamplerTest(unittest.TestCase):
    def test_constant_prediction_is_returned_and_eps0_unused(self):
        s = default_schedule()
        const = torch.linspace(-1, 1, 128, dtype=torch.float64)
        composer = lambda conds, step, h, z: const
        z_T = torch.randn(128, dtype=torch.float64)
        eps = torch.randn(10, 128, dtype=torch.float64)
        rec = {}
        out = sample(composer, None, None, z_T, eps, s, rec)
        # Step k = 0 has coef_x0 = 1, coef_xt = 0 and no noise: the output is the last prediction.
        self.assertTrue(torch.equal(out, const))
        eps2 = eps.clone()
        eps2[0] += 100.0
        self.assertTrue(torch.equal(sample(composer, None, None, z_T, eps2, s), out))
        # The noise of step 5 does enter z after step 5 (sigma_5 > 0).
        eps3 = eps.clone()
        eps3[5] += 1.0
        rec3 = {}
        sample(composer, None, None, z_T, eps3, s, rec3)
        self.assertAlmostEqual((rec3["z"][5] - rec["z"][5])[0].item(), s.sigma[5], places=12)

    def test_network_sees_original_steps_in_order(self):
        seen = []
        composer = lambda conds, step, h, z: seen.append(step) or torch.zeros(128)
        sample(composer, None, None, torch.zeros(128), torch.zeros(10, 128), default_schedule())
        self.assertEqual(seen, [99, 88, 77, 66, 55, 44, 33, 22, 11, 0])

    def test_rollout_with_real_priors_skips_affect_priors(self):
        cfg = C.preset("tiny")
        mvae = randomize_(MotionVAE(cfg.mvae), 1).eval()
        priors = {c: randomize_(LatentPrior(cfg.prior_config(c)), 2 + i).eval() for i, c in enumerate(C.PRIOR_CONDITIONS)}
        calls = {c: 0 for c in priors}
        for c, p in priors.items():
            p.register_forward_hook(lambda m, i, o, c=c: calls.__setitem__(c, calls[c] + 1))
        conds = [dict(CONDS), dict(CONDS)]
        z_T, eps = torch.randn(2, 128), torch.randn(2, 10, 128)
        record = []
        frames = rollout(mvae, priors, default_schedule(), torch.randn(2, 69), conds, z_T, eps, (5, 0, 0), record)
        self.assertEqual(frames.shape, (2, 8, 69))
        self.assertEqual(calls, {"text": 20, "valence": 0, "arousal": 0})
        self.assertEqual(record[0]["calls"], [("text", 2)] * 10)
        # The second primitive's history is the first one's last two frames.
        self.assertTrue(torch.equal(record[1]["history"], frames[0, -2:]))
        # Guidance on valence changes the result; the skipped configuration equals lambda_v = 0 exactly.
        again = rollout(mvae, priors, default_schedule(), record[0]["history"], conds, z_T, eps, (5, 0, 0))
        self.assertTrue(torch.equal(again, frames))
        other = rollout(mvae, priors, default_schedule(), record[0]["history"], conds, z_T, eps, (5, 2, 0))
        self.assertFalse(torch.allclose(other, frames))


if __name__ == "__main__":
    unittest.main()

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


class GuidanceVariantsTest(unittest.TestCase):
    """affect_steps and rescale (diffusion.Composer; the C++ composer is tested against these)."""

    def test_affect_terms_on_the_first_steps_only(self):
        priors = stubs()
        composer = Composer(priors, (5, 2, 2), affect_steps=3)
        values = {}
        for k in range(9, -1, -1):
            values[k] = composer(CONDS, 11 * k, torch.zeros(2, 69), torch.zeros(128), k=k)[0].item()
        self.assertEqual({k: v for k, v in values.items() if k >= 7}, {9: 9.0, 8: 9.0, 7: 9.0})
        self.assertEqual({v for k, v in values.items() if k < 7}, {11.0})  # lambda_v = lambda_a = 0
        self.assertEqual(priors["valence"].batches, [2, 2, 2])
        self.assertEqual(priors["arousal"].batches, [2, 2, 2])
        self.assertEqual(priors["text"].batches, [2] * 10)
        # k omitted: the noisiest step, where the affect terms always apply.
        self.assertEqual(Composer(stubs(), (5, 2, 2), affect_steps=1)(CONDS, 99, torch.zeros(2, 69), torch.zeros(128))[0].item(), 9.0)

    def test_sampler_passes_k(self):
        priors = stubs()
        composer = Composer(priors, (5, 2, 0), affect_steps=4)
        sample(composer, CONDS, torch.zeros(2, 69), torch.zeros(128), torch.zeros(10, 128), default_schedule())
        self.assertEqual([name for name, _ in composer.calls].count("valence"), 4)
        self.assertEqual(composer.calls[:2], [("text", 2), ("valence", 2)])
        self.assertEqual(composer.calls[-1], ("text", 2))

    def test_rescale(self):
        class Ramp(torch.nn.Module):  # a conditional and an unconditional row of different spread
            def __init__(self, c, u):
                super().__init__()
                self.c, self.u = c, u

            def forward(self, cond, step, history, z_t, uncond=None, trace=None):
                if cond is None:
                    return self.u[None].expand(z_t.shape[0], -1)
                return torch.stack([self.u if uncond[i] else self.c for i in range(z_t.shape[0])])

        gen = torch.Generator().manual_seed(0)
        r = lambda: torch.randn(128, generator=gen, dtype=torch.float64)
        priors = {"text": Ramp(r(), r()), "valence": Ramp(r(), r()), "arousal": Ramp(r(), r())}
        args = (CONDS, 99, torch.zeros(2, 69), torch.zeros(128, dtype=torch.float64))
        for lam in ((5, 2, 2), (0, 2, 2)):
            plain = Composer(priors, lam)(*args)
            ref = priors["text"].c if lam[0] else priors["text"].u
            self.assertTrue(torch.equal(Composer(priors, lam, rescale=0.0)(*args), plain))
            full = Composer(priors, lam, rescale=1.0)(*args)
            self.assertAlmostEqual(full.std(unbiased=False).item(), ref.std(unbiased=False).item(), places=12)
            self.assertTrue(torch.allclose(full / plain, (full / plain)[0].expand(128)))  # a scaling of z
            half = Composer(priors, lam, rescale=0.5)(*args)
            self.assertTrue(torch.allclose(half, 0.5 * full + 0.5 * plain, rtol=0, atol=1e-12))
        # A constant prediction (std 0) is left as it is.
        self.assertEqual(Composer(stubs(), (5, 2, 2), rescale=1.0)(*args[:3], torch.zeros(128))[0].item(), 9.0)

    def test_bad_variants_are_refused(self):
        for kw in ({"affect_steps": 0}, {"affect_steps": 11}, {"affect_steps": 2.5}, {"rescale": -0.1}, {"rescale": 1.5}):
            with self.assertRaises(ValueError, msg=kw):
                Composer(stubs(), (5, 2, 2), **kw)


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

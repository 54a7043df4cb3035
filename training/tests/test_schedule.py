"""Cosine schedule and respacing against values worked by hand."""
import math
import unittest

import numpy as np

from pamor_train.diffusion import cosine_alphas_cumprod, default_schedule, respace, respaced_timesteps


class ScheduleTest(unittest.TestCase):
    def setUp(self):
        self.abar = cosine_alphas_cumprod(100, 0.008, 0.999)

    def test_first_value_by_hand(self):
        # f(u) = cos^2((u + s)/(1 + s) * pi/2), s = 0.008, T = 100:
        #   a(0)    = 0.008/1.008 * pi/2 = 0.0124666, sin^2 = 0.00015541 -> f(0)    = 0.99984459
        #   a(0.01) = 0.018/1.008 * pi/2 = 0.0280499, sin^2 = 0.00078659 -> f(0.01) = 0.99921341
        #   abar_0 = f(0.01)/f(0) = 0.99921341 / 0.99984459 = 0.99936872
        self.assertAlmostEqual(self.abar[0], 0.99936872, delta=2e-8)

    def test_step_11_by_hand(self):
        # a(0.12) = 0.128/1.008 * pi/2 = 0.1994662, cos = 0.9801725, cos^2 = 0.9607381
        # abar_11 = 0.9607381 / 0.99984459 = 0.9608874 (no beta is clipped before the last step)
        self.assertAlmostEqual(self.abar[11], 0.9608874, delta=2e-7)

    def test_last_beta_is_clipped(self):
        # f(1) = cos^2(pi/2) = 0, so beta_99 = 1 is clipped to 0.999: abar_99 = abar_98 * 0.001.
        self.assertAlmostEqual(self.abar[99] / self.abar[98], 0.001, places=12)
        # abar_98 = f(0.99)/f(0): a = 0.998/1.008 * pi/2 = 1.5551792, cos^2 = 0.00024282 / 0.99984459
        self.assertAlmostEqual(self.abar[98], 0.00024286, delta=2e-8)
        betas = 1 - self.abar / np.concatenate([[1.0], self.abar[:-1]])
        self.assertTrue(np.all(betas[:-1] < 0.999))
        self.assertTrue(np.all(np.diff(self.abar) < 0))
        self.assertEqual(self.abar.dtype, np.float64)

    def test_respaced_steps(self):
        self.assertEqual(respaced_timesteps(100, 10).tolist(), [0, 11, 22, 33, 44, 55, 66, 77, 88, 99])
        with self.assertRaises(ValueError):
            respaced_timesteps(100, 7)

    def test_respaced_posterior(self):
        s = default_schedule()
        a = self.abar
        # beta'_0 = 1 - abar_0; beta'_1 = 1 - abar_11 / abar_0.
        self.assertAlmostEqual(s.betas[0], 1 - 0.99936872, delta=2e-8)
        self.assertAlmostEqual(s.betas[1], 1 - 0.9608874 / 0.99936872, delta=3e-7)
        # k = 0 returns the predicted x0 itself, with no variance.
        self.assertEqual(s.coef_x0[0], 1.0)
        self.assertEqual(s.coef_xt[0], 0.0)
        self.assertEqual(s.variance[0], 0.0)
        # Posterior of a noise-free z_k = sqrt(abar_k) z0 is centred on sqrt(abar_{k-1}) z0.
        for k in range(1, 10):
            mean = s.coef_x0[k] + s.coef_xt[k] * math.sqrt(a[11 * k])
            self.assertAlmostEqual(mean, math.sqrt(a[11 * (k - 1)]), places=12)
            # Fixed-small variance: beta'_k (1 - abar_{k-1}) / (1 - abar_k), by hand at k = 1 below.
        b1 = 1 - a[11] / a[0]
        self.assertAlmostEqual(s.variance[1], b1 * (1 - a[0]) / (1 - a[11]), places=15)
        # Respacing the full schedule over every step gives back the original betas.
        full = respace(a, np.arange(100))
        self.assertTrue(np.allclose(np.cumprod(1 - full.betas), a, rtol=0, atol=1e-15))


if __name__ == "__main__":
    unittest.main()

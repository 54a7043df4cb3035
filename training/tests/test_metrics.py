"""The text-to-motion metrics (pamor_train/metrics.py) against values worked by hand, the general
(non-symmetric) matrix square root, and what random embeddings must give by chance."""
import math
import unittest

import numpy as np

from pamor_train import metrics as M


class FidTest(unittest.TestCase):
    def test_identical_sets_are_zero(self):
        x = np.random.default_rng(1).normal(size=(200, 8))
        self.assertAlmostEqual(M.fid(x, x), 0.0, places=9)

    def test_one_dimension_by_hand(self):
        # real {0, 2}: mean 1, unbiased variance 2; generated {3, 5, 7}: mean 5, variance 4.
        # (1 - 5)^2 + 2 + 4 - 2 sqrt(2 * 4) = 22 - 4 sqrt(2) = 16.343146
        self.assertAlmostEqual(M.fid([[0.0], [2.0]], [[3.0], [5.0], [7.0]]), 22 - 4 * math.sqrt(2), places=9)

    def test_swapped_axes_by_hand(self):
        # (+-p, 0), (0, +-q) have mean 0 and unbiased covariance diag(2p^2/3, 2q^2/3):
        # diag(1, 4) against diag(4, 1): 5 + 5 - 2 (sqrt(1 * 4) + sqrt(4 * 1)) = 2.
        def cross(p, q):
            return [[p, 0.0], [-p, 0.0], [0.0, q], [0.0, -q]]
        a = cross(math.sqrt(1.5), math.sqrt(6.0))
        b = cross(math.sqrt(6.0), math.sqrt(1.5))
        self.assertAlmostEqual(M.fid(a, b), 2.0, places=9)

    def test_against_the_general_square_root(self):
        # Covariances that do not commute: the textbook formula, tr sqrt(S_a S_b) from the
        # eigendecomposition of the (non-symmetric) product, V diag(sqrt(w)) V^-1.
        rng = np.random.default_rng(2)
        a = rng.normal(size=(300, 5)) @ rng.normal(size=(5, 5))
        b = rng.normal(size=(250, 5)) @ rng.normal(size=(5, 5)) + 0.5
        sa, sb = np.cov(a, rowvar=False), np.cov(b, rowvar=False)
        w, v = np.linalg.eig(sa @ sb)
        root = v @ np.diag(np.sqrt(w.astype(complex))) @ np.linalg.inv(v)
        want = np.sum((a.mean(0) - b.mean(0)) ** 2) + np.trace(sa + sb) - 2 * np.real(np.trace(root))
        self.assertAlmostEqual(M.fid(a, b), want, places=6)

    def test_refuses_bad_input(self):
        with self.assertRaises(ValueError):
            M.fid([[0.0, 1.0], [1.0, 0.0]], [[0.0], [1.0]])  # dimensions differ
        with self.assertRaises(ValueError):
            M.fid([[0.0]], [[1.0], [2.0]])  # one sample has no covariance
        with self.assertRaises(ValueError):
            M.fid([[0.0], [float("nan")]], [[1.0], [2.0]])


class RPrecisionTest(unittest.TestCase):
    def test_perfect_embedding_is_one(self):
        x = np.random.default_rng(3).normal(size=(64, 4))
        self.assertEqual(M.r_precision(x, x), {1: 1.0, 2: 1.0, 3: 1.0})

    def test_ranks_by_hand(self):
        # Groups of 4 on a line: motions 0 1 2 3, texts 0 3 1 2. Motion 0's own text is nearest
        # (rank 0); motion 1's (at 3) is the farthest (rank 3); motion 2's (at 1) has texts 1 and 2
        # as near (rank 2, a tie counts against it); motion 3's (at 2) has text 3 nearer (rank 1).
        m = [[0.0], [1.0], [2.0], [3.0]]
        t = [[0.0], [3.0], [1.0], [2.0]]
        self.assertEqual(M.r_precision(m, t, top_k=(1, 2, 3), group=4), {1: 0.25, 2: 0.5, 3: 0.75})

    def test_random_embeddings_score_chance(self):
        # 100 groups of 32 unrelated pairs: R@k near k / 32 (1 / 32 = 0.031, 3 / 32 = 0.094).
        rng = np.random.default_rng(4)
        r = M.r_precision(rng.normal(size=(3200, 16)), rng.normal(size=(3200, 16)))
        self.assertLess(abs(r[1] - 1 / 32), 0.012)
        self.assertLess(abs(r[3] - 3 / 32), 0.02)

    def test_ties_do_not_count(self):
        same = np.zeros((32, 3))
        self.assertEqual(M.r_precision(same, same)[3], 0.0)

    def test_last_incomplete_group_is_left_out(self):
        x = np.random.default_rng(5).normal(size=(40, 4))
        t = x.copy()
        t[32:] = 0.0  # the 8 pairs past the first group would be misses
        self.assertEqual(M.r_precision(x, t)[1], 1.0)
        with self.assertRaises(ValueError):
            M.r_precision(x[:31], t[:31])


class DistancesTest(unittest.TestCase):
    def test_matching_distance_by_hand(self):
        # |(0,0) - (3,4)| = 5 and |(1,1) - (1,1)| = 0: mean 2.5
        self.assertAlmostEqual(M.matching_distance([[0, 0], [1, 1]], [[3, 4], [1, 1]]), 2.5)

    def test_diversity(self):
        rng = np.random.default_rng(6)
        self.assertEqual(M.diversity(np.ones((300, 4))), 0.0)
        x = rng.normal(size=(3000, 16))
        # independent N(0, I_16) points: E|x - y| = sqrt(2) E[chi_16] = sqrt(2) * 3.9399 = 5.572
        chi16 = math.sqrt(2) * math.gamma(8.5) / math.gamma(8)
        self.assertAlmostEqual(M.diversity(x, rng=np.random.default_rng(7)), math.sqrt(2) * chi16, delta=0.15)
        # distances scale with the embedding
        self.assertAlmostEqual(M.diversity(3 * x, rng=np.random.default_rng(8)), 3 * M.diversity(x, rng=np.random.default_rng(8)))
        with self.assertRaises(ValueError):
            M.diversity(x[:299])

    def test_multimodality(self):
        self.assertEqual(M.multimodality([np.ones((10, 3)), np.zeros((12, 3))]), 0.0)
        rng = np.random.default_rng(9)
        groups = [rng.normal(size=(200, 16)) for _ in range(40)]
        chi16 = math.sqrt(2) * math.gamma(8.5) / math.gamma(8)
        self.assertAlmostEqual(M.multimodality(groups, rng=np.random.default_rng(10)), math.sqrt(2) * chi16, delta=0.3)
        with self.assertRaises(ValueError):
            M.multimodality([np.ones((9, 3))])

    def test_accuracy(self):
        self.assertEqual(M.accuracy([0, 1, 2, 2], [0, 1, 1, 2]), 0.75)
        with self.assertRaises(ValueError):
            M.accuracy([0, 1], [0])


if __name__ == "__main__":
    unittest.main()

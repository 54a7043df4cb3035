"""The corpus builder's own pieces: the stratified split, segment cutting, chaining, window labels."""
import math
import unittest
from collections import Counter

import numpy as np

from pamor_train.corpus import actions, motion as mo, split, store


def clip(n, yaw=0.0, x0=0.0, seed=0):
    """A synthetic walking clip: moves along its heading, joints wiggle."""
    rng = np.random.default_rng(seed)
    m = np.zeros((n, 36))
    t = np.arange(n)
    m[:, 0] = x0 + 0.05 * t * math.cos(yaw)
    m[:, 1] = 0.05 * t * math.sin(yaw)
    m[:, 2] = 0.79 + 0.01 * np.sin(t)
    m[:, 3:7] = mo.yaw_quat(np.full(n, yaw))
    m[:, 7:] = 0.2 * np.sin(t[:, None] * 0.3 + rng.uniform(0, 6, 29))
    return m


class SplitTest(unittest.TestCase):
    def takes(self):
        out = []
        for action in range(4):
            for style in range(7):
                for k in range(31 + 7 * action):       # DS-2-like cells with many takes
                    out.append((f"a{action}_s{style}_{k:03d}", f"ds2/a{action}", f"s{style}"))
            for style in range(15):                    # DS-1-like cells with one take each
                out.append((f"b{action}_s{style}_001", f"ds1/b{action}", f"s{style}"))
        return out

    def test_quota_per_group_and_cell(self):
        takes = self.takes()
        sides = split.split_takes(takes, 0.2, seed=7)
        self.assertEqual(set(sides), {t for t, _, _ in takes})
        by_group, by_cell = Counter(), Counter()
        for t, g, c in takes:
            if sides[t] == "held_out":
                by_group[g] += 1
                by_cell[(g, c)] += 1
        for action in range(4):
            n_cell = 31 + 7 * action
            self.assertEqual(by_group[f"ds2/a{action}"], round(0.2 * 7 * n_cell))
            for style in range(7):  # every style within one take of its 20 %
                self.assertLessEqual(abs(by_cell[(f"ds2/a{action}", f"s{style}")] - 0.2 * n_cell), 1.0)
            self.assertEqual(by_group[f"ds1/b{action}"], 3)  # round(0.2 * 15)

    def test_deterministic_and_seed_dependent(self):
        takes = self.takes()
        a = split.split_takes(takes, 0.2, seed=1)
        self.assertEqual(a, split.split_takes(list(reversed(takes)), 0.2, seed=1))
        self.assertNotEqual(a, split.split_takes(takes, 0.2, seed=2))

    def test_held_out_styles_vary_across_ds1_actions(self):
        sides = split.split_takes(self.takes(), 0.2, seed=3)
        chosen = [frozenset(t for t in sides if t.startswith(f"b{a}_") and sides[t] == "held_out") for a in range(4)]
        self.assertGreater(len({frozenset(x.split("_")[1] for x in c) for c in chosen}), 1)


class MotionTest(unittest.TestCase):
    def test_cut_segments(self):
        self.assertEqual([len(p) for p in mo.cut_segments(clip(370), 160, 40)], [160, 160, 50])
        self.assertEqual([len(p) for p in mo.cut_segments(clip(360), 160, 40)], [160, 160, 40])
        self.assertEqual([len(p) for p in mo.cut_segments(clip(359), 160, 40)], [160, 160])

    def test_yaw_and_reroot(self):
        a = clip(30, yaw=0.3)
        self.assertAlmostEqual(float(mo.yaw(a[0, 3:7])), 0.3, places=12)
        b = mo.reroot(clip(20, yaw=-1.0, x0=5.0), np.array([1.0, 2.0]), 2.5)
        np.testing.assert_allclose(b[0, 0:2], [1.0, 2.0], atol=1e-12)
        np.testing.assert_allclose(mo.yaw(b[:, 3:7]), 2.5, atol=1e-12)
        step = b[1, 0:2] - b[0, 0:2]   # still walks straight ahead along its new heading
        np.testing.assert_allclose(step / np.linalg.norm(step), [math.cos(2.5), math.sin(2.5)], atol=1e-12)
        np.testing.assert_allclose(b[:, 7:], clip(20, yaw=-1.0, x0=5.0)[:, 7:])

    def test_chain_is_continuous_and_ranges_hold_the_segments(self):
        segs = [clip(25, yaw=0.0, seed=1), clip(30, yaw=2.0, x0=3.0, seed=2), clip(12, yaw=-0.5, seed=3)]
        m, ranges = mo.chain(segs, 10)
        self.assertEqual(len(m), 25 + 30 + 12 + 2 * 10)
        self.assertEqual(ranges, [(0, 25), (35, 65), (75, 87)])
        for seg, (s, e) in zip(segs, ranges):
            np.testing.assert_allclose(m[s:e, 7:], seg[:, 7:])          # joints untouched
            np.testing.assert_allclose(m[s:e, 2], seg[:, 2])            # height untouched
        # No jumps: the largest per-frame change across a join is no larger than inside the segments.
        d = np.abs(np.diff(m[:, 7:], axis=0)).max(axis=1)
        inside = max(np.abs(np.diff(s[:, 7:], axis=0)).max() for s in segs)
        self.assertLessEqual(d.max(), inside + 1e-9)
        self.assertLess(np.linalg.norm(np.diff(m[:, 0:2], axis=0), axis=1).max(), 0.05 + 1e-9)
        np.testing.assert_allclose(np.linalg.norm(m[:, 3:7], axis=1), 1.0, atol=1e-12)

    def test_slerp_endpoints_and_shortest_arc(self):
        a, b = mo.yaw_quat(np.array(0.2)), -mo.yaw_quat(np.array(1.0))   # -b: same rotation
        q = mo.slerp(a, b, np.array([0.0, 0.5, 1.0]))
        np.testing.assert_allclose(mo.yaw(q), [0.2, 0.6, 1.0], atol=1e-12)


class GroundTest(unittest.TestCase):
    def test_lowest_sole_point_by_hand(self):
        from pamor_train.kinematics import lowest_sole_point
        # Zero pose, pelvis at 0.793 m: the ankle-roll origin is at 0.0361 m (reference sheet, 4
        # decimals); the sole spheres' centres sit 0.03 m below it with radius 0.005 m.
        z = lowest_sole_point(np.array([0, 0, 0.793]), np.array([0, 0, 0, 1.0]), np.zeros(29))
        self.assertAlmostEqual(float(z), 0.0361 - 0.03 - 0.005, delta=1e-4)
        # Pitching the left ankle toes-down by 0.3 rad puts its toe spheres lower.
        q = np.zeros(29)
        q[4] = 0.3
        self.assertLess(float(lowest_sole_point(np.array([0, 0, 0.793]), np.array([0, 0, 0, 1.0]), q)), float(z) - 0.02)

    def test_lift_out_of_ground(self):
        from pamor_train.kinematics import lowest_sole_point
        m = np.zeros((12, 36))
        m[:, 2] = 0.7925
        m[:, 6] = 1.0
        m[5:8, 7 + 4] = 0.4   # left ankle pitched: toes into the floor on frames 5..7
        depth = -lowest_sole_point(m[:, 0:3], m[:, 3:7], m[:, 7:])
        self.assertGreater(depth[6], 0.03)
        out = mo.lift_out_of_ground(m, lowest_sole_point)
        self.assertGreaterEqual(float(lowest_sole_point(out[:, 0:3], out[:, 3:7], out[:, 7:]).min()), -1e-12)
        np.testing.assert_array_equal(out[:, 3:], m[:, 3:])          # only the height moved
        np.testing.assert_array_equal(out[[0, 11], 2], m[[0, 11], 2])  # beyond the kernel: untouched
        self.assertLessEqual(np.abs(np.diff(out[:, 2])).max(), depth.max() / 4 + 1e-12)  # spread, not a jump


class WindowLabelTest(unittest.TestCase):
    def test_mean_over_future_frames(self):
        rng = np.random.default_rng(5)
        va = rng.normal(size=(23, 2))
        va[:2] = np.nan
        starts, lab = store.window_labels(va, 23)
        self.assertEqual(list(starts), list(range(14)))
        for s in starts:
            np.testing.assert_allclose(lab[s], va[s + 2:s + 10].mean(axis=0), atol=1e-12)
        self.assertEqual(len(store.window_labels(va[:9], 9)[0]), 0)


class ActionsTest(unittest.TestCase):
    def test_shipped_map(self):
        amap = actions.load()
        self.assertGreaterEqual(len(amap.names), 12)
        self.assertEqual(amap.names[amap.lookup("bandai-2", "wave-right-hand")], "wave right hand")
        self.assertIsNone(amap.lookup("bandai-1", "respond"))
        with self.assertRaises(KeyError):
            amap.lookup("bandai-1", "somersault")
        # Prompts name the action, never the manner.
        manner = {"happy", "sad", "angry", "tired", "proud", "slow", "fast", "quick", "energetic", "calm",
                  "excited", "gentle", "jog", "old", "active", "exhausted"}
        for prompts in amap.prompts:
            for p in prompts:
                self.assertFalse(manner & set(p.lower().split()), p)


if __name__ == "__main__":
    unittest.main()

"""docs/design.md §4 features: hand-worked values and encode -> decode round trip."""
import math
import unittest

import numpy as np
import torch

from pamor_train import features as F
from pamor_train.kinematics import keypoints


def quat(yaw, pitch, roll):
    """x, y, z, w of Rz(yaw) Ry(pitch) Rx(roll), by composing the three half-angle quaternions."""
    def mul(a, b):
        ax, ay, az, aw = a
        bx, by, bz, bw = b
        return (aw * bx + ax * bw + ay * bz - az * by, aw * by - ax * bz + ay * bw + az * bx,
                aw * bz + ax * by - ay * bx + az * bw, aw * bw - ax * bx - ay * by - az * bz)
    qz = (0, 0, math.sin(yaw / 2), math.cos(yaw / 2))
    qy = (0, math.sin(pitch / 2), 0, math.cos(pitch / 2))
    qx = (math.sin(roll / 2), 0, 0, math.cos(roll / 2))
    return np.array(mul(mul(qz, qy), qx))


class FeaturesTest(unittest.TestCase):
    def test_zero_pose_keypoints_match_reference_sheet(self):
        # MuJoCo FK of the rev_1_0 model, pelvis at (0, 0, 0.793), 4 decimals (G1 reference sheet).
        k = keypoints(np.array([0, 0, 0.793]), np.array([0, 0, 0, 1.0]), np.zeros(29))
        self.assertTrue(np.allclose(k[6], [0, 0.1185, 0.0361], atol=1e-4))  # left ankle
        self.assertTrue(np.allclose(k[13], [0.1998, -0.1487, 0.8882], atol=1e-4))  # right wrist
        self.assertTrue(np.allclose(k[1], [-0.0039635 + 0.0039563, 0, 0.793 + 0.044 + 0.24778], atol=1e-9))

    def test_hand_worked_frame(self):
        # Frame 0 faces +y (yaw pi/2); frame 1 moved 0.1 m along +y = straight ahead, so in the
        # previous heading frame db = (0.1, 0, dz). Yaw goes 3.1 -> -3.1: d_yaw = 2 pi - 6.2.
        pos = np.array([[0.0, 0.0, 0.793], [0.0, 0.1, 0.80]])
        q = np.zeros((2, 29))
        q[1, 3] = 0.25
        f = F.encode(pos, np.stack([quat(math.pi / 2, 0, 0), quat(math.pi / 2, 0.2, -0.1)]), q, 20.0)
        self.assertEqual(f.shape, (1, 69))
        f = f[0]
        self.assertAlmostEqual(f[F.SIN_ROLL], math.sin(-0.1), places=12)
        self.assertAlmostEqual(f[F.COS_ROLL], math.cos(-0.1), places=12)
        self.assertAlmostEqual(f[F.SIN_PITCH], math.sin(0.2), places=12)
        self.assertAlmostEqual(f[F.D_YAW], 0.0, places=12)
        self.assertTrue(np.allclose(f[F.D_ROOT], [0.1, 0.0, 0.007], atol=1e-12))
        self.assertAlmostEqual(f[F.ROOT_Z], 0.80)
        self.assertEqual(f[F.Q][3], 0.25)
        self.assertEqual(f[F.DQ][3], 0.25)
        f2 = F.encode(pos, np.stack([quat(3.1, 0, 0), quat(-3.1, 0, 0)]), q, 20.0)[0]
        self.assertAlmostEqual(f2[F.D_YAW], 2 * math.pi - 6.2, places=12)

    def test_foot_contact(self):
        # Zero pose at pelvis height 0.793 puts the ankles at 0.0361 m: both in contact when still.
        still = np.array([[0, 0, 0.793], [0, 0, 0.793]])
        rot = np.stack([quat(0, 0, 0)] * 2)
        q = np.zeros((2, 29))
        f = F.encode(still, rot, q, 20.0)[0]
        self.assertEqual((f[F.CONTACT_L], f[F.CONTACT_R]), (1.0, 1.0))
        # Lifted by 0.07 m: ankles at 0.106 > 0.10 m -> no contact.
        f = F.encode(still + [0, 0, 0.07], rot, q, 20.0)[0]
        self.assertEqual((f[F.CONTACT_L], f[F.CONTACT_R]), (0.0, 0.0))
        # Sliding 0.03 m in one frame at 20 Hz = 0.6 m/s > 0.4 m/s -> no contact; 0.015 m = 0.3 m/s -> contact.
        for dx, want in ((0.03, 0.0), (0.015, 1.0)):
            f = F.encode(still + [[0, 0, 0], [dx, 0, 0]], rot, q, 20.0)[0]
            self.assertEqual((f[F.CONTACT_L], f[F.CONTACT_R]), (want, want), dx)

    def test_round_trip_on_a_constructed_motion(self):
        n = 40
        t = np.arange(n) / 20.0
        yaw = 2.5 + 1.5 * t  # crosses +-pi
        pitch, roll = 0.15 * np.sin(3 * t), -0.1 * np.cos(2 * t)
        pos = np.stack([0.4 * np.cos(t), 0.4 * np.sin(t), 0.75 + 0.03 * np.sin(5 * t)], 1)
        rot = np.stack([quat(a, b, c) for a, b, c in zip(yaw, pitch, roll)])
        q = 0.3 * np.sin(0.5 * np.arange(29)[None] + 2 * t[:, None])
        f = F.encode(pos, rot, q, 20.0)
        self.assertEqual(f.shape, (n - 1, 69))
        p2, r2, q2 = F.decode(f, pos[0], yaw[0])
        self.assertLess(np.abs(p2 - pos[1:]).max(), 1e-12)
        self.assertLess(np.abs(q2 - q[1:]).max(), 1e-15)
        # Same rotation: |<q1, q2>| = 1 (q and -q are the same rotation).
        self.assertLess(np.abs(np.abs((r2 * rot[1:]).sum(1)) - 1).max(), 1e-12)

    def test_torch_path_is_differentiable(self):
        f = torch.randn(8, 69, dtype=torch.float64, requires_grad=True)
        pos, rot, q = F.decode(f, torch.zeros(3, dtype=torch.float64), torch.tensor(0.3, dtype=torch.float64))
        (pos.sum() + rot.sum()).backward()
        self.assertTrue(torch.isfinite(f.grad).all())

    def test_bad_rows(self):
        with self.assertRaisesRegex(ValueError, "36 columns"):
            F.split_csv_rows(np.zeros((3, 35)))


if __name__ == "__main__":
    unittest.main()

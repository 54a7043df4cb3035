"""The joint order has one source, pamor_train/g1_joints.py: the training code uses it, and
tools/gen_g1_model.py, regenerated from it and the vendored URDF, writes exactly the committed
include/pamor/robot/g1_model.hpp."""
import os
import subprocess
import sys
import unittest

from pamor_train import g1_joints, kinematics

ROOT = os.path.normpath(os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", ".."))


class G1Joints(unittest.TestCase):
    def test_kinematics_uses_the_one_list(self):
        self.assertIs(kinematics.JOINT_ORDER, g1_joints.JOINT_ORDER)
        self.assertEqual(g1_joints.NUM_JOINTS, 29)
        self.assertEqual(len(set(g1_joints.JOINT_ORDER)), 29)

    def test_generated_header_is_up_to_date(self):
        out = subprocess.run([sys.executable, os.path.join(ROOT, "tools", "gen_g1_model.py"),
                              os.path.join(ROOT, "assets", "g1", "urdf", "g1_29dof_rev_1_0.urdf")],
                             check=True, capture_output=True, timeout=60,
                             env={**os.environ, "PYTHONDONTWRITEBYTECODE": "1"}).stdout
        with open(os.path.join(ROOT, "include", "pamor", "robot", "g1_model.hpp"), "rb") as f:
            self.assertEqual(out, f.read(), "rerun tools/gen_g1_model.py (see its usage line)")


if __name__ == "__main__":
    unittest.main()

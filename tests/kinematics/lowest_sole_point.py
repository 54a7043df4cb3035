"""Prints training/pamor_train/kinematics.py's lowest_sole_point for every row of a motion CSV
(36 columns: root xyz, quaternion xyzw, 29 joint angles), one number per line with 17 digits, for
test_ground_contact to compare with the C++ core's. Run with training/ on the path."""
import sys

import numpy as np

from pamor_train import kinematics as K

m = np.loadtxt(sys.argv[1], delimiter=",", ndmin=2)
for z in K.lowest_sole_point(m[:, 0:3], m[:, 3:7], m[:, 7:]):
    print(f"{z:.17g}")

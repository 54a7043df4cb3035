"""The 69-d per-frame feature vector of docs/design.md §4 (paper eq. 1), encode and decode.

Frame t (from frames t and t-1):
  [sin roll, cos roll, sin pitch, cos pitch, d_yaw, f_L, f_R, db_x, db_y, db_z, b_z, q (29), dq (29)]
with d_yaw wrapped to (-pi, pi], db = Rz(-yaw_{t-1}) (p_t - p_{t-1}), b_z the pelvis height and
f the foot contacts (ankle-roll origin below 0.10 m and its horizontal speed below 0.4 m/s).
One implementation in torch (differentiable, any dtype/device); numpy in gives numpy out.
"""
from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np
import torch

from .kinematics import LEFT_ANKLE, NUM_JOINTS, RIGHT_ANKLE, keypoints, quat_xyzw_to_matrix

NUM_FEATURES = 11 + 2 * NUM_JOINTS  # 69
SIN_ROLL, COS_ROLL, SIN_PITCH, COS_PITCH, D_YAW, CONTACT_L, CONTACT_R = range(7)
D_ROOT = slice(7, 10)
ROOT_Z = 10
Q = slice(11, 11 + NUM_JOINTS)
DQ = slice(11 + NUM_JOINTS, 11 + 2 * NUM_JOINTS)

CONTACT_HEIGHT = 0.10  # m, ankle-roll origin (0.036 m when standing flat)
CONTACT_SPEED = 0.4  # m/s, horizontal


@dataclass
class MotionArrays:
    """A clip as arrays: root_pos [N, 3], root_quat [N, 4] (x, y, z, w), q [N, 29]."""

    root_pos: torch.Tensor
    root_quat: torch.Tensor
    q: torch.Tensor
    fps: float


def wrap_angle(a: torch.Tensor) -> torch.Tensor:
    """To (-pi, pi]."""
    two_pi = 2.0 * math.pi
    a = a - two_pi * torch.floor((a + math.pi) / two_pi)  # [-pi, pi)
    return torch.where(a <= -math.pi, a + two_pi, a)


def yaw_pitch_roll(R: torch.Tensor):
    """R = Rz(yaw) Ry(pitch) Rx(roll), pitch in [-pi/2, pi/2]."""
    pitch = torch.atan2(-R[..., 2, 0], torch.sqrt(R[..., 0, 0] ** 2 + R[..., 1, 0] ** 2))
    yaw = torch.atan2(R[..., 1, 0], R[..., 0, 0])
    roll = torch.atan2(R[..., 2, 1], R[..., 2, 2])
    return yaw, pitch, roll


def ypr_to_quat_xyzw(yaw, pitch, roll) -> torch.Tensor:
    cy, sy = torch.cos(yaw / 2), torch.sin(yaw / 2)
    cp, sp = torch.cos(pitch / 2), torch.sin(pitch / 2)
    cr, sr = torch.cos(roll / 2), torch.sin(roll / 2)
    w = cr * cp * cy + sr * sp * sy
    x = sr * cp * cy - cr * sp * sy
    y = cr * sp * cy + sr * cp * sy
    z = cr * cp * sy - sr * sp * cy
    return torch.stack([x, y, z, w], dim=-1)


def _rotate_z(v: torch.Tensor, angle: torch.Tensor) -> torch.Tensor:
    c, s = torch.cos(angle), torch.sin(angle)
    x, y = v[..., 0], v[..., 1]
    return torch.stack([c * x - s * y, s * x + c * y], dim=-1)


def _tensors(*arrays):
    as_numpy = isinstance(arrays[0], np.ndarray)
    if as_numpy:
        arrays = tuple(torch.as_tensor(np.asarray(a, dtype=np.float64)) for a in arrays)
    return as_numpy, arrays


def encode(root_pos, root_quat, q, fps: float):
    """N frames -> [N-1, 69] features (frame t = 1..N-1)."""
    as_numpy, (root_pos, root_quat, q) = _tensors(root_pos, root_quat, q)
    if root_pos.shape[0] < 2:
        raise ValueError("a clip needs at least 2 frames to give a feature frame")
    R = quat_xyzw_to_matrix(root_quat)
    yaw, pitch, roll = yaw_pitch_roll(R)
    kp = keypoints(root_pos, R, q)
    ankles = kp[:, [LEFT_ANKLE, RIGHT_ANKLE]]  # [N, 2, 3]
    speed = (ankles[1:, :, :2] - ankles[:-1, :, :2]).norm(dim=-1) * fps
    contact = ((ankles[1:, :, 2] < CONTACT_HEIGHT) & (speed < CONTACT_SPEED)).to(q.dtype)
    d_root = root_pos[1:] - root_pos[:-1]
    d_xy = _rotate_z(d_root, -yaw[:-1])
    feats = torch.cat([
        torch.stack([torch.sin(roll[1:]), torch.cos(roll[1:]), torch.sin(pitch[1:]), torch.cos(pitch[1:]),
                     wrap_angle(yaw[1:] - yaw[:-1])], dim=-1),
        contact,
        d_xy, d_root[:, 2:3],
        root_pos[1:, 2:3],
        q[1:], q[1:] - q[:-1],
    ], dim=-1)
    return feats.numpy() if as_numpy else feats


def decode(features, start_pos, start_yaw):
    """Integrates [M, 69] features from the frame before the first one (its root position [3]
    and yaw) -> (root_pos [M, 3], root_quat [M, 4] x y z w, q [M, 29]) for frames 1..M.
    z comes from b_z, roll/pitch from atan2 of the sin/cos pairs, yaw and x, y from the deltas."""
    as_numpy, (features, start_pos, start_yaw) = _tensors(features, start_pos, start_yaw)
    f = features
    yaw = start_yaw + torch.cumsum(f[:, D_YAW], dim=0)
    yaw_prev = torch.cat([start_yaw.reshape(1), yaw[:-1]])
    step_xy = _rotate_z(f[:, D_ROOT], yaw_prev)
    xy = start_pos[:2] + torch.cumsum(step_xy, dim=0)
    root_pos = torch.cat([xy, f[:, ROOT_Z:ROOT_Z + 1]], dim=-1)
    roll = torch.atan2(f[:, SIN_ROLL], f[:, COS_ROLL])
    pitch = torch.atan2(f[:, SIN_PITCH], f[:, COS_PITCH])
    quat = ypr_to_quat_xyzw(wrap_angle(yaw), pitch, roll)
    out = (root_pos, quat, f[:, Q])
    return tuple(t.numpy() for t in out) if as_numpy else out


def split_csv_rows(rows):
    """36-column motion CSV rows (docs/design.md §2) -> (root_pos, root_quat xyzw, q)."""
    rows = np.asarray(rows, dtype=np.float64)
    if rows.ndim != 2 or rows.shape[1] != 7 + NUM_JOINTS:
        raise ValueError(f"motion rows must have 36 columns, got shape {rows.shape}")
    return rows[:, :3], rows[:, 3:7], rows[:, 7:]

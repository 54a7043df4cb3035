"""Batched, differentiable forward kinematics of the G1 and the 14 keypoints of docs/design.md §3.

The joint table is read from the vendored URDF (assets/g1/urdf/g1_29dof_rev_1_0.urdf); joints are
in Unitree's order (docs/design.md §1). Works on torch tensors of any dtype/device; numpy in, numpy out.
"""
from __future__ import annotations

import os
import xml.etree.ElementTree as ET
from dataclasses import dataclass
from functools import lru_cache
from typing import List, Tuple

import numpy as np
import torch

from .g1_joints import JOINT_ORDER, NUM_JOINTS  # the one joint list (re-exported)

DEFAULT_URDF = os.path.normpath(
    os.path.join(os.path.dirname(__file__), "..", "..", "assets", "g1", "urdf", "g1_29dof_rev_1_0.urdf")
)

KEYPOINT_NAMES = (
    "pelvis", "chest", "left_hip", "right_hip", "left_knee", "right_knee", "left_ankle", "right_ankle",
    "left_shoulder", "right_shoulder", "left_elbow", "right_elbow", "left_wrist", "right_wrist",
)
# Child link of which joint carries each keypoint (-1 = pelvis); chest = torso_link + offset.
KEYPOINT_CHILD_LINK = (
    None, "torso_link", "left_hip_roll_link", "right_hip_roll_link", "left_knee_link", "right_knee_link",
    "left_ankle_roll_link", "right_ankle_roll_link", "left_shoulder_roll_link", "right_shoulder_roll_link",
    "left_elbow_link", "right_elbow_link", "left_wrist_yaw_link", "right_wrist_yaw_link",
)
CHEST_OFFSET = (0.0039563, 0.0, 0.24778)
LEFT_ANKLE, RIGHT_ANKLE = 6, 7


@dataclass(frozen=True)
class Joint:
    name: str
    child: str
    parent: int  # index of the joint whose child link is this joint's parent, -1 = pelvis
    xyz: Tuple[float, float, float]
    rpy: Tuple[float, float, float]
    axis: Tuple[float, float, float]
    lower: float
    upper: float


@lru_cache(maxsize=None)
def load_joints(urdf_path: str = DEFAULT_URDF) -> Tuple[Joint, ...]:
    try:
        root = ET.parse(urdf_path).getroot()
    except (OSError, ET.ParseError) as e:
        raise ValueError(f"{urdf_path}: cannot read the G1 URDF ({e})") from None
    by_name = {j.get("name"): j for j in root.findall("joint")}
    child_index = {}
    joints: List[Joint] = []
    vec = lambda s: tuple(float(v) for v in s.split())
    for i, name in enumerate(JOINT_ORDER):
        if name not in by_name:
            raise ValueError(f"{urdf_path}: joint {name} is missing")
        j = by_name[name]
        parent = j.find("parent").get("link")
        child = j.find("child").get("link")
        origin = j.find("origin")
        limit = j.find("limit")
        joints.append(Joint(
            name, child, -1 if parent == "pelvis" else child_index[parent],
            vec(origin.get("xyz", "0 0 0")), vec(origin.get("rpy", "0 0 0")), vec(j.find("axis").get("xyz")),
            float(limit.get("lower")), float(limit.get("upper")),
        ))
        child_index[child] = i
    return tuple(joints)


def _rpy_matrix(r: float, p: float, y: float) -> np.ndarray:
    cr, sr, cp, sp, cy, sy = np.cos(r), np.sin(r), np.cos(p), np.sin(p), np.cos(y), np.sin(y)
    rz = np.array([[cy, -sy, 0], [sy, cy, 0], [0, 0, 1]])
    ry = np.array([[cp, 0, sp], [0, 1, 0], [-sp, 0, cp]])
    rx = np.array([[1, 0, 0], [0, cr, -sr], [0, sr, cr]])
    return rz @ ry @ rx


def quat_xyzw_to_matrix(q: torch.Tensor) -> torch.Tensor:
    """[..., 4] (x, y, z, w), normalised here -> [..., 3, 3]."""
    q = q / q.norm(dim=-1, keepdim=True)
    x, y, z, w = q.unbind(-1)
    rows = [
        1 - 2 * (y * y + z * z), 2 * (x * y - z * w), 2 * (x * z + y * w),
        2 * (x * y + z * w), 1 - 2 * (x * x + z * z), 2 * (y * z - x * w),
        2 * (x * z - y * w), 2 * (y * z + x * w), 1 - 2 * (x * x + y * y),
    ]
    return torch.stack(rows, dim=-1).reshape(*q.shape[:-1], 3, 3)


def axis_angle_matrix(axis: torch.Tensor, angle: torch.Tensor) -> torch.Tensor:
    """Rodrigues; axis [3] unit, angle [...] -> [..., 3, 3]."""
    x, y, z = axis.unbind(-1)
    c, s = torch.cos(angle), torch.sin(angle)
    t = 1 - c
    rows = [
        t * x * x + c, t * x * y - s * z, t * x * z + s * y,
        t * x * y + s * z, t * y * y + c, t * y * z - s * x,
        t * x * z - s * y, t * y * z + s * x, t * z * z + c,
    ]
    return torch.stack(rows, dim=-1).reshape(*angle.shape, 3, 3)


# The sole of each *_ankle_roll_link: the centres of its four collision spheres (radius 0.005 m),
# as in the URDF and the MuJoCo model (and include/pamor/retarget/ik.hpp).
SOLE_POINTS = ((-0.05, 0.025, -0.03), (-0.05, -0.025, -0.03), (0.12, 0.03, -0.03), (0.12, -0.03, -0.03))
SOLE_RADIUS = 0.005


def lowest_sole_point(root_pos, root_rot, q, urdf_path: str = DEFAULT_URDF):
    """World z of the lowest point of either sole (sphere bottoms), [...]: the ground contact height."""
    as_numpy = isinstance(q, np.ndarray)
    if as_numpy:
        root_pos, root_rot, q = (torch.as_tensor(np.asarray(a, dtype=np.float64)) for a in (root_pos, root_rot, q))
    if root_rot.shape[-1] == 4:
        root_rot = quat_xyzw_to_matrix(root_rot)
    R, p = link_frames(root_pos, root_rot, q, urdf_path)
    joints = load_joints(urdf_path)
    index = {j.child: i for i, j in enumerate(joints)}
    c = torch.as_tensor(SOLE_POINTS, dtype=q.dtype, device=q.device)  # [4, 3]
    zs = []
    for link in ("left_ankle_roll_link", "right_ankle_roll_link"):
        i = index[link]
        pts = p[i][..., None, :] + (R[i][..., None, :, :] @ c[..., None])[..., 0]
        zs.append(pts[..., 2].amin(dim=-1))
    out = torch.minimum(zs[0], zs[1]) - SOLE_RADIUS
    return out.numpy() if as_numpy else out


def link_frames(root_pos, root_rot, q, urdf_path: str = DEFAULT_URDF):
    """World rotation and origin of every joint's child link: lists R [..., 3, 3], p [..., 3] in joint order."""
    dtype, dev = q.dtype, q.device
    joints = load_joints(urdf_path)
    R_world: List[torch.Tensor] = []
    p_world: List[torch.Tensor] = []
    for i, j in enumerate(joints):
        R_parent = root_rot if j.parent < 0 else R_world[j.parent]
        p_parent = root_pos if j.parent < 0 else p_world[j.parent]
        R0 = torch.as_tensor(_rpy_matrix(*j.rpy), dtype=dtype, device=dev)
        p0 = torch.as_tensor(j.xyz, dtype=dtype, device=dev)
        axis = torch.as_tensor(j.axis, dtype=dtype, device=dev)
        axis = axis / axis.norm()
        p_world.append(p_parent + (R_parent @ p0[:, None])[..., 0])
        R_world.append(R_parent @ R0 @ axis_angle_matrix(axis, q[..., i]))
    return R_world, p_world


def keypoints(root_pos, root_rot, q, urdf_path: str = DEFAULT_URDF):
    """root_pos [..., 3], root_rot [..., 3, 3] (or [..., 4] quaternion x y z w), q [..., 29]
    -> keypoints [..., 14, 3]. Numpy in -> numpy out (float64)."""
    as_numpy = isinstance(q, np.ndarray)
    if as_numpy:
        root_pos, root_rot, q = (torch.as_tensor(np.asarray(a, dtype=np.float64)) for a in (root_pos, root_rot, q))
    if root_rot.shape[-1] == 4:
        root_rot = quat_xyzw_to_matrix(root_rot)
    dtype, dev = q.dtype, q.device
    joints = load_joints(urdf_path)
    R_world, p_world = link_frames(root_pos, root_rot, q, urdf_path)
    link_index = {j.child: i for i, j in enumerate(joints)}
    points = []
    for name in KEYPOINT_CHILD_LINK:
        if name is None:
            points.append(root_pos)
        elif name == "torso_link":
            i = link_index[name]
            offset = torch.as_tensor(CHEST_OFFSET, dtype=dtype, device=dev)
            points.append(p_world[i] + (R_world[i] @ offset[:, None])[..., 0])
        else:
            points.append(p_world[link_index[name]])
    out = torch.stack(points, dim=-2)
    return out.numpy() if as_numpy else out

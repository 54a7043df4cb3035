"""G1 motion clips as numpy arrays (docs/design.md §2: 36 columns, root xyz, quaternion xyzw, 29 joints)
and the two corpus operations on them: cutting segments and chaining segments with transitions."""
import os
from typing import List

import numpy as np

COLUMNS = 36


def read_csv(path: str) -> np.ndarray:
    m = np.loadtxt(path, delimiter=",", dtype=np.float64, ndmin=2)
    if m.shape[1] != COLUMNS:
        raise ValueError(f"{path}: {m.shape[1]} columns, expected {COLUMNS}")
    return m


def write_csv(path: str, m: np.ndarray) -> None:
    """Atomic: written to <path>.partial, renamed when complete."""
    tmp = path + ".partial"
    np.savetxt(tmp, m, delimiter=",", fmt="%.9g")
    os.replace(tmp, path)


def quat_normalize(q: np.ndarray) -> np.ndarray:
    return q / np.linalg.norm(q, axis=-1, keepdims=True)


def quat_mul(a: np.ndarray, b: np.ndarray) -> np.ndarray:
    """Hamilton product of xyzw quaternions."""
    ax, ay, az, aw = np.moveaxis(a, -1, 0)
    bx, by, bz, bw = np.moveaxis(b, -1, 0)
    return np.stack([aw * bx + ax * bw + ay * bz - az * by,
                     aw * by - ax * bz + ay * bw + az * bx,
                     aw * bz + ax * by - ay * bx + az * bw,
                     aw * bw - ax * bx - ay * by - az * bz], axis=-1)


def yaw(q: np.ndarray) -> np.ndarray:
    """ψ of R = Rz(ψ)·Ry(φ)·Rx(ρ) (docs/design.md §1) from xyzw quaternions."""
    x, y, z, w = np.moveaxis(q, -1, 0)
    return np.arctan2(2.0 * (w * z + x * y), 1.0 - 2.0 * (y * y + z * z))


def yaw_quat(angle: np.ndarray) -> np.ndarray:
    angle = np.asarray(angle, dtype=np.float64)
    return np.stack([np.zeros_like(angle), np.zeros_like(angle), np.sin(angle / 2), np.cos(angle / 2)], axis=-1)


def slerp(a: np.ndarray, b: np.ndarray, u: np.ndarray) -> np.ndarray:
    """Shortest-arc slerp of xyzw quaternions a, b (shape [4]) at fractions u (shape [n])."""
    d = float(np.dot(a, b))
    if d < 0.0:
        b, d = -b, -d
    if d > 0.9995:
        return quat_normalize(a[None] + (b - a)[None] * u[:, None])
    th = np.arccos(min(d, 1.0))
    s = np.sin(th)
    return (np.sin((1 - u) * th)[:, None] * a[None] + np.sin(u * th)[:, None] * b[None]) / s


def cut_segments(m: np.ndarray, max_frames: int, min_frames: int) -> List[np.ndarray]:
    """Consecutive pieces of at most max_frames; a remainder shorter than min_frames is dropped."""
    out = []
    for s in range(0, len(m), max_frames):
        piece = m[s:s + max_frames]
        if len(piece) >= min_frames:
            out.append(piece)
    return out


def reroot(m: np.ndarray, xy: np.ndarray, heading: float) -> np.ndarray:
    """The clip turned about z and moved so that its first frame stands at xy facing `heading`."""
    out = m.copy()
    d = heading - float(yaw(m[0, 3:7]))
    c, s = np.cos(d), np.sin(d)
    rel = m[:, 0:2] - m[0, 0:2]
    out[:, 0] = xy[0] + c * rel[:, 0] - s * rel[:, 1]
    out[:, 1] = xy[1] + s * rel[:, 0] + c * rel[:, 1]
    out[:, 3:7] = quat_mul(np.broadcast_to(yaw_quat(d), (len(m), 4)), m[:, 3:7])
    return out


def transition(a_last: np.ndarray, b_first: np.ndarray, frames: int) -> np.ndarray:
    """`frames` in-between frames from pose a_last to pose b_first (b already re-rooted onto a):
    smoothstep-eased, linear for root position and joints, slerp for the root orientation."""
    t = np.arange(1, frames + 1, dtype=np.float64) / (frames + 1)
    u = t * t * (3.0 - 2.0 * t)
    out = np.empty((frames, COLUMNS))
    out[:, 0:3] = a_last[0:3] + u[:, None] * (b_first[0:3] - a_last[0:3])
    out[:, 3:7] = slerp(quat_normalize(a_last[3:7]), quat_normalize(b_first[3:7]), u)
    out[:, 7:] = a_last[7:] + u[:, None] * (b_first[7:] - a_last[7:])
    return out


def lift_out_of_ground(frames: np.ndarray, lowest_sole) -> np.ndarray:
    """Raises in-between frames whose soles would go below z = 0 (interpolating joint angles between
    two grounded poses can dip a foot), by a lift that is smooth over neighbouring frames (a
    triangular kernel of half-width 3) and at least the depth on every frame."""
    depth = np.maximum(0.0, -np.asarray(lowest_sole(frames[:, 0:3], frames[:, 3:7], frames[:, 7:])))
    if not np.any(depth > 0):
        return frames
    n, k = len(frames), 3
    lift = np.zeros(n)
    for i in np.nonzero(depth)[0]:
        for j in range(max(0, i - k), min(n, i + k + 1)):
            lift[j] = max(lift[j], depth[i] * (1.0 - abs(i - j) / (k + 1)))
    out = frames.copy()
    out[:, 2] += lift
    return out


def chain(segments: List[np.ndarray], transition_frames: int, lowest_sole=None):
    """Segments joined end to start, each re-rooted onto the previous one's last frame, with
    transitions between (lifted out of the ground when `lowest_sole(root_pos, root_quat, q)` is
    given). Returns the motion and each segment's [start, end) frame range in it."""
    parts, ranges, n = [], [], 0
    prev = None
    for seg in segments:
        if prev is not None:
            seg = reroot(seg, prev[-1, 0:2], float(yaw(prev[-1, 3:7])))
            tr = transition(prev[-1], seg[0], transition_frames)
            if lowest_sole is not None:
                tr = lift_out_of_ground(tr, lowest_sole)
            parts.append(tr)
            n += len(tr)
        ranges.append((n, n + len(seg)))
        parts.append(seg)
        n += len(seg)
        prev = seg
    return np.concatenate(parts, axis=0), ranges

"""The decoded-motion terms shared by the MVAE and the priors (docs/design.md §6): forward-kinematic
positions and temporal differences of future frames."""
import torch

from .. import features as F
from ..kinematics import keypoints, lowest_sole_point


def decode_batch(feat: torch.Tensor) -> tuple:
    """Batched features.decode from the origin facing +x: [B, M, 69] -> root_pos [B, M, 3],
    root_quat [B, M, 4], q [B, M, 29]. Both prediction and target start from the same place, so
    their keypoints differ only by what the features differ by."""
    b = feat.shape[0]
    yaw = torch.cumsum(feat[..., F.D_YAW], dim=1)
    yaw_prev = torch.cat([torch.zeros(b, 1, dtype=feat.dtype, device=feat.device), yaw[:, :-1]], dim=1)
    xy = torch.cumsum(F._rotate_z(feat[..., F.D_ROOT], yaw_prev), dim=1)
    root_pos = torch.cat([xy, feat[..., F.ROOT_Z:F.ROOT_Z + 1]], dim=-1)
    roll = torch.atan2(feat[..., F.SIN_ROLL], feat[..., F.COS_ROLL])
    pitch = torch.atan2(feat[..., F.SIN_PITCH], feat[..., F.COS_PITCH])
    return root_pos, F.ypr_to_quat_xyzw(yaw, pitch, roll), feat[..., F.Q]


def motion_terms(pred_norm: torch.Tensor, target_norm: torch.Tensor, history_norm: torch.Tensor, norm,
                 floor: bool = False) -> dict:
    """pred/target [B, F, 69] normalised future frames, history [B, H, 69] normalised.
    fk: mean squared keypoint distance (m^2); tdiff: squared error of the frame-to-frame changes
    (normalised units), the first one taken from the last history frame; floor (if asked): mean
    squared depth (m^2) of the predicted soles below the ground z = 0 (the pelvis height b_z in the
    features is absolute, so the decoded frames stand where the robot would)."""
    pred, target = norm.denormalize(pred_norm), norm.denormalize(target_norm)
    pose_p = decode_batch(pred)
    kp_p = keypoints(*pose_p)
    kp_t = keypoints(*decode_batch(target))
    fk = ((kp_p - kp_t) ** 2).sum(-1).mean()
    last = history_norm[:, -1:]
    dp = torch.diff(torch.cat([last, pred_norm], dim=1), dim=1)
    dt = torch.diff(torch.cat([last, target_norm], dim=1), dim=1)
    out = {"fk": fk, "tdiff": ((dp - dt) ** 2).mean()}
    if floor:
        out["floor"] = torch.relu(-lowest_sole_point(*pose_p)).pow(2).mean()
    return out

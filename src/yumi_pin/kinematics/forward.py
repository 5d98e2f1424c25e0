"""Forward kinematics: the pose of tool0, of the DH frames and of the joint frames.

Each function takes joint values ``q`` (radians, the arm's chain order; for YuMi the seed's q1..q7)
or a :class:`yumi_pin.State`, and ``arm=`` (default YuMi, or the state's arm). Poses are 4x4
homogeneous matrices in the base frame F0, metres; each call returns new, writable arrays.
"""

from __future__ import annotations

import numpy as np
from numpy.typing import ArrayLike

from yumi_pin.arms import Arm
from yumi_pin.kinematics.stacked import is_stack, stacked_fk, stacked_frames
from yumi_pin.kinematics.state import State, as_state

__all__ = ["fk", "frame_placement", "frames", "joint_placements"]


def fk(q: ArrayLike | State, *, arm: Arm | None = None) -> np.ndarray:
    """Pose of ``tool0`` (the last DH frame; for YuMi F7, ABB's flange frame) in the base frame F0.

    Args:
        q: joint values (rad; YuMi: q1..q7 in the seed's order), a :class:`yumi_pin.State`, or an
            (N, n) stack of poses.
        arm: the arm (default YuMi, or the state's).

    Returns:
        A new 4x4 homogeneous matrix, metres (the seed's Eq. 2, ``T = T_1 ... T_n``); (N, 4, 4)
        for a stack (:mod:`yumi_pin.kinematics.stacked`, no loop over poses).
    """
    if is_stack(q):
        return stacked_fk(q, arm=arm)
    return np.array(as_state(q, arm).fk)


def frame_placement(q: ArrayLike | State, frame: str, *, arm: Arm | None = None) -> np.ndarray:
    """Pose (4x4) of ``frame`` in the base frame: a DH frame ``F0``..``Fn``, a link, ``wcp``, ``tool0``."""
    return np.array(as_state(q, arm).pose(frame))


def frames(q: ArrayLike | State, *, arm: Arm | None = None) -> np.ndarray:
    """The DH frames F0..Fn in the base frame, an (n + 1, 4, 4) array (YuMi: (8, 4, 4); the seed's Eq. 2);
    (N, n + 1, 4, 4) for an (N, n) stack."""
    if is_stack(q):
        return stacked_frames(q, arm=arm)
    return np.array(as_state(q, arm).frames)


def joint_placements(q: ArrayLike | State, *, arm: Arm | None = None) -> np.ndarray:
    """Poses of the joint frames (the frames of ``link_1``..``link_n``), an (n, 4, 4) array.

    Joint frame i has its z axis on joint axis i and its origin at the foot of the common normal
    of axes i and i+1 (for the last joint: at the flange). In DH terms it is ``F_{i-1} Tz(d_i) Rz(theta_i)``.
    """
    return np.array(as_state(q, arm).placements)

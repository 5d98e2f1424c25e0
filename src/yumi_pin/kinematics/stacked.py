"""Kinematics of many poses at once: an (N, n) stack of joint values in, stacked arrays out.

The per-pose functions (:func:`yumi_pin.fk`, :func:`yumi_pin.jacobian`, :func:`yumi_pin.joint_axes`)
hand a 2-D ``q`` to these. They evaluate the DH product of the seed's Eq. (2) loop-free over the
poses (one pass over the n joints, each a handful of elementwise numpy operations on the whole
stack), so their results equal Pinocchio's per-pose ones to rounding (1e-15; tested to 1e-12)
without a Python loop over poses. Joint values in radians, lengths in metres, base frame F0.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np
from numpy.typing import ArrayLike

from yumi_pin.arms import Arm, resolve
from yumi_pin.arms.dh import dh_chain
from yumi_pin.geometry import cross3
from yumi_pin.immutable import read_only
from yumi_pin.validation import joint_stack as validated_stack

__all__ = [
    "AxisStack",
    "is_stack",
    "joint_stack",
    "stacked_axes",
    "stacked_fk",
    "stacked_frames",
    "stacked_jacobian",
    "stacked_screws",
]


def is_stack(q: object) -> bool:
    """Whether ``q`` is 2-D (a stack of poses, for the per-pose functions to hand on here); a ragged
    nesting is not (the per-pose check then says what is wrong with it)."""
    if isinstance(q, np.ndarray):
        return q.ndim == 2
    try:
        return np.ndim(q) == 2
    except ValueError:
        return False


def joint_stack(q: ArrayLike, arm: Arm | None = None) -> np.ndarray:
    """``q`` as an (N, n) float array of finite joint values (rad) of ``arm`` (default YuMi).

    ``ValueError`` naming the first bad row (0-based) and joint when a value is not finite, and the
    shape when it is not (N, n).
    """
    return validated_stack(q, resolve(arm).nq)


@dataclass(frozen=True)
class _Chain:
    """Rotations (N, n + 1, 3, 3) and origins (N, n + 1, 3) of the DH frames F0..Fn, and of the
    joint frames 1..n (N, n, 3, 3) and (N, n, 3)."""

    rot: np.ndarray
    pos: np.ndarray
    joint_rot: np.ndarray
    joint_pos: np.ndarray


def _chain(q: np.ndarray, arm: Arm) -> _Chain:
    """The DH product (Eq. 2) over the whole stack (:func:`yumi_pin.arms.dh.dh_chain`, the one
    chain), with the joint frames: joint frame i = F_(i-1) Tz(d_i) Rz(theta_i), whose x is F_i's."""
    c = dh_chain(q, arm.dh)
    z, x = c.rot[:, :-1, :, 2], c.rot[:, 1:, :, 0]  # joint axis i (z of F(i-1)); x of F_i
    jrot = np.empty((*x.shape, 3))
    jrot[..., 0], jrot[..., 1], jrot[..., 2] = x, cross3(z, x), z
    return _Chain(c.rot, c.pos, jrot, c.joint_pos)


def _homogeneous(rot: np.ndarray, pos: np.ndarray) -> np.ndarray:
    out = np.zeros((*rot.shape[:-2], 4, 4))
    out[..., :3, :3] = rot
    out[..., :3, 3] = pos
    out[..., 3, 3] = 1.0
    return out


def stacked_frames(q: ArrayLike, *, arm: Arm | None = None) -> np.ndarray:
    """The DH frames F0..Fn of every pose in the base frame: (N, n + 1, 4, 4) (the seed's Eq. 2)."""
    arm = resolve(arm)
    c = _chain(joint_stack(q, arm), arm)
    return _homogeneous(c.rot, c.pos)


def stacked_fk(q: ArrayLike, *, arm: Arm | None = None) -> np.ndarray:
    """Pose of tool0 (the last DH frame) in the base frame for every pose: (N, 4, 4), metres."""
    arm = resolve(arm)
    c = _chain(joint_stack(q, arm), arm)
    return _homogeneous(c.rot[:, -1], c.pos[:, -1])


@dataclass(frozen=True)
class AxisStack:
    """The joint axis lines L1..Ln of N poses: unit ``directions`` and a ``points`` on each (origin of
    joint frame i, as :attr:`yumi_pin.geometry.Line.point` of :func:`yumi_pin.joint_axes`), both
    (N, n, 3), in the axes of the frame asked for (metres). Read-only."""

    directions: np.ndarray
    points: np.ndarray

    def __post_init__(self) -> None:
        object.__setattr__(self, "directions", read_only(self.directions, copy=False))
        object.__setattr__(self, "points", read_only(self.points, copy=False))

    def __len__(self) -> int:
        return len(self.directions)


def _frame_of(c: _Chain, arm: Arm, frame: str) -> tuple[np.ndarray, np.ndarray]:
    """Rotation (N, 3, 3) and origin (N, 3) of a named frame (see :meth:`yumi_pin.Arm.frame`)."""
    kind, i = arm.frame(frame)
    if kind == "joint":
        return c.joint_rot[:, i - 1], c.joint_pos[:, i - 1]
    return c.rot[:, i], c.pos[:, i]


def stacked_axes(q: ArrayLike, frame: str = "base", *, arm: Arm | None = None) -> AxisStack:
    """The joint axes of every pose, expressed in ``frame`` (a frame name of the arm)."""
    arm = resolve(arm)
    c = _chain(joint_stack(q, arm), arm)
    e, p = c.joint_rot[:, :, :, 2], c.joint_pos
    kind, i = arm.frame(frame)
    if not (kind == "dh" and i == 0):
        r, o = _frame_of(c, arm, frame)
        rt = np.swapaxes(r, 1, 2)
        e = np.einsum("nij,nkj->nki", rt, e)
        p = np.einsum("nij,nkj->nki", rt, p - o[:, None, :])
    return AxisStack(np.ascontiguousarray(e), np.ascontiguousarray(p))


def _world(c: _Chain) -> tuple[np.ndarray, np.ndarray]:
    """Angular (N, n, 3) and linear (N, n, 3) parts of the joint screws about the base origin."""
    w = c.joint_rot[:, :, :, 2]
    return w, cross3(c.joint_pos, w)


def stacked_screws(
    q: ArrayLike, length: float | None = None, point: ArrayLike | None = None, *, arm: Arm | None = None
) -> np.ndarray:
    """The joint screws ``[angular; linear / length]`` of every pose, (N, 6, n).

    Moments about the base origin (default) or about ``point`` (3, base frame, metres); ``length``
    defaults to the arm's characteristic length. For every pose this is
    :attr:`yumi_pin.State.screws` (``point`` None).
    """
    arm = resolve(arm)
    length = arm.length if length is None else float(length)
    c = _chain(joint_stack(q, arm), arm)
    w, v = _world(c)
    if point is not None:
        v = v - cross3(np.asarray(point, dtype=float), w)
    return np.concatenate([w, v / length], axis=2).transpose(0, 2, 1)


def stacked_jacobian(
    q: ArrayLike,
    frame: str = "base",
    point: str | None = None,
    angular_first: bool = False,
    *,
    arm: Arm | None = None,
) -> np.ndarray:
    """The 6 x n Jacobian of every pose, (N, 6, n): :func:`yumi_pin.jacobian` pose by pose (same
    ``frame``, ``point`` and row order; rows ``[linear; angular]`` unless ``angular_first``)."""
    arm = resolve(arm)
    c = _chain(joint_stack(q, arm), arm)
    w, v = _world(c)  # (N, n, 3)
    r, o = _frame_of(c, arm, frame)
    origin = o
    if point is not None:
        origin = _frame_of(c, arm, point)[1]
    v = v - cross3(origin[:, None, :], w)  # velocity of the chosen point, base axes
    rt = np.swapaxes(r, 1, 2)
    v = np.einsum("nij,nkj->nik", rt, v)
    w = np.einsum("nij,nkj->nik", rt, w)
    return np.concatenate([w, v] if angular_first else [v, w], axis=1)

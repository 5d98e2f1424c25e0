"""The arm angle and its representation measure for an (N, n) stack of poses, without a loop over poses.

The same formulas as :mod:`yumi_pin.redundancy.arm_angles` (both conventions, every reference),
evaluated on the stacked DH frames (:mod:`yumi_pin.kinematics.stacked`). Where the angle is
undefined at a pose of the stack (the representation singularity), that pose's angle is NaN
rather than an exception for the whole stack. Radians, base frame.
"""

from __future__ import annotations

import numpy as np
from numpy.typing import ArrayLike

from yumi_pin.arms import Arm, resolve
from yumi_pin.errors import InputError
from yumi_pin.geometry import cross3
from yumi_pin.kinematics.stacked import stacked_frames
from yumi_pin.redundancy.conventions import convention_of, is_axis1, reference_direction
from yumi_pin.tolerances import REPRESENTATION_TOL
from yumi_pin.vocabulary import Convention

__all__ = ["angle_formula", "stacked_arm_angle", "stacked_representation_measure"]


def _unit(v: np.ndarray) -> np.ndarray:
    norm = np.linalg.norm(v, axis=-1, keepdims=True)
    with np.errstate(invalid="ignore", divide="ignore"):
        return v / norm


def _dot(a: np.ndarray, b: np.ndarray) -> np.ndarray:
    return np.einsum("...i,...i->...", a, b)


def _geometry(q: ArrayLike, arm: Arm) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """S, W and h4 of every pose, (N, 3) each (see :class:`yumi_pin.redundancy.ArmAngleGeometry`)."""
    if arm.arm_angle is None or arm.wcp is None:
        raise InputError(f"the arm {arm.name!r} has no arm angle (no ArmAngleSpec and WCP)")
    spec = arm.arm_angle
    f = stacked_frames(q, arm=arm)
    k = spec.shoulder_joint
    s = f[:, k - 1, :3, 3] + arm.dh[k - 1].d * f[:, k - 1, :3, 2]  # the origin of joint frame k
    return s, f[:, arm.wcp, :3, 3], f[:, spec.elbow_axis - 1, :3, 2]


def _measure(s, w, h4, e_r, convention: Convention, reference) -> np.ndarray:
    e = _unit(w - s)
    plane = np.linalg.norm(cross3(e, e_r), axis=-1)
    if convention == Convention.SEED:
        if is_axis1(reference):
            off = np.linalg.norm(cross3(e_r, s), axis=-1) > 1e-12 * np.maximum(
                1.0, np.linalg.norm(s, axis=-1)
            )
            base = np.linalg.norm(cross3(_unit(w), e_r), axis=-1)
            return np.where(off, base, plane)
        return plane
    return np.minimum(plane, np.linalg.norm(cross3(e, h4), axis=-1))


def stacked_representation_measure(
    q: ArrayLike, convention: str = "abb", reference: str | ArrayLike = "z", *, arm: Arm | None = None
) -> np.ndarray:
    """:func:`yumi_pin.redundancy.representation_measure` of every pose of an (N, n) stack: (N,)."""
    arm = resolve(arm)
    conv, e_r = convention_of(convention), reference_direction(reference)
    s, w, h4 = _geometry(q, arm)
    return _measure(s, w, h4, e_r, conv, reference)


def stacked_arm_angle(
    q: ArrayLike, convention: str = "abb", reference: str | ArrayLike = "z", *, arm: Arm | None = None
) -> np.ndarray:
    """:func:`yumi_pin.arm_angle` of every pose of an (N, n) stack: (N,) radians, NaN where undefined."""
    arm = resolve(arm)
    conv, e_r = convention_of(convention), reference_direction(reference)
    s, w, h4 = _geometry(q, arm)
    undefined = _measure(s, w, h4, e_r, conv, reference) < REPRESENTATION_TOL
    with np.errstate(invalid="ignore", divide="ignore"):
        psi = angle_formula(s, w, h4, e_r, conv, is_axis1(reference))
    return np.where(undefined, np.nan, psi)


def angle_formula(
    s: np.ndarray, w: np.ndarray, h4: np.ndarray, e_r: np.ndarray, convention: Convention, axis1: bool
) -> np.ndarray:
    """The arm angle (rad) from S, W, h4 and e_r ((..., 3) each, base frame): ABB's
    ``atan2(-(e x c) . h4, -c . h4)`` with ``e = (W - S)/|W - S|``, ``c = e x e_r``, or the seed's
    Eq. (15) ``atan2(sign(h4 . e_r) |n x h4|, n . h4)`` with ``n`` the unit ``e_r x (W - S)`` (``e_r x W``
    for the reference ``axis1``). The one formula, for one pose or a stack."""
    if convention == Convention.ABB:
        e = _unit(w - s)
        c = cross3(e, e_r)
        return np.arctan2(-_dot(cross3(e, c), h4), -_dot(c, h4))
    base = w if axis1 else w - s
    n = _unit(cross3(e_r, base))
    sign = np.sign(_dot(h4, e_r))
    return np.arctan2(sign * np.linalg.norm(cross3(n, h4), axis=-1), _dot(n, h4))

"""Redundancy: the self-motion (null space of J), the arm-angle self-motion, and moving along it.

A 7R arm off its kinematic singularities has a one-dimensional self-motion: joint rates that leave
tool0 where it is. The arm-angle self-motion is the one that changes the arm angle at unit rate;
it exists unless the arm angle's gradient is blind to the null space (an algorithmic singularity,
see :mod:`yumi_pin.algorithmic`). Joint values in radians, positions in metres.

(The module is not called ``self_motion`` so that ``yumi_pin.self_motion`` stays the function.)
"""

from __future__ import annotations

import math

import numpy as np
import pinocchio as pin
from numpy.typing import ArrayLike

from yumi_pin.arm_angles import (
    ArmAngleError,
    arm_angle,
    arm_angle_geometry,
    arm_angle_jacobian,
    augmented_jacobian,
)
from yumi_pin.geometry import NQ
from yumi_pin.model import as_joint_vector, fk
from yumi_pin.screws import dimensionless_jacobian

__all__ = [
    "RANK_RTOL",
    "AlgorithmicSingularityError",
    "arm_angle_rate",
    "move_arm_angle",
    "null_space",
    "self_motion",
]

#: Singular values of the dimensionless Jacobian below ``RANK_RTOL`` times the largest count as zero.
RANK_RTOL = 1e-9

#: Below this ``|d psi/dq . n|`` (rad/rad, n the unit null vector), the arm-angle self-motion is refused.
_LOCKED = 1e-12


class AlgorithmicSingularityError(ArmAngleError):
    """The arm angle cannot be changed with tool0 held: the self-motion leaves it unchanged."""


def null_space(q: ArrayLike, rtol: float = RANK_RTOL) -> np.ndarray:
    """An orthonormal basis (7 x k) of the null space of J at ``q``: joint rates that keep tool0 still.

    k = 7 - rank(J): 1 off kinematic singularities, 2 at the seed's rank-5 poses. The rank counts
    singular values of :func:`yumi_pin.screws.dimensionless_jacobian` above ``rtol`` times the
    largest. For k = 1 the vector is oriented like the generalised cross product of J's rows in
    the seed's screw form, whose component i is ``(-1)**(i+1) det(J without joint i)``; so its
    joint-3 component has the sign of ``det J_-3`` (:func:`yumi_pin.config_label`).
    """
    j = dimensionless_jacobian(q, angular_first=True)
    _, s, vt = np.linalg.svd(j)
    rank = int(np.sum(s > rtol * s[0]))
    basis = vt[rank:].T.copy()
    if basis.shape[1] == 1:
        minors = np.array([np.linalg.det(np.delete(j, i, axis=1)) for i in range(NQ)])
        signs = np.array([(-1) ** i for i in range(NQ)])  # (-1)**(i+1) with 1-based i
        if basis[:, 0] @ (signs * minors) < 0:
            basis = -basis
    return basis


def arm_angle_rate(q: ArrayLike, convention: str = "abb", reference: str | ArrayLike = "z") -> float:
    """``d psi/dq . n``: radians of arm angle per radian of joint motion along the unit self-motion n.

    n is :func:`null_space` (oriented by the minors of J). NaN at a kinematic singularity (no
    unique self-motion). Zero at an algorithmic singularity. Raises like :func:`yumi_pin.arm_angle`
    where the arm angle is undefined.
    """
    n = null_space(q)
    g = arm_angle_jacobian(q, convention, reference)[0]
    return float(g @ n[:, 0]) if n.shape[1] == 1 else math.nan


def self_motion(q: ArrayLike, convention: str = "abb", reference: str | ArrayLike = "z") -> np.ndarray:
    """The joint rates (7,) that change the arm angle at 1 rad/s while tool0 stays still.

    ``J v = 0`` and ``d psi/dq . v = 1``. Raises :class:`ArmAngleError` at a kinematic singularity
    (the self-motion is not unique) and :class:`AlgorithmicSingularityError` where no self-motion
    changes the arm angle (e.g. q2 = 0: the only self-motion is the 1-3 counter-rotation).
    """
    n = null_space(q)
    if n.shape[1] != 1:
        raise ArmAngleError(
            f"kinematic singularity: J has rank {NQ - n.shape[1]}, so the self-motion is not unique"
        )
    n = n[:, 0]
    rate = float(arm_angle_jacobian(q, convention, reference)[0] @ n)
    if not abs(rate) >= _LOCKED:
        raise AlgorithmicSingularityError(
            f"algorithmic singularity: the self-motion does not change the arm angle ({convention} "
            f"convention; d psi/dq . n = {rate:.1e})"
        )
    return n / rate


def _wrap(angle: float) -> float:
    return math.remainder(angle, 2 * math.pi)


def _correct(q, target_pose, goal, convention, reference, tol):
    """Newton's method on [tool0 pose; arm angle] from ``q``; None if it does not reach ``tol``."""
    for _ in range(12):
        twist = pin.log6(pin.SE3(fk(q)).actInv(target_pose)).vector  # body frame, [v; w]
        error = np.append(twist, _wrap(goal - arm_angle(q, convention, reference)))
        if np.max(np.abs(error)) < tol:
            return q
        q = q + np.linalg.solve(augmented_jacobian(q, convention, reference, "tool0"), error)
    return None


def _why_stuck(q, convention, reference) -> str:
    q2, q6 = abs(_wrap(q[1])), abs(_wrap(q[5]))
    if min(q2, q6) < 1e-2:
        which = "shoulder (q2 = 0)" if q2 <= q6 else "wrist (q6 = 0)"
        return f"{which} algorithmic singularity: the self-motion no longer changes the arm angle"
    if convention == "seed":
        g = arm_angle_geometry(q, reference)
        if abs(g.h4 @ g.reference) < 1e-2:
            return "the seed's arm angle jumps here (h4 . e_r changes sign, the sign factor of Eq. 14)"
    try:
        rate = arm_angle_rate(q, convention, reference)
    except ArmAngleError as exc:
        return str(exc)
    if abs(rate) < 1e-2:
        return (
            "augmentation singularity: the arm angle has an extremum along the self-motion "
            f"(d psi/dq . n = {rate:.1e})"
        )
    return "Newton's method does not converge (a kinematic singularity nearby?)"


def move_arm_angle(
    q: ArrayLike,
    delta: float,
    convention: str = "abb",
    reference: str | ArrayLike = "z",
    max_step: float = math.radians(1.0),
    tol: float = 1e-12,
) -> np.ndarray:
    """Joint values that change the arm angle by ``delta`` (radians) with tool0 held where it is.

    Follows the arm-angle self-motion from ``q`` in steps of at most ``max_step`` of arm angle,
    each predicted with :func:`self_motion` and corrected by Newton's method on the 7x7 augmented
    Jacobian until the tool0 pose error (``log6``, m and rad) and the arm-angle error are below
    ``tol``; a step that does not converge is halved. The result may leave the joint limits
    (check with :func:`yumi_pin.within_limits`). Raises :class:`ArmAngleError` (or a subclass),
    saying how far it got and why, if the path meets a singularity or the arm angle cannot reach
    the target on this branch of the self-motion (it has an extremum at an augmentation singularity).
    """
    q = as_joint_vector(q).copy()
    if not math.isfinite(delta):
        raise ValueError(f"the arm-angle change must be a finite number of radians, got {delta}")
    if not max_step > 0:
        raise ValueError(f"max_step must be positive, got {max_step}")
    target_pose = pin.SE3(fk(q))
    start = arm_angle(q, convention, reference)
    done, step = 0.0, max_step
    while abs(delta - done) > 0.0:
        h = math.copysign(min(step, abs(delta - done)), delta)
        goal = start + done + h
        try:
            predicted = q + self_motion(q, convention, reference) * _wrap(
                goal - arm_angle(q, convention, reference)
            )
            corrected = _correct(predicted, target_pose, goal, convention, reference, tol)
        except (ArmAngleError, np.linalg.LinAlgError) as exc:
            reason = str(exc)
            corrected = None
        else:
            reason = None
        if corrected is not None:
            q, done, step = corrected, done + h, min(max_step, 2 * step)
            continue
        step /= 2
        if step < 1e-7:
            raise ArmAngleError(
                f"moved the arm angle by {math.degrees(done):.3f} of {math.degrees(delta):.3f} deg, then: "
                f"{reason or _why_stuck(q, convention, reference)}"
            )
    return q

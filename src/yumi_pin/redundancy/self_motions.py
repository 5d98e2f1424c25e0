"""The arm-angle self-motion, and moving along it with tool0 held (the seed, Section 4.2).

A 7R arm off its kinematic singularities has a one-dimensional self-motion: joint rates that leave
tool0 where it is (:func:`yumi_pin.kinematics.null_space`). The arm-angle self-motion is the one that changes
the arm angle at unit rate; it exists unless the arm angle's gradient is blind to the null space (an
algorithmic singularity, see :mod:`yumi_pin.singularities.algorithmic`). Joint values in radians,
positions in metres.
"""

from __future__ import annotations

import math

import numpy as np
import pinocchio as pin
from numpy.typing import ArrayLike

from yumi_pin.arms import Arm
from yumi_pin.errors import AlgorithmicSingularityError, ArmAngleError, InputError
from yumi_pin.kinematics import State, as_state, null_space
from yumi_pin.redundancy.arm_angles import (
    arm_angle,
    arm_angle_geometry,
    arm_angle_jacobian,
    augmented_jacobian,
    convention_of,
)
from yumi_pin.tolerances import (
    ALGORITHMIC_TOL,
    LOCKED_RATE,
    MOVE_MAX_STEP_FLOOR,
    MOVE_MAX_STEPS,
    MOVE_MIN_STEP,
    MOVE_TOL,
    MOVE_TOL_FLOOR,
    STUCK_REASON_TOL,
)
from yumi_pin.validation import at_least, finite, non_negative

__all__ = ["arm_angle_rate", "move_arm_angle", "self_motion"]


def _one_redundant(state: State) -> State:
    if state.arm.nq != 7:
        raise InputError(
            f"the self-motion needs a 7-joint arm (one joint more than the six of a pose); "
            f"the arm {state.arm.name!r} has {state.arm.nq}"
        )
    return state


def arm_angle_rate(
    q: ArrayLike | State, convention: str = "abb", reference: str | ArrayLike = "z", *, arm: Arm | None = None
) -> float:
    """``d psi/dq . n``: radians of arm angle per radian of joint motion along the unit self-motion n.

    n is :func:`yumi_pin.kinematics.null_space` (oriented by the minors of J). NaN at a kinematic singularity
    (no unique self-motion). Zero at an algorithmic singularity. Raises like :func:`yumi_pin.arm_angle`
    where the arm angle is undefined.
    """
    state = _one_redundant(as_state(q, arm))
    n = null_space(state)
    g = arm_angle_jacobian(state, convention, reference)[0]
    return float(g @ n[:, 0]) if n.shape[1] == 1 else math.nan


def self_motion(
    q: ArrayLike | State,
    convention: str = "abb",
    reference: str | ArrayLike = "z",
    *,
    tol: float = ALGORITHMIC_TOL,
    arm: Arm | None = None,
) -> np.ndarray:
    """The joint rates (n,) that change the arm angle at 1 rad/s while tool0 stays still.

    ``J v = 0`` and ``d psi/dq . v = 1``. Raises :class:`ArmAngleError` at a kinematic singularity
    (the self-motion is not unique) and :class:`AlgorithmicSingularityError` within ``tol`` of an
    algorithmic one: where the unit self-motion changes the arm angle by less than ``tol`` rad per
    rad (default :data:`yumi_pin.tolerances.ALGORITHMIC_TOL`, 1e-3; the augmentation measure of
    :func:`yumi_pin.algorithmic_singularities`), as at q2 = 0, where the only self-motion is the 1-3
    counter-rotation, and next to it (at q2 = 1e-9 the rates would be 4e8 rad/s: noise).
    """
    state = _one_redundant(as_state(q, arm))
    n = null_space(state)
    if n.shape[1] != 1:
        raise ArmAngleError(
            f"kinematic singularity: J has rank {state.arm.nq - n.shape[1]}, so the self-motion is not unique"
        )
    n = n[:, 0]
    convention = convention_of(convention)
    tol = max(non_negative(tol, "tol", "rad per rad"), LOCKED_RATE)
    rate = float(arm_angle_jacobian(state, convention, reference)[0] @ n)
    if not abs(rate) >= tol:
        by = f"only {abs(rate):.1e}" if abs(rate) >= LOCKED_RATE else "0 to rounding"
        raise AlgorithmicSingularityError(
            f"algorithmic singularity: the self-motion does not change the arm angle ({by} rad per rad "
            f"of unit self-motion, below {tol:g}; {convention} convention)"
        )
    return n / rate


def _wrap(angle: float) -> float:
    return math.remainder(angle, 2 * math.pi)


def _correct(state: State, target_pose, goal, convention, reference, tol, data) -> State | None:
    """Newton's method on [tool0 pose; arm angle] from ``state``; None if it does not reach ``tol``."""
    for _ in range(12):
        twist = pin.log6(pin.SE3(state.fk).actInv(target_pose)).vector  # body frame, [v; w]
        error = np.append(twist, _wrap(goal - arm_angle(state, convention, reference)))
        if np.max(np.abs(error)) < tol:
            return state
        step = np.linalg.solve(augmented_jacobian(state, convention, reference, state.arm.tool_link), error)
        state = state.at(state.q + step, data)
    return None


def _why_stuck(state: State, convention, reference) -> str:
    arm = state.arm
    near = [
        (abs(_wrap(state.q[spec.joint - 1])), name, spec)
        for name, spec in (("shoulder", arm.shoulder), ("wrist", arm.wrist))
        if spec is not None
    ]
    if near and min(near)[0] < STUCK_REASON_TOL:
        _, name, spec = min(near, key=lambda t: t[0])
        which = f"{name} (q{spec.joint} = 0)"
        return f"{which} algorithmic singularity: the self-motion no longer changes the arm angle"
    if convention == "seed":
        g = arm_angle_geometry(state, reference)
        if abs(g.h4 @ g.reference) < STUCK_REASON_TOL:
            return "the seed's arm angle jumps here (h4 . e_r changes sign, the sign factor of Eq. 14)"
    try:
        rate = arm_angle_rate(state, convention, reference)
    except ArmAngleError as exc:
        return str(exc)
    if abs(rate) < STUCK_REASON_TOL:
        return (
            "augmentation singularity: the arm angle has an extremum along the self-motion "
            f"(d psi/dq . n = {rate:.1e})"
        )
    return "Newton's method does not converge (a kinematic singularity nearby?)"


def move_arm_angle(
    q: ArrayLike | State,
    delta: float,
    convention: str = "abb",
    reference: str | ArrayLike = "z",
    max_step: float = math.radians(1.0),
    tol: float = MOVE_TOL,
    *,
    arm: Arm | None = None,
) -> np.ndarray:
    """Joint values that change the arm angle by ``delta`` (radians) with tool0 held where it is.

    Follows the arm-angle self-motion from ``q`` in steps of at most ``max_step`` of arm angle,
    each predicted with :func:`self_motion` and corrected by Newton's method on the augmented
    Jacobian until the tool0 pose error (``log6``, m and rad) and the arm-angle error are below
    ``tol``; a step that does not converge is halved. It stops when the change is made, when a step
    halves below ``MOVE_MIN_STEP`` (1e-7 rad), or after ``MOVE_MAX_STEPS`` (2,000) steps;
    ``max_step`` is at least ``MOVE_MAX_STEP_FLOOR`` (1e-4 rad) and ``tol`` at least 1e-15
    (:mod:`yumi_pin.tolerances`). The result may leave the joint limits
    (check with :func:`yumi_pin.within_limits`). Raises :class:`ArmAngleError` (or a subclass),
    saying how far it got and why, if the path meets a singularity or the arm angle cannot reach
    the target on this branch of the self-motion (it has an extremum at an augmentation singularity).
    """
    state = _one_redundant(as_state(q, arm))
    convention = convention_of(convention)
    delta = finite(delta, "the arm-angle change", "radians")
    max_step = at_least(max_step, MOVE_MAX_STEP_FLOOR, "max_step", "radians")
    tol = at_least(tol, MOVE_TOL_FLOOR, "tol", "metres and radians")
    data = pin.Data(state.model)  # this call's own workspace
    target_pose = pin.SE3(state.fk)
    start = arm_angle(state, convention, reference)
    done, step = 0.0, max_step
    for _ in range(MOVE_MAX_STEPS):
        if abs(delta - done) == 0.0:
            break
        h = math.copysign(min(step, abs(delta - done)), delta)
        goal = start + done + h
        try:
            # the predictor: any rate the arithmetic resolves (the corrector decides what works)
            predicted = state.q + self_motion(state, convention, reference, tol=LOCKED_RATE) * _wrap(
                goal - arm_angle(state, convention, reference)
            )
            corrected = _correct(
                state.at(predicted, data), target_pose, goal, convention, reference, tol, data
            )
        except (ArmAngleError, np.linalg.LinAlgError) as exc:
            reason = str(exc)
            corrected = None
        else:
            reason = None
        if corrected is not None:
            state, done, step = corrected, done + h, min(max_step, 2 * step)
            continue
        step /= 2
        if step < MOVE_MIN_STEP:
            raise ArmAngleError(
                f"moved the arm angle by {math.degrees(done):.3f} of {math.degrees(delta):.3f} deg, then: "
                f"{reason or _why_stuck(state, convention, reference)}"
            )
    else:
        if abs(delta - done) > 0.0:
            raise ArmAngleError(
                f"moved the arm angle by {math.degrees(done):.3f} of {math.degrees(delta):.3f} deg in "
                f"{MOVE_MAX_STEPS} steps of at most {max_step:g} rad, then gave up: take a larger max_step"
            )
    return np.array(state.q)

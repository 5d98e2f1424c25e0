"""Inverse kinematics by tool0 pose, arm angle and configuration: every solution, exact.

:func:`ik` solves ``fk(q) = pose`` and ``arm_angle(q) = psi`` for all q. The method
(:mod:`yumi_pin.inverse.reduction`, :mod:`yumi_pin.inverse.search`, ``docs/ik.md``): the pose and two joints,
q2 and q6, give the other five in closed form; a grid over (q2, q6) with an exclusion test finds every
cell that can hold a solution; Newton's method on the seven equations (with the augmented Jacobian
``[J; d psi/dq]``) makes each one exact. Radians and metres, base frame, joints in the seed's order.
"""

import math

import numpy as np
import pinocchio as pin

from yumi_pin.arms import Arm
from yumi_pin.errors import ArmAngleError
from yumi_pin.inverse.inputs import Prepared, Problem, joint_margin, representatives
from yumi_pin.inverse.results import IKSolution
from yumi_pin.inverse.search import first_rows, roots, wrap
from yumi_pin.kinematics import State, arm_model
from yumi_pin.redundancy import arm_angle
from yumi_pin.resolution import resolved
from yumi_pin.singularities import config_label
from yumi_pin.tolerances import IK_DUPLICATE_TOL, IK_EXACT_TOL, IK_FAMILY_TOL, RESIDUAL_FLOOR

#: Members sampled along a continuum of solutions to pick the one with the largest margin.
FAMILY_SAMPLES = 720

__all__ = ["solve"]


def _unique(qs: np.ndarray) -> np.ndarray:
    """The rows of ``qs`` that differ (modulo 2 pi, by more than IK_DUPLICATE_TOL in some joint)
    from every earlier one."""
    if not len(qs):
        return qs.reshape(0, 7)
    # Newton's end points of one root agree to ~1e-14: most duplicates go at once
    first = first_rows(np.round(wrap(qs) / IK_DUPLICATE_TOL))
    qs = qs[np.sort(first)]
    keep = np.zeros(len(qs), dtype=bool)
    for i in range(len(qs)):
        kept = qs[keep]
        keep[i] = (
            not len(kept) or float(np.min(np.max(np.abs(wrap(kept - qs[i])), axis=1))) > IK_DUPLICATE_TOL
        )
    return qs[keep]


def _families(q: np.ndarray, arm: Arm) -> tuple[tuple[int, int], ...]:
    """The pairs of coincident axes (YuMi: (1, 3) at q2 = 0, (5, 7) at q6 = 0) whose counter-rotation
    keeps tool0 and the arm angle at ``q``: there the solutions form a continuum."""
    return tuple(
        pair.axes
        for pair in (arm.shoulder, arm.wrist)
        if pair is not None and abs(math.remainder(q[pair.joint - 1], 2 * math.pi)) < IK_FAMILY_TOL
    )


def _collapse(qs: np.ndarray, arm: Arm) -> np.ndarray:
    """One solution per continuum: roots on a counter-rotation family (:func:`_families`) that differ
    only along it become its member with the largest joint-limit margin."""
    out, groups = [], {}
    for q in qs:
        fam = _families(q, arm)
        if not fam:
            out.append(q)
            continue
        moving = [i - 1 for pair in fam for i in pair]
        key = np.concatenate([np.delete(q, moving), [q[a - 1] + q[b - 1] for a, b in fam]])
        for kfam, kkey, _ in groups.values():
            if kfam == fam and np.max(np.abs(wrap(kkey - key))) < 1e-6:
                break
        else:
            groups[len(groups)] = (fam, key, q)
    samples = FAMILY_SAMPLES
    for fam, _, q in groups.values():
        t = np.linspace(-math.pi, math.pi, samples if len(fam) == 1 else samples // 6, endpoint=False)
        members = q[None, :]
        for a, b in fam:
            moved = np.repeat(members, len(t), axis=0)
            shift = np.tile(t, len(members))
            moved[:, a - 1] += shift
            moved[:, b - 1] -= shift
            members = wrap(moved)
        moving = [i - 1 for pair in fam for i in pair]  # the other joints' margins do not change
        margin = np.min(np.minimum(members - arm.lower, arm.upper - members)[:, moving], axis=1)
        out.append(members[int(np.argmax(margin))])
    return np.array(out).reshape(-1, qs.shape[1] if qs.ndim == 2 else 7)


def _solution(q: np.ndarray, p: Problem, psi_target: float, model, data) -> IKSolution | None:
    q = wrap(q)
    reps = representatives(q, p.arm)
    inside = len(reps) > 0
    if p.within_limits and not inside:
        return None  # not asked for: skip the checks
    if inside:
        q = reps[np.argmin(np.sum(np.abs(reps), axis=1))]
    state = State(q, p.arm, model, data)
    err = pin.SE3(state.fk).actInv(pin.SE3(p.pose))
    pos, rot = float(np.linalg.norm(err.translation)), float(np.linalg.norm(pin.log3(err.rotation)))
    try:
        psi = arm_angle(state, p.convention, p.reference)
    except ArmAngleError:
        return None  # the arm angle is undefined at this solution (h4 along S-W): not a solution
    dpsi = abs(float(wrap(psi - psi_target)))
    if max(pos, rot, dpsi) > IK_EXACT_TOL:
        return None
    return IKSolution(
        q=q,
        alternatives=reps,
        config=config_label(state),
        within_limits=inside,
        arm_angle=psi,
        position_error=resolved(pos, RESIDUAL_FLOOR),
        rotation_error=resolved(rot, RESIDUAL_FLOOR),
        arm_angle_error=resolved(dpsi, RESIDUAL_FLOOR),
        margin=joint_margin(q, p.arm),
        family=_families(q, p.arm),
        convention=p.convention,
        reference=p.reference,
        arm=p.arm,
    )


def solve(p: Problem, prep: Prepared, psi: float | None = None) -> list[IKSolution]:
    """All solutions of the prepared problem at the arm angle ``psi`` (default the problem's)."""
    g = prep.grid
    if g is None:  # beyond the arm's reach
        return []
    psi = p.psi if psi is None else psi
    qs = _collapse(_unique(roots(g, p.pose, psi)), p.arm)
    model = arm_model(p.arm)
    data = pin.Data(model)
    out = []
    for q in qs:
        sol = _solution(q, p, psi, model, data)
        if sol is None:
            continue
        if p.within_limits and not sol.within_limits:
            continue
        if p.config is not None and tuple(sol.config) != tuple(p.config):
            continue
        out.append(sol)
    out.sort(key=lambda x: (tuple(-c for c in x.config), tuple(x.q)))
    return out

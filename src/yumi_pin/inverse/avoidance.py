"""Escaping a singular pose with the self-motion, tool0 held where it is (the seed's Section 4.3).

The seed: most category-A singularities need q2 = 0 (axes 1 and 3 coincide), so turning joints 1
and 3 against each other keeps tool0 still and leaves the singularity; most category-B ones need
q6 = 0, escaped the same way with joints 5 and 7; category C is left by changing the arm angle.
"The only end-effector poses that cannot be reached in a joint position that does not correspond
to a kinematic singularity" are, it says, those with two of q2 = 0, q4 = -90 deg and q6 = 0.

:func:`escape` tries each self-motion through ``q`` that applies (the counter-rotation of a pair
of coincident axes, as the arm's data name them; the arm angle, followed by :func:`yumi_pin.ik`),
walks it both ways until the pose is ``clearance`` (rad, joint space) from the nearest singular
pose, and returns the one with the least joint motion. If none gets there, it looks for another
solution of the same tool0 pose (on another branch of the self-motion, so not reachable by a
continuous motion that holds tool0) and says so. Radians; tool0 in the base frame.
"""

from __future__ import annotations

import math
from collections.abc import Mapping
from dataclasses import dataclass, field

import numpy as np
import pinocchio as pin
from numpy.typing import ArrayLike

from yumi_pin.arms import Arm
from yumi_pin.errors import ArmAngleError, InputError
from yumi_pin.immutable import ReadOnlyMapping, read_only
from yumi_pin.inverse.inputs import prepared, problem
from yumi_pin.inverse.search import wrap
from yumi_pin.inverse.solver import solve
from yumi_pin.kinematics import as_state
from yumi_pin.redundancy import arm_angle
from yumi_pin.resolution import resolved
from yumi_pin.singularities import classify
from yumi_pin.singularities.distance import nearest_found
from yumi_pin.tolerances import IK_EXACT_TOL, RESIDUAL_FLOOR
from yumi_pin.validation import positive

__all__ = ["ESCAPE_CLEARANCE", "MAX_CLEARANCE", "Escape", "escape"]

#: The default clearance (rad, joint space) from the nearest singular pose.
ESCAPE_CLEARANCE = math.radians(5.0)
#: The largest clearance taken (rad; 180 deg), as the classification's tolerance: the nearest
#: singular pose is a local solve's, so a wider one means nothing, and asking for one sent the search
#: for another solution through the whole arm-angle range (1e15 rad took over 10 s).
MAX_CLEARANCE = math.pi
#: Steps (rad) along each self-motion, and how far each goes (a counter-rotation a half turn; the
#: arm angle a half turn either way).
ESCAPE_STEP = math.radians(2.0)
ESCAPE_REACH = math.pi
#: A pair of axes counts as coincident when its middle joint is within this of 0 (rad): the
#: counter-rotation then holds tool0 to IK_EXACT_TOL.
COINCIDENT_TOL = 1e-12


@dataclass(frozen=True, eq=False)
class Escape:
    """:func:`escape`'s answer.

    ``q`` (7,) rad: the joint values found (``start`` if not escaped); ``escaped``: whether ``q``
    is at least ``clearance`` from the nearest singular pose; ``motion``: how (``"1-3
    self-motion"``, ``"5-7 self-motion"``, ``"arm angle"``, ``"another solution"`` or None);
    ``joint_motion``: |q - start| (rad, each joint wrapped); ``singular_distance``: from q (rad);
    ``category``: the seed's category of ``start`` (A, B, C, None if not a listed case);
    ``pose_error``: tool0 position (m) plus rotation (rad) error of q (0.0 below
    :data:`yumi_pin.tolerances.RESIDUAL_FLOOR`: rounding); ``reason``: why not escaped,
    or why the answer is another solution; ``attempts``: each self-motion tried and the joint motion
    (rad) it needed to reach the clearance, None where it did not; ``within_limits`` and
    ``start_within_limits``: whether ``q`` and ``start`` are within the arm's joint limits.
    """

    q: np.ndarray
    start: np.ndarray
    escaped: bool
    motion: str | None
    joint_motion: float
    singular_distance: float
    clearance: float
    category: str | None
    pose_error: float
    reason: str | None = None
    attempts: Mapping[str, float | None] = field(default_factory=dict)
    within_limits: bool = True
    start_within_limits: bool = True

    def __post_init__(self) -> None:
        object.__setattr__(self, "q", read_only(self.q))
        object.__setattr__(self, "start", read_only(self.start))
        object.__setattr__(self, "attempts", ReadOnlyMapping(dict(self.attempts)))


def _distance(q: np.ndarray, arm: Arm, below: float = 0.0) -> float:
    """The distance (rad) to the nearest singular pose found from q (the multi-start of
    :mod:`yumi_pin.singularities.distance`); NaN (never "clear") when it finds none: a clearance is
    claimed only on evidence. Where q's own solve lands nearer than ``below``, that landing is the
    answer (the other starts could only find a nearer one: q is not clear either way)."""
    _, found, d = nearest_found(np.asarray(q, dtype=float)[None], arm, enough=below)
    return float(d[0]) if found[0] else math.nan


def _pose_error(q: np.ndarray, pose: np.ndarray, arm: Arm) -> float:
    err = pin.SE3(as_state(q, arm).fk).actInv(pin.SE3(pose))
    return resolved(np.linalg.norm(err.translation) + np.linalg.norm(pin.log3(err.rotation)), RESIDUAL_FLOOR)


def _walk(path, start: np.ndarray, clearance: float, arm: Arm):
    """Follow ``path(t)`` (joint values or None) for t = step, 2 step, ... both ways; the first point
    at ``clearance``, refined by bisection; (q, distance) with the least joint motion, or None."""
    best = None
    for sign in (1.0, -1.0):
        prev_t, t = 0.0, ESCAPE_STEP
        while t <= ESCAPE_REACH + 1e-12:
            q = path(sign * t)
            if q is None:
                break
            if _distance(q, arm, clearance) >= clearance:
                lo, hi, q_hi = prev_t, t, q
                for _ in range(10):
                    mid = 0.5 * (lo + hi)
                    qm = path(sign * mid)
                    if qm is not None and _distance(qm, arm, clearance) >= clearance:
                        hi, q_hi = mid, qm
                    else:
                        lo = mid
                motion = float(np.linalg.norm(wrap(q_hi - start)))
                if best is None or motion < best[0]:
                    best = (motion, q_hi)
                break
            prev_t, t = t, t + ESCAPE_STEP
    return best


def escape(
    q: ArrayLike,
    clearance: float = ESCAPE_CLEARANCE,
    convention: str = "abb",
    reference: str | ArrayLike = "z",
    other_solutions: bool = True,
    *,
    arm: Arm | None = None,
) -> Escape:
    """Joint values with the tool0 pose of ``q`` (to 1e-10) at least ``clearance`` (rad, at most
    :data:`MAX_CLEARANCE`) from the nearest singular pose, with the least joint motion along a
    self-motion; see the module docstring.

    ``convention``/``reference``: the arm angle followed. ``other_solutions``: when no self-motion
    through ``q`` escapes, look for another solution of the pose (a jump, said so in ``motion``).
    The result may leave the joint limits (check ``yumi_pin.within_limits``).
    """
    state = as_state(q, arm)
    arm, start = state.arm, state.q
    clearance = positive(clearance, "clearance", "radians")
    if clearance > MAX_CLEARANCE:
        raise InputError(f"clearance must be at most {MAX_CLEARANCE:.6g} rad (180 deg), got {clearance!r}")
    pose = state.fk
    cases = classify(state).cases
    categories = sorted(
        {arm.cases.get(c).category for c in cases if arm.cases is not None and c in arm.cases}
    )
    category = "".join(categories) or None
    d0 = _distance(start, arm)

    attempts: dict[str, float | None] = {}

    def result(qn, motion, reason=None) -> Escape:
        d = _distance(qn, arm)
        return Escape(
            q=qn,
            start=start,
            escaped=d >= clearance,
            motion=motion,
            joint_motion=float(np.linalg.norm(wrap(qn - start))),
            singular_distance=d,
            clearance=clearance,
            category=category,
            pose_error=_pose_error(qn, pose, arm),
            reason=reason,
            attempts=attempts,
            within_limits=arm.within_limits(qn),
            start_within_limits=arm.within_limits(start),
        )

    if d0 >= clearance:
        return result(start.copy(), None, None)
    found: list[tuple[float, np.ndarray, str]] = []
    for pair in (arm.shoulder, arm.wrist):
        if pair is None or abs(math.remainder(start[pair.joint - 1], 2 * math.pi)) > COINCIDENT_TOL:
            continue
        a, b = pair.axes
        direction = np.zeros(arm.nq)
        direction[a - 1], direction[b - 1] = 1.0, -1.0
        hit = _walk(lambda t, d=direction: start + t * d, start, clearance, arm)
        attempts[f"{a}-{b} self-motion"] = None if hit is None else hit[0]
        if hit is not None:
            found.append((hit[0], hit[1], f"{a}-{b} self-motion"))
    hit = _along_arm_angle(start, pose, clearance, convention, reference, arm)
    attempts["arm angle"] = None if hit is None else hit[0]
    if hit is not None:
        found.append((hit[0], hit[1], "arm angle"))
    if found:
        _, qn, motion = min(found, key=lambda f: f[0])
        return result(qn, motion)
    why = (
        f"no self-motion through q (the counter-rotations of coincident axes, the arm angle) gets "
        f"{math.degrees(clearance):.3g} deg from the nearest singular pose"
    )
    if other_solutions:
        other = _other_solution(start, pose, clearance, convention, reference, arm)
        if other is not None:
            return result(other, "another solution", why + "; another solution of the pose does")
    return result(
        start.copy(), None, why + ("; nor does any other solution of the pose" if other_solutions else "")
    )


def _along_arm_angle(start, pose, clearance, convention, reference, arm):
    """The arm-angle self-motion through ``start``, followed with :func:`yumi_pin.ik`."""
    try:
        psi0 = arm_angle(start, convention, reference, arm=arm)
        p = problem(pose, psi0, convention, reference, False, None, arm)
        prep = prepared(p)
    except (ArmAngleError, ValueError):
        return None
    cache: dict[float, np.ndarray | None] = {}
    trail = {1.0: [start], -1.0: [start]}

    def path(t: float) -> np.ndarray | None:
        if t in cache:
            return cache[t]
        sign = 1.0 if t > 0 else -1.0
        prev = trail[sign][-1]
        sols = [s.q for s in solve(p, prep, float(wrap(psi0 + t)))]
        near = min(sols, key=lambda x: float(np.max(np.abs(wrap(x - prev)))), default=None)
        if near is None or np.max(np.abs(wrap(near - prev))) > 0.5:  # lost the branch
            cache[t] = None
            return None
        near = prev + wrap(near - prev)
        cache[t] = near
        trail[sign].append(near)
        return near

    return _walk(path, start, clearance, arm)


def _other_solution(start, pose, clearance, convention, reference, arm):
    """The solution of ``pose`` (any arm angle, every step of the sweep) nearest ``start`` that is
    ``clearance`` from the singular set, or None."""
    try:
        p = problem(pose, 0.0, convention, reference, False, None, arm)
        prep = prepared(p)
    except (ArmAngleError, ValueError):
        return None
    best = None
    for psi in -math.pi + ESCAPE_STEP * np.arange(math.ceil(2 * math.pi / ESCAPE_STEP)):
        for s in solve(p, prep, float(psi)):
            motion = float(np.linalg.norm(wrap(s.q - start)))
            if best is not None and motion >= best[0]:
                continue
            if _pose_error(s.q, pose, arm) <= IK_EXACT_TOL and _distance(s.q, arm, clearance) >= clearance:
                best = (motion, s.q)
    return None if best is None else best[1]

"""The nearest pose to a given one on a set defined by equations: one local solver for all such questions.

"How far is q from a singular pose", "from the pose where a case of the seed holds", "from the
third configuration boundary" all ask for the nearest x (joint-space norm) with ``F(x, u) = 0``,
where u are auxiliary unknowns (a lost wrench, combination coefficients; possibly none).
:func:`project` answers them with Newton steps on the linearised equations, each step the one
that lands nearest to q (the auxiliary unknowns move freely). Its fixed points are the poses on
the set where the step from q is normal to it: local nearest points.
"""

from __future__ import annotations

import math
from collections.abc import Callable
from dataclasses import dataclass

import numpy as np
from numpy.typing import ArrayLike

from yumi_pin.arms import Arm, resolve
from yumi_pin.immutable import read_only
from yumi_pin.resolution import resolved
from yumi_pin.tolerances import (
    DISTANCE_FLOOR,
    ILL_CONDITIONED,
    MAX_STEP,
    PROJECTION_RCOND,
    PROJECTION_STEP_TOL,
    SINGULAR_F_TOL,
    STALL_STEPS,
)
from yumi_pin.validation import whole

__all__ = ["MAX_STEP", "Projection", "joint_distance", "landing", "project"]

Equations = Callable[[np.ndarray, np.ndarray], tuple[np.ndarray, np.ndarray]]

#: The most steps a projection may be asked for (``max_iter``): each is one Jacobian and one solve.
MAX_ITER_CAP = 100_000


def joint_distance(x: ArrayLike, start: ArrayLike) -> float | np.ndarray:
    """Joint-space Euclidean distance (rad) between poses, one pair or the rows of (B, n) stacks;
    0.0 below :data:`yumi_pin.tolerances.DISTANCE_FLOOR` (a start already on a set lands ~1e-16 away,
    other digits on another machine)."""
    return resolved(np.linalg.norm(np.subtract(x, start), axis=-1), DISTANCE_FLOOR)


def landing(x: ArrayLike | None) -> np.ndarray | None:
    """A pose found by a solve, as it is reported (rad): a joint value within
    :data:`yumi_pin.tolerances.DISTANCE_FLOOR` of 0 is 0.0 (an exact 0, as on a q2 = 0 stratum,
    comes out of the solve as +-1e-16, other digits on another machine). None stays None."""
    return None if x is None else resolved(x, DISTANCE_FLOOR)


@dataclass(frozen=True, eq=False)
class Projection:
    """The pose ``q`` found nearest to ``start`` (radians), the auxiliary unknowns ``extra`` there,
    whether the solve converged, the residual norm of the equations and the iterations taken.

    ``stalled`` is True when the pose was accepted on the residual alone: where strata of the set
    meet, a solve can creep (its steps stop shrinking, or shrink only linearly) with its residual
    below the stall tolerance. The pose is then on the set, and its distance an upper bound of the
    local nearest one's.
    """

    q: np.ndarray
    start: np.ndarray
    extra: np.ndarray
    converged: bool
    residual: float
    iterations: int
    stalled: bool = False

    def __post_init__(self) -> None:
        for name in ("q", "start", "extra"):
            object.__setattr__(self, name, read_only(getattr(self, name)))

    @property
    def distance(self) -> float:
        """Joint-space distance from ``start`` to ``q`` (rad); 0.0 below
        :data:`yumi_pin.tolerances.DISTANCE_FLOOR` (a start already on the set lands ~1e-16 away)."""
        return joint_distance(self.q, self.start)


def project(
    q: ArrayLike,
    equations: Equations,
    extra: ArrayLike = (),
    *,
    f_tol: float = SINGULAR_F_TOL,
    step_tol: float = PROJECTION_STEP_TOL,
    stall_f_tol: float | None = None,
    max_iter: int = 200,
    extra_weight: float = 1.0,
    start: ArrayLike | None = None,
    arm: Arm | None = None,
) -> Projection:
    """The nearest pose to ``q`` (locally) with ``equations(x, extra) = 0``.

    ``equations(x, u)`` returns the residuals F and their Jacobian over ``(x, u)`` (columns: the
    arm's joints, then u). The pose moves by at most :data:`MAX_STEP` per step, and below that a
    step is halved when it stops shrinking (a full step can cycle where the set curves more than
    1/distance). The solve has converged when ``|F| < f_tol`` and the last step moved the pose by
    less than ``step_tol`` (rad); far from q the iteration converges only linearly, so ``step_tol``
    is also how well the distance is known. Where strata of the set meet, the steps can stay below
    ``step_tol`` without the residual reaching ``f_tol``, or shrink only linearly: with
    ``stall_f_tol`` given, the pose is accepted (``stalled``) with ``|F| < stall_f_tol`` after
    :data:`yumi_pin.tolerances.STALL_STEPS` such steps, or after ``max_iter`` steps; and at once
    where the linearised equations are ill-conditioned (singular values below
    :data:`yumi_pin.tolerances.ILL_CONDITIONED` of the largest, as where sheets of the set cross),
    since the next step there would be decided by the last bits of the arithmetic. Each step is the
    minimum-norm least-squares solution of the linearised equations, from an SVD of their Jacobian
    (``numpy.linalg.lstsq`` with the cutoff :data:`yumi_pin.tolerances.PROJECTION_RCOND`). ``arm``
    (default YuMi) gives the number of joints ``q`` must have.
    """
    nq = resolve(arm).nq
    max_iter = whole(max_iter, "max_iter", 1, MAX_ITER_CAP)
    q = resolve(arm).joint_vector(q)
    x = q.copy() if start is None else resolve(arm).joint_vector(start).copy()
    u = np.array(extra, dtype=float)
    previous = math.inf
    still = 0  # consecutive steps below step_tol
    for it in range(max_iter):
        f, a = equations(x, u)
        residual = float(np.linalg.norm(f))
        if extra_weight != 1.0:
            a = np.concatenate([a[:, :nq], a[:, nq:] / extra_weight], axis=1)
        target = np.concatenate([q - x, np.zeros(u.size)])
        # the step nearest to the target that solves the linearised equations: by an SVD of A itself
        # (the normal equations A A^T square its condition number)
        z, _, _, sv = np.linalg.lstsq(a, a @ target + f, rcond=PROJECTION_RCOND)
        if stall_f_tol is not None and residual < stall_f_tol and sv[-1] < ILL_CONDITIONED * sv[0]:
            return Projection(x, q, u, True, residual, it + 1, True)  # on the set; the next step is noise
        step = target - z
        step[nq:] /= extra_weight
        size = float(np.linalg.norm(step[:nq]))
        if size > MAX_STEP:  # on the way: the pose moves by capped steps, the auxiliary unknowns freely
            step[:nq] *= MAX_STEP / size
        elif size > 0.9 * previous:  # near the end, a step that does not shrink: damp it
            step = 0.5 * step
        previous = size
        x, u = x + step[:nq], u + step[nq:]
        still = still + 1 if size < step_tol else 0
        exact = residual < f_tol
        stalled = not exact and stall_f_tol is not None and still >= STALL_STEPS and residual < stall_f_tol
        if size < step_tol and (exact or stalled):
            f, _ = equations(x, u)
            return Projection(x, q, u, True, float(np.linalg.norm(f)), it + 1, stalled)
    f, _ = equations(x, u)
    residual = float(np.linalg.norm(f))
    on_set = stall_f_tol is not None and residual < stall_f_tol  # slow, but on the set: an upper bound
    return Projection(x, q, u, on_set, residual, max_iter, on_set)

"""The nearest pose to a given one on a set defined by equations: one local solver for all such questions.

"How far is q from a singular pose", "from the pose where a case of the seed holds", "from the
third configuration boundary" all ask for the nearest x (joint-space norm) with ``F(x, u) = 0``,
where u are auxiliary unknowns (a lost wrench, combination coefficients; possibly none).
:func:`project` answers them with Newton steps on the linearised equations, each step the one
that lands nearest to q (the auxiliary unknowns move freely). Its fixed points are the poses on
the set where the step from q is normal to it: local nearest points.
"""

from __future__ import annotations

import functools
import math
from collections.abc import Callable
from concurrent.futures import ThreadPoolExecutor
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

__all__ = ["MAX_STEP", "Projection", "Projections", "joint_distance", "landing", "project", "project_rows"]

Equations = Callable[[np.ndarray, np.ndarray], tuple[np.ndarray, np.ndarray]]
#: ``equations(x, u, rows)``: F (B, r) and its Jacobian (B, r, n + m) at the poses x (B, n) with the
#: unknowns u (B, m), for the solves ``rows`` (B,) of the stack (so each may have its own equations).
RowEquations = Callable[[np.ndarray, np.ndarray, np.ndarray], tuple[np.ndarray, np.ndarray]]
#: Stacks of this many linear solves or more are split over two threads (numpy's SVD releases the GIL).
_THREADED = 256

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


@dataclass(frozen=True, eq=False)
class Projections:
    """:func:`project_rows`' result: the fields of :class:`Projection`, one row per solve (B, ...)."""

    q: np.ndarray
    start: np.ndarray
    extra: np.ndarray
    converged: np.ndarray
    residual: np.ndarray
    iterations: np.ndarray
    stalled: np.ndarray

    def __len__(self) -> int:
        return len(self.q)

    @property
    def distance(self) -> np.ndarray:
        """(B,) joint-space distances from ``start`` to ``q`` (rad), as :attr:`Projection.distance`."""
        return joint_distance(self.q, self.start)

    def row(self, i: int) -> Projection:
        """Solve ``i`` as a :class:`Projection`."""
        return Projection(
            self.q[i],
            self.start[i],
            self.extra[i],
            bool(self.converged[i]),
            float(self.residual[i]),
            int(self.iterations[i]),
            bool(self.stalled[i]),
        )


def _pinv_solve(a: np.ndarray, rhs: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    u, s, vt = np.linalg.svd(a, full_matrices=False)
    keep = s > PROJECTION_RCOND * s[:, :1]
    inv = np.where(keep, 1.0 / np.where(keep, s, 1.0), 0.0)
    return np.einsum("bji,bj->bi", vt, inv * np.einsum("bji,bj->bi", u, rhs)), s


def _lstsq(a: np.ndarray, rhs: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """``numpy.linalg.lstsq(a, rhs, rcond=PROJECTION_RCOND)`` for a stack of a (B, r, c), rhs (B, r):
    the minimum-norm solutions (B, c) and the singular values (B, min(r, c)), from an SVD of each a
    (the normal equations would square its condition number). A solve's digits do not depend on the
    others in the stack. Large stacks go to two threads (numpy's SVD releases the GIL)."""
    if len(a) < _THREADED:
        return _pinv_solve(a, rhs)
    parts = list(_pool().map(_pinv_solve, np.array_split(a, 2), np.array_split(rhs, 2)))
    return np.concatenate([p[0] for p in parts]), np.concatenate([p[1] for p in parts])


@functools.cache
def _pool() -> ThreadPoolExecutor:
    return ThreadPoolExecutor(2, thread_name_prefix="yumi-pin-solve")


def project_rows(
    equations: RowEquations,
    q: np.ndarray,
    extra: np.ndarray | None = None,
    rows: np.ndarray | None = None,
    *,
    f_tol: float = SINGULAR_F_TOL,
    step_tol: float = PROJECTION_STEP_TOL,
    stall_f_tol: float | None = None,
    max_iter: int = 200,
    extra_weight: float = 1.0,
    start: np.ndarray | None = None,
) -> Projections:
    """:func:`project` of many solves at once: the nearest pose to each row of ``q`` (B, n; rad) with
    ``equations(x, u, rows) = 0`` (:data:`RowEquations`), the unknowns starting at ``extra`` (B, m)
    and the poses at ``start`` (B, n; default q). The same steps, caps, damping and stopping rules,
    applied to every solve still iterating (a mask of rows); ``rows`` (default 0 .. B-1) is handed to
    ``equations`` so each solve may have its own. A solve's digits do not depend on the other rows."""
    q = np.asarray(q, dtype=float)
    b, nq = q.shape
    x = (q if start is None else np.asarray(start, dtype=float)).copy()
    u = np.zeros((b, 0)) if extra is None else np.array(extra, dtype=float).reshape(b, -1)
    rows = np.arange(b) if rows is None else np.asarray(rows)
    previous, still = np.full(b, math.inf), np.zeros(b, dtype=int)
    active, converged, stalled = np.ones(b, dtype=bool), np.zeros(b, dtype=bool), np.zeros(b, dtype=bool)
    iterations = np.full(b, max_iter)
    on_set = -1.0 if stall_f_tol is None else stall_f_tol  # a residual below it is on the set
    for it in range(max_iter):
        idx = np.flatnonzero(active)
        if idx.size == 0:
            break
        f, a = equations(x[idx], u[idx], rows[idx])
        if extra_weight != 1.0:
            a[:, :, nq:] /= extra_weight
        residual = np.linalg.norm(f, axis=1)
        target = np.concatenate([q[idx] - x[idx], np.zeros((idx.size, u.shape[1]))], axis=1)
        # the step nearest to the target that solves the linearised equations
        z, sv = _lstsq(a, np.einsum("bij,bj->bi", a, target) + f)
        noise = (residual < on_set) & (sv[:, -1] < ILL_CONDITIONED * sv[:, 0])
        stop = idx[noise]  # on the set, where the next step would be decided by the last bits
        converged[stop], stalled[stop], active[stop], iterations[stop] = True, True, False, it + 1
        step = target - z
        step[:, nq:] /= extra_weight
        size = np.linalg.norm(step[:, :nq], axis=1)
        cap = size > MAX_STEP  # on the way: the pose moves by capped steps, the unknowns freely
        step[cap, :nq] *= (MAX_STEP / size[cap])[:, None]
        step[~cap & (size > 0.9 * previous[idx])] *= 0.5  # near the end, a step that does not shrink
        previous[idx] = size
        go = ~noise
        x[idx[go]], u[idx[go]] = x[idx[go]] + step[go, :nq], u[idx[go]] + step[go, nq:]
        small = size < step_tol
        still[idx] = np.where(small, still[idx] + 1, 0)
        hit = residual < f_tol
        slow = ~hit & (still[idx] >= STALL_STEPS) & (residual < on_set)
        done = go & small & (hit | slow)
        converged[idx[done]], stalled[idx[done]] = True, slow[done]
        active[idx[done]], iterations[idx[done]] = False, it + 1
    f, _ = equations(x, u, rows)
    final = np.linalg.norm(f, axis=1)
    out = active  # ran out of steps: slow, but on the set if the residual says so (an upper bound)
    converged[out] = stalled[out] = final[out] < on_set
    return Projections(x, q, u, converged, final, iterations, stalled)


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
    (cutoff :data:`yumi_pin.tolerances.PROJECTION_RCOND`). ``arm`` (default YuMi) gives the number
    of joints ``q`` must have. One solve of :func:`project_rows`, which runs many at once.
    """
    arm = resolve(arm)
    max_iter = whole(max_iter, "max_iter", 1, MAX_ITER_CAP)
    q = arm.joint_vector(q)
    x = q if start is None else arm.joint_vector(start)

    def one(xs: np.ndarray, us: np.ndarray, _: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
        f, a = equations(xs[0], us[0])
        return np.asarray(f, dtype=float)[None], np.array(a, dtype=float)[None]

    sol = project_rows(
        one,
        q[None],
        np.array(extra, dtype=float)[None],
        f_tol=f_tol,
        step_tol=step_tol,
        stall_f_tol=stall_f_tol,
        max_iter=max_iter,
        extra_weight=extra_weight,
        start=x[None],
    )
    return sol.row(0)

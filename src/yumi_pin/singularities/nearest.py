"""The nearest singular pose, and the nearest pose where given sets of joint screws are dependent.

Both are projections (:func:`yumi_pin.singularities.projection.project`) of q onto a set given by
equations on the dimensionless joint screws ``S(x)`` (:attr:`yumi_pin.State.screws`) and their
derivatives: ``J(x)^T W = 0`` with W orthonormal (the lost wrenches) for the singular set, and
``S_C(x) lambda_C = 0`` with ``|lambda_C| = 1`` for each set C. Joint values in radians.
"""

from __future__ import annotations

import itertools
from collections.abc import Callable, Sequence

import numpy as np
import pinocchio as pin
from numpy.typing import ArrayLike

from yumi_pin.arms import Arm
from yumi_pin.kinematics import State, as_state
from yumi_pin.singularities.projection import Projection, project
from yumi_pin.tolerances import (
    CIRCUIT_F_TOL,
    HELD_STEPS,
    HELD_WEIGHT,
    SINGULAR_F_TOL,
    STALL_F_TOL,
    VANISHED_COEFFICIENT,
)

__all__ = ["nearest_singular", "nearest_with_circuits"]


def _stepper(state: State) -> Callable[[np.ndarray], State]:
    """States at other poses for one solve, all computed with one Data of the solve's own."""
    data = pin.Data(state.model)
    return lambda x: state.at(x, data)


def _singular_equations(at: State, w: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """F(x, W) = [J^T W; upper(W^T W - I)] and its Jacobian over (x, vec W), J dimensionless."""
    s, d = at.screws, at.screw_derivatives  # d[k, i] = d S_i / d x_k
    n, c = s.shape[1], w.shape[1]
    rows_f, rows_a = [], []
    for j in range(c):
        rows_f.append(s.T @ w[:, j])
        block = np.zeros((n, n + 6 * c))
        block[:, :n] = np.einsum("kia,a->ik", d, w[:, j])
        block[:, n + 6 * j : n + 6 * (j + 1)] = s.T
        rows_a.append(block)
    for a, b in itertools.combinations_with_replacement(range(c), 2):
        rows_f.append(np.array([w[:, a] @ w[:, b] - (1.0 if a == b else 0.0)]))
        row = np.zeros((1, n + 6 * c))
        row[0, n + 6 * a : n + 6 * (a + 1)] += w[:, b]
        row[0, n + 6 * b : n + 6 * (b + 1)] += w[:, a]
        rows_a.append(row)
    return np.concatenate(rows_f), np.vstack(rows_a)


def nearest_singular(
    q: ArrayLike | State, corank: int = 1, max_iter: int = 200, *, arm: Arm | None = None
) -> Projection:
    """The nearest pose (locally, joint-space norm) to ``q`` where J has rank ``6 - corank`` or less.

    Solves ``J(x)^T W = 0`` with ``W`` 6 x corank orthonormal (the lost wrenches), minimising
    ``|x - q|`` (:func:`yumi_pin.singularities.projection.project`). The first and last joints do
    not move (they do not change the axes' relative geometry). Where strata of the singular set
    meet (the seed's rank-4 combinations) the lost wrench is not unique and the solve creeps; it is
    then accepted on its residual (``Projection.stalled``; :data:`yumi_pin.tolerances.STALL_F_TOL`).
    """
    state = as_state(q, arm)
    if isinstance(corank, bool) or corank not in (1, 2):
        raise ValueError(f"corank must be 1 or 2, got {corank!r}")
    corank = int(corank)
    _, _, vt_u = np.linalg.svd(state.screws.T)
    w0 = vt_u[-corank:]  # left singular vectors of the smallest singular values, one per row
    at = _stepper(state)

    def equations(x: np.ndarray, u: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
        return _singular_equations(at(x), u.reshape(corank, 6).T)

    return project(
        state.q,
        equations,
        w0.ravel(),
        f_tol=SINGULAR_F_TOL,
        stall_f_tol=STALL_F_TOL,
        max_iter=max_iter,
        arm=state.arm,
    )


def _circuit_equations(at: State, sets: Sequence[tuple[int, ...]], lams: list[np.ndarray]):
    """For each set C: S_C(x) lam_C = 0 and |lam_C|^2 = 1; the values and the Jacobian over (x, lams)."""
    s, d = at.screws, at.screw_derivatives
    nq = s.shape[1]
    n = nq + sum(len(c) for c in sets)
    rows_f, rows_a = [], []
    offset = nq
    for c, lam in zip(sets, lams, strict=True):
        idx = [i - 1 for i in c]
        rows_f.append(s[:, idx] @ lam)
        block = np.zeros((6, n))
        block[:, :nq] = np.einsum("j,kja->ak", lam, d[:, idx, :])
        block[:, offset : offset + len(c)] = s[:, idx]
        rows_a.append(block)
        rows_f.append(np.array([lam @ lam - 1.0]))
        row = np.zeros((1, n))
        row[0, offset : offset + len(c)] = 2 * lam
        rows_a.append(row)
        offset += len(c)
    return np.concatenate(rows_f), np.vstack(rows_a)


def nearest_with_circuits(
    q: ArrayLike | State, sets: Sequence[tuple[int, ...]], max_iter: int = 200, *, arm: Arm | None = None
) -> Projection:
    """The nearest pose to ``q`` (locally) where the joint screws of each set in ``sets`` are dependent.

    Like :func:`nearest_singular`, with the unknown combination coefficients of each set instead of
    the lost wrenches. ``sets`` are 1-based joint-number tuples. A set can also become dependent
    through a smaller set inside it (YuMi's {2, 5, 7} where L5 = L7); where the solve lands on such
    a pose (a coefficient vanishes), it is tried again with its first steps keeping the
    coefficients near their start (:func:`yumi_pin.singularities.projection.project`'s
    ``extra_weight``), which holds it on the branch where every screw of the set takes part.
    """
    state = as_state(q, arm)
    sets = [tuple(c) for c in sets]
    s = state.screws
    lams = np.concatenate([np.linalg.svd(s[:, [i - 1 for i in c]])[2][-1] for c in sets])
    splits = np.cumsum([len(c) for c in sets])[:-1]
    at = _stepper(state)

    def equations(x: np.ndarray, u: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
        return _circuit_equations(at(x), sets, np.split(u, splits))

    def solve(**options) -> Projection:
        return project(state.q, equations, f_tol=CIRCUIT_F_TOL, arm=state.arm, **options)

    sol = solve(extra=lams, max_iter=max_iter)
    if sol.converged and not _degenerate(sol.extra, splits):
        return sol
    held = solve(extra=lams, max_iter=HELD_STEPS, extra_weight=HELD_WEIGHT)
    again = solve(extra=held.extra, max_iter=max_iter, start=held.q)
    if again.converged and not _degenerate(again.extra, splits):
        return again
    return sol


def _degenerate(extra: np.ndarray, splits: np.ndarray) -> bool:
    return any(np.min(np.abs(lam)) < VANISHED_COEFFICIENT for lam in np.split(extra, splits))

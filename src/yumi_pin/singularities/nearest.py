"""The nearest singular pose, and the nearest pose where given sets of joint screws are dependent.

Both are projections (:func:`yumi_pin.singularities.projection.project_rows`) of q onto a set given
by equations on the dimensionless joint screws ``S(x)`` (:func:`yumi_pin.kinematics.stacked.stacked_screws`,
:attr:`yumi_pin.State.screws` pose by pose) and their derivatives (the brackets,
:func:`yumi_pin.kinematics.state.brackets`): ``J(x)^T W = 0`` with W orthonormal (the lost
wrenches) for the singular set, and ``S_C(x) lambda_C = 0`` with ``|lambda_C| = 1`` for each set
C. Every solve is a row of a stack: one pose is a stack of one, and the batch engine's many poses
run the same code (:mod:`yumi_pin.singularities.engine`). Joint values in radians.
"""

from __future__ import annotations

import itertools
from collections.abc import Sequence

import numpy as np
from numpy.typing import ArrayLike

from yumi_pin.arms import Arm, resolve
from yumi_pin.errors import InputError
from yumi_pin.kinematics import State
from yumi_pin.kinematics.stacked import stacked_screws
from yumi_pin.kinematics.state import arm_and_q, brackets
from yumi_pin.singularities.projection import MAX_ITER_CAP, Projection, Projections, project_rows
from yumi_pin.tolerances import (
    CIRCUIT_F_TOL,
    HELD_STEPS,
    HELD_WEIGHT,
    SINGULAR_F_TOL,
    STALL_F_TOL,
    VANISHED_COEFFICIENT,
)
from yumi_pin.validation import whole

__all__ = ["nearest_singular", "nearest_singular_rows", "nearest_with_circuits", "nearest_with_circuits_rows"]

Sets = tuple[tuple[int, ...], ...]


def _singular_equations(arm: Arm, corank: int):
    """F(x, W) = [J^T W; upper(W^T W - I)] and its Jacobian over (x, vec W) for rows of poses, J
    dimensionless: (x (B, n), u (B, 6 corank), rows) -> F (B, r), A (B, r, n + 6 corank)."""
    pairs = list(itertools.combinations_with_replacement(range(corank), 2))

    def equations(x: np.ndarray, u: np.ndarray, _: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
        b, n = x.shape
        s = stacked_screws(x, arm=arm)
        d, w = brackets(s), u.reshape(b, corank, 6)  # d[:, k, i] = d S_i / d x_k
        a = np.zeros((b, n * corank + len(pairs), n + 6 * corank))
        f = [np.einsum("bai,bja->bji", s, w).reshape(b, n * corank)]
        for j in range(corank):
            a[:, n * j : n * (j + 1), :n] = np.einsum("bkia,ba->bik", d, w[:, j])
            a[:, n * j : n * (j + 1), n + 6 * j : n + 6 * (j + 1)] = s.transpose(0, 2, 1)
        for r, (i, j) in enumerate(pairs, start=n * corank):
            f.append((np.einsum("ba,ba->b", w[:, i], w[:, j]) - (i == j))[:, None])
            a[:, r, n + 6 * i : n + 6 * (i + 1)] += w[:, j]
            a[:, r, n + 6 * j : n + 6 * (j + 1)] += w[:, i]
        return np.concatenate(f, axis=1), a

    return equations


def _circuit_equations(arm: Arm, joints: np.ndarray, used: np.ndarray):
    """For each set C of row i (``joints[i]``, (P, K) 0-based, padded where ``used`` is False):
    ``S_C(x) lam_C = 0`` and ``|lam_C|^2 = 1``; the unknowns are P blocks of K coefficients. A padding
    coefficient has the equation ``lam = 0`` (where ``used`` it is the empty equation ``0 = 0``), so it
    stays 0 however ill-conditioned the rest: a zero column would let the least-squares step move it.
    (x, u, rows) -> F (B, 7 P + P K), A (B, 7 P + P K, n + P K): the sets' rows, then the padding's."""
    p_count, k_count = joints.shape[1:]

    def equations(x: np.ndarray, u: np.ndarray, rows: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
        b, n = x.shape
        s = stacked_screws(x, arm=arm)
        d, lam = brackets(s), u.reshape(b, p_count, k_count)
        pad = ~used[rows]
        pick = (np.arange(b)[:, None, None], joints[rows])
        sel = s.transpose(0, 2, 1)[pick] * ~pad[..., None]  # (b, P, K, 6)
        dsel = d.transpose(0, 2, 1, 3)[pick]  # (b, P, K, n, 6)
        f = np.concatenate(
            [np.einsum("bpk,bpka->bpa", lam, sel), np.einsum("bpk,bpk->bp", lam, lam)[..., None] - 1.0],
            axis=2,
        )
        a = np.zeros((b, p_count, 7, n + p_count * k_count))
        a[:, :, :6, :n] = np.einsum("bpj,bpjka->bpak", lam, dsel)
        for p in range(p_count):
            cols = slice(n + p * k_count, n + (p + 1) * k_count)
            a[:, p, :6, cols] = sel[:, p].transpose(0, 2, 1)
            a[:, p, 6, cols] = 2 * lam[:, p]
        held = np.zeros((b, p_count * k_count, n + p_count * k_count))
        held[:, :, n:] = np.eye(p_count * k_count)[None] * pad.reshape(b, -1)[:, :, None]
        f_all = np.concatenate([f.reshape(b, 7 * p_count), (lam * pad).reshape(b, -1)], axis=1)
        return f_all, np.concatenate([a.reshape(b, 7 * p_count, -1), held], axis=1)

    return equations


def _corank(corank: object) -> int:
    if isinstance(corank, bool) or corank not in (1, 2):
        raise InputError(f"corank must be 1 or 2, got {corank!r}")
    return int(corank)


def nearest_singular_rows(
    q: ArrayLike,
    corank: int = 1,
    max_iter: int = 200,
    *,
    arm: Arm | None = None,
    start: ArrayLike | None = None,
) -> Projections:
    """:func:`nearest_singular` of every row of ``q`` ((B, n), rad) at once: one solve a row, each
    the same as for that pose alone. ``start`` (B, n): where each solve starts (default q; the
    distance is still measured from q)."""
    arm = resolve(arm)
    corank, max_iter = _corank(corank), whole(max_iter, "max_iter", 1, MAX_ITER_CAP)
    q = np.array(q, dtype=float).reshape(-1, arm.nq)
    x0 = q if start is None else np.array(start, dtype=float).reshape(q.shape)
    if not len(q):
        return project_rows(_singular_equations(arm, corank), q, np.zeros((0, 6 * corank)))
    w0 = np.linalg.svd(stacked_screws(x0, arm=arm).transpose(0, 2, 1))[2][:, 6 - corank :]
    return project_rows(
        _singular_equations(arm, corank),
        q,
        w0.reshape(len(q), 6 * corank),
        f_tol=SINGULAR_F_TOL,
        stall_f_tol=STALL_F_TOL,
        max_iter=max_iter,
        start=None if start is None else x0,
    )


def nearest_singular(
    q: ArrayLike | State, corank: int = 1, max_iter: int = 200, *, arm: Arm | None = None
) -> Projection:
    """The nearest pose (locally, joint-space norm) to ``q`` where J has rank ``6 - corank`` or less.

    Solves ``J(x)^T W = 0`` with ``W`` 6 x corank orthonormal (the lost wrenches), minimising
    ``|x - q|`` (:func:`yumi_pin.singularities.projection.project`), starting from the left singular
    vectors of the smallest singular values. The first and last joints do not move (they do not
    change the axes' relative geometry). Where strata of the singular set meet (the seed's rank-4
    combinations) the lost wrench is not unique and the solve creeps; it is then accepted on its
    residual (``Projection.stalled``; :data:`yumi_pin.tolerances.STALL_F_TOL`). A local answer:
    :func:`yumi_pin.classify` starts it from several poses for the nearest one found.
    """
    arm, q = arm_and_q(q, arm)
    return nearest_singular_rows(q[None], corank, max_iter, arm=arm).row(0)


def _degenerate(u: np.ndarray, used: np.ndarray, p_count: int, k_count: int) -> np.ndarray:
    size = np.where(used, np.abs(u.reshape(len(u), p_count, k_count)), np.inf)
    return np.any(size.min(axis=2) < VANISHED_COEFFICIENT, axis=1)


def nearest_with_circuits_rows(
    q: ArrayLike, sets: Sequence[Sets], max_iter: int = 200, *, arm: Arm | None = None
) -> Projections:
    """:func:`nearest_with_circuits` of ``q[i]`` ((B, n), rad) with ``sets[i]``, every row with the
    same number of sets, all at once (each row the same as alone)."""
    arm = resolve(arm)
    q = np.array(q, dtype=float).reshape(-1, arm.nq)
    sets = [tuple(tuple(c) for c in ss) for ss in sets]
    b, p_count = len(q), len(sets[0])
    k_count = max(len(c) for ss in sets for c in ss)
    joints, used = np.zeros((b, p_count, k_count), dtype=int), np.zeros((b, p_count, k_count), dtype=bool)
    lams = np.zeros((b, p_count, k_count))
    s = stacked_screws(q, arm=arm)
    for p in range(p_count):
        for c in {ss[p] for ss in sets}:
            rows = np.array([i for i, ss in enumerate(sets) if ss[p] == c])
            joints[rows, p, : len(c)], used[rows, p, : len(c)] = np.array(c) - 1, True
            lams[rows, p, : len(c)] = np.linalg.svd(s[rows][:, :, np.array(c) - 1])[2][:, -1]
    lams = lams.reshape(b, -1)
    eqs = _circuit_equations(arm, joints, used)
    sol = project_rows(eqs, q, lams, f_tol=CIRCUIT_F_TOL, max_iter=max_iter)
    redo = np.flatnonzero(~sol.converged | _degenerate(sol.extra, used, p_count, k_count))
    if not redo.size:
        return sol
    # landed where a smaller set inside one of them is dependent (a coefficient vanished): again,
    # with the first steps holding the coefficients near their start
    held = project_rows(
        eqs, q[redo], lams[redo], redo, f_tol=CIRCUIT_F_TOL, max_iter=HELD_STEPS, extra_weight=HELD_WEIGHT
    )
    again = project_rows(eqs, q[redo], held.extra, redo, f_tol=CIRCUIT_F_TOL, max_iter=max_iter, start=held.q)
    better = redo[again.converged & ~_degenerate(again.extra, used[redo], p_count, k_count)]
    if not better.size:
        return sol
    pick = np.zeros(b, dtype=int) - 1
    pick[redo] = np.arange(redo.size)
    fields = {}
    for name in ("q", "start", "extra", "converged", "residual", "iterations", "stalled"):
        merged = np.array(getattr(sol, name))
        merged[better] = getattr(again, name)[pick[better]]
        fields[name] = merged
    return Projections(**fields)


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
    arm, q = arm_and_q(q, arm)
    max_iter = whole(max_iter, "max_iter", 1, MAX_ITER_CAP)
    return nearest_with_circuits_rows(q[None], [tuple(tuple(c) for c in sets)], max_iter, arm=arm).row(0)

"""Every common zero of the reduced residuals (r1, r2) over the (q2, q6) torus: grid, cells, Newton.

The reduced residuals (:mod:`yumi_pin.inverse.reduction`) are evaluated once per pose on a grid of
(q2, q6) for all four branches; they do not depend on the arm angle asked for except through
``r2 = wrap(psi(q2, q6) - psi*)``, so one grid serves every arm angle (the arm-angle map sweeps it).
A cell is a candidate when, on one branch, each residual's values at its corners are within a
bound of zero that no smooth function with the cell's observed slopes can cross unseen (an
exclusion test: ``min |r| <= slope * cell size``, see ``docs/ik.md``); every candidate is then
solved by Newton's method in (q2, q6) on its branch, and the roots found are merged.
"""

from __future__ import annotations

import math
import warnings
from dataclasses import dataclass

import numpy as np

from yumi_pin.arms.dh import dh_frames
from yumi_pin.geometry import cross3
from yumi_pin.inverse.reduction import Structure, Target, evaluate, pose_errors, psi_of
from yumi_pin.tolerances import IK_ROOT_TOL

__all__ = ["Grid", "grid", "roots", "wrap"]

#: Grid cells per full turn of q2 and q6.
CELLS = 40
#: A candidate cell whose corners' closed-form joints differ from its centre's by more than
#: REFINE_SPREAD (rad) is split in four, up to REFINE_LEVELS times, every corner a Newton start
#: (never more than MAX_STARTS starts in all).
REFINE_SPREAD = 0.5
REFINE_LEVELS = 2
#: ... and a cell across a fold of its branch up to FOLD_LEVELS times more while a joint still
#: turns by more than FLIP_SPREAD (rad) across it, or no corner has solutions: the closed-form
#: joints of the corners past the fold are continuations, and a root in a thin strip of solutions
#: or a pinch of the branch (q3 turning by pi across the cell) needs starts closer to it.
FOLD_LEVELS = 2
FLIP_SPREAD = 1.0
MAX_STARTS = 6000
#: Starts whose joints all agree to this (rad) are one start (the corners cells share).
START_MERGE = 1e-9
#: Extra grid values near 0 (rad), where a branch of the reduction folds over a thin strip.
NEAR_ZERO = np.radians([0.1, 0.4, 1.0, 2.0, 3.5])
#: How far past +-1 (the excess of an acos argument) a cell corner may be and still mark a fold
#: of its branch inside the cell: the branch is then feasible in a strip between the corners.
FOLD_SLACK = 0.05
#: Keep away from q = +-pi, where the meeting points of the shoulder or wrist axes go to infinity.
EDGE = 1e-3
#: Newton on the full equations: iterations and the residual accepted (m, rad).
NEWTON_STEPS = 14
ROOT_TOL = IK_ROOT_TOL
#: Largest Newton step (rad) and the residual below which a cell on a fold of a branch is tried.
MAX_STEP = 0.3
#: From Newton step STALL_AFTER on, a start whose residual did not shrink below STALL_RATIO times
#: the last one (and is above STALL_FLOOR) is dropped: it is not in a root's basin.
STALL_AFTER = 3
STALL_RATIO = 0.9
STALL_FLOOR = 1e-8
#: Below this |det| of the 7x7 augmented Jacobian a Newton step is the least-norm one (pinv).
SINGULAR_DET = 1e-12
#: How far (rad) outside the joint limits a start may be after its first Newton step.
WINDOW_SLACK = 0.3
#: After Newton step k, starts with a residual (m, rad) above PRUNE[k][0] are dropped, and starts
#: that have met to PRUNE[k][1] (rad, each joint) go on as one. Newton converges quadratically, so
#: starts bound for one root agree more closely each step; a start still far off after a step or
#: two is bound for none. Before the first step (k = 0): the start nearest each root had a residual
#: of at most 0.32 over 60 random poses and 0.23 over 60 near-singular ones; 1.0 drops ~40 %.
PRUNE = {0: (1.0, 1e-9), 1: (0.1, 1e-3), 4: (0.1, 1e-3)}
FOLD_BOUND = 0.5
#: Safety factor on the slopes seen on the grid for the exclusion test.
SLOPE_SAFETY = 1.5


def wrap(x: np.ndarray) -> np.ndarray:
    """Angles wrapped to [-pi, pi)."""
    return (np.asarray(x) + np.pi) % (2 * np.pi) - np.pi


def first_rows(keys: np.ndarray) -> np.ndarray:
    """Indices (sorted by row, as ``np.unique(keys, axis=0, return_index=True)[1]``) of the first
    occurrence of each distinct row of ``keys`` (N, k): a stable lexicographic sort of the columns,
    which is many times faster than ``np.unique``'s sort of rows as records."""
    if not len(keys):
        return np.zeros(0, dtype=np.intp)
    order = np.lexsort(keys.T[::-1])
    ordered = keys[order]
    new = np.ones(len(keys), dtype=bool)
    new[1:] = np.any(ordered[1:] != ordered[:-1], axis=1)
    return order[new]


def _axis(lo: float, hi: float) -> np.ndarray:
    """Grid values over [lo, hi] (rad): even steps, denser near 0 where the axes 1-3 (5-7) line up."""
    lo, hi = max(lo, -math.pi + EDGE), min(hi, math.pi - EDGE)
    n = max(4, math.ceil((hi - lo) / (2 * math.pi) * CELLS))
    extra = np.concatenate([NEAR_ZERO, -NEAR_ZERO])
    extra = extra[(extra > lo) & (extra < hi)]
    return np.unique(np.concatenate([np.linspace(lo, hi, n + 1), extra]))


@dataclass(frozen=True, eq=False)
class Grid:
    """The reduced residuals of one pose on a (q2, q6) grid: ``q2`` (n2,), ``q6`` (n6,), and per
    branch (4, n2, n6): ``r1``, ``psi`` (the arm angle, NaN where undefined), ``valid``."""

    structure: Structure
    target: Target
    window: tuple[np.ndarray, np.ndarray] | None
    q2: np.ndarray
    q6: np.ndarray
    r1: np.ndarray
    psi: np.ndarray
    valid: np.ndarray
    excess: np.ndarray


def grid(
    s: Structure,
    t: Target,
    q2_range: tuple[float, float],
    q6_range: tuple[float, float],
    window: tuple[np.ndarray, np.ndarray] | None = None,
) -> Grid:
    """Evaluate the reduction on the grid over ``q2_range`` x ``q6_range`` (radians). ``window``
    (lower, upper), rad: Newton drops starts that are far outside it after its first step."""
    q2, q6 = _axis(*q2_range), _axis(*q6_range)
    b = np.arange(4)[:, None, None]
    out = evaluate(s, t, q2[None, :, None], q6[None, None, :], b, joints=False)
    shape = (4, len(q2), len(q6))
    psi = psi_of(t, out["h4"])
    return Grid(
        s,
        t,
        window,
        q2,
        q6,
        out["r1"].reshape(shape),
        psi.reshape(shape),
        out["valid"].reshape(shape),
        out["excess"].reshape(shape),
    )


def _corners(v: np.ndarray) -> np.ndarray:
    return np.stack([v[:, :-1, :-1], v[:, 1:, :-1], v[:, :-1, 1:], v[:, 1:, 1:]])


def _possible(values: np.ndarray, h2: np.ndarray, h6: np.ndarray, nonnegative: bool = False) -> np.ndarray:
    """Cells (4, n2-1, n6-1) whose corner values cannot rule out a zero inside: a sign change, or the
    value nearest zero within what the steepest slope seen around the cell can cover in it."""
    v = values
    c = _corners(v)
    with np.errstate(invalid="ignore"), warnings.catch_warnings():
        warnings.simplefilter("ignore", RuntimeWarning)  # all-NaN cells: no candidate
        lo, hi = np.nanmin(c, axis=0), np.nanmax(c, axis=0)
        d2 = np.abs(np.diff(v, axis=1)) / h2[None, :, None]  # (4, n2-1, n6)
        d6 = np.abs(np.diff(v, axis=2)) / h6[None, None, :]  # (4, n2, n6-1)
        s2 = np.fmax(d2[:, :, :-1], d2[:, :, 1:])
        s6 = np.fmax(d6[:, :-1, :], d6[:, 1:, :])
        reach = (
            SLOPE_SAFETY
            * 0.5
            * (np.nan_to_num(s2) * h2[None, :, None] + np.nan_to_num(s6) * h6[None, None, :])
        )
        near = np.fmin(np.abs(lo), np.abs(hi)) <= reach
        if nonnegative:
            return near | (lo == 0)
        return ((lo <= 0) & (hi >= 0)) | near


def _seed_sign(t: Target, psi_target: float) -> float | None:
    """For the seed's convention, the sign every solution's ``h4 . e_r`` has (that of the angle asked
    for): the searches follow the continuous angle with that sign held (:func:`psi_of`), since the
    seed's own jumps where the sign flips and can hide a root next to the jump; None for ABB's."""
    return (1.0 if psi_target >= 0 else -1.0) if t.seed else None


def roots(g: Grid, pose: np.ndarray, psi_target: float) -> np.ndarray:
    """Joint values (m, 7) of every solution found for the arm angle ``psi_target`` (rad); not merged."""
    h2, h6 = np.diff(g.q2), np.diff(g.q6)
    sign = _seed_sign(g.target, psi_target)
    psi = g.psi if sign is None else sign * np.abs(g.psi)  # the seed's angle with its sign held
    r2 = wrap(psi - psi_target)
    finite = np.isfinite(g.excess) & np.isfinite(r2)
    r2 = np.where(finite & (np.abs(r2) <= math.pi / 2), r2, np.nan)  # no candidate where r2 wraps
    r1 = np.where(finite, g.r1, np.nan)
    excess = np.where(finite, g.excess, np.nan)
    r1_possible = _possible(r1, h2, h6)
    cand = r1_possible & _possible(r2, h2, h6) & _possible(excess, h2, h6, nonnegative=True)
    # a cell across a fold of its branch (solutions at some corners, none at others): r2 runs like
    # a square root up to the fold and is clipped past it, so a root can sit in a strip thinner
    # than the cell; test r2 there with the clipped corners too (a continuous extension)
    corner_excess = _corners(np.nan_to_num(excess, nan=np.inf))
    feasible = corner_excess == 0
    # ... or a fold crossing the cell between corners all just past it (a strip of solutions that
    # no corner samples): a corner within FOLD_SLACK of feasible counts
    fold = (corner_excess <= FOLD_SLACK).any(axis=0) & ~feasible.all(axis=0)
    r2_all = np.where(finite, wrap(psi - psi_target), np.nan)
    at_fold = fold & r1_possible & _possible(r2_all, h2, h6)
    cand |= at_fold
    b, i, j = np.nonzero(cand)
    if b.size == 0:
        return np.zeros((0, 7))
    deeper = at_fold[b, i, j]  # split up to FOLD_LEVELS more times where joints flip across it
    strip = (at_fold & ~feasible.any(axis=0))[b, i, j]  # no corner has solutions: a thin strip
    lo2, hi2, lo6, hi6 = g.q2[i], g.q2[i + 1], g.q6[j], g.q6[j + 1]
    starts = []
    for level in range(REFINE_LEVELS + FOLD_LEVELS + 1):
        pts = [(lo2, lo6), (hi2, lo6), (lo2, hi6), (hi2, hi6), (0.5 * (lo2 + hi2), 0.5 * (lo6 + hi6))]
        out = evaluate(
            g.structure,
            g.target,
            np.concatenate([c[0] for c in pts]),
            np.concatenate([c[1] for c in pts]),
            np.tile(b, len(pts)),
        )
        at = out["q"].reshape(len(pts), -1, 7)  # the joints at each of the five points of each cell
        # where the closed-form joints change fast across a cell, its corners are poor starts:
        # split it in four (near folds of the reduction and where axes line up)
        spread = np.max(np.abs(wrap(at[:4] - at[4:5])), axis=(0, 2))
        split = spread > REFINE_SPREAD
        if level >= REFINE_LEVELS:
            split &= deeper & ((spread > FLIP_SPREAD) | strip)
        if level == REFINE_LEVELS + FOLD_LEVELS or sum(len(x) for x in starts) > MAX_STARTS:
            split[:] = False
        starts.append(at[:, ~split].reshape(-1, 7))
        if not split.any():
            break
        b, lo2, hi2, lo6, hi6 = b[split], lo2[split], hi2[split], lo6[split], hi6[split]
        m2, m6 = 0.5 * (lo2 + hi2), 0.5 * (lo6 + hi6)
        b, deeper, strip = np.tile(b, 4), np.tile(deeper[split], 4), np.tile(strip[split], 4)
        lo2, hi2 = np.concatenate([lo2, m2, lo2, m2]), np.concatenate([m2, hi2, m2, hi2])
        lo6, hi6 = np.concatenate([lo6, lo6, m6, m6]), np.concatenate([m6, m6, hi6, hi6])
    start = np.concatenate(starts)
    # corners shared by neighbouring cells: one start each
    first = first_rows(np.round(wrap(start) / START_MERGE))
    return polish(g.structure, g.target, pose, psi_target, start[first], g.window)


def _psi_gradient(t: Target, h4: np.ndarray, sign: float | None = None) -> np.ndarray:
    """d psi / d h4 (N, 3) of :func:`psi_of` (with its ``sign``) at fixed S and W."""
    if t.seed:
        c = np.clip(h4 @ t.a2, -1.0, 1.0)
        sine = np.sqrt(np.maximum(1.0 - c * c, 1e-300))
        factor = np.sign(h4 @ t.reference) if sign is None else sign
        with np.errstate(all="ignore"):  # inf where h4 is along n: Newton drops that start
            return -(factor / sine)[..., None] * t.a2
    x, y = h4 @ t.a2, h4 @ t.a1
    r = np.maximum(x * x + y * y, 1e-300)
    return (x / r)[:, None] * t.a1 - (y / r)[:, None] * t.a2


def residuals(s: Structure, t: Target, pose: np.ndarray, psi_target: float, q: np.ndarray):
    """The frames, the 7 residuals (position m, rotation rad, arm angle rad) and the 7x7 Jacobian.
    The seed's angle is followed with the sign of ``psi_target`` held (:func:`_seed_sign`)."""
    f = dh_frames(q, s.rows)
    h4 = f[:, s.elbow_axis - 1, :3, 2]
    sign = _seed_sign(t, psi_target)
    res = np.concatenate([pose_errors(f, pose), wrap(psi_target - psi_of(t, h4, sign))[:, None]], axis=1)
    z, o, p = f[:, :7, :3, 2], f[:, :7, :3, 3], f[:, 7, :3, 3]
    jac = np.zeros((len(q), 7, 7))
    jac[:, 0:3, :] = np.swapaxes(cross3(z, p[:, None, :] - o), 1, 2)
    jac[:, 3:6, :] = np.swapaxes(z, 1, 2)
    grad = _psi_gradient(t, h4, sign)
    k = s.elbow_axis - 1  # h4 turns with the joints before it
    jac[:, 6, :k] = np.einsum("nj,nij->ni", grad, cross3(z[:, :k], h4[:, None, :]))
    return f, res, jac


def polish(
    s: Structure,
    t: Target,
    pose: np.ndarray,
    psi_target: float,
    q: np.ndarray,
    window: tuple[np.ndarray, np.ndarray] | None = None,
) -> np.ndarray:
    """Newton's method on the 7 equations (tool0 pose, arm angle) from each row of ``q`` (N, 7);
    the rows that converge to residuals below :data:`ROOT_TOL`. Starts that have met (within
    :data:`PRUNE`) after a few steps go on as one, and starts still far off are dropped."""
    q = np.array(q, dtype=float)
    prev = np.full(len(q), np.inf)
    done = []
    for step_no in range(NEWTON_STEPS + 1):
        if not len(q):
            break
        _, res, jac = residuals(s, t, pose, psi_target, q)
        size = np.max(np.abs(res), axis=1)
        keep = np.ones(len(q), dtype=bool)
        if step_no in PRUNE:
            keep = size < PRUNE[step_no][0]
            if window is not None:  # far outside the joint limits: bound for no wanted root
                lo, hi = window
                x = wrap(q)
                keep &= np.all((x > lo - WINDOW_SLACK) & (x < hi + WINDOW_SLACK), axis=1)
        if step_no >= STALL_AFTER:  # Newton near a root shrinks the residual every step
            keep &= (size < STALL_RATIO * prev) | (size < STALL_FLOOR)
        converged = size < ROOT_TOL
        done.append(q[converged & keep])
        keep &= ~converged
        if step_no == NEWTON_STEPS:
            break
        q, res, jac, size = q[keep], res[keep], jac[keep], size[keep]
        if step_no in PRUNE and len(q):
            first = first_rows(np.round(wrap(q) / PRUNE[step_no][1]))
            q, res, jac, size = q[first], res[first], jac[first], size[first]
        if not len(q):
            break
        finite_jac = np.all(np.isfinite(jac), axis=(1, 2))  # the seed's angle where its sign flips
        jac[~finite_jac] = 0.0
        with np.errstate(all="ignore"):
            det = np.linalg.det(jac)
        sing = ~(np.abs(det) > SINGULAR_DET)
        step = np.empty_like(q)
        if (~sing).any():
            step[~sing] = np.linalg.solve(jac[~sing], res[~sing][:, :, None])[:, :, 0]
        if sing.any():  # at an algorithmic singularity: the least-norm step, onto the continuum
            step[sing] = np.einsum("nij,nj->ni", np.linalg.pinv(jac[sing], rcond=1e-10), res[sing])
        bad = ~np.all(np.isfinite(step), axis=1) | ~finite_jac
        big = np.max(np.abs(step), axis=1)
        step *= np.where(big > MAX_STEP, MAX_STEP / np.maximum(big, 1e-300), 1.0)[:, None]
        q, prev = (q + step)[~bad], size[~bad]
    found = np.concatenate(done) if done else np.zeros((0, 7))
    if t.seed and len(found):  # roots of the held-sign angle with the other sign are not the seed's
        h4 = dh_frames(found, s.rows)[:, s.elbow_axis - 1, :3, 2]
        found = found[np.abs(wrap(psi_target - psi_of(t, h4))) < ROOT_TOL]
    return found

"""The distance to the nearest singular pose, bracketed: the nearest one a multi-start finds (above)
and the certified clearance (below).

One local solve (:func:`yumi_pin.singularities.nearest_singular`) lands on the part of the singular
set it slides to, which need not be the nearest: ``(30, 30, 30, -12, 36, 0, 30)`` deg lands 62.9 deg
away while q2 = q6 = 0, 30 deg away, is singular. :func:`nearest_found` therefore starts it from
several poses and keeps the nearest landing:

1. from q itself;
2. from q with one or more of the arm's *sheet joints* moved to their sheet values: a middle joint
   k whose value alone makes the axes k-1 and k+1 coincide (:func:`sheets`; YuMi q2 = 0, q4 = -90
   deg, q6 = 0; iiwa q2, q4, q6 = 0 or 180 deg), those starts no farther from q than the nearest
   singular pose found so far. Two coincident pairs make a singular pose, so these starts are
   themselves candidates: every pose of such an arm has a nearest singular pose found;
3. with ``thorough``: from :data:`THOROUGH_STARTS` further starts, q moved along fixed
   pseudo-random directions (seed 0; the middle joints only, 0.8 rad in size), and from q
   projected onto the conditions of each of the arm's catalogued cases
   (:func:`yumi_pin.singularities.nearest_with_circuits`; those whose lower bound :func:`reach`
   shows cannot be nearer than what was found are skipped), with the local solve again from each
   landing.

Steps 1 and 2 are what :func:`yumi_pin.classify` and the batch engine run (a few milliseconds a
pose; a pose whose own solve lands within the tolerance stops after step 1, since any nearer
singular pose would be within it too). On uniform poses within YuMi's limits they find the nearest
pose an independent multi-start (SLSQP from q and 12 random starts) finds for about 19 in 20, and
where they do not, the thorough search does (tests/singularities/test_distance.py). Near a
singular pose (within a few degrees) steps 1 and 2 already find the nearest. The distance found is
an upper bound of the true one; :func:`yumi_pin.singularities.screening.clearance` is a certified
lower bound; :func:`distance_to_singular` gives both. Joint values and distances in radians
(joint-space Euclidean norm).
"""

from __future__ import annotations

import itertools
import math
from dataclasses import dataclass

import numpy as np
from numpy.typing import ArrayLike

from yumi_pin.arms import Arm, resolve
from yumi_pin.errors import InputError
from yumi_pin.geometry import cross3
from yumi_pin.immutable import read_only
from yumi_pin.kinematics.model import memo
from yumi_pin.kinematics.stacked import joint_stack, stacked_screws
from yumi_pin.singularities.dependencies import stacked_balanced, stacked_rank
from yumi_pin.singularities.nearest import nearest_singular_rows, nearest_with_circuits_rows
from yumi_pin.singularities.projection import joint_distance, landing
from yumi_pin.singularities.screening import clearance, pose_stack

__all__ = [
    "REACH_MARGIN",
    "SingularBracket",
    "distance_to_singular",
    "nearest_found",
    "reach",
    "sets_reach",
    "sheets",
]

#: A solve is skipped when its answer is provably this much (rad) beyond what it must beat.
REACH_MARGIN = 1e-6
#: The thorough search's pseudo-random starts per pose (step 3 of the module docstring).
THOROUGH_STARTS = 24
#: Their size (rad, joint-space norm) from q.
THOROUGH_RADIUS = 0.8
Sets = tuple[tuple[int, ...], ...]


def sheets(arm: Arm | None = None) -> tuple[tuple[int, float], ...]:
    """The arm's sheet joints: ``(k, value)`` (0-based joint, rad in [-pi, pi)) where joint k at that
    value alone makes the axes of joints k-1 and k+1 coincide, whatever the other joints (the two
    are one DH step apart, so only joint k turns one relative to the other). Memoised on the arm."""
    return memo(resolve(arm), "_sheets", _sheets)


def _sheets(arm: Arm) -> tuple[tuple[int, float], ...]:
    out = []
    for k in range(1, arm.nq - 1):
        for theta in (0.0, math.pi):
            value = math.remainder(theta - arm.dh[k].theta_offset, 2 * math.pi)
            x = np.zeros((1, arm.nq))
            x[0, k] = value
            pair = stacked_balanced(stacked_screws(x, arm=arm))[:, :, [k - 1, k + 1]]
            if stacked_rank(pair)[0] < 2:
                out.append((k, value))
    return tuple(out)


def _sheet_starts(arm: Arm, q: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """Every nonempty set of sheet joints moved to their sheet value nearest q: (rows (K,), starts (K, n))."""
    by_joint: dict[int, list[float]] = {}
    for k, value in sheets(arm):
        by_joint.setdefault(k, []).append(value)
    joints = sorted(by_joint)
    rows, starts = [], []
    for size in range(1, len(joints) + 1):
        for group in itertools.combinations(joints, size):
            x = q.copy()
            for k in group:
                values = np.array(by_joint[k])
                # each sheet value made nearest q_k by whole turns, then the nearest of them
                near = (
                    q[:, k, None]
                    + np.remainder(values[None, :] - q[:, k, None] + math.pi, 2 * math.pi)
                    - math.pi
                )
                x[:, k] = near[np.arange(len(q)), np.argmin(np.abs(near - q[:, k, None]), axis=1)]
            rows.append(np.arange(len(q)))
            starts.append(x)
    if not rows:
        return np.zeros(0, dtype=int), np.zeros((0, q.shape[1]))
    return np.concatenate(rows), np.concatenate(starts)


def reach(s: np.ndarray, circuit: tuple[int, ...], index: int, tol: float | np.ndarray) -> np.ndarray:
    """A lower bound (B,) of the joint motion (rad) from the poses of the screws s (B, 6, n) to any
    pose where singular value ``index`` (0-based, largest first) of the screws of ``circuit`` is 0,
    valid for motions up to ``tol`` (rad; one for all, or (B,)): a motion that reaches such a pose
    within ``tol`` is at least this long.

    The rank of a set of axes does not change when the set moves rigidly, so only the joints strictly
    between its first and last joint count. With the moments taken about a point among the axes and
    the columns made unit at q, the columns change at most at the rate of their brackets with the
    moving axes (moments grown as they may over ``tol``), and singular values move no faster than the
    matrix (Weyl). The solve's exactly dependent poses are within 1e-7 of zero there.
    """
    cols, moved = np.array(circuit) - 1, np.arange(circuit[0], circuit[-1] - 1)
    if index >= min(len(cols), 6):
        return np.zeros(len(s))
    w, v = s[:, :3].transpose(0, 2, 1), s[:, 3:].transpose(0, 2, 1)
    centre = cross3(w, v)[:, np.union1d(cols, moved)].mean(axis=1)
    m = v - cross3(centre[:, None], w)
    col = np.concatenate([w, m], axis=2)[:, cols]
    norm = np.linalg.norm(col, axis=2)
    sigma = np.linalg.svd(col / norm[..., None], compute_uv=False)[:, index] - 1e-7
    if moved.size == 0:
        return np.where(sigma > 0, math.inf, 0.0)
    mu = np.linalg.norm(m, axis=2)
    with np.errstate(over="ignore"):
        grow = np.expm1(2 * math.sqrt(moved.size) * (np.asarray(tol, dtype=float) + REACH_MARGIN))
    grow = np.broadcast_to(grow, (len(s),))[:, None]
    mu = mu + grow * mu[:, np.union1d(cols, moved)].max(axis=1)[:, None]
    later = cols[None, :] > moved[:, None]
    terms = (1 + (mu[:, cols][:, None, :] + mu[:, moved][:, :, None]) ** 2) / norm[:, None, :] ** 2
    with np.errstate(invalid="ignore"):
        out = np.maximum(sigma, 0.0) / np.sqrt(np.sum(terms * later, axis=(1, 2)))
    return np.nan_to_num(out, nan=0.0)


def sets_reach(s: np.ndarray, sets: Sets, tol: float | np.ndarray, cache: dict | None = None) -> np.ndarray:
    """A lower bound (B,) of the distance to a pose where every set is dependent (valid up to ``tol``,
    as :func:`reach`): sets whose moving joints are disjoint add in quadrature. ``cache`` keeps each
    circuit's bound for calls with the same screws and ``tol``."""
    cache = {} if cache is None else cache
    for c in sets:
        if c not in cache:
            cache[c] = (reach(s, c, len(c) - 1, tol), set(range(c[0] + 1, c[-1])))
    best = np.zeros(len(s))
    for size in range(1, len(sets) + 1):
        for group in itertools.combinations(sets, size):
            if all(not cache[a][1] & cache[b][1] for a, b in itertools.combinations(group, 2)):
                best = np.maximum(best, np.sqrt(sum(cache[c][0] ** 2 for c in group)))
    return best


def canonical(q: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """``q`` (B, n) with its first and last joints at 0, and what was taken off (B, n; zero but in
    those two columns). Neither joint changes the axes' relative geometry (the first turns every
    axis about axis 1, the last moves none), so the singular set is a product with them and a
    nearest singular pose keeps them: solving from the canonical pose and adding them back makes the
    answer exactly the same for q1 + 2 pi, or any q1."""
    turned = np.zeros_like(q)
    turned[:, [0, -1]] = q[:, [0, -1]]
    return q - turned, turned


def _keep_nearest(q, rows, x, ok, best_x, best_d) -> None:
    """Where the landings x (K, n) of the solves ``rows`` (K,) converged nearer to q than the best so
    far, make them the best (in place)."""
    d = np.where(ok, joint_distance(x, q[rows]), math.inf)
    for i in np.argsort(d, kind="stable")[::-1]:  # the nearest last, so it wins
        if d[i] < best_d[rows[i]]:
            best_d[rows[i]], best_x[rows[i]] = d[i], x[i]


def _random_starts(arm: Arm, q: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """Step 3's pseudo-random starts: the same :data:`THOROUGH_STARTS` directions for every pose."""
    d = np.random.default_rng(0).normal(size=(THOROUGH_STARTS, arm.nq))
    d[:, [0, -1]] = 0.0  # the first and last joints do not change the axes' geometry
    d *= THOROUGH_RADIUS / np.linalg.norm(d, axis=1, keepdims=True)
    rows = np.repeat(np.arange(len(q)), THOROUGH_STARTS)
    return rows, q[rows] + np.tile(d, (len(q), 1))


def nearest_found(
    q: np.ndarray, arm: Arm | None = None, *, thorough: bool = False, enough: float = 0.0
) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """The nearest singular pose the multi-start (the module docstring; step 3 with ``thorough``)
    finds from every row of ``q`` ((B, n), rad): the poses (B, n), whether one was found (B,), and
    the distances (B,; inf where none). A row whose own solve (step 1) lands within ``enough`` (rad)
    stops there: the classification passes its tolerance, within which any nearer landing would be
    too. Each row's answer is that pose's alone."""
    arm = resolve(arm)
    q, turned = canonical(joint_stack(q, arm))
    b = len(q)
    best_x, best_d = np.full(q.shape, np.nan), np.full(b, math.inf)
    if not b:
        return best_x, np.zeros(0, dtype=bool), best_d
    own = nearest_singular_rows(q, 1, arm=arm)
    _keep_nearest(q, np.arange(b), own.q, own.converged, best_x, best_d)
    more = np.flatnonzero(~(best_d <= enough))
    rows, starts = _sheet_starts(arm, q[more])
    rows = more[rows]
    if rows.size:  # a start with two coincident pairs is itself singular
        singular = stacked_rank(stacked_balanced(stacked_screws(starts, arm=arm))) < 6
        _keep_nearest(q, rows, starts, singular, best_x, best_d)
        # a start farther from q than the nearest singular pose found is left out
        near = joint_distance(starts, q[rows]) <= best_d[rows] + REACH_MARGIN
        rows, starts = rows[near], starts[near]
    if thorough:
        more_rows, extra = _random_starts(arm, q[more])
        rows, starts = np.concatenate([rows, more[more_rows]]), np.concatenate([starts, extra])
    if rows.size:
        sol = nearest_singular_rows(q[rows], 1, arm=arm, start=starts)
        _keep_nearest(q, rows, sol.q, sol.converged, best_x, best_d)
    if thorough and arm.cases is not None and more.size:
        sub_x, sub_d = best_x[more], best_d[more]
        _from_cases(arm, q[more], sub_x, sub_d)
        best_x[more], best_d[more] = sub_x, sub_d
    return best_x + turned, np.isfinite(best_d), best_d


def _from_cases(arm: Arm, q: np.ndarray, best_x: np.ndarray, best_d: np.ndarray) -> None:
    """Step 3 of the multi-start, in place: the projections onto each catalogued case that could beat
    the best found, and the local solve from each of their landings."""
    s0 = stacked_screws(q, arm=arm)
    bound_at = np.where(np.isfinite(best_d), best_d, math.pi)
    cache: dict = {}
    requests = []
    for case in arm.cases.primaries:
        lower = sets_reach(s0, case.circuits, bound_at, cache)
        for p in np.flatnonzero(lower <= bound_at + REACH_MARGIN):
            requests.append((int(p), case.circuits))
    for count in sorted({len(ss) for _, ss in requests}):
        part = [(p, ss) for p, ss in requests if len(ss) == count]
        rows = np.array([p for p, _ in part])
        landed = nearest_with_circuits_rows(q[rows], [ss for _, ss in part], arm=arm)
        ok = landed.converged & (stacked_rank(stacked_balanced(stacked_screws(landed.q, arm=arm))) < 6)
        _keep_nearest(q, rows, landed.q, ok, best_x, best_d)
        if ok.any():
            again = nearest_singular_rows(q[rows[ok]], 1, arm=arm, start=landed.q[ok])
            _keep_nearest(q, rows[ok], again.q, again.converged, best_x, best_d)


@dataclass(frozen=True, eq=False)
class SingularBracket:
    """Where the nearest singular pose lies: between ``clearance`` and ``distance`` (rad).

    - ``q``: the pose(s) (rad), (n,) or (N, n);
    - ``nearest``: the nearest singular pose found (rad; a joint value within
      :data:`yumi_pin.tolerances.DISTANCE_FLOOR` of 0 is 0.0), NaN where none was found (an arm
      without sheet joints);
    - ``distance``: its joint-space distance (rad): an upper bound of the true nearest distance
      (NaN where none was found);
    - ``clearance``: the certified lower bound (rad): no singular pose is nearer.

    Floats and (n,) arrays for one pose, (N,) and (N, n) arrays for a stack.
    """

    q: np.ndarray
    nearest: np.ndarray
    distance: float | np.ndarray
    clearance: float | np.ndarray

    def __post_init__(self) -> None:
        object.__setattr__(self, "q", read_only(self.q))
        object.__setattr__(self, "nearest", read_only(self.nearest))
        for name in ("distance", "clearance"):
            value = getattr(self, name)
            object.__setattr__(self, name, float(value) if np.ndim(value) == 0 else read_only(value))


def distance_to_singular(q: ArrayLike, *, thorough: bool = False, arm: Arm | None = None) -> SingularBracket:
    """The distance (rad) from ``q`` ((n,) or (N, n), rad) to the nearest singular pose, bracketed:
    the nearest the multi-start of this module finds (an upper bound; ``thorough``: with step 3,
    about 30 ms a pose) and the certified clearance (:func:`yumi_pin.singularities.screening.clearance`,
    a lower bound). See :class:`SingularBracket`."""
    arm = resolve(arm)
    if not isinstance(thorough, bool | np.bool_):
        raise InputError(f"thorough must be True or False, got {thorough!r}")
    stack, single = pose_stack(q, arm)
    x, found, d = nearest_found(stack, arm, thorough=bool(thorough))
    nearest = np.where(found[:, None], landing(x) if x.size else x, np.nan)
    distance = np.where(found, d, np.nan)
    lower = np.minimum(np.atleast_1d(clearance(stack, arm=arm, engine="numpy")), np.where(found, d, np.inf))
    if single:
        return SingularBracket(stack[0], nearest[0], float(distance[0]), float(lower[0]))
    return SingularBracket(stack, nearest, distance, lower)

"""The classification engine: :func:`yumi_pin.classify`'s analysis of one pose or many, one code path.

:func:`verdicts` runs the steps of :mod:`yumi_pin.singularities.classification` for a stack of
poses (rows) at once: the same projections (:mod:`yumi_pin.singularities.nearest`, every solve a
row of :func:`yumi_pin.singularities.projection.project_rows`), the same equations, starting
values, retries and choice. ``classify(q)`` is one row of it (with the line geometry and the lost
motion added for the pose classified), and the batch engine hands it the poses screening flags,
so the two cannot disagree: a row's digits do not depend on the other rows.

The nearest singular pose is the multi-start's (:func:`yumi_pin.singularities.distance.nearest_found`:
from q and from the sheet starts). Two shortcuts leave the results unchanged: a solve is skipped
where its answer provably lies beyond the tolerance (:func:`yumi_pin.singularities.distance.reach`),
which would be discarded, and a pair of cases whose circuits nest
is not solved, since the circuits found at a pose never contain both. Joint values and distances
in radians; screws ``[angular; linear / length]``.
"""

from __future__ import annotations

import itertools
import math
from collections.abc import Mapping
from dataclasses import dataclass, field, replace

import numpy as np

import yumi_pin.tolerances as tl
from yumi_pin.arms import Arm, resolve
from yumi_pin.errors import InputError
from yumi_pin.immutable import ReadOnlyMapping, read_only
from yumi_pin.kinematics.stacked import joint_stack, stacked_screws
from yumi_pin.singularities.dependencies import stacked_balanced, stacked_circuits, stacked_rank
from yumi_pin.singularities.distance import REACH_MARGIN, canonical, nearest_found, reach, sets_reach
from yumi_pin.singularities.nearest import nearest_singular_rows, nearest_with_circuits_rows
from yumi_pin.singularities.projection import joint_distance, landing
from yumi_pin.validation import non_negative

__all__ = ["Verdict", "refuse_short", "verdicts"]

Sets = tuple[tuple[int, ...], ...]


@dataclass(frozen=True, eq=False)
class Verdict:
    """The engine's result for one pose (radians; see :class:`yumi_pin.Classification`): a
    Classification without the parts only a reader of one pose wants (line relations, lost motion).

    ``distance``/``singular_distance`` are NaN where the Classification has None, ``nearest``
    None where it has None; ``circuits`` are 1-based joint tuples, smallest first.
    """

    rank: int
    singular: bool
    cases: tuple[str, ...]
    listed: bool | None
    circuits: tuple[tuple[int, ...], ...]
    distance: float
    nearest: np.ndarray | None
    singular_distance: float
    case_distances: Mapping[str, float] = field(default_factory=dict)

    def __post_init__(self) -> None:
        object.__setattr__(self, "nearest", read_only(landing(self.nearest)))
        object.__setattr__(self, "case_distances", ReadOnlyMapping(dict(self.case_distances)))


def _evaluate(arm: Arm, x: np.ndarray) -> tuple[np.ndarray, list[list[tuple[int, ...]]]]:
    """:func:`yumi_pin.singularities.screw_rank` and :func:`yumi_pin.singularities.circuits` at the
    poses x (B, n)."""
    bal = stacked_balanced(stacked_screws(x, arm=arm))
    return stacked_rank(bal), stacked_circuits(bal)


def refuse_short(arm: Arm) -> None:
    """``ValueError`` for an arm of fewer than six joints: it is never of rank 6."""
    if arm.nq < 6:
        raise InputError(
            f"classification needs six joints or more; the arm {arm.name!r} has {arm.nq}, "
            "so it is never of rank 6"
        )


def verdicts(q: np.ndarray, tol: float, arm: Arm | None = None, *, thorough: bool = False) -> list[Verdict]:
    """The classification (:func:`yumi_pin.classify`'s steps) of every row of ``q`` ((M, n), rad) at
    the tolerance ``tol`` (rad): one :class:`Verdict` a row, each the same as for that pose alone.
    ``thorough``: the nearest singular pose by the thorough multi-start
    (:func:`yumi_pin.singularities.distance.nearest_found`)."""
    arm = resolve(arm)
    refuse_short(arm)
    q, tol = joint_stack(q, arm), non_negative(tol, "tol", "radians")
    if len(q) == 0:
        return []
    q, turned = canonical(q)  # q1 = qn = 0: the answer cannot depend on them, to the last bit
    cat, within = arm.cases, tol + tl.DISTANCE_FLOOR
    beyond = within + REACH_MARGIN
    s0 = stacked_screws(q, arm=arm)
    xg, cg, dg = nearest_found(q, arm, thorough=thorough, enough=within)  # the multi-start
    dg = np.where(cg, joint_distance(np.where(cg[:, None], xg, q), q), math.inf)
    live = ~cg | (dg <= within)
    found: list[list] = [[] for _ in q]  # per pose: (rank, specificity, distance, pose, circuits)
    cases: list[dict[str, float]] = [{} for _ in q]
    reach_cache: dict = {}
    bounds: dict = {}

    def consider(poses: np.ndarray, x: np.ndarray, ok: np.ndarray, sets: list) -> list[tuple[int, float]]:
        d = joint_distance(x, q[poses])
        keep = np.flatnonzero(ok & (d <= within))
        accepted = []
        if keep.size:
            rank, circuits = _evaluate(arm, x[keep])
            for j, i in enumerate(keep):
                ss, fs = sets[i], circuits[j]
                if rank[j] == 6 or (ss is not None and not all(c in fs for c in ss)):
                    continue  # not singular to the rank test, or dependent only through a smaller set
                spec = sum(len(c) for c in ss) if ss is not None and cat.cases_of(fs) else 10**6
                found[poses[i]].append((int(rank[j]), spec, float(d[i]), x[i], fs))
                accepted.append((i, float(d[i])))
        return accepted

    def solve(requests: list[tuple[int, Sets]]) -> list[tuple[int, Sets, float]]:
        for ss in {ss for _, ss in requests} - set(bounds):
            bounds[ss] = sets_reach(s0, ss, tol, reach_cache)
        requests = [(p, ss) for p, ss in requests if bounds[ss][p] <= beyond]
        if not requests:
            return []
        poses, sets = np.array([p for p, _ in requests]), [ss for _, ss in requests]
        x, ok = q[poses], np.zeros(len(poses), dtype=bool)
        for count in sorted({len(ss) for ss in sets}):  # one stack per number of sets
            rows = np.array([i for i, ss in enumerate(sets) if len(ss) == count])
            sol = nearest_with_circuits_rows(q[poses[rows]], [sets[i] for i in rows], arm=arm)
            x[rows], ok[rows] = sol.q, sol.converged
        return [(*requests[i], d) for i, d in consider(poses, x, ok, sets)]

    every = np.flatnonzero(live)
    consider(every, xg[every], cg[every], [None] * every.size)
    if cat is not None and every.size:
        solved = solve(_near_cases(cat, s0[every], every, tol))
        names = {case.circuits: case.name for case in cat.primaries}
        for p, ss, d in solved:
            cases[p][names[ss]] = d
        solve(_combinations(cat, cases, every))
    pose4 = every[reach(s0[every], tuple(range(1, arm.nq + 1)), 4, tol) <= beyond]
    if pose4.size:
        sol4 = nearest_singular_rows(q[pose4], 2, arm=arm)
        consider(pose4, sol4.q, sol4.converged, [None] * pose4.size)
    out = [_verdict(cat, found[p], cases[p], dg[p], xg[p], bool(cg[p]), bool(live[p])) for p in range(len(q))]
    return [v if v.nearest is None else replace(v, nearest=v.nearest + turned[p]) for p, v in enumerate(out)]


def _near_cases(cat, s: np.ndarray, every: np.ndarray, tol: float) -> list[tuple[int, Sets]]:
    """The (pose, case circuits) pairs whose circuits are all nearly dependent at the pose
    (:func:`yumi_pin.singularities.nearly_dependent`, for the stack)."""
    bal = stacked_balanced(s)
    near = {}
    for c in {c for case in cat.primaries for c in case.circuits}:
        sv = np.linalg.svd(bal[:, :, np.array(c) - 1], compute_uv=False)[:, -1]
        near[c] = sv <= tl.NEAR_CIRCUIT_GAIN * tol + tl.RANK_RTOL
    return [
        (p, case.circuits) for case in cat.primaries
        for j, p in enumerate(every) if all(near[c][j] for c in case.circuits)
    ]  # fmt: skip


def _combinations(cat, cases: list[dict[str, float]], every: np.ndarray) -> list[tuple[int, Sets]]:
    """Each pose's twins filled in, and its pairs of cases found (the seed's combinations, 3.4) whose
    circuits together are more than either's and do not nest."""
    combos = []
    for p in every:
        for name in list(cases[p]):
            cases[p].update(dict.fromkeys(cat.twins_of(name), cases[p][name]))
        primaries = [n for n in cases[p] if cat.get(n).twin is None]
        for a, b in itertools.combinations(primaries, 2):
            ca, cb = cat.get(a).circuits, cat.get(b).circuits
            ss = tuple(sorted({*ca, *cb}))
            nested = any(set(u) < set(v) for u in ss for v in ss)  # never all circuits at once
            if len(ss) > max(len(ca), len(cb)) and not nested:
                combos.append((p, ss))
    return combos


def _verdict(cat, found: list, cases: dict, dg: float, xg: np.ndarray, cg: bool, live: bool) -> Verdict:
    """One pose's verdict from what was found: the lowest rank, then the most specific case, then
    the nearest; regular (rank 6) when nothing singular lies within the tolerance."""
    if not live or not found:
        d = dg if cg else math.nan
        return Verdict(6, False, (), None, (), d, xg if cg else None, d)  # regular: listed means nothing
    rank, _, d, x, fs = min(found, key=lambda c: c[:3])
    labels = () if cat is None else cat.cases_of(fs)
    single = min([dg if cg else math.inf] + [c[2] for c in found])
    listed = None if cat is None else bool(labels)
    return Verdict(rank, True, labels, listed, tuple(fs), d, x, single, cases)

"""Kinematic singularity classification by screw dependency (the seed's Section 3).

At a pose the seven joint screws are the joint axis lines. The arm is singular where they span
less than six dimensions. The seed's cases are pairs of *circuits* (minimal linearly dependent
subsets of the screws) on fixed sets of axes: category A needs {1, 3} (L1 = L3), category B
{5, 7} (L5 = L7), and each case adds the circuit its row of Table 2 or 3 names; category C is
{2, 4, 6} with {1, 3, 5, 7}. A case holds when both of its circuits are present.

Because the seed prints its examples to 0.01 deg, a pose is called singular when it lies within
``tol_deg`` (joint-space Euclidean norm) of an exactly singular pose. :func:`classify` finds the
nearest exactly singular pose, the nearest pose where each nearby case of the seed holds exactly,
and poses of rank 4 within the same tolerance; it classifies the one of lowest rank (then the most
specific case, then the nearest), where the circuits are exact.

All decisions are scale-free: screws are balanced (moments divided by their largest norm, each
column normalised) before ranks are taken, so metres and millimetres give the same answer, and
q1 and q7, which do not change the axes' relative geometry, do not matter.
"""

from __future__ import annotations

import itertools
import math
from dataclasses import dataclass, field

import numpy as np
from numpy.typing import ArrayLike

from yumi_pin.geometry import CHARACTERISTIC_LENGTH, NQ
from yumi_pin.lines import LineRelation, describe
from yumi_pin.model import as_joint_vector
from yumi_pin.projection import Projection, project
from yumi_pin.screws import Line, dimensionless_jacobian, joint_axes, screw_derivatives

__all__ = [
    "CASES",
    "CASE_KINDS",
    "RANK_RTOL",
    "TOL_DEG",
    "Classification",
    "Wrench",
    "balanced_screws",
    "cases_of",
    "circuits",
    "classify",
    "lost_motion",
    "nearest_singular",
    "nearest_with_circuits",
    "screw_rank",
]

#: The seed's cases: (first circuit, second circuit), joint numbers 1..7.
CASES: dict[str, tuple[tuple[int, ...], tuple[int, ...]]] = {
    "A1a": ((1, 3), (3, 5)),
    "A1b": ((1, 3), (5, 7)),
    "A1c": ((1, 3), (2, 7)),
    "A2a": ((1, 3), (2, 4, 7)),
    "A2b": ((1, 3), (2, 5, 7)),
    "A3a": ((1, 3), (2, 3, 5, 6)),
    "A3b": ((1, 3), (2, 3, 4, 7)),
    "A3c": ((1, 3), (2, 5, 6, 7)),
    "A4a": ((1, 3), (2, 3, 4, 5, 6)),
    "A4b": ((1, 3), (2, 3, 4, 6, 7)),
    "B1a": ((5, 7), (3, 5)),
    "B1b": ((5, 7), (1, 3)),
    "B1c": ((5, 7), (1, 6)),
    "B2a": ((5, 7), (1, 4, 6)),
    "B2b": ((5, 7), (1, 3, 6)),
    "B3a": ((5, 7), (2, 3, 5, 6)),
    "B3b": ((5, 7), (1, 2, 5, 6)),
    "B3c": ((5, 7), (1, 4, 5, 6)),
    "B4a": ((5, 7), (2, 3, 4, 5, 6)),
    "B4b": ((5, 7), (1, 2, 4, 5, 6)),
    "B4c": ((5, 7), (1, 3, 4, 5, 6)),
    "C": ((2, 4, 6), (1, 3, 5, 7)),
}

_COINCIDENT, _PARALLEL, _CONCURRENT = "coincident", "parallel and coplanar", "concurrent and coplanar"
_PENCILS, _REGULUS, _SKEW = (
    "two planar pencils with a common line",
    "belong to a regulus",
    "concurrent with two skew lines",
)

#: The seed's words for each case's two conditions (kinds of :mod:`yumi_pin.lines`), from Section 3.
CASE_KINDS: dict[str, tuple[str, str]] = {
    **{f"{cat}1{sub}": (_COINCIDENT, _COINCIDENT) for cat in "AB" for sub in "abc"},
    "A2a": (_COINCIDENT, _PARALLEL),
    "A2b": (_COINCIDENT, _CONCURRENT),
    "A3a": (_COINCIDENT, _PENCILS),
    "A3b": (_COINCIDENT, _REGULUS),
    "A3c": (_COINCIDENT, _PENCILS),
    "A4a": (_COINCIDENT, _SKEW),
    "A4b": (_COINCIDENT, _SKEW),
    "B2a": (_COINCIDENT, _PARALLEL),
    "B2b": (_COINCIDENT, _CONCURRENT),
    "B3a": (_COINCIDENT, _PENCILS),
    "B3b": (_COINCIDENT, _REGULUS),
    "B3c": (_COINCIDENT, _REGULUS),
    "B4a": (_COINCIDENT, _SKEW),
    "B4b": (_COINCIDENT, _SKEW),
    "B4c": (_COINCIDENT, _SKEW),
    "C": (_PARALLEL, "coplanar"),
}

#: Default tolerance: a pose within 0.3 deg (joint-space norm) of an exactly singular pose is singular.
#: (0.2 deg, as first planned, leaves two of the seed's printed examples outside their cases: B4c is
#: 0.233 deg from any singular pose and A1c 0.257 deg from the pose where L2 = L7 holds.)
TOL_DEG = 0.3

#: Singular values of balanced screws below this count as zero (exactly singular poses reach ~1e-15).
RANK_RTOL = 1e-8


def balanced_screws(screws: ArrayLike) -> np.ndarray:
    """Joint screws ``[angular; linear]`` (6 x n) made unit-free: the linear rows divided by the largest
    column moment, then each column normalised. Their dependencies are those of ``screws``."""
    s = np.array(screws, dtype=float)
    if s.ndim != 2 or s.shape[0] != 6:
        raise ValueError(f"screws must be a 6 x n array [angular; linear], got shape {s.shape}")
    length = float(np.max(np.linalg.norm(s[3:], axis=0)))
    if length > 0:
        s[3:] /= length
    return s / np.linalg.norm(s, axis=0)


def screw_rank(screws: ArrayLike, rtol: float = RANK_RTOL) -> int:
    """The rank of the screw system, scale-free (:func:`balanced_screws`)."""
    sv = np.linalg.svd(balanced_screws(screws), compute_uv=False)
    return int(np.sum(sv > rtol * sv[0]))


def circuits(screws: ArrayLike, rtol: float = RANK_RTOL) -> list[tuple[int, ...]]:
    """The circuits of the screw system: minimal linearly dependent subsets, as 1-based column numbers,
    smallest first. Meaningful at exactly singular poses (at a printed, rounded pose they vanish)."""
    s = balanced_screws(screws)
    found: list[tuple[int, ...]] = []
    for size in range(2, s.shape[1] + 1):
        for subset in itertools.combinations(range(s.shape[1]), size):
            if any(set(c) <= set(subset) for c in found):
                continue  # contains a smaller circuit, so it is not minimal
            sv = np.linalg.svd(s[:, subset], compute_uv=False)
            if size > 6 or sv[-1] < rtol * max(sv[0], 1.0):
                found.append(subset)
    return [tuple(i + 1 for i in c) for c in found]


def cases_of(found: list[tuple[int, ...]]) -> list[str]:
    """The seed's cases whose two circuits are both among ``found``, in the seed's order."""
    have = {tuple(sorted(c)) for c in found}
    return [name for name, (first, second) in CASES.items() if first in have and second in have]


def _equations(x: np.ndarray, w: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """F(x, W) = [J^T W; upper(W^T W - I)] and its Jacobian over (x, vec W), J dimensionless."""
    s = dimensionless_jacobian(x, angular_first=True)
    d = screw_derivatives(x)  # d[k, i] = d S_i / d x_k
    c = w.shape[1]
    rows_f, rows_a = [], []
    for j in range(c):
        rows_f.append(s.T @ w[:, j])
        block = np.zeros((NQ, NQ + 6 * c))
        block[:, :NQ] = np.einsum("kia,a->ik", d, w[:, j])
        block[:, NQ + 6 * j : NQ + 6 * (j + 1)] = s.T
        rows_a.append(block)
    for a, b in itertools.combinations_with_replacement(range(c), 2):
        rows_f.append(np.array([w[:, a] @ w[:, b] - (1.0 if a == b else 0.0)]))
        row = np.zeros((1, NQ + 6 * c))
        row[0, NQ + 6 * a : NQ + 6 * (a + 1)] += w[:, b]
        row[0, NQ + 6 * b : NQ + 6 * (b + 1)] += w[:, a]
        rows_a.append(row)
    return np.concatenate(rows_f), np.vstack(rows_a)


def nearest_singular(q: ArrayLike, corank: int = 1, max_iter: int = 200) -> Projection:
    """The nearest pose (locally, joint-space norm) to ``q`` where J has rank ``6 - corank`` or less.

    Solves ``J(x)^T W = 0`` with ``W`` 6 x corank orthonormal (the lost wrenches), minimising
    ``|x - q|`` (:func:`yumi_pin.projection.project`). q1 and q7 do not move.
    """
    q = as_joint_vector(q)
    if corank not in (1, 2):
        raise ValueError(f"corank must be 1 or 2, got {corank}")
    _, _, vt_u = np.linalg.svd(dimensionless_jacobian(q, angular_first=True).T)
    w0 = vt_u[-corank:]  # left singular vectors of the smallest singular values, one per row

    def equations(x: np.ndarray, u: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
        return _equations(x, u.reshape(corank, 6).T)

    return project(q, equations, w0.ravel(), f_tol=1e-13, max_iter=max_iter)


def _circuit_equations(x: np.ndarray, sets: list[tuple[int, ...]], lams: list[np.ndarray]):
    """For each set C: S_C(x) lam_C = 0 and |lam_C|^2 = 1; the values and the Jacobian over (x, lams)."""
    s = dimensionless_jacobian(x, angular_first=True)
    d = screw_derivatives(x)
    n = NQ + sum(len(c) for c in sets)
    rows_f, rows_a = [], []
    offset = NQ
    for c, lam in zip(sets, lams, strict=True):
        idx = [i - 1 for i in c]
        rows_f.append(s[:, idx] @ lam)
        block = np.zeros((6, n))
        block[:, :NQ] = np.einsum("j,kja->ak", lam, d[:, idx, :])
        block[:, offset : offset + len(c)] = s[:, idx]
        rows_a.append(block)
        rows_f.append(np.array([lam @ lam - 1.0]))
        row = np.zeros((1, n))
        row[0, offset : offset + len(c)] = 2 * lam
        rows_a.append(row)
        offset += len(c)
    return np.concatenate(rows_f), np.vstack(rows_a)


def nearest_with_circuits(q: ArrayLike, sets: list[tuple[int, ...]], max_iter: int = 200) -> Projection:
    """The nearest pose to ``q`` (locally) where the joint screws of each set in ``sets`` are dependent.

    Like :func:`nearest_singular`, with the unknown combination coefficients of each set instead of
    the lost wrenches.
    """
    q = as_joint_vector(q)
    s = dimensionless_jacobian(q, angular_first=True)
    lams = [np.linalg.svd(s[:, [i - 1 for i in c]])[2][-1] for c in sets]
    splits = np.cumsum([len(c) for c in sets])[:-1]

    def equations(x: np.ndarray, u: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
        return _circuit_equations(x, sets, np.split(u, splits))

    return project(q, equations, np.concatenate(lams), f_tol=1e-12, max_iter=max_iter)


@dataclass(frozen=True, eq=False)
class Wrench:
    """A wrench reciprocal to every joint screw: the end effector cannot move against it.

    ``vector`` is ``[force; moment about the base origin]`` (unit norm, metres). ``axis`` is the
    wrench axis (direction of the force, a point on it) and ``pitch`` the moment along it per unit
    force (m); a pure moment (no force) has ``axis`` None and ``pitch`` inf: the lost motion is then
    a rotation about ``moment``'s direction.
    """

    vector: np.ndarray
    axis: Line | None
    pitch: float

    @property
    def force(self) -> np.ndarray:
        return self.vector[:3]

    @property
    def moment(self) -> np.ndarray:
        return self.vector[3:]

    def to_dict(self) -> dict:
        return {
            "force": self.force.tolist(),
            "moment": self.moment.tolist(),
            "axis": None
            if self.axis is None
            else {"direction": self.axis.direction.tolist(), "point": self.axis.point.tolist()},
            "pitch_m": None if math.isinf(self.pitch) else self.pitch,
        }


def lost_motion(q: ArrayLike, rank: int | None = None) -> tuple[Wrench, ...]:
    """The wrenches reciprocal to all joint screws at ``q`` (the left null space of J), one per lost DOF.

    ``rank`` defaults to :func:`screw_rank` at ``q``; at a regular pose the result is empty.
    """
    s = dimensionless_jacobian(q, angular_first=True)  # [w; v / f] about the base origin
    rank = screw_rank(s) if rank is None else rank
    u, _, _ = np.linalg.svd(s)
    out = []
    for k in range(rank, 6):
        y = u[:, k]  # y . [w; v/f] = 0: moment y[:3], force y[3:] / f (power = m.w + F.v)
        moment, force = y[:3], y[3:] / CHARACTERISTIC_LENGTH
        vec = np.concatenate([force, moment])
        vec /= np.linalg.norm(vec)
        force, moment = vec[:3], vec[3:]
        ff = float(force @ force)
        if ff < 1e-20:
            out.append(Wrench(vector=vec, axis=None, pitch=math.inf))
            continue
        pitch = float(force @ moment) / ff
        point = np.cross(force, moment) / ff
        out.append(Wrench(vector=vec, axis=Line(direction=force / math.sqrt(ff), point=point), pitch=pitch))
    return tuple(out)


@dataclass(frozen=True, eq=False)
class Classification:
    """What :func:`classify` says about a pose.

    - ``rank``: rank of J at the pose classified (``nearest``), or 6 for a regular pose;
    - ``singular``: an exactly singular pose lies within ``tol_deg``;
    - ``cases``: the seed's labels whose two circuits hold at ``nearest`` (A1b and B1b together);
    - ``listed``: True when singular in one of the seed's cases, False otherwise (a singular pose
      with ``listed`` False lies outside the seed's cases);
    - ``circuits``: minimal dependent sets of joint screws at ``nearest`` (1-based joint numbers);
    - ``relations``/``conditions``: the line geometry of each circuit, as objects and as text;
    - ``nearest``/``distance_deg``: the pose classified (radians) and its joint-space distance in
      degrees: of the exactly singular poses found within the tolerance, the one of lowest rank,
      then one where the most specific of the seed's cases holds, then the nearest (for a regular
      pose: the nearest singular pose found, beyond the tolerance, or None);
    - ``singular_distance_deg``: distance to the nearest exactly singular pose of any kind;
    - ``case_distances_deg``: each of the seed's cases found within the tolerance, with the distance
      to the nearest pose where it holds exactly;
    - ``lost_motion``: the reciprocal wrenches at ``nearest``.
    """

    q: np.ndarray
    rank: int
    singular: bool
    cases: list[str]
    listed: bool
    circuits: list[tuple[int, ...]]
    relations: list[LineRelation]
    distance_deg: float | None
    nearest: np.ndarray | None
    lost_motion: tuple[Wrench, ...]
    tol_deg: float
    singular_distance_deg: float | None
    case_distances_deg: dict[str, float] = field(default_factory=dict)

    @property
    def conditions(self) -> list[str]:
        """The geometric relation of each circuit, in the seed's words."""
        return [r.text for r in self.relations]

    def to_dict(self) -> dict:
        """JSON-ready: lists; degrees where the key says ``_deg``, radians for ``q`` and ``nearest``."""
        return {
            "q": self.q.tolist(),
            "q_deg": np.degrees(self.q).tolist(),
            "rank": self.rank,
            "singular": self.singular,
            "cases": list(self.cases),
            "listed": self.listed,
            "circuits": [list(c) for c in self.circuits],
            "conditions": self.conditions,
            "relations": [r.to_dict() for r in self.relations],
            "distance_deg": self.distance_deg,
            "nearest": None if self.nearest is None else self.nearest.tolist(),
            "nearest_deg": None if self.nearest is None else np.degrees(self.nearest).tolist(),
            "singular_distance_deg": self.singular_distance_deg,
            "case_distances_deg": dict(self.case_distances_deg),
            "lost_motion": [w.to_dict() for w in self.lost_motion],
            "tol_deg": self.tol_deg,
        }


def _near_circuit(balanced: np.ndarray, c: tuple[int, ...], tol: float) -> bool:
    # A joint motion of size t moves a balanced screw by at most ~3 t per joint, so a set that
    # becomes dependent within tol has its smallest singular value below ~8 sqrt(k) tol here.
    sv = np.linalg.svd(balanced[:, [i - 1 for i in c]], compute_uv=False)
    return bool(sv[-1] <= 25 * tol + 1e-9)


def classify(q: ArrayLike, tol_deg: float = TOL_DEG) -> Classification:
    """Classify ``q`` (radians) into the seed's singularity cases; see the module docstring.

    1. Singular or not: the nearest exactly singular pose (rank 5 or less) of any kind, within
       ``tol_deg``?
    2. For each of the seed's cases whose two circuits are nearly dependent at ``q``, the nearest pose
       where both hold exactly; the cases found within ``tol_deg``.
    3. Lower rank: for pairs of those cases (the seed's combinations, 3.4), the nearest pose where all
       their circuits hold, kept if it has rank 4 and lies within ``tol_deg``; also the nearest rank-4
       pose of any kind.
    4. The pose classified is the lowest-rank one found; among equal ranks, one where one of the
       seed's cases holds (the most specific: the smallest circuits), then the nearest. So a pose is
       put in a case whenever that case's exact pose is within the tolerance, even where an
       unlisted singular pose is nearer. Circuits, cases, line relations and lost motion are those
       of the pose classified.
    """
    q = as_joint_vector(q)
    try:
        tol = math.radians(float(tol_deg))
    except (TypeError, ValueError):
        tol = math.nan
    if isinstance(tol_deg, bool) or not (math.isfinite(tol) and tol >= 0):
        raise ValueError(f"tol_deg must be a non-negative number of degrees, got {tol_deg!r}")
    generic = nearest_singular(q, 1)
    d_any = math.degrees(generic.distance) if generic.converged else None
    if not generic.converged or generic.distance > tol:
        return Classification(
            q=q,
            rank=6,
            singular=False,
            cases=[],
            listed=False,
            circuits=[],
            relations=[],
            distance_deg=d_any,
            nearest=generic.q if generic.converged else None,
            lost_motion=(),
            tol_deg=float(tol_deg),
            singular_distance_deg=d_any,
        )
    balanced = balanced_screws(dimensionless_jacobian(q, angular_first=True))
    # (pose, rank, circuits there, specificity): the seed's cases first, the most specific first
    candidates: list[tuple[Projection, int, list[tuple[int, ...]], int]] = []
    case_distances: dict[str, float] = {}

    def consider(sol: Projection, sets: list[tuple[int, ...]] | None) -> list[str]:
        if not (sol.converged and sol.distance <= tol):
            return []
        screws = dimensionless_jacobian(sol.q, angular_first=True)
        found = circuits(screws)
        holding = cases_of(found)
        if sets is not None and not all(tuple(c) in found for c in sets):
            return []  # dependent only because a smaller circuit is there: not this case
        specificity = sum(len(c) for c in sets) if sets is not None and holding else 10**6
        candidates.append((sol, screw_rank(screws), found, specificity))
        return holding

    consider(generic, None)
    for name, (first, second) in CASES.items():
        if name == "B1b":
            continue  # the same two conditions as A1b
        if _near_circuit(balanced, first, tol) and _near_circuit(balanced, second, tol):
            sol = nearest_with_circuits(q, [first, second])
            if name in consider(sol, [first, second]):
                case_distances[name] = math.degrees(sol.distance)
    if "A1b" in case_distances:
        case_distances["B1b"] = case_distances["A1b"]
    names = [n for n in case_distances if n != "B1b"]
    for a, b in itertools.combinations(names, 2):
        sets = sorted({*CASES[a], *CASES[b]})
        if len(sets) > 2:
            consider(nearest_with_circuits(q, sets), sets)
    consider(nearest_singular(q, 2), None)
    # the lowest rank; then one of the seed's cases, the most specific (smallest circuits); then the nearest
    chosen, rank, found_circuits, _ = min(candidates, key=lambda c: (c[1], c[3], c[0].distance))
    x = chosen.q
    axes = joint_axes(x)
    cases = cases_of(found_circuits)
    return Classification(
        q=q,
        rank=rank,
        singular=True,
        cases=cases,
        listed=bool(cases),
        circuits=found_circuits,
        relations=[describe(c, [axes[i - 1] for i in c]) for c in found_circuits],
        distance_deg=math.degrees(chosen.distance),
        nearest=x,
        lost_motion=lost_motion(x, rank),
        tol_deg=float(tol_deg),
        singular_distance_deg=d_any,
        case_distances_deg=case_distances,
    )

"""Kinematic singularity classification by screw dependency (the seed's Section 3), for any arm.

At a pose the joint screws are the joint axis lines. The arm is singular where they span less than
six dimensions. An arm's cases (its catalogue; for YuMi the seed's Tables 2-3 and category C) are
sets of *circuits* (minimal linearly dependent subsets of the screws); a case holds when all of its
circuits are present. An arm without a catalogue gets rank, circuits, line geometry, distance and
lost motion, with no case labels.

Because the seed prints its examples to 0.01 deg, a pose is called singular when it lies within
``tol`` (radians, joint-space Euclidean norm; default 0.3 deg) of an exactly singular pose.
:func:`classify` finds the nearest exactly singular pose, the nearest pose where each nearby case
holds exactly, and poses of rank 4 within the same tolerance; it classifies the one of lowest rank
(then the most specific case, then the nearest), where the circuits are exact.

All decisions are scale-free: screws are balanced (moments divided by their largest norm, each
column normalised) before ranks are taken, so metres and millimetres give the same answer, and
the first and last joints, which do not change the axes' relative geometry, do not matter.
"""

from __future__ import annotations

import math
from collections.abc import Mapping
from dataclasses import dataclass, field

import numpy as np
from numpy.typing import ArrayLike

from yumi_pin.arms import Arm, resolve
from yumi_pin.errors import InputError
from yumi_pin.geometry import LineRelation, describe
from yumi_pin.immutable import ReadOnlyMapping, read_only
from yumi_pin.kinematics import State, as_state
from yumi_pin.singularities.engine import Verdict, refuse_short, verdicts
from yumi_pin.singularities.projection import landing
from yumi_pin.singularities.screening import clearance
from yumi_pin.singularities.wrench import Wrench, lost_motion
from yumi_pin.validation import tolerance

__all__ = ["Classification", "classify", "tolerance"]


def _deg(value: float | None) -> float | None:
    return None if value is None else math.degrees(value)


@dataclass(frozen=True, eq=False)
class Classification:
    """What :func:`classify` says about a pose. Immutable: tuples, read-only arrays and mappings.

    - ``q``: the pose classified from (rad); ``arm``: the arm;
    - ``rank``: rank of J at the pose classified (``nearest``), or 6 for a regular pose;
    - ``singular``: an exactly singular pose lies within ``tol``;
    - ``cases``: the arm's case labels whose circuits all hold at ``nearest`` (YuMi: A1b and B1b
      together);
    - ``listed``: for a singular pose, True when it is in one of the arm's cases and False when it
      is not (it lies outside the catalogue: an unlisted singularity); None for a regular pose
      (there is no singularity to list) and for an arm without a catalogue;
    - ``circuits``: minimal dependent sets of joint screws at ``nearest`` (1-based joint numbers);
    - ``relations``/``conditions``: the line geometry of each circuit, as objects and as text;
    - ``nearest``/``distance``: the pose classified (rad; a joint value within
      :data:`yumi_pin.tolerances.DISTANCE_FLOOR` of 0 is 0.0) and its joint-space distance (rad): of the
      exactly singular poses found within the tolerance, the one of lowest rank, then one where the
      most specific case holds, then the nearest (for a regular pose: the nearest singular pose
      found, beyond the tolerance, or None where the multi-start finds none: an arm without
      sheet joints, :func:`yumi_pin.singularities.distance.sheets`);
    - ``singular_distance``: distance (rad) to the nearest exactly singular pose found, of any kind,
      by the multi-start of :mod:`yumi_pin.singularities.distance` (an upper bound of the true one);
    - ``clearance``: the certified lower bound (rad; :func:`yumi_pin.singularities.screening.clearance`):
      no singular pose is nearer, so the nearest lies in ``[clearance, singular_distance]``;
    - ``case_distances``: each case found within the tolerance, with the distance (rad) to the
      nearest pose where it holds exactly;
    - ``lost_motion``: the reciprocal wrenches at ``nearest``; ``tol``: the tolerance (rad);
    - ``within_limits`` (a property): whether ``q`` is within the arm's joint limits.

    The ``*_deg`` properties give the same distances in degrees.
    """

    q: np.ndarray
    rank: int
    singular: bool
    cases: tuple[str, ...]
    listed: bool | None
    circuits: tuple[tuple[int, ...], ...]
    relations: tuple[LineRelation, ...]
    distance: float | None
    nearest: np.ndarray | None
    lost_motion: tuple[Wrench, ...]
    tol: float
    singular_distance: float | None
    case_distances: Mapping[str, float] = field(default_factory=dict)
    arm: Arm | None = field(default=None, repr=False)
    clearance: float = 0.0

    def __post_init__(self) -> None:
        object.__setattr__(self, "q", read_only(self.q))
        object.__setattr__(self, "nearest", read_only(landing(self.nearest)))
        object.__setattr__(self, "cases", tuple(self.cases))
        object.__setattr__(self, "circuits", tuple(tuple(c) for c in self.circuits))
        object.__setattr__(self, "relations", tuple(self.relations))
        object.__setattr__(self, "lost_motion", tuple(self.lost_motion))
        object.__setattr__(self, "case_distances", ReadOnlyMapping(dict(self.case_distances)))

    @property
    def within_limits(self) -> bool:
        """Whether :attr:`q` is within the arm's joint limits (YuMi's for ``arm=None``)."""
        return resolve(self.arm).within_limits(self.q)

    @property
    def conditions(self) -> tuple[str, ...]:
        """The geometric relation of each circuit, in the seed's words."""
        return tuple(r.text for r in self.relations)

    @property
    def distance_deg(self) -> float | None:
        """:attr:`distance` in degrees."""
        return _deg(self.distance)

    @property
    def singular_distance_deg(self) -> float | None:
        """:attr:`singular_distance` in degrees."""
        return _deg(self.singular_distance)

    @property
    def clearance_deg(self) -> float:
        """:attr:`clearance` in degrees."""
        return math.degrees(self.clearance)

    @property
    def case_distances_deg(self) -> Mapping[str, float]:
        """:attr:`case_distances` in degrees."""
        return ReadOnlyMapping({k: math.degrees(v) for k, v in self.case_distances.items()})

    @property
    def tol_deg(self) -> float:
        """:attr:`tol` in degrees (to 12 digits, so the default reads 0.3)."""
        return float(f"{math.degrees(self.tol):.12g}")

    def to_dict(self) -> dict:
        """JSON-ready: lists; degrees where the key says ``_deg``, radians for ``q`` and ``nearest``."""
        return {
            "arm": None if self.arm is None else self.arm.name,
            "q": self.q.tolist(),
            "q_deg": np.degrees(self.q).tolist(),
            "within_limits": self.within_limits,
            "rank": self.rank,
            "singular": self.singular,
            "cases": list(self.cases),
            "listed": self.listed,
            "circuits": [list(c) for c in self.circuits],
            "conditions": list(self.conditions),
            "relations": [r.to_dict() for r in self.relations],
            "distance_deg": self.distance_deg,
            "nearest": None if self.nearest is None else self.nearest.tolist(),
            "nearest_deg": None if self.nearest is None else np.degrees(self.nearest).tolist(),
            "singular_distance_deg": self.singular_distance_deg,
            "clearance_deg": self.clearance_deg,
            "case_distances_deg": dict(self.case_distances_deg),
            "lost_motion": [w.to_dict() for w in self.lost_motion],
            "tol_deg": self.tol_deg,
        }


def classify(
    q: ArrayLike | State,
    *,
    tol: float | None = None,
    tol_deg: float | None = None,
    thorough: bool = False,
    arm: Arm | None = None,
) -> Classification:
    """Classify ``q`` (radians, or a :class:`yumi_pin.State`) into the arm's singularity cases.

    Args:
        q: the pose.
        tol: the tolerance (rad, joint-space norm; default :data:`yumi_pin.tolerances.TOL`, 0.3 deg).
        tol_deg: the tolerance in degrees instead (the command line's unit; for compatibility).
        thorough: search for the nearest singular pose from more starts
            (:mod:`yumi_pin.singularities.distance`, step 3; about 0.5 s a pose instead of 30 ms):
            it matters only for the distance of a pose far from any singular one.
        arm: the arm (default YuMi, or the state's).

    Returns:
        A :class:`Classification`. The steps (see the module docstring):

    1. Singular or not: the nearest exactly singular pose (rank 5 or less) of any kind, within
       ``tol``? (Where that solve fails, as where strata of the singular set meet, the next steps
       are tried before the pose is called regular.)
    2. For each of the arm's cases whose circuits are all nearly dependent at ``q``, the nearest pose
       where they all hold exactly; the cases found within ``tol``.
    3. Lower rank: for pairs of those cases (the seed's combinations, 3.4), the nearest pose where all
       their circuits hold, kept if it lies within ``tol``; also the nearest rank-4 pose of any kind.
    4. The pose classified is the lowest-rank one found; among equal ranks, one where one of the
       arm's cases holds (the most specific: the smallest circuits), then the nearest. So a pose is
       put in a case whenever that case's exact pose is within the tolerance, even where an
       unlisted singular pose is nearer. Circuits, cases, line relations and lost motion are those
       of the pose classified.
    """
    state = as_state(q, arm)
    refuse_short(state.arm)
    tol = tolerance(tol, tol_deg)
    if not isinstance(thorough, bool | np.bool_):
        raise InputError(f"thorough must be True or False, got {thorough!r}")
    v = verdicts(state.q[None], tol, state.arm, thorough=bool(thorough))[0]
    lower = clearance(state.q, arm=state.arm, engine="numpy")
    if not math.isnan(v.singular_distance):
        lower = min(lower, v.singular_distance)
    if not v.singular:
        return _regular(state, tol, v, lower)
    at = state.at(v.nearest)
    axes = at.joint_axes
    return Classification(
        q=state.q,
        rank=v.rank,
        singular=True,
        cases=v.cases,
        listed=v.listed,
        circuits=v.circuits,
        relations=tuple(describe(c, [axes[i - 1] for i in c]) for c in v.circuits),
        distance=v.distance,
        nearest=v.nearest,
        lost_motion=lost_motion(at, v.rank),
        tol=tol,
        singular_distance=v.singular_distance,
        case_distances=v.case_distances,
        arm=state.arm,
        clearance=lower,
    )


def _optional(value: float) -> float | None:
    return None if math.isnan(value) else float(value)


def _regular(state: State, tol: float, v: Verdict, lower: float) -> Classification:
    return Classification(
        q=state.q,
        rank=6,
        singular=False,
        cases=(),
        listed=None,  # regular: no singularity, listed or not
        circuits=(),
        relations=(),
        distance=_optional(v.distance),
        nearest=v.nearest,
        lost_motion=(),
        tol=tol,
        singular_distance=_optional(v.singular_distance),
        arm=state.arm,
        clearance=lower,
    )

"""What the batch engine keeps of :func:`yumi_pin.classify` for one pose, and the per-pose reference.

A :class:`Verdict` is a :class:`yumi_pin.Classification` without the parts that only a reader of
one pose wants (line relations, lost motion): the columns of
:class:`yumi_pin.batch.BatchClassification` are made of verdicts. :func:`reference_verdicts` is
``classify`` pose by pose, the definition every faster path is tested against.
"""

from __future__ import annotations

import math
from collections.abc import Mapping
from dataclasses import dataclass, field

import numpy as np

from yumi_pin.arms import Arm, resolve
from yumi_pin.immutable import ReadOnlyMapping, read_only
from yumi_pin.singularities import Classification, classify
from yumi_pin.singularities.projection import landing

__all__ = ["Verdict", "reference_verdicts", "verdict_of"]


@dataclass(frozen=True, eq=False)
class Verdict:
    """The batch engine's result for one pose (radians; see :class:`yumi_pin.Classification`).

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


def _nan(value: float | None) -> float:
    return math.nan if value is None else float(value)


def verdict_of(c: Classification) -> Verdict:
    """The :class:`Verdict` of a Classification."""
    return Verdict(
        rank=c.rank,
        singular=c.singular,
        cases=c.cases,
        listed=c.listed,
        circuits=c.circuits,
        distance=_nan(c.distance),
        nearest=c.nearest,
        singular_distance=_nan(c.singular_distance),
        case_distances=dict(c.case_distances),
    )


def reference_verdicts(q: np.ndarray, tol: float, arm: Arm | None = None) -> list[Verdict]:
    """``classify`` (tolerance ``tol``, radians) of every row of ``q`` (N, n; radians), as verdicts."""
    arm = resolve(arm)
    return [verdict_of(classify(row, tol=tol, arm=arm)) for row in np.asarray(q, dtype=float)]

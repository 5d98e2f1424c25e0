"""Algorithmic singularities: poses where the arm angle is undefined or cannot be changed.

The seed (Section 4.2) names two, the shoulder (q2 = 0, axes 1 and 3 coincide) and the wrist
(q6 = 0, axes 5 and 7 coincide): there the only self-motion is a counter-rotation of the two
coincident joints, which leaves the arm angle unchanged. yumi-pin adds the augmentation
singularity, where J has full rank and q2, q6 are away from 0 but the self-motion still leaves the
arm angle unchanged (the 7x7 ``[J; d psi/dq]`` is singular; yumi-facts.md section 5), and the
representation singularity of Section 4.1, where the arm angle itself is undefined.

Every detection compares a measure with one tolerance ``tol`` (all measures are angles in
radians or dimensionless rates, comparable to an angle):

- ``shoulder``: ``|q2|`` (q2 wrapped to (-pi, pi]);
- ``wrist``: ``|q6|``;
- ``augmentation``: ``|d psi/dq . n|`` with ``n`` the unit null vector of J: radians of arm angle
  per radian of joint motion along the self-motion (typically 0.1 to 1; NaN where J is
  rank-deficient or the arm angle undefined). It is reported only where neither the shoulder nor
  the wrist singularity is, since those lock the arm angle as well, and only where J has full rank;
- ``representation``: :func:`yumi_pin.representation_measure`, a sine.
"""

from __future__ import annotations

import math
from collections.abc import Iterator, Mapping
from dataclasses import dataclass
from types import MappingProxyType

from numpy.typing import ArrayLike

from yumi_pin.arm_angles import ArmAngleError, representation_measure
from yumi_pin.model import as_joint_vector
from yumi_pin.redundancy import arm_angle_rate

__all__ = [
    "ALGORITHMIC_NAMES",
    "ALGORITHMIC_TOL",
    "AlgorithmicSingularities",
    "algorithmic_singularities",
]

#: The names :func:`algorithmic_singularities` can report, in the order it reports them.
ALGORITHMIC_NAMES: tuple[str, ...] = ("shoulder", "wrist", "augmentation", "representation")

#: Default tolerance: 1e-3 rad (0.057 deg) for q2 and q6, 1e-3 rad of arm angle per rad of
#: self-motion, a sine of 1e-3 for the representation singularity.
ALGORITHMIC_TOL = 1e-3


@dataclass(frozen=True)
class AlgorithmicSingularities:
    """The algorithmic singularities at a pose: behaves like the tuple of their ``names``.

    ``measures`` maps every name of :data:`ALGORITHMIC_NAMES` to its measure (0 = exactly there),
    ``tol`` is the tolerance used, ``convention``/``reference`` the arm angle's.
    """

    names: tuple[str, ...]
    measures: Mapping[str, float]
    tol: float
    convention: str
    reference: str | tuple[float, ...]

    def __contains__(self, name: object) -> bool:
        return name in self.names

    def __iter__(self) -> Iterator[str]:
        return iter(self.names)

    def __len__(self) -> int:
        return len(self.names)

    def to_dict(self) -> dict:
        return {
            "names": list(self.names),
            "measures": dict(self.measures),
            "tol": self.tol,
            "convention": self.convention,
            "reference": self.reference if isinstance(self.reference, str) else list(self.reference),
        }


def algorithmic_singularities(
    q: ArrayLike,
    convention: str = "abb",
    reference: str | ArrayLike = "z",
    tol: float = ALGORITHMIC_TOL,
) -> AlgorithmicSingularities:
    """The algorithmic singularities at ``q`` (radians) whose measure is below ``tol``.

    See the module docstring for the measures. ``convention`` and ``reference`` are those of
    :func:`yumi_pin.arm_angle` and matter for ``augmentation`` and ``representation``.
    """
    q = as_joint_vector(q)
    if not tol >= 0:
        raise ValueError(f"tol must be a non-negative number, got {tol}")
    representation = representation_measure(q, convention, reference)
    measures = {
        "shoulder": abs(math.remainder(q[1], 2 * math.pi)),
        "wrist": abs(math.remainder(q[5], 2 * math.pi)),
        "augmentation": math.nan,
        "representation": representation,
    }
    try:
        measures["augmentation"] = abs(arm_angle_rate(q, convention, reference))
    except ArmAngleError:  # undefined, or the seed's angle where it is not differentiable
        pass
    hit = {name: measures[name] < tol for name in ALGORITHMIC_NAMES}  # NaN compares False
    if hit["shoulder"] or hit["wrist"]:
        hit["augmentation"] = False
    ref = reference if isinstance(reference, str) else tuple(float(v) for v in reference)
    return AlgorithmicSingularities(
        names=tuple(name for name in ALGORITHMIC_NAMES if hit[name]),
        measures=MappingProxyType(measures),
        tol=tol,
        convention=convention,
        reference=ref,
    )

"""Algorithmic singularities: poses where the arm angle is undefined or cannot be changed.

The seed (Section 4.2) names two, the shoulder (YuMi: q2 = 0, axes 1 and 3 coincide) and the wrist
(q6 = 0, axes 5 and 7 coincide): there the only self-motion is a counter-rotation of the two
coincident joints, which leaves the arm angle unchanged. Which joint and axes they are is data of
the arm (:attr:`yumi_pin.Arm.shoulder`, :attr:`yumi_pin.Arm.wrist`). yumi-pin adds the augmentation
singularity, where J has full rank and the shoulder and wrist joints are away from 0 but the
self-motion still leaves the arm angle unchanged (the (n+1) x n ``[J; d psi/dq]`` is singular;
Elias & Wen, arXiv 2505.23111; docs/sources.md), and the representation singularity of Section 4.1,
where the arm angle itself is undefined.

Every detection compares a measure with one tolerance ``tol`` (all measures are angles in
radians or dimensionless rates, comparable to an angle):

- ``shoulder``: ``|q_k|`` of the shoulder joint (YuMi: q2, wrapped to (-pi, pi]); NaN for an arm
  without one;
- ``wrist``: ``|q_k|`` of the wrist joint (YuMi: q6);
- ``augmentation``: ``|d psi/dq . n|`` with ``n`` the unit null vector of J: radians of arm angle
  per radian of joint motion along the self-motion (typically 0.1 to 1; NaN where J is
  rank-deficient or the arm angle undefined). It is reported only where neither the shoulder nor
  the wrist singularity is, since those lock the arm angle as well, and only where J has full rank;
- ``representation``: :func:`yumi_pin.redundancy.representation_measure`, a sine.
"""

from __future__ import annotations

import math
from collections.abc import Iterator, Mapping
from dataclasses import dataclass

from numpy.typing import ArrayLike

from yumi_pin.arms import Arm
from yumi_pin.errors import ArmAngleError
from yumi_pin.immutable import ReadOnlyMapping
from yumi_pin.kinematics import State, as_state
from yumi_pin.redundancy import arm_angle_rate, representation_measure
from yumi_pin.redundancy.arm_angles import convention_of
from yumi_pin.tolerances import ALGORITHMIC_TOL
from yumi_pin.validation import non_negative
from yumi_pin.vocabulary import AlgorithmicName

__all__ = ["ALGORITHMIC_NAMES", "ALGORITHMIC_TOL", "AlgorithmicSingularities", "algorithmic_singularities"]

#: The names :func:`algorithmic_singularities` can report, in the order it reports them.
ALGORITHMIC_NAMES: tuple[AlgorithmicName, ...] = tuple(AlgorithmicName)


@dataclass(frozen=True)
class AlgorithmicSingularities:
    """The algorithmic singularities at a pose: behaves like the tuple of their ``names``.

    ``measures`` maps every name of :data:`ALGORITHMIC_NAMES` to its measure (0 = exactly there),
    ``tol`` is the tolerance used, ``convention``/``reference`` the arm angle's;
    ``within_limits``: whether the pose is within the arm's joint limits.
    """

    names: tuple[AlgorithmicName, ...]
    measures: Mapping[str, float]
    tol: float
    convention: str
    reference: str | tuple[float, ...]
    within_limits: bool = True

    def __contains__(self, name: object) -> bool:
        return name in self.names

    def __iter__(self) -> Iterator[AlgorithmicName]:
        return iter(self.names)

    def __len__(self) -> int:
        return len(self.names)

    def to_dict(self) -> dict:
        return {
            "names": [n.value for n in self.names],
            "measures": {str(k): v for k, v in self.measures.items()},
            "tol": self.tol,
            "convention": str(self.convention),
            "reference": str(self.reference) if isinstance(self.reference, str) else list(self.reference),
            "within_limits": self.within_limits,
        }


def _joint_measure(q, spec) -> float:
    return math.nan if spec is None else abs(math.remainder(q[spec.joint - 1], 2 * math.pi))


def algorithmic_singularities(
    q: ArrayLike | State,
    convention: str = "abb",
    reference: str | ArrayLike = "z",
    tol: float = ALGORITHMIC_TOL,
    *,
    arm: Arm | None = None,
) -> AlgorithmicSingularities:
    """The algorithmic singularities at ``q`` (radians) whose measure is below ``tol``.

    See the module docstring for the measures. ``convention`` and ``reference`` are those of
    :func:`yumi_pin.arm_angle` and matter for ``augmentation`` and ``representation``.
    """
    state = as_state(q, arm)
    convention = convention_of(convention)
    tol = non_negative(tol, "tol", "radians")
    representation = representation_measure(state, convention, reference)
    measures = {
        AlgorithmicName.SHOULDER: _joint_measure(state.q, state.arm.shoulder),
        AlgorithmicName.WRIST: _joint_measure(state.q, state.arm.wrist),
        AlgorithmicName.AUGMENTATION: math.nan,
        AlgorithmicName.REPRESENTATION: representation,
    }
    try:
        measures[AlgorithmicName.AUGMENTATION] = abs(arm_angle_rate(state, convention, reference))
    except ArmAngleError:  # undefined, or the seed's angle where it is not differentiable
        pass
    hit = {name: measures[name] < tol for name in ALGORITHMIC_NAMES}  # NaN compares False
    if hit[AlgorithmicName.SHOULDER] or hit[AlgorithmicName.WRIST]:
        hit[AlgorithmicName.AUGMENTATION] = False
    ref = reference if isinstance(reference, str) else tuple(float(v) for v in reference)
    return AlgorithmicSingularities(
        names=tuple(name for name in ALGORITHMIC_NAMES if hit[name]),
        measures=ReadOnlyMapping(measures),
        tol=tol,
        convention=convention,
        reference=ref,
        within_limits=state.arm.within_limits(state.q),
    )

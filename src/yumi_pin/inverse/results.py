"""The answers of :func:`yumi_pin.ik`: one solution, and the sequence of them with what was asked.

Radians and metres, joints in the seed's order, tool0 in the base frame.
"""

from __future__ import annotations

import math
from collections.abc import Callable, Iterator, Sequence
from dataclasses import dataclass, field
from functools import cached_property

import numpy as np

from yumi_pin.arms import Arm
from yumi_pin.immutable import read_only
from yumi_pin.singularities import (
    AlgorithmicSingularities,
    ConfigLabel,
    algorithmic_singularities,
)
from yumi_pin.singularities.distance import nearest_found
from yumi_pin.singularities.screening import clearance
from yumi_pin.vocabulary import Convention

__all__ = ["IKResult", "IKSolution"]


@dataclass(frozen=True, eq=False)
class IKSolution:
    """One solution of :func:`ik`.

    ``q`` (7,) radians, seed order: the representative of the solution within the joint limits
    with the smallest joint values (each joint is a whole turn from another representative where
    its limits span more than 360 deg, YuMi's joints 5 and 7); outside the limits, every joint
    wrapped to (-pi, pi]. ``alternatives`` (m, 7): every representative within the limits (q among
    them; empty outside). ``config``: the configuration label (s2, s6, sdet). ``position_error``
    (m) and ``rotation_error`` (rad): tool0 pose residuals, from Pinocchio; ``arm_angle_error``
    (rad); each 0.0 below :data:`yumi_pin.tolerances.RESIDUAL_FLOOR` (rounding). ``algorithmic``
    (computed on first use): the algorithmic singularities at q, in the arm
    angle's ``convention`` and ``reference`` (they say so when the solution is at one).
    ``margin``: :func:`joint_margin` (rad). ``family``: at an algorithmic singularity (YuMi: q2 = 0 or
    q6 = 0) the pairs of coincident axes (a, b) along which the solutions form a continuum
    (``q_a + t, q_b - t`` keep tool0 and the arm angle for every t); q is then the member with the
    largest joint-limit margin, and the solution stands for the whole continuum.
    ``singular_distance`` (rad, computed on first use: a few ms): the joint-space distance to the
    nearest singular pose found by the multi-start of :mod:`yumi_pin.singularities.distance` (an
    upper bound of the true one); ``clearance`` (rad): the certified lower bound
    (:func:`yumi_pin.singularities.screening.clearance`).
    """

    q: np.ndarray
    alternatives: np.ndarray
    config: ConfigLabel
    within_limits: bool
    arm_angle: float
    position_error: float
    rotation_error: float
    arm_angle_error: float
    margin: float
    family: tuple[tuple[int, int], ...] = ()
    convention: Convention = Convention.ABB
    reference: str | tuple[float, ...] = "z"
    arm: Arm | None = field(default=None, repr=False)

    def __post_init__(self) -> None:
        object.__setattr__(self, "q", read_only(self.q))
        object.__setattr__(self, "alternatives", read_only(self.alternatives))

    @cached_property
    def algorithmic(self) -> AlgorithmicSingularities:
        """The algorithmic singularities at q (:func:`yumi_pin.algorithmic_singularities`, the arm
        angle's convention and reference); computed on first use."""
        return algorithmic_singularities(self.q, self.convention, self.reference, arm=self.arm)

    @cached_property
    def singular_distance(self) -> float:
        """Joint-space distance (rad) to the nearest singular pose found from q (the multi-start);
        NaN if none found."""
        _, found, d = nearest_found(self.q[None], self.arm)
        return float(d[0]) if found[0] else math.nan

    @staticmethod
    def find_singular_distances(solutions: Sequence[IKSolution]) -> None:
        """Compute :attr:`singular_distance` of many solutions at once (one stack of solves, the
        same answers as one at a time), for those that have not computed it yet."""
        todo = [s for s in solutions if "singular_distance" not in s.__dict__]
        for arm in {id(s.arm): s.arm for s in todo}.values():
            mine = [s for s in todo if s.arm is arm]
            _, found, d = nearest_found(np.array([s.q for s in mine]), arm)
            for s, ok, di in zip(mine, found, d, strict=True):
                s.__dict__["singular_distance"] = float(di) if ok else math.nan  # the cached_property's cache

    @cached_property
    def clearance(self) -> float:
        """The certified lower bound (rad) of the distance to any singular pose."""
        lower = float(clearance(self.q, arm=self.arm, engine="numpy"))
        return lower if math.isnan(self.singular_distance) else min(lower, self.singular_distance)

    @property
    def q_deg(self) -> np.ndarray:
        return np.degrees(self.q)

    def to_dict(self, singular_distance: bool = True) -> dict:
        """Plain numbers for JSON (radians, metres); ``singular_distance`` costs a few ms."""
        out = {
            "q": self.q.tolist(),
            "alternatives": self.alternatives.tolist(),
            "config": list(self.config),
            "within_limits": self.within_limits,
            "arm_angle": self.arm_angle,
            "position_error": self.position_error,
            "rotation_error": self.rotation_error,
            "arm_angle_error": self.arm_angle_error,
            "algorithmic": list(self.algorithmic.names),
            "margin": self.margin,
        }
        if singular_distance:
            out["singular_distance"] = self.singular_distance
            out["clearance"] = self.clearance
        return out


@dataclass(frozen=True, eq=False)
class IKResult(Sequence):
    """The solutions of :func:`ik` (a sequence of :class:`IKSolution`), and what was asked.

    ``reason`` says why there are none (out of reach, or no solution at this arm angle), and
    ``nearest_arm_angle`` (rad) is then the nearest arm angle with a solution of the asked
    configuration (within the limits if asked), or None. Both are worked out on first use.
    """

    solutions: tuple[IKSolution, ...]
    pose: np.ndarray
    arm_angle: float
    convention: Convention
    reference: str | tuple[float, ...]
    within_limits: bool
    config: ConfigLabel | None
    _explain: Callable[[], tuple[str | None, float | None]] | None = field(default=None, repr=False)

    def __post_init__(self) -> None:
        object.__setattr__(self, "pose", read_only(self.pose))

    @cached_property
    def _why(self) -> tuple[str | None, float | None]:
        if self.solutions or self._explain is None:
            return None, None
        return self._explain()

    @property
    def reason(self) -> str | None:
        """Why there is no solution (None if there are); computed on first use, by walking the arm
        angle out both ways to the nearest one with a solution (up to a second or so)."""
        return self._why[0]

    @property
    def nearest_arm_angle(self) -> float | None:
        """With no solution: the nearest arm angle (rad) with one (of the asked configuration, within
        the limits if asked), or None if there is none. Computed with :attr:`reason`."""
        return self._why[1]

    def __len__(self) -> int:
        return len(self.solutions)

    def __getitem__(self, i):  # type: ignore[override]
        return self.solutions[i]

    def __iter__(self) -> Iterator[IKSolution]:
        return iter(self.solutions)

    @property
    def q(self) -> np.ndarray:
        """(n, 7): the solutions' joint values."""
        return np.array([s.q for s in self.solutions]).reshape(-1, 7)

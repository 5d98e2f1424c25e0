"""The arm-angle map of a tool0 pose, the nearest feasible arm angle, and the best arm angle.

The seed's further work asks for "a better way of proposing the set of inverse kinematic solutions"
and for an algorithm that "manages the self motion automatically". :func:`arm_angle_map` sweeps the
arm angle and reports, per configuration label, the intervals of arm angle where a solution exists
(within the joint limits unless told otherwise), with the joint-limit margin, the distance to the
nearest singular pose and the algorithmic measures along them. :func:`best_arm_angle` picks the arm
angle whose solution is farthest from trouble: it maximises

    criterion = min(joint-limit margin, distance to the nearest singular pose)   (both in radians)

over the map, then refines the best sample by a golden-section search on the same solution branch.
Angles in radians, the pose tool0 in the base frame (4x4, metres).
"""

from __future__ import annotations

import math
from collections.abc import Callable, Mapping, Sequence
from dataclasses import dataclass

import numpy as np
from numpy.typing import ArrayLike

from yumi_pin.arms import Arm
from yumi_pin.errors import InputError
from yumi_pin.immutable import ReadOnlyMapping, read_only
from yumi_pin.inverse.feasible import MAP_STEP, edge
from yumi_pin.inverse.inputs import Prepared, Problem, prepared, problem
from yumi_pin.inverse.results import IKSolution
from yumi_pin.inverse.search import wrap
from yumi_pin.inverse.solver import solve
from yumi_pin.singularities import ConfigLabel
from yumi_pin.validation import callback, positive

__all__ = ["ArmAngleInterval", "ArmAngleMap", "BestArmAngle", "MapSample", "arm_angle_map", "best_arm_angle"]

#: Golden-section steps of :func:`best_arm_angle` (the bracket shrinks by 0.618 each).
GOLDEN_STEPS = 24


def criterion(s: IKSolution) -> float:
    """:func:`best_arm_angle`'s criterion: min(joint-limit margin, distance to a singular pose), rad."""
    d = s.singular_distance
    return min(s.margin, d) if math.isfinite(d) else s.margin


@dataclass(frozen=True, eq=False)
class MapSample:
    """The solution of one configuration at one arm angle of the sweep: the best of that label's
    solutions there by :func:`criterion` (``singular_distance`` NaN when not computed)."""

    arm_angle: float
    config: ConfigLabel
    q: np.ndarray
    margin: float
    singular_distance: float
    measures: Mapping[str, float]

    def __post_init__(self) -> None:
        object.__setattr__(self, "q", read_only(self.q))


@dataclass(frozen=True, eq=False)
class ArmAngleInterval:
    """Arm angles ``start`` .. ``end`` (rad, ``start < end``; ``end`` may pass pi when the interval
    wraps through +-180 deg; ``full`` if it is the whole circle) where the pose has a solution with
    the label ``config``; the smallest joint-limit margin and distance to a singular pose over its
    samples; the samples themselves."""

    config: ConfigLabel
    start: float
    end: float
    full: bool
    min_margin: float
    min_singular_distance: float
    samples: tuple[MapSample, ...]

    def __contains__(self, psi: object) -> bool:
        if self.full:
            return True
        x = float(psi)  # type: ignore[arg-type]
        return any(self.start <= x + k * 2 * math.pi <= self.end for k in (-1, 0, 1))

    @property
    def width(self) -> float:
        return 2 * math.pi if self.full else self.end - self.start


@dataclass(frozen=True, eq=False)
class ArmAngleMap:
    """:func:`arm_angle_map`'s result: the intervals per configuration and the sweep's samples."""

    pose: np.ndarray
    convention: str
    reference: str | tuple[float, ...]
    within_limits: bool
    step: float
    intervals: tuple[ArmAngleInterval, ...]
    samples: tuple[MapSample, ...]
    with_distances: bool = True

    def __post_init__(self) -> None:
        object.__setattr__(self, "pose", read_only(self.pose))

    @property
    def configs(self) -> tuple[ConfigLabel, ...]:
        """The configuration labels that have a solution at some arm angle."""
        return tuple(dict.fromkeys(i.config for i in self.intervals))

    def feasible(self, psi: float, config: Sequence[int] | None = None) -> bool:
        """Whether an interval (of ``config``, if given) holds the arm angle ``psi`` (rad)."""
        return any(psi in i for i in self._of(config))

    def nearest(self, psi: float, config: Sequence[int] | None = None) -> float | None:
        """The arm angle (rad, in (-pi, pi]) nearest ``psi`` where ``config`` has a solution; None if
        it has none. An interval's end is its bisection's last feasible value."""
        best: tuple[float, float] | None = None
        for i in self._of(config):
            if psi in i:
                return float(psi)
            for end in (i.start, i.end):
                d = abs(float(wrap(end - psi)))
                if best is None or d < best[0]:
                    best = (d, float(wrap(end)))
        return None if best is None else best[1]

    def _of(self, config):
        return [i for i in self.intervals if config is None or tuple(i.config) == tuple(config)]


def _best(sols: list[IKSolution], with_distance: bool) -> dict[ConfigLabel, IKSolution]:
    out: dict[ConfigLabel, IKSolution] = {}
    if with_distance:
        IKSolution.find_singular_distances(sols)
    for s in sols:
        key = ConfigLabel(*s.config)
        score = criterion(s) if with_distance else s.margin
        if key not in out or score > (criterion(out[key]) if with_distance else out[key].margin):
            out[key] = s
    return out


def _sweep(
    p: Problem, prep: Prepared, step: float, with_distance: bool, progress: Callable | None
) -> ArmAngleMap:
    n = max(8, math.ceil(2 * math.pi / step))
    progress = callback(progress)
    psis = -math.pi + 2 * math.pi * np.arange(n) / n
    per_sample: list[dict[ConfigLabel, IKSolution]] = []
    for k, psi in enumerate(psis):
        per_sample.append(_best(solve(p, prep, float(psi)), with_distance))
        if progress is not None:
            progress(k + 1, n)
    samples = []
    for psi, best in zip(psis, per_sample, strict=True):
        for label, s in best.items():
            samples.append(
                MapSample(
                    arm_angle=float(psi),
                    config=label,
                    q=s.q,
                    margin=s.margin,
                    singular_distance=s.singular_distance if with_distance else math.nan,
                    measures=ReadOnlyMapping({str(a): b for a, b in s.algorithmic.measures.items()}),
                )
            )
    h = 2 * math.pi / n
    intervals = []
    labels = sorted({lab for b in per_sample for lab in b}, key=lambda c: tuple(-x for x in c))
    for label in labels:
        on = np.array([label in b for b in per_sample])
        of_label = [s for s in samples if s.config == label]
        if on.all():
            intervals.append(_interval(label, -math.pi, math.pi, True, of_label))
            continue
        first_off = int(np.argmin(on))
        order = [(first_off + k) % n for k in range(n)]  # start at a gap so no run is cut by the wrap
        k = 0
        while k < n:
            if not on[order[k]]:
                k += 1
                continue
            j = k
            while j + 1 < n and on[order[j + 1]]:
                j += 1
            lo = psis[order[k]] + (2 * math.pi if order[k] < first_off else 0.0)
            hi = lo + (j - k) * h
            lo = edge(p, prep, label, lo, lo - h)
            hi = edge(p, prep, label, hi, hi + h)
            shift = -2 * math.pi if lo > math.pi else 0.0
            inside = [s for s in of_label if any(lo <= s.arm_angle + m * 2 * math.pi <= hi for m in (0, 1))]
            intervals.append(_interval(label, lo + shift, hi + shift, False, inside))
            k = j + 1
    return ArmAngleMap(
        pose=p.pose,
        convention=str(p.convention),
        reference=p.reference,
        within_limits=p.within_limits,
        step=h,
        intervals=tuple(intervals),
        samples=tuple(samples),
        with_distances=with_distance,
    )


def _interval(label, lo, hi, full, samples) -> ArmAngleInterval:
    margins = [s.margin for s in samples]
    dists = [s.singular_distance for s in samples if math.isfinite(s.singular_distance)]
    return ArmAngleInterval(
        config=label,
        start=float(lo),
        end=float(hi),
        full=full,
        min_margin=min(margins) if margins else math.nan,
        min_singular_distance=min(dists) if dists else math.nan,
        samples=tuple(samples),
    )


def arm_angle_map(
    pose: ArrayLike,
    convention: str = "abb",
    reference: str | ArrayLike = "z",
    within_limits: bool = True,
    config: Sequence[int] | None = None,
    step: float = MAP_STEP,
    singular_distance: bool = True,
    *,
    arm: Arm | None = None,
    progress: Callable[[int, int], None] | None = None,
) -> ArmAngleMap:
    """Sweep the arm angle of ``pose`` (tool0 in the base frame, 4x4) in steps of ``step`` (rad).

    Returns, per configuration label (only ``config`` if given), the intervals of arm angle with a
    solution (within the limits if ``within_limits``), their ends placed by bisection to
    ``step / 2**14``, and along them the joint-limit margin, the distance to the nearest singular
    pose (skipped with ``singular_distance=False``: it costs a few ms a sample) and the algorithmic
    measures (:func:`yumi_pin.algorithmic_singularities`). ``progress(done, total)`` is called after
    each arm angle. A gap narrower than ``step`` between two intervals can be missed.
    """
    step = positive(step, "step", "radians")
    if step > math.pi / 4:
        raise InputError(f"step must be at most pi/4 rad (45 deg), got {step}")
    p = problem(pose, 0.0, convention, reference, within_limits, config, arm)
    return _sweep(p, prepared(p), step, singular_distance, progress)


@dataclass(frozen=True, eq=False)
class BestArmAngle:
    """:func:`best_arm_angle`'s answer: the arm angle (rad), its solution and the criterion's value
    with its two parts (rad)."""

    arm_angle: float
    solution: IKSolution
    criterion: float
    margin: float
    singular_distance: float


def best_arm_angle(
    pose: ArrayLike,
    config: Sequence[int] | None = None,
    convention: str = "abb",
    reference: str | ArrayLike = "z",
    step: float = MAP_STEP,
    *,
    arm: Arm | None = None,
    amap: ArmAngleMap | None = None,
) -> BestArmAngle | None:
    """The arm angle whose solution (of ``config``, if given, within the joint limits) maximises
    ``min(joint-limit margin, distance to the nearest singular pose)``; None if the pose has none.

    The map's samples (every ``step`` rad) give the best start; a golden-section search over one
    ``step`` either side, following the solution nearest the best sample's joints, refines it.
    ``amap``: a map of this pose already made (within the limits, with distances) to start from.
    """
    m = (
        amap
        if amap is not None
        else arm_angle_map(pose, convention, reference, True, config, step, True, arm=arm)
    )
    if not isinstance(m, ArmAngleMap):
        raise InputError(
            f"amap must be an ArmAngleMap (arm_angle_map's result) or None, got {type(m).__name__}"
        )
    if not m.within_limits or not m.with_distances:
        raise InputError("best_arm_angle needs a map within the joint limits with singular distances")
    samples = [s for s in m.samples if config is None or tuple(s.config) == tuple(config)]
    if not samples:
        return None
    p = problem(pose, 0.0, convention, reference, True, config, arm)
    prep = prepared(p)
    start = max(
        samples,
        key=lambda s: s.margin if math.isnan(s.singular_distance) else min(s.margin, s.singular_distance),
    )
    seen: dict[float, IKSolution | None] = {}

    def at(psi: float) -> IKSolution | None:
        if psi not in seen:
            sols = [s for s in solve(p, prep, float(wrap(psi))) if s.config == start.config]
            seen[psi] = min(sols, key=lambda s: float(np.max(np.abs(wrap(s.q - start.q)))), default=None)
        return seen[psi]

    def score(psi: float) -> float:
        s = at(psi)
        return -math.inf if s is None else criterion(s)

    a, b = start.arm_angle - m.step, start.arm_angle + m.step
    g = (math.sqrt(5) - 1) / 2
    c, d = b - g * (b - a), a + g * (b - a)
    fc, fd = score(c), score(d)
    for _ in range(GOLDEN_STEPS):
        if fc >= fd:
            b, d, fd = d, c, fc
            c = b - g * (b - a)
            fc = score(c)
        else:
            a, c, fc = c, d, fd
            d = a + g * (b - a)
            fd = score(d)
    candidates = [(score(x), x) for x in (*seen, start.arm_angle)]
    value, psi = max(candidates)
    sol = at(psi)
    assert sol is not None  # the start sample's arm angle has its solution
    return BestArmAngle(
        arm_angle=float(wrap(psi)),
        solution=sol,
        criterion=value,
        margin=sol.margin,
        singular_distance=sol.singular_distance,
    )

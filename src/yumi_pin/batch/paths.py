"""Checking a whole joint trajectory: sample by sample, then the segments that matter.

:func:`check_path` takes the samples of a path (radians, (N, n), with times in seconds or none)
and reports for every sample what :func:`classify_batch` says (singular or not, its case, the
distance to the singular pose classified, a certified clearance), the algorithmic-singularity
measures (:func:`yumi_pin.algorithmic_singularities`), the configuration label, the arm angle and
the joint-limit margins; then the segments where the path comes within the tolerance of a singular
pose (with the case and the closest sample), where the configuration label changes, and where the
arm angle jumps. Only the samples are checked: a path sampled coarser than its clearance can pass
a singular pose between two samples, and :attr:`PathReport.uncertified` lists such steps.
"""

from __future__ import annotations

import math
from collections.abc import Callable
from dataclasses import dataclass, field

import numpy as np
from numpy.typing import ArrayLike

from yumi_pin.arms import Arm, resolve
from yumi_pin.batch.classification import BatchClassification, classify_batch, classify_dask
from yumi_pin.errors import InputError
from yumi_pin.immutable import read_only
from yumi_pin.redundancy.stacked import stacked_arm_angle
from yumi_pin.singularities import ALGORITHMIC_NAMES, algorithmic_singularities
from yumi_pin.singularities.config_labels import stacked_config_labels
from yumi_pin.singularities.screening import pose_stack
from yumi_pin.validation import non_negative, real_array, tolerance

__all__ = ["ARM_ANGLE_JUMP", "PathReport", "Segment", "check_path"]

#: An arm-angle change between consecutive samples larger than this (rad, 10 deg) is a jump.
ARM_ANGLE_JUMP: float = math.radians(10.0)


@dataclass(frozen=True)
class Segment:
    """Samples ``start`` .. ``stop`` (inclusive, 0-based) of a path.

    For a singular segment: ``closest`` is the sample nearest a singular pose, ``distance`` that
    distance (rad), ``cases`` the case labels there (empty for an unlisted singular pose) and
    ``rank`` the rank. For a configuration change (``start + 1 == stop``): ``before``/``after``
    are the labels. For an arm-angle jump: ``before``/``after`` the arm angles (rad; NaN where
    undefined).
    """

    kind: str
    start: int
    stop: int
    closest: int | None = None
    distance: float | None = None
    cases: tuple[str, ...] = ()
    rank: int | None = None
    before: tuple | float | None = None
    after: tuple | float | None = None

    def to_dict(self, t: np.ndarray) -> dict:
        out = {"kind": self.kind, "start": self.start, "stop": self.stop}
        out["t_start"], out["t_stop"] = float(t[self.start]), float(t[self.stop])
        if self.kind == "singular":
            out |= {
                "closest": self.closest,
                "t_closest": float(t[self.closest]),
                "distance_deg": math.degrees(self.distance),
                "cases": list(self.cases),
                "rank": self.rank,
            }
        elif self.kind == "config":
            out |= {"before": list(self.before), "after": list(self.after)}
        else:
            out |= {"before_deg": _deg(self.before), "after_deg": _deg(self.after)}
        return out


def _deg(x: float) -> float | None:
    return None if x is None or math.isnan(x) else math.degrees(x)


@dataclass(frozen=True, eq=False)
class PathReport:
    """What :func:`check_path` found. Arrays are read-only, one row per sample.

    - ``t`` (N,): the times (s), or the sample numbers when the path has none (``timed`` False);
    - ``classification``: the :class:`BatchClassification` of the samples (``singular``,
      ``distance``, ``clearance``, cases...);
    - ``algorithmic``: each of :data:`yumi_pin.singularities.ALGORITHMIC_NAMES` -> (N,) measures;
    - ``config`` (N, 3): the configuration labels; ``arm_angle`` (N,): rad, NaN where undefined;
    - ``margins`` (N, n): each joint's distance to its nearer limit (rad; negative outside);
    - ``singular_segments``, ``config_changes``, ``arm_angle_jumps``: :class:`Segment` tuples;
    - ``uncertified``: steps ``(i, i + 1)`` too long for the clearance of their ends to rule out
      a singular pose within the tolerance between them;
    - ``tol``, ``jump`` (rad), ``arm``.
    """

    t: np.ndarray
    timed: bool
    classification: BatchClassification
    algorithmic: dict[str, np.ndarray]
    config: np.ndarray
    arm_angle: np.ndarray
    margins: np.ndarray
    singular_segments: tuple[Segment, ...]
    config_changes: tuple[Segment, ...]
    arm_angle_jumps: tuple[Segment, ...]
    uncertified: tuple[tuple[int, int], ...]
    tol: float
    jump: float
    arm: Arm = field(repr=False)

    def __post_init__(self) -> None:
        for name in ("t", "arm_angle", "margins"):
            object.__setattr__(self, name, read_only(getattr(self, name)))
        config = np.array(self.config, dtype=int)
        config.flags.writeable = False
        object.__setattr__(self, "config", config)
        object.__setattr__(self, "algorithmic", {k: read_only(v) for k, v in self.algorithmic.items()})

    def __len__(self) -> int:
        return len(self.t)

    @property
    def meets_singularity(self) -> bool:
        """True when a sample lies within the tolerance of a singular pose."""
        return bool(self.singular_segments)

    def sample(self, i: int) -> dict:
        """Sample ``i`` as a dict (degrees, as the command line writes it)."""
        c = self.classification
        return {
            "sample": i,
            "t": float(self.t[i]),
            "q_deg": np.degrees(c.q[i]).tolist(),
            "within_limits": bool(c.within_limits[i]),
            "singular": bool(c.singular[i]),
            "cases": list(c.case_labels(i)),
            "rank": int(c.rank[i]),
            "distance_deg": _deg(float(c.distance[i])),
            "clearance_deg": math.degrees(c.clearance[i]),
            **{f"{k}": _num(v[i]) for k, v in self.algorithmic.items()},
            "config": self.config[i].tolist(),
            "arm_angle_deg": _deg(float(self.arm_angle[i])),
            "min_margin_deg": math.degrees(float(np.min(self.margins[i]))),
        }

    def to_dict(self, samples: bool = True) -> dict:
        """JSON-ready: the segments, and every sample unless ``samples`` is False (degrees)."""
        out = {
            "samples": len(self),
            "timed": self.timed,
            "tol_deg": math.degrees(self.tol),
            "meets_singularity": self.meets_singularity,
            "singular_segments": [s.to_dict(self.t) for s in self.singular_segments],
            "config_changes": [s.to_dict(self.t) for s in self.config_changes],
            "arm_angle_jumps": [s.to_dict(self.t) for s in self.arm_angle_jumps],
            "uncertified_steps": [list(p) for p in self.uncertified],
            "min_margin_deg": math.degrees(float(np.min(self.margins))) if len(self) else None,
            "within_limits": bool(np.all(self.classification.within_limits)),
        }
        if samples:
            out["sample_by_sample"] = [self.sample(i) for i in range(len(self))]
        return out


def _num(x: float) -> float | None:
    return None if math.isnan(x) else float(x)


def _runs(mask: np.ndarray) -> list[tuple[int, int]]:
    """Inclusive index ranges of the runs of True in ``mask``."""
    padded = np.concatenate([[False], mask, [False]]).astype(np.int8)
    edges = np.flatnonzero(np.diff(padded))
    return [(int(a), int(b) - 1) for a, b in zip(edges[::2], edges[1::2], strict=True)]


def _times(t: ArrayLike | None, n: int) -> tuple[np.ndarray, bool]:
    if t is None:
        return np.arange(n, dtype=float), False
    arr = real_array(t, "t", "real numbers (seconds)")
    if arr.shape != (n,):
        raise InputError(f"t must have one time per sample ({n}), got shape {arr.shape}")
    if not np.all(np.isfinite(arr)):
        raise InputError(
            f"t must be finite; sample {int(np.argmax(~np.isfinite(arr)))} is {arr[~np.isfinite(arr)][0]}"
        )
    if n > 1 and np.any(np.diff(arr) < 0):
        i = int(np.argmax(np.diff(arr) < 0))
        raise InputError(
            f"t must not decrease: sample {i + 1} ({arr[i + 1]} s) comes before sample {i} ({arr[i]} s)"
        )
    return arr, True


def check_path(
    q: ArrayLike,
    t: ArrayLike | None = None,
    *,
    tol: float | None = None,
    tol_deg: float | None = None,
    jump: float = ARM_ANGLE_JUMP,
    convention: str = "abb",
    reference: str | ArrayLike = "z",
    arm: Arm | None = None,
    engine: str = "auto",
    workers: int | None = None,
    progress: Callable[[int], None] | None = None,
) -> PathReport:
    """Check the path through the samples ``q`` ((N, n) radians, or a Dask array) at times ``t``.

    Args:
        q: the samples, in order.
        t: their times (s; non-decreasing), or None (then the sample numbers stand for time).
        tol, tol_deg: the classification tolerance (default 0.3 deg).
        jump: an arm-angle change between consecutive samples above this (rad) is a jump.
        convention, reference: of the arm angle (:func:`yumi_pin.arm_angle`).
        arm: the arm (default YuMi). An arm without an arm angle (:attr:`yumi_pin.Arm.arm_angle`)
            gets NaN arm angles and algorithmic measures; one without configuration labels (the
            iiwa, an arm from a URDF) gets zeros, so no configuration changes.
        engine, workers: the batch engine's (:func:`classify_batch`).
        progress: called with the number of samples finished (twice per sample: classification,
            then the algorithmic measures).

    Returns:
        A :class:`PathReport`; its ``meets_singularity`` says whether any sample is singular.
    """
    arm = resolve(arm)
    tol = tolerance(tol, tol_deg)
    jump = non_negative(jump, "jump", "radians")
    if type(q).__module__.startswith("dask."):
        result = classify_dask(q, tol=tol, arm=arm, engine=engine)
        stack = np.array(result.q)
    else:
        stack, _ = pose_stack(q, arm)
        result = classify_batch(stack, tol=tol, arm=arm, engine=engine, workers=workers, progress=progress)
    n = len(stack)
    times, timed = _times(t, n)
    measures = {str(name): np.full(n, np.nan) for name in ALGORITHMIC_NAMES}
    has_angle = arm.arm_angle is not None and arm.wcp is not None
    for i, row in enumerate(stack if has_angle else ()):
        found = algorithmic_singularities(row, convention, reference, arm=arm).measures
        for name in ALGORITHMIC_NAMES:
            measures[str(name)][i] = found[name]
        if progress is not None and i % 256 == 255:
            progress(256)
    if progress is not None and n % 256:
        progress(n % 256)
    labelled = arm.has_config_labels
    config = stacked_config_labels(stack, arm=arm) if n and labelled else np.zeros((n, 3), int)
    psi = stacked_arm_angle(stack, convention, reference, arm=arm) if n and has_angle else np.full(n, np.nan)
    margins = np.minimum(stack - arm.lower, arm.upper - stack)
    return PathReport(
        t=times,
        timed=timed,
        classification=result,
        algorithmic=measures,
        config=config,
        arm_angle=psi,
        margins=margins,
        singular_segments=tuple(_singular_segments(result)),
        config_changes=tuple(
            Segment("config", i, i + 1, before=tuple(config[i].tolist()), after=tuple(config[i + 1].tolist()))
            for i in map(int, np.flatnonzero(np.any(config[1:] != config[:-1], axis=1)))
        ),
        arm_angle_jumps=tuple(_jumps(psi, jump)),
        uncertified=tuple(_uncertified(stack, result.clearance, tol)),
        tol=tol,
        jump=jump,
        arm=arm,
    )


def _singular_segments(r: BatchClassification) -> list[Segment]:
    out = []
    for a, b in _runs(np.asarray(r.singular)):
        k = a + int(np.argmin(r.distance[a : b + 1]))
        out.append(
            Segment(
                "singular",
                a,
                b,
                closest=k,
                distance=float(r.distance[k]),
                cases=r.case_labels(k),
                rank=int(r.rank[k]),
            )
        )
    return out


def _jumps(psi: np.ndarray, jump: float) -> list[Segment]:
    if len(psi) < 2:
        return []
    with np.errstate(invalid="ignore"):
        step = np.abs(np.remainder(psi[1:] - psi[:-1] + np.pi, 2 * np.pi) - np.pi)
    defined = np.isfinite(psi)
    changed = defined[1:] != defined[:-1]  # the angle becomes undefined, or defined again
    hit = np.flatnonzero(changed | (np.nan_to_num(step, nan=0.0) > jump))
    return [
        Segment("arm_angle", int(i), int(i) + 1, before=float(psi[i]), after=float(psi[i + 1])) for i in hit
    ]


def _uncertified(q: np.ndarray, clear: np.ndarray, tol: float) -> list[tuple[int, int]]:
    """Steps whose every point is not certainly beyond ``tol`` from the singular set: a point s along
    the step is at least ``max(c_i - s, c_j - (step - s))`` away, whose minimum is
    ``(c_i + c_j - step) / 2``."""
    if len(q) < 2:
        return []
    with np.errstate(over="ignore"):  # a step of 1e300 rad is inf: uncertified, as it should be
        step = np.linalg.norm(np.diff(q, axis=0), axis=1)
    bad = (clear[:-1] + clear[1:] - step) / 2 < tol
    both_clear = (clear[:-1] >= tol) & (clear[1:] >= tol)  # singular samples are reported already
    return [(int(i), int(i) + 1) for i in np.flatnonzero(bad & both_clear)]

"""2-D slices of joint space: two joints swept over a grid, the others fixed, each grid pose
coloured by its distance to the singular set and the singular curves labelled by case.

The distance at a grid pose is the joint-space distance (rad, all joints) to the nearest singular
pose the multi-start of :mod:`yumi_pin.singularities.distance` finds (the one
:func:`yumi_pin.classify` runs: from the pose and from its sheet starts). Where
the slice cuts the singular set, that distance falls to zero: grid poses within half a grid step
of their landing lie on a singular curve, and each is labelled by the classification of its
landing (:func:`yumi_pin.batch.classify_batch`): a case of the arm's catalogue, or ``unlisted``.

Because a 7R arm's singular set has codimension 2, a slice through a generic pose meets it in
points; the default slices hold the shoulder (or wrist) joint at zero, where the seed's categories
A (or B) are curves (the seed's Section 3: its cases add one condition to q2 = 0 or q6 = 0).
"""

from __future__ import annotations

import math
from concurrent.futures import ProcessPoolExecutor
from dataclasses import dataclass, field

import numpy as np

from yumi_pin.arms import Arm, resolve
from yumi_pin.batch import classify_batch
from yumi_pin.errors import InputError
from yumi_pin.immutable import read_only
from yumi_pin.singularities.distance import nearest_found

__all__ = ["UNLISTED", "JointSlice", "default_slices", "joint_slice"]

#: The label of singular curve points in none of the arm's cases.
UNLISTED = "unlisted"
#: Unimportant joints of a slice sit at this angle (deg), as in the seed's Figs. 2 and 5.
FILLER_DEG = 30.0


@dataclass(frozen=True, eq=False)
class JointSlice:
    """One slice: ``joints`` (the two swept, 1-based), ``x`` and ``y`` (their grid values, rad),
    ``base`` (the pose of the fixed joints, rad), ``distance`` (len(y), len(x)) rad (NaN where the
    projection failed), and ``labels``: case (or ``"unlisted"``) -> (k, 2) grid points (rad) on a
    singular curve; ``title`` says which joints are fixed where."""

    arm: Arm
    joints: tuple[int, int]
    x: np.ndarray
    y: np.ndarray
    base: np.ndarray
    distance: np.ndarray
    labels: dict[str, np.ndarray] = field(default_factory=dict)
    title: str = ""

    def __post_init__(self) -> None:
        for name in ("x", "y", "base", "distance"):
            object.__setattr__(self, name, read_only(getattr(self, name)))
        object.__setattr__(self, "labels", {k: read_only(v) for k, v in self.labels.items()})

    def to_dict(self) -> dict:
        """JSON-ready, in degrees."""
        return {
            "arm": self.arm.name,
            "joints": list(self.joints),
            "title": self.title,
            "base_deg": np.degrees(self.base).tolist(),
            "x_deg": np.degrees(self.x).tolist(),
            "y_deg": np.degrees(self.y).tolist(),
            "labels": {k: np.degrees(v).tolist() for k, v in self.labels.items()},
        }


#: Grid poses handed to a worker process at a time.
_SLICE_CHUNK = 512


def _nearest_job(job: tuple[np.ndarray, Arm]) -> np.ndarray:
    grid, arm = job
    x, found, d = nearest_found(grid, arm)
    return np.column_stack([x, np.where(found, d, np.nan)])


def _nearest(grid: np.ndarray, arm: Arm, workers: int) -> tuple[np.ndarray, np.ndarray]:
    """The nearest singular pose found from each grid pose (N, n) and its distance (N,), NaN where none."""
    jobs = [(grid[i : i + _SLICE_CHUNK], arm) for i in range(0, len(grid), _SLICE_CHUNK)]
    if workers > 1 and len(jobs) > 1:
        with ProcessPoolExecutor(workers) as pool:
            out = np.concatenate(list(pool.map(_nearest_job, jobs)))
    else:
        out = np.concatenate([_nearest_job(job) for job in jobs])
    return out[:, : arm.nq], out[:, arm.nq]


def joint_slice(
    arm: Arm | str | None = None,
    joints: tuple[int, int] = (3, 4),
    base: np.ndarray | None = None,
    *,
    steps: int = 61,
    workers: int = 1,
    title: str = "",
) -> JointSlice:
    """The slice of joint space sweeping ``joints`` (1-based) over [-pi, pi] in ``steps`` values each,
    the other joints at ``base`` (rad; default 30 deg each). See the module docstring; where the
    multi-start finds no singular pose, the distance is NaN."""
    arm = resolve(arm)
    j1, j2 = (int(j) for j in joints)
    if not (1 <= j1 <= arm.nq and 1 <= j2 <= arm.nq) or j1 == j2:
        raise InputError(f"joints must be two different joint numbers 1..{arm.nq}, got {joints!r}")
    if isinstance(steps, bool) or not isinstance(steps, int) or steps < 3:
        raise InputError(f"steps must be a whole number >= 3, got {steps!r}")
    base = np.full(arm.nq, math.radians(FILLER_DEG)) if base is None else arm.joint_vector(base)
    values = np.linspace(-math.pi, math.pi, steps)
    gx, gy = np.meshgrid(values, values)
    grid = np.tile(base, (gx.size, 1))
    grid[:, j1 - 1], grid[:, j2 - 1] = gx.ravel(), gy.ravel()
    land, distance = _nearest(grid, arm, workers)
    on_curve = np.flatnonzero(distance < math.pi / (steps - 1))  # within half a grid step (NaN: no)
    labels: dict[str, list[np.ndarray]] = {}
    if on_curve.size:
        result = classify_batch(land[on_curve], arm=arm, workers=workers)
        for k, i in enumerate(on_curve):
            if not result.singular[k]:
                continue
            names = result.case_labels(k) or (UNLISTED,)
            # the most specific label: the last in catalogue order (combinations follow their parts)
            labels.setdefault(names[-1], []).append(grid[i, [j1 - 1, j2 - 1]])
    return JointSlice(
        arm,
        (j1, j2),
        values,
        values,
        base,
        distance.reshape(gx.shape),
        {k: np.array(v) for k, v in labels.items()},
        title,
    )


def default_slices(arm: Arm | str | None = None, *, steps: int = 61, workers: int = 1) -> list[JointSlice]:
    """The arm's default slices (joints not swept at 30 deg): with the shoulder joint at zero,
    sweeping the two joints after it; with the wrist joint at zero, sweeping the two before it
    (YuMi and the iiwa: q2 = 0 sweeping q3, q4; q6 = 0 sweeping q4, q5). An arm without those
    choices gets one slice sweeping joints 2 and 4."""
    arm = resolve(arm)
    out = []
    for held, sweep in (
        (arm.shoulder, lambda j: (j + 1, j + 2)),
        (arm.wrist, lambda j: (j - 2, j - 1)),
    ):
        if held is None:
            continue
        joints = sweep(held.joint)
        if not all(1 <= j <= arm.nq for j in joints):
            continue
        base = np.full(arm.nq, math.radians(FILLER_DEG))
        base[held.joint - 1] = 0.0
        title = f"q{held.joint} = 0, other joints {FILLER_DEG:g} deg"
        out.append(joint_slice(arm, joints, base, steps=steps, workers=workers, title=title))
    if not out:
        out.append(
            joint_slice(arm, (2, min(4, arm.nq)), steps=steps, workers=workers, title="other joints 30 deg")
        )
    return out

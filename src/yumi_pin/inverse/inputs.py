"""What :func:`yumi_pin.ik` is asked, checked: the pose, the arm angle and its convention and
reference, the limits and the configuration; and the grid prepared for the pose.

Radians and metres, tool0 in the base frame.
"""

from __future__ import annotations

import itertools
import math
from dataclasses import dataclass

import numpy as np
from numpy.typing import ArrayLike

from yumi_pin.arms import Arm, resolve
from yumi_pin.errors import InputError, RepresentationSingularityError
from yumi_pin.inverse.reduction import structure, target
from yumi_pin.inverse.search import grid, wrap
from yumi_pin.redundancy.arm_angles import convention_of, reference_direction
from yumi_pin.singularities import ConfigLabel
from yumi_pin.tolerances import IK_GRID_MARGIN, REPRESENTATION_TOL
from yumi_pin.validation import finite, real_array
from yumi_pin.vocabulary import Convention, Reference

__all__ = [
    "Prepared",
    "Problem",
    "as_config",
    "as_pose",
    "joint_margin",
    "prepared",
    "problem",
    "representatives",
]


def as_pose(pose: ArrayLike) -> np.ndarray:
    """``pose`` as a 4x4 float array of a rigid transform; ``ValueError`` saying what is wrong."""
    t = real_array(pose, "a pose", "a 4x4 homogeneous transform of real numbers")
    if t.shape != (4, 4):
        raise InputError(f"a pose must be a 4x4 homogeneous transform, got shape {t.shape}")
    if not np.all(np.isfinite(t)):
        raise InputError("a pose must be finite numbers (no NaN or inf)")
    if np.max(np.abs(t[3] - [0.0, 0.0, 0.0, 1.0])) > 1e-12:
        raise InputError(f"a pose's last row must be 0 0 0 1, got {t[3].tolist()}")
    off = float(np.max(np.abs(t[:3, :3].T @ t[:3, :3] - np.eye(3))))
    if off > 1e-9 or np.linalg.det(t[:3, :3]) < 0:
        raise InputError(f"a pose's upper-left 3x3 must be a rotation matrix (|R^T R - I| = {off:.1e})")
    u, _, vt = np.linalg.svd(t[:3, :3])  # the nearest rotation, so 1e-10 residuals mean something
    t[:3, :3] = u @ vt
    return t


def as_config(config: object) -> ConfigLabel | None:
    """``config`` as a :class:`ConfigLabel` ``(s2, s6, sdet)``, each +1 or -1, or None."""
    if config is None:
        return None
    try:
        values = tuple(config)  # type: ignore[arg-type]
    except TypeError:
        raise InputError(f"config must be three signs (s2, s6, sdet), got {config!r}") from None
    if len(values) != 3 or any(isinstance(v, bool) or v not in (1, -1) for v in values):
        raise InputError(f"config must be three signs (s2, s6, sdet), each +1 or -1, got {config!r}")
    return ConfigLabel(*(int(v) for v in values))


def joint_margin(q: np.ndarray, arm: Arm) -> float:
    """The smallest distance (rad) from a joint value to its nearer limit; negative outside them."""
    return float(np.min(np.minimum(q - arm.lower, arm.upper - q)))


def representatives(q: np.ndarray, arm: Arm) -> np.ndarray:
    """Every ``q + 2 pi k`` (per joint) within the limits: (m, 7), m = 0 if some joint has none."""
    per_joint = []
    for value, lo, hi in zip(q, arm.lower, arm.upper, strict=True):
        ks = range(
            math.ceil((lo - value) / (2 * math.pi) - 1e-12),
            math.floor((hi - value) / (2 * math.pi) + 1e-12) + 1,
        )
        per_joint.append([value + 2 * math.pi * k for k in ks])
    return np.array(list(itertools.product(*per_joint))).reshape(-1, len(q))


@dataclass(frozen=True)
class Problem:
    pose: np.ndarray
    psi: float
    convention: Convention
    reference: str | tuple[float, ...]
    e_r: np.ndarray
    within_limits: bool
    config: ConfigLabel | None
    arm: Arm


def problem(pose, psi, convention, reference, within_limits, config, arm) -> Problem:
    arm = resolve(arm)
    e_r = reference_direction(reference)
    ref = reference if isinstance(reference, str) else tuple(float(v) for v in e_r)
    return Problem(
        pose=as_pose(pose),
        psi=float(wrap(finite(psi, "the arm angle", "radians"))),
        convention=convention_of(convention),
        reference=ref,
        e_r=e_r,
        within_limits=bool(within_limits),
        config=as_config(config),
        arm=arm,
    )


def _ranges(p: Problem) -> tuple[tuple[float, float], tuple[float, float]]:
    """The (q2, q6) box the grid covers: the whole torus, or the limits; with a configuration, only
    the side of q2 = 0 and of q6 = 0 its signs name (the label's first two signs are theirs)."""
    a, m = p.arm, IK_GRID_MARGIN
    i, j = a.shoulder.joint - 1, a.wrist.joint - 1  # the grid's joints (structure() checked them)
    out = []
    for k, sign in (
        (i, None if p.config is None else p.config[0]),
        (j, None if p.config is None else p.config[1]),
    ):
        lo, hi = (a.lower[k] - m, a.upper[k] + m) if p.within_limits else (-math.pi, math.pi)
        if sign is not None:
            lo, hi = (max(lo, -m), hi) if sign > 0 else (lo, min(hi, m))
        out.append((lo, hi))
    return out[0], out[1]


def _window(p: Problem) -> tuple[np.ndarray, np.ndarray] | None:
    """Joint limits as (lower, upper) over (-pi, pi] for the joints whose range is under a turn (the
    others unbounded): where a start must head for a solution within the limits."""
    if not p.within_limits:
        return None
    short = (p.arm.upper - p.arm.lower) < 2 * math.pi
    return np.where(short, p.arm.lower, -np.inf), np.where(short, p.arm.upper, np.inf)


@dataclass(frozen=True, eq=False)
class Prepared:
    """What every arm angle of a :class:`Problem` shares: the arm's ``structure``, the pose's
    ``target`` and ``grid`` of (q2, q6) starting values (None when the WCP is beyond the arm's reach:
    no solution anywhere), and ``far``, the distance (m) from the shoulder S to the WCP W."""

    structure: object
    target: object | None
    grid: object | None
    far: float


def prepared(p: Problem) -> Prepared:
    """The :class:`Prepared` parts of the problem's pose."""
    s = structure(p.arm)
    w = p.pose[:3, 3] - s.rows[6].d * (p.pose[:3, :3] @ _z_of_f6(s))
    u = w - s.shoulder_point
    scale = float(np.max(np.abs(u)))
    far = scale * float(np.linalg.norm(u / scale)) if scale > 0 else 0.0  # no overflow at 1e200 m
    if far > s.reach:
        return Prepared(s, None, None, far)
    axis1 = isinstance(p.reference, str) and p.reference == Reference.AXIS1
    t, sine = target(s, p.pose, p.convention == Convention.SEED, p.e_r, axis1)
    if sine < REPRESENTATION_TOL:
        raise RepresentationSingularityError(
            f"the arm angle ({p.convention} convention, reference {p.reference}) is undefined for "
            f"every solution of this pose: the line from the shoulder to the WCP is parallel to the "
            f"reference direction (sine {sine:.1e}); choose another reference direction",
            sine,
            "the line from the shoulder to the WCP is parallel to the reference direction",
        )
    return Prepared(s, t, grid(s, t, *_ranges(p), _window(p)), far)


def _z_of_f6(s) -> np.ndarray:
    """Axis 7 in the tool0 frame: z of F6, which is tool0 turned back by alpha7 about x."""
    a = s.rows[6].alpha
    return np.array([0.0, math.sin(a), math.cos(a)])

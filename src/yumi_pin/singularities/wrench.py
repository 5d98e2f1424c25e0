"""Lost motion at a singular pose: the wrenches reciprocal to every joint screw (the left null space of J)."""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np
from numpy.typing import ArrayLike

from yumi_pin.arms import Arm
from yumi_pin.errors import InputError
from yumi_pin.geometry import Line
from yumi_pin.kinematics import State, as_state
from yumi_pin.singularities.dependencies import screw_rank
from yumi_pin.tolerances import PURE_MOMENT_TOL

__all__ = ["Wrench", "lost_motion"]


@dataclass(frozen=True, eq=False)
class Wrench:
    """A wrench reciprocal to every joint screw: the end effector cannot move against it.

    ``vector`` is ``[force; moment about the base origin]`` (unit norm, metres; read-only). ``axis``
    is the wrench axis (direction of the force, a point on it) and ``pitch`` the moment along it per
    unit force (m); a pure moment (no force) has ``axis`` None and ``pitch`` inf: the lost motion is
    then a rotation about ``moment``'s direction.
    """

    vector: np.ndarray
    axis: Line | None
    pitch: float

    def __post_init__(self) -> None:
        v = np.array(self.vector, dtype=float)
        v.flags.writeable = False
        object.__setattr__(self, "vector", v)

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


def _canonical(basis: np.ndarray) -> np.ndarray:
    """An orthonormal basis (6 x k) of the span of ``basis`` that depends on the span only, not on
    the basis the SVD happened to return (it changes with rounding, as with a turn of q1: the same
    pose). The span's projections of the unit vectors are taken in order of length (rounded to
    1e-9, ties by index) and made orthonormal; each vector's largest component is positive."""
    k = basis.shape[1]
    if k == 0:
        return basis
    projector = basis @ basis.T
    lengths = np.round(np.linalg.norm(projector, axis=0), 9)
    out: list[np.ndarray] = []
    for j in sorted(range(len(projector)), key=lambda i: (-lengths[i], i)):
        v = projector[:, j] - sum((b @ projector[:, j]) * b for b in out)
        size = np.linalg.norm(v)
        if size > 1e-6:
            out.append(v / size)
        if len(out) == k:
            break
    signed = []
    for v in out:
        big = max(range(len(v)), key=lambda i: (round(abs(float(v[i])), 9), -i))
        signed.append(v if v[big] > 0 else -v)
    return np.column_stack(signed)


def lost_motion(
    q: ArrayLike | State, rank: int | None = None, *, arm: Arm | None = None
) -> tuple[Wrench, ...]:
    """The wrenches reciprocal to all joint screws at ``q`` (the left null space of J), one per lost DOF.

    Args:
        q: joint values (rad), or a :class:`yumi_pin.State`.
        rank: the rank of J to take (0..6); default :func:`yumi_pin.singularities.screw_rank` at ``q``.
        arm: the arm (default YuMi, or the state's).

    Returns:
        ``6 - rank`` :class:`Wrench` objects (base frame, metres); none at a regular pose.
    """
    state = as_state(q, arm)
    s = state.screws  # [w; v / length] about the base origin
    if rank is not None and (
        isinstance(rank, bool) or not isinstance(rank, int | np.integer) or not 0 <= rank <= 6
    ):
        raise InputError(f"rank must be a whole number 0..6, got {rank!r}")
    rank = screw_rank(s) if rank is None else rank
    u, _, _ = np.linalg.svd(s)
    out = []
    for y in _canonical(u[:, rank:]).T:
        # y . [w; v/length] = 0: moment y[:3], force y[3:] / length (power = m.w + F.v)
        moment, force = y[:3], y[3:] / state.arm.length
        vec = np.concatenate([force, moment])
        vec /= np.linalg.norm(vec)
        force, moment = vec[:3], vec[3:]
        ff = float(force @ force)
        if ff < PURE_MOMENT_TOL**2:
            out.append(Wrench(vector=vec, axis=None, pitch=math.inf))
            continue
        pitch = float(force @ moment) / ff
        point = np.cross(force, moment) / ff
        out.append(Wrench(vector=vec, axis=Line(direction=force / math.sqrt(ff), point=point), pitch=pitch))
    return tuple(out)

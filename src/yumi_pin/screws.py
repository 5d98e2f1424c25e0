"""Joint axes as lines, joint screws and the rank measure of the screw system.

A joint axis is a line with a unit direction ``e`` and a point ``p``; its Plücker coordinates are
``[e; p x e]`` (direction, then moment about the frame origin). For a revolute joint this is
exactly the seed's joint screw ``S_i = [e_i; e_i x r_i]`` (Eq. 4; ``r_i`` points from the axis to
the reference origin), so the columns of ``jacobian(q, frame, angular_first=True)`` are the
Plücker vectors of the joint axes in that frame.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np
from numpy.typing import ArrayLike

from yumi_pin.geometry import CHARACTERISTIC_LENGTH, DIMENSIONS, cross3
from yumi_pin.model import as_joint_vector, frame_placement, jacobian, joint_placements

__all__ = [
    "Line",
    "dimensionless_jacobian",
    "joint_axes",
    "screw_derivatives",
    "seed_screws",
    "singular_value_ratio",
    "singular_values",
]


@dataclass(frozen=True, eq=False)
class Line:
    """A directed line: unit ``direction`` and a ``point`` on it (metres, in the stated frame)."""

    direction: np.ndarray
    point: np.ndarray

    @property
    def moment(self) -> np.ndarray:
        """Moment ``point x direction`` about the frame origin."""
        return np.cross(self.point, self.direction)

    @property
    def plucker(self) -> np.ndarray:
        """Plücker coordinates ``[direction; moment]``: the line's zero-pitch unit screw."""
        return np.concatenate([self.direction, self.moment])


def joint_axes(q: ArrayLike, frame: str = "base") -> tuple[Line, ...]:
    """The seven joint axis lines L1..L7 at ``q`` (radians), expressed in ``frame``.

    Directions are the positive joint rotation axes; the point of L_i is the origin of joint frame
    i (the foot of the common normal with axis i+1; for L1 the shoulder point, for L7 the flange).
    ``frame`` is any frame accepted by :func:`yumi_pin.jacobian` (``"base"``, ``"F4"``, ...).
    """
    poses = joint_placements(q)
    to_frame = np.linalg.inv(frame_placement(q, frame))
    local = to_frame @ poses
    return tuple(Line(direction=m[:3, 2].copy(), point=m[:3, 3].copy()) for m in local)


def seed_screws(q: ArrayLike) -> np.ndarray:
    """The seed's closed-form joint screws, Eqs. (7)-(13): the 6x7 array ``4J`` of its Eq. (5).

    Rows are ``[angular; linear]`` (the seed's order). ``S_i``/``C_i`` are the sine and cosine
    of the joint values q_i (not of the DH angles with their offsets). Independent of Pinocchio.

    The seed says these screws are expressed in F4. They are expressed, with moments about its
    origin, in the frame whose z axis is joint axis 4 (Eq. 10 is ``[0, 0, 1, 0, 0, 0]``): with the
    DH indexing of the seed's own Table 1 that frame is F3, not F4. So this equals
    ``jacobian(q, "seed_F4", angular_first=True)`` (alias of ``"F3"``).
    """
    _, t2, t3, t4, t5, t6, _ = as_joint_vector(q)
    a, b, c, e, f = DIMENSIONS.a, DIMENSIONS.b, DIMENSIONS.c, DIMENSIONS.e, DIMENSIONS.f
    s2, c2, s3, c3 = np.sin(t2), np.cos(t2), np.sin(t3), np.cos(t3)
    s4, c4, s5, c5 = np.sin(t4), np.cos(t4), np.sin(t5), np.cos(t5)
    s6, c6 = np.sin(t6), np.cos(t6)
    h = a * c2 + e * s2 - a
    k = -c * c6 + f * s6 + c
    columns = [
        [-s2 * c3, -c2, s2 * s3, h * s3, b * s2 * s3, h * c3 + b * c2],
        [s3, 0.0, c3, e * c3, b * c3 + a, -e * s3],
        [0.0, -1.0, 0.0, 0.0, 0.0, b],
        [0.0, 0.0, 1.0, 0.0, 0.0, 0.0],
        [c4, s4, 0.0, 0.0, 0.0, b],
        [
            s4 * s5,
            -c4 * s5,
            c5,
            (-b * c5 + c) * c4 + f * s4 * c5,
            (-b * c5 + c) * s4 - f * c4 * c5,
            -f * s5,
        ],
        [
            -s4 * c5 * s6 + c4 * c6,
            c4 * c5 * s6 + s4 * c6,
            s5 * s6,
            (k * s4 - b * c4 * s6) * s5,
            -(k * c4 + b * s4 * s6) * s5,
            k * c5 + b * c6,
        ],
    ]
    return np.array(columns).T


def dimensionless_jacobian(
    q: ArrayLike, length: float = CHARACTERISTIC_LENGTH, angular_first: bool = False
) -> np.ndarray:
    """The Jacobian with screws about the base origin and its linear rows divided by ``length``.

    Default length: the forearm length f. Rows ``[linear; angular]``, or the seed's
    ``[angular; linear]`` with ``angular_first=True``. All entries are then dimensionless, so
    singular values and minors can be compared across rows; their values depend on ``length``
    and on the reference point, their zeros (rank, null space, sign of a minor) do not.
    """
    j = jacobian(q, "base")
    j[:3] /= length
    return np.vstack([j[3:], j[:3]]) if angular_first else j


def singular_values(q: ArrayLike, length: float = CHARACTERISTIC_LENGTH) -> np.ndarray:
    """Singular values (descending) of :func:`dimensionless_jacobian`.

    Their ratios depend on ``length`` (default: the forearm length f) and on the reference point;
    the rank does not.
    """
    return np.linalg.svd(dimensionless_jacobian(q, length), compute_uv=False)


def singular_value_ratio(q: ArrayLike, length: float = CHARACTERISTIC_LENGTH) -> float:
    """Smallest over largest singular value of :func:`singular_values`: 0 at a singularity."""
    s = singular_values(q, length)
    return float(s[-1] / s[0])


def screw_derivatives(q: ArrayLike, length: float = CHARACTERISTIC_LENGTH) -> np.ndarray:
    """``D[k, i] = d S_i / d q_k`` (7, 7, 6) for the columns of :func:`dimensionless_jacobian`
    with ``angular_first=True``.

    Turning joint k moves the axes after it: ``d S_i/d q_k = [S_k, S_i]`` (the Lie bracket of the
    two twists, ``[w_k x w_i; w_k x v_i + v_k x w_i]``) for k < i, and 0 for k >= i.
    """
    s = dimensionless_jacobian(q, length, angular_first=True)
    w, v = s[:3].T, s[3:].T
    wk, vk, wi, vi = w[:, None], v[:, None], w[None, :], v[None, :]
    bracket = np.concatenate([cross3(wk, wi), cross3(wk, vi) + cross3(vk, wi)], axis=2)
    later = np.arange(7)[None, :] > np.arange(7)[:, None]
    return bracket * later[:, :, None]

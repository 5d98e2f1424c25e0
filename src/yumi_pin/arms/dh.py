"""Denavit-Hartenberg maths in the seed's convention (its Eq. 1), for any serial revolute arm.

``T_i = Tz(d_i) Rz(theta_i) Tx(a_i) Rx(alpha_i)`` with ``theta_i = q_i + theta_offset_i``: frame
F_i relative to F_{i-1}, so joint axis i is the z axis of F_{i-1}. Lengths in metres, angles in
radians. Pure numpy, independent of Pinocchio (which is checked against it, and it against
Pinocchio, to 1e-12 in every frame).

The chain of Eq. (2) is written once: :func:`frame_step` takes F_{i-1} to F_i on components (its
axes and origin as 3-tuples of floats, or of arrays over a stack of poses). :func:`dh_chain` walks
it over an (N, n) stack loop-free over the poses (one pose is a stack of one); the stacked
kinematics (:mod:`yumi_pin.kinematics.stacked`), the IK's Newton steps and the numpy screening
kernel run it, and the compiled screening kernel compiles the same function with numba.
"""

from __future__ import annotations

import math
from collections.abc import Sequence
from dataclasses import dataclass

import numpy as np
from numpy.typing import ArrayLike

from yumi_pin.tolerances import RIGHT_ANGLE_RTOL

__all__ = [
    "DHChain",
    "DHRow",
    "cos_sin",
    "dh_chain",
    "dh_frames",
    "dh_head",
    "dh_tail",
    "dh_tails",
    "dh_transform",
    "exact_cos_sin",
    "frame_step",
]


@dataclass(frozen=True)
class DHRow:
    """One row of a DH table (the seed's Table 1): frame F_i relative to F_{i-1}.

    ``theta_i = q_i + theta_offset``; ``d`` and ``a`` in metres, ``theta_offset`` and ``alpha`` in
    radians. ``joint`` is the row's joint number, 1-based.
    """

    joint: int
    theta_offset: float
    d: float
    a: float
    alpha: float


def exact_cos_sin(angle: float) -> tuple[float, float]:
    """cos and sin of ``angle``, exact (0, +-1) when the angle is a multiple of 90 degrees.

    DH twists and offsets are usually right angles; exact values keep a generated URDF free of
    1e-17 residues and identical on every platform.
    """
    quarter = angle / (math.pi / 2)
    k = round(quarter)
    if abs(quarter - k) < RIGHT_ANGLE_RTOL:
        return ((1.0, 0.0), (0.0, 1.0), (-1.0, 0.0), (0.0, -1.0))[k % 4]
    return math.cos(angle), math.sin(angle)


#: cos and sin of each quarter turn k (k mod 4).
_QUARTER_COS = np.array([1.0, 0.0, -1.0, 0.0])
_QUARTER_SIN = np.array([0.0, 1.0, 0.0, -1.0])


def cos_sin(angle: ArrayLike) -> tuple[np.ndarray, np.ndarray]:
    """:func:`exact_cos_sin` elementwise: cos and sin of an array of angles (rad), exact (0, +-1)
    at the multiples of 90 degrees."""
    angle = np.asarray(angle, dtype=float)
    c, s = np.cos(angle), np.sin(angle)
    quarter = angle / (math.pi / 2)
    k = np.round(quarter)
    exact = np.abs(quarter - k) < RIGHT_ANGLE_RTOL
    if exact.any():
        m = np.remainder(k[exact], 4).astype(int)
        c, s = np.array(c), np.array(s)  # 0-d results of a scalar become writeable arrays
        c[exact], s[exact] = _QUARTER_COS[m], _QUARTER_SIN[m]
    return c, s


def frame_step(x, y, z, o, ct, st, d, a, ca, sa):
    """One factor of Eq. (2): from the axes ``x``, ``y``, ``z`` and the origin ``o`` of F_{i-1}
    (arrays in the base frame: (N, 3), a row a pose, or (3, N), a row a component), ``ct``, ``st``
    (cos, sin theta_i, arrays that broadcast against them: (N, 1), or (N,)), ``d``, ``a`` (m) and
    ``ca``, ``sa`` (cos, sin alpha_i), the axes and origin of F_i and the origin ``j`` of joint
    frame i (``F_{i-1} Tz(d_i)``, on joint axis i, the z of F_{i-1}): ``(x_i, y_i, z_i, o_i, j)``.
    Whole-array arithmetic only, so numpy runs it over a stack of poses and numba compiles it as it
    is (the compiled screening kernel)."""
    j = o + d * z if d != 0.0 else o
    xi = x * ct + y * st
    yr = y * ct - x * st  # Rz(theta_i) y
    oi = j + a * xi if a != 0.0 else j
    if ca == 0.0:  # a right-angle twist (the rule on YuMi and the iiwa): the same values, fewer steps
        return xi, z * sa, -(yr * sa), oi, j
    return xi, yr * ca + z * sa, z * ca - yr * sa, oi, j


@dataclass(frozen=True)
class DHChain:
    """The DH frames F0..Fn of N poses: ``rot`` (N, n + 1, 3, 3) and ``pos`` (N, n + 1, 3) in the
    base frame F0, and ``joint_pos`` (N, n, 3), the origin of joint frame i (on axis i)."""

    rot: np.ndarray
    pos: np.ndarray
    joint_pos: np.ndarray


def dh_chain(q: np.ndarray, rows: Sequence[DHRow]) -> DHChain:
    """Eq. (2) for every pose of the stack ``q`` (N, n) (rad, not validated here): one pass over the
    joints of :func:`frame_step` on (N, 3) arrays, with :func:`cos_sin` of theta and alpha."""
    q = np.asarray(q, dtype=float)
    n_poses, n = q.shape
    ct, st = cos_sin(q + np.array([r.theta_offset for r in rows]))
    rot = np.empty((n_poses, n + 1, 3, 3))
    pos = np.empty((n_poses, n + 1, 3))
    joint_pos = np.empty((n_poses, n, 3))
    eye = np.broadcast_to(np.eye(3), (n_poses, 3, 3))
    x, y, z, o = eye[:, 0], eye[:, 1], eye[:, 2], np.zeros((n_poses, 3))
    rot[:, 0], pos[:, 0] = np.eye(3), 0.0
    for i, row in enumerate(rows):
        ca, sa = exact_cos_sin(row.alpha)
        x, y, z, o, joint_pos[:, i] = frame_step(
            x, y, z, o, ct[:, i, None], st[:, i, None], row.d, row.a, ca, sa
        )
        rot[:, i + 1, :, 0], rot[:, i + 1, :, 1], rot[:, i + 1, :, 2], pos[:, i + 1] = x, y, z, o
    return DHChain(rot, pos, joint_pos)


def dh_transform(row: DHRow, q: float) -> np.ndarray:
    """Homogeneous transform (4x4) of F_i in F_{i-1} (the seed's Eq. 3) for joint value ``q`` (rad)."""
    ct, st = exact_cos_sin(q + row.theta_offset)
    ca, sa = exact_cos_sin(row.alpha)
    return np.array(
        [
            [ct, -st * ca, st * sa, row.a * ct],
            [st, ct * ca, -ct * sa, row.a * st],
            [0.0, sa, ca, row.d],
            [0.0, 0.0, 0.0, 1.0],
        ]
    )


def dh_head(row: DHRow, q: float = 0.0) -> np.ndarray:
    """The joint part of Eq. (1), ``Tz(d_i) Rz(q + theta_offset_i)``: 4x4."""
    ct, st = exact_cos_sin(q + row.theta_offset)
    return np.array([[ct, -st, 0.0, 0.0], [st, ct, 0.0, 0.0], [0.0, 0.0, 1.0, row.d], [0.0, 0.0, 0.0, 1.0]])


def dh_tail(row: DHRow) -> np.ndarray:
    """The link part of Eq. (1), ``Tx(a_i) Rx(alpha_i)``: 4x4. ``dh_head @ dh_tail`` is Eq. (3)."""
    ca, sa = exact_cos_sin(row.alpha)
    return np.array([[1.0, 0.0, 0.0, row.a], [0.0, ca, -sa, 0.0], [0.0, sa, ca, 0.0], [0.0, 0.0, 0.0, 1.0]])


def dh_tails(rows: Sequence[DHRow]) -> np.ndarray:
    """``dh_tail`` of every row, stacked: (n, 4, 4), read-only."""
    out = np.array([dh_tail(r) for r in rows])
    out.flags.writeable = False
    return out


def dh_frames(q: ArrayLike, rows: Sequence[DHRow]) -> np.ndarray:
    """The DH frames F0..Fn in the base frame F0 (the seed's Eq. 2): (n + 1, 4, 4) for ``q`` (n,)
    (radians, not validated here), (N, n + 1, 4, 4) for an (N, n) stack (:func:`dh_chain`)."""
    q = np.asarray(q, dtype=float)
    c = dh_chain(np.atleast_2d(q), rows)
    out = np.zeros((*c.rot.shape[:2], 4, 4))
    out[..., :3, :3], out[..., :3, 3], out[..., 3, 3] = c.rot, c.pos, 1.0
    return out if q.ndim == 2 else out[0]

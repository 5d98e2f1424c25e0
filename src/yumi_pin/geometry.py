"""The single source of truth for the YuMi IRB 14050 arm geometry.

This module holds the seed paper's DH table (Table 1) filled in with the numeric dimensions of
the single-arm YuMi, the joint limits and speeds, and the mapping between the seed's joint numbers
and ABB's axis names. Nothing else in the package restates a dimension or a limit: everything is
derived from the objects defined here.

Conventions
-----------
- Units: metres and radians (rad/s for speeds).
- Joint numbering follows the seed: joints 1..7 consecutively along the chain. ABB numbers them
  differently (seed joint 3 is ABB axis 7, seed joints 4..7 are ABB axes 3..6); see
  :data:`SEED_TO_ABB_AXIS`.
- DH frames F0..F7 follow the seed's Eq. (1):
  ``T_i = Tz(d_i) Rz(theta_i) Tx(a_i) Rx(alpha_i)`` with ``theta_i = q_i + theta_offset_i``.
  F0 is the IRB 14050 base frame (axis 1 = base z), F7 is ABB's tool0 (flange) frame and the origin
  of F6 is the wrist centre point (WCP).
- The seed's zero position equals ABB's zero position.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np
from numpy.typing import ArrayLike

__all__ = [
    "ABB_AXIS_TO_SEED",
    "CHARACTERISTIC_LENGTH",
    "DH_TABLE",
    "DIMENSIONS",
    "EFFORT_PLACEHOLDER",
    "JOINTS",
    "JOINT_NAMES",
    "LOWER_LIMITS",
    "NQ",
    "SEED_TO_ABB_AXIS",
    "UPPER_LIMITS",
    "VELOCITY_LIMITS",
    "DHRow",
    "Dimensions",
    "Joint",
    "cross3",
    "dh_frames",
    "dh_head",
    "dh_tail",
    "dh_transform",
    "exact_cos_sin",
    "joint_name",
]


@dataclass(frozen=True)
class Dimensions:
    """The seven symbols of the seed's Table 1, in metres.

    ``a``, ``b``, ``c`` are the joint offsets (common normals), ``d`` the height of the shoulder
    above the base frame, ``e`` the upper arm, ``f`` the forearm and ``g`` the distance from the
    wrist centre point to the flange.
    """

    a: float
    b: float
    c: float
    d: float
    e: float
    f: float
    g: float


#: Dimensions of ABB's IRB 14050 (single-arm YuMi), checked against RobotStudio (yumi-facts.md §1).
DIMENSIONS = Dimensions(a=0.030, b=0.0405, c=0.027, d=0.306, e=0.2515, f=0.265, g=0.036)


@dataclass(frozen=True)
class DHRow:
    """One row of the seed's Table 1: frame F_i relative to F_{i-1}.

    ``theta_i = q_i + theta_offset``; lengths in metres, angles in radians.
    """

    joint: int
    theta_offset: float
    d: float
    a: float
    alpha: float


def _dh_table(k: Dimensions) -> tuple[DHRow, ...]:
    half_pi = math.pi / 2
    return (
        DHRow(1, 0.0, k.d, -k.a, -half_pi),
        DHRow(2, 0.0, 0.0, k.a, half_pi),
        DHRow(3, 0.0, k.e, k.b, -half_pi),
        DHRow(4, -half_pi, 0.0, k.b, -half_pi),
        DHRow(5, math.pi, k.f, k.c, -half_pi),
        DHRow(6, 0.0, 0.0, -k.c, half_pi),
        DHRow(7, 0.0, k.g, 0.0, 0.0),
    )


#: The seed's Table 1 with :data:`DIMENSIONS` substituted.
DH_TABLE: tuple[DHRow, ...] = _dh_table(DIMENSIONS)

NQ = len(DH_TABLE)

#: Seed joint number -> ABB axis number (the seed's Fig. 1 note).
SEED_TO_ABB_AXIS: dict[int, int] = {1: 1, 2: 2, 3: 7, 4: 3, 5: 4, 6: 5, 7: 6}
#: ABB axis number -> seed joint number.
ABB_AXIS_TO_SEED: dict[int, int] = {abb: seed for seed, abb in SEED_TO_ABB_AXIS.items()}


@dataclass(frozen=True)
class Joint:
    """A joint of the arm: seed number, ABB axis, URDF name, limits (rad) and speed (rad/s)."""

    number: int
    abb_axis: int
    name: str
    lower: float
    upper: float
    velocity: float


# (lower deg, upper deg, max speed deg/s) per seed joint, yumi-facts.md §2.
_LIMITS_DEG = {
    1: (-168.5, 168.5, 180.0),
    2: (-143.5, 43.5, 180.0),
    3: (-168.5, 168.5, 180.0),
    4: (-123.5, 80.0, 180.0),
    5: (-290.0, 290.0, 400.0),
    6: (-88.0, 138.0, 400.0),
    7: (-229.0, 229.0, 400.0),
}


def joint_name(number: int) -> str:
    """URDF name of seed joint ``number``: ``j<seed>_abb<axis>``, e.g. ``j3_abb7``."""
    return f"j{number}_abb{SEED_TO_ABB_AXIS[number]}"


#: The seven joints in the seed's order.
JOINTS: tuple[Joint, ...] = tuple(
    Joint(
        number=n,
        abb_axis=SEED_TO_ABB_AXIS[n],
        name=joint_name(n),
        lower=math.radians(lo),
        upper=math.radians(hi),
        velocity=math.radians(v),
    )
    for n, (lo, hi, v) in sorted(_LIMITS_DEG.items())
)

JOINT_NAMES: tuple[str, ...] = tuple(j.name for j in JOINTS)
LOWER_LIMITS = np.array([j.lower for j in JOINTS])
UPPER_LIMITS = np.array([j.upper for j in JOINTS])
VELOCITY_LIMITS = np.array([j.velocity for j in JOINTS])
for _arr in (LOWER_LIMITS, UPPER_LIMITS, VELOCITY_LIMITS):
    _arr.flags.writeable = False

#: Joint effort limit (N m) written to the URDF. ABB publishes no joint torques for the
#: IRB 14050; URDF requires the attribute, so this is a placeholder, not a specification.
EFFORT_PLACEHOLDER: float = 20.0

#: Length (m) that makes the linear rows of a Jacobian commensurate with its angular rows when a
#: singular-value ratio is reported: the forearm length f.
CHARACTERISTIC_LENGTH: float = DIMENSIONS.f


def exact_cos_sin(angle: float) -> tuple[float, float]:
    """cos and sin of ``angle``, exact (0, +-1) when the angle is a multiple of 90 degrees.

    The DH table's twists and offsets are right angles; exact values keep the generated URDF free
    of 1e-17 residues and identical on every platform.
    """
    quarter = angle / (math.pi / 2)
    k = round(quarter)
    if abs(quarter - k) < 1e-15:
        return ((1.0, 0.0), (0.0, 1.0), (-1.0, 0.0), (0.0, -1.0))[k % 4]
    return math.cos(angle), math.sin(angle)


def dh_transform(row: DHRow, q: float) -> np.ndarray:
    """Homogeneous transform of F_i in F_{i-1} (seed Eq. 3) for joint value ``q`` (rad)."""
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


def dh_frames(q: ArrayLike) -> np.ndarray:
    """The DH frames F0..F7 in the base frame, as an (8, 4, 4) array (seed Eq. 2).

    A plain product of Eq. (3) matrices, independent of Pinocchio: the reference the model is
    checked against. ``q`` is in radians and is not validated here.
    """
    out = np.empty((NQ + 1, 4, 4))
    out[0] = np.eye(4)
    for i, row in enumerate(DH_TABLE):
        out[i + 1] = out[i] @ dh_transform(row, float(q[i]))
    return out


def cross3(a: ArrayLike, b: ArrayLike) -> np.ndarray:
    """``numpy.cross`` for arrays whose last axis has length 3 (broadcast), without its overhead.

    numpy's version costs ~20 us a call even for two 3-vectors; the arm angle and the screw
    derivatives take many per pose.
    """
    a, b = np.asarray(a), np.asarray(b)
    if a.ndim == 1 and b.ndim == 1:  # the common case: two vectors, as plain float arithmetic
        (a0, a1, a2), (b0, b1, b2) = a.tolist(), b.tolist()
        return np.array([a1 * b2 - a2 * b1, a2 * b0 - a0 * b2, a0 * b1 - a1 * b0])
    a0, a1, a2 = a[..., 0], a[..., 1], a[..., 2]
    b0, b1, b2 = b[..., 0], b[..., 1], b[..., 2]
    return np.stack([a1 * b2 - a2 * b1, a2 * b0 - a0 * b2, a0 * b1 - a1 * b0], axis=-1)

"""Rotations and vector products (pure numpy, apart from Pinocchio's RPY conversion)."""

from __future__ import annotations

import numpy as np
import pinocchio as pin
from numpy.typing import ArrayLike

from yumi_pin.tolerances import GIMBAL_TOL
from yumi_pin.validation import rotation as validated_rotation

__all__ = ["cross3", "matrix_to_quaternion", "matrix_to_rpy"]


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


def matrix_to_rpy(rotation: ArrayLike) -> np.ndarray:
    """Roll, pitch, yaw (rad) with ``rotation = Rz(yaw) Ry(pitch) Rx(roll)``, as RobotStudio shows them.

    Pinocchio's ``rpy.matrixToRpy``, except at pitch = +-90 deg (where only yaw -+ roll is defined)
    roll is set to 0, as RobotStudio reports tool0 at the zero position: (0, 90, 0) deg.
    """
    r, p, y = pin.rpy.matrixToRpy(validated_rotation(rotation))
    if abs(abs(p) - np.pi / 2) < GIMBAL_TOL:
        y = y - r if p > 0 else y + r
        y, r = float(np.arctan2(np.sin(y), np.cos(y))), 0.0
    return np.array([r, p, y], dtype=float)


def matrix_to_quaternion(rotation: ArrayLike) -> np.ndarray:
    """The unit quaternion ``(w, x, y, z)`` of a rotation matrix, with ``w >= 0`` (RobotStudio's order)."""
    x, y, z, w = pin.Quaternion(validated_rotation(rotation)).coeffs()
    wxyz = np.array([w, x, y, z])
    return -wxyz if w < 0 else wxyz

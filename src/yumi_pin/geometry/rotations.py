"""Rotations and vector products (pure numpy, apart from Pinocchio's RPY conversion)."""

from __future__ import annotations

import math

import numpy as np
import pinocchio as pin
from numpy.typing import ArrayLike

from yumi_pin.errors import InputError
from yumi_pin.tolerances import GIMBAL_TOL
from yumi_pin.validation import rotation as validated_rotation

__all__ = [
    "QUATERNION_NORM_TOL",
    "cross3",
    "matrix_to_quaternion",
    "matrix_to_rpy",
    "pose_matrix",
    "rpy_to_matrix",
    "unit_quaternion",
]

#: How far from 1 a quaternion's norm may be (RAPID prints its components to a few digits).
QUATERNION_NORM_TOL: float = 1e-3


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


def unit_quaternion(wxyz: ArrayLike, tol: float = QUATERNION_NORM_TOL) -> np.ndarray:
    """``(w, x, y, z)`` made unit; :class:`yumi_pin.errors.InputError` where four finite numbers are
    not given or their norm is not 1 within ``tol``."""
    q = np.asarray(wxyz, dtype=float).reshape(-1)
    if q.size != 4 or not np.all(np.isfinite(q)):
        raise InputError(f"a quaternion is four finite numbers w x y z, got {np.asarray(wxyz).tolist()!r}")
    norm = math.hypot(*q)  # no overflow for huge components
    if not abs(norm - 1.0) <= tol:
        raise InputError(f"quaternion norm {norm:.6g} is not 1 (within {tol:g})")
    return q / norm


def rpy_to_matrix(rpy: ArrayLike) -> np.ndarray:
    """``Rz(yaw) Ry(pitch) Rx(roll)`` of roll, pitch, yaw (rad), RobotStudio's convention (3x3)."""
    r, p, y = (float(v) for v in np.asarray(rpy, dtype=float).reshape(3))
    return np.array(pin.rpy.rpyToMatrix(r, p, y))


def pose_matrix(
    position: ArrayLike, *, rpy: ArrayLike | None = None, quaternion: ArrayLike | None = None
) -> np.ndarray:
    """A 4x4 pose from a position (3, metres) and an orientation: roll, pitch, yaw (rad,
    :func:`rpy_to_matrix`) or a quaternion ``(w, x, y, z)`` (:func:`unit_quaternion`), one of them."""
    if (rpy is None) == (quaternion is None):
        raise InputError("give the orientation as rpy or as a quaternion, one of them")
    out = np.eye(4)
    out[:3, 3] = np.asarray(position, dtype=float).reshape(3)
    if rpy is not None:
        out[:3, :3] = rpy_to_matrix(rpy)
    else:
        out[:3, :3] = pin.Quaternion(*unit_quaternion(quaternion)).toRotationMatrix()
    return out

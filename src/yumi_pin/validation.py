"""Checks of what callers pass in, shared by the API and the command line: one validator per kind
of input (joint vectors and stacks, directions, tolerances and lengths, step sizes). Each returns
the value in the form the code uses, or raises ``ValueError`` naming the input and what is wrong.
(File paths: :mod:`yumi_pin.files`.)"""

from __future__ import annotations

import math

import numpy as np
from numpy.typing import ArrayLike

from yumi_pin.errors import InputError
from yumi_pin.tolerances import MAX_TOL, TOL

__all__ = [
    "MAX_JOINT",
    "at_least",
    "bounded_joints",
    "callback",
    "direction",
    "finite",
    "is_finite_number",
    "joint_stack",
    "joint_vector",
    "non_negative",
    "positive",
    "real_array",
    "relative",
    "rotation",
    "tolerance",
    "whole",
]

#: The largest joint value taken, in radians (5.7e7 deg). Beyond it a float's spacing exceeds
#: 1e-10 rad, so sums like ``q + 2 pi`` lose digits, and ``np.degrees`` of 1e308 is infinite.
#: Nothing real is there; a caller with such values wraps them first (``np.mod(q + pi, 2 pi) - pi``).
MAX_JOINT: float = 1e6

#: dtype kinds that hold real numbers: signed and unsigned integers and floats. Bools, complex,
#: timedelta/datetime, strings, bytes, objects and structured records are refused:
#: ``np.asarray(..., dtype=float)`` would take "1.5", drop an imaginary part or count seconds.
_REAL_KINDS = "iuf"
_KIND_NAMES = {
    "b": "booleans",
    "c": "complex numbers",
    "m": "time differences",
    "M": "dates",
    "U": "strings",
    "S": "bytes",
    "O": "Python objects",
    "V": "structured records",
}


def real_array(value: object, name: str, what: str = "real numbers (radians)") -> np.ndarray:
    """``value`` as a float array of real numbers; ``ValueError`` saying ``name must be what`` and
    naming the dtype for anything else (a ragged list, complex, bool, object, string, timedelta or
    datetime values)."""
    if value is None:
        raise InputError(f"{name} must be {what}, got None")
    if isinstance(value, str | bytes):
        raise InputError(f"{name} must be {what}, got the text {_shown(value)}")
    try:
        arr = np.asarray(value)
    except (TypeError, ValueError):  # a ragged nesting
        raise InputError(f"{name} must be an array of numbers, not a ragged list ({what})") from None
    if arr.dtype.kind not in _REAL_KINDS:
        kind = _KIND_NAMES.get(arr.dtype.kind, "values")
        raise InputError(f"{name} must be {what}, got {kind} (dtype {arr.dtype})")
    return arr.astype(float)


def bounded_joints(arr: np.ndarray, where) -> None:
    """``ValueError`` for the first joint value (finite ones) beyond :data:`MAX_JOINT`; ``where(index)``
    names it."""
    big = np.abs(arr) > MAX_JOINT
    if big.any():
        ix = tuple(int(i) for i in np.argwhere(big)[0])
        raise InputError(
            f"a pose must be joint values within +-{MAX_JOINT:g} rad (beyond, a float no longer resolves "
            f"an angle to 1e-10 rad: wrap them into [-pi, pi)), got {where(ix)}={float(arr[ix])}"
        )


def joint_vector(q: ArrayLike, nq: int) -> np.ndarray:
    """``q`` as a float array of ``nq`` joint values (radians): real (not complex, bool, object or
    timedelta), finite, at most :data:`MAX_JOINT` in size; ``ValueError`` saying what is wrong."""
    arr = real_array(q, "a pose", f"{nq} numbers (real joint values in radians)")
    if arr.shape != (nq,):
        got = f"{arr.size} values" if arr.ndim == 1 else f"an array of shape {arr.shape}"
        raise InputError(f"a pose must be {nq} joint values (q1..q{nq}), got {got}")
    bad = ~np.isfinite(arr)
    if bad.any():
        which = ", ".join(f"q{i + 1}={arr[i]}" for i in np.flatnonzero(bad))
        raise InputError(f"a pose must be {nq} finite numbers, got {which}")
    bounded_joints(arr, lambda ix: f"q{ix[0] + 1}")
    return arr


def joint_stack(q: ArrayLike, nq: int) -> np.ndarray:
    """``q`` as an (N, nq) float array of joint values (radians), each checked as :func:`joint_vector`
    checks one pose; the error names the first bad row (0-based) and joint."""
    arr = real_array(q, "a stack of poses", f"an (N, {nq}) array of numbers (real joint values in radians)")
    if arr.ndim != 2 or arr.shape[1] != nq:
        raise InputError(
            f"a stack of poses must be an (N, {nq}) array (one row q1..q{nq} per pose), got shape {arr.shape}"
        )
    bad = ~np.isfinite(arr)
    if bad.any():
        row, col = np.argwhere(bad)[0]
        raise InputError(
            f"pose {row} (0-based) is not finite: q{col + 1}={arr[row, col]} "
            f"({int(bad.any(axis=1).sum())} such rows)"
        )
    bounded_joints(arr, lambda ix: f"pose {ix[0]} (0-based): q{ix[1] + 1}")
    return arr


def direction(value: ArrayLike, name: str = "a direction") -> np.ndarray:
    """``value`` (3 finite numbers, not all zero, any length) as a unit 3-vector. It is scaled by its
    largest component before it is normalised, so lengths from 1e-300 to 1e300 give the same unit
    vector (squaring first would underflow to 0 or overflow to inf)."""
    v = real_array(value, name, "3 real numbers")
    if v.shape != (3,) or not np.all(np.isfinite(v)):
        raise InputError(f"{name} must be 3 finite numbers, got {_shown(value)}")
    scale = float(np.max(np.abs(v)))
    if scale == 0.0:
        raise InputError(f"{name} must not be the zero vector")
    v = v / scale
    return v / np.linalg.norm(v)


def _shown(value: object) -> str:
    text = repr(value)
    return text if len(text) <= 80 else text[:77] + "..."


def _number(value: object) -> float:
    """``value`` as a float, NaN for what is not a real number (a bool, a string or a complex number
    counts as not)."""
    if isinstance(value, bool | str | bytes | complex | np.bool_ | np.complexfloating):
        return math.nan
    if isinstance(value, np.ndarray) and value.ndim > 0:
        return math.nan
    try:
        return float(value)  # type: ignore[arg-type]
    except (TypeError, ValueError, OverflowError):
        return math.nan


def is_finite_number(value: object) -> bool:
    """Whether ``value`` is a finite real number (not a bool, a string, a complex number, or an int
    too large for a float)."""
    return math.isfinite(_number(value))


def finite(value: object, name: str, unit: str) -> float:
    """``value`` as a finite float; ``ValueError`` naming ``name`` (and its ``unit``) otherwise."""
    number = _number(value)
    if not math.isfinite(number):
        raise InputError(f"{name} must be a finite number of {unit}, got {_shown(value)}")
    return number


def non_negative(value: object, name: str, unit: str) -> float:
    """``value`` as a finite float >= 0; ``ValueError`` naming ``name`` (and its ``unit``) otherwise."""
    number = _number(value)
    if not (math.isfinite(number) and number >= 0):
        raise InputError(f"{name} must be a non-negative number of {unit}, got {_shown(value)}")
    return number + 0.0  # -0 is 0


def positive(value: object, name: str, unit: str) -> float:
    """``value`` as a finite float > 0; ``ValueError`` naming ``name`` (and its ``unit``) otherwise."""
    number = _number(value)
    if not (math.isfinite(number) and number > 0):
        raise InputError(f"{name} must be a positive number of {unit}, got {_shown(value)}")
    return number


def at_least(value: object, floor: float, name: str, unit: str) -> float:
    """``value`` as a finite float >= ``floor`` (a step size below which a routine could not finish
    in bounded time); ``ValueError`` naming ``name``, ``unit`` and the floor otherwise."""
    number = _number(value)
    if not (math.isfinite(number) and number >= floor):
        raise InputError(f"{name} must be a finite number of at least {floor:g} {unit}, got {_shown(value)}")
    return number


def relative(value: object, name: str = "rtol") -> float:
    """``value`` as a relative tolerance: a finite float from 0 up to (not including) 1, a fraction
    of the largest singular value or of a length; ``ValueError`` naming ``name`` otherwise."""
    number = _number(value)
    if not (math.isfinite(number) and 0 <= number < 1):
        raise InputError(f"{name} must be a relative tolerance from 0 up to 1, got {_shown(value)}")
    return number


def callback(value: object, name: str = "progress"):
    """``value``: None, or something to call (a progress callback); ``ValueError`` naming ``name``."""
    if value is not None and not callable(value):
        raise InputError(f"{name} must be None or a function to call, got {_shown(value)}")
    return value


def rotation(value: object, name: str = "rotation") -> np.ndarray:
    """``value`` as a 3x3 float rotation matrix (orthonormal within 1e-6, determinant +1);
    ``ValueError`` naming ``name`` and what is wrong otherwise."""
    r = real_array(value, name, "a 3x3 matrix of real numbers")
    if r.shape != (3, 3) or not np.all(np.isfinite(r)):
        raise InputError(f"{name} must be a finite 3x3 matrix, got shape {r.shape}")
    if not (np.allclose(r.T @ r, np.eye(3), atol=1e-6) and np.linalg.det(r) > 0):
        raise InputError(f"{name} is not a rotation matrix (orthonormal within 1e-6, determinant +1)")
    return r


def whole(value: object, name: str, low: int, high: int) -> int:
    """``value`` as an int from ``low`` to ``high`` (a Python or numpy integer, not a bool or a float
    with a fraction); ``ValueError`` naming ``name`` and the range otherwise."""
    if isinstance(value, bool | np.bool_) or not isinstance(value, int | np.integer):
        if not (isinstance(value, float) and value.is_integer()):
            raise InputError(f"{name} must be a whole number from {low} to {high}, got {_shown(value)}")
    number = int(value)
    if not low <= number <= high:
        raise InputError(f"{name} must be a whole number from {low} to {high}, got {_shown(value)}")
    return number


def tolerance(tol: float | None = None, tol_deg: float | None = None) -> float:
    """The classification tolerance (rad) from ``tol`` (rad) or ``tol_deg`` (deg); default :data:`TOL`."""
    if tol is not None and tol_deg is not None:
        raise InputError("give tol (radians) or tol_deg (degrees), not both")
    if tol_deg is not None:
        value = math.radians(non_negative(tol_deg, "tol_deg", "degrees"))
    else:
        value = TOL if tol is None else non_negative(tol, "tol", "radians")
    if value > MAX_TOL:
        given = f"tol_deg={tol_deg!r}" if tol_deg is not None else f"tol={tol!r}"
        raise InputError(f"the tolerance must be at most {MAX_TOL:.6g} rad (180 deg), got {given}")
    return value

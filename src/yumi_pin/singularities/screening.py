"""Screening: which of many poses could be singular, at millions of poses a second, never missing one.

:func:`screen` flags every pose that :func:`yumi_pin.classify` would call singular at the same
tolerance, and few others (:mod:`yumi_pin.singularities.bounds` derives why it never misses;
``docs/batch.md`` gives the false-positive rates). :func:`clearance` gives, per pose, a distance
within which no singular pose lies. Joint values in radians, (N, n) or a single pose (n,).
"""

from __future__ import annotations

import math

import numpy as np
from numpy.typing import ArrayLike

from yumi_pin.arms import Arm, resolve
from yumi_pin.errors import InputError, MissingExtraError
from yumi_pin.kinematics.stacked import joint_stack
from yumi_pin.singularities import kernels
from yumi_pin.singularities.bounds import screen_bound
from yumi_pin.validation import non_negative, tolerance

__all__ = [
    "CHUNK",
    "COMPILED_MIN",
    "ENGINES",
    "REFINE_BELOW",
    "clearance",
    "engine_of",
    "pose_stack",
    "screen",
]

#: Poses per chunk: numpy's temporaries stay in cache at 1e4 (about 5 MB of them); the compiled
#: kernel keeps no temporaries, so it takes bigger chunks (:func:`_chunk`).
CHUNK: int = 10_000
#: ``"auto"`` (numba when installed and the stack is large, else numpy), ``"numba"``, ``"numpy"``.
ENGINES: tuple[str, ...] = ("auto", "numba", "numpy")
#: The fewest poses for which ``"auto"`` takes the compiled kernel: loading it (numba's import and
#: its disk cache, about 1 s here; the first process ever also compiles, about 6 s) costs more than
#: the numpy kernel (about 150,000 poses a second) saves on fewer. A function of the stack's size
#: alone, not of what the process has loaded: the two kernels decide alike, but their clearances
#: differ in the last bits, and a Dask worker must choose as this process does.
COMPILED_MIN: int = 150_000


#: :func:`clearance` also solves the second screening test (:mod:`yumi_pin.singularities.bounds`, item 5)
#: where the first certifies less than this (rad): there it certifies about ten times more.
REFINE_BELOW: float = math.radians(1.0)


def engine_of(engine: str, poses: int | None = None) -> str:
    """The engine that ``engine`` means here for a stack of ``poses`` poses (None: a large one):
    ``"numba"`` or ``"numpy"``; ``ValueError`` for an unknown name, ``ImportError`` for ``"numba"``
    without numba. ``"auto"`` is numba when it is installed and the stack is large enough to pay for
    loading it, ``poses >= COMPILED_MIN``."""
    if engine not in ENGINES:
        raise InputError(f"unknown engine {engine!r}; use one of {', '.join(ENGINES)}")
    if engine == "auto":
        large = poses is None or poses >= COMPILED_MIN
        return "numba" if large and kernels.have_numba() else "numpy"
    if engine == "numba" and not kernels.have_numba():
        raise MissingExtraError("the numba engine", "numba", "fast")
    return engine


def pose_stack(q: ArrayLike, arm: Arm) -> tuple[np.ndarray, bool]:
    """``q`` as an (N, n) stack (:func:`yumi_pin.kinematics.stacked.joint_stack`); whether it was one pose."""
    try:
        single = np.ndim(q) == 1
    except ValueError:  # ragged: joint_stack says what is wrong
        single = False
    return joint_stack(np.asarray(q, dtype=float)[None, :] if single else q, arm), single


def _chunk(chunk: int | None, engine: str) -> int:
    if chunk is None:
        return 1_000_000 if engine == "numba" else CHUNK
    if isinstance(chunk, bool) or not isinstance(chunk, int | np.integer) or chunk < 1:
        raise InputError(f"chunk must be a positive whole number of poses, got {chunk!r}")
    return int(chunk)


def screen(
    q: ArrayLike,
    *,
    tol: float | None = None,
    tol_deg: float | None = None,
    arm: Arm | None = None,
    chunk: int | None = None,
    engine: str = "auto",
    refine: bool = True,
) -> np.ndarray:
    """Which poses could be singular within ``tol``: True for every pose :func:`yumi_pin.classify`
    calls singular at that tolerance (and for a few more), False only where no rank-deficient pose
    lies within ``tol`` (the bound of :mod:`yumi_pin.singularities.bounds`).

    Args:
        q: an (N, n) stack of poses (rad), or one pose (n,).
        tol, tol_deg: the tolerance (rad, or degrees), as for :func:`yumi_pin.classify`
            (default 0.3 deg).
        arm: the arm (default YuMi); any arm of six joints or more.
        chunk: poses per kernel call (default: 1e4 for numpy, 1e6 for numba); results do not
            depend on it.
        engine: ``"auto"``, ``"numba"`` or ``"numpy"`` (the same decisions; numba is faster).
        refine: the second test (:mod:`yumi_pin.singularities.bounds`, item 5) on the poses the
            first flags: about 20 times fewer false positives (0.2% of uniform poses at 0.3 deg,
            not 5%), at about 25 us for each pose the first test flags (numpy); False screens
            several times faster where a false positive costs little.

    Returns:
        An (N,) bool array, or a bool for one pose.
    """
    arm = resolve(arm)
    if arm.nq < 6:
        raise InputError(f"screening needs six joints or more; the arm {arm.name!r} has {arm.nq}")
    t = tolerance(tol, tol_deg)
    if not isinstance(refine, bool | np.bool_):
        raise InputError(f"refine must be True or False, got {refine!r}")
    refine = bool(refine)
    engine_of(engine, 0)  # an unknown name is refused before the poses are read
    stack, single = pose_stack(q, arm)
    which = engine_of(engine, len(stack))
    size = _chunk(chunk, which)
    bound = screen_bound(arm)
    kernel = kernels.numba_flags if which == "numba" else kernels.numpy_flags
    out = np.empty(len(stack), dtype=bool)
    for start in range(0, len(stack), size):
        out[start : start + size] = kernel(stack[start : start + size], bound, t, refine)
    return bool(out[0]) if single else out


def clearance(
    q: ArrayLike,
    *,
    arm: Arm | None = None,
    chunk: int | None = None,
    engine: str = "auto",
    refine_below: float = REFINE_BELOW,
) -> np.ndarray:
    """A distance (rad, joint-space norm) within which no rank-deficient pose lies, per pose.

    The positive root of the screening bound (:meth:`yumi_pin.singularities.bounds.ScreenBound.clearance`),
    and the larger root of the second test (:mod:`yumi_pin.singularities.bounds`, item 5) where the first
    is below ``refine_below`` (rad; default :data:`REFINE_BELOW`, 1 deg; it costs about 25 us a
    pose): a certified lower bound of the distance to the nearest singular pose (``classify``'s
    ``singular_distance`` is never smaller), cheap enough for every sample of a trajectory. Where
    ``refine_below`` is above a tolerance, a pose :func:`screen` clears at that tolerance has a
    clearance above it. Returns an (N,) array, or a float for one pose.
    """
    arm = resolve(arm)
    if arm.nq < 6:
        raise InputError(f"screening needs six joints or more; the arm {arm.name!r} has {arm.nq}")
    engine_of(engine, 0)
    refine_below = non_negative(refine_below, "refine_below", "radians")
    stack, single = pose_stack(q, arm)
    which = engine_of(engine, len(stack))
    size = _chunk(chunk, which)
    bound = screen_bound(arm)
    measures = kernels.numba_measures if which == "numba" else kernels.numpy_measures
    out = np.empty(len(stack))
    for start in range(0, len(stack), size):
        sigma, lip = measures(stack[start : start + size], bound)
        out[start : start + size] = bound.clearance(sigma, lip)
    near = np.flatnonzero(out < refine_below)  # the second test's root, where it can matter
    for start in range(0, near.size, CHUNK):
        part = near[start : start + CHUNK]
        out[part] = np.maximum(out[part], kernels.numpy_refined_clearance(stack[part], bound))
    return float(out[0]) if single else out

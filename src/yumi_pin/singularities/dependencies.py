"""The rank and the circuits of a screw system, scale-free (the seed's Section 3).

A *circuit* is a minimal linearly dependent subset of the joint screws. The decisions are made on
balanced screws (moments divided by their largest norm, each column normalised), so metres and
millimetres give the same answer. Screws are 6 x n arrays ``[angular; linear]`` (the seed's order).
"""

from __future__ import annotations

import itertools

import numpy as np
from numpy.typing import ArrayLike

from yumi_pin.tolerances import RANK_RTOL
from yumi_pin.validation import real_array, relative

__all__ = ["RANK_RTOL", "balanced_screws", "circuits", "screw_rank"]


def balanced_screws(screws: ArrayLike) -> np.ndarray:
    """Joint screws ``[angular; linear]`` (6 x n) made unit-free: the linear rows divided by the largest
    column moment, then each column normalised. Their dependencies are those of ``screws``."""
    s = real_array(screws, "screws", "real numbers [angular; linear]")
    if s.ndim != 2 or s.shape[0] != 6 or s.shape[1] == 0:
        raise ValueError(f"screws must be a 6 x n array [angular; linear], got shape {s.shape}")
    if not np.all(np.isfinite(s)):
        column = int(np.argwhere(~np.isfinite(s))[0][1])
        raise ValueError(f"screws must be finite numbers; screw {column + 1} is {s[:, column].tolist()}")
    top = float(np.max(np.abs(s)))
    axis = 1.0  # the axes' length: 1 for joint screws
    if top == 0.0 or not 1e-150 < top < 1e150:
        # Scale first, so the norms below neither underflow to 0 nor overflow (1e-300 or 1e300
        # screws); ordinary screws skip it, so their digits are what they always were.
        s /= top if top > 0 else 1.0
        axis = float(np.max(np.linalg.norm(s[:3], axis=0))) or 1.0
    length = float(np.max(np.linalg.norm(s[3:], axis=0)))
    if length > 0:
        s[3:] /= length if axis == 1.0 else length / axis
    norms = np.linalg.norm(s, axis=0)
    if np.any(norms == 0):
        raise ValueError(f"screw {int(np.flatnonzero(norms == 0)[0]) + 1} is the zero screw: it has no axis")
    return s / norms


def screw_rank(screws: ArrayLike, rtol: float = RANK_RTOL) -> int:
    """The rank of the screw system, scale-free (:func:`balanced_screws`)."""
    rtol = relative(rtol)
    sv = np.linalg.svd(balanced_screws(screws), compute_uv=False)
    return int(np.sum(sv > rtol * sv[0]))


def circuits(screws: ArrayLike, rtol: float = RANK_RTOL) -> list[tuple[int, ...]]:
    """The circuits of the screw system: minimal linearly dependent subsets, as 1-based column numbers,
    smallest first. Meaningful at exactly singular poses (at a printed, rounded pose they vanish)."""
    rtol = relative(rtol)
    s = balanced_screws(screws)
    found: list[tuple[int, ...]] = []
    for size in range(2, s.shape[1] + 1):
        for subset in itertools.combinations(range(s.shape[1]), size):
            if any(set(c) <= set(subset) for c in found):
                continue  # contains a smaller circuit, so it is not minimal
            sv = np.linalg.svd(s[:, subset], compute_uv=False)
            if size > 6 or sv[-1] < rtol * max(sv[0], 1.0):
                found.append(subset)
    return [tuple(i + 1 for i in c) for c in found]

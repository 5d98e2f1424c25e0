"""The rank and the circuits of a screw system, scale-free (the seed's Section 3).

A *circuit* is a minimal linearly dependent subset of the joint screws. The decisions are made on
balanced screws (moments divided by their largest norm, each column normalised), so metres and
millimetres give the same answer. Screws are 6 x n arrays ``[angular; linear]`` (the seed's order).
"""

from __future__ import annotations

import itertools

import numpy as np
from numpy.typing import ArrayLike

from yumi_pin.errors import InputError
from yumi_pin.tolerances import RANK_RTOL
from yumi_pin.validation import real_array, relative

__all__ = [
    "RANK_RTOL",
    "balanced_screws",
    "circuits",
    "screw_rank",
    "stacked_balanced",
    "stacked_circuits",
    "stacked_rank",
]


def balanced_screws(screws: ArrayLike) -> np.ndarray:
    """Joint screws ``[angular; linear]`` (6 x n) made unit-free: the linear rows divided by the largest
    column moment, then each column normalised. Their dependencies are those of ``screws``."""
    s = real_array(screws, "screws", "real numbers [angular; linear]")
    if s.ndim != 2 or s.shape[0] != 6 or s.shape[1] == 0:
        raise InputError(f"screws must be a 6 x n array [angular; linear], got shape {s.shape}")
    if not np.all(np.isfinite(s)):
        column = int(np.argwhere(~np.isfinite(s))[0][1])
        raise InputError(f"screws must be finite numbers; screw {column + 1} is {s[:, column].tolist()}")
    top = float(np.max(np.abs(s)))
    if top == 0.0 or not 1e-150 < top < 1e150:
        # Scale first, so the norms below neither underflow to 0 nor overflow (1e-300 or 1e300
        # screws): the longest axis made 1; ordinary screws skip it, so their digits are what
        # they always were.
        s /= top if top > 0 else 1.0
        s /= float(np.max(np.linalg.norm(s[:3], axis=0))) or 1.0
    norms = np.linalg.norm(s, axis=0)
    if np.any(norms == 0):
        raise InputError(f"screw {int(np.flatnonzero(norms == 0)[0]) + 1} is the zero screw: it has no axis")
    return stacked_balanced(s[None])[0]


def stacked_balanced(s: np.ndarray) -> np.ndarray:
    """:func:`balanced_screws` of a stack of joint screws (B, 6, n), unchecked: the linear rows
    divided by each system's largest column moment, then every column normalised."""
    out = np.array(s, dtype=float)
    length = np.max(np.linalg.norm(out[:, 3:], axis=1), axis=1)
    out[length > 0, 3:] /= length[length > 0, None, None]
    return out / np.linalg.norm(out, axis=1, keepdims=True)


def stacked_rank(balanced: np.ndarray, rtol: float = RANK_RTOL) -> np.ndarray:
    """:func:`screw_rank` of a stack of balanced screw systems (B, 6, n): (B,) ints."""
    sv = np.linalg.svd(balanced, compute_uv=False)
    return np.sum(sv > rtol * sv[:, :1], axis=1)


def stacked_circuits(balanced: np.ndarray, rtol: float = RANK_RTOL) -> list[list[tuple[int, ...]]]:
    """:func:`circuits` of a stack of balanced screw systems (B, 6, n): per system, its circuits as
    1-based column tuples, smallest first. A subset is tested with an SVD only where the determinant
    of its Gram matrix does not already prove its smallest singular value far above the cutoff
    (``sigma_min >= sqrt(det G) / k^((k-1)/2)`` for k unit columns)."""
    b, _, n = balanced.shape
    gram, cols = balanced.transpose(0, 2, 1) @ balanced, balanced.transpose(0, 2, 1)
    subsets: list[tuple[int, ...]] = []
    found = np.zeros((b, 0), dtype=bool)
    for size in range(2, n + 1):
        subs = np.array(list(itertools.combinations(range(n), size)))
        inside = np.array([[set(t) <= set(u) for u in subs] for t in subsets], dtype=int)
        free = (found.astype(int) @ inside.reshape(-1, len(subs))) == 0  # no smaller circuit inside
        if size <= 6:  # more than six screws are always dependent
            det = np.linalg.det(gram[:, subs[:, :, None], subs[:, None, :]])
            proved = np.sqrt(np.maximum(det, 0.0)) / size ** ((size - 1) / 2) > max(1e-5, 2 * rtol * size)
            bi, ji = np.nonzero(free & ~proved)
            dep = np.zeros_like(free)
            if bi.size:
                svs = np.linalg.svd(cols[bi[:, None], subs[ji]], compute_uv=False)
                dep[bi, ji] = svs[:, -1] < rtol * np.maximum(svs[:, 0], 1.0)
            free &= dep
        subsets += [tuple(t) for t in subs]
        found = np.concatenate([found, free], axis=1)
    names = [tuple(int(i) + 1 for i in t) for t in subsets]
    return [[names[j] for j in np.flatnonzero(row)] for row in found]


def screw_rank(screws: ArrayLike, rtol: float = RANK_RTOL) -> int:
    """The rank of the screw system, scale-free (:func:`balanced_screws`)."""
    return int(stacked_rank(balanced_screws(screws)[None], relative(rtol))[0])


def circuits(screws: ArrayLike, rtol: float = RANK_RTOL) -> list[tuple[int, ...]]:
    """The circuits of the screw system: minimal linearly dependent subsets, as 1-based column numbers,
    smallest first. Meaningful at exactly singular poses (at a printed, rounded pose they vanish)."""
    return stacked_circuits(balanced_screws(screws)[None], relative(rtol))[0]

"""The screening kernels: the measure and the Lipschitz factor of :mod:`yumi_pin.singularities.bounds`.

For each pose (radians, (N, n)), in closed form and with no Python loop over poses:

- the screws ``S~`` about p with ``q1 = 0`` (the DH chain of the seed's Eq. 2, joint by joint);
- ``G = S~ S~^T`` (6x6) and its Cholesky factor ``G = L L^T``, ``H = G^-1 = L^-T L^-1``;
- ``sigma_lb = tr(H^8)^(-1/16)``, a lower bound of the smallest singular value ``sigma`` of ``S~``
  (``tr H^8 = sum 1 / sigma_i^16 >= 1 / sigma^16``, and at most 6 times that), and the cheaper
  ``tr(H)^(-1/2) <= sigma_lb``;
- the brackets ``[S_k, S_i]`` and their Gram matrix C over the moving joints k (m x m, m = n - 2):
  ``L_ub = tr(C^8)^(1/16) >= L`` (the largest singular value of the map ``delta -> dS~``), and the
  cheaper ``sqrt(tr C) >= L_ub``.

A pose is flagged when ``sigma_lb^2 <= threshold(L_ub)^2 + ROUNDING_ALLOWANCE tr G`` (the
allowance covers the rounding of the smallest eigenvalue of G through its formation and
factorisation, a few n u |G|; it matters only for tolerances near 0). The cheap pair decides
first (it can only clear a pose the exact pair also clears), the exact pair decides the rest; the
compiled kernel tries the arm's global Lipschitz bound (``ScreenBound.lip_global``) before even
the brackets, which again clears only poses the cheap pair clears. Where the Cholesky
factorisation meets a non-positive pivot (G singular to rounding) ``sigma_lb`` is 0. Two
implementations: numpy (elementwise over a chunk of poses) and, when numba is installed, a compiled
one (:func:`numba_flags`) that computes the same quantities in the same order pose by pose.
"""

from __future__ import annotations

import importlib
import math

import numpy as np

from yumi_pin.arms.dh import cos_sin, frame_step
from yumi_pin.geometry import cross3
from yumi_pin.singularities.bounds import ScreenBound
from yumi_pin.tolerances import DISTANCE_FLOOR, ROUNDING_ALLOWANCE, SVD_ALLOWANCE

__all__ = [
    "have_numba",
    "numba_flags",
    "numba_measures",
    "numpy_flags",
    "numpy_measures",
    "numpy_refine",
    "numpy_refined_clearance",
]


def _screws(q: np.ndarray, b: ScreenBound) -> tuple[np.ndarray, np.ndarray]:
    """Angular (N, n, 3) and dimensionless linear (N, n, 3) parts of S~ (q1 taken as 0): the DH
    chain's :func:`yumi_pin.arms.dh.frame_step`, with moments about the bound's point."""
    n_poses, n = q.shape
    theta = q + b.dh[:, 0]
    theta[:, 0] = b.dh[0, 0]  # q1 = 0: the measure does not depend on it
    ct, st = cos_sin(theta)
    eye = np.broadcast_to(np.eye(3), (n_poses, 3, 3))
    x, y, z, o = eye[:, 0], eye[:, 1], eye[:, 2], np.zeros((n_poses, 3))
    w = np.empty((n_poses, n, 3))
    v = np.empty((n_poses, n, 3))
    for i in range(n):
        _, d, a, ca, sa = b.dh[i]
        w[:, i] = z  # joint axis i: the z of F_(i-1)
        x, y, z, o, j = frame_step(x, y, z, o, ct[:, i, None], st[:, i, None], d, a, ca, sa)
        v[:, i] = cross3((j - b.point) / b.length, w[:, i])
    return w, v


def _inverse_cholesky(g: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """L^-1 (N, 6, 6) of ``g = L L^T`` and whether every pivot was positive, elementwise."""
    n_poses = g.shape[0]
    low = np.zeros_like(g)
    ok = np.ones(n_poses, dtype=bool)
    for j in range(6):
        pivot = g[:, j, j] - np.sum(low[:, j, :j] ** 2, axis=1)
        ok &= pivot > 0
        ljj = np.sqrt(np.where(pivot > 0, pivot, 1.0))
        low[:, j, j] = ljj
        for i in range(j + 1, 6):
            low[:, i, j] = (g[:, i, j] - np.sum(low[:, i, :j] * low[:, j, :j], axis=1)) / ljj
    inv = np.zeros_like(g)
    for i in range(6):
        inv[:, i, i] = 1.0 / low[:, i, i]
        for j in range(i):
            inv[:, i, j] = -np.sum(low[:, i, j:i] * inv[:, j:i, j], axis=1) / low[:, i, i]
    return inv, ok


def _brackets(w: np.ndarray, v: np.ndarray) -> np.ndarray:
    """``[S_k, S_i]`` for the moving joints k (1 .. n-2, 0-based) and i > k: (N, n - 2, n, 6)."""
    n_poses, n = w.shape[:2]
    out = np.zeros((n_poses, n - 2, n, 6))
    for k in range(1, n - 1):
        wk, vk = w[:, k : k + 1], v[:, k : k + 1]
        wi, vi = w[:, k + 1 :], v[:, k + 1 :]
        out[:, k - 1, k + 1 :, :3] = cross3(wk, wi)
        out[:, k - 1, k + 1 :, 3:] = cross3(wk, vi) + cross3(vk, wi)
    return out


def _parts(q: np.ndarray, b: ScreenBound):
    w, v = _screws(q, b)
    s = np.concatenate([w, v], axis=2)  # (N, n, 6): one screw per row
    g = np.einsum("nia,nib->nab", s, s)
    inv, ok = _inverse_cholesky(g)
    brackets = _brackets(w, v)
    flat = brackets.reshape(len(q), brackets.shape[1], -1)
    c = np.einsum("nka,nla->nkl", flat, flat)
    return inv, ok, c, np.trace(g, axis1=1, axis2=2)


def _flagged(sigma: np.ndarray, lip: np.ndarray, slack: np.ndarray, b: ScreenBound, tol: float) -> np.ndarray:
    thr = b.threshold(lip, tol)
    return sigma * sigma <= thr * thr + slack


def _exact(inv: np.ndarray, ok: np.ndarray, c: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    with np.errstate(over="ignore", invalid="ignore", divide="ignore"):
        h = np.swapaxes(inv, 1, 2) @ inv
        h2 = h @ h
        h4 = h2 @ h2
        tr8 = np.sum(h4 * h4, axis=(1, 2))
        sigma = np.where(ok & np.isfinite(tr8), tr8 ** (-1.0 / 16.0), 0.0)
    c2 = c @ c
    c4 = c2 @ c2
    lip = np.sum(c4 * c4, axis=(1, 2)) ** (1.0 / 16.0)
    return sigma, lip


def numpy_measures(q: np.ndarray, b: ScreenBound) -> tuple[np.ndarray, np.ndarray]:
    """``(sigma_lb, L_ub)`` of every pose of ``q`` ((N, n), rad): (N,) each (module docstring)."""
    inv, ok, c, _ = _parts(q, b)
    return _exact(inv, ok, c)


def _bracket(a: np.ndarray, b: np.ndarray) -> np.ndarray:
    """The Lie bracket of twists a, b (..., 6) ``[angular; linear]``."""
    wa, va, wb, vb = a[..., :3], a[..., 3:], b[..., :3], b[..., 3:]
    return np.concatenate([cross3(wa, wb), cross3(wa, vb) + cross3(va, wb)], axis=-1)


def _refine_parts(q: np.ndarray, b: ScreenBound) -> tuple[np.ndarray, ...]:
    """What the second test (:mod:`yumi_pin.singularities.bounds`, item 5) reads at the poses q (K, n):
    sigma_5, sigma_6, ``|P B|_F``, ``L_ub``, ``M_q`` and the SVD allowance, (K,) each."""
    w, v = _screws(q, b)
    s = np.concatenate([w, v], axis=2)  # (K, n, 6): S~ with one screw a row
    u, sv, vt = np.linalg.svd(s)
    n = s.shape[1]
    br = _brackets(w, v)  # (K, m, n, 6): dS~/dq_k for the moving joints k
    flat = br.reshape(len(q), br.shape[1], -1)
    c = np.einsum("nka,nla->nkl", flat, flat)
    c2 = c @ c
    c4 = c2 @ c2
    lip = np.sum(c4 * c4, axis=(1, 2)) ** (1.0 / 16.0)  # L_ub
    bv = np.einsum("nkia,na->nik", br, vt[:, 5])  # B = [dS~/dq_k v_6]_k, (K, n, m)
    pb = np.einsum("nip,nik->npk", u[:, :, 5:], bv)  # P B, (K, n - 5, m)
    rate = np.sqrt(np.sum(pb * pb, axis=(1, 2)))  # |P B|_F >= |P B|_2
    second = np.zeros(len(q))  # M_q^2: the nested brackets, each ordered pair (a, b) of moving joints
    for a in range(1, n - 1):
        for bb in range(a, n - 1):
            nested = _bracket(s[:, a, None], br[:, bb - 1, bb + 1 :])
            second += (1 if a == bb else 2) * np.sum(nested * nested, axis=(1, 2))
    slack = SVD_ALLOWANCE * np.sqrt(np.sum(s * s, axis=(1, 2)))
    return sv[:, 4], sv[:, 5], rate, lip, np.sqrt(second), slack


def _refine_clears(parts: tuple[np.ndarray, ...], b: ScreenBound, t: np.ndarray | float) -> np.ndarray:
    """Whether the second test proves no rank-deficient pose within ``t`` (rad) of each pose."""
    s5, s6, rate, lip, mq, slack = parts
    rem = 0.5 * t * t * mq + t**3 * b.m3 / 6.0
    e1 = (t * rate + rem) * (1 + 1e-12) + slack  # the factor: the rounding of the bounds themselves
    e2 = (t * lip + rem) * (1 + 1e-12) + slack
    with np.errstate(invalid="ignore", divide="ignore"):
        c0 = (b.eps + e2) / s5  # inf where sigma_5 = 0 (rank 4 or less): not cleared
        return (c0 < 1) & ((s6 - e1) * np.sqrt(np.maximum(1 - c0 * c0, 0.0)) - e2 * c0 > b.eps)


def numpy_refine(q: np.ndarray, b: ScreenBound, tol: float) -> np.ndarray:
    """The second test of :mod:`yumi_pin.singularities.bounds` (item 5) for the poses of ``q`` ((K, n), rad):
    (K,) bool, True where a rank-deficient pose could still lie within ``tol`` (rad)."""
    if not len(q):
        return np.zeros(0, dtype=bool)
    return ~_refine_clears(_refine_parts(q, b), b, tol + DISTANCE_FLOOR)


def numpy_refined_clearance(q: np.ndarray, b: ScreenBound) -> np.ndarray:
    """The largest distance (rad) the second test certifies free of rank-deficient poses, per pose of
    ``q`` ((K, n), rad): bisection (the test only gets harder as the distance grows), to 1e-12 rad
    below the exact root, so it stays a lower bound."""
    if not len(q):
        return np.zeros(0)
    parts = _refine_parts(q, b)
    lo = np.zeros(len(q))
    hi = np.full(len(q), math.pi)
    ok = _refine_clears(parts, b, hi)
    lo[ok] = math.pi  # clear even at pi (the escape's cap): no need to look further
    for _ in range(60):
        mid = 0.5 * (lo + hi)
        good = _refine_clears(parts, b, mid)
        lo, hi = np.where(good & ~ok, mid, lo), np.where(good | ok, hi, mid)
        if np.all(hi - lo < 1e-12):
            break
    return lo


def numpy_flags(q: np.ndarray, b: ScreenBound, tol: float, refine: bool = True) -> np.ndarray:
    """The screening decision of every pose of ``q`` ((N, n), rad) at ``tol`` (rad): (N,) bool; with
    ``refine``, the second test on what the first flags."""
    inv, ok, c, trace = _parts(q, b)
    slack = ROUNDING_ALLOWANCE * trace
    with np.errstate(divide="ignore"):
        cheap_sigma = np.where(ok, 1.0 / np.sqrt(np.sum(inv * inv, axis=(1, 2))), 0.0)
    cheap_lip = np.sqrt(np.trace(c, axis1=1, axis2=2))
    flags = _flagged(cheap_sigma, cheap_lip, slack, b, tol)
    idx = np.flatnonzero(flags)
    if idx.size:
        sigma, lip = _exact(inv[idx], ok[idx], c[idx])
        flags[idx] = _flagged(sigma, lip, slack[idx], b, tol)
    if refine:
        idx = np.flatnonzero(flags)
        flags[idx] = numpy_refine(q[idx], b, tol)
    return flags


def have_numba() -> bool:
    """Whether numba can be imported (the ``fast`` extra)."""
    try:
        import numba  # noqa: F401
    except ImportError:
        return False
    return True


def _compiled_run(*args):
    """The compiled kernel (:func:`yumi_pin.singularities.compiled.run`) called with ``args``.

    A first compile interrupted (Ctrl-C in a notebook, a timeout) can leave numba's dispatchers of
    the kernel's functions half built, so that every later call raises ``RuntimeError: no compiled
    object yet``; the module is then loaded afresh (new dispatchers, the half-built ones dropped)
    and the call compiles again."""
    from yumi_pin.singularities import compiled  # numba is optional: imported only for the numba engine

    try:
        return compiled.run(*args)
    except RuntimeError as exc:
        if "no compiled object yet" not in str(exc):
            raise
        return importlib.reload(compiled).run(*args)


def numba_flags(q: np.ndarray, b: ScreenBound, tol: float, refine: bool = True) -> np.ndarray:
    """:func:`numpy_flags`, compiled with numba (a thread per core; the second test in numpy);
    ImportError without numba."""
    q = np.ascontiguousarray(q, dtype=float)
    t = tol + DISTANCE_FLOOR
    flags = _compiled_run(
        q, b.dh, b.point, b.length, b.eps, b.m2, b.lip_global, t, ROUNDING_ALLOWANCE, False
    )[0]
    if refine:
        idx = np.flatnonzero(flags)
        flags[idx] = numpy_refine(q[idx], b, tol)
    return flags


def numba_measures(q: np.ndarray, b: ScreenBound) -> tuple[np.ndarray, np.ndarray]:
    """:func:`numpy_measures`, compiled."""
    q = np.ascontiguousarray(q, dtype=float)
    _, sig, lip = _compiled_run(q, b.dh, b.point, b.length, b.eps, b.m2, b.lip_global, 0.0, 0.0, True)
    return sig, lip

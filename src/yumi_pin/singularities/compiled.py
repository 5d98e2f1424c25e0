"""The compiled screening kernel (numba, the ``fast`` extra): the measure and flag of
:mod:`yumi_pin.singularities.kernels`, a thread per core.

The screws come from the package's one DH chain, :func:`yumi_pin.arms.dh.frame_step`, compiled as it
is and run across a sub-block of :data:`SUB` poses at once (the numpy kernel runs the same function
over its whole chunk: the two have the same screws, to the last bit); the rest of the test runs pose
by pose.

Module-level functions that take all their data as arguments, so numba's disk cache
(``cache=True``) serves every later process: the first process compiles (about 5 s) and saves,
the others load. Import this module only where numba is installed.
"""

from __future__ import annotations

import math

import numba
import numpy as np

from yumi_pin.arms.dh import exact_cos_sin, frame_step

__all__ = ["SUB", "run", "screws"]


#: The DH chain's step (:func:`yumi_pin.arms.dh.frame_step`) and exact cos/sin, compiled as they are:
#: the one chain, run across the poses of a sub-block (arrays (B, 3)), so the loops vectorise.
_step = numba.njit(cache=True, error_model="numpy")(frame_step)
_cos_sin = numba.njit(cache=True, error_model="numpy")(exact_cos_sin)
#: Poses whose screws are computed together.
SUB: int = 256


@numba.njit(cache=True, error_model="numpy")
def screws(q, lo, hi, dh, point, length, sc):
    """S~ (q1 taken as 0) of the poses ``lo``..``hi`` of ``q`` into ``sc`` ((hi - lo, n, 6), one screw a
    row: angular, then linear about ``point`` divided by ``length``), as the numpy kernel has them.
    The frames are (3, B) arrays here, a row per component, so each step's loops run along the poses."""
    m, n = hi - lo, q.shape[1]
    ct, st = np.empty(m), np.empty(m)
    axes = np.zeros((3, 3, m))  # the axes of F0, a row per component
    for k in range(3):
        axes[k, k] = 1.0
    x, y, z, o = axes[0], axes[1], axes[2], np.zeros((3, m))
    for i in range(n):
        for p in range(m):
            ct[p], st[p] = _cos_sin(dh[i, 0] + (0.0 if i == 0 else q[lo + p, i]))
        w = z  # joint axis i: the z of F_(i-1)
        x, y, z, o, j = _step(x, y, z, o, ct, st, dh[i, 1], dh[i, 2], dh[i, 3], dh[i, 4])
        for p in range(m):
            r0 = (j[0, p] - point[0]) / length
            r1 = (j[1, p] - point[1]) / length
            r2 = (j[2, p] - point[2]) / length
            w0, w1, w2 = w[0, p], w[1, p], w[2, p]
            sc[p, i, 0], sc[p, i, 1], sc[p, i, 2] = w0, w1, w2
            sc[p, i, 3] = r1 * w2 - r2 * w1
            sc[p, i, 4] = r2 * w0 - r0 * w2
            sc[p, i, 5] = r0 * w1 - r1 * w0


@numba.njit(cache=True, error_model="numpy")
def _inverse_cholesky(sc, g, low, rec, inv):
    """G = S~^T S~ (6 x 6) of the screws ``sc`` (n, 6), its Cholesky factor L and L^-1 into ``low``
    and ``inv`` (``rec``: 1 / L_jj); returns (every pivot positive, tr G)."""
    n = sc.shape[0]
    trace = 0.0
    for a_ in range(6):
        for b_ in range(a_ + 1):
            acc = 0.0
            for i in range(n):
                acc += sc[i, a_] * sc[i, b_]
            g[a_, b_] = acc
        trace += g[a_, a_]
    ok = True
    for j in range(6):  # Cholesky, G = L L^T; ``rec`` holds 1 / L_jj (one division a pivot)
        acc = 0.0
        for k in range(j):
            acc += low[j, k] * low[j, k]
        pivot = g[j, j] - acc
        if not pivot > 0:
            ok = False
            pivot = 1.0
        ljj = math.sqrt(pivot)
        low[j, j] = ljj
        r = 1.0 / ljj
        rec[j] = r
        for i in range(j + 1, 6):
            acc = 0.0
            for k in range(j):
                acc += low[i, k] * low[j, k]
            low[i, j] = (g[i, j] - acc) * r
    for i in range(6):  # L^-1, lower triangular
        inv[i, i] = rec[i]
        for j in range(i):
            acc = 0.0
            for k in range(j, i):
                acc += low[i, k] * inv[k, j]
            inv[i, j] = -acc * rec[i]
        for j in range(i + 1, 6):
            inv[i, j] = 0.0
    return ok, trace


@numba.njit(cache=True, error_model="numpy")
def _brackets(sc, br):
    """``[S_k, S_i]`` of the moving joints k and i > k into ``br`` ((n - 2, n, 6)); returns tr C, the
    sum of their squared norms."""
    n = sc.shape[0]
    tr = 0.0  # tr C: the squared norms of the brackets
    for k in range(1, n - 1):
        w0, w1, w2 = sc[k, 0], sc[k, 1], sc[k, 2]
        u0, u1, u2 = sc[k, 3], sc[k, 4], sc[k, 5]
        for i in range(k + 1, n):
            a0, a1, a2 = sc[i, 0], sc[i, 1], sc[i, 2]
            b0, b1, b2 = sc[i, 3], sc[i, 4], sc[i, 5]
            e0 = w1 * a2 - w2 * a1
            e1 = w2 * a0 - w0 * a2
            e2 = w0 * a1 - w1 * a0
            e3 = w1 * b2 - w2 * b1 + u1 * a2 - u2 * a1
            e4 = w2 * b0 - w0 * b2 + u2 * a0 - u0 * a2
            e5 = w0 * b1 - w1 * b0 + u0 * a1 - u1 * a0
            br[k - 1, i, 0], br[k - 1, i, 1], br[k - 1, i, 2] = e0, e1, e2
            br[k - 1, i, 3], br[k - 1, i, 4], br[k - 1, i, 5] = e3, e4, e5
            tr += e0 * e0 + e1 * e1 + e2 * e2 + e3 * e3 + e4 * e4 + e5 * e5
    return tr


@numba.njit(cache=True, error_model="numpy")
def _exact(inv, ok, br, c):
    """The exact measures: sigma_lb (from tr (L^-T L^-1)^8) and L_ub (from tr C^8)."""
    m, n = br.shape[0], br.shape[1]
    h = inv.T @ inv
    h2 = h @ h
    h4 = h2 @ h2
    tr8 = 0.0
    for i in range(6):
        for j in range(6):
            tr8 += h4[i, j] * h4[i, j]
    sigma = tr8 ** (-1.0 / 16.0) if (ok and math.isfinite(tr8)) else 0.0
    for k in range(m):  # C = the Gram matrix of the brackets (only i > k, l are non-zero)
        for l_ in range(k + 1):
            acc = 0.0
            for i in range(k + 2, n):
                for j in range(6):
                    acc += br[k, i, j] * br[l_, i, j]
            c[k, l_] = acc
            c[l_, k] = acc
    c2 = c @ c
    c4 = c2 @ c2
    acc = 0.0
    for k in range(m):
        for l_ in range(m):
            acc += c4[k, l_] * c4[k, l_]
    lip = acc ** (1.0 / 16.0)
    return sigma, lip


@numba.njit(cache=True, error_model="numpy")
def pose(sc, eps, m2, lip_global, t, allow, out, exact_only, g, low, rec, inv, br, c):
    """One pose from its screws ``sc`` (n, 6): fills out[0] (sigma_lb) and out[1] (L_ub), returns the
    flag (scratch arrays given). The cheap tests first: sigma from tr G^-1, with the arm's global
    Lipschitz bound (no brackets needed: it clears only poses the per-pose one clears too, since
    sqrt(tr C) <= lip_global), then with sqrt(tr C); the exact measures only where both flag."""
    ok, trace = _inverse_cholesky(sc, g, low, rec, inv)
    slack = allow * trace
    cheap_sigma = 0.0
    if not exact_only:
        acc = 0.0
        for i in range(6):
            for j in range(i + 1):
                acc += inv[i, j] * inv[i, j]
        cheap_sigma = 1.0 / math.sqrt(acc) if ok else 0.0
        cheap_t = eps + t * lip_global + 0.5 * t * t * m2
        if cheap_sigma * cheap_sigma > cheap_t * cheap_t + slack:
            out[0] = cheap_sigma
            out[1] = lip_global
            return False
    tr = _brackets(sc, br)
    if not exact_only:
        cheap_t = eps + t * math.sqrt(tr) + 0.5 * t * t * m2
        if cheap_sigma * cheap_sigma > cheap_t * cheap_t + slack:
            out[0] = cheap_sigma
            out[1] = math.sqrt(tr)
            return False
    sigma, lip = _exact(inv, ok, br, c)
    out[0] = sigma
    out[1] = lip
    thr = eps + t * lip + 0.5 * t * t * m2
    return sigma * sigma <= thr * thr + slack


@numba.njit(cache=True, error_model="numpy")
def block(q, lo, hi, dh, point, length, eps, m2, lip_global, t, allow, exact_only, flags, sig, lip):
    n = q.shape[1]
    scb = np.empty((SUB, n, 6))
    g = np.empty((6, 6))
    low = np.zeros((6, 6))
    rec = np.empty(6)
    inv = np.empty((6, 6))
    br = np.zeros((n - 2, n, 6))
    c = np.empty((n - 2, n - 2))
    out = np.empty(2)
    for start in range(lo, hi, SUB):
        end = min(hi, start + SUB)
        screws(q, start, end, dh, point, length, scb)
        for p in range(start, end):
            flags[p] = pose(
                scb[p - start], eps, m2, lip_global, t, allow, out, exact_only, g, low, rec, inv, br, c
            )
            sig[p] = out[0]
            lip[p] = out[1]


@numba.njit(parallel=True, cache=True, error_model="numpy")
def run(q, dh, point, length, eps, m2, lip_global, t, allow, exact_only):
    n_poses = q.shape[0]
    flags = np.empty(n_poses, dtype=np.bool_)
    sig = np.empty(n_poses)
    lip = np.empty(n_poses)
    size = 4096
    n_blocks = (n_poses + size - 1) // size
    for b in numba.prange(n_blocks):
        block(
            q,
            b * size,
            min(n_poses, (b + 1) * size),
            dh,
            point,
            length,
            eps,
            m2,
            lip_global,
            t,
            allow,
            exact_only,
            flags,
            sig,
            lip,
        )
    return flags, sig, lip

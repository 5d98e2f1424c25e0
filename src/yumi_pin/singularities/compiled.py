"""The compiled screening kernel (numba, the ``fast`` extra): the measure and flag of
:mod:`yumi_pin.singularities.kernels`, pose by pose, a thread per core.

Module-level functions that take all their data as arguments, so numba's disk cache
(``cache=True``) serves every later process: the first process compiles (about 5 s) and saves,
the others load. Import this module only where numba is installed.
"""

from __future__ import annotations

import math

import numba
import numpy as np

__all__ = ["run"]


@numba.njit(cache=True, error_model="numpy")
def pose(q, dh, point, length, eps, m2, lip_global, t, allow, out, exact_only, sc, g, low, rec, inv, br, c):
    """One pose: fills out[0] (sigma_lb) and out[1] (L_ub), returns the flag (scratch arrays given)."""
    n = q.shape[0]
    rx0, rx1, rx2 = 1.0, 0.0, 0.0
    ry0, ry1, ry2 = 0.0, 1.0, 0.0
    rz0, rz1, rz2 = 0.0, 0.0, 1.0
    o0, o1, o2 = 0.0, 0.0, 0.0
    inv_length = 1.0 / length
    for i in range(n):
        d, a, ca, sa = dh[i, 1], dh[i, 2], dh[i, 3], dh[i, 4]
        j0, j1, j2 = o0 + d * rz0, o1 + d * rz1, o2 + d * rz2  # the origin of joint frame i
        r0 = (j0 - point[0]) * inv_length
        r1 = (j1 - point[1]) * inv_length
        r2 = (j2 - point[2]) * inv_length
        sc[i, 0], sc[i, 1], sc[i, 2] = rz0, rz1, rz2
        sc[i, 3] = r1 * rz2 - r2 * rz1
        sc[i, 4] = r2 * rz0 - r0 * rz2
        sc[i, 5] = r0 * rz1 - r1 * rz0
        if i == n - 1:  # the last joint turns no screw: its frame is not needed
            break
        theta = dh[i, 0] + (0.0 if i == 0 else q[i])
        ct, st = math.cos(theta), math.sin(theta)
        x0, x1, x2 = rx0 * ct + ry0 * st, rx1 * ct + ry1 * st, rx2 * ct + ry2 * st
        y0, y1, y2 = ry0 * ct - rx0 * st, ry1 * ct - rx1 * st, ry2 * ct - rx2 * st
        o0, o1, o2 = j0 + a * x0, j1 + a * x1, j2 + a * x2
        rx0, rx1, rx2 = x0, x1, x2
        ry0, ry1, ry2, rz0, rz1, rz2 = (
            y0 * ca + rz0 * sa,
            y1 * ca + rz1 * sa,
            y2 * ca + rz2 * sa,
            rz0 * ca - y0 * sa,
            rz1 * ca - y1 * sa,
            rz2 * ca - y2 * sa,
        )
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
    slack = allow * trace
    cheap_sigma = 0.0
    if not exact_only:
        acc = 0.0
        for i in range(6):
            for j in range(i + 1):
                acc += inv[i, j] * inv[i, j]
        cheap_sigma = 1.0 / math.sqrt(acc) if ok else 0.0
        # first with the arm's global Lipschitz bound (no brackets needed): it clears only poses
        # the per-pose one clears too, since sqrt(tr C) <= lip_global
        cheap_t = eps + t * lip_global + 0.5 * t * t * m2
        if cheap_sigma * cheap_sigma > cheap_t * cheap_t + slack:
            out[0] = cheap_sigma
            out[1] = lip_global
            return False
    m = n - 2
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
    if not exact_only:
        cheap_t = eps + t * math.sqrt(tr) + 0.5 * t * t * m2
        if cheap_sigma * cheap_sigma > cheap_t * cheap_t + slack:
            out[0] = cheap_sigma
            out[1] = math.sqrt(tr)
            return False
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
    out[0] = sigma
    out[1] = lip
    thr = eps + t * lip + 0.5 * t * t * m2
    return sigma * sigma <= thr * thr + slack


@numba.njit(cache=True, error_model="numpy")
def block(q, lo, hi, dh, point, length, eps, m2, lip_global, t, allow, exact_only, flags, sig, lip):
    n = q.shape[1]
    sc = np.empty((n, 6))
    g = np.empty((6, 6))
    low = np.zeros((6, 6))
    rec = np.empty(6)
    inv = np.empty((6, 6))
    br = np.zeros((n - 2, n, 6))
    c = np.empty((n - 2, n - 2))
    out = np.empty(2)
    for p in range(lo, hi):
        flags[p] = pose(
            q[p],
            dh,
            point,
            length,
            eps,
            m2,
            lip_global,
            t,
            allow,
            out,
            exact_only,
            sc,
            g,
            low,
            rec,
            inv,
            br,
            c,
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

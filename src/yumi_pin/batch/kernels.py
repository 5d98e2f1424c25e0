"""The screening kernels: the measure and the Lipschitz factor of :mod:`yumi_pin.batch.bounds`, per pose.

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

import math
from functools import cache

import numpy as np

from yumi_pin.batch.bounds import ScreenBound
from yumi_pin.tolerances import DISTANCE_FLOOR, ROUNDING_ALLOWANCE

__all__ = ["have_numba", "numba_flags", "numpy_flags", "numpy_measures"]


def _screws(q: np.ndarray, b: ScreenBound) -> tuple[np.ndarray, np.ndarray]:
    """Angular (N, n, 3) and dimensionless linear (N, n, 3) parts of S~ (q1 taken as 0)."""
    n_poses, n = q.shape
    rx = np.zeros((n_poses, 3))
    ry = np.zeros((n_poses, 3))
    rz = np.zeros((n_poses, 3))
    rx[:, 0] = ry[:, 1] = rz[:, 2] = 1.0
    o = np.zeros((n_poses, 3))
    w = np.empty((n_poses, n, 3))
    v = np.empty((n_poses, n, 3))
    for i in range(n):
        off, d, a, ca, sa = b.dh[i]
        theta = off + (0.0 if i == 0 else q[:, i])
        ct, st = np.cos(theta), np.sin(theta)
        ct, st = np.broadcast_to(ct, (n_poses,))[:, None], np.broadcast_to(st, (n_poses,))[:, None]
        x = rx * ct + ry * st
        y = ry * ct - rx * st
        jp = o + d * rz
        w[:, i] = rz
        r = (jp - b.point) / b.length
        v[:, i] = np.cross(r, rz)
        o = jp + a * x
        rx, ry, rz = x, y * ca + rz * sa, rz * ca - y * sa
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
        out[:, k - 1, k + 1 :, :3] = np.cross(wk, wi)
        out[:, k - 1, k + 1 :, 3:] = np.cross(wk, vi) + np.cross(vk, wi)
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


def numpy_flags(q: np.ndarray, b: ScreenBound, tol: float) -> np.ndarray:
    """The screening decision of every pose of ``q`` ((N, n), rad) at ``tol`` (rad): (N,) bool."""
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
    return flags


def have_numba() -> bool:
    """Whether numba can be imported (the ``fast`` extra)."""
    try:
        import numba  # noqa: F401
    except ImportError:
        return False
    return True


@cache
def _compiled():
    import numba

    @numba.njit(cache=True, error_model="numpy")
    def pose(
        q, dh, point, length, eps, m2, lip_global, t, allow, out, exact_only, sc, g, low, rec, inv, br, c
    ):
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

    def flags(q, dh, point, length, eps, m2, lip_global, t, allow):
        return run(q, dh, point, length, eps, m2, lip_global, t, allow, False)[0]

    def measures(q, dh, point, length, eps, m2, lip_global):
        _, sig, lip = run(q, dh, point, length, eps, m2, lip_global, 0.0, 0.0, True)
        return sig, lip

    return flags, measures


def numba_flags(q: np.ndarray, b: ScreenBound, tol: float) -> np.ndarray:
    """:func:`numpy_flags`, compiled with numba (a thread per core); ImportError without numba."""
    flags, _ = _compiled()
    q = np.ascontiguousarray(q, dtype=float)
    return flags(
        q, b.dh, b.point, b.length, b.eps, b.m2, b.lip_global, tol + DISTANCE_FLOOR, ROUNDING_ALLOWANCE
    )


def numba_measures(q: np.ndarray, b: ScreenBound) -> tuple[np.ndarray, np.ndarray]:
    """:func:`numpy_measures`, compiled."""
    _, measures = _compiled()
    return measures(np.ascontiguousarray(q, dtype=float), b.dh, b.point, b.length, b.eps, b.m2, b.lip_global)

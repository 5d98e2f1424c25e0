""":func:`yumi_pin.classify` for many poses at once, with the same results: :func:`verdicts`.

The steps are classify's (see :mod:`yumi_pin.singularities.classification`): the same projections
(:func:`yumi_pin.singularities.projection.project`, Newton steps with the same caps, damping and
stopping rules, each step ``lstsq`` of the linearised equations, by SVD with the same cutoff), the
same equations, starting values, retries and choice. Each kind of solve runs for every pose that
needs it at once, as arrays over the poses (rows), with a mask of the rows still iterating.

Two shortcuts leave the results unchanged: a solve is skipped where its answer provably lies beyond
the tolerance (:func:`_reach`), which classify would discard, and a pair of cases whose circuits
nest is not solved, since the circuits found at a pose never contain both. A pose found regular is
solved again with classify's own code (its far solve converges linearly, so its last steps are
decided to rounding). Joint values and distances in radians; screws ``[angular; linear / length]``.
"""

from __future__ import annotations

import functools
import itertools
import math
from concurrent.futures import ThreadPoolExecutor

import numpy as np

import yumi_pin.tolerances as tl
from yumi_pin.arms import Arm, resolve
from yumi_pin.batch.verdicts import Verdict, reference_verdicts
from yumi_pin.geometry import cross3
from yumi_pin.kinematics.stacked import joint_stack, stacked_screws
from yumi_pin.singularities import nearest_singular
from yumi_pin.singularities.projection import joint_distance
from yumi_pin.validation import non_negative

__all__ = ["nearest_singular_rows", "verdicts"]

#: A solve is skipped when its answer is provably this much (rad) beyond the tolerance.
_REACH_MARGIN = 1e-6
#: Stacks of this many linear solves or more are split over two threads (numpy releases the GIL).
_THREADED = 256
Sets = tuple[tuple[int, ...], ...]


def _screws(x: np.ndarray, arm: Arm) -> np.ndarray:
    """:func:`yumi_pin.kinematics.stacked.stacked_screws` of x (B, n): (B, 6, n)."""
    return stacked_screws(x, arm=arm)


def _brackets(s: np.ndarray) -> np.ndarray:
    """:func:`yumi_pin.kinematics.state.brackets` of stacked screws (B, 6, n): (B, n, n, 6)."""
    w, v = s[:, :3].transpose(0, 2, 1), s[:, 3:].transpose(0, 2, 1)
    wk, vk, wi, vi = w[:, :, None], v[:, :, None], w[:, None, :], v[:, None, :]
    out = np.concatenate([cross3(wk, wi), cross3(wk, vi) + cross3(vk, wi)], axis=3)
    later = np.arange(s.shape[2])[None, :] > np.arange(s.shape[2])[:, None]
    return out * later[None, :, :, None]


def _pinv_solve(a: np.ndarray, rhs: np.ndarray) -> tuple[np.ndarray, np.ndarray]:  # see _lstsq
    u, s, vt = np.linalg.svd(a, full_matrices=False)
    keep = s > tl.PROJECTION_RCOND * s[:, :1]
    inv = np.where(keep, 1.0 / np.where(keep, s, 1.0), 0.0)
    return np.einsum("bji,bj->bi", vt, inv * np.einsum("bji,bj->bi", u, rhs)), s


def _lstsq(a: np.ndarray, rhs: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """``np.linalg.lstsq(a, rhs, rcond=PROJECTION_RCOND)`` for a stack of a (B, r, c), rhs (B, r): the
    solutions (B, c) and the singular values (B, min(r, c)), by SVD, on two threads for large stacks
    (numpy's SVD releases the GIL)."""
    if len(a) < _THREADED:
        return _pinv_solve(a, rhs)
    parts = list(_pool().map(_pinv_solve, np.array_split(a, 2), np.array_split(rhs, 2)))
    return np.concatenate([p[0] for p in parts]), np.concatenate([p[1] for p in parts])


@functools.cache
def _pool() -> ThreadPoolExecutor:
    return ThreadPoolExecutor(2, thread_name_prefix="yumi-pin-batch")


def _project(equations, q, extra, rows, *, f_tol, stall=None, max_iter=200, weight=1.0, start=None):
    """:func:`yumi_pin.singularities.projection.project` of the rows ``rows`` of a family of solves.

    ``equations(x, u, rows)`` gives F (B, r) and its Jacobian (B, r, n + m) for the rows; q, start
    (B, n) rad; extra (B, m). Returns the poses (B, n), the unknowns (B, m) and converged (B,).
    """
    nq = q.shape[1]
    x = (q if start is None else start).copy()
    u = np.array(extra, dtype=float)
    previous, still = np.full(len(q), math.inf), np.zeros(len(q), dtype=int)
    active, converged = np.ones(len(q), dtype=bool), np.zeros(len(q), dtype=bool)
    on_set = -1.0 if stall is None else stall  # a residual below it is on the set (none without stall)
    for _ in range(max_iter):
        idx = np.flatnonzero(active)
        if idx.size == 0:
            break
        f, a = equations(x[idx], u[idx], rows[idx])
        if weight != 1.0:
            a[:, :, nq:] /= weight
        residual = np.linalg.norm(f, axis=1)
        target = np.concatenate([q[idx] - x[idx], np.zeros((idx.size, u.shape[1]))], axis=1)
        z, sv = _lstsq(a, np.einsum("bij,bj->bi", a, target) + f)
        noise = (residual < on_set) & (sv[:, -1] < tl.ILL_CONDITIONED * sv[:, 0])
        converged[idx[noise]], active[idx[noise]] = True, False  # on the set; the next step is noise
        step = target - z
        step[:, nq:] /= weight
        size = np.linalg.norm(step[:, :nq], axis=1)
        cap = size > tl.MAX_STEP
        step[cap, :nq] *= (tl.MAX_STEP / size[cap])[:, None]
        step[~cap & (size > 0.9 * previous[idx])] *= 0.5
        previous[idx] = size
        go = ~noise
        x[idx[go]], u[idx[go]] = x[idx[go]] + step[go, :nq], u[idx[go]] + step[go, nq:]
        small = size < tl.PROJECTION_STEP_TOL
        still[idx] = np.where(small, still[idx] + 1, 0)
        hit = residual < f_tol
        stalled = ~hit & (still[idx] >= tl.STALL_STEPS) & (residual < on_set)
        done = idx[go & small & (hit | stalled)]
        converged[done], active[done] = True, False
    idx = np.flatnonzero(active)
    if stall is not None and idx.size:  # ran out of steps: on the set if the residual says so
        f, _ = equations(x[idx], u[idx], rows[idx])
        converged[idx] = np.linalg.norm(f, axis=1) < stall
    return x, u, converged


def _singular_equations(arm: Arm, corank: int):
    """``_singular_equations`` of :mod:`yumi_pin.singularities.nearest` over rows: (x, u, rows) -> F, A."""
    pairs = list(itertools.combinations_with_replacement(range(corank), 2))

    def equations(x: np.ndarray, u: np.ndarray, rows: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
        b, n = x.shape
        s = _screws(x, arm)
        d, w = _brackets(s), u.reshape(b, corank, 6)
        a = np.zeros((b, n * corank + len(pairs), n + 6 * corank))
        f = [np.einsum("bai,bja->bji", s, w).reshape(b, n * corank)]
        for j in range(corank):
            a[:, n * j : n * (j + 1), :n] = np.einsum("bkia,ba->bik", d, w[:, j])
            a[:, n * j : n * (j + 1), n + 6 * j : n + 6 * (j + 1)] = s.transpose(0, 2, 1)
        for r, (i, j) in enumerate(pairs, start=n * corank):
            f.append((np.einsum("ba,ba->b", w[:, i], w[:, j]) - (i == j))[:, None])
            a[:, r, n + 6 * i : n + 6 * (i + 1)] += w[:, j]
            a[:, r, n + 6 * j : n + 6 * (j + 1)] += w[:, i]
        return np.concatenate(f, axis=1), a

    return equations


def _circuit_equations(arm: Arm, joints: np.ndarray, used: np.ndarray):
    """``_circuit_equations`` over rows: row i has the sets ``joints[i]`` (P, K; 0-based joints,
    padded where ``used`` is False). The unknowns are P blocks of K coefficients (padding stays 0)."""
    p_count, k_count = joints.shape[1:]

    def equations(x: np.ndarray, u: np.ndarray, rows: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
        b, n = x.shape
        s = _screws(x, arm)
        d, lam = _brackets(s), u.reshape(b, p_count, k_count)
        pick = (np.arange(b)[:, None, None], joints[rows])
        sel = s.transpose(0, 2, 1)[pick] * used[rows][..., None]  # (b, P, K, 6)
        dsel = d.transpose(0, 2, 1, 3)[pick]  # (b, P, K, n, 6)
        f = np.concatenate(
            [np.einsum("bpk,bpka->bpa", lam, sel), np.einsum("bpk,bpk->bp", lam, lam)[..., None] - 1.0],
            axis=2,
        )
        a = np.zeros((b, p_count, 7, n + p_count * k_count))
        a[:, :, :6, :n] = np.einsum("bpj,bpjka->bpak", lam, dsel)
        for p in range(p_count):
            cols = slice(n + p * k_count, n + (p + 1) * k_count)
            a[:, p, :6, cols] = sel[:, p].transpose(0, 2, 1)
            a[:, p, 6, cols] = 2 * lam[:, p]
        return f.reshape(b, 7 * p_count), a.reshape(b, 7 * p_count, -1)

    return equations


def _nearest_singular(arm: Arm, q: np.ndarray, corank: int) -> tuple[np.ndarray, np.ndarray]:
    """:func:`yumi_pin.singularities.nearest_singular` of every row of q (B, n): poses, converged."""
    w0 = np.linalg.svd(_screws(q, arm).transpose(0, 2, 1))[2][:, 6 - corank :]
    x, _, ok = _project(
        _singular_equations(arm, corank), q, w0.reshape(len(q), 6 * corank), np.arange(len(q)),
        f_tol=tl.SINGULAR_F_TOL, stall=tl.STALL_F_TOL,
    )  # fmt: skip
    return x, ok


def nearest_singular_rows(arm: Arm | None, q: np.ndarray, corank: int = 1) -> tuple[np.ndarray, np.ndarray]:
    """:func:`yumi_pin.singularities.nearest_singular` of every row of ``q`` (B, n; rad) at once, the
    same solve: the poses (B, n; rad) and whether each converged (B,)."""
    arm = resolve(arm)
    q = np.array(q, dtype=float).reshape(-1, arm.nq)
    if not len(q):
        return q.copy(), np.zeros(0, dtype=bool)
    return _nearest_singular(arm, q, corank)


def _nearest_with_circuits(arm: Arm, q: np.ndarray, sets: list[Sets]) -> tuple[np.ndarray, np.ndarray]:
    """:func:`yumi_pin.singularities.nearest_with_circuits` of q[i] (B, n) with sets[i], all with the
    same number of sets (retries included): poses (B, n), converged (B,)."""
    b, p_count, k_count = len(q), len(sets[0]), max(len(c) for ss in sets for c in ss)
    joints, used = np.zeros((b, p_count, k_count), dtype=int), np.zeros((b, p_count, k_count), dtype=bool)
    lams = np.zeros((b, p_count, k_count))
    s = _screws(q, arm)
    for p in range(p_count):
        for c in {ss[p] for ss in sets}:
            rows = np.array([i for i, ss in enumerate(sets) if ss[p] == c])
            joints[rows, p, : len(c)], used[rows, p, : len(c)] = np.array(c) - 1, True
            lams[rows, p, : len(c)] = np.linalg.svd(s[rows][:, :, np.array(c) - 1])[2][:, -1]
    lams = lams.reshape(b, -1)
    eqs, every = _circuit_equations(arm, joints, used), np.arange(b)

    def degenerate(u: np.ndarray, rows: np.ndarray) -> np.ndarray:
        size = np.where(used[rows], np.abs(u.reshape(len(rows), p_count, k_count)), np.inf)
        return np.any(size.min(axis=2) < tl.VANISHED_COEFFICIENT, axis=1)

    x, u, ok = _project(eqs, q, lams, every, f_tol=tl.CIRCUIT_F_TOL)
    redo = np.flatnonzero(~ok | degenerate(u, every))
    if redo.size:
        sub = (q[redo], lams[redo], redo)
        xh, uh, _ = _project(eqs, *sub, f_tol=tl.CIRCUIT_F_TOL, max_iter=tl.HELD_STEPS, weight=tl.HELD_WEIGHT)
        x2, u2, ok2 = _project(eqs, q[redo], uh, redo, f_tol=tl.CIRCUIT_F_TOL, start=xh)
        better = ok2 & ~degenerate(u2, redo)
        x[redo[better]], ok[redo[better]] = x2[better], True
    return x, ok


def _reach(s: np.ndarray, circuit: tuple[int, ...], index: int, tol: float) -> np.ndarray:
    """A lower bound (B,) of the joint motion (rad) from the poses of the screws s (B, 6, n) to any
    pose where singular value ``index`` (0-based, largest first) of the screws of ``circuit`` is 0.

    The rank of a set of axes does not change when the set moves rigidly, so only the joints strictly
    between its first and last joint count. With the moments taken about a point among the axes and
    the columns made unit at q, the columns change at most at the rate of their brackets with the
    moving axes (moments grown as they may over the tolerance), and singular values move no faster
    than the matrix (Weyl). The solve's exactly dependent poses are within 1e-7 of zero there.
    """
    cols, moved = np.array(circuit) - 1, np.arange(circuit[0], circuit[-1] - 1)
    if index >= min(len(cols), 6):
        return np.zeros(len(s))
    w, v = s[:, :3].transpose(0, 2, 1), s[:, 3:].transpose(0, 2, 1)
    centre = cross3(w, v)[:, np.union1d(cols, moved)].mean(axis=1)
    m = v - cross3(centre[:, None], w)
    col = np.concatenate([w, m], axis=2)[:, cols]
    norm = np.linalg.norm(col, axis=2)
    sigma = np.linalg.svd(col / norm[..., None], compute_uv=False)[:, index] - 1e-7
    if moved.size == 0:
        return np.where(sigma > 0, math.inf, 0.0)
    mu = np.linalg.norm(m, axis=2)
    grow = math.expm1(2 * math.sqrt(moved.size) * (tol + _REACH_MARGIN))
    mu = mu + grow * mu[:, np.union1d(cols, moved)].max(axis=1)[:, None]
    later = cols[None, :] > moved[:, None]
    terms = (1 + (mu[:, cols][:, None, :] + mu[:, moved][:, :, None]) ** 2) / norm[:, None, :] ** 2
    return np.maximum(sigma, 0.0) / np.sqrt(np.sum(terms * later, axis=(1, 2)))


def _sets_reach(s: np.ndarray, sets: Sets, tol: float, cache: dict) -> np.ndarray:
    """A lower bound (B,) of the distance to a pose where every set is dependent: sets whose moving
    joints are disjoint add in quadrature."""
    for c in sets:
        if c not in cache:
            cache[c] = (_reach(s, c, len(c) - 1, tol), set(range(c[0] + 1, c[-1])))
    best = np.zeros(len(s))
    for size in range(1, len(sets) + 1):
        for group in itertools.combinations(sets, size):
            if all(not cache[a][1] & cache[b][1] for a, b in itertools.combinations(group, 2)):
                best = np.maximum(best, np.sqrt(sum(cache[c][0] ** 2 for c in group)))
    return best


def _balanced(s: np.ndarray) -> np.ndarray:
    """:func:`yumi_pin.singularities.balanced_screws` of stacked screws (B, 6, n)."""
    out = np.array(s, dtype=float)
    length = np.max(np.linalg.norm(out[:, 3:], axis=1), axis=1)
    out[length > 0, 3:] /= length[length > 0, None, None]
    return out / np.linalg.norm(out, axis=1, keepdims=True)


def _evaluate(arm: Arm, x: np.ndarray) -> tuple[np.ndarray, list[list[tuple[int, ...]]]]:
    """:func:`yumi_pin.singularities.screw_rank` and :func:`yumi_pin.singularities.circuits` at the
    poses x (B, n). A subset is tested with an SVD only where the determinant of its Gram matrix
    does not already prove its smallest singular value above 1e-5."""
    bal = _balanced(_screws(x, arm))
    sv = np.linalg.svd(bal, compute_uv=False)
    rank = np.sum(sv > tl.RANK_RTOL * sv[:, :1], axis=1)
    b, n = x.shape
    gram, cols = bal.transpose(0, 2, 1) @ bal, bal.transpose(0, 2, 1)
    subsets, found = [], np.zeros((b, 0), dtype=bool)
    for size in range(2, n + 1):
        subs = np.array(list(itertools.combinations(range(n), size)))
        inside = np.array([[set(t) <= set(u) for u in subs] for t in subsets], dtype=int)
        free = (found.astype(int) @ inside.reshape(-1, len(subs))) == 0  # no smaller circuit inside
        if size <= 6:
            det = np.linalg.det(gram[:, subs[:, :, None], subs[:, None, :]])
            check = free & ~(np.sqrt(np.maximum(det, 0.0)) / size ** ((size - 1) / 2) > 1e-5)
            bi, ji = np.nonzero(check)
            dep = np.zeros_like(free)
            if bi.size:
                svs = np.linalg.svd(cols[bi[:, None], subs[ji]], compute_uv=False)
                dep[bi, ji] = svs[:, -1] < tl.RANK_RTOL * np.maximum(svs[:, 0], 1.0)
            free &= dep
        subsets += [tuple(t) for t in subs]
        found = np.concatenate([found, free], axis=1)
    names = [tuple(i + 1 for i in t) for t in subsets]
    return rank, [[names[j] for j in np.flatnonzero(row)] for row in found]


def verdicts(q: np.ndarray, tol: float, arm: Arm | None = None) -> list[Verdict]:
    """:func:`yumi_pin.batch.verdicts.reference_verdicts` (``classify`` pose by pose) of the rows of
    ``q`` (M, n; radians) with the tolerance ``tol`` (radians), computed for all poses at once."""
    arm = resolve(arm)
    q, tol = joint_stack(q, arm), non_negative(tol, "tol", "radians")
    if arm.nq < 6 or len(q) == 0:
        return reference_verdicts(q, tol, arm)  # classify's own refusal, or nothing to do
    cat, within = arm.cases, tol + tl.DISTANCE_FLOOR
    beyond = within + _REACH_MARGIN
    s0 = _screws(q, arm)
    xg, cg = _nearest_singular(arm, q, 1)
    far = np.flatnonzero(cg & (np.linalg.norm(xg - q, axis=1) > within))
    for p in far:  # classify's own solve (see the module docstring)
        sol = nearest_singular(q[p], 1, arm=arm)
        xg[p], cg[p] = sol.q, sol.converged
    dg = joint_distance(xg, q)
    live = ~cg | (dg <= within)
    found: list[list] = [[] for _ in q]  # per pose: (rank, specificity, distance, pose, circuits)
    cases: list[dict[str, float]] = [{} for _ in q]
    reach: dict = {}
    bounds: dict = {}

    def consider(poses: np.ndarray, x: np.ndarray, ok: np.ndarray, sets: list) -> list[tuple[int, float]]:
        d = joint_distance(x, q[poses])
        keep = np.flatnonzero(ok & (d <= within))
        accepted = []
        if keep.size:
            rank, circuits = _evaluate(arm, x[keep])
            for j, i in enumerate(keep):
                ss, fs = sets[i], circuits[j]
                if rank[j] == 6 or (ss is not None and not all(c in fs for c in ss)):
                    continue
                spec = sum(len(c) for c in ss) if ss is not None and cat.cases_of(fs) else 10**6
                found[poses[i]].append((int(rank[j]), spec, float(d[i]), x[i], fs))
                accepted.append((i, float(d[i])))
        return accepted

    def solve(requests: list[tuple[int, Sets]]) -> list[tuple[int, Sets, float]]:
        for ss in {ss for _, ss in requests} - set(bounds):
            bounds[ss] = _sets_reach(s0, ss, tol, reach)
        requests = [(p, ss) for p, ss in requests if bounds[ss][p] <= beyond]
        if not requests:
            return []
        poses, sets = np.array([p for p, _ in requests]), [ss for _, ss in requests]
        x, ok = q[poses], np.zeros(len(poses), dtype=bool)
        for count in sorted({len(ss) for ss in sets}):  # one stack per number of sets
            rows = np.array([i for i, ss in enumerate(sets) if len(ss) == count])
            x[rows], ok[rows] = _nearest_with_circuits(arm, q[poses[rows]], [sets[i] for i in rows])
        return [(*requests[i], d) for i, d in consider(poses, x, ok, sets)]

    every = np.flatnonzero(live)
    consider(every, xg[every], cg[every], [None] * every.size)
    if cat is not None and every.size:
        bal = _balanced(s0[every])
        near = {}
        for c in {c for case in cat.primaries for c in case.circuits}:
            sv = np.linalg.svd(bal[:, :, np.array(c) - 1], compute_uv=False)[:, -1]
            near[c] = sv <= tl.NEAR_CIRCUIT_GAIN * tol + tl.RANK_RTOL
        screened = [
            (p, case.circuits) for case in cat.primaries
            for j, p in enumerate(every) if all(near[c][j] for c in case.circuits)
        ]  # fmt: skip
        names = {case.circuits: case.name for case in cat.primaries}
        for p, ss, d in solve(screened):
            cases[p][names[ss]] = d
        combos = []
        for p in every:
            for name in list(cases[p]):
                cases[p].update(dict.fromkeys(cat.twins_of(name), cases[p][name]))
            primaries = [n for n in cases[p] if cat.get(n).twin is None]
            for a, b in itertools.combinations(primaries, 2):
                ca, cb = cat.get(a).circuits, cat.get(b).circuits
                ss = tuple(sorted({*ca, *cb}))
                nested = any(set(u) < set(v) for u in ss for v in ss)  # never all circuits at once
                if len(ss) > max(len(ca), len(cb)) and not nested:
                    combos.append((p, ss))
        solve(combos)
    pose4 = every[_reach(s0[every], tuple(range(1, arm.nq + 1)), 4, tol) <= beyond]
    if pose4.size:
        x4, c4 = _nearest_singular(arm, q[pose4], 2)
        consider(pose4, x4, c4, [None] * pose4.size)
    out = []
    for p in range(len(q)):
        if not live[p] or not found[p]:
            d = dg[p] if cg[p] else math.nan
            nearest = xg[p] if cg[p] else None
            out.append(Verdict(6, False, (), None, (), d, nearest, d))  # regular: listed means nothing
            continue
        rank, _, d, x, fs = min(found[p], key=lambda c: c[:3])
        labels = () if cat is None else cat.cases_of(fs)
        single = dg[p] if cg[p] else min(c[2] for c in found[p])
        listed = None if cat is None else bool(labels)
        out.append(Verdict(rank, True, labels, listed, tuple(fs), d, x, single, cases[p]))
    return out

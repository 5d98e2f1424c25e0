"""The lowest rank an arm's joint screws (or a subset of them) reach: found by a search, not assumed.

For each deficiency k = 1 .. m - 1 (m: the subset's rank at a generic pose), the search minimises
``f_k(q)``, the sum of the k smallest singular values of the balanced subset screws
(:func:`yumi_pin.singularities.dependencies.balanced_screws`, so the answer is scale-free), from many
random poses at once, and checks every landing with the exact rank test
(:func:`yumi_pin.singularities.dependencies.screw_rank`). A rank the search reaches is proved by the
pose it gives; a rank it does not reach is evidence only, and the best ``f_k`` it found is the margin.
"""

from __future__ import annotations

from collections.abc import Iterable
from dataclasses import dataclass

import numpy as np

from yumi_pin.arms import Arm, resolve
from yumi_pin.errors import InputError
from yumi_pin.geometry import cross3
from yumi_pin.immutable import read_only
from yumi_pin.kinematics.stacked import stacked_screws
from yumi_pin.resolution import resolved
from yumi_pin.singularities.dependencies import balanced_screws, circuits, screw_rank
from yumi_pin.singularities.projection import landing
from yumi_pin.tolerances import RATIO_FLOOR

__all__ = ["DeficiencySearch", "LowestRank", "lowest_rank"]

#: Levenberg-Marquardt iterations per start (at most); a start stops early once its objective is at
#: rounding level or its damping has grown so large that no step decreases it.
_MAX_ITER = 100
#: Sum of the small singular values at which a start has converged (rounding level).
_DONE = 1e-15
#: Smoothing delta of the reweighting (see :func:`_model`): (first, last, factor per iteration).
#: Starting smooth and sharpening lets a start slide along a stratum where some singular values
#: are already zero (their cones make f_k non-smooth there) to the true minimum of f_k: YuMi's
#: best f_3 is then 9.885e-3, at q2 = 0, q3 = 180, q4 = -90, q5 = q6 = 0 deg, where a fixed
#: delta of 1e-12 (or plain least squares on B) stops at 1.12e-2.
_SMOOTH = (1e-1, 1e-12, 0.85)
#: Damping at which a start is stuck (no step decreases its objective).
_STUCK = 1e12
#: Least damping (relative to the mean diagonal of J^T J): joints that move none of the subset's
#: screws (the later ones) give zero columns, and the normal equations stay solvable.
_LEAST_DAMPING = 1e-10
#: Least damping scale (a zero Jacobian, where no joint moves the small singular values, still
#: gives a solvable, tiny step).
_FLOOR = 1e-12
#: Largest joint motion (rad, Euclidean) of one step.
_MAX_STEP = 1.0
#: The point the screws' moments are taken about, in the base frame, in units of the arm's length.
#: Not the base origin: a subset of axes through it (YuMi's L1 and L3, coincident at q2 = 0, both
#: pass through it) has all its moments vanish together, and the balancing (division by the largest
#: moment) then jumps, so the objective would be discontinuous exactly where the rank drops.
#: The rank does not depend on the point; a pose where every axis of the subset passes through
#: this one is missed (measure zero).
_REFERENCE = (0.6, 0.4, 0.3)


def _screws(q: np.ndarray, arm: Arm) -> np.ndarray:
    """The joint screws (N, 6, n), moments about :data:`_REFERENCE` (scale-free: it scales with the arm)."""
    return stacked_screws(q, point=arm.length * np.array(_REFERENCE), arm=arm)


@dataclass(frozen=True)
class DeficiencySearch:
    """The search for rank ``full_rank - k``: ``best`` = the smallest ``f_k`` (sum of the k smallest
    balanced singular values, dimensionless; 0.0 below :data:`yumi_pin.tolerances.RATIO_FLOOR`,
    where it is rounding) reached by any start, at pose ``q`` (rad, (nq,), read-only; the first such
    start where several are exact); ``reached`` = how many starts landed on a pose of verified
    rank <= full_rank - k."""

    k: int
    best: float
    reached: int
    q: np.ndarray

    def __post_init__(self) -> None:
        object.__setattr__(self, "q", read_only(self.q))

    def to_dict(self) -> dict:
        return {
            "k": self.k,
            "best": self.best,
            "reached": self.reached,
            "q": self.q.tolist(),
            "q_deg": np.degrees(self.q).tolist(),
        }


@dataclass(frozen=True)
class LowestRank:
    """What :func:`lowest_rank` found.

    - ``arm``: the arm's name; ``joints``: the 1-based joint numbers of the screws searched (sorted);
    - ``full_rank``: their rank at a generic pose (the largest rank seen at the random starts);
    - ``rank``: the lowest verified rank found, at pose ``q`` (rad, (nq,), read-only), where the
      balanced subset screws have ``singular_values`` (descending, (min(6, len(joints)),)) and the
      ``circuits`` (minimal dependent sets, as joint numbers);
    - ``searches``: one :class:`DeficiencySearch` per deficiency k = 1 .. full_rank - 1;
    - ``starts``, ``seed``, ``within_limits``: how the search was run.
    """

    arm: str
    joints: tuple[int, ...]
    full_rank: int
    rank: int
    q: np.ndarray
    singular_values: np.ndarray
    circuits: tuple[tuple[int, ...], ...]
    searches: tuple[DeficiencySearch, ...]
    starts: int
    seed: int
    within_limits: bool

    def __post_init__(self) -> None:
        object.__setattr__(self, "q", read_only(self.q))
        object.__setattr__(self, "singular_values", read_only(self.singular_values))

    def to_dict(self) -> dict:
        """JSON-ready: lists; ``q`` in radians, ``q_deg`` in degrees."""
        return {
            "arm": self.arm,
            "joints": list(self.joints),
            "full_rank": self.full_rank,
            "rank": self.rank,
            "q": self.q.tolist(),
            "q_deg": np.degrees(self.q).tolist(),
            "singular_values": self.singular_values.tolist(),
            "circuits": [list(c) for c in self.circuits],
            "searches": [s.to_dict() for s in self.searches],
            "starts": self.starts,
            "seed": self.seed,
            "within_limits": self.within_limits,
        }


def _whole(value: object) -> bool:
    return isinstance(value, int | np.integer) and not isinstance(value, bool | np.bool_)


def _joint_numbers(joints: Iterable[int] | None, arm: Arm) -> tuple[int, ...]:
    n = arm.nq
    if joints is None:
        return tuple(range(1, n + 1))
    if isinstance(joints, str | bytes) or not isinstance(joints, Iterable):
        raise InputError(f"joints must be a sequence of joint numbers 1..{n}, got {joints!r}")
    items = list(joints)
    for j in items:
        if not _whole(j):
            raise InputError(f"joints must be whole joint numbers 1..{n}, got {j!r}")
    numbers = [int(j) for j in items]
    bad = [j for j in numbers if not 1 <= j <= n]
    if bad:
        raise InputError(f"joint {bad[0]} is out of range: the arm {arm.name!r} has joints 1..{n}")
    twice = sorted({j for j in numbers if numbers.count(j) > 1})
    if twice:
        raise InputError(f"joints must differ: {', '.join(map(str, twice))} given more than once")
    if len(numbers) < 2:
        raise InputError(f"joints must name at least 2 joints (one screw has rank 1), got {numbers}")
    return tuple(sorted(numbers))


def _balanced(q: np.ndarray, arm: Arm, cols: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """The balanced subset screws A (N, 6, c) of an (N, n) stack, as :func:`balanced_screws` pose
    by pose, and their derivatives dA (N, n, 6, c) over the n joint values.

    d S_j / d q_p = [S_p, S_j] (the Lie bracket of the screws, moments about the base origin) for
    p < j, else 0; the balancing (moments over the largest moment norm, then unit columns) is
    differentiated exactly, the largest moment being that of the column attaining it."""
    s = _screws(q, arm)  # (N, 6, n)
    n_poses, n = q.shape
    w, v = s[:, :3].transpose(0, 2, 1), s[:, 3:].transpose(0, 2, 1)  # (N, n, 3)
    wp, vp = w[:, :, None], v[:, :, None]
    wj, vj = w[:, None, cols], v[:, None, cols]
    later = (np.arange(n)[:, None] < cols[None, :])[None, :, :, None]
    dw = cross3(wp, wj) * later  # (N, n, c, 3)
    dv = (cross3(wp, vj) + cross3(vp, wj)) * later
    norms = np.linalg.norm(vj[:, 0], axis=2)  # (N, c)
    big = np.argmax(norms, axis=1)
    rows = np.arange(n_poses)
    length = norms[rows, big]
    scaled = length > 0
    length = np.where(scaled, length, 1.0)
    v_big = vj[rows, 0, big]  # (N, 3)
    d_length = np.einsum("npa,na->np", dv[rows, :, big], v_big) / length[:, None]
    d_length = d_length * scaled[:, None]
    bw, bv = wj[:, 0], vj[:, 0] / length[:, None, None]  # (N, c, 3)
    dbw = dw
    dbv = dv / length[:, None, None, None] - bv[:, None] * (d_length / length[:, None])[:, :, None, None]
    b = np.concatenate([bw, bv], axis=2)  # (N, c, 6)
    db = np.concatenate([dbw, dbv], axis=3)  # (N, n, c, 6)
    size = np.linalg.norm(b, axis=2)  # (N, c)
    a = b / size[:, :, None]
    proj = np.einsum("nca,npca->npc", b, db) / size[:, None] ** 3
    da = db / size[:, None, :, None] - b[:, None] * proj[..., None]
    return a.transpose(0, 2, 1), da.transpose(0, 1, 3, 2)


def _model(a: np.ndarray, da: np.ndarray, m: int, k: int, delta: float):
    """f_k (sum of the k smallest of the m generic singular values) and the weighted Gauss-Newton
    residual and Jacobian of ``B = U_s^T A V_s``: the block of A between the singular vectors of
    its k smallest singular values (and of its always-zero ones: the kernel of a 6 x 7 A, the
    cokernel of a 6 x 4 one). To first order the small singular values at q + dq are those of
    B + dB, so driving B to zero drives them to zero, quadratically. The weights, one per singular
    value on B's shorter side, are ``(sigma^2 + delta^2)^(-1/4)``: the squared weighted residual
    is then ~ f_k itself, so the steps minimise the sum of the singular values (iteratively
    reweighted least squares for a nuclear norm), not the sum of their squares."""
    u, sv, vt = np.linalg.svd(a, full_matrices=True)
    us, vs = u[:, :, m - k :], vt[:, m - k :].transpose(0, 2, 1)
    f = sv[:, m - k : m].sum(axis=1)
    block = np.einsum("nai,naj,njb->nib", us, a, vs)
    jac = np.einsum("nai,npaj,njb->nibp", us, da, vs)
    n_poses, rows, cols = block.shape
    small = np.zeros((n_poses, min(rows, cols)))
    tail = sv[:, m - k :][:, : small.shape[1]]
    small[:, : tail.shape[1]] = tail
    weight = (small**2 + delta**2) ** -0.25
    if rows <= cols:
        block, jac = block * weight[:, :, None], jac * weight[:, :, None, None]
    else:
        block, jac = block * weight[:, None, :], jac * weight[:, None, :, None]
    return f, block.reshape(n_poses, -1), jac.reshape(n_poses, -1, da.shape[1])


def _descend(
    q: np.ndarray, arm: Arm, cols: np.ndarray, m: int, k: int, bounds
) -> tuple[np.ndarray, np.ndarray]:
    """Levenberg-Marquardt on the weighted ``B`` from every row of ``q`` at once, a step taken when
    it lowers f_k; the best pose of each start (smallest f_k met) and that f_k."""
    lo, hi = bounds

    def keep_in(x: np.ndarray) -> np.ndarray:
        return np.clip(x, lo, hi) if lo is not None else np.mod(x + np.pi, 2 * np.pi) - np.pi

    q = keep_in(q)
    f, r, jac = _model(*_balanced(q, arm, cols), m, k, _SMOOTH[0])
    damping = np.full(len(q), 1e-3)
    active = np.ones(len(q), dtype=bool)
    eye = np.eye(q.shape[1])
    for step_no in range(_MAX_ITER):
        delta = max(_SMOOTH[1], _SMOOTH[0] * _SMOOTH[2] ** step_no)
        active &= (f > _DONE) & (damping < _STUCK)
        idx = np.flatnonzero(active)
        if idx.size == 0:
            break
        jt = jac[idx].transpose(0, 2, 1)
        normal = jt @ jac[idx]
        scale = np.maximum(np.trace(normal, axis1=1, axis2=2) / q.shape[1], _FLOOR)
        lhs = normal + (damping[idx] * scale)[:, None, None] * eye
        step = -np.linalg.solve(lhs, (jt @ r[idx][..., None]))[..., 0]
        size = np.linalg.norm(step, axis=1, keepdims=True)
        step *= np.minimum(1.0, _MAX_STEP / np.maximum(size, 1e-300))
        trial = keep_in(q[idx] + step)
        tf, tr, tjac = _model(*_balanced(trial, arm, cols), m, k, delta)
        better = tf < f[idx]
        took = idx[better]
        q[took], f[took], r[took], jac[took] = trial[better], tf[better], tr[better], tjac[better]
        damping[idx] = np.where(better, np.maximum(damping[idx] / 3, _LEAST_DAMPING), damping[idx] * 4)
    return q, f


def _check(name: str, value: object, least: int) -> int:
    if not _whole(value) or int(value) < least:
        raise InputError(f"{name} must be a whole number >= {least}, got {value!r}")
    return int(value)


def lowest_rank(
    arm: Arm | str | None = None,
    *,
    joints: Iterable[int] | None = None,
    starts: int = 64,
    seed: int = 0,
    within_limits: bool = False,
) -> LowestRank:
    """The lowest rank the joint screws of ``arm`` (default YuMi), or of the subset ``joints``, reach.

    Args:
        arm: an :class:`Arm` or a built-in arm's name.
        joints: 1-based joint numbers of the screw subset (at least 2, distinct); default all.
        starts: random start poses per deficiency (>= 1).
        seed: seed of ``numpy.random.default_rng`` (a whole number >= 0): the same seed, the same
            answer.
        within_limits: draw the starts uniformly within the joint limits and keep every iterate
            there (projected steps); otherwise draw them in [-pi, pi] (rad) and search all of joint
            space (iterates wrapped into [-pi, pi]).

    Method: the subset's full rank m is the largest :func:`screw_rank` seen at ``starts`` random
    poses. Then, for each k = 1 .. m - 1, Levenberg-Marquardt from ``starts`` fresh random poses,
    all at once on the stacked kinematics (:func:`yumi_pin.kinematics.stacked.stacked_screws`),
    minimises f_k of the balanced subset screws A(q) (6 x c, moments about a point off the base's
    axis, see ``_REFERENCE``; the rank does not depend on the point). Its residual is the block
    ``U_s^T A V_s`` between the singular vectors of the k smallest singular values (and of A's
    kernel), reweighted so that the steps lower the sum of those singular values rather than of
    their squares; its derivatives come from the SVD and the exact derivatives of the screws
    (``d S_j / d q_i = [S_i, S_j]`` for i < j, else 0) and of the balancing; a step is taken when
    it lowers f_k. Every start's landing is checked with :func:`screw_rank` (``RANK_RTOL``); the
    lowest rank so verified is the answer, at the landing of that rank nearest to exact.

    A rank that is reached is proved by the pose returned. A rank that is not reached is evidence,
    not proof: ``searches[k - 1].best`` (the smallest f_k any start met, dimensionless) is the
    margin by which the search missed it.

    Cost, measured with the default 64 starts on a 2-core machine: YuMi 1.0 s, the iiwa 0.8 s (all
    7 joints; 1.0-1.4 s within the limits), YuMi's S2..S5 0.4 s; proportional to ``starts`` and
    to the number of deficiencies.

    Returns:
        A :class:`LowestRank` (poses in radians). ``ValueError`` naming the problem for a bad
        ``joints``, ``starts``, ``seed``, ``within_limits`` or ``arm``.
    """
    arm = resolve(arm)
    numbers = _joint_numbers(joints, arm)
    starts = _check("starts", starts, 1)
    seed = _check("seed", seed, 0)
    if not isinstance(within_limits, bool | np.bool_):
        raise InputError(f"within_limits must be True or False, got {within_limits!r}")
    within_limits = bool(within_limits)
    cols = np.array(numbers) - 1
    rng = np.random.default_rng(seed)
    lo, hi = (arm.lower, arm.upper) if within_limits else (np.full(arm.nq, -np.pi), np.full(arm.nq, np.pi))
    bounds = (np.asarray(lo), np.asarray(hi)) if within_limits else (None, None)

    def draw() -> np.ndarray:
        return rng.uniform(lo, hi, size=(starts, arm.nq))

    def subset(q: np.ndarray) -> list[np.ndarray]:
        return list(_screws(q, arm)[:, :, cols])

    generic = draw()
    ranks = np.array([screw_rank(s) for s in subset(generic)])
    m = int(ranks.max())
    poses, verified = [generic[ranks == m][:1]], [ranks[ranks == m][:1]]
    searches = []
    for k in range(1, m):
        q, f = _descend(draw(), arm, cols, m, k, bounds)
        got = np.array([screw_rank(s) for s in subset(q)])
        f = resolved(f, RATIO_FLOOR)  # rounding below it: exact landings tie, the first start is taken
        best = int(np.argmin(f))
        searches.append(DeficiencySearch(k, float(f[best]), int(np.sum(got <= m - k)), q[best]))
        poses.append(q)
        verified.append(got)
    rank = int(np.concatenate(verified).min())
    lowest = np.concatenate(poses)[np.concatenate(verified) == rank]
    balanced = np.array([balanced_screws(s) for s in subset(lowest)])
    # 0 at an exact pose; below RATIO_FLOOR it is rounding, so the exact landings tie and the first
    # in the order of the starts is taken (the smallest rounding would pick another on another machine)
    excess = resolved(np.linalg.svd(balanced, compute_uv=False)[:, rank:].sum(axis=1), RATIO_FLOOR)
    pick = int(np.argmin(excess))
    pose, screws = landing(lowest[pick]), subset(lowest)[pick]
    sv = np.linalg.svd(balanced[pick], compute_uv=False)
    sv = resolved(sv, RATIO_FLOOR * sv[0])
    found = tuple(tuple(numbers[i - 1] for i in c) for c in circuits(screws))
    return LowestRank(
        arm.name, numbers, m, rank, pose, sv, found, tuple(searches), starts, seed, within_limits
    )

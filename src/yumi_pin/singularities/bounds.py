"""The bound that makes screening safe: how far the smallest singular value of J can fall in a joint motion.

:func:`yumi_pin.classify` calls a pose singular when it finds a pose ``x`` within ``tol`` (joint-space
Euclidean norm, plus :data:`yumi_pin.tolerances.DISTANCE_FLOOR`) where the balanced screws have rank
below 6 (:func:`yumi_pin.singularities.dependencies.screw_rank`: ``s_6 <= RANK_RTOL s_1``).
Screening certifies that no such ``x`` exists, from quantities at ``q`` alone:

1. **The measure.** ``S~(q)``: the joint screws ``[e_i; (r_i - p) x e_i / l]`` with moments about
   the point ``p`` on joint axis 1 at the origin of joint frame 1 and ``l`` the arm's characteristic
   length, evaluated with ``q1 = 0``. Turning joint 1 rotates every screw about axis 1, which
   through ``p`` is an orthogonal map of the screws, and the last joint moves no screw, so the
   singular values of ``S~`` are those of J (about p, scaled by l) and depend on ``q2 .. q(n-1)``
   only. ``sigma(q)`` is the smallest singular value of ``S~(q)``.
2. **At a rank-deficient pose** ``sigma(x) <= eps``: with balanced screws ``B = P S N`` (about the
   base origin; ``P = diag(I, 1/m)``, ``m`` the largest column moment, ``N`` the column
   normalisation), ``s_6(S) <= max(1, m) sqrt(2) s_6(B)``, ``s_1(B) <= sqrt(n)``, and moving the
   reference point to ``p`` multiplies by at most ``1 + |p| / l``. So
   ``eps = (1 + |p|/l) max(1, rho_0) sqrt(2 n) RANK_RTOL`` with ``rho_0`` a bound of every axis'
   distance from the base origin over ``l`` (the sum of the DH lengths).
3. **In a motion** ``delta = x - q``: ``dS~_i/dq_k = [S_k, S_i]`` (the Lie bracket; k < i), so by
   Taylor's theorem with Weyl's inequality ``|sigma(x) - sigma(q)| <= |delta| L(q) + |delta|^2 M / 2``,
   where ``L(q)`` is the norm of the map ``delta -> sum_k delta_k dS~/dq_k`` at q (Frobenius norm
   of the result; k over the joints 2 .. n-1 that move the screws' relative geometry) and ``M`` a
   global bound of the second derivative: ``|d^2 S_i / dq_k dq_l| <= 4 R_k R_l R_i`` with
   ``|[A, B]| <= sqrt(2) |A| |B|`` and ``R_i = sqrt(1 + (r_i / l)^2)`` bounding ``|S~_i|`` (``r_i``:
   the sum of the DH lengths from p to joint frame i), hence
   ``M = 4 sqrt(sum_i R_i^2 (sum_(k < i) R_k^2)^2)``.
4. **The test.** With ``t = tol + DISTANCE_FLOOR``, a pose is certainly regular at that tolerance
   when ``sigma_lb(q) > eps + t L_ub(q) + t^2 M / 2``, where ``sigma_lb <= sigma`` and
   ``L_ub >= L`` are computed in closed form (:mod:`yumi_pin.singularities.kernels`). Every other pose is
   flagged. So screening never misses a pose ``classify`` calls singular; the poses it flags
   beyond those are its false positives (the benchmark reports their rate).

5. **The second test** (for the poses the first flags; most are regular, since it bounds how fast
   the whole matrix can change while only its smallest singular direction matters). With the SVD
   ``S~(q) = sum sigma_j u_j v_j^T`` (``sigma_5 >= sigma_6``; P the projector onto u_6 and the left
   null space of ``S~(q)``) and any unit w = alpha v_6 + w' (``|w'| = c``), ``E = S~(x) - S~(q)``:
   ``|S~(x) w| >= |P S~(x) w| >= (sigma_6 - e_1) |alpha| - e_2 c`` and
   ``|S~(x) w| >= |(I - P) S~(x) w| >= sigma_5 c - e_2``, with ``e_2 >= |E|_2`` (``t L_ub + r``) and
   ``e_1 >= |P E v_6|`` (``t |P B| + r``, ``B = [dS~/dq_k v_6]_k``, the rate at which the motion moves
   the smallest direction itself). The remainder ``r = t^2 M_q / 2 + t^3 M_3 / 6`` takes the second
   derivatives at q (``M_q``: the Frobenius norm of the nested brackets ``[S_a, [S_b, S_i]]``, the
   derivatives ``d^2 S~_i / dq_a dq_b``) and a global bound ``M_3`` of the third
   (``2 sqrt(2) R_a R_b R_c R_i`` each, by the bracket bound twice more). A rank-deficient x needs a
   unit w with ``|S~(x) w| <= eps``; none exists when ``c_0 = (eps + e_2) / sigma_5 < 1`` and
   ``(sigma_6 - e_1) sqrt(1 - c_0^2) - e_2 c_0 > eps``. Rounding: the SVD is backward stable, so the
   test holds for a matrix within :data:`yumi_pin.tolerances.SVD_ALLOWANCE` ``|S~|_F`` of ``S~(q)``,
   added to both e's. It clears about four in five of the poses the first test flags.

The first inequality read the other way gives a certified clearance: no rank-deficient pose lies
nearer than the positive root ``d`` of ``eps + d L_ub + d^2 M / 2 = sigma_lb``
(:func:`yumi_pin.batch.clearance`).
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

from yumi_pin.arms import Arm, resolve
from yumi_pin.arms.dh import exact_cos_sin
from yumi_pin.immutable import read_only
from yumi_pin.kinematics.model import memo
from yumi_pin.tolerances import DISTANCE_FLOOR, RANK_RTOL

__all__ = ["ScreenBound", "screen_bound"]


@dataclass(frozen=True, eq=False)
class ScreenBound:
    """The constants of the screening bound for one arm (see the module docstring).

    ``point``: p (3, base frame, m); ``length``: l (m); ``eps``: the measure's ceiling at a
    rank-deficient pose; ``m2``: M, the second-derivative bound; ``dh``: per joint ``(theta_offset,
    d, a, cos alpha, sin alpha)``, (n, 5), what the kernels evaluate the chain from;
    ``lip_global``: a bound of the Lipschitz factor at every pose, ``sqrt(sum_(k<i) 2 R_k^2 R_i^2)``
    over the moving joints k (from ``|[A, B]| <= sqrt(2) |A| |B|``); ``m3``: the third-derivative
    bound of the second test, ``2 sqrt(2) sqrt(sum_i R_i^2 (sum_(k<i) R_k^2)^3)`` (k moving).
    """

    point: np.ndarray
    length: float
    eps: float
    m2: float
    dh: np.ndarray
    lip_global: float = math.inf
    m3: float = math.inf

    def __post_init__(self) -> None:
        object.__setattr__(self, "point", read_only(self.point))
        object.__setattr__(self, "dh", read_only(self.dh))

    def threshold(self, lipschitz: np.ndarray | float, tol: float) -> np.ndarray | float:
        """``eps + t L + t^2 M / 2`` with ``t = tol + DISTANCE_FLOOR``: the measure below which a pose is
        flagged, for the Lipschitz factor ``lipschitz`` (per pose) and ``tol`` (rad)."""
        t = tol + DISTANCE_FLOOR
        return self.eps + t * lipschitz + 0.5 * t * t * self.m2

    def clearance(self, sigma: np.ndarray, lipschitz: np.ndarray) -> np.ndarray:
        """The certified distance (rad) to the nearest rank-deficient pose: the positive root d of
        ``eps + d L + d^2 M / 2 = sigma`` (0 where ``sigma <= eps``)."""
        excess = np.maximum(np.asarray(sigma, dtype=float) - self.eps, 0.0)
        lip = np.asarray(lipschitz, dtype=float)
        # 2 excess / (L + sqrt(L^2 + 2 M excess)): the root, without cancellation
        return 2 * excess / (lip + np.sqrt(lip * lip + 2 * self.m2 * excess))


def screen_bound(arm: Arm | None = None) -> ScreenBound:
    """The :class:`ScreenBound` of ``arm`` (default YuMi), memoised on the arm."""
    return memo(resolve(arm), "_screen_bound", _screen_bound)


def _screen_bound(arm: Arm) -> ScreenBound:
    rows = arm.dh
    n, length = len(rows), arm.length
    point = np.array([0.0, 0.0, rows[0].d])
    lengths = [abs(r.a) + abs(r.d) for r in rows]
    rho0 = sum(lengths) / length
    eps = (1 + np.linalg.norm(point) / length) * max(1.0, rho0) * math.sqrt(2 * n) * RANK_RTOL
    # r_i: from p (the origin of joint frame 1) to the origin of joint frame i, along the chain
    reach = [
        sum(abs(rows[j].a) for j in range(i)) + sum(abs(rows[j].d) for j in range(1, i + 1)) for i in range(n)
    ]
    big_r = [math.sqrt(1 + (r / length) ** 2) for r in reach]
    moving = range(1, n - 1)  # joints 2 .. n-1 (0-based 1 .. n-2)
    total = sum((big_r[i] * sum(big_r[k] ** 2 for k in moving if k < i)) ** 2 for i in range(n))
    dh = np.array([(r.theta_offset, r.d, r.a, *exact_cos_sin(r.alpha)) for r in rows])
    lip_global = math.sqrt(sum(2 * big_r[k] ** 2 * big_r[i] ** 2 for k in moving for i in range(k + 1, n)))
    third = sum(big_r[i] ** 2 * sum(big_r[k] ** 2 for k in moving if k < i) ** 3 for i in range(n))
    return ScreenBound(
        point=point,
        length=length,
        eps=float(eps),
        m2=4 * math.sqrt(total),
        dh=dh,
        lip_global=lip_global,
        m3=2 * math.sqrt(2) * math.sqrt(third),
    )

"""The nearest pose to a given one on a set defined by equations: one local solver for all such questions.

"How far is q from a singular pose", "from the pose where a case of the seed holds", "from the
third configuration boundary" all ask for the nearest x (joint-space norm) with ``F(x, u) = 0``,
where u are auxiliary unknowns (a lost wrench, combination coefficients; possibly none).
:func:`project` answers them with Newton steps on the linearised equations, each step the one
that lands nearest to q (the auxiliary unknowns move freely). Its fixed points are the poses on
the set where the step from q is normal to it: local nearest points.
"""

from __future__ import annotations

import math
from collections.abc import Callable
from dataclasses import dataclass

import numpy as np
from numpy.typing import ArrayLike

from yumi_pin.geometry import NQ
from yumi_pin.model import as_joint_vector

__all__ = ["MAX_STEP", "Projection", "project"]

#: Largest joint motion (rad) per step: keeps the solve near q, so that it finds the nearest pose.
MAX_STEP = 0.05

Equations = Callable[[np.ndarray, np.ndarray], tuple[np.ndarray, np.ndarray]]


@dataclass(frozen=True, eq=False)
class Projection:
    """The pose ``q`` found nearest to ``start`` (radians), the auxiliary unknowns ``extra`` there,
    whether the solve converged, the residual norm of the equations and the iterations taken."""

    q: np.ndarray
    start: np.ndarray
    extra: np.ndarray
    converged: bool
    residual: float
    iterations: int

    @property
    def distance(self) -> float:
        """Joint-space distance from ``start`` to ``q`` (rad)."""
        return float(np.linalg.norm(self.q - self.start))


def project(
    q: ArrayLike,
    equations: Equations,
    extra: ArrayLike = (),
    *,
    f_tol: float = 1e-13,
    step_tol: float = 1e-7,
    max_iter: int = 200,
) -> Projection:
    """The nearest pose to ``q`` (locally) with ``equations(x, extra) = 0``.

    ``equations(x, u)`` returns the residuals F and their Jacobian over ``(x, u)`` (columns: the
    seven joints, then u). The pose moves by at most :data:`MAX_STEP` per step, and below that a
    step is halved when it stops shrinking (a full step can cycle where the set curves more than
    1/distance). The solve has converged when ``|F| < f_tol`` and the last step moved the pose by
    less than ``step_tol`` (rad); far from q the iteration converges only linearly, so ``step_tol``
    is also how well the distance is known.
    """
    q = as_joint_vector(q)
    x, u = q.copy(), np.array(extra, dtype=float)
    previous = math.inf
    for it in range(max_iter):
        f, a = equations(x, u)
        target = np.concatenate([q - x, np.zeros(u.size)])
        lam = np.linalg.lstsq(a @ a.T, a @ target + f, rcond=None)[0]
        step = target - a.T @ lam
        size = float(np.linalg.norm(step[:NQ]))
        if size > MAX_STEP:  # on the way: the pose moves by capped steps, the auxiliary unknowns freely
            step[:NQ] *= MAX_STEP / size
        elif size > 0.9 * previous:  # near the end, a step that does not shrink: damp it
            step = 0.5 * step
        previous = size
        x, u = x + step[:NQ], u + step[NQ:]
        if size < step_tol and np.linalg.norm(f) < f_tol:
            f, _ = equations(x, u)
            return Projection(x, q, u, True, float(np.linalg.norm(f)), it + 1)
    f, _ = equations(x, u)
    return Projection(x, q, u, False, float(np.linalg.norm(f)), max_iter)

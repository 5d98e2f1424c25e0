"""The null space of J: the joint rates that keep tool0 still (the self-motion of a 7R arm)."""

from __future__ import annotations

import numpy as np
from numpy.typing import ArrayLike

from yumi_pin.arms import Arm
from yumi_pin.kinematics.state import State, as_state
from yumi_pin.tolerances import NULL_SPACE_RTOL
from yumi_pin.validation import relative

__all__ = ["null_space"]


def null_space(q: ArrayLike | State, rtol: float = NULL_SPACE_RTOL, *, arm: Arm | None = None) -> np.ndarray:
    """An orthonormal basis of the null space of J at ``q``: joint rates that keep tool0 still.

    Returns an n x m array (rad/rad), m = n - rank(J): for YuMi 1 off kinematic singularities, 2 at
    the seed's rank-5 poses. The rank counts singular values of
    :func:`yumi_pin.kinematics.dimensionless_jacobian` above ``rtol`` times the largest. For a 7-joint arm and
    m = 1 the vector is oriented like the generalised cross product of J's rows in the seed's screw
    form, whose component i is ``(-1)**(i+1) det(J without joint i)``; so for YuMi its joint-3
    component has the sign of ``det J_-3`` (:func:`yumi_pin.config_label`).
    """
    rtol = relative(rtol)
    state = as_state(q, arm)
    j = state.screws
    _, s, vt = np.linalg.svd(j)
    rank = int(np.sum(s > rtol * s[0]))
    basis = vt[rank:].T.copy()
    n = j.shape[1]
    if basis.shape[1] == 1 and n == 7:  # the minors are 6x6 for one redundant joint
        minors = np.array([np.linalg.det(np.delete(j, i, axis=1)) for i in range(n)])
        signs = np.array([(-1) ** i for i in range(n)])  # (-1)**(i+1) with 1-based i
        if basis[:, 0] @ (signs * minors) < 0:
            basis = -basis
    return basis

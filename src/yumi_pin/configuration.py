"""Configuration labels (seed Section 5) and ABB's "kinematic limitation" near det J_-3 = 0.

RobotStudio proposes at most eight inverse-kinematics solutions for a pose and an arm angle, told
apart by three boundaries: q2 = 0, q6 = 0 and ``det J_-3 = 0``, where ``J_-3`` is the 6x6
Jacobian without joint 3. The label of a solution is the side of each boundary it is on.

``J_-3`` is taken in the seed's screw form (Eqs. 7-13: rows ``[angular; linear]``). Its sign does
not depend on the frame or the reference point (a change of either multiplies it by an action
matrix of determinant 1) nor on positive scaling of the linear rows, but Pinocchio's
``[linear; angular]`` row order flips it (three row swaps). Joint values in radians.
"""

from __future__ import annotations

import math
from dataclasses import dataclass
from typing import NamedTuple

import numpy as np
from numpy.typing import ArrayLike

from yumi_pin.geometry import NQ
from yumi_pin.model import as_joint_vector
from yumi_pin.projection import project
from yumi_pin.screws import dimensionless_jacobian, screw_derivatives

__all__ = [
    "ConfigLabel",
    "KinematicLimitation",
    "config_label",
    "jacobian_minor",
    "kinematic_limitation",
]


class ConfigLabel(NamedTuple):
    """``(sign q2, sign q6, sign det J_-3)``, each +1 or -1 (0 exactly on a boundary)."""

    q2: int
    q6: int
    det: int

    def __str__(self) -> str:
        sym = {1: "+", -1: "-", 0: "0"}
        return f"({sym[self.q2]}, {sym[self.q6]}, {sym[self.det]})"


def jacobian_minor(q: ArrayLike, joint: int = 3) -> float:
    """``det J_-joint``: the determinant of the Jacobian without column ``joint`` (1..7).

    J in the seed's screw form ``[angular; linear]`` about the base origin, linear rows divided by
    the forearm length f (:func:`yumi_pin.screws.dimensionless_jacobian`), so it is dimensionless.
    """
    if joint not in range(1, NQ + 1):
        raise ValueError(f"joint must be 1..{NQ}, got {joint}")
    return float(np.linalg.det(np.delete(dimensionless_jacobian(q, angular_first=True), joint - 1, axis=1)))


def config_label(q: ArrayLike) -> ConfigLabel:
    """The configuration label ``(sign q2, sign q6, sign det J_-3)`` of ``q`` (radians)."""
    q = as_joint_vector(q)
    return ConfigLabel(int(np.sign(q[1])), int(np.sign(q[5])), int(np.sign(jacobian_minor(q, 3))))


_KEEP = np.array([0, 1, 3, 4, 5, 6])  # the columns of J_-3


def _minor3_and_gradient(q: np.ndarray) -> tuple[float, np.ndarray]:
    """det J_-3 and its gradient over q (Jacobi's formula on the screw derivatives)."""
    a = dimensionless_jacobian(q, angular_first=True)[:, _KEEP]
    d = screw_derivatives(q)
    # d det / d q_k = sum_j det(a with column j replaced by d a_j / d q_k)
    replaced = np.broadcast_to(a, (7, 6, 6, 6)).copy()
    for j, i in enumerate(_KEEP):
        replaced[:, j, :, j] = d[:, i, :]
    return float(np.linalg.det(a)), np.sum(np.linalg.det(replaced), axis=1)


def _third_boundary(q: np.ndarray) -> tuple[float, np.ndarray]:
    """det J_-3 / sin(q6/2) and its gradient: det J_-3 without its factor that vanishes at q6 = 0."""
    x = q.copy()
    if abs(math.sin(x[5] / 2)) < 1e-6:  # on the wrist boundary the quotient is 0/0: evaluate beside it
        x[5] = math.copysign(2e-6, x[5] if x[5] != 0 else 1.0)
    det, grad = _minor3_and_gradient(x)
    s, ds = math.sin(x[5] / 2), math.cos(x[5] / 2) / 2
    grad = grad / s
    grad[5] -= det * ds / (s * s)
    return det / s, grad


@dataclass(frozen=True, eq=False)
class KinematicLimitation:
    """How close a pose is to ABB's third configuration boundary, ``det J_-3 = 0``.

    ``det``: :func:`jacobian_minor` (joint 3); ``sv_ratio``: smallest over largest singular value
    of the same 6x6 matrix; ``distance``: joint-space distance (rad, Euclidean over the seven
    joints) to ``boundary``, the nearest pose on the third boundary found by projecting ``q`` onto
    it (a local nearest point: the step from ``q`` is normal to the surface there), or NaN with
    ``boundary`` None if the projection did not converge.

    The surface ``det J_-3 = 0`` also contains the whole wrist boundary q6 = 0 (axes 5 and 7
    coincide there, so two columns of J_-3 are equal). That is the second boundary, not this one,
    so the projection is onto the zeros of ``det J_-3 / sin(q6 / 2)``, which leaves it out.
    """

    det: float
    sv_ratio: float
    distance: float
    boundary: np.ndarray | None


def kinematic_limitation(q: ArrayLike, max_iter: int = 400) -> KinematicLimitation:
    """The "kinematic limitation" measures of ``q`` (radians); see :class:`KinematicLimitation`.

    The seed's Fig. 4 pose, which RobotStudio reports as a kinematic limitation, is about 1 deg
    from the boundary while J keeps full rank there.
    """
    q = as_joint_vector(q)
    det, _ = _minor3_and_gradient(q)
    sv = np.linalg.svd(np.delete(dimensionless_jacobian(q, angular_first=True), 2, axis=1), compute_uv=False)

    def equations(x: np.ndarray, _: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
        f, g = _third_boundary(x)
        return np.array([f]), g[None, :]

    sol = project(q, equations, f_tol=1e-12, step_tol=1e-9, max_iter=max_iter)
    boundary = sol.q if sol.converged else None
    if boundary is not None and abs(_minor3_and_gradient(boundary)[0]) > 1e-12:
        boundary = None
    distance = float(np.linalg.norm(boundary - q)) if boundary is not None else float("nan")
    return KinematicLimitation(det=det, sv_ratio=float(sv[-1] / sv[0]), distance=distance, boundary=boundary)

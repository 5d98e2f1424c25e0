"""ABB's configuration labels (the seed's Section 5) and its "kinematic limitation" near det J_-3 = 0.

RobotStudio proposes at most eight inverse-kinematics solutions for a pose and an arm angle, told
apart by three boundaries: q2 = 0, q6 = 0 and ``det J_-3 = 0``, where ``J_-3`` is the 6x6
Jacobian without joint 3. The label of a solution is the side of each boundary it is on. Which
joints these are is data of the arm: its shoulder and wrist joints (:attr:`yumi_pin.Arm.shoulder`,
:attr:`yumi_pin.Arm.wrist`) and its redundant joint (:attr:`yumi_pin.Arm.redundant_joint`).

``J_-3`` is taken in the seed's screw form (Eqs. 7-13: rows ``[angular; linear]``). Its sign does
not depend on the frame or the reference point (a change of either multiplies it by an action
matrix of determinant 1) nor on positive scaling of the linear rows, but Pinocchio's
``[linear; angular]`` row order flips it (three row swaps). Joint values in radians.

(The module is ``config_labels``: "configuration" means these labels in ABB's sense, not q.)
"""

from __future__ import annotations

import math
from dataclasses import dataclass
from typing import NamedTuple

import numpy as np
import pinocchio as pin
from numpy.typing import ArrayLike

from yumi_pin.arms import Arm, resolve
from yumi_pin.errors import InputError
from yumi_pin.immutable import read_only
from yumi_pin.kinematics import State, as_state
from yumi_pin.kinematics.stacked import is_stack, joint_stack, stacked_screws
from yumi_pin.resolution import resolved
from yumi_pin.singularities.projection import project
from yumi_pin.tolerances import BOUNDARY_F_TOL, BOUNDARY_STEP_TOL, MINOR_ZERO, RATIO_FLOOR, WRIST_GUARD

__all__ = [
    "ConfigLabel",
    "KinematicLimitation",
    "config_label",
    "jacobian_minor",
    "kinematic_limitation",
    "stacked_config_labels",
]


class ConfigLabel(NamedTuple):
    """``(sign q2, sign q6, sign det J_-3)``, each +1 or -1 (0 exactly on a boundary)."""

    q2: int
    q6: int
    det: int

    def __str__(self) -> str:
        sym = {1: "+", -1: "-", 0: "0"}
        return f"({sym[self.q2]}, {sym[self.q6]}, {sym[self.det]})"


def _label_joints(arm: Arm) -> tuple[int, int, int]:
    if arm.nq != 7:
        raise InputError(f"configuration labels need a 7-joint arm; the arm {arm.name!r} has {arm.nq}")
    if not arm.has_config_labels:
        raise InputError(
            f"the arm {arm.name!r} has no configuration labels (shoulder, wrist, redundant joint)"
        )
    return arm.shoulder.joint, arm.wrist.joint, arm.redundant_joint


def jacobian_minor(q: ArrayLike | State, joint: int | None = None, *, arm: Arm | None = None) -> float:
    """``det J_-joint``: the determinant of the Jacobian without column ``joint`` (1..7; default the
    arm's redundant joint, for YuMi 3: ``det J_-3``, ABB's third configuration boundary).

    J in the seed's screw form ``[angular; linear]`` about the base origin, linear rows divided by
    the arm's characteristic length (:func:`yumi_pin.kinematics.dimensionless_jacobian`), so it is
    dimensionless.
    Needs a 7-joint arm (the minor is then 6x6). A minor below :data:`yumi_pin.tolerances.MINOR_ZERO`
    in size is rounding and is returned as 0.0.
    """
    state = as_state(q, arm)
    if state.arm.nq != 7:
        raise InputError(
            f"a 6x6 minor of J needs a 7-joint arm; the arm {state.arm.name!r} has {state.arm.nq}"
        )
    if joint is None:
        joint = _label_joints(state.arm)[2]
    if isinstance(joint, bool) or not isinstance(joint, int | np.integer) or joint not in range(1, 8):
        raise InputError(f"joint must be 1..7 (a whole number), got {joint!r}")
    return resolved(np.linalg.det(np.delete(state.screws, joint - 1, axis=1)), MINOR_ZERO)


def config_label(q: ArrayLike | State, *, arm: Arm | None = None) -> ConfigLabel:
    """The configuration label ``(sign q2, sign q6, sign det J_-3)`` of ``q`` (radians); for another
    arm, the signs of its shoulder and wrist joints and of ``det J_-k`` of its redundant joint k.

    For an (N, n) stack of poses, an (N, 3) int array of the three signs, without a loop over poses."""
    if is_stack(q):
        return stacked_config_labels(q, arm=arm)
    state = as_state(q, arm)
    shoulder, wrist, redundant = _label_joints(state.arm)
    q = state.q
    return ConfigLabel(
        int(np.sign(q[shoulder - 1])),
        int(np.sign(q[wrist - 1])),
        int(_sign(np.array(jacobian_minor(state, redundant)))),
    )


def _sign(minors: np.ndarray) -> np.ndarray:
    """The sign of each minor, 0 within :data:`yumi_pin.tolerances.MINOR_ZERO` of zero."""
    return np.sign(resolved(minors, MINOR_ZERO))


def stacked_config_labels(q: ArrayLike, *, arm: Arm | None = None) -> np.ndarray:
    """:func:`config_label` of every pose of an (N, n) stack (radians): (N, 3) ints, columns
    ``sign q2, sign q6, sign det J_-3`` (YuMi; the arm's own joints for another)."""
    arm = resolve(arm)
    shoulder, wrist, redundant = _label_joints(arm)
    stack = joint_stack(q, arm)
    minors = np.linalg.det(np.delete(stacked_screws(stack, arm=arm), redundant - 1, axis=2))
    return np.stack(
        [np.sign(stack[:, shoulder - 1]), np.sign(stack[:, wrist - 1]), _sign(minors)], axis=1
    ).astype(int)


def _minor_and_gradient(state: State, redundant: int) -> tuple[float, np.ndarray]:
    """det J_-k and its gradient over q (Jacobi's formula on the screw derivatives)."""
    n = state.arm.nq
    keep = np.array([i for i in range(n) if i != redundant - 1])
    a = state.screws[:, keep]
    d = state.screw_derivatives
    # d det / d q_k = sum_j det(a with column j replaced by d a_j / d q_k)
    replaced = np.broadcast_to(a, (n, 6, 6, 6)).copy()
    for j, i in enumerate(keep):
        replaced[:, j, :, j] = d[:, i, :]
    return float(np.linalg.det(a)), np.sum(np.linalg.det(replaced), axis=1)


def _third_boundary(
    state: State, x: np.ndarray, wrist: int, redundant: int, data
) -> tuple[float, np.ndarray]:
    """det J_-k / sin(q_w/2) and its gradient: det J_-k without its factor that vanishes at q_w = 0."""
    x = x.copy()
    w = wrist - 1
    if abs(math.sin(x[w] / 2)) < WRIST_GUARD:  # on the wrist boundary the quotient is 0/0: evaluate beside it
        x[w] = math.copysign(2 * WRIST_GUARD, x[w] if x[w] != 0 else 1.0)
    det, grad = _minor_and_gradient(state.at(x, data), redundant)
    s, ds = math.sin(x[w] / 2), math.cos(x[w] / 2) / 2
    grad = grad / s
    grad[w] -= det * ds / (s * s)
    return det / s, grad


@dataclass(frozen=True, eq=False)
class KinematicLimitation:
    """How close a pose is to ABB's third configuration boundary, ``det J_-3 = 0``.

    ``det``: :func:`jacobian_minor` (joint 3); ``sv_ratio``: smallest over largest singular value
    of the same 6x6 matrix; ``distance``: joint-space distance (rad, Euclidean over the joints) to
    ``boundary``, the nearest pose on the third boundary found by projecting ``q`` onto it (a local
    nearest point: the step from ``q`` is normal to the surface there), or NaN with ``boundary``
    None if the projection did not converge. Figures below what the arithmetic resolves are 0.0:
    ``det`` below :data:`yumi_pin.tolerances.MINOR_ZERO`, ``sv_ratio`` below
    :data:`yumi_pin.tolerances.RATIO_FLOOR`, ``distance`` below
    :data:`yumi_pin.tolerances.DISTANCE_FLOOR`.

    The surface ``det J_-3 = 0`` also contains the whole wrist boundary q6 = 0 (axes 5 and 7
    coincide there, so two columns of J_-3 are equal). That is the second boundary, not this one,
    so the projection is onto the zeros of ``det J_-3 / sin(q6 / 2)``, which leaves it out.
    ``within_limits``: whether ``q`` is within the arm's joint limits.
    """

    det: float
    sv_ratio: float
    distance: float
    boundary: np.ndarray | None
    within_limits: bool = True

    def __post_init__(self) -> None:
        object.__setattr__(self, "boundary", read_only(self.boundary))


def kinematic_limitation(
    q: ArrayLike | State, max_iter: int = 400, *, arm: Arm | None = None
) -> KinematicLimitation:
    """The "kinematic limitation" measures of ``q`` (radians); see :class:`KinematicLimitation`.

    The seed's Fig. 4 pose, which RobotStudio reports as a kinematic limitation, is about 1 deg
    from the boundary while J keeps full rank there.
    """
    state = as_state(q, arm)
    _, wrist, redundant = _label_joints(state.arm)
    det, _ = _minor_and_gradient(state, redundant)
    sv = np.linalg.svd(np.delete(state.screws, redundant - 1, axis=1), compute_uv=False)
    data = pin.Data(state.model)

    def equations(x: np.ndarray, _: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
        f, g = _third_boundary(state, x, wrist, redundant, data)
        return np.array([f]), g[None, :]

    sol = project(
        state.q, equations, f_tol=BOUNDARY_F_TOL, step_tol=BOUNDARY_STEP_TOL, max_iter=max_iter, arm=state.arm
    )
    boundary = sol.q if sol.converged else None
    if boundary is not None and abs(_minor_and_gradient(state.at(boundary), redundant)[0]) > BOUNDARY_F_TOL:
        boundary = None
    return KinematicLimitation(
        det=resolved(det, MINOR_ZERO),
        sv_ratio=resolved(sv[-1] / sv[0], RATIO_FLOOR),
        distance=sol.distance if boundary is not None else math.nan,
        boundary=boundary,
        within_limits=state.arm.within_limits(state.q),
    )

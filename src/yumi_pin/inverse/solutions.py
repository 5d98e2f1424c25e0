"""The public inverse kinematics, :func:`ik`: every solution of a pose at an arm angle, or why there is none.

The solutions come from :func:`yumi_pin.inverse.solver.solve`; with none, the result explains
itself on first use (:func:`yumi_pin.inverse.feasible.nearest_feasible`). Metres and radians.
"""

from __future__ import annotations

import functools
from collections.abc import Sequence

from numpy.typing import ArrayLike

from yumi_pin.arms import Arm
from yumi_pin.inverse.feasible import nearest_feasible
from yumi_pin.inverse.inputs import prepared, problem
from yumi_pin.inverse.results import IKResult
from yumi_pin.inverse.solver import solve

__all__ = ["ik"]


def ik(
    pose: ArrayLike,
    arm_angle: float,
    convention: str = "abb",
    reference: str | ArrayLike = "z",
    within_limits: bool = True,
    config: Sequence[int] | None = None,
    *,
    arm: Arm | None = None,
) -> IKResult:
    """Every joint solution q with ``fk(q) = pose`` and arm angle ``arm_angle``.

    Args:
        pose: tool0 in the base frame, 4x4 (metres).
        arm_angle: radians, in ``convention`` (``"abb"``: RobotStudio's; ``"seed"``: Eqs. 14-15)
            about ``reference`` (``"z"``, ``"y"``, ``"axis1"`` or a 3-vector; see
            :func:`yumi_pin.arm_angle`).
        within_limits: keep only solutions within the joint limits (False: all of them).
        config: ``(s2, s6, sdet)``, each +1 or -1: keep the solutions with this configuration label
            (RobotStudio's use of the configuration; :func:`yumi_pin.config_label`).
        arm: the arm (default YuMi); it must have YuMi's structure (:func:`structure`).

    Returns:
        An :class:`IKResult`: the solutions, each reproducing the pose and the arm angle to
        :data:`yumi_pin.tolerances.IK_EXACT_TOL` (1e-10 m and rad); duplicates merged (equal modulo
        2 pi to :data:`yumi_pin.tolerances.IK_DUPLICATE_TOL`). With none, ``reason`` says why and
        ``nearest_arm_angle`` names the nearest arm angle that has one.

    Raises:
        RepresentationSingularityError: the arm angle is undefined for every solution of the pose.
        ValueError: a malformed pose, arm angle, convention, reference or config.
    """
    p = problem(pose, arm_angle, convention, reference, within_limits, config, arm)
    prep = prepared(p)
    return IKResult(
        solutions=tuple(solve(p, prep)),
        pose=p.pose,
        arm_angle=p.psi,
        convention=p.convention,
        reference=p.reference,
        within_limits=p.within_limits,
        config=p.config,
        _explain=functools.partial(nearest_feasible, p, prep),
    )

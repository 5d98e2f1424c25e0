"""Inverse kinematics by tool0 pose, arm angle and configuration; the arm-angle map of a pose; the
best arm angle; escaping singular poses; RAPID robtargets and jointtargets in and out.

See ``docs/ik.md`` for the method and why it finds every solution away from singular poses.
"""

from yumi_pin.inverse.avoidance import Escape, escape
from yumi_pin.inverse.inputs import joint_margin
from yumi_pin.inverse.maps import (
    ArmAngleInterval,
    ArmAngleMap,
    BestArmAngle,
    MapSample,
    arm_angle_map,
    best_arm_angle,
    criterion,
)
from yumi_pin.inverse.reduction import structure
from yumi_pin.inverse.results import IKResult, IKSolution
from yumi_pin.inverse.solutions import ik

__all__ = [
    "ArmAngleInterval",
    "ArmAngleMap",
    "BestArmAngle",
    "Escape",
    "IKResult",
    "IKSolution",
    "MapSample",
    "arm_angle_map",
    "best_arm_angle",
    "criterion",
    "escape",
    "ik",
    "joint_margin",
    "structure",
]

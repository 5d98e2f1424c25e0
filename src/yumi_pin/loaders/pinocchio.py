"""The Pinocchio loader: a ``RobotWrapper`` with the SRDF's collision pairs and reference posture."""

from __future__ import annotations

import numpy as np
import pinocchio as pin

from yumi_pin.arms import Arm, resolve
from yumi_pin.kinematics.collision import collision_model
from yumi_pin.kinematics.model import load_models, srdf_path
from yumi_pin.kinematics.srdf import REFERENCE

__all__ = ["load_pinocchio"]


def load_pinocchio(arm: Arm | None = None) -> pin.RobotWrapper:
    """``arm`` (default YuMi) as a new ``pinocchio.RobotWrapper``: the model (with the DH frames
    F0..Fn), the collision model with a pair for every two links the SRDF checks, the visual model,
    and ``q0`` the reference posture (rad; also ``model.referenceConfigurations["reference"]``).

    For a shipped arm the SRDF is read by Pinocchio's own ``removeCollisionPairs`` and
    ``loadReferenceConfigurations``; for any other, the same content is computed.
    """
    arm = resolve(arm)
    model, collision, visual = load_models(arm=arm)
    srdf = srdf_path(arm)
    if srdf is not None:
        collision.addAllCollisionPairs()
        pin.removeCollisionPairs(model, collision, str(srdf))
        pin.loadReferenceConfigurations(model, str(srdf))
    else:
        collision = collision_model(arm)
        if arm.reference_posture is not None:
            model.referenceConfigurations[REFERENCE] = np.array(arm.reference_posture)
    robot = pin.RobotWrapper(model, collision, visual)
    if REFERENCE in model.referenceConfigurations:
        robot.q0 = model.referenceConfigurations[REFERENCE].copy()
    return robot

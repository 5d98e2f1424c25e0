"""Kinematics of an arm on Pinocchio: its model, the per-pose :class:`State`, forward kinematics,
Jacobians in any frame, the joint axes and screws, the null space, and the seed's closed-form screws.

Data flows one way: :mod:`yumi_pin.arms` -> here -> the analyses (singularities, redundancy).
"""

from __future__ import annotations

from yumi_pin.kinematics.closed_form import seed_screws, table1_dimensions
from yumi_pin.kinematics.forward import fk, frame_placement, frames, joint_placements
from yumi_pin.kinematics.jacobians import (
    dimensionless_jacobian,
    jacobian,
    singular_value_ratio,
    singular_values,
)
from yumi_pin.kinematics.joints import (
    as_joint_vector,
    dh_frames,  # noqa: F401 -- deprecated: frames
    from_abb,
    to_abb,
    within_limits,
)
from yumi_pin.kinematics.model import (
    SRDF_PATH,
    URDF_PATH,
    arm_model,
    build_model,
    load_model,  # noqa: F401 -- deprecated: build_model
    load_models,
    urdf_path,
)
from yumi_pin.kinematics.nullspace import null_space
from yumi_pin.kinematics.screws import joint_axes, screw_derivatives
from yumi_pin.kinematics.state import State, as_state

__all__ = [
    "SRDF_PATH",
    "URDF_PATH",
    "State",
    "arm_model",
    "as_joint_vector",
    "as_state",
    "build_model",
    "dimensionless_jacobian",
    "fk",
    "frame_placement",
    "frames",
    "from_abb",
    "jacobian",
    "joint_axes",
    "joint_placements",
    "load_models",
    "null_space",
    "screw_derivatives",
    "seed_screws",
    "singular_value_ratio",
    "singular_values",
    "table1_dimensions",
    "to_abb",
    "urdf_path",
    "within_limits",
]

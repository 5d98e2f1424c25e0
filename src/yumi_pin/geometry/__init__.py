"""Geometry in space, pure numpy: lines and planes, the relations of dependent lines (Grassmann
line geometry, the seed's Section 3), rotations."""

from __future__ import annotations

from yumi_pin.geometry.lines import (
    Line,
    Plane,
    closest_points,
    meeting_point,
    regulus_transversals,
    transversals,
)
from yumi_pin.geometry.relations import KINDS, LineRelation, describe
from yumi_pin.geometry.rotations import (
    cross3,
    matrix_to_quaternion,
    matrix_to_rpy,
    pose_matrix,
    rpy_to_matrix,
    unit_quaternion,
)

__all__ = [
    "KINDS",
    "Line",
    "LineRelation",
    "Plane",
    "closest_points",
    "cross3",
    "describe",
    "matrix_to_quaternion",
    "matrix_to_rpy",
    "meeting_point",
    "pose_matrix",
    "regulus_transversals",
    "rpy_to_matrix",
    "transversals",
    "unit_quaternion",
]

"""Arms as values: :class:`Arm` (any serial revolute arm), its DH maths, case catalogues, the URDF
generator, and the built-in arms: :data:`YUMI` (ABB's IRB 14050) and :data:`IIWA` (KUKA's LBR
iiwa 14 R820)."""

from __future__ import annotations

from yumi_pin.arms.arm import Arm
from yumi_pin.arms.catalogue import Case, CaseCatalogue
from yumi_pin.arms.dh import DHRow, dh_frames, dh_head, dh_tail, dh_transform, exact_cos_sin
from yumi_pin.arms.iiwa import IIWA
from yumi_pin.arms.parts import ArmAngleSpec, CoincidentAxes, Joint
from yumi_pin.arms.registry import ARMS, resolve
from yumi_pin.arms.urdf import urdf_string, write_urdf
from yumi_pin.arms.urdf_import import URDFImportError
from yumi_pin.arms.yumi import YUMI

__all__ = [
    "ARMS",
    "IIWA",
    "YUMI",
    "Arm",
    "ArmAngleSpec",
    "Case",
    "CaseCatalogue",
    "CoincidentAxes",
    "DHRow",
    "Joint",
    "URDFImportError",
    "dh_frames",
    "dh_head",
    "dh_tail",
    "dh_transform",
    "exact_cos_sin",
    "resolve",
    "urdf_string",
    "write_urdf",
]

"""The MuJoCo loader and the MJCF: the URDF compiled by MuJoCo with the SRDF's disabled pairs
excluded from contact and the reference posture as a keyframe.

The URDF itself carries MuJoCo's compiler hints (``fusestatic="false"``, so ``tool0`` and ``wcp``
stay bodies; ``discardvisual="false"``, with the visual shapes given no contacts), so
``mujoco.MjModel.from_xml_path(yumi_pin.kinematics.URDF_PATH)`` works too; what the loader adds is the
exclusions and the keyframe. Neighbouring bodies never collide in MuJoCo; the collision shapes of
the others do not meet at any pose within the limits except where the links themselves would
(:mod:`yumi_pin.arms.urdf`), so the arm held at rest in zero gravity stays where it is.
"""

from __future__ import annotations

from typing import Any

from yumi_pin.arms import Arm, resolve, urdf_string
from yumi_pin.errors import require
from yumi_pin.kinematics.model import urdf_path
from yumi_pin.kinematics.srdf import REFERENCE, read_disabled_pairs

__all__ = ["load_mujoco", "mjcf_spec", "mjcf_string"]


def mjcf_spec(arm: Arm | None = None) -> Any:
    """A new ``mujoco.MjSpec`` of ``arm`` (default YuMi): its URDF, the SRDF's disabled pairs as
    ``<exclude>`` elements, the reference posture as the keyframe ``reference``."""
    arm = resolve(arm)
    mujoco = require("mujoco", "mujoco", "the MuJoCo loader")
    path = urdf_path(arm)
    spec = (
        mujoco.MjSpec.from_file(str(path))
        if path is not None
        else mujoco.MjSpec.from_string(urdf_string(arm))
    )
    for pair in read_disabled_pairs(arm):
        exclude = spec.add_exclude()
        exclude.bodyname1, exclude.bodyname2 = pair.link1, pair.link2
    if arm.reference_posture is not None:
        spec.add_key(name=REFERENCE, qpos=list(arm.reference_posture))
    return spec


def load_mujoco(arm: Arm | None = None) -> Any:
    """``arm`` (default YuMi) as a new ``mujoco.MjModel`` (:func:`mjcf_spec` compiled)."""
    return mjcf_spec(arm).compile()


def mjcf_string(arm: Arm | None = None) -> str:
    """The MJCF of :func:`load_mujoco`'s model, as MuJoCo writes it."""
    spec = mjcf_spec(arm)
    spec.compile()
    return spec.to_xml()

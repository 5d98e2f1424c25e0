"""The yourdfpy loader."""

from __future__ import annotations

import io
from typing import Any

from yumi_pin.arms import Arm, resolve, urdf_string
from yumi_pin.errors import require
from yumi_pin.kinematics.model import urdf_path

__all__ = ["load_yourdfpy"]


def load_yourdfpy(arm: Arm | None = None) -> Any:
    """``arm`` (default YuMi) as a new ``yourdfpy.URDF`` with its scene graph (the shapes are
    primitives, so no meshes are loaded)."""
    arm = resolve(arm)
    yourdfpy = require("yourdfpy", "yourdfpy", "the yourdfpy loader")
    path = urdf_path(arm)
    source = str(path) if path is not None else io.StringIO(urdf_string(arm))
    return yourdfpy.URDF.load(source, build_scene_graph=True, load_meshes=True)

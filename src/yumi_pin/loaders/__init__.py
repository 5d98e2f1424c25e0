"""An arm in the tools people already use, robot_descriptions style: ``load_robot(backend, arm)``
returns the tool's own object, built from the arm's URDF (the committed file for the shipped arms,
:data:`yumi_pin.kinematics.URDF_PATH`) and SRDF.

- ``"pinocchio"``: a ``pinocchio.RobotWrapper`` with the collision pairs the SRDF checks and the
  reference posture as ``q0`` (and ``model.referenceConfigurations["reference"]``);
- ``"mujoco"``: a ``mujoco.MjModel`` in which ``tool0`` and ``wcp`` are bodies, the SRDF's disabled
  pairs are excluded from contact, and the reference posture is the keyframe ``reference``;
- ``"yourdfpy"``: a ``yourdfpy.URDF`` with its scene graph.

Each tool is an optional extra (``pinocchio`` is always there), imported only when its backend is
asked for; a missing one raises :class:`yumi_pin.errors.MissingExtraError` naming the extra.
"""

from __future__ import annotations

import importlib
from dataclasses import dataclass
from typing import Any

from yumi_pin.arms import Arm, resolve
from yumi_pin.errors import InputError

__all__ = ["BACKENDS", "Backend", "load_robot"]


@dataclass(frozen=True)
class Backend:
    """A loader: the function ``function`` of module ``module`` (of this package), what it returns,
    and the extra that installs its tool (None: always installed)."""

    module: str
    function: str
    returns: str
    extra: str | None


#: The loaders by backend name.
BACKENDS: dict[str, Backend] = {
    "pinocchio": Backend("pinocchio", "load_pinocchio", "pinocchio.RobotWrapper", None),
    "mujoco": Backend("mujoco", "load_mujoco", "mujoco.MjModel", "mujoco"),
    "yourdfpy": Backend("yourdfpy", "load_yourdfpy", "yourdfpy.URDF", "yourdfpy"),
}


def load_robot(backend: str = "pinocchio", arm: Arm | str | None = None) -> Any:
    """``arm`` (default YuMi; an :class:`Arm` or a built-in arm's name) loaded by ``backend``, one of
    :data:`BACKENDS`; see the module docstring for what each returns.

    Raises ``ValueError`` for an unknown backend and :class:`yumi_pin.errors.MissingExtraError`
    (an ``ImportError``) when the backend's tool is not installed.
    """
    spec = BACKENDS.get(backend) if isinstance(backend, str) else None
    if spec is None:
        raise InputError(f"unknown backend {backend!r}; the backends are {', '.join(BACKENDS)}")
    loader = getattr(importlib.import_module(f"{__name__}.{spec.module}"), spec.function)
    return loader(resolve(arm))

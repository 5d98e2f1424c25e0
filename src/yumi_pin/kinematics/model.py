"""The Pinocchio model of an arm: built from its generated URDF, with the DH frames F0..Fn added.

The model is the arm's URDF (:func:`yumi_pin.arms.urdf_string`) read by Pinocchio, plus one
operational frame per DH frame, ``F0`` .. ``Fn`` (for YuMi: F0 = ``base_link``, F6 has its origin at
the wrist centre point, F7 = ``tool0``). The base is fixed (no root joint).

Who owns what: :func:`build_model` (the one builder: from the generated URDF, or from a URDF file)
and :func:`load_models` (with the collision and visual geometry) return a new model for the caller to
keep, change and pair with Data of their own. :func:`arm_model` returns the one model each arm
shares with the package's functions: built once (under a lock) and never changed afterwards, so
any number of threads may read it; every call that computes pairs it with a ``pinocchio.Data`` of
its own. Nothing in the package keeps a Data between calls.
"""

from __future__ import annotations

import threading
import warnings
from collections.abc import Callable
from pathlib import Path
from typing import TypeVar

import pinocchio as pin

from yumi_pin.arms import Arm, resolve, urdf_string
from yumi_pin.files import input_file

__all__ = [
    "SRDF_PATH",
    "URDF_PATH",
    "arm_model",
    "build_model",
    "load_model",
    "load_models",
    "srdf_path",
    "urdf_path",
]

_PACKAGE = Path(__file__).resolve().parents[1]  # src/yumi_pin (or site-packages/yumi_pin)
_BUILD_LOCK = threading.RLock()  # reentrant: a memo's build may build another memo (the model)
T = TypeVar("T")


def _shipped(name: str | None) -> Path | None:
    """Where a file the package ships under ``urdf/`` is: ``yumi_pin/data/<name>`` in an installed
    wheel, ``urdf/<name>`` in a source checkout or an editable install."""
    if name is None:
        return None
    packaged = _PACKAGE / "data" / name
    if packaged.is_file():
        return packaged
    return _PACKAGE.parents[1] / "urdf" / name


def urdf_path(arm: Arm | None = None) -> Path | None:
    """Path of the arm's committed URDF (``urdf/<file>`` in the repository, ``yumi_pin/data/<file>``
    in an installed wheel), or None for an arm the package does not ship a file for."""
    return _shipped(resolve(arm).urdf_file)


def srdf_path(arm: Arm | None = None) -> Path | None:
    """Path of the arm's committed SRDF (beside its URDF; :mod:`yumi_pin.kinematics.srdf`), or
    None for an arm the package does not ship one for."""
    return _shipped(resolve(arm).srdf_file)


#: Path of YuMi's generated URDF (``urdf/yumi_single_arm.urdf`` in the repository), a ``str`` as
#: every tool takes it (``mujoco.MjModel.from_xml_path(URDF_PATH)``); :func:`urdf_path` for a Path.
URDF_PATH: str = str(urdf_path())
#: Path of YuMi's SRDF (``urdf/yumi_single_arm.srdf``): reference posture, disabled collision pairs.
SRDF_PATH: str = str(srdf_path())


def _add_dh_frames(model: pin.Model, arm: Arm) -> None:
    base = model.getFrameId(arm.base_link)
    model.addFrame(pin.Frame("F0", 0, base, pin.SE3.Identity(), pin.FrameType.OP_FRAME))
    for i, name in enumerate(arm.link_names, start=1):
        body = model.getFrameId(name)
        joint = model.frames[body].parentJoint
        # F_i sits in the frame of link_i (the joint frame) at Tx(a_i) Rx(alpha_i)
        model.addFrame(pin.Frame(f"F{i}", joint, body, pin.SE3(arm.tails[i - 1]), pin.FrameType.OP_FRAME))


def build_model(arm: Arm | None = None, *, urdf: str | Path | None = None) -> pin.Model:
    """A new Pinocchio model of ``arm`` (default YuMi), with the DH frames F0..Fn added: from the
    arm's generated URDF (:func:`yumi_pin.arms.urdf_string`, the same text as its committed file),
    or from the URDF file ``urdf``, whose link names must be the arm's (``base_link``,
    ``link_1`` ..). A path that is no readable file (missing, a folder ...) is an
    :class:`yumi_pin.InputError` saying so (:func:`yumi_pin.files.input_file`), before Pinocchio
    reads it."""
    arm = resolve(arm)
    if urdf is None:
        model = pin.buildModelFromXML(urdf_string(arm))
    else:
        model = pin.buildModelFromUrdf(str(input_file(urdf, "URDF")))
    _add_dh_frames(model, arm)
    return model


def load_model(path: str | Path | None = None, arm: Arm | None = None) -> pin.Model:
    """Deprecated: ``build_model(arm, urdf=path)`` (the arm's committed file when ``path`` is None)."""
    warnings.warn(
        "yumi_pin.kinematics.load_model is yumi_pin.kinematics.build_model(arm, urdf=path) now "
        "(one way to build a model)",
        DeprecationWarning,
        stacklevel=2,
    )
    arm = resolve(arm)
    return build_model(arm, urdf=path if path is not None else urdf_path(arm))


def load_models(
    path: str | Path | None = None, arm: Arm | None = None
) -> tuple[pin.Model, pin.GeometryModel, pin.GeometryModel]:
    """``(model, collision_model, visual_model)`` like ``pinocchio.buildModelsFromUrdf``.

    The geometry is the URDF's primitives (cylinders), so no mesh directory is needed.
    """
    arm = resolve(arm)
    path = path if path is not None else urdf_path(arm)
    model = build_model(arm, urdf=path)
    if path is None:
        text = urdf_string(arm)
        collision = pin.buildGeomFromUrdfString(model, text, pin.GeometryType.COLLISION)
        visual = pin.buildGeomFromUrdfString(model, text, pin.GeometryType.VISUAL)
    else:
        collision = pin.buildGeomFromUrdf(model, str(path), pin.GeometryType.COLLISION)
        visual = pin.buildGeomFromUrdf(model, str(path), pin.GeometryType.VISUAL)
    return model, collision, visual


def memo(arm: Arm, key: str, build: Callable[[Arm], T]) -> T:
    """What ``build(arm)`` returns, built on the first call for this arm (under a lock) and kept on
    the arm, a memo on a frozen value: the caller must never change it."""
    value = arm.__dict__.get(key)
    if value is None:
        with _BUILD_LOCK:
            value = arm.__dict__.get(key)
            if value is None:
                value = arm.__dict__[key] = build(arm)
    return value


def arm_model(arm: Arm | str | None = None) -> pin.Model:
    """The Pinocchio model ``arm`` (default YuMi) shares with the package's functions: built on first
    use, then read only. Do not change it; :func:`build_model` gives one of your own."""
    return memo(resolve(arm), "_pinocchio_model", build_model)

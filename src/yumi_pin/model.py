"""The Pinocchio model of the arm: loading, forward kinematics, DH frames and Jacobians.

All functions take joint values in radians in the seed's joint order (see :mod:`yumi_pin.geometry`)
and return numpy arrays in metres. Poses are 4x4 homogeneous matrices in the base frame F0.

The model is the generated URDF (:data:`URDF_PATH`) read by Pinocchio, plus eight operational
frames ``F0`` .. ``F7``: the seed's DH frames (F0 = ``base_link``, F6 has its origin at the wrist
centre point, F7 = ``tool0``). The module keeps one model and data for its own functions, so they
are not thread-safe; call :func:`load_model` for a model of your own.
"""

from __future__ import annotations

from functools import lru_cache
from pathlib import Path

import numpy as np
import pinocchio as pin
from numpy.typing import ArrayLike

from yumi_pin.geometry import DH_TABLE, LOWER_LIMITS, NQ, UPPER_LIMITS, dh_tail
from yumi_pin.urdf import BASE_LINK, LINK_NAMES, TOOL_LINK

__all__ = [
    "DH_FRAME_NAMES",
    "FRAME_ALIASES",
    "SEED_SCREW_FRAME",
    "URDF_PATH",
    "as_joint_vector",
    "fk",
    "frame_placement",
    "frames",
    "jacobian",
    "joint_placements",
    "load_model",
    "load_models",
    "matrix_to_rpy",
    "within_limits",
]


def _find_urdf() -> Path:
    here = Path(__file__).resolve().parent
    packaged = here / "data" / "yumi_single_arm.urdf"  # installed wheel
    if packaged.is_file():
        return packaged
    return here.parents[1] / "urdf" / "yumi_single_arm.urdf"  # source checkout / editable install


#: Path of the generated URDF (``urdf/yumi_single_arm.urdf`` in the repository).
URDF_PATH: Path = _find_urdf()

#: The seed's DH frame names, F0 .. F7.
DH_FRAME_NAMES: tuple[str, ...] = tuple(f"F{i}" for i in range(NQ + 1))

#: The frame in which the seed writes its closed-form screws (Eqs. 7-13) and calls "F4": the frame
#: whose z axis is joint axis 4. With the DH indexing of the seed's own Table 1 and Eq. (1) (z_{i-1}
#: is axis i, F6 at the WCP, F7 = tool0) that frame is F3; see :func:`yumi_pin.seed_screws`.
SEED_SCREW_FRAME = "F3"

#: Short names accepted wherever a frame is asked for.
FRAME_ALIASES: dict[str, str] = {
    "base": "F0",
    BASE_LINK: "F0",
    TOOL_LINK: "F7",
    "seed_F4": SEED_SCREW_FRAME,
}


def _add_dh_frames(model: pin.Model) -> None:
    base = model.getFrameId(BASE_LINK)
    model.addFrame(pin.Frame("F0", 0, base, pin.SE3.Identity(), pin.FrameType.OP_FRAME))
    for i in range(1, NQ + 1):
        body = model.getFrameId(LINK_NAMES[i - 1])
        joint = model.frames[body].parentJoint
        # F_i sits in the frame of link_i (the joint frame) at Tx(a_i) Rx(alpha_i)
        tail = pin.SE3(dh_tail(DH_TABLE[i - 1]))
        model.addFrame(pin.Frame(f"F{i}", joint, body, tail, pin.FrameType.OP_FRAME))


def load_model(path: str | Path | None = None) -> pin.Model:
    """A new Pinocchio model of the arm from the URDF, with the DH frames F0..F7 added.

    ``path`` defaults to :data:`URDF_PATH`. The base is fixed (no root joint).
    """
    model = pin.buildModelFromUrdf(str(path or URDF_PATH))
    _add_dh_frames(model)
    return model


def load_models(
    path: str | Path | None = None,
) -> tuple[pin.Model, pin.GeometryModel, pin.GeometryModel]:
    """``(model, collision_model, visual_model)`` like ``pinocchio.buildModelsFromUrdf``.

    The geometry is the URDF's primitives (cylinders), so no mesh directory is needed.
    """
    urdf = str(path or URDF_PATH)
    model = load_model(urdf)
    collision = pin.buildGeomFromUrdf(model, urdf, pin.GeometryType.COLLISION)
    visual = pin.buildGeomFromUrdf(model, urdf, pin.GeometryType.VISUAL)
    return model, collision, visual


@lru_cache(maxsize=1)
def _shared() -> tuple[pin.Model, pin.Data, dict[str, int]]:
    model = load_model()
    ids = {f.name: i for i, f in enumerate(model.frames)}
    return model, model.createData(), ids


def as_joint_vector(q: ArrayLike) -> np.ndarray:
    """``q`` as a float array of the 7 joint values; ``ValueError`` saying what is wrong otherwise."""
    try:
        arr = np.asarray(q, dtype=float)
    except (TypeError, ValueError) as exc:
        raise ValueError(f"a pose must be {NQ} numbers (joint values in radians): {exc}") from None
    if arr.shape != (NQ,):
        got = f"{arr.size} values" if arr.ndim == 1 else f"an array of shape {arr.shape}"
        raise ValueError(f"a pose must be {NQ} joint values (seed order q1..q7), got {got}")
    bad = ~np.isfinite(arr)
    if bad.any():
        which = ", ".join(f"q{i + 1}={arr[i]}" for i in np.flatnonzero(bad))
        raise ValueError(f"a pose must be {NQ} finite numbers, got {which}")
    return arr


def within_limits(q: ArrayLike, tol: float = 0.0) -> bool:
    """True when every joint value lies within its limit, widened by ``tol`` radians."""
    arr = as_joint_vector(q)
    return bool(np.all(arr >= LOWER_LIMITS - tol) and np.all(arr <= UPPER_LIMITS + tol))


def _frame_id(name: str) -> int:
    _, _, ids = _shared()
    key = FRAME_ALIASES.get(name, name)
    if key not in ids:
        known = ", ".join(["base", "tool0", *DH_FRAME_NAMES, *LINK_NAMES, "wcp"])
        raise ValueError(f"unknown frame {name!r}; known frames: {known}")
    return ids[key]


def _poses(q: ArrayLike, names) -> np.ndarray:
    """Poses (n, 4, 4) of the named frames in the base frame, from one forward-kinematics pass."""
    model, data, _ = _shared()
    ids = [_frame_id(name) for name in names]
    pin.framesForwardKinematics(model, data, as_joint_vector(q))
    return np.array([data.oMf[i].homogeneous for i in ids])


def frame_placement(q: ArrayLike, frame: str) -> np.ndarray:
    """Pose (4x4) of ``frame`` in the base frame: a DH frame ``F0``..``F7``, a link, ``wcp``."""
    return _poses(q, [frame])[0]


def fk(q: ArrayLike) -> np.ndarray:
    """Pose (4x4) of ``tool0`` (F7, ABB's flange frame) in the base frame F0, metres."""
    return frame_placement(q, "F7")


def frames(q: ArrayLike) -> np.ndarray:
    """The seed's DH frames F0..F7 in the base frame, an (8, 4, 4) array."""
    return _poses(q, DH_FRAME_NAMES)


def joint_placements(q: ArrayLike) -> np.ndarray:
    """Poses of the seven joint frames (the frames of ``link_1``..``link_7``), a (7, 4, 4) array.

    Joint frame i has its z axis on joint axis i and its origin at the foot of the common normal
    of axes i and i+1 (for joint 7: at the flange). In DH terms it is ``F_{i-1} Tz(d_i) Rz(theta_i)``.
    """
    return _poses(q, LINK_NAMES)


def jacobian(
    q: ArrayLike, frame: str = "base", point: str | None = None, angular_first: bool = False
) -> np.ndarray:
    """The 6x7 Jacobian of the end effector (the body carrying ``tool0``).

    Column i is the twist produced by a unit rate of joint i. It is expressed in the axes of
    ``frame`` (``"base"``/``"F0"``, ``"tool0"``/``"F7"``, any DH frame ``F0``..``F7``, a link,
    ``wcp``, or ``"seed_F4"``), and its linear rows are the velocity of the point at the origin of
    ``point`` (default: the origin of ``frame``), so:

    - ``jacobian(q)``: screws about the base origin (Pinocchio's ``WORLD``);
    - ``jacobian(q, "tool0")``: the body Jacobian (``LOCAL`` at tool0);
    - ``jacobian(q, "base", point="tool0")``: velocity of the tool0 origin in base axes
      (``LOCAL_WORLD_ALIGNED``);
    - ``jacobian(q, "seed_F4", angular_first=True)``: the seed's Eq. (5), ``4J``, whose columns
      are Eqs. (7)-(13). The seed calls that frame F4, but it is the frame on joint axis 4, which
      is F3 in the DH indexing of the seed's Table 1 (see :data:`SEED_SCREW_FRAME`).

    Row order: Pinocchio's ``[linear; angular]`` (v then omega) by default. With
    ``angular_first=True`` the rows are ``[angular; linear]``, the seed's screw order
    ``[e_i; e_i x r_i]``, and every column is then the Plücker vector of the joint axis in that
    frame about that point. Units: m/rad (linear rows), rad/rad (angular rows).
    """
    model, data, _ = _shared()
    tool, fid = _frame_id("F7"), _frame_id(frame)
    # computeFrameJacobian also places the joints (data.oMi), so the frame placements below are current
    j = pin.computeFrameJacobian(model, data, as_joint_vector(q), tool, pin.ReferenceFrame.WORLD)
    frame_pose = pin.updateFramePlacement(model, data, fid)
    if fid != _frame_id("F0"):
        j = frame_pose.inverse().toActionMatrix() @ j
    if point is not None:
        # v_p = v_o + omega x (p - o), all in the axes of `frame`.
        offset = frame_pose.actInv(pin.updateFramePlacement(model, data, _frame_id(point))).translation
        j[:3] -= np.cross(offset, j[3:].T).T
    if angular_first:
        j = np.vstack([j[3:], j[:3]])
    return j


def matrix_to_rpy(rotation: np.ndarray) -> np.ndarray:
    """Roll, pitch, yaw (rad) with ``rotation = Rz(yaw) Ry(pitch) Rx(roll)``, as RobotStudio shows them.

    Pinocchio's ``rpy.matrixToRpy``, except at pitch = +-90 deg (where only yaw -+ roll is defined)
    roll is set to 0, as RobotStudio reports tool0 at the zero position: (0, 90, 0) deg.
    """
    r, p, y = pin.rpy.matrixToRpy(np.asarray(rotation, dtype=float))
    if abs(abs(p) - np.pi / 2) < 1e-9:
        y = y - r if p > 0 else y + r
        y, r = float(np.arctan2(np.sin(y), np.cos(y))), 0.0
    return np.array([r, p, y], dtype=float)

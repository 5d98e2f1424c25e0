"""One pose of one arm, computed once: the per-pose state every analysis reads.

:class:`State` is in the spirit of pink's ``Configuration``: it holds the arm, a Pinocchio model and
a read-only ``q``, and what Pinocchio computes there (the joint frames, and the joint screws by
``computeJointJacobians``) as read-only numpy arrays, so that every analysis of the pose (frames,
axes, Jacobians in any frame, the screws, their derivatives) reuses it. Each is computed the first
time it is asked for.

Thread safety: a State does not change once made (its attributes refuse assignment, its arrays
refuse writes) and may be read from any thread. A State made without a ``data`` argument computes
with a ``pinocchio.Data`` of its own, which nothing else sees (under a lock, so threads sharing the
State may ask for its values at once). A State given a ``data`` computes everything at once, while
it is made, and does not keep the Data: the caller may pass the same Data to the next State, from
one thread at a time. The package's functions never share a Data between calls.
"""

from __future__ import annotations

import threading
from functools import cached_property

import numpy as np
import pinocchio as pin
from numpy.typing import ArrayLike

from yumi_pin.arms import Arm, resolve
from yumi_pin.errors import ArmMismatchError, InputError
from yumi_pin.geometry import Line, cross3
from yumi_pin.immutable import read_only
from yumi_pin.kinematics.model import arm_model
from yumi_pin.tolerances import MODEL_MATCH_TOL
from yumi_pin.validation import positive

__all__ = ["State", "arm_and_q", "as_state"]

#: The shortest characteristic length taken (m): dividing by a subnormal one gave infinities.
LENGTH_FLOOR: float = 1e-9


class State:
    """The kinematics of ``arm`` (default YuMi) at the joint values ``q`` (radians, chain order).

    Args:
        q: the joint values (rad), ``arm.nq`` finite numbers.
        arm: the :class:`yumi_pin.Arm`, or a built-in arm's name; default :data:`yumi_pin.YUMI`.
        model: a Pinocchio model of the arm (default: the arm's shared, read-only one). A model
            given is checked against the arm's DH table.
        data: a ``pinocchio.Data`` of ``model`` to compute with, once, while the State is made
            (default: a Data of the State's own, used as values are asked for).

    Attributes: ``arm``, ``model``, ``q`` (read-only). Properties and methods give the frames (base
    frame F0, metres), joint axes and Jacobians; arrays from properties are read-only, arrays from
    methods new. A State pickles as its arm and ``q``.
    """

    def __init__(
        self,
        q: ArrayLike,
        arm: Arm | str | None = None,
        model: pin.Model | None = None,
        data: pin.Data | None = None,
    ) -> None:
        arm = resolve(arm)
        if model is None:
            model = arm_model(arm)
        else:
            _check_model(model, arm)
        self._setup(arm.joint_vector(q), arm, model, data)

    def _setup(self, q: np.ndarray, arm: Arm, model: pin.Model, data: pin.Data | None) -> None:
        put = object.__setattr__
        put(self, "arm", arm)
        put(self, "model", model)
        put(self, "q", read_only(q))
        put(self, "_lock", threading.Lock())
        if data is None:
            put(self, "_data", pin.Data(model))
            return
        if not isinstance(data, pin.Data) or len(data.oMi) != model.njoints:
            raise InputError("data must be a pinocchio.Data of the model (model.createData())")
        put(self, "_data", data)
        self._world, self._placements  # noqa: B018 -- computed now, while the caller's Data is ours
        put(self, "_data", None)

    def at(self, q: ArrayLike, data: pin.Data | None = None) -> State:
        """A State of the same arm and model at other joint values ``q`` (a new Data unless ``data``)."""
        state = State.__new__(State)
        state._setup(self.arm.joint_vector(q), self.arm, self.model, data)
        return state

    def __setattr__(self, name: str, value: object) -> None:
        raise AttributeError(f"a State is read-only; make another (State.at(q)) instead of setting {name!r}")

    def __delattr__(self, name: str) -> None:
        raise AttributeError("a State is read-only")

    def __reduce__(self):
        return (State, (np.array(self.q), self.arm))

    def __repr__(self) -> str:
        return f"State(arm={self.arm.name!r}, q={np.round(self.q, 6).tolist()})"

    # ---- what Pinocchio computes ------------------------------------------------------------

    @cached_property
    def _world(self) -> np.ndarray:
        # [v; w] of each joint's unit motion, about the base origin (Pinocchio's WORLD)
        with self._lock:
            pin.computeJointJacobians(self.model, self._data, self.q)  # places the joints too
            self.__dict__["_placed"] = True
            return read_only(np.array(self._data.J).reshape(6, self.model.nv))  # eigenpy: 1 joint -> (6,)

    def _place(self) -> None:
        """Run forward kinematics on the State's own Data, once (unless the Jacobians did)."""
        with self._lock:
            if not self.__dict__.get("_placed"):
                pin.forwardKinematics(self.model, self._data, self.q)
                self.__dict__["_placed"] = True

    @cached_property
    def _placements(self) -> np.ndarray:
        self._place()
        oMi = self._data.oMi
        return read_only(np.array([oMi[i].np for i in range(1, self.arm.nq + 1)]), copy=False)

    # ---- frames ----------------------------------------------------------------------------

    @property
    def placements(self) -> np.ndarray:
        """Poses of the joint frames (``link_1`` .. ``link_n``), (n, 4, 4): joint frame i has its z axis
        on joint axis i and its origin at the foot of the common normal with axis i+1 (DH:
        ``F_(i-1) Tz(d_i) Rz(theta_i)``)."""
        return self._placements

    @cached_property
    def frames(self) -> np.ndarray:
        """The DH frames F0..Fn in the base frame, (n + 1, 4, 4) (the seed's Eq. 2)."""
        out = np.empty((self.arm.nq + 1, 4, 4))
        out[0] = np.eye(4)
        out[1:] = self._placements @ self.arm.tails
        return read_only(out, copy=False)

    def pose(self, frame: str) -> np.ndarray:
        """Pose (4x4, read-only) of a named frame in the base frame: ``F0`` .. ``Fn``, ``base``, the
        tool link (``tool0``), ``wcp``, a link (``link_3``) or an alias (``seed_F4``)."""
        kind, i = self.arm.frame(frame)
        if kind == "joint":
            return self._placements[i - 1]
        if i == self.arm.nq and "frames" not in self.__dict__:
            return self.fk
        return self.frames[i]

    @cached_property
    def fk(self) -> np.ndarray:
        """Pose (4x4, read-only) of the flange frame (tool0, the last DH frame) in the base frame."""
        if "frames" in self.__dict__:
            return self.frames[-1]
        if "_placements" in self.__dict__:
            last = self._placements[-1]
        else:  # only the last joint's frame
            self._place()
            last = self._data.oMi[self.arm.nq].np
        return read_only(last @ self.arm.tails[-1], copy=False)

    # ---- screws and Jacobians --------------------------------------------------------------

    def jacobian(
        self, frame: str = "base", point: str | None = None, angular_first: bool = False
    ) -> np.ndarray:
        """The 6 x n Jacobian of the flange's body in the axes of ``frame``, its linear rows the velocity
        of the origin of ``point`` (default: of ``frame``); rows ``[linear; angular]``, or the seed's
        ``[angular; linear]`` with ``angular_first``. See :func:`yumi_pin.jacobian`. A new array."""
        j = np.array(self._world)
        kind, i = self.arm.frame(frame)
        if not (kind == "dh" and i == 0):
            pose = self.pose(frame)
            rot, p = pose[:3, :3], pose[:3, 3]
            v, w = j[:3], j[3:]
            j = np.vstack([rot.T @ (v - cross3(p, w.T).T), rot.T @ w])
        if point is not None:
            origin = self.pose(frame)
            # v_p = v_o + omega x (p - o), all in the axes of `frame`.
            offset = origin[:3, :3].T @ (self.pose(point)[:3, 3] - origin[:3, 3])
            j[:3] -= cross3(offset, j[3:].T).T
        if angular_first:
            j = np.vstack([j[3:], j[:3]])
        return j

    def dimensionless_jacobian(self, length: float | None = None, angular_first: bool = False) -> np.ndarray:
        """:meth:`jacobian` about the base origin with its linear rows divided by ``length`` (m; default:
        the arm's characteristic length). A new array."""
        length = self.arm.length if length is None else positive(length, "length", "metres")
        if length < LENGTH_FLOOR:  # a subnormal length made infinities
            raise InputError(
                f"length must be a positive number of metres, at least {LENGTH_FLOOR:g}, got {length!r}"
            )
        j = np.array(self._world)
        j[:3] /= length
        return np.vstack([j[3:], j[:3]]) if angular_first else j

    @cached_property
    def screws(self) -> np.ndarray:
        """The joint screws ``[angular; linear / length]`` about the base origin, 6 x n, read-only:
        :meth:`dimensionless_jacobian` with ``angular_first=True``, the form every rank test reads."""
        return read_only(self.dimensionless_jacobian(angular_first=True), copy=False)

    @cached_property
    def screw_derivatives(self) -> np.ndarray:
        """``D[k, i] = d S_i / d q_k``, (n, n, 6), for the columns of :attr:`screws`: turning joint k
        moves the axes after it, ``d S_i/d q_k = [S_k, S_i]`` (the Lie bracket of the two twists,
        ``[w_k x w_i; w_k x v_i + v_k x w_i]``) for k < i, and 0 for k >= i. Read-only."""
        return read_only(brackets(self.screws), copy=False)

    @cached_property
    def joint_axes(self) -> tuple[Line, ...]:
        """The joint axis lines L1..Ln in the base frame (see :func:`yumi_pin.joint_axes`)."""
        return tuple(Line(direction=m[:3, 2], point=m[:3, 3]) for m in self._placements)

    def axes_in(self, frame: str) -> tuple[Line, ...]:
        """The joint axis lines expressed in ``frame``."""
        to_frame = np.linalg.inv(self.pose(frame))
        return tuple(Line(direction=m[:3, 2], point=m[:3, 3]) for m in to_frame @ self._placements)


def brackets(s: np.ndarray) -> np.ndarray:
    """``D[k, i] = [S_k, S_i]`` for k < i, else 0: the derivatives of the screws ``s`` (6 x n,
    ``[angular; linear]``, or a stack (..., 6, n)) with respect to the joint values, (n, n, 6) or
    (..., n, n, 6). The one implementation: the per-pose states and the stacked solves use it."""
    s = np.asarray(s, dtype=float)
    n = s.shape[-1]
    w, v = np.swapaxes(s[..., :3, :], -1, -2), np.swapaxes(s[..., 3:, :], -1, -2)
    wk, vk, wi, vi = w[..., :, None, :], v[..., :, None, :], w[..., None, :, :], v[..., None, :, :]
    bracket = np.concatenate([cross3(wk, wi), cross3(wk, vi) + cross3(vk, wi)], axis=-1)
    later = np.arange(n)[None, :] > np.arange(n)[:, None]
    return bracket * later[:, :, None]


def _check_model(model: object, arm: Arm) -> None:
    """``model`` is a Pinocchio model of ``arm``: its joints sit where the arm's DH table puts them."""
    if not isinstance(model, pin.Model):
        raise InputError(f"model must be a pinocchio.Model, got {type(model).__name__}")
    if model.nq != arm.nq:
        raise InputError(f"the model has {model.nq} joints, the arm {arm.name!r} {arm.nq}")
    placed = np.array([model.jointPlacements[i].homogeneous for i in range(1, arm.nq + 1)])
    if not np.allclose(placed, arm.joint_origins, rtol=0, atol=MODEL_MATCH_TOL):
        raise InputError(f"the model's joints are not where the DH table of the arm {arm.name!r} puts them")


def arm_and_q(q: ArrayLike | State, arm: Arm | str | None = None) -> tuple[Arm, np.ndarray]:
    """The arm and the joint values of ``q`` (a State, whose arm ``arm`` must be if given, or joint
    values of ``arm``, default YuMi), without computing anything."""
    if isinstance(q, State):
        _same_arm(q, arm)
        return q.arm, q.q
    arm = resolve(arm)
    return arm, arm.joint_vector(q)


def _same_arm(state: State, arm: Arm | str | None) -> None:
    if arm is not None and arm is not state.arm and resolve(arm) != state.arm:
        raise ArmMismatchError(f"the state is of the arm {state.arm.name!r}, not {resolve(arm).name!r}")


def as_state(q: ArrayLike | State, arm: Arm | str | None = None) -> State:
    """``q`` itself if it is a :class:`State` (of ``arm``, if one is given), else a new State of ``arm``."""
    if isinstance(q, State):
        _same_arm(q, arm)
        return q
    return State(q, arm)

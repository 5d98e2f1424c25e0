"""The joint axes as lines and the derivatives of the joint screws.

A joint axis is a :class:`yumi_pin.geometry.Line`; its Plücker coordinates ``[e; p x e]`` are the
seed's joint screw ``S_i = [e_i; e_i x r_i]`` (Eq. 4), so the columns of
``jacobian(q, frame, angular_first=True)`` are the Plücker vectors of the joint axes in that frame.
"""

from __future__ import annotations

import numpy as np
from numpy.typing import ArrayLike

from yumi_pin.arms import Arm
from yumi_pin.geometry import Line
from yumi_pin.kinematics.stacked import AxisStack, is_stack, stacked_axes
from yumi_pin.kinematics.state import State, as_state, brackets

__all__ = ["joint_axes", "screw_derivatives"]


def joint_axes(
    q: ArrayLike | State, frame: str = "base", *, arm: Arm | None = None
) -> tuple[Line, ...] | AxisStack:
    """The joint axis lines L1..Ln at ``q`` (radians), expressed in ``frame``.

    Directions are the positive joint rotation axes; the point of L_i is the origin of joint frame
    i (the foot of the common normal with axis i+1; for YuMi's L1 the shoulder point, for L7 the
    flange). ``frame`` is any frame accepted by :func:`yumi_pin.jacobian` (``"base"``, ``"F4"``, ...).
    For an (N, n) stack of poses, an :class:`yumi_pin.kinematics.stacked.AxisStack` of (N, n, 3)
    directions and points.
    """
    if is_stack(q):
        return stacked_axes(q, frame, arm=arm)
    state = as_state(q, arm)
    return state.joint_axes if frame == "base" else state.axes_in(frame)


def screw_derivatives(
    q: ArrayLike | State, length: float | None = None, *, arm: Arm | None = None
) -> np.ndarray:
    """``D[k, i] = d S_i / d q_k``, (n, n, 6), for the columns of
    :func:`yumi_pin.kinematics.dimensionless_jacobian` with ``angular_first=True`` (see
    :attr:`yumi_pin.State.screw_derivatives`)."""
    state = as_state(q, arm)
    if length is None:
        return np.array(state.screw_derivatives)
    return brackets(state.dimensionless_jacobian(length, angular_first=True))

"""Jacobians in any frame, their dimensionless form, and its singular values.

Each function takes joint values ``q`` (radians) or a :class:`yumi_pin.State`, and ``arm=`` (default
YuMi, or the state's arm), and returns new, writable arrays.
"""

from __future__ import annotations

import numpy as np
from numpy.typing import ArrayLike

from yumi_pin.arms import Arm
from yumi_pin.kinematics.stacked import is_stack, stacked_jacobian
from yumi_pin.kinematics.state import State, as_state
from yumi_pin.resolution import resolved
from yumi_pin.tolerances import RATIO_FLOOR

__all__ = ["dimensionless_jacobian", "jacobian", "singular_value_ratio", "singular_values"]


def jacobian(
    q: ArrayLike | State,
    frame: str = "base",
    point: str | None = None,
    angular_first: bool = False,
    *,
    arm: Arm | None = None,
) -> np.ndarray:
    """The 6 x n Jacobian of the end effector (the body carrying ``tool0``).

    Column i is the twist produced by a unit rate of joint i. It is expressed in the axes of
    ``frame`` (``"base"``/``"F0"``, ``"tool0"``/``"F7"``, any DH frame ``F0``..``Fn``, a link,
    ``wcp``, or ``"seed_F4"``), and its linear rows are the velocity of the point at the origin of
    ``point`` (default: the origin of ``frame``), so:

    - ``jacobian(q)``: screws about the base origin (Pinocchio's ``WORLD``);
    - ``jacobian(q, "tool0")``: the body Jacobian (``LOCAL`` at tool0);
    - ``jacobian(q, "base", point="tool0")``: velocity of the tool0 origin in base axes
      (``LOCAL_WORLD_ALIGNED``);
    - ``jacobian(q, "seed_F4", angular_first=True)``: the seed's Eq. (5), ``4J``, whose columns
      are Eqs. (7)-(13). The seed calls that frame F4, but it is the frame on joint axis 4, which
      is F3 in the DH indexing of the seed's Table 1 (``docs/classification.md``).

    Row order: Pinocchio's ``[linear; angular]`` (v then omega) by default. With
    ``angular_first=True`` the rows are ``[angular; linear]``, the seed's screw order
    ``[e_i; e_i x r_i]``, and every column is then the Plücker vector of the joint axis in that
    frame about that point. Units: m/rad (linear rows), rad/rad (angular rows).

    Args:
        q: joint values (rad), or a :class:`yumi_pin.State`.
        frame, point: frame names (``yumi_pin.YUMI.frame_names``).
        angular_first: the seed's row order.
        arm: the arm (default YuMi, or the state's).

    Returns:
        A new 6 x n array (YuMi: 6x7); for an (N, n) stack of poses, (N, 6, n), computed without a
        loop over poses (:mod:`yumi_pin.kinematics.stacked`).
    """
    if is_stack(q):
        return stacked_jacobian(q, frame, point, angular_first, arm=arm)
    return as_state(q, arm).jacobian(frame, point, angular_first)


def dimensionless_jacobian(
    q: ArrayLike | State, length: float | None = None, angular_first: bool = False, *, arm: Arm | None = None
) -> np.ndarray:
    """The Jacobian with screws about the base origin and its linear rows divided by ``length``.

    Default length: the arm's characteristic length (YuMi: the forearm f). Rows
    ``[linear; angular]``, or the seed's ``[angular; linear]`` with ``angular_first=True``. All
    entries are then dimensionless, so singular values and minors can be compared across rows;
    their values depend on ``length`` and on the reference point, their zeros (rank, null space,
    sign of a minor) do not.
    """
    return as_state(q, arm).dimensionless_jacobian(length, angular_first)


def singular_values(
    q: ArrayLike | State, length: float | None = None, *, arm: Arm | None = None
) -> np.ndarray:
    """Singular values (descending, (6,)) of :func:`dimensionless_jacobian`.

    Their ratios depend on ``length`` (default: the arm's characteristic length) and on the
    reference point; the rank does not.
    """
    return np.linalg.svd(as_state(q, arm).dimensionless_jacobian(length), compute_uv=False)


def singular_value_ratio(
    q: ArrayLike | State, length: float | None = None, *, arm: Arm | None = None
) -> float:
    """Smallest over largest singular value of :func:`singular_values`: 0 at a singularity.

    A ratio below :data:`yumi_pin.tolerances.RATIO_FLOOR` (1e-12) is rounding and is returned as
    0.0 (:func:`yumi_pin.resolution.resolved`), so an exactly singular pose gives 0.0 on every machine.
    """
    s = singular_values(q, length, arm=arm)
    return resolved(s[-1] / s[0], RATIO_FLOOR)

"""The arm angle in the seed's and in RobotStudio's convention, its gradient and the augmented Jacobian.

Both conventions measure how the arm plane (normal: the elbow axis ``h4``, for YuMi joint axis 4,
the z of F3) is turned about the line from the shoulder point S (for YuMi the origin of ``link_1``:
F0 moved by d along axis 1) to the wrist centre point W (for YuMi the origin of F6, the WCP),
relative to a reference plane through S and W that contains the reference direction ``e_r``. What
S, W and h4 are is data of the arm (:class:`yumi_pin.arms.ArmAngleSpec`). All vectors are in the
base frame F0; angles are in radians.

- ``convention="abb"`` (RobotStudio; Elias & Wen, arXiv 2505.23111; docs/sources.md):
  ``psi = atan2(-(e_SW x (e_SW x e_r)) . h4, -(e_SW x e_r) . h4)``, the right-handed angle about
  ``e_SW = (W - S)/|W - S|`` from ``x = (e_r x e_SW)/|e_r x e_SW|`` to the projection of h4 on the
  plane normal to ``e_SW``. Continuous wherever it is defined. Undefined (representation
  singularity) where ``e_SW`` is parallel to ``e_r`` or to ``h4``.
- ``convention="seed"`` (the seed's Eqs. 14-15): ``phi = atan2(sign(h4 . e_r) |n x h4|, n . h4)``
  with ``n`` the unit normal of the reference plane. For ``reference="axis1"`` this is the seed
  exactly, ``n = (e0 x w)/|e0 x w|`` with ``w`` the position of the WCP. For another reference
  direction yumi-pin takes the plane through S and W that contains ``e_r`` (the generalisation the
  seed describes): ``n = (e_r x (W - S))/|e_r x (W - S)|``. Since S lies on axis 1, ``"axis1"``
  and ``"z"`` give the same number. Undefined where ``W - S`` is parallel to ``e_r``. The sign
  factor makes it jump where ``h4 . e_r`` changes sign.

The two agree exactly when h4 is perpendicular to SW (then ``|n x h4|`` is the ``y`` component
and ``sign(h4 . e_r)`` its sign); see ``docs/arm-angle.md``.

Reference directions: ``"z"`` and ``"y"`` are world axes and ``"axis1"`` is joint axis 1.
yumi-pin takes the world frame to be the base frame (RobotStudio's default for an IRB 14050 on a
table), so ``"z"`` and ``"axis1"`` are the same direction; for another mounting pass the world
axis, expressed in the base frame, as a 3-vector.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np
from numpy.typing import ArrayLike

from yumi_pin.arms import Arm
from yumi_pin.errors import ArmAngleError, InputError, RepresentationSingularityError
from yumi_pin.geometry import cross3
from yumi_pin.immutable import read_only
from yumi_pin.kinematics import State, as_state
from yumi_pin.kinematics.stacked import is_stack
from yumi_pin.redundancy.conventions import (
    CONVENTIONS,
    REFERENCES,
    convention_of,
    is_axis1,
    reference_direction,
)
from yumi_pin.redundancy.stacked import angle_formula, stacked_arm_angle
from yumi_pin.tolerances import REPRESENTATION_TOL, SEED_SIGN_TOL
from yumi_pin.vocabulary import Convention

__all__ = [
    "CONVENTIONS",
    "REFERENCES",
    "ArmAngleGeometry",
    "arm_angle",
    "arm_angle_geometry",
    "arm_angle_jacobian",
    "augmented_jacobian",
    "convention_of",
    "reference_direction",
    "representation_measure",
]


@dataclass(frozen=True, eq=False)
class ArmAngleGeometry:
    """The points and directions the arm angle is made of (base frame, metres).

    ``shoulder`` S, ``wcp`` W, ``h4`` (unit, the elbow axis: YuMi's joint axis 4), ``reference``
    (unit ``e_r``), ``normal``: unit normal of the reference plane (``x`` of the ABB convention, ``n``
    of the seed's Eq. 15; ``None`` where the plane is undefined), ``axes``/``points`` (n, 3): the
    joint axis directions and a point on each (the z axes and origins of F0..F(n-1)), for derivatives;
    ``shoulder_joint``, ``elbow_axis``, ``wcp_frame``: where S, h4 and W come from (the arm's
    :class:`yumi_pin.arms.ArmAngleSpec` and WCP). Arrays are read-only.
    """

    shoulder: np.ndarray
    wcp: np.ndarray
    h4: np.ndarray
    reference: np.ndarray
    normal: np.ndarray | None
    axes: np.ndarray
    points: np.ndarray
    shoulder_joint: int = 1
    elbow_axis: int = 4
    wcp_frame: int = 6

    def __post_init__(self) -> None:
        for name in ("shoulder", "wcp", "h4", "reference", "normal", "axes", "points"):
            object.__setattr__(self, name, read_only(getattr(self, name)))

    @property
    def e_sw(self) -> np.ndarray:
        """Unit vector from the shoulder point to the WCP."""
        u = self.wcp - self.shoulder
        return u / np.linalg.norm(u)


def _spec(arm: Arm):
    if arm.arm_angle is None or arm.wcp is None:
        raise InputError(f"the arm {arm.name!r} has no arm angle (no ArmAngleSpec and WCP)")
    return arm.arm_angle


def arm_angle_geometry(
    q: ArrayLike | State, reference: str | ArrayLike = "z", *, arm: Arm | None = None
) -> ArmAngleGeometry:
    """S, W, h4, e_r and the reference-plane normal at ``q`` (radians); see :class:`ArmAngleGeometry`."""
    e_r = reference_direction(reference)
    state = as_state(q, arm)
    spec = _spec(state.arm)
    dh = state.frames
    s = state.placements[spec.shoulder_joint - 1][:3, 3]  # on axis k, d_k from the origin of F(k-1)
    w, h4 = dh[state.arm.wcp][:3, 3], dh[spec.elbow_axis - 1][:3, 2]  # joint axis i is z of F(i-1)
    m = cross3(e_r, w - s)
    norm = np.linalg.norm(m)
    return ArmAngleGeometry(
        shoulder=s,
        wcp=w,
        h4=h4,
        reference=e_r,
        normal=m / norm if norm > 0 else None,
        axes=dh[:-1, :3, 2],
        points=dh[:-1, :3, 3],
        shoulder_joint=spec.shoulder_joint,
        elbow_axis=spec.elbow_axis,
        wcp_frame=state.arm.wcp,
    )


def _measure(g: ArmAngleGeometry, convention: Convention, reference: str | ArrayLike) -> tuple[float, str]:
    e = g.e_sw
    plane = float(np.linalg.norm(cross3(e, g.reference)))
    along = "the line from the shoulder to the WCP is parallel to the reference direction"
    if convention == Convention.SEED:
        base, _ = _seed_base(g, reference)
        if base is not None:  # axis 1, with S off it: Eq. (15)'s plane holds axis 1 and the WCP
            return float(np.linalg.norm(cross3(base / np.linalg.norm(base), g.reference))), (
                "the WCP is on joint axis 1"
            )
        return plane, along
    elbow = float(np.linalg.norm(cross3(e, g.h4)))
    if elbow < plane:
        return elbow, f"joint axis {g.elbow_axis} is parallel to the line from the shoulder to the WCP"
    return plane, along


def representation_measure(
    q: ArrayLike | State, convention: str = "abb", reference: str | ArrayLike = "z", *, arm: Arm | None = None
) -> float:
    """How far ``q`` is from the representation singularity: a sine, 0 where the arm angle is undefined.

    ``abb``: the smaller of ``|e_SW x e_r|`` and ``|e_SW x h4|``; ``seed``: ``|e_SW x e_r|``
    (for ``"axis1"``: the WCP on axis 1).
    """
    convention = convention_of(convention)
    return _measure(arm_angle_geometry(q, reference, arm=arm), convention, reference)[0]


def _checked(q, convention: str, reference, arm) -> tuple[ArmAngleGeometry, Convention, State]:
    convention = convention_of(convention)
    state = as_state(q, arm)
    g = arm_angle_geometry(state, reference)
    measure, reason = _measure(g, convention, reference)
    if measure < REPRESENTATION_TOL:
        raise RepresentationSingularityError(
            f"the arm angle ({convention} convention) is undefined at this pose: {reason} "
            f"(sine {measure:.1e} < {REPRESENTATION_TOL:g})",
            measure,
            reason,
        )
    return g, convention, state


def _seed_base(g: ArmAngleGeometry, reference: str | ArrayLike) -> tuple[np.ndarray | None, bool]:
    """For the seed's axis 1 with S off axis 1, the vector w its Eq. (15) takes (the WCP from the base
    origin, on axis 1), else None; and whether the seed's plane is the one through axis 1 and W."""
    if not is_axis1(reference):
        return None, False
    off_axis = float(np.linalg.norm(cross3(g.reference, g.shoulder))) > 1e-12 * max(
        1.0, np.linalg.norm(g.shoulder)
    )
    return (g.wcp if off_axis else None), True


def _seed_parts(g: ArmAngleGeometry, reference: str | ArrayLike) -> tuple[np.ndarray, bool]:
    # The seed's Eq. (15) uses the WCP's position vector w (axis 1 passes through the base origin).
    # Where S lies on axis 1 (YuMi) that plane is the one through S and W containing e_r, which is
    # what yumi-pin takes for every other reference direction.
    _, axis1 = _seed_base(g, reference)
    base = g.wcp if axis1 else g.wcp - g.shoulder
    return cross3(g.reference, base), axis1


def arm_angle(
    q: ArrayLike | State, convention: str = "abb", reference: str | ArrayLike = "z", *, arm: Arm | None = None
) -> float:
    """The arm angle at ``q``.

    Args:
        q: joint values (rad), or a :class:`yumi_pin.State`.
        convention: ``"abb"`` (RobotStudio) or ``"seed"`` (Eqs. 14-15); a :class:`Convention`.
        reference: ``"z"``, ``"y"``, ``"axis1"`` or a 3-vector in the base frame (any length; see
            the module docstring).
        arm: the arm (default YuMi, or the state's); it must have an arm angle.

    Returns:
        The angle in radians, in (-pi, pi]. For an (N, n) stack of poses, an (N,) array
        (:mod:`yumi_pin.redundancy.stacked`, no loop over poses), NaN where it is undefined.

    Raises:
        RepresentationSingularityError: where the angle is undefined (a ``ValueError``; one pose).
    """
    if is_stack(q):
        return stacked_arm_angle(q, convention, reference, arm=arm)
    g, convention, _ = _checked(q, convention, reference, arm)
    # the one formula of both conventions (:func:`yumi_pin.redundancy.stacked.angle_formula`)
    return float(angle_formula(g.shoulder, g.wcp, g.h4, g.reference, convention, is_axis1(reference)))


def _rates(g: ArmAngleGeometry) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """d W / dq, d S / dq and d h4 / dq, each (3, n): W rides on the link of the WCP's frame, S (on
    axis k) on link k - 1, the elbow axis (joint axis k, z of F(k-1)) on link k - 1."""
    n = len(g.axes)
    dw, ds, dh = np.zeros((3, n)), np.zeros((3, n)), np.zeros((3, n))
    for i in range(g.wcp_frame):
        dw[:, i] = cross3(g.axes[i], g.wcp - g.points[i])
    for i in range(g.shoulder_joint - 1):
        ds[:, i] = cross3(g.axes[i], g.shoulder - g.points[i])
    for i in range(g.elbow_axis - 1):
        dh[:, i] = cross3(g.axes[i], g.h4)
    return dw, ds, dh


def arm_angle_jacobian(
    q: ArrayLike | State, convention: str = "abb", reference: str | ArrayLike = "z", *, arm: Arm | None = None
) -> np.ndarray:
    """The gradient ``d psi / dq`` (1 x n, rad/rad) of :func:`arm_angle`, analytic.

    Raises :class:`RepresentationSingularityError` where the angle is undefined and, for the seed's
    convention, :class:`ArmAngleError` where it is not differentiable (h4 along the reference-plane
    normal, where its sign factor flips).
    """
    g, convention, state = _checked(q, convention, reference, arm)
    n_q = state.arm.nq
    dw, ds, dh = _rates(g)
    du = dw - ds  # d(W - S)/dq
    if convention == Convention.ABB:
        u = g.wcp - g.shoulder
        r = np.linalg.norm(u)
        e = u / r
        de = (du - np.outer(e, e @ du)) / r
        e_r, h4 = g.reference, g.h4
        x = -cross3(e, e_r) @ h4
        y = e_r @ h4 - (e @ e_r) * (e @ h4)
        dx = -(cross3(de.T, e_r) @ h4) - cross3(e, e_r) @ dh
        dy = e_r @ dh - (e_r @ de) * (e @ h4) - (e @ e_r) * (h4 @ de + e @ dh)
        return ((x * dy - y * dx) / (x * x + y * y)).reshape(1, n_q)
    m, axis1 = _seed_parts(g, reference)
    mn = np.linalg.norm(m)
    n = m / mn
    c = n @ g.h4
    s = np.sign(g.h4 @ g.reference)
    sine = np.sqrt(max(0.0, 1.0 - c * c))
    if s == 0 or sine < SEED_SIGN_TOL:
        raise ArmAngleError(
            f"the seed's arm angle is not differentiable here: joint axis {g.elbow_axis} is perpendicular "
            "to the reference direction (h4 . e_r = 0), where the sign factor of Eq. (14) flips"
        )
    dm = cross3(g.reference, (dw if axis1 else du).T).T  # e_r x d(base)
    dn = (dm - np.outer(n, n @ dm)) / mn
    dc = g.h4 @ dn + n @ dh
    return (-s * dc / sine).reshape(1, n_q)


def augmented_jacobian(
    q: ArrayLike | State,
    convention: str = "abb",
    reference: str | ArrayLike = "z",
    frame: str = "base",
    point: str | None = None,
    *,
    arm: Arm | None = None,
) -> np.ndarray:
    """The (n + 1) x n matrix ``[J; d psi/dq]`` (7x7 for YuMi): :func:`yumi_pin.jacobian` (``frame``,
    ``point``, rows ``[linear; angular]``) with the arm-angle gradient as its last row. Singular where
    the pose and the arm angle cannot be controlled independently (a kinematic or an algorithmic
    singularity)."""
    state = as_state(q, arm)
    return np.vstack([state.jacobian(frame, point), arm_angle_jacobian(state, convention, reference)])

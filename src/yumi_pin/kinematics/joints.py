"""Joint vectors: checking them, the joint limits, the plain DH product (the reference the
Pinocchio model is checked against), and the vendor's axis order. Each function takes ``arm=``
(default YuMi, or the state's).

The vendor's order. yumi-pin's joint values are in chain order (YuMi: the seed's q1..q7). ABB
numbers YuMi's axes differently, and a FlexPendant or a RAPID ``jointtarget`` lists them in its
order: axes 1..6 (``rax_1``..``rax_6``), then axis 7 in the first external axis (``eax_a``). Seed
joint 3 is ABB axis 7, seed joints 4..7 are ABB axes 3..6. :func:`from_abb` and :func:`to_abb`
convert (radians both ways, one pose or a stack); the permutation is the arm's
:attr:`yumi_pin.Arm.vendor_order`, read from each joint's ``vendor_axis`` (for an arm numbered like
its vendor, such as the iiwa, it is the identity).
"""

from __future__ import annotations

import warnings
from typing import NamedTuple

import numpy as np
from numpy.typing import ArrayLike

from yumi_pin.arms import Arm, resolve
from yumi_pin.errors import InputError
from yumi_pin.kinematics.state import State, arm_and_q
from yumi_pin.validation import bounded_joints, real_array

__all__ = [
    "AbbJoints",
    "abb_axis_names",
    "as_joint_vector",
    "from_abb",
    "from_abb_order",
    "to_abb",
    "to_abb_order",
    "within_limits",
]

#: ABB's robot group holds axes 1..6; axes 7..12 are the external axes eax_a..eax_f.
_ROBOT_AXES = 6
_EXTERNAL = "abcdef"


def as_joint_vector(q: ArrayLike | State, *, arm: Arm | None = None) -> np.ndarray:
    """``q`` as a float array of the arm's joint values (YuMi: 7); ``ValueError`` saying what is wrong."""
    return arm_and_q(q, arm)[1]


def within_limits(q: ArrayLike | State, tol: float = 0.0, *, arm: Arm | None = None) -> bool:
    """True when every joint value of ``q`` (rad) lies within its limit, widened by ``tol`` radians."""
    arm, q = arm_and_q(q, arm)
    return arm.within_limits(q, tol)


def dh_frames(q: ArrayLike | State, *, arm: Arm | None = None) -> np.ndarray:
    """Deprecated: :func:`yumi_pin.kinematics.frames` (the DH frames F0..Fn; one pose or a stack).
    The plain DH product, independent of Pinocchio, is :meth:`yumi_pin.Arm.dh_frames`."""
    warnings.warn(
        "yumi_pin.kinematics.dh_frames is yumi_pin.kinematics.frames now (one function for the DH "
        "frames; Arm.dh_frames is the plain DH product)",
        DeprecationWarning,
        stacklevel=2,
    )
    arm, q = arm_and_q(q, arm)
    return arm.dh_frames(q)


# ---- the vendor's (ABB's) axis order ---------------------------------------------------------


class AbbJoints(NamedTuple):
    """Joint values in ABB's order, as :func:`to_abb` returns them and :func:`from_abb` takes them
    (``from_abb(*to_abb(q)) == q``), radians.

    - ``axes_1_to_6``: ABB axes 1..6 (RAPID's ``rax_1``..``rax_6``), shape (6,) for one pose or
      (N, 6) for a stack (an arm of fewer than six axes: (k,) or (N, k));
    - ``eax_a``: ABB axis 7 (RAPID's ``eax_a``; YuMi's seed joint 3): a float for one pose, (N,)
      for a stack; None for an arm of six axes or fewer.
    """

    axes_1_to_6: np.ndarray
    eax_a: float | np.ndarray | None


def abb_axis_names(arm: Arm | None = None) -> tuple[str, ...]:
    """The RAPID jointtarget field of each of the arm's axes, in ABB's axis order: ``rax_1`` ..
    ``rax_6``, then ``eax_a`` .. ``eax_f`` for axes 7..12 (YuMi: ``rax_1``..``rax_6``, ``eax_a``).

    ``ValueError`` for an arm without a vendor axis order (:attr:`yumi_pin.Arm.vendor_order`) or
    with more than 12 axes.
    """
    arm = resolve(arm)
    arm.vendor_order  # noqa: B018 -- raises ValueError for an arm without one
    if arm.nq > _ROBOT_AXES + len(_EXTERNAL):
        raise InputError(f"the arm {arm.name!r} has {arm.nq} axes; a RAPID jointtarget holds at most 12")
    return tuple(
        f"rax_{k}" if k <= _ROBOT_AXES else f"eax_{_EXTERNAL[k - _ROBOT_AXES - 1]}"
        for k in range(1, arm.nq + 1)
    )


def to_abb_order(q: ArrayLike | State, *, arm: Arm | None = None) -> np.ndarray:
    """``q`` (rad, chain order; (n,) or (N, n), or a State) as one array in ABB's axis order, axis 1
    first (YuMi: ``[q1, q2, q4, q5, q6, q7, q3]``, i.e. ``rax_1``..``rax_6``, ``eax_a``), radians.

    ``ValueError`` for a wrong shape, non-finite values, a dtype that is not real numbers (complex,
    object, strings, bools), or an arm without a vendor axis order.
    """
    arm, values = _joint_values(q, arm)
    return values[..., list(arm.vendor_order)]


def from_abb_order(values: ArrayLike, *, arm: Arm | None = None) -> np.ndarray:
    """The inverse of :func:`to_abb_order`: joint values in ABB's axis order ((n,) or (N, n), axis 1
    first, radians) as ``q`` in chain order (YuMi: the seed's q1..q7), radians, same shape."""
    arm = resolve(arm)
    names = abb_axis_names(arm)
    arr = _stack(values, "values", arm.nq, f"values in ABB's axis order ({', '.join(names)})", names)
    return arr[..., [j.vendor_axis - 1 for j in arm.joints]]


def from_abb(axes_1_to_6: ArrayLike, eax_a: ArrayLike | None = None, *, arm: Arm | None = None) -> np.ndarray:
    """Joint values read in ABB's order (a FlexPendant, a RAPID jointtarget) as ``q`` in chain order.

    Args:
        axes_1_to_6: ABB axes 1..6 (``rax_1``..``rax_6``), radians: (6,) for one pose or (N, 6)
            for N poses (an arm of k < 6 axes: (k,) or (N, k)).
        eax_a: ABB axis 7 (``eax_a``; YuMi's seed joint q3), radians: a number for one pose, (N,)
            for N poses; required for an arm of seven axes, None (left out) for one of six or fewer.
        arm: the arm (default YuMi); its :attr:`yumi_pin.Arm.vendor_order` is the permutation.

    Returns:
        ``q`` (rad) in chain order, (n,) or (N, n): for YuMi the seed's q1..q7, so
        ``q = (a1, a2, eax_a, a3, a4, a5, a6)``.

    Raises ``ValueError`` saying what is wrong: a shape, a non-finite value (naming the axis), a
    dtype that is not real numbers (complex, object, strings, bools), a missing or extra
    ``eax_a``, an arm without a vendor axis order or with more than seven axes. Degrees: convert
    first (``np.radians``).
    """
    arm = _abb_arm(arm)
    names = abb_axis_names(arm)
    robot = min(arm.nq, _ROBOT_AXES)
    what = f"ABB axes 1..{robot} ({', '.join(names[:robot])})"
    axes = _stack(axes_1_to_6, "axes_1_to_6", robot, what, names[:robot])
    if arm.nq <= _ROBOT_AXES:
        if eax_a is not None:
            raise InputError(f"the arm {arm.name!r} has {arm.nq} axes, no axis 7: leave out eax_a")
        return from_abb_order(axes, arm=arm)
    if eax_a is None:
        raise InputError(f"the arm {arm.name!r} has an axis 7: give eax_a (ABB axis 7, radians)")
    ext = _real(eax_a, "eax_a")
    if ext.shape != axes.shape[:-1]:
        want = "one number" if axes.ndim == 1 else f"({len(axes)},) numbers, one per pose,"
        raise InputError(
            f"eax_a must be {want} to go with axes_1_to_6 of shape {axes.shape}, got shape {ext.shape}"
        )
    _finite(ext, "eax_a", None)
    _bounded(ext, "eax_a", None)
    return from_abb_order(np.concatenate([axes, ext[..., None]], axis=-1), arm=arm)


def to_abb(q: ArrayLike | State, *, arm: Arm | None = None) -> AbbJoints:
    """``q`` (rad, chain order: YuMi's q1..q7; (n,) or (N, n), or a State) in ABB's order, radians.

    Returns:
        :class:`AbbJoints` ``(axes_1_to_6, eax_a)``: ABB axes 1..6, (6,) or (N, 6), and ABB axis 7
        (a float for one pose, (N,) for a stack, None for an arm of six axes or fewer). For YuMi,
        ``axes_1_to_6 = (q1, q2, q4, q5, q6, q7)`` and ``eax_a = q3``. Degrees, as a jointtarget
        shows them: ``np.degrees`` of each.

    Raises ``ValueError`` as :func:`from_abb` does.
    """
    arm = _abb_arm(q.arm if isinstance(q, State) and arm is None else arm)
    values = to_abb_order(q, arm=arm)
    robot = min(arm.nq, _ROBOT_AXES)
    axes = values[..., :robot].copy()
    if arm.nq <= _ROBOT_AXES:
        return AbbJoints(axes, None)
    ext = values[..., robot]
    return AbbJoints(axes, float(ext) if ext.ndim == 0 else ext.copy())


def _abb_arm(arm: Arm | None) -> Arm:
    """The arm, checked to have an ABB order of at most seven axes (axes 1..6 and eax_a)."""
    arm = resolve(arm)
    arm.vendor_order  # noqa: B018 -- raises ValueError for an arm without one
    if arm.nq > _ROBOT_AXES + 1:
        raise InputError(
            f"from_abb and to_abb take ABB axes 1..6 and eax_a; the arm {arm.name!r} has {arm.nq} axes "
            "(use to_abb_order and from_abb_order)"
        )
    return arm


def _joint_values(q: ArrayLike | State, arm: Arm | None) -> tuple[Arm, np.ndarray]:
    """The arm and the joint values (rad, chain order) of ``q``: a State, (n,) or (N, n)."""
    if isinstance(q, State):
        return arm_and_q(q, arm)
    arm = resolve(arm)
    names = tuple(f"q{i}" for i in range(1, arm.nq + 1))
    return arm, _stack(q, "q", arm.nq, f"joint values ({names[0]}..{names[-1]})", names)


def _real(value: object, name: str) -> np.ndarray:
    """``value`` as a float array; ``ValueError`` unless it holds real numbers (no complex, object,
    strings or bools: ``np.asarray(..., dtype=float)`` would take a string or drop an imaginary part)."""
    return real_array(value, name)


def _stack(value: object, name: str, width: int, what: str, labels: tuple[str, ...]) -> np.ndarray:
    """``value`` as a float (width,) or (N, width) array of finite numbers, or a ``ValueError``."""
    arr = _real(value, name)
    if arr.ndim not in (1, 2) or arr.shape[-1] != width:
        raise InputError(
            f"{name} must be {width} {what}, or an (N, {width}) stack of them; got shape {arr.shape}"
        )
    _finite(arr, name, labels)
    _bounded(arr, name, labels)
    return arr


def _finite(arr: np.ndarray, name: str, labels: tuple[str, ...] | None) -> None:
    bad = ~np.isfinite(arr)
    if not bad.any():
        return
    where = tuple(int(i) for i in np.argwhere(bad)[0])
    at = f"{name}[{', '.join(map(str, where))}]" if where else name
    label = f" ({labels[where[-1]]})" if labels and where else ""
    raise InputError(f"{at}{label} is {arr[where]}: joint values must be finite numbers (radians)")


def _bounded(arr: np.ndarray, name: str, labels: tuple[str, ...] | None) -> None:
    def where(ix: tuple[int, ...]) -> str:
        at = f"{name}[{', '.join(map(str, ix))}]" if ix else name
        return at + (f" ({labels[ix[-1]]})" if labels and ix else "")

    bounded_joints(arr, where)

"""Checks of an arm's data: what makes an :class:`yumi_pin.arms.Arm` inconsistent, and reading the
DH rows and per-joint values given to :meth:`yumi_pin.arms.Arm.from_dh` (each error names the row or
the argument)."""

from __future__ import annotations

import math
from collections.abc import Sequence

import numpy as np
from numpy.typing import ArrayLike

from yumi_pin.arms.catalogue import CaseCatalogue
from yumi_pin.arms.dh import DHRow
from yumi_pin.arms.parts import ArmAngleSpec, CoincidentAxes, Joint
from yumi_pin.errors import InputError

__all__ = ["dh_rows", "per_joint", "problems"]


def _index(value: object, low: int, high: int) -> bool:
    return isinstance(value, int | np.integer) and not isinstance(value, bool) and low <= value <= high


def problems(arm) -> list[str]:  # an Arm (arm.py imports this module)
    """What makes ``arm`` inconsistent (empty when nothing does)."""
    if not isinstance(arm.name, str) or not arm.name:
        return ["the name must be a non-empty string"]
    if not isinstance(arm.dh, tuple) or not all(isinstance(r, DHRow) for r in arm.dh):
        return ["dh must be a tuple of DHRow"]
    if not isinstance(arm.joints, tuple) or not all(isinstance(j, Joint) for j in arm.joints):
        return ["joints must be a tuple of Joint"]
    n = len(arm.dh)
    problems = []
    if n < 1 or len(arm.joints) != n:
        problems.append(f"{len(arm.joints)} joints for {n} DH rows")
    numbers = list(range(1, n + 1))
    if [r.joint for r in arm.dh] != numbers or [j.number for j in arm.joints] != numbers:
        problems.append("DH rows and joints must be numbered 1..n in chain order")
    for j in arm.joints:
        if not (j.lower <= j.upper) or not (math.isfinite(j.velocity) and j.velocity > 0):
            problems.append(f"joint {j.number}: limits must be lower <= upper and the speed positive")
    names = [j.name for j in arm.joints]
    links = {arm.base_link, arm.tool_link, "wcp", *(f"link_{i}" for i in numbers)}
    if len(set(names)) != n or links & set(names) or len({j.vendor_axis for j in arm.joints}) != n:
        problems.append("joint names and vendor axes must be unique, and no joint named like a link")
    values = [v for r in arm.dh for v in (r.theta_offset, r.d, r.a, r.alpha)] + [arm.length]
    if not all(isinstance(v, int | float) and math.isfinite(v) for v in values) or not arm.length > 0:
        problems.append("DH values must be finite numbers and the characteristic length positive")
    if arm.wcp is not None and not _index(arm.wcp, 1, n):
        problems.append(f"wcp must be a DH frame 1..{n}")
    for label, spec in (("shoulder", arm.shoulder), ("wrist", arm.wrist)):
        if spec is not None and not (
            isinstance(spec, CoincidentAxes) and all(_index(k, 1, n) for k in (spec.joint, *spec.axes))
        ):
            problems.append(f"{label} must be CoincidentAxes of joints 1..{n}")
    if arm.redundant_joint is not None and not _index(arm.redundant_joint, 1, n):
        problems.append(f"redundant_joint must be 1..{n}")
    spec = arm.arm_angle
    if spec is not None and not (
        isinstance(spec, ArmAngleSpec)
        and arm.wcp is not None
        and _index(spec.shoulder_joint, 1, n)
        and _index(spec.elbow_axis, 1, n)
    ):
        problems.append("an arm angle needs an ArmAngleSpec of joints 1..n and a wcp")
    builtin = {"base", arm.base_link, arm.tool_link, "wcp", *(f"F{i}" for i in range(n + 1)), *links}
    for alias in arm.frame_aliases:
        if not (isinstance(alias, tuple) and len(alias) == 2 and isinstance(alias[0], str)):
            problems.append(f"a frame alias must be (name, DH frame index), got {alias!r}")
        elif alias[0] in builtin or not _index(alias[1], 0, n):
            problems.append(f"frame alias {alias[0]!r}: a new name for a DH frame 0..{n}")
    if arm.cases is not None:
        if not isinstance(arm.cases, CaseCatalogue):
            problems.append("cases must be a CaseCatalogue or None")
        else:
            for case in arm.cases:
                if any(not 1 <= k <= n for c in case.circuits for k in c):
                    problems.append(f"case {case.name}: a circuit names a joint outside 1..{n}")
    posture = arm.reference_posture
    if posture is not None and not (
        isinstance(posture, tuple)
        and len(posture) == len(arm.joints)
        and all(isinstance(v, int | float) and math.isfinite(v) for v in posture)
        and all(j.lower <= v <= j.upper for j, v in zip(arm.joints, posture, strict=False))
    ):
        problems.append(f"reference_posture must be {n} finite joint values (rad) within the limits")
    return problems


def _rows(rows: object) -> list:
    if isinstance(rows, str | bytes) or not isinstance(rows, Sequence | np.ndarray):
        raise InputError(f"DH rows must be a sequence of (theta_offset, d, a, alpha), got {rows!r}")
    if len(rows) == 0:
        raise InputError("an arm needs at least one DH row")
    return list(rows)


def _row(row: object, i: int) -> DHRow:
    """Row ``i`` (1-based) as a :class:`DHRow`: a DHRow, or four numbers (theta_offset, d, a, alpha)."""
    if isinstance(row, DHRow):
        values = (row.theta_offset, row.d, row.a, row.alpha)
    elif isinstance(row, str | bytes):
        raise InputError(f"DH row {i}: expected four numbers (theta_offset, d, a, alpha), got {row!r}")
    else:
        try:
            values = tuple(float(v) for v in row)  # type: ignore[union-attr]
        except (TypeError, ValueError):
            raise InputError(
                f"DH row {i}: expected four numbers (theta_offset, d, a, alpha), got {row!r}"
            ) from None
        if len(values) != 4:
            raise InputError(f"DH row {i}: expected (theta_offset, d, a, alpha), got {len(values)} values")
    return DHRow(i, *values)


def per_joint(values: ArrayLike, n: int, what: str) -> list[float]:
    """One finite float per joint (a single number is repeated); ``ValueError`` naming ``what``."""
    try:
        arr = np.asarray(values)
        if np.iscomplexobj(arr) or arr.dtype.kind not in "iuf":
            raise TypeError
        arr = arr.astype(float)
    except (TypeError, ValueError):
        raise InputError(f"{what}: expected {n} real numbers, got {values!r}") from None
    if arr.ndim == 0:
        arr = np.full(n, float(arr))
    if arr.shape != (n,) or not np.all(np.isfinite(arr)):
        raise InputError(f"{what}: expected {n} finite values, got {arr.tolist()!r}")
    return [float(v) for v in arr]


def dh_rows(rows: object) -> tuple[DHRow, ...]:
    """``rows`` (DHRow objects or four numbers each) as DH rows numbered 1..n."""
    return tuple(_row(r, i) for i, r in enumerate(_rows(rows), start=1))

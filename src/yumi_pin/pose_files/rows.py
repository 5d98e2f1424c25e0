"""What a pose file's rows are: the columns a header names, the checks of a row, the error.

Shared by the CSV and ``.npy`` readers of :mod:`yumi_pin.pose_files`.
"""

from __future__ import annotations

import math
from collections.abc import Sequence
from dataclasses import dataclass

import numpy as np

from yumi_pin.arms import Arm
from yumi_pin.errors import InputError
from yumi_pin.kinematics.joints import abb_axis_names, from_abb_order
from yumi_pin.validation import MAX_JOINT

__all__ = [
    "ABB_NAME",
    "Columns",
    "PoseChunk",
    "PoseFileError",
    "columns",
    "first_bad",
    "from_abb",
    "joint_bound",
    "not_finite",
    "too_large",
]

#: How the callers spell the ``abb`` switch in messages (the command line says ``--abb``).
ABB_NAME: str = "abb=True"


class PoseFileError(InputError):
    """A pose file that cannot be read as poses; the message names the file, and the line (``.csv``,
    1-based) or row (``.npy``, 0-based) where there is one."""


def joint_bound(radians: bool) -> float:
    """The largest joint value taken (:data:`yumi_pin.validation.MAX_JOINT`), in radians or degrees."""
    return MAX_JOINT if radians else math.degrees(MAX_JOINT)


def too_large(name: str, value: float, radians: bool) -> str:
    """What is wrong with a joint value beyond :func:`joint_bound`, in the unit it was typed in."""
    unit = "radians" if radians else "degrees"
    return (
        f"{name} = {value:g} {unit} is beyond +-{joint_bound(radians):.3g} {unit}, where a float no longer "
        "resolves an angle (wrap it into one turn)"
    )


def _vendor_span(names: Sequence[str]) -> str:
    """ABB's axis names as a span: ``rax_1..rax_6, eax_a``."""
    return (
        f"{names[0]}..{names[-1]}" if len(names) <= 6 else f"{names[0]}..{names[5]}, " + ", ".join(names[6:])
    )


def from_abb(values: np.ndarray, arm: Arm, abb_name: str) -> np.ndarray:
    """Joint values in ABB's order (k, n) in chain order; :class:`PoseFileError` naming ``abb_name``."""
    try:
        return from_abb_order(values, arm=arm)
    except ValueError as exc:
        raise PoseFileError(f"{abb_name}: {exc}") from None


@dataclass(frozen=True)
class PoseChunk:
    """Consecutive poses of a file: ``labels`` ("line 7", "row 3"), ``q`` (m, n) radians in chain
    order and, when the file has a time column, ``t`` (m,) seconds (else None)."""

    labels: list[str]
    q: np.ndarray
    t: np.ndarray | None = None


@dataclass(frozen=True)
class Columns:
    """Where a file's joint values are: ``index`` of the column of each joint (chain order), then of
    t if there is one; ``names``: those columns' names as the file spells them (for messages)."""

    index: list[int]
    names: list[str]
    timed: bool


def columns(
    header: Sequence[str],
    arm: Arm,
    abb: bool,
    time_column: bool,
    where: str,
    what: str = "the header",
    abb_name: str = ABB_NAME,
) -> Columns:
    """The joint columns a header (or a structured array's field names) names: ``q1..qn`` (the
    seed's order) or ABB's ``rax_1..rax_6, eax_a``, any order, any case. ``where`` starts each
    error message (the file, and the line), ``what`` names the header in it, ``abb_name`` how the
    caller spells ``abb``."""
    names = [h.strip().lower() for h in header]
    n = arm.nq
    seed = [f"q{i}" for i in range(1, n + 1)]
    try:
        vendor = list(abb_axis_names(arm))
    except ValueError:  # an arm without a vendor axis order: the seed's names only
        vendor = []
    span = _vendor_span(vendor) if vendor else ""
    has_seed, has_vendor = any(s in names for s in seed), any(v in names for v in vendor)
    if has_seed and has_vendor:
        raise PoseFileError(
            f"{where}: {what} names both q1..q{n} (the seed's order) and {span} (ABB's); give one"
        )
    if has_vendor:
        wanted = [vendor[j.vendor_axis - 1] for j in arm.joints]  # ABB's name of each joint, chain order
        missing = [v for v in vendor if v not in names]
        if missing:
            raise PoseFileError(f"{where}: {what} names ABB's axes {span}; missing {', '.join(missing)}")
    else:
        if has_seed and abb:
            raise PoseFileError(
                f"{where}: {abb_name} says ABB's order, but {what} names q1..q{n} (the seed's order): "
                f"rename them {span}, or leave out {abb_name}"
            )
        wanted = seed
        missing = [s for s in seed if s not in names]
        if missing and not has_seed and vendor:
            raise PoseFileError(
                f"{where}: {what} must name q1..q{n} (the seed's order) or {span} (ABB's), "
                "in any order; it names none of them"
            )
        if missing:
            raise PoseFileError(f"{where}: {what} must name q1..q{n}; missing {', '.join(missing)}")
    twice = next((w for w in wanted if names.count(w) > 1), None)
    if twice is not None:
        raise PoseFileError(f"{where}: {what} names {twice} twice")
    index = [names.index(w) for w in wanted]
    timed = time_column and "t" in names
    if timed:
        index.append(names.index("t"))
    return Columns(index, [header[i].strip() for i in index], timed)


def first_bad(values: np.ndarray, nq: int, radians: bool) -> int | None:
    """The index of the first row of ``values`` with a value that is not finite, or a joint value
    (the first ``nq`` columns) beyond :func:`joint_bound`; or None."""
    bad = ~np.isfinite(values).all(axis=1) | (np.abs(values[:, :nq]) > joint_bound(radians)).any(axis=1)
    if not bad.any():
        return None
    return int(np.argmax(bad))


def not_finite(row: np.ndarray, names: Sequence[str], nq: int, radians: bool) -> str:
    """What is wrong with ``row``: a value that is not finite, or a joint value too large."""
    which = ", ".join(f"{name}={v}" for name, v in zip(names, row, strict=True) if not math.isfinite(v))
    if which:
        return f"a pose must be {nq} finite numbers, got {which}"
    big = next(k for k in range(nq) if abs(row[k]) > joint_bound(radians))
    return too_large(names[big], float(row[big]), radians)

"""Joint values in the seed's order or in ABB's (``--abb``), on the way in and on the way out.

The command line takes and prints joint values in the seed's order q1..q7 (chain order) unless
``--abb``; with it, in ABB's order as the FlexPendant and a RAPID jointtarget list them: axes 1..6
(``rax_1``..``rax_6``), then axis 7 (``eax_a``; YuMi's seed joint q3). The permutation is the arm's
(:func:`yumi_pin.kinematics.joints.to_abb_order`); joint numbers inside names (``q2``, ``det J_-3``,
circuits such as ``{1, 3}``) stay the seed's.
"""

from __future__ import annotations

import argparse
from dataclasses import dataclass
from functools import cached_property

import numpy as np
from numpy.typing import ArrayLike

from yumi_pin.arms import Arm
from yumi_pin.cli.args import UsageError
from yumi_pin.kinematics.joints import abb_axis_names, from_abb_order

__all__ = ["ABB_HELP", "JointOrder", "abb_names", "add_abb", "read_abb"]

#: ``--abb``'s help, shared by every command that takes or prints joint values.
ABB_HELP = (
    "joint values in ABB's order, as the FlexPendant and a RAPID jointtarget list them: axes 1..6 "
    "then axis 7 (rax_1..rax_6, eax_a), i.e. YuMi's q1 q2 q4 q5 q6 q7 q3; joint values are printed "
    "in that order too, with ABB's names (joint numbers inside names such as q2 or circuits stay "
    "the seed's)"
)


def add_abb(p: argparse.ArgumentParser, help: str = ABB_HELP) -> None:
    """``--abb``: joint values typed (and printed) in ABB's axis order."""
    p.add_argument("--abb", action="store_true", help=help)


def abb_names(arm: Arm) -> tuple[str, ...]:
    """The arm's RAPID axis names in ABB's order (``rax_1``..``rax_6``, ``eax_a``), or a
    :class:`UsageError` for an arm without a vendor axis order."""
    try:
        return abb_axis_names(arm)
    except ValueError as exc:
        raise UsageError(f"--abb: {exc}") from None


@dataclass(frozen=True)
class JointOrder:
    """The order joint values are printed in: the seed's (chain order) or, with ``abb``, ABB's."""

    arm: Arm
    abb: bool = False

    @classmethod
    def of(cls, args: argparse.Namespace, arm: Arm) -> JointOrder:
        """The order ``args`` asks for (``--abb``), checked against ``arm``."""
        order = cls(arm, bool(getattr(args, "abb", False)))
        order.names  # noqa: B018 -- a UsageError now, for an arm without an ABB order
        return order

    @cached_property
    def names(self) -> tuple[str, ...]:
        """Each printed column's name: ``q1``..``qn``, or ``rax_1``..``rax_6``, ``eax_a``."""
        if self.abb:
            return abb_names(self.arm)
        return tuple(f"q{i}" for i in range(1, self.arm.nq + 1))

    @property
    def span(self) -> str:
        """``q1..q7``, or ``rax_1..rax_6, eax_a``."""
        names = self.names
        if not self.abb or len(names) <= 6:
            return f"{names[0]}..{names[-1]}"
        return f"{names[0]}..{names[5]}, " + ", ".join(names[6:])

    def heading(self, unit: str = "deg") -> str:
        """A label for a printed vector: ``q1..q7 (deg)`` or ``ABB rax_1..rax_6, eax_a (deg)``."""
        return f"{'ABB ' if self.abb else ''}{self.span} ({unit})"

    def shown(self, q: ArrayLike) -> np.ndarray:
        """``q`` (chain order; (n,) or (k, n); any unit, NaN kept) in the printed order: permuted by
        the arm's :attr:`yumi_pin.Arm.vendor_order` with ``--abb``, as ``to_abb_order`` does."""
        q = np.asarray(q, dtype=float)
        return q[..., list(self.arm.vendor_order)] if self.abb else q

    def joint(self, index: int) -> str:
        """Joint ``index`` (0-based, chain order) by name: ``q3``, or ``q3 = ABB eax_a`` (axis 7)."""
        name = f"q{index + 1}"
        if not self.abb:
            return name
        axis = self.arm.joints[index].vendor_axis
        return f"{name} = ABB {self.names[axis - 1]}"

    def json_value(self, q: ArrayLike | None) -> dict | list | None:
        """``q`` (rad, chain order) for JSON in ABB's order: ``{"rax_1": deg, ..., "eax_a": deg}``
        (a list of them for a (k, n) stack; None for None)."""
        if q is None:
            return None
        values = np.degrees(self.shown(q))
        if values.ndim == 1:
            return dict(zip(abb_names(self.arm), values.tolist(), strict=True))
        return [dict(zip(abb_names(self.arm), row.tolist(), strict=True)) for row in values]

    def annotate(self, report: dict, vectors: dict[str, ArrayLike | None]) -> dict:
        """``report`` itself, or with ``--abb`` a copy with ``X_abb_deg`` after each key ``X_deg`` of
        ``vectors`` (key -> the same joint values in radians, chain order): the ABB-order twin,
        as :meth:`json_value`. The seed-order keys stay."""
        if not self.abb:
            return report
        out = {}
        for key, value in report.items():
            out[key] = value
            if key in vectors:
                out[key.removesuffix("_deg") + "_abb_deg"] = self.json_value(vectors[key])
        return out

    def columns(self, prefix: str = "", suffix: str = "_deg") -> list[str]:
        """CSV column names of a joint vector: ``q1_deg``.., or ``rax_1_deg``.., ``eax_a_deg``."""
        return [f"{prefix}{n}{suffix}" for n in self.names]


def read_abb(values: np.ndarray, arm: Arm) -> np.ndarray:
    """Finite joint values in ABB's order ((n,) or (k, n), any unit) in chain order."""
    try:
        return from_abb_order(values, arm=arm)
    except ValueError as exc:
        raise UsageError(f"--abb: {exc}") from None

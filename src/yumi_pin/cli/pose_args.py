"""Joint values typed on the command line: the arguments that take them and the parse into radians.

:func:`add_joint_values` registers the positional ``Q`` values, ``--rad``, ``--abb`` and
``--strict-limits``; :func:`parse_pose` reads them (degrees or radians, the seed's order or ABB's)
into radians in chain order.
"""

from __future__ import annotations

import argparse
import math
from collections.abc import Sequence

import numpy as np

from yumi_pin.arms import YUMI, Arm
from yumi_pin.cli.args import UsageError, accept_negative_numbers
from yumi_pin.cli.joint_order import ABB_HELP, JointOrder, add_abb, read_abb
from yumi_pin.cli.limits import add_strict_limits
from yumi_pin.pose_files import joint_bound, too_large

__all__ = ["add_joint_values", "parse_pose"]


def add_joint_values(
    p: argparse.ArgumentParser,
    rad_help: str = "joint values are in radians",
    abb_help: str = ABB_HELP,
) -> None:
    """The joint values a command takes: positional ``Q``s (negative numbers allowed), ``--rad``,
    ``--abb`` and ``--strict-limits``; :func:`parse_pose` reads them and
    :func:`yumi_pin.cli.limits.check_limits` says whether they are within the joint limits."""
    accept_negative_numbers(p)
    p.add_argument(
        "q", nargs="*", metavar="Q", help="q1..q7 (degrees; radians with --rad; ABB's order with --abb)"
    )
    p.add_argument("--rad", action="store_true", help=rad_help)
    add_abb(p, abb_help)
    add_strict_limits(p)


def parse_pose(values: Sequence[str], radians: bool, arm: Arm = YUMI, abb: bool = False) -> np.ndarray:
    """Joint values typed on the command line (degrees, or radians with ``radians``) as radians in
    chain order (YuMi: the seed's q1..q7). With ``abb`` they are typed in ABB's order: axes 1..6,
    then axis 7 (``rax_1``..``rax_6``, ``eax_a``; YuMi's q1 q2 q4 q5 q6 q7 q3)."""
    unit = "radians" if radians else "degrees"
    n = arm.nq
    order = JointOrder(arm, abb)
    names = order.names
    what = f"in ABB's order ({order.span})" if abb else f"q1..q{n}"
    if len(values) != n:
        raise UsageError(f"a pose is {n} joint values {what} in {unit}, got {len(values)}")
    numbers = []
    for name, text in zip(names, values, strict=True):
        try:
            numbers.append(float(text))
        except ValueError:
            raise UsageError(f"{name}: {text!r} is not a number") from None
    if abb:
        bad = [f"{name}={v}" for name, v in zip(names, numbers, strict=True) if not math.isfinite(v)]
        if bad:
            raise UsageError(f"a pose must be {n} finite numbers, got {', '.join(bad)}")
    for name, v in zip(names, numbers, strict=True):
        if math.isfinite(v) and abs(v) > joint_bound(radians):
            raise UsageError(too_large(name, v, radians))
    if abb:
        numbers = read_abb(np.array(numbers), arm).tolist()
    q = np.array(numbers) if radians else np.radians(numbers)
    try:
        return arm.joint_vector(q)
    except ValueError as exc:
        raise UsageError(str(exc)) from None

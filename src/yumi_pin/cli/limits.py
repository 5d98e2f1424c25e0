"""Joint limits said: whether a pose the user typed or gave in a file is within the arm's joint
limits. In text mode a pose outside them gets one warning line on stderr naming the joints and by
how much; with ``--json`` the output's ``within_limits`` says it (nothing on stderr); with
``--strict-limits`` it is an error (exit 2)."""

from __future__ import annotations

import argparse
import math
import sys

import numpy as np

from yumi_pin.arms import Arm
from yumi_pin.cli.args import UsageError, fixed, one_line
from yumi_pin.cli.joint_order import JointOrder

__all__ = [
    "add_strict_limits",
    "check_limits",
    "check_stack_limits",
    "describe_outside",
    "flush_warnings",
    "warn",
]


def add_strict_limits(p: argparse.ArgumentParser) -> None:
    """``--strict-limits``: a pose outside the joint limits is an error, not a warning."""
    p.add_argument(
        "--strict-limits",
        action="store_true",
        help="a pose outside the joint limits is an error (exit 2); without it, a warning on stderr "
        "(JSON output says within_limits either way)",
    )


def describe_outside(arm: Arm, q: np.ndarray, names: tuple[str, ...] | None = None) -> str:
    """The joints of ``q`` (rad, one pose, chain order) outside their limits, and by how much, in
    degrees: ``q1 = 400.0000 deg is 231.5000 deg above its upper limit 168.5000 deg``."""
    beyond = arm.outside_limits(q)
    names = names or tuple(f"q{i}" for i in range(1, arm.nq + 1))
    parts = []
    for i in np.flatnonzero(beyond):
        side, limit = (
            ("above its upper", arm.upper[i]) if beyond[i] > 0 else ("below its lower", arm.lower[i])
        )
        parts.append(
            f"{names[i]} = {fixed(math.degrees(q[i]))} deg is {fixed(math.degrees(abs(beyond[i])))} deg "
            f"{side} limit {fixed(math.degrees(limit))} deg"
        )
    return "; ".join(parts)


def warn(args: argparse.Namespace, text: str) -> None:
    """One warning line for stderr, ``yumi-pin CMD: warning: text``: kept until the command ends
    (:func:`flush_warnings`, which ``main`` calls when it has not failed: a mistake found later is
    then the one line on stderr), or printed now when ``args`` keeps no list."""
    line = f"yumi-pin {getattr(args, 'command', '')}: warning: {one_line(text)}"
    kept = getattr(args, "warnings", None)
    if kept is None:
        print(line, file=sys.stderr)
    else:
        kept.append(line)


def flush_warnings(args: argparse.Namespace) -> None:
    """Print the warnings :func:`warn` kept, and forget them (``show`` does before it serves)."""
    kept = getattr(args, "warnings", None) or []
    for line in kept:
        print(line, file=sys.stderr)
    kept.clear()


def _names(args: argparse.Namespace, arm: Arm) -> tuple[str, ...]:
    """The joints by name: ``q3``, or with ``--abb`` ``q3 = ABB eax_a``."""
    order = JointOrder(arm, bool(getattr(args, "abb", False)))
    return tuple(order.joint(i) for i in range(arm.nq))


def check_limits(args: argparse.Namespace, arm: Arm, q: np.ndarray, what: str = "the pose") -> bool:
    """Whether ``q`` (rad, one pose, chain order) is within ``arm``'s joint limits. Outside them:
    a :class:`UsageError` with ``--strict-limits``, else a warning on stderr in text mode."""
    try:
        within = arm.within_limits(q)
    except ValueError as exc:  # joint values from a jointtarget or a file, not checked yet
        raise UsageError(str(exc)) from None
    if not within:
        detail = describe_outside(arm, q, _names(args, arm))
        if getattr(args, "strict_limits", False):
            raise UsageError(f"{what} is outside the joint limits (--strict-limits): {detail}")
        if not getattr(args, "json", False):
            warn(args, f"{what} is outside the joint limits: {detail}")
    return within


def check_stack_limits(
    args: argparse.Namespace, arm: Arm, q: np.ndarray, labels: list[str] | None = None, what: str = "pose"
) -> np.ndarray:
    """Per pose of ``q`` (rad, (N, n)), whether it is within the limits; with ``--strict-limits`` a
    :class:`UsageError` naming the first pose outside (its ``labels`` entry: a file's line)."""
    try:
        within = ~np.any(arm.outside_limits(q) != 0, axis=1)
    except ValueError as exc:
        raise UsageError(str(exc)) from None
    if getattr(args, "strict_limits", False) and not within.all():
        k = int(np.flatnonzero(~within)[0])
        name = labels[k] if labels is not None else f"{what} {k + 1}"
        detail = describe_outside(arm, q[k], _names(args, arm))
        raise UsageError(f"{name} is outside the joint limits (--strict-limits): {detail}")
    return within

"""Argument parsing shared by the commands: poses, reference directions, numbers, one-line errors.

Like RobotStudio, the command line speaks degrees and millimetres (``--rad`` switches joint input
to radians); the Python API speaks radians and metres.
"""

from __future__ import annotations

import argparse
import importlib.util
import math
import re
from pathlib import Path

import numpy as np

from yumi_pin.arms import ARMS, YUMI, Arm
from yumi_pin.errors import YumiPinError
from yumi_pin.files import output_file
from yumi_pin.redundancy import REFERENCES
from yumi_pin.tolerances import TOL_DEG

__all__ = [
    "Parser",
    "UsageError",
    "accept_negative_numbers",
    "add_arm",
    "add_reference",
    "add_tol",
    "arm_of",
    "fixed",
    "non_negative",
    "parse_reference",
    "port",
    "reference_label",
    "whole_number",
]


class UsageError(YumiPinError):
    """A mistake in what the user typed: reported in one line, exit code 2."""


#: Control characters (a typed newline, tab, NUL, the C1 controls such as NEL U+0085, the line and
#: paragraph separators) shown escaped, so an error stays one line however it is read.
_CONTROL = {c: ascii(chr(c))[1:-1] for c in [*range(32), *range(127, 160), 0x2028, 0x2029]}


def one_line(text: str) -> str:
    """``text`` with its control characters escaped (``\\n``, ``\\x00``): one line for an error message."""
    return text.translate(_CONTROL)


class Parser(argparse.ArgumentParser):
    """argparse, but its own errors (unknown option, bad choice) are one line too, like ours."""

    def error(self, message: str) -> None:  # type: ignore[override]
        self.exit(2, f"{self.prog}: error: {one_line(message)} (see {self.prog} --help)\n")


def parse_reference(text: str) -> str | np.ndarray:
    """``--reference``: a named direction (z, y, axis1) or ``X,Y,Z`` in the base frame."""
    if text in REFERENCES:
        return text
    parts = text.split(",")
    try:
        v = np.array([float(p) for p in parts])
    except ValueError:
        v = None
    if v is None or v.shape != (3,) or not np.all(np.isfinite(v)) or not np.any(v):
        raise UsageError(
            f"--reference {text!r}: use z, y, axis1 or a non-zero direction X,Y,Z in the base frame"
        )
    return v


def reference_label(reference: str | np.ndarray) -> str | list[float]:
    return reference if isinstance(reference, str) else [float(v) for v in reference]


def fixed(value: float, digits: int = 4) -> str:
    """``value`` to ``digits`` decimals, without a minus sign on a value that rounds to zero."""
    return f"{round(value, digits) + 0.0:.{digits}f}"


def scientific(value: float, digits: int = 1) -> str:
    """``value`` in scientific notation with ``digits`` decimals; an exact 0 (a figure below its
    floor, :mod:`yumi_pin.resolution`) as ``0``, not ``0.0e+00``."""
    return "0" if value == 0 else f"{value:.{digits}e}"


_NUMBER = r"(\d+\.?\d*|\.\d+)([eE][-+]?\d+)?"
# a negative number, or a comma-separated vector starting with one (--reference -0.8,0.1,0.5)
_NEGATIVE_NUMBER = re.compile(rf"^-{_NUMBER}(,\s*[-+]?{_NUMBER})*$|^-(inf|nan)$", re.IGNORECASE)


def accept_negative_numbers(parser: argparse.ArgumentParser) -> None:
    """Let ``parser`` take negative numbers (``-1e-3``, ``-inf``, ``-0.8,0.1,0.5``) as values."""
    # argparse takes "-1e-3" or "-inf" for an option; widen its (private) negative-number test so
    # joint values can be typed as they are. Without the attribute, "--" before the values works.
    if hasattr(parser, "_negative_number_matcher"):
        parser._negative_number_matcher = _NEGATIVE_NUMBER


def non_negative(unit: str, high: float | None = None):
    """An argparse type: a finite number >= 0 of ``unit`` (at most ``high``, when given: a bound
    that keeps a later computation from overflowing, such as ``time.sleep``'s)."""

    def parse(text: str) -> float:
        try:
            value = float(text)
        except ValueError:
            raise argparse.ArgumentTypeError(f"{text!r} is not a number") from None
        if not (math.isfinite(value) and value >= 0):
            raise argparse.ArgumentTypeError(f"{text!r} must be a finite, non-negative number of {unit}")
        if high is not None and value > high:
            raise argparse.ArgumentTypeError(f"{text!r} must be at most {high:g} {unit}")
        return value + 0.0  # -0 is 0

    return parse


def whole_number(low: int, high: int, what: str):
    """An argparse type: a whole number from ``low`` to ``high``; ``what`` names it in the error."""

    def parse(text: str) -> int:
        try:
            value = int(text)
        except ValueError:
            raise argparse.ArgumentTypeError(f"{text!r} is not a whole number") from None
        if not low <= value <= high:
            raise argparse.ArgumentTypeError(f"{text!r}: {what} must be a whole number from {low} to {high}")
        return value

    return parse


def port(text: str) -> int:
    """An argparse type: a TCP port number, 1-65535."""
    try:
        value = int(text)
    except ValueError:
        raise argparse.ArgumentTypeError(f"{text!r} is not a whole number") from None
    if not 1 <= value <= 65535:
        raise argparse.ArgumentTypeError(f"{text!r} is not a port number (1-65535)")
    return value


def add_tol(p: argparse.ArgumentParser) -> None:
    """``--tol-deg DEG``: the classification tolerance, in degrees."""
    p.add_argument(
        "--tol-deg",
        type=non_negative("degrees", high=180.0),
        default=TOL_DEG,
        metavar="DEG",
        help="singular within this joint-space distance (deg) of an exactly singular pose "
        f"(default {TOL_DEG:g})",
    )


def add_arm(p: argparse.ArgumentParser) -> None:
    """``--arm NAME`` (a built-in arm) or ``--urdf PATH [--base LINK] [--tip LINK]`` (any serial
    revolute chain of a URDF file, :meth:`yumi_pin.Arm.from_urdf`); YuMi by default."""
    group = p.add_argument_group("arm (default: YuMi)")
    group.add_argument("--arm", metavar="NAME", help=f"a built-in arm: {', '.join(ARMS)} (default yumi)")
    group.add_argument("--urdf", metavar="PATH", help="the arm is the revolute chain of this URDF file")
    group.add_argument(
        "--base", metavar="LINK", help="with --urdf: the chain's base link (default: the root)"
    )
    group.add_argument("--tip", metavar="LINK", help="with --urdf: the chain's tip link (default: its end)")


def arm_of(args: argparse.Namespace) -> Arm:
    """The arm that ``--arm`` / ``--urdf --base --tip`` (:func:`add_arm`) name; :class:`UsageError`
    for a mistake, naming it (a URDF file's problems name the file and the line)."""
    name, urdf = getattr(args, "arm", None), getattr(args, "urdf", None)
    base, tip = getattr(args, "base", None), getattr(args, "tip", None)
    if urdf is None:
        if base is not None or tip is not None:
            raise UsageError("--base and --tip go with --urdf PATH")
        if name is None:
            return YUMI
        if name not in ARMS:
            raise UsageError(f"--arm {name!r}: the built-in arms are {', '.join(ARMS)} (or give --urdf PATH)")
        return ARMS[name]
    if name is not None:
        raise UsageError("give --arm NAME or --urdf PATH, not both")
    if not urdf.strip():
        raise UsageError("--urdf needs a file name")
    try:
        return Arm.from_urdf(urdf, base=base, tip=tip)
    except ValueError as exc:
        raise UsageError(f"--urdf: {exc}") from None


def add_reference(p: argparse.ArgumentParser) -> None:
    """``--reference REF``: the arm-angle reference direction."""
    p.add_argument(
        "--reference",
        default="z",
        metavar="REF",
        help="arm-angle reference direction: z (default), y, axis1, or X,Y,Z in the base frame",
    )


def plot_path(path: str) -> Path:
    """``--plot``'s file name, checked (a .png, .svg or .pdf name; matplotlib installed)."""
    if not path.strip():
        raise UsageError("--plot needs a file name (.png, .svg or .pdf)")
    try:
        out = output_file(path, "--plot")
    except ValueError as exc:
        raise UsageError(f"--plot: {exc}") from None
    if out.suffix.lower() not in (".png", ".svg", ".pdf"):
        raise UsageError(f"--plot {path!r}: use a .png, .svg or .pdf file name")
    if importlib.util.find_spec("matplotlib") is None:
        raise UsageError("--plot needs matplotlib: pip install 'yumi-pin[plot]'")
    return out

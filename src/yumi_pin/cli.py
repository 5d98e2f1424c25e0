"""The ``yumi-pin`` command line (also ``python -m yumi_pin``).

Like RobotStudio, the command line speaks degrees and millimetres (``--rad`` switches joint input
to radians); the Python API speaks radians and metres. Joint values are in the seed's order
q1..q7 (ABB axes 1, 2, 7, 3, 4, 5, 6).
"""

from __future__ import annotations

import argparse
import json
import math
import re
import sys
from collections.abc import Sequence

import numpy as np
import pinocchio as pin

from yumi_pin import __version__
from yumi_pin.geometry import JOINTS, NQ
from yumi_pin.model import as_joint_vector, fk, matrix_to_rpy, within_limits
from yumi_pin.tables import tables
from yumi_pin.urdf import urdf_string, write_urdf

__all__ = ["build_parser", "main"]


class UsageError(Exception):
    """A mistake in what the user typed: reported in one line, exit code 2."""


def _parse_pose(values: Sequence[str], radians: bool) -> np.ndarray:
    unit = "radians" if radians else "degrees"
    if len(values) != NQ:
        raise UsageError(f"a pose is {NQ} joint values q1..q7 in {unit}, got {len(values)}")
    numbers = []
    for i, text in enumerate(values, start=1):
        try:
            numbers.append(float(text))
        except ValueError:
            raise UsageError(f"q{i}: {text!r} is not a number") from None
    q = np.array(numbers) if radians else np.radians(numbers)
    try:
        return as_joint_vector(q)
    except ValueError as exc:
        raise UsageError(str(exc)) from None


def _pose_report(q: np.ndarray) -> dict:
    pose = fk(q)
    quat = pin.Quaternion(pose[:3, :3]).coeffs()  # x, y, z, w
    wxyz = np.array([quat[3], quat[0], quat[1], quat[2]])
    if wxyz[0] < 0:
        wxyz = -wxyz
    return {
        "q_deg": np.degrees(q).tolist(),
        "position_mm": (pose[:3, 3] * 1000).tolist(),
        "rpy_deg": np.degrees(matrix_to_rpy(pose[:3, :3])).tolist(),
        "quaternion_wxyz": wxyz.tolist(),
        "matrix": pose.tolist(),
        "within_limits": within_limits(q),
    }


def _cmd_fk(args: argparse.Namespace) -> int:
    report = _pose_report(_parse_pose(args.q, args.rad))
    if args.json:
        print(json.dumps(report))
        return 0
    fmt = "  ".join
    print(f"q1..q7 (deg):        {fmt(f'{v:.4f}' for v in report['q_deg'])}")
    print("tool0 in the base frame:")
    print(f"  position (mm):     {fmt(f'{v:.4f}' for v in report['position_mm'])}")
    print(f"  R P Y (deg):       {fmt(f'{v:.4f}' for v in report['rpy_deg'])}   (R = Rz(Y) Ry(P) Rx(R))")
    print(f"  quaternion w x y z: {fmt(f'{v:.8f}' for v in report['quaternion_wxyz'])}")
    print(f"within joint limits: {'yes' if report['within_limits'] else 'no'}")
    return 0


def _cmd_urdf(args: argparse.Namespace) -> int:
    if args.output is None or args.output == "-":
        sys.stdout.write(urdf_string())
        return 0
    try:
        path = write_urdf(args.output)
    except OSError as exc:
        raise UsageError(f"cannot write {args.output}: {exc.strerror or exc}") from None
    print(f"wrote {path}", file=sys.stderr)
    return 0


def _cmd_tables(args: argparse.Namespace) -> int:
    rows = tables()
    if args.json:
        print(json.dumps([row.to_dict() for row in rows]))
        return 0
    print("The seed's example poses (Tables 2-3, category C, Fig. 4).")
    print("sv ratio: smallest / largest singular value of J (screws about the base origin,")
    print("linear rows divided by the forearm length f); ~0 means singular.")
    print()
    print(f"{'case':<5} {'cat':<4} {'rank':>4} {'sv ratio':>9}  seed's condition")
    for row in rows:
        print(f"{row.case:<5} {row.category:<4} {row.seed_rank:>4} {row.sv_ratio:>9.1e}  {row.condition}")
    return 0


def _cmd_joints(args: argparse.Namespace) -> int:
    rows = [
        {
            "joint": j.number,
            "abb_axis": j.abb_axis,
            "name": j.name,
            "lower_deg": math.degrees(j.lower),
            "upper_deg": math.degrees(j.upper),
            "max_speed_deg_s": math.degrees(j.velocity),
        }
        for j in JOINTS
    ]
    if args.json:
        print(json.dumps(rows))
        return 0
    print(f"{'joint':>5} {'ABB axis':>8}  {'URDF name':<9} {'lower':>8} {'upper':>8} {'speed':>8}")
    print(f"{'':>5} {'':>8}  {'':<9} {'(deg)':>8} {'(deg)':>8} {'(deg/s)':>8}")
    for r in rows:
        print(
            f"{r['joint']:>5} {r['abb_axis']:>8}  {r['name']:<9} {r['lower_deg']:>8.1f}"
            f" {r['upper_deg']:>8.1f} {r['max_speed_deg_s']:>8.0f}"
        )
    return 0


_NEGATIVE_NUMBER = re.compile(r"^-(\d+\.?\d*|\.\d+)([eE][-+]?\d+)?$|^-(inf|nan)$", re.IGNORECASE)


def _accept_negative_numbers(parser: argparse.ArgumentParser) -> None:
    # argparse takes "-1e-3" or "-inf" for an option; widen its (private) negative-number test so
    # joint values can be typed as they are. Without the attribute, "--" before the values works.
    if hasattr(parser, "_negative_number_matcher"):
        parser._negative_number_matcher = _NEGATIVE_NUMBER


def build_parser() -> argparse.ArgumentParser:
    parser = argparse.ArgumentParser(
        prog="yumi-pin",
        description="Kinematics and singularities of ABB's single-arm YuMi (IRB 14050). "
        "Joint values are in the seed paper's order q1..q7 (ABB axes 1, 2, 7, 3, 4, 5, 6), "
        "in degrees unless --rad; positions in millimetres.",
    )
    parser.add_argument("--version", action="version", version=f"yumi-pin {__version__}")
    sub = parser.add_subparsers(dest="command", metavar="COMMAND")

    p = sub.add_parser("tables", help="the seed's example poses with their singular-value ratio (main job)")
    p.add_argument("--json", action="store_true", help="print a JSON array")
    p.set_defaults(func=_cmd_tables)

    p = sub.add_parser("fk", help="tool0 pose of a joint position")
    _accept_negative_numbers(p)
    p.add_argument("q", nargs="*", metavar="Q", help="q1..q7 (degrees; radians with --rad)")
    p.add_argument("--rad", action="store_true", help="joint values are in radians")
    p.add_argument("--json", action="store_true", help="print one JSON object")
    p.set_defaults(func=_cmd_fk)

    p = sub.add_parser("urdf", help="write the generated URDF")
    p.add_argument("-o", "--output", metavar="PATH", help="file to write (default: standard output)")
    p.set_defaults(func=_cmd_urdf)

    p = sub.add_parser("joints", help="joint numbering, ABB axis names, limits and speeds")
    p.add_argument("--json", action="store_true", help="print a JSON array")
    p.set_defaults(func=_cmd_joints)
    return parser


def main(argv: Sequence[str] | None = None) -> int:
    """Run the command line; return the exit code (0 ok, 2 for a usage error)."""
    parser = build_parser()
    args = parser.parse_args(argv)
    if args.command is None:
        parser.print_help()
        return 2
    try:
        return args.func(args)
    except UsageError as exc:
        print(f"yumi-pin {args.command}: error: {exc}", file=sys.stderr)
        return 2

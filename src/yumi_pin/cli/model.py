"""The model commands: ``urdf`` (the generated URDF), ``srdf`` (its SRDF), ``mjcf`` (the MuJoCo
model) and ``joints`` (numbering, limits, speeds)."""

from __future__ import annotations

import argparse
import json
import math
import sys

from yumi_pin.arms import urdf_string
from yumi_pin.cli.args import UsageError, add_arm, arm_of, one_line
from yumi_pin.errors import MissingExtraError
from yumi_pin.files import write_text
from yumi_pin.kinematics.srdf import srdf_string

__all__ = ["add_commands"]


def _write(args: argparse.Namespace, text: str) -> int:
    """``text`` to ``--output`` (standard output when absent or ``-``), its missing folders created;
    the path checked first by :func:`yumi_pin.files.output_file`."""
    if args.output is None or args.output == "-":
        sys.stdout.write(text)
        return 0
    try:
        path = write_text(args.output, text, parents=True)
    except ValueError as exc:
        raise UsageError(str(exc)) from None
    print(f"wrote {one_line(str(path))}", file=sys.stderr)
    return 0


def _cmd_urdf(args: argparse.Namespace) -> int:
    return _write(args, urdf_string(arm_of(args)))


def _cmd_srdf(args: argparse.Namespace) -> int:
    return _write(args, srdf_string(arm_of(args)))


def _cmd_mjcf(args: argparse.Namespace) -> int:
    from yumi_pin.loaders.mujoco import mjcf_string  # MuJoCo is an optional extra

    arm = arm_of(args)
    try:
        text = mjcf_string(arm)
    except MissingExtraError as exc:
        raise UsageError(str(exc)) from None
    return _write(args, text)


def _cmd_joints(args: argparse.Namespace) -> int:
    arm = arm_of(args)
    rows = [
        {
            "joint": j.number,
            "abb_axis": j.vendor_axis,
            "name": j.name,
            "lower_deg": math.degrees(j.lower),
            "upper_deg": math.degrees(j.upper),
            "max_speed_deg_s": math.degrees(j.velocity),
        }
        for j in arm.joints
    ]
    if args.json:
        print(json.dumps(rows))
        return 0
    axis = "ABB axis" if arm.name == "yumi" else "axis"
    w = max(9, *(len(r["name"]) for r in rows))
    print(f"{'joint':>5} {axis:>8}  {'URDF name':<{w}} {'lower':>8} {'upper':>8} {'speed':>8}")
    print(f"{'':>5} {'':>8}  {'':<{w}} {'(deg)':>8} {'(deg)':>8} {'(deg/s)':>8}")
    for r in rows:
        print(
            f"{r['joint']:>5} {r['abb_axis']:>8}  {r['name']:<{w}} {r['lower_deg']:>8.1f}"
            f" {r['upper_deg']:>8.1f} {r['max_speed_deg_s']:>8.0f}"
        )
    return 0


def add_commands(sub: argparse._SubParsersAction) -> None:
    """Register ``urdf``, ``srdf``, ``mjcf`` and ``joints``."""
    p = sub.add_parser(
        "urdf", help="write the generated URDF (of YuMi, or of --arm / --urdf's chain in DH form)"
    )
    p.add_argument("-o", "--output", metavar="PATH", help="file to write (default: standard output)")
    add_arm(p)
    p.set_defaults(func=_cmd_urdf)

    p = sub.add_parser(
        "srdf",
        help="write the SRDF: the reference posture and the collision pairs left unchecked",
    )
    p.add_argument("-o", "--output", metavar="PATH", help="file to write (default: standard output)")
    add_arm(p)
    p.set_defaults(func=_cmd_srdf)

    p = sub.add_parser(
        "mjcf",
        help="write the MuJoCo model (MJCF): the URDF with the SRDF's pairs excluded and the "
        "reference keyframe (needs yumi-pin[mujoco])",
    )
    p.add_argument("-o", "--output", metavar="PATH", help="file to write (default: standard output)")
    add_arm(p)
    p.set_defaults(func=_cmd_mjcf)

    p = sub.add_parser("joints", help="joint numbering, ABB axis names, limits and speeds")
    p.add_argument("--json", action="store_true", help="print a JSON array")
    add_arm(p)
    p.set_defaults(func=_cmd_joints)

"""The ``yumi-pin`` command line (also ``python -m yumi_pin``): the parser and the entry point.

Like RobotStudio, the command line speaks degrees and millimetres (``--rad`` switches joint input
to radians); the Python API speaks radians and metres. Joint values are in the seed's order
q1..q7 (ABB axes 1, 2, 7, 3, 4, 5, 6), or with ``--abb`` in ABB's (axes 1..6, then axis 7 as
``eax_a``: :mod:`yumi_pin.cli.joint_order`). Each group of commands is a module of this package.
"""

from __future__ import annotations

import argparse
import os
import sys
from collections.abc import Sequence

from yumi_pin import __version__
from yumi_pin.cli import atlas, batch, collision, inverse, kinematics, model, rank, singularities, viz
from yumi_pin.cli.args import Parser, UsageError, one_line
from yumi_pin.cli.limits import flush_warnings
from yumi_pin.pose_files import PoseFileError

__all__ = ["build_parser", "main"]


def build_parser() -> argparse.ArgumentParser:
    """The ``yumi-pin`` argument parser, with every command."""
    parser = Parser(
        prog="yumi-pin",
        description="Kinematics and singularities of ABB's single-arm YuMi (IRB 14050). "
        "Joint values are in the seed paper's order q1..q7 (ABB axes 1, 2, 7, 3, 4, 5, 6), or "
        "with --abb in ABB's (axes 1..6 then axis 7: rax_1..rax_6, eax_a), in degrees unless --rad; "
        "positions in millimetres.",
    )
    parser.add_argument("--version", action="version", version=f"yumi-pin {__version__}")
    sub = parser.add_subparsers(dest="command", metavar="COMMAND")
    singularities.add_commands(sub)  # tables
    kinematics.add_commands(sub)  # fk, arm-angle
    singularities.add_classify(sub)
    batch.add_commands(sub)  # check-path
    atlas.add_commands(sub)  # atlas
    inverse.add_commands(sub)  # ik, arm-angles, escape
    viz.add_commands(sub)  # show, gallery
    model.add_commands(sub)  # urdf, srdf, mjcf, joints
    collision.add_commands(sub)  # collisions
    rank.add_commands(sub)  # lowest-rank
    return parser


def main(argv: Sequence[str] | None = None) -> int:
    """Run the command line; return the exit code (0 ok, 2 for a usage error)."""
    parser = build_parser()
    try:
        args = parser.parse_args(argv)
    except SystemExit as exc:  # --help, --version, or a mistake argparse caught (already printed)
        return int(exc.code or 0)
    if args.command is None:
        parser.print_help()
        print("yumi-pin: error: give a command (the list above; yumi-pin COMMAND --help)", file=sys.stderr)
        return 2
    args.warnings = []  # warnings are printed when the command has not failed (cli.limits.warn)
    try:
        code = args.func(args)
        flush_warnings(args)
        return code
    except (UsageError, PoseFileError) as exc:  # PoseFileError: a pose file's line, named
        print(f"yumi-pin {args.command}: error: {one_line(str(exc))}", file=sys.stderr)
        return 2
    except BrokenPipeError:  # the reader went away (yumi-pin ... | head): stop quietly
        sys.stdout = open(os.devnull, "w")  # Python flushes stdout again at exit
        return 141

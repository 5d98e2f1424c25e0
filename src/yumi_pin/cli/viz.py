"""The drawing commands: ``show`` (a scene served locally, or one HTML page) and ``gallery``.

They import :mod:`yumi_pin.viz` (and so meshcat and Pillow, the ``yumi-pin[viz]`` extra) only
when run; without them they say so in one line and exit 2.
"""

from __future__ import annotations

import argparse
import time

from yumi_pin.arms import YUMI
from yumi_pin.cli.args import (
    UsageError,
    accept_negative_numbers,
    add_reference,
    add_tol,
    non_negative,
    one_line,
    parse_reference,
    port,
)
from yumi_pin.cli.joint_order import add_abb
from yumi_pin.cli.limits import add_strict_limits, check_limits, flush_warnings
from yumi_pin.cli.pose_args import parse_pose
from yumi_pin.errors import RepresentationSingularityError
from yumi_pin.files import output_file, output_folder
from yumi_pin.redundancy import CONVENTIONS
from yumi_pin.seed import paper_examples
from yumi_pin.tolerances import TOL_DEG

__all__ = ["add_commands"]

#: The longest ``show --timeout`` (s): about a year, well inside what ``time.sleep`` takes (its
#: limit is the platform's, near 9.2e9 s on Linux, and 1e10 raises OverflowError).
MAX_TIMEOUT: float = 3.2e7


def _viz():
    """:mod:`yumi_pin.viz`, imported now (it loads meshcat and Pillow); a UsageError naming what to
    install when one is missing."""
    try:
        from yumi_pin import viz  # loads meshcat: only for the commands that draw
    except ImportError as exc:
        if "yumi-pin[viz]" not in str(exc):  # not a missing extra: a bug, shown as one
            raise
        raise UsageError("drawing " + str(exc).removeprefix("yumi_pin.viz ")) from None
    return viz


def _colors(color: int | tuple[int, ...]) -> str:
    return "/".join(f"#{c:06x}" for c in (color if isinstance(color, tuple) else (color,)))


def _scene_for(args: argparse.Namespace):
    """The scene ``show`` draws: a case or figure name, or --deg joint values."""
    viz = _viz()

    conventions = {"none": (), "both": CONVENTIONS}.get(args.arm_angle, (args.arm_angle,))
    reference = parse_reference(args.reference)
    if args.name is not None and args.deg is not None:
        raise UsageError("give a case (e.g. A2a, C, Fig4) or --deg Q1..Q7, not both")
    if args.abb and args.deg is None:
        raise UsageError("--abb goes with --deg (joint values in ABB's order)")
    if args.name is None and args.deg is None:
        raise UsageError("say what to show: a case (e.g. A2a, C, Fig4), a figure (e.g. fig3) or --deg Q1..Q7")
    try:
        if args.deg is not None:
            q = parse_pose(args.deg, radians=False, abb=args.abb)
            check_limits(args, YUMI, q)
            return viz.pose_scene(
                q,
                tol_deg=args.tol_deg,
                conventions=conventions,
                reference=reference,
            )
        name = args.name.lower()
        cases = [e.case for e in paper_examples()]
        if name in {c.lower() for c in cases}:  # before the figures: "Fig4" is both
            return viz.case_scene(name, tol_deg=args.tol_deg, conventions=conventions, reference=reference)
        if name not in viz.FIGURES:
            raise UsageError(
                f"unknown case {args.name!r}: expected one of {', '.join(cases)} "
                f"(or a gallery figure: {', '.join(viz.FIGURES)})"
            )
        if conventions or args.reference != "z" or args.tol_deg != TOL_DEG:
            raise UsageError(
                f"{args.name} is a gallery figure, drawn as in the gallery; "
                "--arm-angle, --reference and --tol-deg go with a case or --deg"
            )
        return viz.figure(name)
    except RepresentationSingularityError as exc:
        raise UsageError(f"cannot draw the arm angle: {exc}") from None


def _cmd_show(args: argparse.Namespace) -> int:
    viz = _viz()
    if args.html is not None and not args.html.strip():
        raise UsageError("--html needs a file name")
    if args.html is not None:
        try:
            output_file(args.html, "--html")  # before the scene is drawn
        except ValueError as exc:
            raise UsageError(str(exc)) from None
    scene = _scene_for(args)
    if args.html is not None:
        try:
            path = viz.write_html(scene, args.html)
        except (OSError, ValueError) as exc:
            raise UsageError(f"cannot write {args.html}: {getattr(exc, 'strerror', None) or exc}") from None
        print(f"wrote {one_line(str(path))} ({scene.title}; one self-contained page, open it in a browser)")
        return 0
    flush_warnings(args)  # before serving, which ends only with the timeout or Ctrl-C
    try:
        server = viz.MeshcatServer(port=args.port)
    except RuntimeError as exc:
        raise UsageError(str(exc)) from None
    with server:
        viz.draw(scene, server.visualizer())
        until = "until Ctrl-C" if args.timeout is None else f"for {args.timeout:g} s (or until Ctrl-C)"
        print(f"{scene.title}: serving at {server.web_url} {until}", flush=True)
        for paragraph in scene.caption:
            print(f"  {paragraph}")
        print(
            "  colours: " + "; ".join(f"{_colors(color)} {text}" for text, color in scene.legend), flush=True
        )
        try:
            time.sleep(args.timeout if args.timeout is not None else 10**9)
        except KeyboardInterrupt:
            pass
    print("stopped", flush=True)
    return 0


def _cmd_gallery(args: argparse.Namespace) -> int:
    viz = _viz()
    if not args.out.strip():
        raise UsageError("--out needs a folder name")
    try:
        out = output_folder(args.out, "--out folder")
    except ValueError as exc:
        raise UsageError(str(exc)) from None
    try:
        written = viz.write_gallery(out, args.only or None, thumbnails=args.thumbnails)
    except (ValueError, RuntimeError) as exc:
        raise UsageError(str(exc)) from None
    except OSError as exc:
        raise UsageError(f"cannot write {exc.filename or out}: {exc.strerror or exc}") from None
    for path in written:
        print(path)
    pages = sum(p.suffix == ".html" for p in written) - 1
    print(f"{pages} figure page{'s' if pages != 1 else ''} and an index: open {written[-1]}")
    if args.thumbnails is None and not any(p.suffix == ".png" for p in written):
        print("no Chromium on PATH, so the index has no pictures (--no-thumbnails: do not look for it)")
    return 0


def add_commands(sub: argparse._SubParsersAction) -> None:
    """Register ``show`` and ``gallery``."""
    p = sub.add_parser(
        "show",
        help="3-D scene of a singular pose (meshcat): serve it locally, or --html FILE",
        description="Draw the arm, its joint axes L1..L7 and the geometry that makes a pose singular. "
        "CASE is one of the seed's examples (A1a .. B4c, C, Fig4) or a gallery figure "
        "(fig2a .. fig2i, fig3, fig4, unlisted); --deg gives joint values in degrees instead. "
        "Serves the scene on a local meshcat server and prints its URL, or with --html writes one "
        "self-contained page and exits.",
    )
    accept_negative_numbers(p)
    p.add_argument("name", nargs="?", metavar="CASE", help="a case label (e.g. A2a, C, Fig4) or a figure")
    p.add_argument(
        "--deg", nargs="+", metavar="Q", help="q1..q7 in degrees (ABB's order with --abb), instead of CASE"
    )
    add_abb(p, help="--deg's values are in ABB's order: axes 1..6 then axis 7 (rax_1..rax_6, eax_a)")
    add_strict_limits(p)
    p.add_argument(
        "--html", metavar="FILE", help="write a self-contained HTML page and exit (no server left running)"
    )
    p.add_argument(
        "--arm-angle",
        choices=["none", *(str(c) for c in CONVENTIONS), "both"],
        default="none",
        help="also draw the arm angle (the seed's Fig. 3): abb (RobotStudio), seed, or both",
    )
    add_reference(p)
    add_tol(p)
    p.add_argument(
        "--port",
        type=port,
        metavar="N",
        help="web port of the server, 1-65535 (default: first free from 7000)",
    )
    p.add_argument(
        "--timeout",
        type=non_negative("seconds", high=MAX_TIMEOUT),
        metavar="SECONDS",
        help=f"stop serving after this long (at most {MAX_TIMEOUT:g} s, about a year)",
    )
    p.set_defaults(func=_cmd_show)

    p = sub.add_parser(
        "gallery",
        help="static pages of the seed's figures (Fig. 2 a-i, 3, 4, an unlisted pose) and an index",
    )
    p.add_argument("--out", required=True, metavar="DIR", help="folder to write into (created if missing)")
    p.add_argument("--only", nargs="+", metavar="FIGURE", help="only these figures (e.g. fig2a fig3)")
    p.add_argument(
        "--thumbnails",
        action=argparse.BooleanOptionalAction,
        default=None,
        help="picture each page for the index with headless Chromium (default: when Chromium is on "
        "PATH; --thumbnails insists, --no-thumbnails skips)",
    )
    p.set_defaults(func=_cmd_gallery)

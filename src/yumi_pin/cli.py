"""The ``yumi-pin`` command line (also ``python -m yumi_pin``).

Like RobotStudio, the command line speaks degrees and millimetres (``--rad`` switches joint input
to radians); the Python API speaks radians and metres. Joint values are in the seed's order
q1..q7 (ABB axes 1, 2, 7, 3, 4, 5, 6).
"""

from __future__ import annotations

import argparse
import csv
import json
import math
import os
import re
import sys
import time
from collections.abc import Sequence
from pathlib import Path

import numpy as np
import pinocchio as pin

from yumi_pin import __version__
from yumi_pin.algorithmic import algorithmic_singularities
from yumi_pin.arm_angles import CONVENTIONS, REFERENCES, RepresentationSingularityError, arm_angle
from yumi_pin.classification import TOL_DEG, Classification, classify
from yumi_pin.configuration import config_label, kinematic_limitation
from yumi_pin.examples import paper_examples
from yumi_pin.geometry import JOINTS, NQ
from yumi_pin.model import as_joint_vector, fk, matrix_to_rpy, within_limits
from yumi_pin.tables import tables
from yumi_pin.urdf import urdf_string, write_urdf

__all__ = ["build_parser", "main"]


class UsageError(Exception):
    """A mistake in what the user typed: reported in one line, exit code 2."""


class _Parser(argparse.ArgumentParser):
    """argparse, but its own errors (unknown option, bad choice) are one line too, like ours."""

    def error(self, message: str) -> None:  # type: ignore[override]
        self.exit(2, f"{self.prog}: error: {message} (see {self.prog} --help)\n")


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


def _parse_reference(text: str) -> str | np.ndarray:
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


def _reference_label(reference: str | np.ndarray) -> str | list[float]:
    return reference if isinstance(reference, str) else [float(v) for v in reference]


def _arm_angles(q: np.ndarray, reference: str | np.ndarray, conventions: Sequence[str]) -> dict:
    """``{convention: {"deg": value or None, "undefined": reason or None}}``."""
    out = {}
    for convention in conventions:
        try:
            out[convention] = {"deg": math.degrees(arm_angle(q, convention, reference)), "undefined": None}
        except RepresentationSingularityError as exc:
            reason = f"undefined (representation singularity: {exc.reason})"
            out[convention] = {"deg": None, "undefined": reason}
    return out


def _pose_report(q: np.ndarray, reference: str | np.ndarray = "z") -> dict:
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
        "arm_angle_reference": _reference_label(reference),
        "arm_angle_deg": {c: a["deg"] for c, a in _arm_angles(q, reference, CONVENTIONS).items()},
        "config_label": list(config_label(q)),
    }


def _fixed(value: float, digits: int = 4) -> str:
    """``value`` to ``digits`` decimals, without a minus sign on a value that rounds to zero."""
    return f"{round(value, digits) + 0.0:.{digits}f}"


def _angle_text(value: float | None) -> str:
    return "undefined (representation singularity)" if value is None else _fixed(value)


def _cmd_fk(args: argparse.Namespace) -> int:
    q = _parse_pose(args.q, args.rad)
    report = _pose_report(q, _parse_reference(args.reference))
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
    angles = report["arm_angle_deg"]
    print(f"arm angle (deg), reference {args.reference}:")
    print(f"  abb (RobotStudio): {_angle_text(angles['abb'])}")
    print(f"  seed (Eq. 14):     {_angle_text(angles['seed'])}")
    print(f"configuration (sign q2, sign q6, sign det J_-3): {config_label(q)}")
    return 0


def _cmd_arm_angle(args: argparse.Namespace) -> int:
    q = _parse_pose(args.q, args.rad)
    reference = _parse_reference(args.reference)
    conventions = CONVENTIONS if args.convention == "both" else (args.convention,)
    angles = _arm_angles(q, reference, conventions)
    # The singularity check follows the angle asked for; with both, the one RobotStudio uses.
    check_convention = "seed" if args.convention == "seed" else "abb"
    found = algorithmic_singularities(q, check_convention, reference)
    m = found.measures
    measures = {
        "shoulder_abs_q2_deg": math.degrees(m["shoulder"]),
        "wrist_abs_q6_deg": math.degrees(m["wrist"]),
        "augmentation_rad_per_rad": None if math.isnan(m["augmentation"]) else m["augmentation"],
        "representation_sine": m["representation"],
    }
    limitation = kinematic_limitation(q)
    label = config_label(q)
    distance = None if math.isnan(limitation.distance) else math.degrees(limitation.distance)
    report = {
        "q_deg": np.degrees(q).tolist(),
        "reference": _reference_label(reference),
        "arm_angle_deg": {c: a["deg"] for c, a in angles.items()},
        "undefined": {c: a["undefined"] for c, a in angles.items() if a["undefined"]},
        "algorithmic_singularities": {
            "convention": check_convention,
            "names": list(found.names),
            "tol": found.tol,
            "measures": measures,
        },
        "config_label": list(label),
        "kinematic_limitation": {"det_j_minus_3": limitation.det, "distance_deg": distance},
    }
    if args.json:
        print(json.dumps(report))
        return 0
    names = {"abb": "abb (RobotStudio):", "seed": "seed (Eq. 14):"}
    print(f"q1..q7 (deg):   {'  '.join(f'{v:.4f}' for v in report['q_deg'])}")
    print(f"arm angle (deg), reference {args.reference}:")
    for c, a in angles.items():
        print(f"  {names[c]:<19}{a['undefined'] or _fixed(a['deg'])}")
    print(f"algorithmic singularities ({check_convention}, tol {found.tol:g}): {', '.join(found) or 'none'}")
    aug = measures["augmentation_rad_per_rad"]
    print(
        f"  |q2| = {measures['shoulder_abs_q2_deg']:.4f} deg, |q6| = {measures['wrist_abs_q6_deg']:.4f} deg, "
        f"arm-angle rate of the self-motion = {'n/a' if aug is None else f'{aug:.2e}'} rad/rad, "
        f"representation sine = {measures['representation_sine']:.4f}"
    )
    print(f"configuration (sign q2, sign q6, sign det J_-3): {label}")
    far = "n/a" if distance is None else f"{distance:.3f} deg"
    print(f"distance to the third boundary, det J_-3 = 0 (ABB's 'kinematic limitation'): {far}")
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
    rows = tables(args.tol_deg)
    failed = [row.case for row in rows if not row.agrees]
    if args.json:
        print(json.dumps([row.to_dict() for row in rows]))
        return 1 if failed else 0
    print("The seed's example poses (Tables 2-3, category C, Fig. 4), classified by yumi-pin.")
    print(f"rank, cases: at the exactly singular pose classified, within {args.tol_deg:g} deg (joint-space")
    print("norm) of the printed one: where the seed's case holds if it does, else the nearest singular pose;")
    print("dist: joint-space distance to it (deg; for a regular pose, to the nearest singular pose found);")
    print("sv ratio: smallest / largest singular value of J at the printed pose (~0: close to singular).")
    print()
    head = f"{'case':<5} {'rank':>4} {'rank':>4} {'cases found':<24} {'dist':>7} {'sv ratio':>9}  {'ok':<3}"
    print(f"{head} seed's condition")
    print(f"{'':<5} {'seed':>4} {'ours':>4}")
    for row in rows:
        dist = "-" if row.distance_deg is None else f"{row.distance_deg:.3f}"
        found = ", ".join(row.cases) or ("none" if row.rank == 6 else "singular, unlisted")
        ok = "yes" if row.agrees else "NO"
        cells = f"{row.case:<5} {row.seed_rank:>4} {row.rank:>4} {found:<24} {dist:>7} {row.sv_ratio:>9.1e}"
        print(f"{cells}  {ok:<3} {row.condition}")
    print()
    if failed:
        print(f"{len(failed)} of {len(rows)} examples disagree with the seed: {', '.join(failed)}")
        return 1
    print(f"all {len(rows)} examples agree with the seed")
    return 0


def _file_pose(values: np.ndarray, radians: bool, where: str) -> np.ndarray:
    try:
        return as_joint_vector(values if radians else np.radians(values))
    except ValueError as exc:
        raise UsageError(f"{where}: {exc}") from None


def _read_poses(path_text: str, radians: bool) -> list[tuple[str, np.ndarray]]:
    """(label, q in radians) per pose of a .csv (header q1..q7) or .npy (n x 7) file."""
    path = Path(path_text)
    if not path.is_file():
        raise UsageError(f"{path}: no such file")
    unit = "radians" if radians else "degrees"
    if path.suffix.lower() == ".npy":
        try:
            data = np.load(path, allow_pickle=False)
        except (OSError, ValueError) as exc:
            raise UsageError(f"{path}: not a readable .npy array ({exc})") from None
        if data.ndim == 1 and data.shape == (NQ,):
            data = data[None, :]
        if data.ndim != 2 or data.shape[1] != NQ or not np.issubdtype(data.dtype, np.number):
            raise UsageError(
                f"{path}: expected an n x {NQ} array of joint values in {unit}, got {data.dtype} {data.shape}"
            )
        out = [
            (f"row {i}", _file_pose(row, radians, f"{path}: row {i}"))
            for i, row in enumerate(data.astype(float))
        ]
        if not out:
            raise UsageError(f"{path}: no poses")
        return out
    try:
        text = path.read_text(encoding="utf-8-sig")  # a spreadsheet may start the file with a BOM
    except (OSError, UnicodeDecodeError) as exc:
        raise UsageError(f"{path}: cannot read ({exc})") from None
    lines = text.splitlines()
    rows = [
        (n, line)
        for n, line in enumerate(lines, start=1)
        if line.strip() and not line.lstrip().startswith("#")
    ]
    if not rows:
        raise UsageError(f"{path}: empty (expected a header q1..q7 and one pose a row)")
    header_line, header = rows[0][0], next(csv.reader([rows[0][1]]))
    names = [h.strip().lower() for h in header]
    wanted = [f"q{i}" for i in range(1, NQ + 1)]
    missing = [w for w in wanted if w not in names]
    if missing:
        raise UsageError(
            f"{path} line {header_line}: the header must name q1..q7; missing {', '.join(missing)}"
        )
    cols = [names.index(w) for w in wanted]
    out = []
    for n, line in rows[1:]:
        cells = next(csv.reader([line]))
        if len(cells) != len(names):
            raise UsageError(f"{path} line {n}: {len(cells)} values, but the header has {len(names)} columns")
        values = []
        for w, c in zip(wanted, cols, strict=True):
            try:
                values.append(float(cells[c]))
            except ValueError:
                raise UsageError(f"{path} line {n}: {w}: {cells[c].strip()!r} is not a number") from None
        out.append((f"line {n}", _file_pose(np.array(values), radians, f"{path} line {n}")))
    if not out:
        raise UsageError(f"{path}: no poses after the header")
    return out


def _classification_text(result: Classification) -> list[str]:
    lines = [f"q1..q7 (deg):   {'  '.join(_fixed(v) for v in np.degrees(result.q))}"]
    if not result.singular:
        far = "none found" if result.distance_deg is None else f"{result.distance_deg:.3f} deg away"
        lines.append(
            f"regular (rank 6): no exactly singular pose within {result.tol_deg:g} deg (nearest: {far})"
        )
        return lines
    kind = ", ".join(result.cases) if result.listed else "not one of the seed's cases (listed: false)"
    lines.append(f"singular, rank {result.rank}: {kind}")
    lines.append(f"  exactly singular pose classified, {result.distance_deg:.4f} deg away (deg):")
    lines.append(f"    {'  '.join(_fixed(v) for v in np.degrees(result.nearest))}")
    lines.append("  dependent joint axes there (circuits):")
    lines += [f"    {{{', '.join(map(str, r.axes))}}}: {r.text}" for r in result.relations]
    lines.append("  lost motion (wrenches reciprocal to every joint screw, base frame, mm):")
    for w in result.lost_motion:
        if w.axis is None:
            lines.append(
                f"    pure moment about {'  '.join(f'{v:.4f}' for v in w.moment)}: a rotation is lost"
            )
        else:
            p = "  ".join(_fixed(v * 1000, 2) for v in w.axis.point)
            d = "  ".join(f"{v:.4f}" for v in w.axis.direction)
            lines.append(f"    axis through ({p}) along ({d}), pitch {w.pitch * 1000:.2f} mm")
    return lines


def _cmd_classify(args: argparse.Namespace) -> int:
    if args.file is not None:
        if args.q:
            raise UsageError("give either joint values or --file, not both")
        poses = _read_poses(args.file, args.rad)
    else:
        poses = [("pose", _parse_pose(args.q, args.rad))]
    results = [(label, classify(q, args.tol_deg)) for label, q in poses]
    if args.json:
        docs = [r.to_dict() for _, r in results]
        print(json.dumps(docs if args.file is not None else docs[0]))
        return 0
    if args.file is None:
        print("\n".join(_classification_text(results[0][1])))
        return 0
    print(f"{'pose':<10} {'singular':<8} {'rank':>4} {'cases':<36} {'dist (deg)':>10}")
    for label, r in results:
        cases = ", ".join(r.cases) if r.listed else ("unlisted" if r.singular else "-")
        dist = "-" if r.distance_deg is None else f"{r.distance_deg:.4f}"
        print(f"{label:<10} {'yes' if r.singular else 'no':<8} {r.rank:>4} {cases:<36} {dist:>10}")
    return 0


def _scene_for(args: argparse.Namespace):
    """The scene ``show`` draws: a case or figure name, or --deg joint values."""
    from yumi_pin import viz  # loads meshcat: only for the commands that draw

    conventions = {"none": (), "both": CONVENTIONS}.get(args.arm_angle, (args.arm_angle,))
    reference = _parse_reference(args.reference)
    if args.name is not None and args.deg is not None:
        raise UsageError("give a case (e.g. A2a, C, Fig4) or --deg Q1..Q7, not both")
    if args.name is None and args.deg is None:
        raise UsageError("say what to show: a case (e.g. A2a, C, Fig4), a figure (e.g. fig3) or --deg Q1..Q7")
    try:
        if args.deg is not None:
            return viz.pose_scene(_parse_pose(args.deg, radians=False), args.tol_deg, conventions, reference)
        name = args.name.lower()
        cases = [e.case for e in paper_examples()]
        if name in {c.lower() for c in cases}:  # before the figures: "Fig4" is both
            return viz.case_scene(name, args.tol_deg, conventions, reference)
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
    from yumi_pin import viz

    if args.html is not None and not args.html.strip():
        raise UsageError("--html needs a file name")
    scene = _scene_for(args)
    if args.html is not None:
        try:
            path = viz.write_html(scene, args.html)
        except OSError as exc:
            raise UsageError(f"cannot write {args.html}: {exc.strerror or exc}") from None
        print(f"wrote {path} ({scene.title}; one self-contained page, open it in a browser)")
        return 0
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
        print("  colours: " + "; ".join(f"#{color:06x} {text}" for text, color in scene.legend), flush=True)
        try:
            time.sleep(args.timeout if args.timeout is not None else 10**9)
        except KeyboardInterrupt:
            pass
    print("stopped", flush=True)
    return 0


def _cmd_gallery(args: argparse.Namespace) -> int:
    from yumi_pin import viz

    if not args.out.strip():
        raise UsageError("--out needs a folder name")
    out = Path(args.out)
    if out.exists() and not out.is_dir():
        raise UsageError(f"{out} exists and is not a folder")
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


_NUMBER = r"(\d+\.?\d*|\.\d+)([eE][-+]?\d+)?"
# a negative number, or a comma-separated vector starting with one (--reference -0.8,0.1,0.5)
_NEGATIVE_NUMBER = re.compile(rf"^-{_NUMBER}(,\s*[-+]?{_NUMBER})*$|^-(inf|nan)$", re.IGNORECASE)


def _accept_negative_numbers(parser: argparse.ArgumentParser) -> None:
    # argparse takes "-1e-3" or "-inf" for an option; widen its (private) negative-number test so
    # joint values can be typed as they are. Without the attribute, "--" before the values works.
    if hasattr(parser, "_negative_number_matcher"):
        parser._negative_number_matcher = _NEGATIVE_NUMBER


def _non_negative(unit: str):
    """An argparse type: a finite number >= 0 of ``unit``."""

    def parse(text: str) -> float:
        try:
            value = float(text)
        except ValueError:
            raise argparse.ArgumentTypeError(f"{text!r} is not a number") from None
        if not (math.isfinite(value) and value >= 0):
            raise argparse.ArgumentTypeError(f"{text!r} must be a finite, non-negative number of {unit}")
        return value

    return parse


def _port(text: str) -> int:
    try:
        value = int(text)
    except ValueError:
        raise argparse.ArgumentTypeError(f"{text!r} is not a whole number") from None
    if not 1 <= value <= 65535:
        raise argparse.ArgumentTypeError(f"{text!r} is not a port number (1-65535)")
    return value


def _add_tol(p: argparse.ArgumentParser) -> None:
    p.add_argument(
        "--tol-deg",
        type=_non_negative("degrees"),
        default=TOL_DEG,
        metavar="DEG",
        help="singular within this joint-space distance (deg) of an exactly singular pose "
        f"(default {TOL_DEG:g})",
    )


def _add_reference(p: argparse.ArgumentParser) -> None:
    p.add_argument(
        "--reference",
        default="z",
        metavar="REF",
        help="arm-angle reference direction: z (default), y, axis1, or X,Y,Z in the base frame",
    )


def build_parser() -> argparse.ArgumentParser:
    parser = _Parser(
        prog="yumi-pin",
        description="Kinematics and singularities of ABB's single-arm YuMi (IRB 14050). "
        "Joint values are in the seed paper's order q1..q7 (ABB axes 1, 2, 7, 3, 4, 5, 6), "
        "in degrees unless --rad; positions in millimetres.",
    )
    parser.add_argument("--version", action="version", version=f"yumi-pin {__version__}")
    sub = parser.add_subparsers(dest="command", metavar="COMMAND")

    p = sub.add_parser(
        "tables",
        help="the seed's example poses, classified; exits 1 if any disagrees with the seed (main job)",
    )
    p.add_argument("--json", action="store_true", help="print a JSON array")
    _add_tol(p)
    p.set_defaults(func=_cmd_tables)

    p = sub.add_parser("fk", help="tool0 pose of a joint position")
    _accept_negative_numbers(p)
    p.add_argument("q", nargs="*", metavar="Q", help="q1..q7 (degrees; radians with --rad)")
    p.add_argument("--rad", action="store_true", help="joint values are in radians")
    _add_reference(p)
    p.add_argument("--json", action="store_true", help="print one JSON object")
    p.set_defaults(func=_cmd_fk)

    p = sub.add_parser(
        "arm-angle",
        help="arm angle (both conventions), algorithmic singularities, configuration label",
    )
    _accept_negative_numbers(p)
    p.add_argument("q", nargs="*", metavar="Q", help="q1..q7 (degrees; radians with --rad)")
    p.add_argument("--rad", action="store_true", help="joint values are in radians")
    p.add_argument(
        "--convention",
        choices=[*CONVENTIONS, "both"],
        default="both",
        help="abb (RobotStudio), seed (its Eq. 14) or both (default)",
    )
    _add_reference(p)
    p.add_argument("--json", action="store_true", help="print one JSON object")
    p.set_defaults(func=_cmd_arm_angle)

    p = sub.add_parser("classify", help="kinematic singularity classification (the seed's cases) of poses")
    _accept_negative_numbers(p)
    p.add_argument("q", nargs="*", metavar="Q", help="q1..q7 (degrees; radians with --rad)")
    p.add_argument("--rad", action="store_true", help="joint values (also in --file) are in radians")
    p.add_argument(
        "--file", metavar="PATH", help="poses to classify: .csv with a header q1..q7, or .npy (n x 7)"
    )
    _add_tol(p)
    p.add_argument("--json", action="store_true", help="print JSON: one object, or an array for --file")
    p.set_defaults(func=_cmd_classify)

    p = sub.add_parser(
        "show",
        help="3-D scene of a singular pose (meshcat): serve it locally, or --html FILE",
        description="Draw the arm, its joint axes L1..L7 and the geometry that makes a pose singular. "
        "CASE is one of the seed's examples (A1a .. B4c, C, Fig4) or a gallery figure "
        "(fig2a .. fig2i, fig3, fig4, unlisted); --deg gives joint values in degrees instead. "
        "Serves the scene on a local meshcat server and prints its URL, or with --html writes one "
        "self-contained page and exits.",
    )
    _accept_negative_numbers(p)
    p.add_argument("name", nargs="?", metavar="CASE", help="a case label (e.g. A2a, C, Fig4) or a figure")
    p.add_argument("--deg", nargs="+", metavar="Q", help="q1..q7 in degrees, instead of CASE")
    p.add_argument(
        "--html", metavar="FILE", help="write a self-contained HTML page and exit (no server left running)"
    )
    p.add_argument(
        "--arm-angle",
        choices=["none", *CONVENTIONS, "both"],
        default="none",
        help="also draw the arm angle (the seed's Fig. 3): abb (RobotStudio), seed, or both",
    )
    _add_reference(p)
    _add_tol(p)
    p.add_argument(
        "--port",
        type=_port,
        metavar="N",
        help="web port of the server, 1-65535 (default: first free from 7000)",
    )
    p.add_argument(
        "--timeout", type=_non_negative("seconds"), metavar="SECONDS", help="stop serving after this long"
    )
    p.set_defaults(func=_cmd_show)

    p = sub.add_parser(
        "gallery",
        help="static pages of the seed's figures (Fig. 2 a-i, 3, 4, an unlisted pose) and an index",
    )
    p.add_argument("--out", required=True, metavar="DIR", help="folder to write into (created if missing)")
    p.add_argument("--only", nargs="+", metavar="FIGURE", help="only these figures (e.g. fig2a fig3)")
    p.add_argument(
        "--thumbnails", action="store_true", help="picture each page for the index (needs Chromium)"
    )
    p.set_defaults(func=_cmd_gallery)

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
    try:
        args = parser.parse_args(argv)
    except SystemExit as exc:  # --help, --version, or a mistake argparse caught (already printed)
        return int(exc.code or 0)
    if args.command is None:
        parser.print_help()
        return 2
    try:
        return args.func(args)
    except UsageError as exc:
        print(f"yumi-pin {args.command}: error: {exc}", file=sys.stderr)
        return 2
    except BrokenPipeError:  # the reader went away (yumi-pin ... | head): stop quietly
        sys.stdout = open(os.devnull, "w")  # Python flushes stdout again at exit
        return 141

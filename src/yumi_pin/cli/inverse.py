"""The inverse-kinematics commands: ``ik``, ``arm-angles`` and ``escape``.

Like RobotStudio: millimetres and degrees in and out, tool0 in the base frame, the orientation as
roll-pitch-yaw (``R = Rz(Y) Ry(P) Rx(R)``, as ``fk`` prints it) or a quaternion w x y z, or a RAPID
robtarget pasted as it is; the arm angle in RobotStudio's convention unless ``--convention seed``.
"""

from __future__ import annotations

import argparse
import math
import sys

import numpy as np

from yumi_pin.arms import YUMI
from yumi_pin.cli.args import (
    UsageError,
    accept_negative_numbers,
    add_arm,
    add_reference,
    arm_of,
    parse_reference,
)
from yumi_pin.cli.inverse_output import (
    dumps,
    plot_map,
    plot_path,
    print_escape,
    print_map,
    print_solutions,
    solution_report,
)
from yumi_pin.cli.joint_order import JointOrder, add_abb
from yumi_pin.cli.limits import check_limits
from yumi_pin.cli.pose_args import add_joint_values, parse_pose
from yumi_pin.errors import InputError, RepresentationSingularityError
from yumi_pin.geometry import pose_matrix
from yumi_pin.inverse import IKSolution, arm_angle_map, best_arm_angle, escape, ik
from yumi_pin.inverse.rapid import RapidError, parse_jointtarget, parse_robtarget
from yumi_pin.redundancy import CONVENTIONS

__all__ = ["add_commands"]


def _numbers(values, n: int, option: str, unit: str) -> np.ndarray:
    if values is None:
        return None
    if len(values) != n:
        raise UsageError(f"{option} takes {n} numbers ({unit}), got {len(values)}")
    out = []
    for text in values:
        try:
            v = float(text)
        except ValueError:
            raise UsageError(f"{option}: {text!r} is not a number") from None
        if not math.isfinite(v):
            raise UsageError(f"{option}: {text!r} is not a finite number")
        out.append(v)
    return np.array(out)


def _pose(args: argparse.Namespace) -> tuple[np.ndarray, float | None]:
    """tool0 (4x4, metres) from --xyz with --rpy or --quat, or --robtarget; and the robtarget's arm
    angle (rad) if it has one."""
    if args.xyz is not None and args.robtarget is not None:
        raise UsageError("give the pose as --xyz X Y Z (mm) or as --robtarget, not both")
    if args.xyz is None and args.robtarget is None:
        raise UsageError(
            "give the pose as --xyz X Y Z (mm) with --rpy R P Y or --quat W X Y Z, or as --robtarget"
        )
    if args.robtarget is not None:
        if args.rpy is not None or args.quat is not None:
            raise UsageError("--robtarget holds the orientation: leave out --rpy and --quat")
        try:
            target = parse_robtarget(args.robtarget)
        except RapidError as exc:
            raise UsageError(str(exc)) from None
        return target.pose, target.arm_angle
    xyz = _numbers(args.xyz, 3, "--xyz", "millimetres")
    if (args.rpy is None) == (args.quat is None):
        raise UsageError("give the orientation as --rpy R P Y (deg) or --quat W X Y Z, one of them")
    if args.rpy is not None:
        return pose_matrix(xyz / 1000.0, rpy=np.radians(_numbers(args.rpy, 3, "--rpy", "degrees"))), None
    try:
        pose = pose_matrix(xyz / 1000.0, quaternion=_numbers(args.quat, 4, "--quat", "w x y z"))
    except InputError as exc:
        raise UsageError(f"--quat: {exc}") from None
    return pose, None


def _arm_angle(args: argparse.Namespace, from_target: float | None) -> float:
    if args.arm_angle is not None:
        value = _numbers([args.arm_angle], 1, "--arm-angle", "degrees")[0]
        return math.radians(value)
    if from_target is not None:
        if args.convention != "abb":
            raise UsageError(
                "a robtarget's eax_a is RobotStudio's arm angle: use --convention abb or --arm-angle"
            )
        return from_target
    raise UsageError("give --arm-angle DEG (or a robtarget whose eax_a holds it)")


def _config(values) -> tuple[int, int, int] | None:
    if values is None:
        return None
    signs = {"+": 1, "+1": 1, "1": 1, "-": -1, "-1": -1}
    if len(values) != 3 or any(v not in signs for v in values):
        raise UsageError(
            f"--config takes three signs s2 s6 sdet, each + or - (or 1, -1), got {' '.join(values)}"
        )
    return tuple(signs[v] for v in values)


def _add_pose_options(p: argparse.ArgumentParser) -> None:
    accept_negative_numbers(p)
    p.add_argument("--xyz", nargs="+", metavar="MM", help="tool0 position X Y Z in the base frame (mm)")
    p.add_argument(
        "--rpy", nargs="+", metavar="DEG", help="tool0 roll pitch yaw (deg): R = Rz(Y) Ry(P) Rx(R)"
    )
    p.add_argument("--quat", nargs="+", metavar="Q", help="tool0 orientation quaternion W X Y Z")
    p.add_argument(
        "--robtarget", metavar="TEXT", help='a RAPID robtarget "[[x,y,z],[q1..q4],[cf..],[eax..]]"'
    )
    p.add_argument("--config", nargs="+", metavar="S", help="configuration label s2 s6 sdet, each + or -")
    p.add_argument("--all", action="store_true", help="also the solutions outside the joint limits")
    _add_arm_angle_options(p)
    p.add_argument("--json", action="store_true", help="print one JSON object")
    add_abb(
        p,
        "print joint values in ABB's order, as the FlexPendant and a RAPID jointtarget list them: axes "
        "1..6 then axis 7 (rax_1..rax_6, eax_a), i.e. YuMi's q1 q2 q4 q5 q6 q7 q3; with --json, also "
        "as *_abb_deg objects keyed rax_1..eax_a",
    )


def _cmd_ik(args: argparse.Namespace) -> int:
    order = JointOrder.of(args, YUMI)
    pose, from_target = _pose(args)
    psi = _arm_angle(args, from_target)
    config = _config(args.config)
    reference = parse_reference(args.reference)
    try:
        result = ik(pose, psi, args.convention, reference, within_limits=not args.all, config=config)
    except RepresentationSingularityError as exc:
        raise UsageError(str(exc)) from None
    except ValueError as exc:
        raise UsageError(str(exc)) from None
    conf = parse_robtarget(args.robtarget).conf if args.robtarget is not None else None
    IKSolution.find_singular_distances(result.solutions)  # all at once: one stack of solves
    if args.json:
        report = {
            "arm_angle_deg": math.degrees(psi),
            "robtarget_conf": list(conf) if conf else None,
            "convention": args.convention,
            "within_limits_only": not args.all,
            "config": list(config) if config else None,
            "solutions": [solution_report(s, pose, conf, order) for s in result],
            "reason": result.reason,
            "nearest_arm_angle_deg": None
            if result.nearest_arm_angle is None
            else math.degrees(result.nearest_arm_angle),
        }
        print(dumps(report))
    else:
        print_solutions(result, pose, args.rapid, conf, order)
    return 0 if len(result) else 1


def _cmd_arm_angles(args: argparse.Namespace) -> int:
    order = JointOrder.of(args, YUMI)
    pose, _ = _pose(args)
    config = _config(args.config)
    reference = parse_reference(args.reference)
    step = _numbers([args.step], 1, "--step", "degrees")[0]
    if not 0.05 <= step <= 45:
        raise UsageError(f"--step must be between 0.05 and 45 degrees, got {args.step}")
    if args.best and (args.no_distance or args.all):
        raise UsageError(
            "--best weighs the joint-limit margin and the distance to singular poses: "
            "leave out --no-distance and --all"
        )
    if args.plot is not None:
        plot_path(args.plot)  # a bad name is a usage error before the sweep, not after it
    progress = _progress() if sys.stderr.isatty() else None
    try:
        m = arm_angle_map(
            pose,
            args.convention,
            reference,
            not args.all,
            config,
            math.radians(step),
            singular_distance=not args.no_distance,
            progress=progress,
        )
        best = None
        if args.best:
            best = [
                best_arm_angle(pose, c, args.convention, reference, math.radians(step), amap=m)
                for c in m.configs
            ]
    except (RepresentationSingularityError, ValueError) as exc:
        raise UsageError(str(exc)) from None
    if args.plot is not None:
        plot_map(m, args.plot, best)
    print_map(m, args.json, best, order)
    return 0 if m.intervals else 1


def _progress():
    def report(done: int, total: int) -> None:
        print(f"\rsweeping the arm angle: {done}/{total}", end="" if done < total else "\n", file=sys.stderr)

    return report


def _cmd_escape(args: argparse.Namespace) -> int:
    arm = arm_of(args)
    order = JointOrder.of(args, arm)
    if arm.name != "yumi" and (args.rapid or args.jointtarget is not None):
        raise UsageError("--rapid and --jointtarget are RAPID, for YuMi only")
    if args.jointtarget is not None:
        if args.q:
            raise UsageError("give the joint values or --jointtarget, not both")
        if args.rad:
            raise UsageError("--rad is for joint values typed as numbers: a jointtarget is in degrees")
        try:
            q = parse_jointtarget(args.jointtarget).q
        except RapidError as exc:
            raise UsageError(str(exc)) from None
    else:
        q = parse_pose(args.q, args.rad, arm, abb=order.abb)
    check_limits(args, arm, q)
    clearance = _numbers([args.clearance], 1, "--clearance", "degrees")[0]
    if not 0 < clearance <= 90:
        raise UsageError(f"--clearance must be more than 0 and at most 90 degrees, got {args.clearance}")
    try:
        e = escape(
            q,
            math.radians(clearance),
            args.convention,
            parse_reference(args.reference),
            other_solutions=not args.no_jump,
            arm=arm,
        )
    except ValueError as exc:
        raise UsageError(str(exc)) from None
    print_escape(e, args.json, args.rapid, order)
    return 0 if e.escaped else 1


def _add_arm_angle_options(p: argparse.ArgumentParser) -> None:
    """``--convention`` and ``--reference`` of the arm angle."""
    p.add_argument(
        "--convention",
        choices=[str(c) for c in CONVENTIONS],
        default="abb",
        help="arm-angle convention: abb (RobotStudio, default) or seed (its Eq. 14)",
    )
    add_reference(p)


def add_commands(sub: argparse._SubParsersAction) -> None:
    """Register ``ik``, ``arm-angles`` and ``escape``."""
    p = sub.add_parser(
        "ik",
        help="every joint solution of a tool0 pose and arm angle (mm, deg)",
        description="Every joint solution of a tool0 pose at an arm angle. Millimetres and degrees "
        "like RobotStudio; joints in the seed's order q1..q7 (ABB axes 1, 2, 7, 3, 4, 5, 6), or "
        "in ABB's with --abb. "
        "Exit code 1 when there is no solution (the reason is printed).",
    )
    _add_pose_options(p)
    p.add_argument("--arm-angle", metavar="DEG", help="the arm angle (deg); a robtarget's eax_a by default")
    p.add_argument(
        "--rapid", action="store_true", help="print each solution as a robtarget and a jointtarget"
    )
    p.set_defaults(func=_cmd_ik)

    p = sub.add_parser(
        "arm-angles",
        help="the arm angles at which a tool0 pose has a solution, per configuration",
        description="Sweep the arm angle of a tool0 pose and print, per configuration label, the "
        "intervals (deg) where a solution exists within the joint limits, with the smallest "
        "joint-limit margin and distance to a singular pose (deg, joint space) along them. "
        "Exits 1 when there is no such arm angle (the pose is out of reach within the limits).",
    )
    _add_pose_options(p)
    p.add_argument("--step", default="2", metavar="DEG", help="sweep step (deg, default 2)")
    p.add_argument("--plot", metavar="FILE", help="draw the intervals (PNG, SVG or PDF; needs matplotlib)")
    p.add_argument("--best", action="store_true", help="also the best arm angle of each configuration")
    p.add_argument("--no-distance", action="store_true", help="skip the distance to singular poses (faster)")
    p.set_defaults(func=_cmd_arm_angles)

    p = sub.add_parser(
        "escape",
        help="joint values with the same tool0 pose, away from singular poses",
        description="Move a joint position along its self-motion (tool0 held still) until it is "
        "--clearance (deg, joint space) from the nearest singular pose, with the least joint motion "
        "(the seed's Section 4.3). Exit code 1 if it cannot be escaped.",
    )
    add_joint_values(p)
    p.add_argument("--jointtarget", metavar="TEXT", help="the joint position as a RAPID jointtarget")
    p.add_argument("--clearance", default="5", metavar="DEG", help="distance to reach (deg, default 5)")
    p.add_argument("--no-jump", action="store_true", help="do not look for another solution of the pose")
    _add_arm_angle_options(p)
    p.add_argument("--rapid", action="store_true", help="print the result as a jointtarget too")
    p.add_argument("--json", action="store_true", help="print one JSON object")
    add_arm(p)
    p.set_defaults(func=_cmd_escape)

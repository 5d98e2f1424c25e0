"""The kinematics commands: ``fk`` and ``arm-angle``.

Degrees and millimetres in and out, like RobotStudio (``--rad`` for joint input in radians);
joint values in the seed's order q1..q7, or ABB's with ``--abb`` (:mod:`yumi_pin.cli.joint_order`).
``fk --json`` names each field's unit: ``position_mm``, ``rpy_deg``, ``matrix_m`` (the 4x4 pose,
translation in metres, as :func:`yumi_pin.fk` returns it).
"""

from __future__ import annotations

import argparse
import math
from collections.abc import Sequence

import numpy as np

from yumi_pin.arms import YUMI
from yumi_pin.cli.args import (
    add_reference,
    fixed,
    parse_reference,
    reference_label,
)
from yumi_pin.cli.joint_order import JointOrder
from yumi_pin.cli.json_output import dumps
from yumi_pin.cli.limits import check_limits
from yumi_pin.cli.pose_args import add_joint_values, parse_pose
from yumi_pin.errors import RepresentationSingularityError
from yumi_pin.geometry import matrix_to_quaternion, matrix_to_rpy
from yumi_pin.kinematics import State
from yumi_pin.redundancy import CONVENTIONS, arm_angle
from yumi_pin.singularities import algorithmic_singularities, config_label, kinematic_limitation

__all__ = ["add_commands"]


def _arm_angles(state: State, reference: str | np.ndarray, conventions: Sequence[str]) -> dict:
    """``{convention: {"deg": value or None, "undefined": reason or None}}``."""
    out = {}
    for convention in conventions:
        try:
            deg = math.degrees(arm_angle(state, convention, reference))
            out[str(convention)] = {"deg": deg, "undefined": None}
        except RepresentationSingularityError as exc:
            reason = f"undefined (representation singularity: {exc.reason})"
            out[str(convention)] = {"deg": None, "undefined": reason}
    return out


def _pose_report(state: State, reference: str | np.ndarray = "z") -> dict:
    """What ``fk`` reports, one unit per field: degrees, millimetres, and the 4x4 pose in metres."""
    pose = state.fk
    return {
        "q_deg": np.degrees(state.q).tolist(),
        "position_mm": (pose[:3, 3] * 1000).tolist(),
        "rpy_deg": np.degrees(matrix_to_rpy(pose[:3, :3])).tolist(),
        "quaternion_wxyz": matrix_to_quaternion(pose[:3, :3]).tolist(),
        "matrix_m": pose.tolist(),
        "within_limits": state.arm.within_limits(state.q),
        "arm_angle_reference": reference_label(reference),
        "arm_angle_deg": {c: a["deg"] for c, a in _arm_angles(state, reference, CONVENTIONS).items()},
        "config_label": list(config_label(state)),
    }


def _angle_text(value: float | None) -> str:
    return "undefined (representation singularity)" if value is None else fixed(value)


def _cmd_fk(args: argparse.Namespace) -> int:
    order = JointOrder.of(args, YUMI)
    state = State(parse_pose(args.q, args.rad, abb=order.abb))
    check_limits(args, YUMI, state.q)
    report = order.annotate(_pose_report(state, parse_reference(args.reference)), {"q_deg": state.q})
    if args.json:
        print(dumps(report))
        return 0
    fmt = "  ".join
    print(f"{order.heading() + ':':<20} {fmt(fixed(v, 4) for v in np.degrees(order.shown(state.q)))}")
    print("tool0 in the base frame:")
    print(f"  position (mm):     {fmt(fixed(v, 4) for v in report['position_mm'])}")
    print(f"  R P Y (deg):       {fmt(fixed(v, 4) for v in report['rpy_deg'])}   (R = Rz(Y) Ry(P) Rx(R))")
    print(f"  quaternion w x y z: {fmt(fixed(v, 8) for v in report['quaternion_wxyz'])}")
    print(f"within joint limits: {'yes' if report['within_limits'] else 'no'}")
    angles = report["arm_angle_deg"]
    print(f"arm angle (deg), reference {args.reference}:")
    print(f"  abb (RobotStudio): {_angle_text(angles['abb'])}")
    print(f"  seed (Eq. 14):     {_angle_text(angles['seed'])}")
    print(f"configuration (sign q2, sign q6, sign det J_-3): {config_label(state)}")
    return 0


def _cmd_arm_angle(args: argparse.Namespace) -> int:
    order = JointOrder.of(args, YUMI)
    state = State(parse_pose(args.q, args.rad, abb=order.abb))
    within = check_limits(args, YUMI, state.q)
    reference = parse_reference(args.reference)
    conventions = CONVENTIONS if args.convention == "both" else (args.convention,)
    angles = _arm_angles(state, reference, conventions)
    # The singularity check follows the angle asked for; with both, the one RobotStudio uses.
    check_convention = "seed" if args.convention == "seed" else "abb"
    found = algorithmic_singularities(state, check_convention, reference)
    m = found.measures
    measures = {
        "shoulder_abs_q2_deg": math.degrees(m["shoulder"]),
        "wrist_abs_q6_deg": math.degrees(m["wrist"]),
        "augmentation_rad_per_rad": None if math.isnan(m["augmentation"]) else m["augmentation"],
        "representation_sine": m["representation"],
    }
    limitation = kinematic_limitation(state)
    label = config_label(state)
    distance = None if math.isnan(limitation.distance) else math.degrees(limitation.distance)
    report = {
        "q_deg": np.degrees(state.q).tolist(),
        "within_limits": within,
        "reference": reference_label(reference),
        "arm_angle_deg": {c: a["deg"] for c, a in angles.items()},
        "undefined": {c: a["undefined"] for c, a in angles.items() if a["undefined"]},
        "algorithmic_singularities": {
            "convention": check_convention,
            "names": [str(n) for n in found.names],
            "tol": found.tol,
            "measures": measures,
        },
        "config_label": list(label),
        "kinematic_limitation": {"det_j_minus_3": limitation.det, "distance_deg": distance},
    }
    report = order.annotate(report, {"q_deg": state.q})
    if args.json:
        print(dumps(report))
        return 0
    names = {"abb": "abb (RobotStudio):", "seed": "seed (Eq. 14):"}
    print(f"{order.heading() + ':':<15} {'  '.join(fixed(v, 4) for v in np.degrees(order.shown(state.q)))}")
    print(f"arm angle (deg), reference {args.reference}:")
    for c, a in angles.items():
        print(f"  {names[c]:<19}{a['undefined'] or fixed(a['deg'])}")
    print(f"algorithmic singularities ({check_convention}, tol {found.tol:g}): {', '.join(found) or 'none'}")
    aug = measures["augmentation_rad_per_rad"]
    print(
        f"  |q2| = {fixed(measures['shoulder_abs_q2_deg'], 4)} deg, "
        f"|q6| = {fixed(measures['wrist_abs_q6_deg'], 4)} deg, "
        f"arm-angle rate of the self-motion = {'n/a' if aug is None else f'{aug:.2e}'} rad/rad, "
        f"representation sine = {fixed(measures['representation_sine'], 4)}"
    )
    print(f"configuration (sign q2, sign q6, sign det J_-3): {label}")
    far = "n/a" if distance is None else f"{fixed(distance, 3)} deg"
    print(f"distance to the third boundary, det J_-3 = 0 (ABB's 'kinematic limitation'): {far}")
    return 0


def add_commands(sub: argparse._SubParsersAction) -> None:
    """Register ``fk`` and ``arm-angle``."""
    p = sub.add_parser("fk", help="tool0 pose of a joint position")
    add_joint_values(p)
    add_reference(p)
    p.add_argument("--json", action="store_true", help="print one JSON object")
    p.set_defaults(func=_cmd_fk)

    p = sub.add_parser(
        "arm-angle",
        help="arm angle (both conventions), algorithmic singularities, configuration label",
    )
    add_joint_values(p)
    p.add_argument(
        "--convention",
        choices=[*(str(c) for c in CONVENTIONS), "both"],
        default="both",
        help="abb (RobotStudio), seed (its Eq. 14) or both (default)",
    )
    add_reference(p)
    p.add_argument("--json", action="store_true", help="print one JSON object")
    p.set_defaults(func=_cmd_arm_angle)

"""The ``collisions`` command: which pairs of links collide at a pose
(:func:`yumi_pin.kinematics.collision.self_collision`).

Degrees in (``--rad`` for radians), the seed's order q1..q7 or ABB's with ``--abb``.
"""

from __future__ import annotations

import argparse

import numpy as np

from yumi_pin.cli.args import add_arm, arm_of, fixed
from yumi_pin.cli.joint_order import JointOrder
from yumi_pin.cli.json_output import dumps
from yumi_pin.cli.limits import check_limits
from yumi_pin.cli.pose_args import add_joint_values, parse_pose
from yumi_pin.kinematics.collision import checked_pairs, self_collision
from yumi_pin.kinematics.model import srdf_path

__all__ = ["add_commands"]


def _cmd_collisions(args: argparse.Namespace) -> int:
    arm = arm_of(args)
    order = JointOrder.of(args, arm)
    q = parse_pose(args.q, args.rad, arm, order.abb)
    within = check_limits(args, arm, q)
    colliding = self_collision(q, arm=arm)
    checked = checked_pairs(arm)
    if args.json:
        record = {
            "q_deg": np.degrees(q).tolist(),
            "within_limits": within,
            "colliding": [list(p) for p in colliding],
            "checked": [list(p) for p in checked],
        }
        print(dumps(order.annotate(record, {"q_deg": q})))
        return 0
    srdf = srdf_path(arm)
    source = f"the SRDF, {srdf.name}" if srdf is not None else "computed for this arm"
    shown = "  ".join(fixed(v, 4) for v in np.degrees(order.shown(q)))
    print(f"{order.heading()}: {shown}{'' if within else '  (outside the joint limits)'}")
    print(f"pairs of links checked ({source}): " + (", ".join(f"{a}-{b}" for a, b in checked) or "none"))
    if colliding:
        print("colliding: " + ", ".join(f"{a} and {b}" for a, b in colliding))
    else:
        print("colliding: none")
    return 0


def add_commands(sub: argparse._SubParsersAction) -> None:
    """Register ``collisions``."""
    p = sub.add_parser(
        "collisions",
        help="the pairs of links whose collision shapes meet at a joint position (the SRDF's pairs)",
    )
    add_joint_values(p)
    p.add_argument("--json", action="store_true", help="print one JSON object")
    add_arm(p)
    p.set_defaults(func=_cmd_collisions)

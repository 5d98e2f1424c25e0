"""The singularity commands: ``classify`` (poses, or a file of them) and ``tables`` (the main job)."""

from __future__ import annotations

import argparse

import numpy as np

from yumi_pin.cli.args import UsageError, add_arm, add_tol, arm_of, fixed, scientific
from yumi_pin.cli.batch import add_batch_options, classify_file
from yumi_pin.cli.batch_output import FORMATS
from yumi_pin.cli.joint_order import JointOrder
from yumi_pin.cli.json_output import dumps
from yumi_pin.cli.limits import check_limits
from yumi_pin.cli.pose_args import add_joint_values, parse_pose
from yumi_pin.seed import tables
from yumi_pin.singularities import Classification, classify
from yumi_pin.tolerances import RATIO_FLOOR

__all__ = ["add_classify", "add_commands"]


def _cmd_tables(args: argparse.Namespace) -> int:
    rows = tables(tol_deg=args.tol_deg)
    failed = [row.case for row in rows if not row.agrees]
    if args.json:
        print(dumps([row.to_dict() for row in rows]))
        return 1 if failed else 0
    print("The seed's example poses (Tables 2-3, category C, Fig. 4), classified by yumi-pin.")
    print(f"rank, cases: at the exactly singular pose classified, within {args.tol_deg:g} deg (joint-space")
    print("norm) of the printed one: where the seed's case holds if it does, else the nearest singular pose;")
    print("dist: joint-space distance to it (deg; for a regular pose, to the nearest singular pose found);")
    print("sv ratio: smallest / largest singular value of J at the printed pose (~0: close to singular;")
    print(f"0: below {RATIO_FLOOR:g}, where its digits would be rounding).")
    print()
    head = f"{'case':<5} {'rank':>4} {'rank':>4} {'cases found':<24} {'dist':>7} {'sv ratio':>9}  {'ok':<3}"
    print(f"{head} seed's condition")
    print(f"{'':<5} {'seed':>4} {'ours':>4}")
    for row in rows:
        dist = "-" if row.distance_deg is None else fixed(row.distance_deg, 3)
        found = ", ".join(row.cases) or ("none" if row.rank == 6 else "singular, unlisted")
        ok = "yes" if row.agrees else "NO"
        ratio = scientific(row.sv_ratio)
        cells = f"{row.case:<5} {row.seed_rank:>4} {row.rank:>4} {found:<24} {dist:>7} {ratio:>9}"
        print(f"{cells}  {ok:<3} {row.condition}")
    print()
    if failed:
        print(f"{len(failed)} of {len(rows)} examples disagree with the seed: {', '.join(failed)}")
        return 1
    print(f"all {len(rows)} examples agree with the seed")
    return 0


def _classification_text(result: Classification, order: JointOrder) -> list[str]:
    """What ``classify`` prints for one pose: degrees, millimetres; joint values in ``order``."""
    lines = [f"{order.heading() + ':':<15} {'  '.join(fixed(v) for v in np.degrees(order.shown(result.q)))}"]
    if not result.singular:
        lines.append(f"regular (rank 6): no exactly singular pose within {result.tol_deg:g} deg")
        lines.append(f"  {_bracket(result)}")
        return lines
    if result.arm is not None and result.arm.cases is None:
        kind = "the arm has no case catalogue (rank, circuits and lost motion below)"
    elif result.listed:
        kind = ", ".join(result.cases)
    else:
        whose = "the seed's" if result.arm is None or result.arm.name == "yumi" else "the arm's"
        kind = f"not one of {whose} cases (listed: false)"
    lines.append(f"singular, rank {result.rank}: {kind}")
    where = f"ABB {order.span}, deg" if order.abb else "deg"
    lines.append(f"  exactly singular pose classified, {fixed(result.distance_deg, 4)} deg away ({where}):")
    lines.append(f"    {'  '.join(fixed(v) for v in np.degrees(order.shown(result.nearest)))}")
    numbers = ", seed joint numbers" if order.abb else ""
    lines.append(f"  dependent joint axes there (circuits{numbers}):")
    lines += [f"    {{{', '.join(map(str, r.axes))}}}: {r.text}" for r in result.relations]
    lines.append("  lost motion (wrenches reciprocal to every joint screw, base frame, mm):")
    for w in result.lost_motion:
        if w.axis is None:
            lines.append(
                f"    pure moment about {'  '.join(fixed(v, 4) for v in w.moment)}: a rotation is lost"
            )
        else:
            p = "  ".join(fixed(v * 1000, 2) for v in w.axis.point)
            d = "  ".join(fixed(v, 4) for v in w.axis.direction)
            lines.append(f"    axis through ({p}) along ({d}), pitch {fixed(w.pitch * 1000, 2)} mm")
    return lines


def _bracket(result: Classification) -> str:
    """Where the nearest singular pose lies: the nearest found, and the certified bound below it."""
    below = f"none closer than {fixed(result.clearance_deg, 3)} deg"
    if result.singular_distance_deg is None:
        return f"nearest singular pose: none found by the search ({below}, certified)"
    return f"nearest singular pose found: {fixed(result.singular_distance_deg, 3)} deg ({below}, certified)"


def _cmd_classify(args: argparse.Namespace) -> int:
    kind = "json" if args.json else args.format
    arm = arm_of(args)
    if args.file is not None:
        if args.q:
            raise UsageError("give either joint values or --file, not both")
        if args.thorough:
            raise UsageError("--thorough is for one pose; --file runs the batch engine's search")
        return classify_file(args, kind or "table", arm)
    if args.output is not None or kind not in (None, "table", "json"):
        raise UsageError("--output and --format csv/jsonl are for --file; one pose prints text or --json")
    order = JointOrder.of(args, arm)
    q = parse_pose(args.q, args.rad, arm, abb=order.abb)
    check_limits(args, arm, q)
    try:
        result = classify(q, tol_deg=args.tol_deg, thorough=args.thorough, arm=arm)
    except ValueError as exc:  # an arm of fewer than six joints
        raise UsageError(str(exc)) from None
    if kind == "json":
        print(dumps(order.annotate(result.to_dict(), {"q_deg": result.q, "nearest_deg": result.nearest})))
        return 0
    print("\n".join(_classification_text(result, order)))
    return 0


def add_commands(sub: argparse._SubParsersAction) -> None:
    """Register ``tables``."""
    p = sub.add_parser(
        "tables",
        help="the seed's example poses, classified; exits 1 if any disagrees with the seed (main job)",
    )
    p.add_argument("--json", action="store_true", help="print a JSON array")
    add_tol(p)
    p.set_defaults(func=_cmd_tables)


def add_classify(sub: argparse._SubParsersAction) -> None:
    """Register ``classify``."""
    p = sub.add_parser("classify", help="kinematic singularity classification (the seed's cases) of poses")
    add_joint_values(
        p,
        rad_help="joint values (also in --file) are in radians",
        abb_help="joint values typed, and a plain .npy --file, are in ABB's order: axes 1..6 then axis 7 "
        "(rax_1..rax_6, eax_a), i.e. YuMi's q1 q2 q4 q5 q6 q7 q3 (a .csv header or .npy field names "
        "rax_1..rax_6, eax_a say so themselves); joint values are printed in that order too (joint "
        "numbers in circuits stay the seed's)",
    )
    p.add_argument(
        "--file",
        metavar="PATH",
        help="poses to classify with the batch engine, streamed: .csv with a header q1..q7 (or ABB's "
        "rax_1..rax_6, eax_a), or .npy (n x 7, or a structured array with those field names)",
    )
    add_tol(p)
    p.add_argument("--json", action="store_true", help="print JSON: one object, or an array for --file")
    p.add_argument(
        "--format", choices=FORMATS, default=None,
        help="with --file: table (default), csv, json (an array) or jsonl (one object a line); degrees",
    )  # fmt: skip
    p.add_argument("--output", metavar="PATH", help="with --file: write the results here (default stdout)")
    p.add_argument(
        "--thorough",
        action="store_true",
        help="one pose: search for the nearest singular pose from more starts (about 0.5 s; matters for "
        "a pose far from any singular one)",
    )
    add_batch_options(p)
    add_arm(p)
    p.set_defaults(func=_cmd_classify)

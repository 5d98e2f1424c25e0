"""The ``lowest-rank`` command: the lowest rank an arm's joint screws reach, found by a search."""

from __future__ import annotations

import argparse

import numpy as np

from yumi_pin.cli.args import UsageError, add_arm, arm_of, fixed
from yumi_pin.cli.json_output import dumps
from yumi_pin.singularities import LowestRank, lowest_rank

__all__ = ["MAX_STARTS", "add_commands"]

#: The most starts the command line takes (the search's time grows with them).
MAX_STARTS = 4096


def _whole(text: str, option: str) -> int:
    try:
        return int(text)
    except ValueError:
        raise UsageError(f"{option} {text!r}: give a whole number") from None


def _joints(text: str | None, nq: int) -> list[int] | None:
    if text is None:
        return None
    numbers = []
    for p in (part.strip() for part in text.split(",")):
        if not (p.isascii() and p.isdigit()):
            raise UsageError(
                f"--joints {text!r}: give joint numbers 1..{nq} separated by commas, e.g. 2,3,4,5"
            )
        numbers.append(int(p))
    return numbers


def _text(result: LowestRank, title: str) -> list[str]:
    joints = ", ".join(map(str, result.joints))
    where = "within the joint limits" if result.within_limits else "all of joint space ([-180, 180] deg)"
    lines = [
        f"{title}: joint screws {joints}, rank {result.full_rank} at a generic pose.",
        f"Searched {where} from {result.starts} random starts per deficiency (seed {result.seed});",
        "objective: the sum of the k smallest singular values of the balanced screws (dimensionless).",
        "",
    ]
    for s in result.searches:
        rank = result.full_rank - s.k
        verdict = f"reached from {s.reached} of {result.starts} starts" if s.reached else "not reached"
        lines.append(f"k={s.k}: rank {rank} {verdict}; best objective {s.best:.3g}")
    lines += [
        "",
        f"lowest rank found: {result.rank}",
        f"  pose q1..q{len(result.q)} (deg): {'  '.join(fixed(v) for v in np.degrees(result.q))}",
    ]
    if result.circuits:
        sets = ", ".join("{" + ", ".join(map(str, c)) + "}" for c in result.circuits)
        lines.append(f"  circuits (dependent joint screws, joint numbers): {sets}")
    else:
        lines.append("  circuits: none (the screws are independent there)")
    lines.append(f"  balanced singular values: {'  '.join(f'{v:.3g}' for v in result.singular_values)}")
    below = [s for s in result.searches if s.k == result.full_rank - result.rank + 1]
    if below:
        lines.append(
            f"A rank not reached is evidence, not proof: rank {result.rank - 1} was missed by "
            f"{below[0].best:.3g} (the best objective)."
        )
    return lines


def _cmd_lowest_rank(args: argparse.Namespace) -> int:
    arm = arm_of(args)
    starts = _whole(args.starts, "--starts")
    if not 1 <= starts <= MAX_STARTS:
        raise UsageError(f"--starts {args.starts!r}: give 1..{MAX_STARTS} starts")
    seed = _whole(args.seed, "--seed")
    try:
        result = lowest_rank(
            arm,
            joints=_joints(args.joints, arm.nq),
            starts=starts,
            seed=seed,
            within_limits=args.within_limits,
        )
    except ValueError as exc:
        raise UsageError(str(exc)) from None
    if args.json:
        print(dumps(result.to_dict()))
        return 0
    print("\n".join(_text(result, arm.title)))
    return 0


def add_commands(sub: argparse._SubParsersAction) -> None:
    """Register ``lowest-rank``."""
    p = sub.add_parser(
        "lowest-rank",
        help="the lowest rank the joint screws (or a subset) reach, found by a search, with a pose (deg)",
    )
    add_arm(p)
    p.add_argument(
        "--joints", metavar="LIST", help="the subset of joint screws, e.g. 2,3,4,5 (default: all joints)"
    )
    p.add_argument("--starts", default="64", metavar="N", help="random starts per deficiency (default 64)")
    p.add_argument("--seed", default="0", metavar="S", help="random seed, a whole number >= 0 (default 0)")
    p.add_argument(
        "--within-limits",
        action="store_true",
        help="search within the joint limits (default: all of joint space)",
    )
    p.add_argument("--json", action="store_true", help="print JSON (radians in q, degrees in q_deg)")
    p.set_defaults(func=_cmd_lowest_rank)

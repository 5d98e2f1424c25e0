"""What the inverse-kinematics commands print and draw: millimetres and degrees, like RobotStudio;
joint values in the seed's order q1..q7, or with ``--abb`` in ABB's (a
:class:`yumi_pin.cli.joint_order.JointOrder`: ABB headings, and ``*_abb_deg`` JSON keys beside the
seed-order ones)."""

from __future__ import annotations

import math
import sys

import numpy as np

from yumi_pin.arms import YUMI
from yumi_pin.cli.args import UsageError, fixed, one_line, plot_path
from yumi_pin.cli.joint_order import JointOrder
from yumi_pin.cli.json_output import dumps
from yumi_pin.inverse import ArmAngleMap, Escape, IKResult, IKSolution
from yumi_pin.inverse.rapid import format_jointtarget, format_robtarget, quadrant_matches, robtarget_conf
from yumi_pin.redundancy import arm_angle
from yumi_pin.tolerances import RESIDUAL_FLOOR

__all__ = [
    "dumps",
    "plot_map",
    "plot_path",
    "print_escape",
    "print_map",
    "print_solutions",
    "solution_report",
]

#: How each of :class:`yumi_pin.inverse.Escape`'s motions reads after "escaped by".
_HOW = {"another solution": "jumping to another solution of the pose", "arm angle": "changing the arm angle"}


def _away(d: float) -> str:
    """The distance ``d`` (rad) to the nearest singular pose, in words."""
    if math.isfinite(d):
        return f"{fixed(math.degrees(d), 2)} deg from the nearest singular pose"
    return "clear of singular poses (the search for the nearest one found none)"


def _deg(values) -> str:
    return "  ".join(f"{round(float(v), 4) + 0.0:9.4f}" for v in np.degrees(values))  # no "-0.0000"


def _rapid(q: np.ndarray, pose: np.ndarray, label) -> tuple[str, str]:
    """The robtarget (RobotStudio's arm angle in eax_a, reference z) and jointtarget of q."""
    return (
        format_robtarget(pose, arm_angle(q), robtarget_conf(q, label), digits=6),
        format_jointtarget(q, digits=6),
    )


def solution_report(s: IKSolution, pose: np.ndarray, conf=None, order: JointOrder | None = None) -> dict:
    """One solution as plain numbers: degrees, millimetres, the RAPID texts; with a robtarget's
    ``conf``, the representatives in its quadrants; with an ABB ``order``, ``q_abb_deg`` (and
    ``alternatives_abb_deg``, ``in_robtarget_quadrants_abb_deg``) too."""
    robtarget, jointtarget = _rapid(s.q, pose, s.config)
    hits = None if conf is None else quadrant_matches_of(s, conf)
    extra = {} if hits is None else {"in_robtarget_quadrants_deg": [np.degrees(h).tolist() for h in hits]}
    report = {
        **extra,
        "q_deg": np.degrees(s.q).tolist(),
        "alternatives_deg": np.degrees(s.alternatives).tolist(),
        "config": list(s.config),
        "within_limits": s.within_limits,
        "arm_angle_deg": math.degrees(s.arm_angle),
        "position_error_mm": s.position_error * 1e3,
        "rotation_error_deg": math.degrees(s.rotation_error),
        "margin_deg": math.degrees(s.margin),
        "singular_distance_deg": math.degrees(s.singular_distance),
        "clearance_deg": math.degrees(s.clearance),
        "algorithmic": [str(n) for n in s.algorithmic.names],
        "robtarget": robtarget,
        "jointtarget": jointtarget,
    }
    if order is None:
        return report
    vectors = {"q_deg": s.q, "alternatives_deg": s.alternatives}
    if hits is not None:
        vectors["in_robtarget_quadrants_deg"] = np.reshape(hits, (-1, len(s.q)))
    return order.annotate(report, vectors)


def quadrant_matches_of(s: IKSolution, conf) -> list[np.ndarray]:
    """The solution's representatives (within the limits, else q) whose axes 1, 4, 6 lie in the
    quadrants cf1, cf4, cf6 of a robtarget: ABB's documented meaning, read, never used to choose."""
    reps = s.alternatives if len(s.alternatives) else s.q[None, :]
    return list(reps[quadrant_matches(reps, conf)])


def print_solutions(
    result: IKResult, pose: np.ndarray, rapid: bool, conf=None, order: JointOrder | None = None
) -> None:
    """The solutions as ``ik`` prints them: one line each, joint values (deg) in ``order``."""
    order = order or JointOrder(YUMI)
    where = "within the joint limits" if result.within_limits else "with or without the joint limits"
    print(
        f"arm angle {fixed(math.degrees(result.arm_angle))} deg ({result.convention} convention, "
        f"reference {result.reference}); {len(result)} solution(s) {where}"
        + (f" with configuration {result.config}" if result.config else "")
    )
    if not len(result):
        print(f"no solution: {result.reason}")
        return
    head = order.heading()
    print(f"config (s2, s6, sdet)   {head}" + " " * max(2, 70 - len(head)) + "margin  to singular (deg)")
    print(
        "(to singular: the nearest singular pose found, then in brackets the certified bound: none is closer)"
    )
    for s in result:
        flags = [] if s.within_limits else ["outside the limits"]
        if s.algorithmic.names:
            flags.append("algorithmic singularity: " + ", ".join(str(n) for n in s.algorithmic.names))
        if len(s.alternatives) > 1:
            flags.append(f"{len(s.alternatives)} representatives within the limits (q5, q7 +-360)")
        if conf is not None:
            hits = quadrant_matches_of(s, conf)
            if not hits:
                flags.append("no representative in the robtarget's quadrants cf1, cf4, cf6")
            elif not any(np.allclose(h, s.q) for h in hits):
                shown = " ".join(fixed(v, 4) for v in np.degrees(order.shown(hits[0])))
                flags.append(f"in the robtarget's quadrants as {'ABB axes' if order.abb else 'q'} = {shown}")
            else:
                flags.append("in the robtarget's quadrants cf1, cf4, cf6")
        print(
            f"{s.config!s:<23} {_deg(order.shown(s.q))}  {fixed(math.degrees(s.margin), 2):>7}  "
            f"{fixed(math.degrees(s.singular_distance), 2):>7} [{fixed(math.degrees(s.clearance), 2)}]"
            + (f"   [{'; '.join(flags)}]" if flags else "")
        )
        if rapid:
            robtarget, jointtarget = _rapid(s.q, pose, s.config)
            print(f"    robtarget   {robtarget}\n    jointtarget {jointtarget}")
    worst = max(max(s.position_error for s in result), 0.0)
    within = f"{worst * 1e3:.1e} mm" if worst else f"rounding (below {RESIDUAL_FLOOR * 1e3:g} mm)"
    print(f"every solution reproduces tool0 to {within} and the arm angle to 1e-10 rad or better")


def _map_report(m: ArmAngleMap, best, order: JointOrder | None = None) -> dict:
    return {
        "convention": m.convention,
        "within_limits_only": m.within_limits,
        "step_deg": math.degrees(m.step),
        "intervals": [
            {
                "config": list(i.config),
                "start_deg": math.degrees(i.start),
                "end_deg": math.degrees(i.end),
                "full_circle": i.full,
                "min_margin_deg": math.degrees(i.min_margin),
                "min_singular_distance_deg": None
                if math.isnan(i.min_singular_distance)
                else math.degrees(i.min_singular_distance),
            }
            for i in m.intervals
        ],
        "best": [
            (order or JointOrder(YUMI)).annotate(
                {
                    "config": list(b.solution.config),
                    "arm_angle_deg": math.degrees(b.arm_angle),
                    "criterion_deg": math.degrees(b.criterion),
                    "q_deg": np.degrees(b.solution.q).tolist(),
                },
                {"q_deg": b.solution.q},
            )
            for b in (best or [])
            if b is not None
        ],
    }


def print_map(m: ArmAngleMap, as_json: bool, best, order: JointOrder | None = None) -> None:
    """The arm-angle map as ``arm-angles`` prints it (JSON with ``as_json``); joint values in ``order``."""
    order = order or JointOrder(YUMI)
    report = _map_report(m, best, order)
    if as_json:
        print(dumps(report))
        return
    where = "within the joint limits" if m.within_limits else "with or without the joint limits"
    print(
        f"arm angles (deg, {m.convention} convention) with a solution {where}, "
        f"swept every {fixed(math.degrees(m.step), 2)} deg:"
    )
    if not m.intervals:
        print("  none: the pose has no solution at any arm angle")
    print("  config (s2, s6, sdet)   from (deg)   to (deg)   min margin   min to singular (deg)")
    for i, r in zip(m.intervals, report["intervals"], strict=True):
        span = (
            "   the whole circle    "
            if i.full
            else f"{fixed(r['start_deg'], 3):>10}  {fixed(r['end_deg'], 3):>10}"
        )
        dist = "n/a" if r["min_singular_distance_deg"] is None else fixed(r["min_singular_distance_deg"], 2)
        print(f"  {i.config!s:<23} {span}   {fixed(r['min_margin_deg'], 2):>9}   {dist:>10}")
    found = [b for b in best or [] if b is not None]
    for b, r in zip(found, report["best"], strict=True):
        print(
            f"best arm angle of {b.solution.config!s}: {fixed(r['arm_angle_deg'], 3)} deg "
            f"(min of margin and distance to singular {fixed(r['criterion_deg'], 2)} deg), "
            f"{'ABB axes' if order.abb else 'q'} = {_deg(order.shown(b.solution.q))}"
        )


def plot_map(m: ArmAngleMap, path: str, best=None) -> None:
    """Draw ``m``: arm angle on the x axis, one band per configuration, coloured by
    min(joint-limit margin, distance to a singular pose) along it."""
    out = plot_path(path)
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    labels = list(m.configs)
    fig, ax = plt.subplots(figsize=(9, 1.0 + 0.45 * max(1, len(labels))))
    norm = plt.Normalize(
        0,
        max(
            [
                math.degrees(
                    min(s.margin, s.singular_distance if math.isfinite(s.singular_distance) else s.margin)
                )
                for s in m.samples
            ]
            or [1]
        ),
    )
    cmap = plt.get_cmap("viridis")
    for row, label in enumerate(labels):
        for i in (i for i in m.intervals if i.config == label):
            lo, hi = (-180.0, 180.0) if i.full else (math.degrees(i.start), math.degrees(i.end))
            for a, b in ((lo, hi),) if hi <= 180 else ((lo, 180.0), (-180.0, hi - 360)):
                ax.barh(row, b - a, left=a, height=0.6, color="0.85", edgecolor="0.4")
        pts = [s for s in m.samples if s.config == label]
        c = [
            math.degrees(
                min(s.margin, s.singular_distance) if math.isfinite(s.singular_distance) else s.margin
            )
            for s in pts
        ]
        ax.scatter(
            [math.degrees(s.arm_angle) for s in pts],
            [row] * len(pts),
            c=c,
            cmap=cmap,
            norm=norm,
            s=14,
            zorder=3,
        )
    for b in best or []:
        if b is not None:
            ax.plot(math.degrees(b.arm_angle), labels.index(b.solution.config), "r*", ms=12, zorder=4)
    ax.set_yticks(range(len(labels)), [str(lab) for lab in labels])
    ax.set_xlim(-180, 180)
    ax.set_xticks(range(-180, 181, 45))
    ax.set_xlabel(f"arm angle (deg, {m.convention} convention)")
    ax.set_ylabel("configuration (s2, s6, sdet)")
    fig.colorbar(plt.cm.ScalarMappable(norm=norm, cmap=cmap), ax=ax, label="min(margin, to singular) (deg)")
    ax.set_title("arm angles with a solution" + (" within the joint limits" if m.within_limits else ""))
    fig.tight_layout()
    try:
        fig.savefig(out)
    except OSError as exc:
        raise UsageError(f"--plot {path}: cannot write ({exc.strerror or exc})") from None
    finally:
        plt.close(fig)
    print(f"wrote {one_line(str(out))}", file=sys.stderr)  # stdout stays the map (JSON with --json)


def print_escape(e: Escape, as_json: bool, rapid: bool, order: JointOrder | None = None) -> None:
    """What ``escape`` prints (JSON with ``as_json``): joint values (deg) in ``order``."""
    order = order or JointOrder(YUMI)
    report = {
        "start_deg": np.degrees(e.start).tolist(),
        "q_deg": np.degrees(e.q).tolist(),
        "start_within_limits": e.start_within_limits,
        "within_limits": e.within_limits,
        "escaped": e.escaped,
        "motion": e.motion,
        "joint_motion_deg": math.degrees(e.joint_motion),
        "singular_distance_deg": math.degrees(e.singular_distance),
        "clearance_deg": math.degrees(e.clearance),
        "category": e.category,
        "pose_error": e.pose_error,
        "reason": e.reason,
        "attempts_deg": {k: None if v is None else math.degrees(v) for k, v in e.attempts.items()},
        "jointtarget": format_jointtarget(e.q, digits=6),
    }
    report = order.annotate(report, {"start_deg": e.start, "q_deg": e.q})
    if as_json:
        print(dumps(report))
        return
    unit = f"(ABB {order.span}, deg)" if order.abb else "(deg)"
    width = len(f"start {unit}:") + 2
    print(f"{f'start {unit}:':<{width}}{_deg(order.shown(e.start))}   category {e.category or 'none'}")
    if e.motion is None and e.escaped:
        print(f"already {_away(e.singular_distance)}: nothing to do")
    elif e.escaped:
        how = _HOW.get(e.motion, f"the {e.motion}")
        print(f"escaped by {how}: {fixed(math.degrees(e.joint_motion), 3)} deg of joint motion")
        print(f"{f'q {unit}:':<{width}}{_deg(order.shown(e.q))}")
        floor = f"rounding (below {RESIDUAL_FLOOR:g} m + rad)"
        held = f"{e.pose_error:.1e} (m + rad)" if e.pose_error else floor
        print(f"now {_away(e.singular_distance)}; tool0 held to {held}")
    else:
        print(f"cannot be escaped: {e.reason}")
    if e.reason and e.escaped:
        print(f"note: {e.reason}")
    for k, v in e.attempts.items():
        print(
            f"  {k}: "
            + (
                "does not reach the clearance"
                if v is None
                else f"{fixed(math.degrees(v), 3)} deg of joint motion"
            )
        )
    if rapid:
        print(f"jointtarget {report['jointtarget']}")

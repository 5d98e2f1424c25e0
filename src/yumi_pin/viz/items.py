"""The items of a scene, built from the analysis: the joint axes, the geometry of the line relations,
the lost-motion wrenches, the arm angle (the seed's Fig. 3), the base and tool0 triads and the floor.
Pure functions of a pose: radians in, items in the base frame (metres) out.
"""

from __future__ import annotations

import math
from collections.abc import Iterable

import numpy as np
from numpy.typing import ArrayLike

from yumi_pin.arms import Arm, resolve
from yumi_pin.errors import RepresentationSingularityError
from yumi_pin.geometry import Line, LineRelation, meeting_point
from yumi_pin.kinematics import State, as_state
from yumi_pin.redundancy import arm_angle, arm_angle_geometry
from yumi_pin.redundancy.arm_angles import convention_of
from yumi_pin.singularities import Wrench
from yumi_pin.validation import positive
from yumi_pin.viz.scene import (
    AXIS_HALF_LENGTH,
    COLORS,
    FLOOR_SPACING,
    UP,
    Item,
    arc_item,
    fmt_mm,
    label_item,
    lines_item,
    on_line,
    plane_item,
    point_item,
    segment_item,
    span,
    unit,
)

__all__ = [
    "arm_angle_items",
    "axis_items",
    "axis_names",
    "floor_items",
    "frame_items",
    "reach",
    "relation_color",
    "relation_groups",
    "relation_items",
    "wrench_items",
]

_SAME = 1e-6  # m (and unit vectors): two relations draw the same point, line or plane


def axis_names(arm: Arm | str | None = None) -> tuple[str, ...]:
    """The labels of the joint axes of ``arm`` (default YuMi), in chain order: ``"L3 (axis 7)"``, the
    arm's joint number and the maker's axis number (:attr:`yumi_pin.Joint.vendor_axis`; YuMi: ABB's),
    or just ``"L3"`` on an arm whose maker numbers its axes along the chain (the iiwa)."""
    arm = resolve(arm)
    same = all(j.vendor_axis == j.number for j in arm.joints)
    return tuple(f"L{j.number}" if same else f"L{j.number} (axis {j.vendor_axis})" for j in arm.joints)


def axis_items(
    q: ArrayLike | State,
    highlight: Iterable[int] = (),
    through: Iterable[ArrayLike] = (),
    *,
    arm: Arm | None = None,
) -> tuple[Item, ...]:
    """The joint axes L1..Ln at ``q`` (radians) as long segments (base frame, metres), labelled by
    :func:`axis_names` at their far end.

    Axes in ``highlight`` (1-based) are drawn thick in ``COLORS["highlight"]``. Each segment runs
    ``AXIS_HALF_LENGTH`` either side of the foot of its common normal, and further to reach every
    point of ``through`` that lies on it (within 1 mm): where the lines meet.
    """
    chosen = set(highlight)
    extra = [np.asarray(p, dtype=float) for p in through]
    state = as_state(q, arm)
    names = axis_names(state.arm)
    out = []
    for i, line in enumerate(state.joint_axes, start=1):
        on = [p for p in extra if on_line(line, p)]
        a, b = span(line, on, AXIS_HALF_LENGTH)
        lit = i in chosen
        color = COLORS["highlight"] if lit else COLORS["axis"]
        out.append(segment_item(f"axes/L{i}", a, b, color, 0.0035 if lit else 0.0015, 1.0 if lit else 0.7))
        out.append(
            label_item(f"axes/L{i}_label", b + 0.02 * line.direction, names[i - 1], color, along=(a, b))
        )
    return tuple(out)


def _same_relation_geometry(a: LineRelation, b: LineRelation) -> bool:
    if (set(a.points), set(a.planes), set(a.lines)) != (set(b.points), set(b.planes), set(b.lines)):
        return False
    if any(np.linalg.norm(a.points[n] - b.points[n]) > _SAME for n in a.points):
        return False
    for n in a.planes:
        p, r = a.planes[n], b.planes[n]
        if (
            np.linalg.norm(np.cross(p.normal, r.normal)) > _SAME
            or abs((r.point - p.point) @ p.normal) > _SAME
        ):
            return False
    for n in a.lines:
        p, r = a.lines[n], b.lines[n]
        if np.linalg.norm(np.cross(p.direction, r.direction)) > _SAME or not on_line(p, r.point, _SAME):
            return False
    return True


def relation_groups(relations: list[LineRelation]) -> list[tuple[int, ...]]:
    """The relations (1-based numbers) grouped by what they draw. A relation whose points, planes and
    lines are those of an earlier one (within 1e-6 m) is drawn once, with it: at B3b, where L5 = L7,
    "L1, L2, L5, L6" and "L1, L2, L6, L7" are one regulus with the same transversals. A relation with
    nothing to draw (a linear complex) is in no group. Groups are in the order of their first member,
    whose colour they are drawn in (``COLORS["relation k"]``)."""
    groups: list[list[int]] = []
    for k, rel in enumerate(relations, start=1):
        if not (rel.points or rel.planes or rel.lines):
            continue
        for g in groups:
            if _same_relation_geometry(relations[g[0] - 1], rel):
                g.append(k)
                break
        else:
            groups.append([k])
    return [tuple(g) for g in groups]


def relation_color(k: int) -> int:
    """The colour of relation ``k`` (1-based): ``COLORS["relation 1"]`` .. ``["relation 4"]``, cycling."""
    return COLORS[f"relation {(k - 1) % 4 + 1}"]


def relation_items(relations: list[LineRelation], lines: tuple[Line, ...]) -> tuple[Item, ...]:
    """The points, planes and lines of each relation (:func:`yumi_pin.geometry.describe`), in the base frame
    (metres), in the colour ``COLORS["relation k"]``: common points and A, B as dots, planes of
    pencils and coplanar lines as translucent squares, common lines, regulus transversals and the two
    lines of a five-line condition as segments reaching the axes they meet. ``lines`` are the joint
    axes (L1..Ln). Relations that draw the same geometry (:func:`relation_groups`) are drawn once,
    under the first one's number and in its colour."""
    out = []
    for group in relation_groups(relations):
        k = group[0]
        rel = relations[k - 1]
        members = [lines[i - 1] for i in sorted({i for j in group for i in relations[j - 1].axes})]
        color = relation_color(k)
        base = f"relations/{k}"
        for name, p in rel.points.items():
            out.append(point_item(f"{base}/points/{name}", p, color, 0.012))
            out.append(label_item(f"{base}/points/{name}_label", p + 0.04 * UP, name, color))
        for name, plane in rel.planes.items():
            inside = [ln.point for ln in members if abs(ln.direction @ plane.normal) < 1e-3]
            out.append(plane_item(f"{base}/planes/{name}", plane.normal, plane.point, inside, color))
        for name, ln in rel.lines.items():
            if name == "common line":  # coincident axes: the axis itself, drawn thicker
                a, b = span(ln, [m.point for m in members], AXIS_HALF_LENGTH)
                out.append(segment_item(f"{base}/lines/{name}", a, b, color, 0.006, 0.45))
                continue
            feet = [meeting_point(ln, m) for m in members]
            a, b = span(ln, [f for f in feet if f is not None], 0.15)
            out.append(segment_item(f"{base}/lines/{name}", a, b, color, 0.003))
            out.append(
                label_item(f"{base}/lines/{name}_label", b + 0.02 * ln.direction, name, color, along=(a, b))
            )
    return tuple(out)


def wrench_items(wrenches: Iterable[Wrench], near: ArrayLike) -> tuple[Item, ...]:
    """The lost-motion wrenches (:func:`yumi_pin.singularities.lost_motion`) as segments on their axes,
    centred at the point of each axis nearest ``near`` (e.g. the WCP), labelled with the pitch; a pure moment
    (no axis) as a segment from ``near`` along the moment."""
    near = np.asarray(near, dtype=float)
    out = []
    for k, w in enumerate(wrenches, start=1):
        path = f"lost_motion/wrench{k}"
        if w.axis is None:
            m = w.moment / np.linalg.norm(w.moment)
            out.append(segment_item(path, near, near + 0.2 * m, COLORS["wrench"], 0.004))
            out.append(
                label_item(f"{path}_label", near + 0.22 * m, f"wrench {k}: pure moment", COLORS["wrench"])
            )
            continue
        foot = w.axis.point + ((near - w.axis.point) @ w.axis.direction) * w.axis.direction
        a, b = foot - 0.25 * w.axis.direction, foot + 0.25 * w.axis.direction
        if b[2] > a[2]:  # the label at the lower end, whatever the sign of the axis's direction
            a, b = b, a
        out.append(segment_item(path, a, b, COLORS["wrench"], 0.0035))
        text = f"wrench {k}, pitch {fmt_mm(w.pitch)} mm"
        out.append(
            label_item(f"{path}_label", b + 0.02 * (b - a) / 0.5, text, COLORS["wrench"], along=(a, b))
        )
    return tuple(out)


def arm_angle_items(
    q: ArrayLike | State,
    conventions: Iterable[str] = ("abb",),
    reference: str | ArrayLike = "z",
    *,
    arm: Arm | None = None,
) -> tuple[Item, ...]:
    """The seed's Fig. 3 at ``q``: the shoulder point S, the WCP W, the line SW, ``e_r``, the
    reference plane (through S and W, containing ``e_r``), and per convention the arm plane and the
    angle (an arc at the midpoint M of SW):

    - ``"abb"``: the arm plane contains SW and has the normal h4 projected normal to SW; the arc
      turns the reference-plane normal x about SW onto it, by psi (:func:`yumi_pin.arm_angle`);
    - ``"seed"``: the arm plane is normal to h4 (joint axis 4, through the elbow); the arc turns the
      reference-plane normal n onto h4, by abs(phi) (the seed's Eq. 14 gives it the sign of h4 . e_r).
    """
    state = as_state(q, arm)
    conventions = tuple(conventions)
    conventions = tuple(convention_of(c) for c in conventions)
    g = arm_angle_geometry(state, reference)
    s, w, e = g.shoulder, g.wcp, g.e_sw
    length = float(np.linalg.norm(w - s))
    n = g.normal
    if n is None:
        reason = "the line from the shoulder to the WCP is parallel to the reference direction"
        raise RepresentationSingularityError(
            f"the reference plane is undefined at this pose: {reason}", 0.0, reason
        )
    across = np.cross(e, n)  # in the reference plane, normal to SW
    strip = [(-0.1, -0.35), (1.1, -0.35), (1.1, 0.35), (-0.1, 0.35)]
    out = [
        point_item("arm_angle/S", s, COLORS["points"]),
        label_item("arm_angle/S_label", s + 0.04 * UP, "S", COLORS["points"]),
        point_item("arm_angle/W", w, COLORS["points"]),
        label_item("arm_angle/W_label", w + 0.04 * UP, "W (WCP)", COLORS["points"]),
        segment_item("arm_angle/SW", s - 0.1 * length * e, s + 1.15 * length * e, COLORS["points"], 0.002),
        segment_item("arm_angle/e_r", s, s + 0.15 * g.reference, COLORS["reference"], 0.003),
        label_item(
            "arm_angle/e_r_label",
            s + 0.17 * g.reference,
            "e_r",
            COLORS["reference"],
            along=(s, s + 0.15 * g.reference),
        ),
        Item(
            "arm_angle/reference_plane",
            "polygon",
            np.array([s + a * length * e + b * across for a, b in strip]),
            COLORS["reference"],
            opacity=0.2,
        ),
    ]
    for c in conventions:
        angle = arm_angle(state, c, reference)
        out += (
            _abb_angle_items(g, angle, length, strip)
            if c == "abb"
            else _seed_angle_items(state, g, angle, length)
        )
    return tuple(out)


def _abb_angle_items(g, angle: float, length: float, strip: list) -> list[Item]:
    """ABB's arm plane (through SW, normal h4 projected normal to SW) and psi, an arc at the
    midpoint M of SW turning the reference-plane normal x about SW onto it."""
    s, e, n = g.shoulder, g.e_sw, g.normal
    mid, radius = 0.5 * (g.shoulder + g.wcp), 0.3 * length  # the arcs, inside the planes drawn
    h4p = unit(g.h4 - (g.h4 @ e) * e)
    in_arm = np.cross(e, h4p)
    corners = [s + a * length * e + b * in_arm for a, b in strip]
    half = math.cos(angle / 2) * n + math.sin(angle / 2) * np.cross(e, n)
    text = f"psi = {math.degrees(angle):+.2f} deg (ABB)"
    return [
        Item("arm_angle/abb/arm_plane", "polygon", np.array(corners), COLORS["arm plane"], opacity=0.2),
        segment_item("arm_angle/abb/x", mid, mid + radius * 1.3 * n, COLORS["reference"], 0.002),
        segment_item("arm_angle/abb/h4", mid, mid + radius * 1.3 * h4p, COLORS["abb"], 0.002),
        arc_item("arm_angle/abb/angle", mid, n, e, angle, radius, COLORS["abb"]),
        label_item("arm_angle/abb/angle_label", mid + radius * 1.25 * half, text, COLORS["abb"]),
    ]


def _seed_angle_items(state: State, g, angle: float, length: float) -> list[Item]:
    """The seed's arm plane (normal to h4, through the elbow) and phi (Eq. 14), an arc at M turning
    the reference-plane normal n onto h4, by abs(phi)."""
    e, n = g.e_sw, g.normal
    mid, radius = 0.5 * (g.shoulder + g.wcp), 0.3 * length
    elbow = state.frames[state.arm.arm_angle.elbow_axis - 1][:3, 3]  # on the elbow axis (YuMi: 4)
    along = unit(e - (e @ g.h4) * g.h4)
    side = np.cross(g.h4, along)
    corners = [
        elbow + a * length * along + b * side for a, b in ((-0.5, -0.2), (0.5, -0.2), (0.5, 0.2), (-0.5, 0.2))
    ]
    magnitude = math.acos(max(-1.0, min(1.0, float(n @ g.h4))))
    turn = np.cross(n, g.h4)
    about = unit(turn) if np.linalg.norm(turn) > 1e-9 else e
    text = f"phi = {math.degrees(angle):+.2f} deg (seed)"
    half = unit(n + g.h4) if float(n @ g.h4) > -0.99 else np.cross(about, n)
    at = mid + radius * 1.25 * half - 0.06 * UP  # below psi's label: the two are often close
    return [
        Item("arm_angle/seed/arm_plane", "polygon", np.array(corners), COLORS["seed"], opacity=0.15),
        segment_item("arm_angle/seed/n", mid, mid + radius * 1.15 * n, COLORS["reference"], 0.002),
        segment_item("arm_angle/seed/h4", mid, mid + radius * 1.15 * g.h4, COLORS["seed"], 0.002),
        arc_item("arm_angle/seed/angle", mid, n, about, magnitude, 0.8 * radius, COLORS["seed"]),
        label_item("arm_angle/seed/angle_label", at, text, COLORS["seed"]),
    ]


def frame_items(q: ArrayLike | State, length: float = 0.12, *, arm: Arm | None = None) -> tuple[Item, ...]:
    """Triads of the base frame F0 and of the flange (the arm's tool link, ``tool0``) at ``q``
    (radians): their x, y and z axes as segments in ``COLORS["x"]``, ``["y"]``, ``["z"]`` (red,
    green, blue), ``length`` metres long at the base and half that at the flange, each triad
    labelled with its frame's name (base frame, metres)."""
    state = as_state(q, arm)
    length = positive(length, "length", "metres")
    out = []
    for name, pose, size in (
        ("base", np.eye(4), length),
        (state.arm.tool_link, state.pose(state.arm.tool_link), 0.5 * length),
    ):
        origin, rot = pose[:3, 3], pose[:3, :3]
        for k, axis in enumerate("xyz"):
            out.append(
                segment_item(f"frames/{name}/{axis}", origin, origin + size * rot[:, k], COLORS[axis], 0.003)
            )
        away = -(rot[:, 0] + rot[:, 1]) / math.sqrt(2)  # off the triad, between -x and -y
        out.append(label_item(f"frames/{name}_label", origin + 0.6 * size * away, name, COLORS["points"]))
    return tuple(out)


def reach(arm: Arm | str | None = None) -> float:
    """A bound (m) on the distance from the base origin to the flange of ``arm`` (default YuMi) over
    all joint values: the sum over the DH rows of sqrt(a^2 + d^2) (YuMi: 0.962 m, the iiwa: 1.306 m)."""
    return float(sum(math.hypot(r.a, r.d) for r in resolve(arm).dh))


def floor_items(arm: Arm | str | None = None, spacing: float = FLOOR_SPACING) -> tuple[Item, ...]:
    """The floor: a square grid of 1-pixel lines ``spacing`` metres apart in the plane z = 0 of the
    base frame, centred on its origin, reaching :func:`reach` (rounded up to ``spacing``) from it
    along x and y (YuMi: 1.0 m, the iiwa: 1.4 m), in ``COLORS["floor"]``."""
    spacing = positive(spacing, "spacing", "metres")
    n = math.ceil(reach(arm) / spacing - 1e-9)
    ts = np.round(np.arange(-n, n + 1) * spacing, 9)  # 1.4, not 1.4000000000000001
    half = float(ts[-1])
    pairs = [((t, -half, 0.0), (t, half, 0.0)) for t in ts] + [((-half, t, 0.0), (half, t, 0.0)) for t in ts]
    return (lines_item("floor/grid", pairs, COLORS["floor"]),)

"""The scenes of poses, of the seed's example cases and of the gallery's figures (the seed's Fig. 2
(a)-(i), Fig. 3, Fig. 4, and one singular pose the seed does not list)."""

from __future__ import annotations

import math
from collections.abc import Callable, Iterable
from dataclasses import replace

import numpy as np
from numpy.typing import ArrayLike

from yumi_pin.arms import Arm
from yumi_pin.errors import InputError
from yumi_pin.geometry import LineRelation, meeting_point
from yumi_pin.kinematics import State, as_state, singular_value_ratio
from yumi_pin.redundancy import CONVENTIONS, arm_angle_geometry
from yumi_pin.seed import UNLISTED_SINGULAR_DEG, paper_example
from yumi_pin.singularities import classify, config_label, kinematic_limitation
from yumi_pin.viz.items import (
    arm_angle_items,
    axis_items,
    floor_items,
    frame_items,
    relation_color,
    relation_groups,
    relation_items,
    wrench_items,
)
from yumi_pin.viz.scene import COLORS, FLOOR_SPACING, Item, Scene, fmt_mm, fmt_q

__all__ = ["FIG2", "FIG3_POSE_DEG", "FIGURES", "case_scene", "figure", "pose_scene"]

#: The seed's Fig. 2 (a)-(i): the case each panel draws.
FIG2: dict[str, str] = {
    "a": "A1c",
    "b": "A2a",
    "c": "A2b",
    "d": "A3a",
    "e": "A4a",
    "f": "B1c",
    "g": "B3b",
    "h": "B4b",
    "i": "C",
}

#: The pose of the gallery's Fig. 3 (degrees): a regular pose within the limits, arm angle about 44 deg.
FIG3_POSE_DEG: tuple[float, ...] = (0.0, -50.0, -130.0, -70.0, 20.0, 40.0, 0.0)


def pose_scene(
    q: ArrayLike | State,
    *,
    tol: float | None = None,
    tol_deg: float | None = None,
    conventions: Iterable[str] = (),
    reference: str | ArrayLike = "z",
    title: str | None = None,
    intro: Iterable[str] = (),
    arm: Arm | None = None,
) -> Scene:
    """Classify ``q`` (radians; :func:`yumi_pin.classify` with ``tol`` in radians, or ``tol_deg``)
    and describe its scene.

    A singular pose is drawn at the exactly singular pose classified (``Classification.nearest``,
    within the tolerance), where the lines of the conditions meet exactly: its circuits' axes are
    highlighted, with their relations' geometry and the lost-motion wrench axes. A regular pose is
    drawn as given. ``conventions`` adds the seed's Fig. 3 (the arm angle) for those conventions (``"abb"``,
    ``"seed"``). ``intro`` paragraphs come first in the caption. ``arm``: default YuMi, or the state's.
    """
    state = as_state(q, arm)
    c = classify(state, tol=tol, tol_deg=tol_deg)
    shown_state = state.at(c.nearest) if c.singular else state
    lines = shown_state.joint_axes
    highlight = sorted({i for rel in c.relations for i in rel.axes}) if c.singular else []
    items = list(axis_items(shown_state, highlight, _through(c, lines)))
    legend = [(f"joint axes L1..L{len(lines)}", COLORS["axis"])] if len(highlight) < len(lines) else []
    caption = list(intro)
    if c.singular:
        items += relation_items(c.relations, lines)
        near = shown_state.frames[state.arm.wcp if state.arm.wcp is not None else -1][:3, 3]
        items += wrench_items(c.lost_motion, near)
        legend = [("axes of the conditions", COLORS["highlight"]), *legend, *_condition_legend(c)]
        caption += _singular_caption(c, shown_state.q)
    else:
        near = f"; nearest singular pose found {c.distance_deg:.2f} deg away" if c.distance_deg else ""
        caption.append(
            f"Regular (rank 6): singular-value ratio {singular_value_ratio(state):.1e}{near}. "
            f"q = {fmt_q(state.q)}."
        )
    renumbered = [j for j in state.arm.joints if j.vendor_axis != j.number]
    if renumbered and legend:  # say once what the labels' brackets are: "L3 (axis 7)" on YuMi
        j = renumbered[0]
        note = (
            f' ("L{j.number} (axis {j.vendor_axis})": joint {j.number} is the maker\'s axis {j.vendor_axis})'
        )
        legend[0] = (legend[0][0] + note, legend[0][1])
    conventions = tuple(conventions)
    if conventions:
        items += arm_angle_items(shown_state, conventions, reference)
        legend += _convention_legend(conventions)
    items += frame_items(shown_state)
    items += floor_items(state.arm)
    legend.append(
        (f"base and {state.arm.tool_link} frames: x, y, z", (COLORS["x"], COLORS["y"], COLORS["z"]))
    )
    legend.append((f"floor: z = 0 of the base frame, lines {FLOOR_SPACING:g} m apart", COLORS["floor"]))
    heading = title or _heading(c, state.arm)
    return Scene(
        shown_state.q, heading, tuple(caption), tuple(items), _drawn(legend, items), c, arm=state.arm
    )


def _through(c, lines) -> list:
    """The points the highlighted axes are drawn through: the relations' points, and where their
    lines meet the axes (none for a regular pose)."""
    if not c.singular:
        return []
    through = [p for rel in c.relations for p in rel.points.values()]
    for rel in c.relations:
        for ln in rel.lines.values():
            through += [p for p in (meeting_point(ln, lines[i - 1]) for i in rel.axes) if p is not None]
    return through


def _condition_legend(c) -> list:
    """The legend rows of a singular pose's relations and lost motion."""
    legend = []
    for group in relation_groups(c.relations):  # a linear complex draws nothing of its own
        legend.append((_group_text([c.relations[k - 1] for k in group]), relation_color(group[0])))
    if c.lost_motion:
        legend.append(("lost motion: wrench axes", COLORS["wrench"]))
    return legend


def _singular_caption(c, shown: np.ndarray) -> list[str]:
    """The caption of a singular pose drawn at ``shown`` (rad): its cases, conditions, lost motion."""
    if c.listed:
        where = ", ".join(c.cases)
    elif c.listed is False:
        where = "none of the seed's cases (unlisted)"
    else:
        where = "no case catalogue for this arm"
    pitches = ", ".join(
        "pure moment" if w.axis is None else f"pitch {fmt_mm(w.pitch)} mm" for w in c.lost_motion
    )
    return [
        f"Singular, rank {c.rank}: {where}. Drawn at the exactly singular pose classified, "
        f"{c.distance_deg:.3f} deg (joint-space norm) from the joints given: q = {fmt_q(shown)}.",
        "Conditions: " + "; ".join(c.conditions) + ".",
        f"Lost motion: {len(c.lost_motion)} wrench(es) that no joint motion works against ({pitches}).",
    ]


def _convention_legend(conventions: tuple[str, ...]) -> list:
    """The legend rows of the seed's Fig. 3 drawn for ``conventions``."""
    legend = [("reference plane (S, W, e_r) and its normal", COLORS["reference"])]
    for conv in conventions:
        if conv == "abb":
            legend.append(("ABB's arm plane: through SW, normal to h4 projected", COLORS["arm plane"]))
            legend.append(("psi (ABB), from x to h4 projected, about SW", COLORS["abb"]))
        else:
            legend.append(("the seed's arm plane (normal h4) and phi (Eq. 14), from n to h4", COLORS["seed"]))
    return legend


def _heading(c, arm: Arm) -> str:
    """The default heading: the cases of a listed pose, else the arm."""
    if c.listed:
        return f"yumi-pin: {', '.join(c.cases)}"
    return "yumi-pin: a pose of the single-arm YuMi" if arm.name == "yumi" else f"yumi-pin: {arm.title}"


def _group_text(group: list[LineRelation]) -> str:
    """The legend of relations drawn as one (:func:`relation_groups`): "L1, L2, L5, L6 and L1, L2,
    L6, L7 belong to a regulus (...), the same one" when their texts differ only in the axes."""
    if len(group) == 1:
        return group[0].text
    heads = [", ".join(f"L{i}" for i in rel.axes) for rel in group]
    tails = {rel.text[len(h) :] for rel, h in zip(group, heads, strict=True) if rel.text.startswith(h)}
    if len(tails) == 1 and all(rel.text.startswith(h) for rel, h in zip(group, heads, strict=True)):
        return f"{' and '.join(heads)}{tails.pop()}: one and the same, drawn once"
    return "; ".join(rel.text for rel in group) + ": the same geometry, drawn once"


def _drawn(legend: list[tuple[str, int | tuple[int, ...]]], items: list[Item]) -> tuple:
    """The legend entries whose every colour some item is drawn in."""
    used = {it.color for it in items}
    return tuple(
        (text, color)
        for text, color in legend
        if all(k in used for k in (color if isinstance(color, tuple) else (color,)))
    )


def case_scene(
    case: str,
    *,
    tol: float | None = None,
    tol_deg: float | None = None,
    conventions: Iterable[str] = (),
    reference: str | ArrayLike = "z",
) -> Scene:
    """The scene of one of the seed's example poses (``"A1a"`` .. ``"B4c"``, ``"C"``, ``"Fig4"``;
    case-insensitive), with the arm angle for ``conventions`` (Fig4: ``"abb"`` by default)."""
    ex = paper_example(case)
    if ex.case == "Fig4":
        return _fig4(tuple(conventions) or ("abb",), reference, tol=tol, tol_deg=tol_deg)
    # the seed gives only the joints that matter for C (theta3 = theta5 = 0, theta4); the others
    # are its usual 30 deg
    given = "joints (the seed's 30 deg where it gives none)" if ex.case == "C" else "printed joints"
    intro = (
        f"The seed's example of case {ex.case} (category {ex.category}, rank {ex.rank}), {given} "
        f"{fmt_q(ex.q)}; the seed's condition: {ex.condition}.",
    )
    return pose_scene(
        ex.q,
        tol=tol,
        tol_deg=tol_deg,
        conventions=conventions,
        reference=reference,
        title=f"Case {ex.case}",
        intro=intro,
    )


def _fig2(panel: str) -> Scene:
    case = FIG2[panel]
    s = case_scene(case)
    return replace(s, title=f"Fig. 2({panel}): case {case}")


def _fig3() -> Scene:
    q = np.radians(FIG3_POSE_DEG)
    intro = (
        "The seed's Fig. 3: the arm angle. The reference plane contains the shoulder point S, the "
        "wrist centre point W and the reference direction e_r (here z, joint axis 1). ABB's psi "
        "(RobotStudio) turns the reference plane's normal x about SW onto joint axis 4 (h4) projected "
        "normal to SW; the seed's phi (Eq. 14) is the angle between that normal and h4 itself, signed "
        "by h4 . e_r. They differ where h4 is not normal to SW.",
    )
    s = pose_scene(q, conventions=CONVENTIONS, title="Fig. 3: the arm angle", intro=intro)
    g = arm_angle_geometry(q)
    views = [0.75 * g.e_sw + 0.45 * sign * (g.normal + np.cross(g.e_sw, g.normal)) for sign in (1, -1)]
    view = max(views, key=lambda v: v[2])  # nearly along SW, so the planes fan out from it; from above
    return replace(s, view=view, zoom=1.8)


def _fig4(
    conventions: tuple[str, ...] = ("abb",),
    reference: str | ArrayLike = "z",
    *,
    tol: float | None = None,
    tol_deg: float | None = None,
) -> Scene:
    ex = paper_example("Fig4")
    lim = kinematic_limitation(ex.q)
    intro = (
        "The seed's Fig. 4: the pose at which RobotStudio reports a 'kinematic limitation'. The "
        f"Jacobian has full rank there; the configuration label is {config_label(ex.q)} and the "
        f"third configuration boundary (det J_-3 = 0) is {math.degrees(lim.distance):.2f} deg away. "
        "The arm angle psi (drawn) is a fraction of a degree below a maximum along the "
        "self-motion: it can be lowered freely but hardly raised, which is the limitation "
        "RobotStudio reports (docs/arm-angle.md).",
    )
    return pose_scene(
        ex.q,
        tol=tol,
        tol_deg=tol_deg,
        conventions=conventions,
        reference=reference,
        title="Fig. 4: ABB's kinematic limitation",
        intro=intro,
    )


def _unlisted() -> Scene:
    q = np.radians(UNLISTED_SINGULAR_DEG["generic"])
    intro = (
        "A singular pose the seed does not list, found by minimising the smallest singular value "
        "of J from random starts: rank 5 with q2 and q6 far from zero, within the joint limits. "
        "Its only dependent sets of joint screws have six members: all seven axes (every six of "
        "them dependent) belong to one linear complex, which no finite set of points, planes or "
        "lines shows; the lost-motion wrench is the complex's axis.",
    )
    return pose_scene(q, title="A singular pose outside the seed's cases", intro=intro)


#: The gallery's figures, in order: name -> function making its scene.
FIGURES: dict[str, Callable[[], Scene]] = {
    **{f"fig2{p}": (lambda p=p: _fig2(p)) for p in FIG2},
    "fig3": _fig3,
    "fig4": _fig4,
    "unlisted": _unlisted,
}


def figure(name: str) -> Scene:
    """The scene of one gallery figure: ``"fig2a"`` .. ``"fig2i"``, ``"fig3"``, ``"fig4"``, ``"unlisted"``."""
    build = FIGURES.get(name.lower())
    if build is None:
        raise InputError(f"no figure {name!r}; the figures are: {', '.join(FIGURES)}")
    return build()

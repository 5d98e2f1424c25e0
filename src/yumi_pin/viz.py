"""Meshcat scenes of the arm: joint axis lines, the geometry of singular poses, the arm angle.

A scene is described first, as data: a :class:`Scene` holds the pose to draw and a tuple of
:class:`Item` (segments, points, flat polygons and text labels, in the base frame F0, metres),
built by pure functions from the analysis modules (:func:`axis_items`, :func:`relation_items`,
:func:`arm_angle_items`, :func:`wrench_items`; :func:`pose_scene` and :func:`figure` put them
together). :func:`draw` then puts the arm (the URDF's primitive geometry, through Pinocchio's
``MeshcatVisualizer``) and the items into a meshcat visualizer; :func:`static_html` and
:func:`write_gallery` export self-contained HTML pages (meshcat's static export: no server is
left running and the page needs no network).

Items are in the base frame F0, under meshcat's ``/meshcat`` node; :func:`draw` shifts that node
(and the grid) so that the camera's target is at meshcat's origin. The gallery's figures follow
the seed: Fig. 2 (a)-(i) (:data:`FIG2`), Fig. 3 (the arm angle), Fig. 4 (ABB's kinematic
limitation), and one singular pose the seed does not list. ``import yumi_pin.viz`` loads
meshcat; ``import yumi_pin`` does not.
"""

from __future__ import annotations

import asyncio
import contextlib
import html
import io
import math
import shutil
import subprocess
import tempfile
import threading
import warnings
from collections.abc import Callable, Iterable
from dataclasses import dataclass, field, replace
from functools import lru_cache
from pathlib import Path

import numpy as np
from numpy.typing import ArrayLike

from yumi_pin.arm_angles import CONVENTIONS, RepresentationSingularityError, arm_angle, arm_angle_geometry
from yumi_pin.classification import TOL_DEG, Classification, Wrench, classify
from yumi_pin.configuration import config_label, kinematic_limitation
from yumi_pin.examples import UNLISTED_SINGULAR_DEG, paper_example
from yumi_pin.lines import LineRelation
from yumi_pin.model import as_joint_vector, frames, joint_placements, load_models
from yumi_pin.screws import Line, joint_axes, singular_value_ratio

with warnings.catch_warnings():  # pyzmq's DeprecationWarning on meshcat's import (meshcat 0.3.2)
    warnings.simplefilter("ignore", DeprecationWarning)
    import meshcat
    import meshcat.geometry as mg
    from meshcat.servers.zmqserver import ZMQWebSocketBridge
    from meshcat.visualizer import ViewerWindow
    from pinocchio.visualize import MeshcatVisualizer

__all__ = [
    "CHROMIUM_FLAGS",
    "COLORS",
    "FIG2",
    "FIG3_POSE_DEG",
    "FIGURES",
    "Item",
    "MeshcatServer",
    "Scene",
    "arm_angle_items",
    "axis_items",
    "case_scene",
    "draw",
    "figure",
    "find_chromium",
    "notebook_view",
    "pose_scene",
    "relation_items",
    "screenshot",
    "static_html",
    "wrench_items",
    "write_gallery",
    "write_html",
]

#: Colours (0xRRGGBB) of the scene's parts.
COLORS: dict[str, int] = {
    "axis": 0x8593A6,  # joint axes outside every circuit
    "highlight": 0xD62728,  # joint axes of the circuits (the lines of the conditions)
    "relation 1": 0xFF7F0E,
    "relation 2": 0x2CA02C,
    "relation 3": 0x9467BD,
    "relation 4": 0x8C564B,
    "reference": 0x1F77B4,  # reference plane and e_r
    "arm plane": 0xFF9F1C,
    "abb": 0xD62728,  # ABB's arm angle psi
    "seed": 0x7B2CBF,  # the seed's arm angle phi
    "points": 0x222222,  # S, W
    "wrench": 0xE377C2,
}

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

AXIS_HALF_LENGTH = 0.3  # m each side of the foot of the common normal; longer where lines meet
LABEL_HEIGHT = 0.045  # of the view: text about 2 % of the page height, whatever the distance
_MARGIN = 0.08  # m past the last point of interest on a line
_UP = np.array([0.0, 0.0, 1.0])


@dataclass(frozen=True, eq=False)
class Item:
    """One thing to draw, in the base frame (metres).

    ``kind``: ``"segment"`` (``points`` = two ends, ``size`` = radius), ``"point"`` (one centre,
    ``size`` = radius), ``"polygon"`` (a flat convex polygon, or a fan about its first vertex;
    ``opacity`` < 1 for planes), ``"label"`` (``text`` at one anchor, ``size`` = text height as a
    fraction of the view: labels keep their size on screen when one zooms).
    ``path`` is its meshcat path below ``/yumi_pin`` (e.g. ``"axes/L3"``).
    """

    path: str
    kind: str
    points: np.ndarray
    color: int
    size: float = 0.0
    opacity: float = 1.0
    text: str = ""


@dataclass(frozen=True, eq=False)
class Scene:
    """A pose ``q`` (radians) to draw the arm at, the ``items`` around it, a ``title`` and a
    ``caption`` (paragraphs of plain text), and a ``legend`` of (text, colour)."""

    q: np.ndarray
    title: str
    caption: tuple[str, ...]
    items: tuple[Item, ...]
    legend: tuple[tuple[str, int], ...] = ()
    classification: Classification | None = field(default=None, repr=False)
    view: np.ndarray | None = None  # direction from the scene towards the camera (default: the best of 12)
    zoom: float = 1.0  # > 1 brings the camera closer

    def item(self, path: str) -> Item:
        """The item at ``path``; KeyError if there is none."""
        for it in self.items:
            if it.path == path:
                return it
        raise KeyError(path)

    def paths(self, prefix: str = "") -> list[str]:
        """Paths of the items, those starting with ``prefix``."""
        return [it.path for it in self.items if it.path.startswith(prefix)]


def _segment(path: str, a, b, color: int, radius: float, opacity: float = 1.0) -> Item:
    return Item(path, "segment", np.array([a, b], dtype=float), color, radius, opacity)


def _label(path: str, at, text: str, color: int, height: float = LABEL_HEIGHT) -> Item:
    return Item(path, "label", np.array([at], dtype=float), color, height, text=text)


def _point(path: str, at, color: int, radius: float = 0.01) -> Item:
    return Item(path, "point", np.array([at], dtype=float), color, radius)


def _span(line: Line, points: Iterable[np.ndarray], half: float) -> tuple[np.ndarray, np.ndarray]:
    """Ends of a segment of ``line``: ``half`` either side of its point, stretched to cover the
    feet of ``points`` on it (plus a margin)."""
    ts = [-half, half] + [float((p - line.point) @ line.direction) for p in points]
    lo, hi = min(ts), max(ts)
    if lo < -half:
        lo -= _MARGIN
    if hi > half:
        hi += _MARGIN
    return line.point + lo * line.direction, line.point + hi * line.direction


def _on_line(line: Line, p: np.ndarray, tol: float = 1e-3) -> bool:
    return float(np.linalg.norm(np.cross(p - line.point, line.direction))) < tol


def axis_items(
    q: ArrayLike, highlight: Iterable[int] = (), through: Iterable[ArrayLike] = ()
) -> tuple[Item, ...]:
    """The joint axes L1..L7 at ``q`` (radians) as long labelled segments.

    Axes in ``highlight`` (1-based) are drawn thick in ``COLORS["highlight"]``. Each segment runs
    ``AXIS_HALF_LENGTH`` either side of the foot of its common normal, and further to reach every
    point of ``through`` that lies on it (within 1 mm): where the lines meet.
    """
    chosen = set(highlight)
    extra = [np.asarray(p, dtype=float) for p in through]
    out = []
    for i, line in enumerate(joint_axes(q), start=1):
        on = [p for p in extra if _on_line(line, p)]
        a, b = _span(line, on, AXIS_HALF_LENGTH)
        lit = i in chosen
        color = COLORS["highlight"] if lit else COLORS["axis"]
        out.append(_segment(f"axes/L{i}", a, b, color, 0.0035 if lit else 0.0015, 1.0 if lit else 0.7))
        out.append(_label(f"axes/L{i}_label", b + 0.02 * line.direction, f"L{i}", color))
    return tuple(out)


def _plane_patch(path: str, normal: np.ndarray, point: np.ndarray, around: list[np.ndarray], color: int):
    """A square of the plane (normal, point) covering the feet of ``around`` on it."""
    n = normal / np.linalg.norm(normal)
    feet = [p - ((p - point) @ n) * n for p in around] or [point]
    centre = np.mean(feet, axis=0)
    u = np.cross(n, [1.0, 0.0, 0.0] if abs(n[0]) < 0.9 else [0.0, 1.0, 0.0])
    u /= np.linalg.norm(u)
    v = np.cross(n, u)
    half = max(0.12, max(float(np.linalg.norm(f - centre)) for f in feet) + 0.08)
    corners = [centre + half * (su * u + sv * v) for su, sv in ((-1, -1), (1, -1), (1, 1), (-1, 1))]
    return Item(path, "polygon", np.array(corners), color, opacity=0.22)


def relation_items(relations: list[LineRelation], lines: tuple[Line, ...]) -> tuple[Item, ...]:
    """The points, planes and lines of each relation (:func:`yumi_pin.describe`), in the colour
    ``COLORS["relation k"]``: common points and A, B as dots, planes of pencils and coplanar lines
    as translucent squares, common lines, regulus transversals and the two lines of a five-line
    condition as segments reaching the axes they meet. ``lines`` are the joint axes (L1..L7)."""
    out = []
    for k, rel in enumerate(relations, start=1):
        color = COLORS[f"relation {(k - 1) % 4 + 1}"]
        base = f"relations/{k}"
        members = [lines[i - 1] for i in rel.axes]
        for name, p in rel.points.items():
            out.append(_point(f"{base}/points/{name}", p, color, 0.012))
            out.append(_label(f"{base}/points/{name}_label", p + 0.04 * _UP, name, color))
        for name, plane in rel.planes.items():
            inside = [ln.point for ln in members if abs(ln.direction @ plane.normal) < 1e-3]
            out.append(_plane_patch(f"{base}/planes/{name}", plane.normal, plane.point, inside, color))
        for name, ln in rel.lines.items():
            if name == "common line":  # coincident axes: the axis itself, drawn thicker
                a, b = _span(ln, [m.point for m in members], AXIS_HALF_LENGTH)
                out.append(_segment(f"{base}/lines/{name}", a, b, color, 0.006, 0.45))
                continue
            feet = [_meeting_point(ln, m) for m in members]
            a, b = _span(ln, [f for f in feet if f is not None], 0.15)
            out.append(_segment(f"{base}/lines/{name}", a, b, color, 0.003))
            out.append(_label(f"{base}/lines/{name}_label", b + 0.02 * ln.direction, name, color))
    return tuple(out)


def _meeting_point(a: Line, b: Line) -> np.ndarray | None:
    """The point of ``a`` nearest ``b`` (where they meet), or None if they are parallel."""
    d = np.cross(a.direction, b.direction)
    dd = float(d @ d)
    if dd < 1e-12:
        return None
    t = float(np.cross(b.point - a.point, b.direction) @ d) / dd
    return a.point + t * a.direction


def wrench_items(wrenches: Iterable[Wrench], near: ArrayLike) -> tuple[Item, ...]:
    """The lost-motion wrenches (:func:`yumi_pin.lost_motion`) as segments on their axes, centred at
    the point of each axis nearest ``near`` (e.g. the WCP), labelled with the pitch; a pure moment
    (no axis) as a segment from ``near`` along the moment."""
    near = np.asarray(near, dtype=float)
    out = []
    for k, w in enumerate(wrenches, start=1):
        path = f"lost_motion/wrench{k}"
        if w.axis is None:
            m = w.moment / np.linalg.norm(w.moment)
            out.append(_segment(path, near, near + 0.2 * m, COLORS["wrench"], 0.004))
            out.append(_label(f"{path}_label", near + 0.22 * m, f"wrench {k}: pure moment", COLORS["wrench"]))
            continue
        foot = w.axis.point + ((near - w.axis.point) @ w.axis.direction) * w.axis.direction
        a, b = foot - 0.25 * w.axis.direction, foot + 0.25 * w.axis.direction
        out.append(_segment(path, a, b, COLORS["wrench"], 0.0035))
        text = f"wrench {k}, pitch {_mm(w.pitch)} mm"
        out.append(_label(f"{path}_label", b + 0.02 * w.axis.direction, text, COLORS["wrench"]))
    return tuple(out)


def _unit(v: np.ndarray) -> np.ndarray:
    return v / np.linalg.norm(v)


def _arc(path: str, centre, start, about, angle: float, radius: float, color: int) -> Item:
    """A filled fan from ``start`` (unit) turned by ``angle`` about the unit axis ``about``."""
    ortho = np.cross(about, start)
    ts = np.linspace(0.0, angle, max(3, int(abs(angle) / math.radians(3)) + 2))
    rim = [centre + radius * (math.cos(t) * start + math.sin(t) * ortho) for t in ts]
    return Item(path, "polygon", np.array([centre, *rim]), color, opacity=0.55)


def arm_angle_items(
    q: ArrayLike, conventions: Iterable[str] = ("abb",), reference: str | ArrayLike = "z"
) -> tuple[Item, ...]:
    """The seed's Fig. 3 at ``q``: the shoulder point S, the WCP W, the line SW, ``e_r``, the
    reference plane (through S and W, containing ``e_r``), and per convention the arm plane and the
    angle (an arc at the midpoint M of SW):

    - ``"abb"``: the arm plane contains SW and has the normal h4 projected normal to SW; the arc
      turns the reference-plane normal x about SW onto it, by psi (:func:`yumi_pin.arm_angle`);
    - ``"seed"``: the arm plane is normal to h4 (joint axis 4, through the elbow); the arc turns the
      reference-plane normal n onto h4, by abs(phi) (the seed's Eq. 14 gives it the sign of h4 . e_r).
    """
    q = as_joint_vector(q)
    conventions = tuple(conventions)
    for c in conventions:
        if c not in CONVENTIONS:
            raise ValueError(f"unknown arm-angle convention {c!r}; expected one of {', '.join(CONVENTIONS)}")
    g = arm_angle_geometry(q, reference)
    s, w, e = g.shoulder, g.wcp, g.e_sw
    length = float(np.linalg.norm(w - s))
    mid = 0.5 * (s + w)
    n = g.normal
    if n is None:
        reason = "the line from the shoulder to the WCP is parallel to the reference direction"
        raise RepresentationSingularityError(
            f"the reference plane is undefined at this pose: {reason}", 0.0, reason
        )
    across = np.cross(e, n)  # in the reference plane, normal to SW
    strip = [(-0.1, -0.35), (1.1, -0.35), (1.1, 0.35), (-0.1, 0.35)]
    out = [
        _point("arm_angle/S", s, COLORS["points"]),
        _label("arm_angle/S_label", s + 0.04 * _UP, "S", COLORS["points"]),
        _point("arm_angle/W", w, COLORS["points"]),
        _label("arm_angle/W_label", w + 0.04 * _UP, "W (WCP)", COLORS["points"]),
        _segment("arm_angle/SW", s - 0.1 * length * e, s + 1.15 * length * e, COLORS["points"], 0.002),
        _segment("arm_angle/e_r", s, s + 0.15 * g.reference, COLORS["reference"], 0.003),
        _label("arm_angle/e_r_label", s + 0.17 * g.reference, "e_r", COLORS["reference"]),
        Item(
            "arm_angle/reference_plane",
            "polygon",
            np.array([s + a * length * e + b * across for a, b in strip]),
            COLORS["reference"],
            opacity=0.2,
        ),
    ]
    radius = 0.3 * length  # the arcs, inside the planes drawn
    for c in conventions:
        angle = arm_angle(q, c, reference)
        if c == "abb":
            h4p = _unit(g.h4 - (g.h4 @ e) * e)
            in_arm = np.cross(e, h4p)
            corners = [s + a * length * e + b * in_arm for a, b in strip]
            out.append(
                Item(
                    "arm_angle/abb/arm_plane", "polygon", np.array(corners), COLORS["arm plane"], opacity=0.2
                )
            )
            out.append(_segment("arm_angle/abb/x", mid, mid + radius * 1.3 * n, COLORS["reference"], 0.002))
            out.append(_segment("arm_angle/abb/h4", mid, mid + radius * 1.3 * h4p, COLORS["abb"], 0.002))
            out.append(_arc("arm_angle/abb/angle", mid, n, e, angle, radius, COLORS["abb"]))
            text = f"psi = {math.degrees(angle):+.2f} deg (ABB)"
            half = math.cos(angle / 2) * n + math.sin(angle / 2) * np.cross(e, n)
            out.append(_label("arm_angle/abb/angle_label", mid + radius * 1.25 * half, text, COLORS["abb"]))
        else:
            elbow = frames(q)[3][:3, 3]  # on joint axis 4
            along = _unit(e - (e @ g.h4) * g.h4)
            side = np.cross(g.h4, along)
            corners = [
                elbow + a * length * along + b * side
                for a, b in ((-0.5, -0.2), (0.5, -0.2), (0.5, 0.2), (-0.5, 0.2))
            ]
            out.append(
                Item("arm_angle/seed/arm_plane", "polygon", np.array(corners), COLORS["seed"], opacity=0.15)
            )
            magnitude = math.acos(max(-1.0, min(1.0, float(n @ g.h4))))
            turn = np.cross(n, g.h4)
            about = _unit(turn) if np.linalg.norm(turn) > 1e-9 else e
            out.append(_segment("arm_angle/seed/n", mid, mid + radius * 1.15 * n, COLORS["reference"], 0.002))
            out.append(_segment("arm_angle/seed/h4", mid, mid + radius * 1.15 * g.h4, COLORS["seed"], 0.002))
            out.append(_arc("arm_angle/seed/angle", mid, n, about, magnitude, 0.8 * radius, COLORS["seed"]))
            text = f"phi = {math.degrees(angle):+.2f} deg (seed)"
            half = _unit(n + g.h4) if float(n @ g.h4) > -0.99 else np.cross(about, n)
            at = mid + radius * 1.25 * half - 0.06 * _UP  # below psi's label: the two are often close
            out.append(_label("arm_angle/seed/angle_label", at, text, COLORS["seed"]))
    return tuple(out)


def _mm(metres: float) -> str:
    return f"{round(metres * 1000, 1) + 0.0:.1f}"  # no "-0.0"


def _fmt_q(q: np.ndarray) -> str:
    return "(" + ", ".join(f"{round(v, 2) + 0.0:.2f}" for v in np.degrees(q)) + ") deg"  # no "-0.00"


def pose_scene(
    q: ArrayLike,
    tol_deg: float = TOL_DEG,
    conventions: Iterable[str] = (),
    reference: str | ArrayLike = "z",
    title: str | None = None,
    intro: Iterable[str] = (),
) -> Scene:
    """Classify ``q`` (radians; :func:`yumi_pin.classify` with ``tol_deg``) and describe its scene.

    A singular pose is drawn at the exactly singular pose classified (``Classification.nearest``,
    within ``tol_deg``), where the lines of the conditions meet exactly: its circuits' axes are
    highlighted, with their relations' geometry and the lost-motion wrench axes. A regular pose is
    drawn as given. ``conventions`` adds the seed's Fig. 3 (the arm angle) for those conventions (``"abb"``,
    ``"seed"``). ``intro`` paragraphs come first in the caption.
    """
    q = as_joint_vector(q)
    c = classify(q, tol_deg)
    shown = c.nearest if c.singular else q
    lines = joint_axes(shown)
    through = [p for rel in c.relations for p in rel.points.values()] if c.singular else []
    if c.singular:
        for rel in c.relations:
            for ln in rel.lines.values():
                through += [p for p in (_meeting_point(ln, lines[i - 1]) for i in rel.axes) if p is not None]
    highlight = sorted({i for rel in c.relations for i in rel.axes}) if c.singular else []
    items = list(axis_items(shown, highlight, through))
    legend = [("joint axes L1..L7", COLORS["axis"])] if len(highlight) < len(lines) else []
    caption = list(intro)
    if c.singular:
        items += relation_items(c.relations, lines)
        items += wrench_items(c.lost_motion, frames(shown)[6][:3, 3])
        legend.insert(0, ("axes of the conditions", COLORS["highlight"]))
        for k, rel in enumerate(c.relations, start=1):
            if rel.points or rel.planes or rel.lines:  # a linear complex draws nothing of its own
                legend.append((rel.text, COLORS[f"relation {(k - 1) % 4 + 1}"]))
        legend.append(("lost motion: wrench axes", COLORS["wrench"]))
        where = ", ".join(c.cases) if c.listed else "none of the seed's cases (unlisted)"
        caption.append(
            f"Singular, rank {c.rank}: {where}. Drawn at the exactly singular pose classified, "
            f"{c.distance_deg:.3f} deg (joint-space norm) from the joints given: q = {_fmt_q(shown)}."
        )
        caption.append("Conditions: " + "; ".join(c.conditions) + ".")
        pitches = ", ".join(
            "pure moment" if w.axis is None else f"pitch {_mm(w.pitch)} mm" for w in c.lost_motion
        )
        caption.append(
            f"Lost motion: {len(c.lost_motion)} wrench(es) that no joint motion works against ({pitches})."
        )
    else:
        near = f"; nearest singular pose found {c.distance_deg:.2f} deg away" if c.distance_deg else ""
        caption.append(
            f"Regular (rank 6): singular-value ratio {singular_value_ratio(q):.1e}{near}. q = {_fmt_q(q)}."
        )
    conventions = tuple(conventions)
    if conventions:
        items += arm_angle_items(shown, conventions, reference)
        legend.append(("reference plane (S, W, e_r) and its normal", COLORS["reference"]))
        for conv in conventions:
            if conv == "abb":
                legend.append(("ABB's arm plane: through SW, normal to h4 projected", COLORS["arm plane"]))
                legend.append(("psi (ABB), from x to h4 projected, about SW", COLORS["abb"]))
            else:
                legend.append(
                    ("the seed's arm plane (normal h4) and phi (Eq. 14), from n to h4", COLORS["seed"])
                )
    heading = title or (
        f"yumi-pin: {', '.join(c.cases)}" if c.listed else "yumi-pin: a pose of the single-arm YuMi"
    )
    return Scene(shown, heading, tuple(caption), tuple(items), tuple(legend), c)


def case_scene(
    case: str, tol_deg: float = TOL_DEG, conventions: Iterable[str] = (), reference: str | ArrayLike = "z"
) -> Scene:
    """The scene of one of the seed's example poses (``"A1a"`` .. ``"B4c"``, ``"C"``, ``"Fig4"``;
    case-insensitive), with the arm angle for ``conventions`` (Fig4: ``"abb"`` by default)."""
    ex = paper_example(case)
    if ex.case == "Fig4":
        return _fig4(tuple(conventions) or ("abb",), reference, tol_deg)
    # the seed gives only the joints that matter for C (theta3 = theta5 = 0, theta4); the others
    # are its usual 30 deg
    given = "joints (the seed's 30 deg where it gives none)" if ex.case == "C" else "printed joints"
    intro = (
        f"The seed's example of case {ex.case} (category {ex.category}, rank {ex.rank}), {given} "
        f"{_fmt_q(ex.q)}; the seed's condition: {ex.condition}.",
    )
    return pose_scene(ex.q, tol_deg, conventions, reference, title=f"Case {ex.case}", intro=intro)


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
    conventions: tuple[str, ...] = ("abb",), reference: str | ArrayLike = "z", tol_deg: float = TOL_DEG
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
        ex.q, tol_deg, conventions, reference, title="Fig. 4: ABB's kinematic limitation", intro=intro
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
        raise ValueError(f"no figure {name!r}; the figures are: {', '.join(FIGURES)}")
    return build()


# ---- drawing into meshcat -------------------------------------------------------------------


def _rotation_y_to(d: np.ndarray) -> np.ndarray:
    """A rotation taking the y axis (meshcat's cylinder axis) onto the unit vector ``d``."""
    y = np.array([0.0, 1.0, 0.0])
    axis = np.cross(y, d)
    s, c = float(np.linalg.norm(axis)), float(y @ d)
    if s < 1e-12:
        return np.eye(3) if c > 0 else np.diag([1.0, -1.0, -1.0])
    k = axis / s
    kx = np.array([[0.0, -k[2], k[1]], [k[2], 0.0, -k[0]], [-k[1], k[0], 0.0]])
    angle = math.atan2(s, c)
    return np.eye(3) + math.sin(angle) * kx + (1 - math.cos(angle)) * kx @ kx


class _Sprite(mg.Object):
    _type = "Sprite"  # three.js: always faces the camera


class _SpriteMaterial(mg.GenericMaterial):
    _type = "SpriteMaterial"


@lru_cache(maxsize=256)
def _text_png(text: str, color: int) -> tuple[bytes, float]:
    from PIL import Image, ImageDraw, ImageFont

    font = ImageFont.load_default(size=44)
    width = int(font.getlength(text)) + 12
    img = Image.new("RGBA", (width, 56), (255, 255, 255, 0))
    ImageDraw.Draw(img).text((6, 4), text, font=font, fill=f"#{color:06x}")
    buf = io.BytesIO()
    img.save(buf, "PNG")
    return buf.getvalue(), width / 56


def _draw_item(vis, it: Item) -> None:
    node = vis[f"yumi_pin/{it.path}"]
    transparent = it.opacity < 1
    material = mg.MeshBasicMaterial(color=it.color, opacity=it.opacity, transparent=transparent)
    pose = np.eye(4)
    if it.kind == "segment":
        a, b = it.points
        length = float(np.linalg.norm(b - a))
        node.set_object(mg.Cylinder(length, it.size), material)
        pose[:3, :3] = _rotation_y_to((b - a) / length)
        pose[:3, 3] = 0.5 * (a + b)
    elif it.kind == "point":
        node.set_object(mg.Sphere(it.size), material)
        pose[:3, 3] = it.points[0]
    elif it.kind == "polygon":
        n = len(it.points)
        faces = np.array([[0, k, k + 1] for k in range(1, n - 1)], dtype=np.uint32)
        material = mg.MeshBasicMaterial(
            color=it.color, opacity=it.opacity, transparent=transparent, depthWrite=not transparent
        )
        node.set_object(mg.TriangularMeshGeometry(it.points.astype(np.float64), faces), material)
    elif it.kind == "label":
        png, aspect = _text_png(it.text, it.color)
        texture = mg.ImageTexture(mg.PngImage(png))
        node.set_object(
            _Sprite(
                mg.Box([1.0, 1.0, 1.0]),
                _SpriteMaterial(map=texture, transparent=True, depthTest=False, sizeAttenuation=False),
            )
        )
        pose[:3, :3] = np.diag([it.size * aspect, it.size, 1.0])
        pose[:3, 3] = it.points[0]
    else:
        raise ValueError(f"unknown item kind {it.kind!r}")
    node.set_transform(pose)


def _best_view(points: np.ndarray) -> np.ndarray:
    """Of views from 12 directions around and 25 deg above the scene, the one showing ``points``
    most spread out on the page (the largest area of their projected spread)."""
    centred = points - points.mean(axis=0)
    best, best_score = None, -1.0
    for azimuth in np.radians(np.arange(0, 360, 30)):
        view = np.array(
            [math.cos(azimuth) * math.cos(0.44), math.sin(azimuth) * math.cos(0.44), math.sin(0.44)]
        )
        right = _unit(np.cross(_UP, view))
        up = np.cross(view, right)
        flat = np.stack([centred @ right, centred @ up], axis=1)
        score = float(np.linalg.det(flat.T @ flat))
        if score > best_score + 1e-12:
            best, best_score = view, score
    return best


def _camera(scene: Scene) -> tuple[np.ndarray, np.ndarray]:
    """Target and eye position (base frame): by default the arm seen from where it looks largest,
    a little from above."""
    dh = frames(scene.q)
    arm = np.array([*dh[:, :3, 3], *joint_placements(scene.q)[:, :3, 3]])
    extra = [p for it in scene.items if it.kind in ("point", "polygon") for p in it.points]
    box = np.array([*arm, *extra])
    lo, hi = box.min(axis=0), box.max(axis=0)
    target = 0.5 * (lo + hi)
    view = _best_view(box) if scene.view is None else _unit(np.asarray(scene.view, dtype=float))
    radius = max(0.3, 0.5 * float(np.linalg.norm(hi - lo)))
    distance = 1.1 * radius / math.sin(math.radians(30)) / scene.zoom
    # the caption covers the left third of the page: look a little to the left of the scene
    right = np.cross(_UP, view)  # the page's right: forward (-view) x up
    right = _unit(right) if np.linalg.norm(right) > 1e-6 else np.array([0.0, 1.0, 0.0])
    target = target - 0.3 * distance * math.tan(math.radians(37.5)) * right
    return target, target + view * distance


def draw(scene: Scene, vis) -> MeshcatVisualizer:
    """Draw ``scene`` into the meshcat visualizer ``vis`` (a ``meshcat.Visualizer``): the arm at
    ``scene.q`` from the URDF's primitive geometry (Pinocchio's ``MeshcatVisualizer``, root node
    ``yumi``), the items under ``/yumi_pin``, a light background and the camera. Returns the
    Pinocchio visualizer (``.display(q)`` moves the arm)."""
    model, collision, visual = load_models()
    viewer = MeshcatVisualizer(model, collision, visual)
    viewer.initViewer(viewer=vis)
    viewer.loadViewerModel("yumi")
    viewer.display(scene.q)
    for it in scene.items:
        _draw_item(vis, it)
    vis["/Background"].set_property("top_color", [1.0, 1.0, 1.0])
    vis["/Background"].set_property("bottom_color", [0.86, 0.88, 0.91])
    vis["/Axes"].set_property("visible", False)
    # meshcat 0.3.2's camera always looks at the world origin (its orbit target cannot be set),
    # so the scene and the grid are moved to put the target there.
    target, eye = _camera(scene)
    shift = np.eye(4)
    shift[:3, 3] = -target
    vis["/meshcat"].set_transform(shift)
    vis["/Grid"].set_transform(shift)
    off = eye - target  # the camera sits in a frame turned by +90 deg about x: (x, z, -y) of ours
    vis["/Cameras/default/rotated/<object>"].set_property("position", [off[0], off[2], -off[1]])
    return viewer


class _Window(ViewerWindow):
    """meshcat's client window for a server whose URLs are known: it connects once (meshcat's own
    leaves a socket open when it asks the server for its URL) and prints nothing."""

    def __init__(self, zmq_url: str, web_url: str) -> None:
        self.server_proc = None
        self.zmq_url, self.web_url = zmq_url, web_url
        self.connect_zmq()


class _Bridge(ZMQWebSocketBridge):
    """meshcat's server, with its web server bound to ``host`` only (meshcat 0.3.2 binds the web
    port on every interface and uses ``host`` for the ZeroMQ socket and the printed URL only)."""

    def make_app(self):
        app = super().make_app()
        listen, host = app.listen, self.host
        app.listen = lambda port, **kwargs: listen(port, address=host, **kwargs)
        return app


class MeshcatServer:
    """A meshcat server in this process (a ``ZMQWebSocketBridge`` on a thread of its own), so that
    none outlives the program. ``web_url`` is the page to open, ``zmq_url`` what clients connect to.
    Use as a context manager, or call :meth:`close`.
    """

    def __init__(self, host: str = "127.0.0.1", port: int | None = None) -> None:
        ready = threading.Event()
        box: dict = {}

        def serve() -> None:
            asyncio.set_event_loop(asyncio.new_event_loop())
            try:
                with contextlib.redirect_stderr(io.StringIO()):  # "Port in use, trying another"
                    box["bridge"] = _Bridge(host=host, port=port)
            except Exception as exc:  # reported to the caller below
                box["error"] = exc
                ready.set()
                return
            ready.set()
            box["bridge"].ioloop.start()
            box["bridge"].zmq_socket.close(linger=0)
            box["bridge"].ioloop.close(all_fds=True)

        self._thread = threading.Thread(target=serve, name="meshcat-server", daemon=True)
        self._thread.start()
        ready.wait()
        if "error" in box:
            raise RuntimeError(f"could not start a meshcat server: {box['error']}")
        self._bridge = box["bridge"]
        self._clients: list = []
        self.zmq_url: str = self._bridge.zmq_url
        self.web_url: str = self._bridge.web_url

    def visualizer(self):
        """A new ``meshcat.Visualizer`` connected to this server."""
        vis = meshcat.Visualizer(window=_Window(self.zmq_url, self.web_url))
        self._clients.append(vis)
        return vis

    def close(self) -> None:
        """Stop the server and release its ports."""
        for vis in self._clients:
            vis.window.zmq_socket.close(linger=0)
        self._clients.clear()
        if self._thread.is_alive():
            self._bridge.ioloop.add_callback(self._bridge.ioloop.stop)
            self._thread.join(timeout=10)

    def __enter__(self) -> MeshcatServer:
        return self

    def __exit__(self, *exc) -> None:
        self.close()


_OVERLAY_CSS = """
#yumi-pin-caption { position: absolute; top: 10px; left: 10px; max-width: 330px; padding: 8px 12px;
  background: rgba(255, 255, 255, 0.85); border-radius: 6px; font: 12px/1.35 sans-serif; color: #222;
  box-shadow: 0 1px 4px rgba(0, 0, 0, 0.2); }
#yumi-pin-caption h1 { font-size: 15px; margin: 0 0 5px 0; }
#yumi-pin-caption p { margin: 4px 0; }
#yumi-pin-caption ul { margin: 6px 0 0 0; padding-left: 0; list-style: none; }
#yumi-pin-caption li span { display: inline-block; width: 12px; height: 12px; margin-right: 6px;
  vertical-align: -1px; border-radius: 2px; }
"""


def _overlay(scene: Scene) -> str:
    paras = "".join(f"<p>{html.escape(p)}</p>" for p in scene.caption)
    legend = "".join(
        f'<li><span style="background:#{color:06x}"></span>{html.escape(text)}</li>'
        for text, color in scene.legend
    )
    return (
        f"<style>{_OVERLAY_CSS}</style>"
        f'<div id="yumi-pin-caption"><h1>{html.escape(scene.title)}</h1>{paras}<ul>{legend}</ul></div>'
    )


def _export(scene: Scene, server: MeshcatServer) -> str:
    vis = server.visualizer()
    vis.delete()
    draw(scene, vis)
    page = vis.static_html()
    page = page.replace("<title>MeshCat</title>", f"<title>{html.escape(scene.title)}</title>", 1)
    return page.replace("</body>", _overlay(scene) + "</body>", 1)


def static_html(scene: Scene) -> str:
    """One self-contained HTML page of ``scene`` (meshcat's static export, with the caption and
    legend as an overlay). A meshcat server runs in this process while it exports, and is stopped;
    viewing the page needs no server and no network."""
    with MeshcatServer() as server:
        return _export(scene, server)


def write_html(scene: Scene, path: str | Path) -> Path:
    """Write :func:`static_html` of ``scene`` to ``path``; returns the path."""
    path = Path(path)
    path.write_text(static_html(scene), encoding="utf-8")
    return path


def write_gallery(
    out: str | Path, names: Iterable[str] | None = None, thumbnails: bool = False
) -> list[Path]:
    """Write one static page per figure (:data:`FIGURES`, or ``names``) and an ``index.html`` into
    the folder ``out`` (created if missing). With ``thumbnails``, headless Chromium photographs each
    page into ``out/thumbs/NAME.png`` for the index (RuntimeError without Chromium). Returns the
    paths written, the index last."""
    out = Path(out)
    chosen = list(FIGURES) if names is None else list(dict.fromkeys(n.lower() for n in names))
    for n in chosen:
        if n not in FIGURES:
            raise ValueError(f"no figure {n!r}; the figures are: {', '.join(FIGURES)}")
    if thumbnails and find_chromium() is None:
        raise RuntimeError("thumbnails need Chromium on PATH (on Debian: apt-get install chromium)")
    out.mkdir(parents=True, exist_ok=True)
    written, entries = [], []
    with MeshcatServer() as server:
        for name in chosen:
            scene = FIGURES[name]()
            path = out / f"{name}.html"
            path.write_text(_export(scene, server), encoding="utf-8")
            written.append(path)
            image = ""
            if thumbnails:
                (out / "thumbs").mkdir(exist_ok=True)
                thumb = screenshot(path, out / "thumbs" / f"{name}.png", (1000, 640))
                written.append(thumb)
                image = f'<a href="{path.name}"><img src="thumbs/{thumb.name}" alt="" width="500"></a>'
            entries.append(
                f'<li><a href="{path.name}">{html.escape(scene.title)}</a>'
                f"<p>{html.escape(' '.join(scene.caption))}</p>{image}</li>"
            )
    index = out / "index.html"
    index.write_text(
        "<!DOCTYPE html>\n<html><head><meta charset=utf-8><title>yumi-pin gallery</title>"
        "<style>body{font:15px/1.45 sans-serif;max-width:900px;margin:2em auto;padding:0 1em;color:#222}"
        "li{margin-bottom:1.1em}li p{margin:.2em 0;color:#444}img{border:1px solid #ccc}</style>"
        "</head><body>"
        "<h1>yumi-pin gallery: the figures of <i>Singularities of ABB's YuMi 7-DOF robot arm</i></h1>"
        "<p>Each page is a self-contained 3-D scene (meshcat; drag to turn, scroll to zoom), drawn "
        "from the yumi-pin model and its classification, not copied from the paper.</p>"
        f"<ul>{''.join(entries)}</ul></body></html>\n",
        encoding="utf-8",
    )
    written.append(index)
    return written


def notebook_view(scene: Scene, height: int = 480):
    """The scene as an ``IPython.display.HTML`` iframe (static export), for a notebook cell."""
    from IPython.display import HTML

    page = static_html(scene).replace("&", "&amp;").replace('"', "&quot;")
    with warnings.catch_warnings():  # IPython suggests IFrame, which cannot take a page inline
        warnings.filterwarnings("ignore", "Consider using IPython.display.IFrame", UserWarning)
        return HTML(
            f'<iframe srcdoc="{page}" style="width: 100%; height: {height}px; border: none"></iframe>'
        )


# ---- screenshots with a real browser --------------------------------------------------------

CHROMIUM_FLAGS = (
    "--headless",
    "--no-sandbox",
    "--disable-gpu",
    "--disable-quic",
    "--no-first-run",
    "--disable-background-networking",
    "--disable-component-update",
    "--disable-sync",
)


def find_chromium() -> str | None:
    """The path of a Chromium (or Chrome) executable on PATH, or None."""
    for name in ("chromium", "chromium-browser", "google-chrome", "chrome"):
        found = shutil.which(name)
        if found:
            return found
    return None


def screenshot(
    page: str | Path, png: str | Path, size: tuple[int, int] = (1000, 700), timeout: float = 120
) -> Path:
    """Open ``page`` (an HTML file, or an ``http://`` URL such as a meshcat server's) in headless
    Chromium (software WebGL) and save a PNG of ``size`` (width, height in pixels) to ``png``.
    Raises RuntimeError when no Chromium is found or it fails."""
    exe = find_chromium()
    if exe is None:
        raise RuntimeError("no Chromium found on PATH (on Debian: apt-get install chromium)")
    png = Path(png).resolve()
    url = page if str(page).startswith(("http://", "https://")) else Path(page).resolve().as_uri()
    with tempfile.TemporaryDirectory(prefix="yumi-pin-chromium-") as profile:
        cmd = [
            exe,
            *CHROMIUM_FLAGS,
            f"--user-data-dir={profile}",
            f"--window-size={size[0]},{size[1]}",
            "--virtual-time-budget=8000",
            f"--screenshot={png}",
            str(url),
        ]
        try:
            done = subprocess.run(cmd, capture_output=True, text=True, timeout=timeout, check=False)
        except subprocess.TimeoutExpired:
            raise RuntimeError(f"chromium took longer than {timeout:g} s to photograph {url}") from None
    if done.returncode != 0 or not png.exists():
        raise RuntimeError(f"chromium failed (exit {done.returncode}): {done.stderr.strip()[-500:]}")
    return png

"""Scenes as data: a pose, the items to draw around it (in the base frame, metres), a caption.

Nothing here draws: :mod:`yumi_pin.viz.drawing` puts a :class:`Scene` into meshcat and
:mod:`yumi_pin.viz.export` writes it as a page. The small constructors build :class:`Item` objects.
"""

from __future__ import annotations

import math
from collections.abc import Iterable
from dataclasses import dataclass, field

import numpy as np

from yumi_pin.arms import Arm
from yumi_pin.errors import UnknownNameError
from yumi_pin.geometry import Line
from yumi_pin.singularities import Classification

__all__ = [
    "AXIS_HALF_LENGTH",
    "COLORS",
    "FAR",
    "FLOOR_SPACING",
    "LABEL_HEIGHT",
    "UP",
    "Item",
    "Scene",
    "arc_item",
    "fmt_mm",
    "fmt_q",
    "label_item",
    "lines_item",
    "on_line",
    "plane_item",
    "point_item",
    "segment_item",
    "span",
    "unit",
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
    "floor": 0x8FD3DC,  # the floor grid: a pale cyan nothing else in a scene has (the browser test finds it)
    "x": 0xFF4040,  # the base and tool0 triads: x red, y green, z blue
    "y": 0x33CC33,
    "z": 0x3366FF,
}

AXIS_HALF_LENGTH = 0.3  # m each side of the foot of the common normal; longer where lines meet
LABEL_HEIGHT = 0.05  # a label's height over its distance from the camera: its letters about 2 % of the page
FLOOR_SPACING = 0.1  # m between the floor grid's lines
_MARGIN = 0.08  # m past the last point of interest on a line
FAR = 5.0  # m from the base origin: segments are not stretched to points further out
UP = np.array([0.0, 0.0, 1.0])  # the base frame's z: labels sit above their points


@dataclass(frozen=True, eq=False)
class Item:
    """One thing to draw, in the base frame (metres).

    ``kind``: ``"segment"`` (``points`` = two ends, ``size`` = radius), ``"point"`` (one centre,
    ``size`` = radius), ``"polygon"`` (a flat convex polygon, or a fan about its first vertex;
    ``opacity`` < 1 for planes), ``"lines"`` (``points`` = pairs of ends of 1-pixel lines, e.g. the
    floor grid), ``"label"`` (``text`` centred at one anchor, ``size`` = its height over its distance
    from the camera: labels keep their size on screen when one zooms).
    A label may carry ``along``, the two ends (base frame, metres) of the segment it names, its
    preferred end last: :func:`yumi_pin.viz.layout.place_labels` slides it along them to keep it in
    view and clear of other labels.
    ``path`` is its meshcat path below ``/yumi_pin`` (e.g. ``"axes/L3"``).
    """

    path: str
    kind: str
    points: np.ndarray
    color: int
    size: float = 0.0
    opacity: float = 1.0
    text: str = ""
    along: np.ndarray | None = None


@dataclass(frozen=True, eq=False)
class Scene:
    """A pose ``q`` (radians) of ``arm`` (default YuMi) to draw the arm at, the ``items`` around it, a
    ``title`` and a ``caption`` (paragraphs of plain text), and a ``legend`` of (text, colours): each
    entry a colour (0xRRGGBB) or a tuple of colours, each drawn by some item of the scene."""

    q: np.ndarray
    title: str
    caption: tuple[str, ...]
    items: tuple[Item, ...]
    legend: tuple[tuple[str, int | tuple[int, ...]], ...] = ()
    classification: Classification | None = field(default=None, repr=False)
    view: np.ndarray | None = None  # direction from the scene towards the camera (default: the best of 12)
    zoom: float = 1.0  # > 1 brings the camera closer
    arm: Arm | None = field(default=None, repr=False)

    def item(self, path: str) -> Item:
        """The item at ``path``; KeyError if there is none."""
        for it in self.items:
            if it.path == path:
                return it
        raise UnknownNameError(path)

    def paths(self, prefix: str = "") -> list[str]:
        """Paths of the items, those starting with ``prefix``."""
        return [it.path for it in self.items if it.path.startswith(prefix)]


def segment_item(path: str, a, b, color: int, radius: float, opacity: float = 1.0) -> Item:
    return Item(path, "segment", np.array([a, b], dtype=float), color, radius, opacity)


def label_item(path: str, at, text: str, color: int, height: float = LABEL_HEIGHT, along=None) -> Item:
    """A label centred at ``at``; ``along``: the ends of the segment it names (see :class:`Item`)."""
    along = None if along is None else np.array(along, dtype=float)
    return Item(path, "label", np.array([at], dtype=float), color, height, text=text, along=along)


def lines_item(path: str, pairs, color: int) -> Item:
    """1-pixel lines: ``pairs`` is (k, 2, 3) or (2k, 3), the two ends of each line (metres)."""
    return Item(path, "lines", np.asarray(pairs, dtype=float).reshape(-1, 3), color)


def point_item(path: str, at, color: int, radius: float = 0.01) -> Item:
    return Item(path, "point", np.array([at], dtype=float), color, radius)


def span(line: Line, points: Iterable[np.ndarray], half: float) -> tuple[np.ndarray, np.ndarray]:
    """Ends of a segment of ``line`` (base frame, metres): ``half`` either side of its point,
    stretched to cover the feet of ``points`` on it (plus a margin), except points more than
    :data:`FAR` from the base origin (where nearly parallel lines meet: kilometres out)."""
    near = [p for p in points if float(np.linalg.norm(p)) <= FAR]
    ts = [-half, half] + [float((p - line.point) @ line.direction) for p in near]
    lo, hi = min(ts), max(ts)
    if lo < -half:
        lo -= _MARGIN
    if hi > half:
        hi += _MARGIN
    return line.point + lo * line.direction, line.point + hi * line.direction


def on_line(line: Line, p: np.ndarray, tol: float = 1e-3) -> bool:
    return float(np.linalg.norm(np.cross(p - line.point, line.direction))) < tol


def plane_item(path: str, normal: np.ndarray, point: np.ndarray, around: list[np.ndarray], color: int):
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


def unit(v: np.ndarray) -> np.ndarray:
    return v / np.linalg.norm(v)


def arc_item(path: str, centre, start, about, angle: float, radius: float, color: int) -> Item:
    """A filled fan from ``start`` (unit) turned by ``angle`` about the unit axis ``about``."""
    ortho = np.cross(about, start)
    ts = np.linspace(0.0, angle, max(3, int(abs(angle) / math.radians(3)) + 2))
    rim = [centre + radius * (math.cos(t) * start + math.sin(t) * ortho) for t in ts]
    return Item(path, "polygon", np.array([centre, *rim]), color, opacity=0.55)


def fmt_mm(metres: float) -> str:
    return f"{round(metres * 1000, 1) + 0.0:.1f}"  # no "-0.0"


def fmt_q(q: np.ndarray) -> str:
    return "(" + ", ".join(f"{round(v, 2) + 0.0:.2f}" for v in np.degrees(q)) + ") deg"  # no "-0.00"

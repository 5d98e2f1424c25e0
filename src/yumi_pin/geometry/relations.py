"""Grassmann line geometry of dependent joint axes: what a set of dependent lines does.

A set of zero-pitch screws (lines) is linearly dependent only in a few geometric ways (Grassmann
line geometry; the seed, Section 3): two lines coincide; three lines are parallel and coplanar, or
concurrent and coplanar; four lines are coplanar, form two planar pencils with a common line, or
belong to a regulus; five lines all meet two lines (a linear congruence), or, where the congruence
degenerates, each passes through one point or lies in one plane through it (the iiwa's cases A and
C: three wrist axes through the WCP, two shoulder axes in a plane through it); six lines belong to
a linear complex. :func:`describe` finds which, from the lines themselves, and returns the points,
planes and lines that show it, so that a test can check the seed's words and a drawing can show
them. Lines are :class:`yumi_pin.geometry.Line` objects (unit direction, point; metres).
"""

from __future__ import annotations

from collections.abc import Mapping, Sequence
from dataclasses import dataclass, field

import numpy as np

from yumi_pin.errors import InputError
from yumi_pin.geometry.lines import (
    Line,
    LineTests,
    Plane,
    infinitely_many_transversals,
    line_from_plucker,
    regulus_transversals,
    transversals,
)
from yumi_pin.immutable import ReadOnlyMapping, read_only
from yumi_pin.tolerances import RELATION_RTOL
from yumi_pin.validation import relative
from yumi_pin.vocabulary import RelationKind

__all__ = ["KINDS", "LineRelation", "describe"]

#: The relations :func:`describe` can find, in the seed's words.
KINDS: tuple[RelationKind, ...] = tuple(RelationKind)

_EMPTY: Mapping = ReadOnlyMapping()


@dataclass(frozen=True, eq=False)
class LineRelation:
    """How the dependent joint axes ``axes`` (1-based) lie: ``kind`` (a :class:`RelationKind`),
    ``text`` (e.g. ``"L2, L4, L7 are parallel and coplanar"``), and the named ``points``, ``planes``
    and ``lines`` that show it (e.g. the common point of a pencil, the two transversals of a
    congruence; a transversal at infinity, where lines are parallel, is left out of ``lines`` and
    said in ``text``). Immutable: the mappings are read-only views, the arrays read-only."""

    axes: tuple[int, ...]
    kind: RelationKind
    text: str
    points: Mapping[str, np.ndarray] = field(default_factory=lambda: _EMPTY)
    planes: Mapping[str, Plane] = field(default_factory=lambda: _EMPTY)
    lines: Mapping[str, Line] = field(default_factory=lambda: _EMPTY)

    def __post_init__(self) -> None:
        object.__setattr__(self, "axes", tuple(self.axes))
        object.__setattr__(self, "kind", RelationKind(self.kind))
        object.__setattr__(self, "points", ReadOnlyMapping({k: read_only(v) for k, v in self.points.items()}))
        object.__setattr__(self, "planes", ReadOnlyMapping(self.planes))
        object.__setattr__(self, "lines", ReadOnlyMapping(self.lines))

    def to_dict(self) -> dict:
        """JSON-ready: arrays as lists (metres)."""
        return {
            "axes": list(self.axes),
            "kind": self.kind.value,
            "text": self.text,
            "points": {k: v.tolist() for k, v in self.points.items()},
            "planes": {
                k: {"normal": v.normal.tolist(), "point": v.point.tolist()} for k, v in self.planes.items()
            },
            "lines": {
                k: {"direction": v.direction.tolist(), "point": v.point.tolist()}
                for k, v in self.lines.items()
            },
        }


def _names(axes: Sequence[int]) -> str:
    return ", ".join(f"L{i}" for i in axes)


def describe(axes: Sequence[int], lines: Sequence[Line], rtol: float = RELATION_RTOL) -> LineRelation:
    """The geometric relation of the dependent lines ``lines`` (joint axes ``axes``, 1-based).

    ``rtol`` is the angle tolerance (rad) and, times the lines' spread, the length tolerance.
    Meant for exactly singular poses, where the relations hold to rounding error.
    """
    rtol = relative(rtol)
    if isinstance(axes, str | bytes) or not hasattr(axes, "__iter__"):
        raise InputError(f"axes must be joint numbers (1-based), got {axes!r:.60}")
    if isinstance(lines, str | bytes) or not hasattr(lines, "__iter__"):
        raise InputError(f"lines must be Line objects, one per axis, got {lines!r:.60}")
    axes = tuple(axes)
    lines = list(lines)
    if not lines or not all(isinstance(x, Line) for x in lines):
        raise InputError("lines must be one or more Line objects (yumi_pin.geometry.Line), one per axis")
    if not all(isinstance(a, int | np.integer) and not isinstance(a, bool) for a in axes):
        raise InputError(f"axes must be joint numbers (1-based whole numbers), got {axes!r:.60}")
    if len(axes) != len(lines):
        raise InputError("axes and lines must have the same length")
    g = LineTests(lines, rtol)
    names = _names(axes)
    n = len(lines)
    if n == 2:
        if g.same(*lines):
            return LineRelation(
                axes, RelationKind.COINCIDENT, f"{names} coincide", lines={"common line": lines[0]}
            )
    elif n == 3:
        plane = g.plane_of(lines)
        if plane is not None:
            if all(g.parallel(lines[0], ln) for ln in lines[1:]):
                text = f"{names} are parallel and coplanar"
                return LineRelation(axes, RelationKind.PARALLEL, text, planes={"P": plane})
            point = _common_point(g, lines)
            if point is not None:
                return LineRelation(
                    axes,
                    RelationKind.CONCURRENT,
                    f"{names} are concurrent and coplanar",
                    points={"common point": point},
                    planes={"P": plane},
                )
    elif n == 4:
        plane = g.plane_of(lines)
        if plane is not None:
            return LineRelation(axes, RelationKind.COPLANAR, f"{names} are coplanar", planes={"P": plane})
        pencils = _two_pencils(g, axes, lines)
        if pencils is not None:
            return pencils
        if infinitely_many_transversals(lines, g.scale):
            found = regulus_transversals(lines)
            return LineRelation(
                axes,
                RelationKind.REGULUS,
                f"{names} belong to a regulus (infinitely many lines meet all four)",
                lines={f"T{k}": ln for k, ln in enumerate(found, start=1)},
            )
    elif n == 5:
        found = transversals(lines, g.scale)
        if len(found) == 2:
            la, lb = (line_from_plucker(x, g.scale, rtol) for x in found)
            named = {k: v for k, v in (("La", la), ("Lb", lb)) if v is not None}
            extra = "" if len(named) == 2 else " (one of them at infinity: some of the lines are parallel)"
            return LineRelation(
                axes,
                RelationKind.CONGRUENCE,
                f"{names} are concurrent with two skew lines{extra}",
                lines=named,
            )
        degenerate = _bundle_and_plane(g, axes, lines)
        if degenerate is not None:
            return degenerate
    elif n == 6:
        return LineRelation(axes, RelationKind.COMPLEX, f"{names} belong to a linear complex")
    return LineRelation(axes, RelationKind.DEPENDENT, f"{names} are linearly dependent")


def _common_point(g: LineTests, lines: list[Line]) -> np.ndarray | None:
    point = g.meet(lines[0], lines[1]) if not g.parallel(lines[0], lines[1]) else g.meet(lines[0], lines[2])
    if point is None:
        return None
    for ln in lines:
        if np.linalg.norm(np.cross(point - ln.point, ln.direction)) > g.length_tol:
            return None
    return point


def _bundle_and_plane(g: LineTests, axes: tuple[int, ...], lines: list[Line]) -> LineRelation | None:
    """Five lines of a degenerate linear congruence: three meet at a point W, the other two lie in a
    plane P through W (then the pencil of lines through W in P meets all five)."""
    for trio in (
        (0, 1, 2),
        (0, 1, 3),
        (0, 1, 4),
        (0, 2, 3),
        (0, 2, 4),
        (0, 3, 4),
        (1, 2, 3),
        (1, 2, 4),
        (1, 3, 4),
        (2, 3, 4),
    ):
        point = _common_point(g, [lines[i] for i in trio])
        if point is None:
            continue
        pair = [k for k in range(5) if k not in trio]
        plane = g.plane_of([lines[k] for k in pair])
        if plane is None or not g.on_plane(point, plane):
            continue
        through, inside = _names([axes[i] for i in trio]), _names([axes[k] for k in pair])
        return LineRelation(
            axes,
            RelationKind.BUNDLE_PLANE,
            f"{_names(axes)} pass through one point or lie in one plane through it: {through} meet at "
            f"W, {inside} lie in a plane P through W (a degenerate linear congruence)",
            points={"W": point},
            planes={"P": plane},
        )
    return None


def _two_pencils(g: LineTests, axes: tuple[int, ...], lines: list[Line]) -> LineRelation | None:
    for (i, j), (k, m) in (((0, 1), (2, 3)), ((0, 2), (1, 3)), ((0, 3), (1, 2))):
        a, b = g.meet(lines[i], lines[j]), g.meet(lines[k], lines[m])
        if a is None or b is None or np.linalg.norm(a - b) < g.length_tol:
            continue
        pa, pb = g.plane_of([lines[i], lines[j]]), g.plane_of([lines[k], lines[m]])
        if pa is None or pb is None or not (g.on_plane(b, pa) and g.on_plane(a, pb)):
            continue
        common = Line(direction=(b - a) / np.linalg.norm(b - a), point=a)
        first, second = _names((axes[i], axes[j])), _names((axes[k], axes[m]))
        return LineRelation(
            axes,
            RelationKind.PENCILS,
            f"{_names(axes)} form two planar pencils with a common line: {first} meet at A in plane Pa, "
            f"{second} meet at B in plane Pb, and Pa, Pb meet along AB",
            points={"A": a, "B": b},
            planes={"Pa": pa, "Pb": pb},
            lines={"AB": common},
        )
    return None

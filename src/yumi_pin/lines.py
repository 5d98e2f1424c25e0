"""Grassmann line geometry of dependent joint axes: what a set of dependent lines does.

A set of zero-pitch screws (lines) is linearly dependent only in a few geometric ways (Grassmann
line geometry; the seed, Section 3): two lines coincide; three lines are parallel and coplanar, or
concurrent and coplanar; four lines are coplanar, form two planar pencils with a common line, or
belong to a regulus; five lines all meet two lines (a linear congruence); six lines belong to a
linear complex. :func:`describe` finds which, from the lines themselves, and returns the points,
planes and lines that show it, so that a test can check the seed's words and a drawing can show
them. Lines are :class:`yumi_pin.Line` objects (unit direction, point; metres).
"""

from __future__ import annotations

from dataclasses import dataclass, field

import numpy as np

from yumi_pin.screws import Line

__all__ = [
    "KINDS",
    "LineRelation",
    "Plane",
    "describe",
    "regulus_transversals",
    "transversals",
]

#: The relations :func:`describe` can find, in the seed's words.
KINDS: tuple[str, ...] = (
    "coincident",
    "parallel and coplanar",
    "concurrent and coplanar",
    "coplanar",
    "two planar pencils with a common line",
    "belong to a regulus",
    "concurrent with two skew lines",
    "belong to a linear complex",
    "dependent",  # none of the above was recognised (numerically degenerate)
)


@dataclass(frozen=True, eq=False)
class Plane:
    """A plane: unit ``normal`` and a ``point`` on it (metres)."""

    normal: np.ndarray
    point: np.ndarray


@dataclass(frozen=True, eq=False)
class LineRelation:
    """How the dependent joint axes ``axes`` (1-based) lie: ``kind`` (one of :data:`KINDS`), ``text``
    (e.g. ``"L2, L4, L7 are parallel and coplanar"``), and the named ``points``, ``planes`` and
    ``lines`` that show it (e.g. the common point of a pencil, the two transversals of a congruence;
    a transversal at infinity, where lines are parallel, is left out of ``lines`` and said in ``text``)."""

    axes: tuple[int, ...]
    kind: str
    text: str
    points: dict[str, np.ndarray] = field(default_factory=dict)
    planes: dict[str, Plane] = field(default_factory=dict)
    lines: dict[str, Line] = field(default_factory=dict)

    def to_dict(self) -> dict:
        """JSON-ready: arrays as lists (metres)."""
        return {
            "axes": list(self.axes),
            "kind": self.kind,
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


class _Geometry:
    """Tests on lines with tolerances relative to their size, so metres and millimetres agree."""

    def __init__(self, lines: list[Line], rtol: float) -> None:
        self.lines = lines
        pts = np.array([ln.point for ln in lines])
        self.scale = max(float(np.max(np.linalg.norm(pts - pts.mean(axis=0), axis=1))), 1e-300)
        self.angle_tol = rtol
        self.length_tol = rtol * self.scale

    def parallel(self, a: Line, b: Line) -> bool:
        return float(np.linalg.norm(np.cross(a.direction, b.direction))) < self.angle_tol

    def closest_points(self, a: Line, b: Line) -> tuple[np.ndarray, np.ndarray]:
        d = np.cross(a.direction, b.direction)
        dd = float(d @ d)
        r = b.point - a.point
        if dd < self.angle_tol**2:
            t = float(r @ a.direction)
            return a.point + t * a.direction, b.point
        ta = float(np.cross(r, b.direction) @ d) / dd
        tb = float(np.cross(r, a.direction) @ d) / dd
        return a.point + ta * a.direction, b.point + tb * b.direction

    def meet(self, a: Line, b: Line) -> np.ndarray | None:
        """The common point of two non-parallel lines, or None if they are skew."""
        if self.parallel(a, b):
            return None
        pa, pb = self.closest_points(a, b)
        return 0.5 * (pa + pb) if np.linalg.norm(pa - pb) < self.length_tol else None

    def same(self, a: Line, b: Line) -> bool:
        pa, pb = self.closest_points(a, b)
        return self.parallel(a, b) and float(np.linalg.norm(pa - pb)) < self.length_tol

    def plane_of(self, lines: list[Line]) -> Plane | None:
        """The plane containing all ``lines``, or None."""
        base = lines[0]
        normal = None
        for ln in lines[1:]:
            n = np.cross(base.direction, ln.direction)
            if np.linalg.norm(n) > self.angle_tol:
                normal = n
                break
            offset = np.cross(base.direction, ln.point - base.point)  # normal to both: a parallel line
            if np.linalg.norm(offset) > self.length_tol:
                normal = offset
                break
        if normal is None:
            return None  # all the same line
        normal = normal / np.linalg.norm(normal)
        for ln in lines:
            off_plane = abs((ln.point - base.point) @ normal)
            if abs(ln.direction @ normal) > self.angle_tol or off_plane > self.length_tol:
                return None
        return Plane(normal=normal, point=base.point.copy())

    def on_plane(self, point: np.ndarray, plane: Plane) -> bool:
        return abs(float((point - plane.point) @ plane.normal)) < self.length_tol


def _names(axes: tuple[int, ...]) -> str:
    return ", ".join(f"L{i}" for i in axes)


def _plucker(ln: Line, scale: float) -> np.ndarray:
    return np.concatenate([ln.direction, ln.moment / scale])


def transversals(lines: list[Line], scale: float = 1.0, rtol: float = 1e-7) -> list[np.ndarray]:
    """Plücker vectors ``[d; m/scale]`` of the lines meeting every line of ``lines`` when there are
    finitely many (the real roots of the Klein quadric on the reciprocal complement); [] if none
    or infinitely many. Vectors are unit norm; ``d`` is ~0 for a line at infinity."""
    a = np.array([np.concatenate([p[3:], p[:3]]) for p in (_plucker(ln, scale) for ln in lines)])
    _, s, vt = np.linalg.svd(a)
    rank = int(np.sum(s > rtol * s[0]))
    if rank != 4:
        return []
    n1, n2 = vt[4], vt[5]

    def klein(x: np.ndarray, y: np.ndarray) -> float:  # the bilinear form x . y* of the quadric
        return float(x[:3] @ y[3:] + y[:3] @ x[3:]) / 2

    a2, b2, c2 = klein(n1, n1), 2 * klein(n1, n2), klein(n2, n2)
    if max(abs(a2), abs(b2), abs(c2)) < rtol:
        return []  # every line of the pencil: infinitely many
    out = []
    if abs(a2) > rtol:
        disc = b2 * b2 - 4 * a2 * c2
        if disc < -rtol:
            return []
        root = np.sqrt(max(disc, 0.0))
        for t in ((-b2 + root) / (2 * a2), (-b2 - root) / (2 * a2)):
            out.append(t * n1 + n2)
    else:  # n1 itself is a root, and the other root is finite in t
        out.append(n1)
        if abs(b2) > rtol:
            out.append(-(c2 / b2) * n1 + n2)
    return [x / np.linalg.norm(x) for x in out]


def regulus_transversals(lines: list[Line], count: int = 3) -> list[Line]:
    """``count`` lines that meet the first three of ``lines`` (pairwise skew), through points of the
    first spread over the stretch nearest the others. For lines of a regulus these transversals
    belong to the opposite regulus, so they meet every line of it (what a drawing of a regulus shows).
    """
    a, others = lines[0], lines[1:]
    g = _Geometry(list(lines), 1e-9)
    stops = [float((g.closest_points(a, ln)[0] - a.point) @ a.direction) for ln in others]
    lo, hi = min(stops), max(stops)
    if hi - lo < 1e-6 * g.scale:
        lo, hi = lo - 0.5 * g.scale, hi + 0.5 * g.scale
    out = []
    for t in np.linspace(lo, hi, count):
        p = a.point + t * a.direction
        n1, n2 = (np.cross(ln.point - p, ln.direction) for ln in others[:2])
        d = np.cross(n1, n2)  # the line through p in both planes (p, line 2) and (p, line 3)
        norm = float(np.linalg.norm(d))
        if norm > 1e-9 * float(np.linalg.norm(n1) * np.linalg.norm(n2)):
            out.append(Line(direction=d / norm, point=p))
    return out


def _line_from_plucker(x: np.ndarray, scale: float, tol: float) -> Line | None:
    d, m = x[:3], x[3:] * scale
    nd = np.linalg.norm(d)
    if nd < tol:
        return None  # at infinity
    d = d / nd
    m = m / nd
    return Line(direction=d, point=np.cross(d, m))


def describe(axes: tuple[int, ...], lines: list[Line], rtol: float = 1e-6) -> LineRelation:
    """The geometric relation of the dependent lines ``lines`` (joint axes ``axes``, 1-based).

    ``rtol`` is the angle tolerance (rad) and, times the lines' spread, the length tolerance.
    Meant for exactly singular poses, where the relations hold to rounding error.
    """
    axes = tuple(axes)
    if len(axes) != len(lines):
        raise ValueError("axes and lines must have the same length")
    g = _Geometry(list(lines), rtol)
    names = _names(axes)
    n = len(lines)
    if n == 2:
        if g.same(*lines):
            return LineRelation(axes, "coincident", f"{names} coincide", lines={"common line": lines[0]})
    elif n == 3:
        plane = g.plane_of(list(lines))
        if plane is not None:
            if all(g.parallel(lines[0], ln) for ln in lines[1:]):
                return LineRelation(
                    axes, "parallel and coplanar", f"{names} are parallel and coplanar", planes={"P": plane}
                )
            point = _common_point(g, list(lines))
            if point is not None:
                return LineRelation(
                    axes,
                    "concurrent and coplanar",
                    f"{names} are concurrent and coplanar",
                    points={"common point": point},
                    planes={"P": plane},
                )
    elif n == 4:
        plane = g.plane_of(list(lines))
        if plane is not None:
            return LineRelation(axes, "coplanar", f"{names} are coplanar", planes={"P": plane})
        pencils = _two_pencils(g, axes, list(lines))
        if pencils is not None:
            return pencils
        if _infinitely_many_transversals(list(lines), g.scale):
            found = regulus_transversals(list(lines))
            return LineRelation(
                axes,
                "belong to a regulus",
                f"{names} belong to a regulus (infinitely many lines meet all four)",
                lines={f"T{k}": ln for k, ln in enumerate(found, start=1)},
            )
    elif n == 5:
        found = transversals(list(lines), g.scale)
        if len(found) == 2:
            la, lb = (_line_from_plucker(x, g.scale, rtol) for x in found)
            named = {k: v for k, v in (("La", la), ("Lb", lb)) if v is not None}
            extra = "" if len(named) == 2 else " (one of them at infinity: some of the lines are parallel)"
            return LineRelation(
                axes,
                "concurrent with two skew lines",
                f"{names} are concurrent with two skew lines{extra}",
                lines=named,
            )
    elif n == 6:
        return LineRelation(axes, "belong to a linear complex", f"{names} belong to a linear complex")
    return LineRelation(axes, "dependent", f"{names} are linearly dependent")


def _common_point(g: _Geometry, lines: list[Line]) -> np.ndarray | None:
    point = g.meet(lines[0], lines[1]) if not g.parallel(lines[0], lines[1]) else g.meet(lines[0], lines[2])
    if point is None:
        return None
    for ln in lines:
        if np.linalg.norm(np.cross(point - ln.point, ln.direction)) > g.length_tol:
            return None
    return point


def _two_pencils(g: _Geometry, axes: tuple[int, ...], lines: list[Line]) -> LineRelation | None:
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
            "two planar pencils with a common line",
            f"{_names(axes)} form two planar pencils with a common line: {first} meet at A in plane Pa, "
            f"{second} meet at B in plane Pb, and Pa, Pb meet along AB",
            points={"A": a, "B": b},
            planes={"Pa": pa, "Pb": pb},
            lines={"AB": common},
        )
    return None


def _infinitely_many_transversals(lines: list[Line], scale: float, rtol: float = 1e-7) -> bool:
    a = np.array([np.concatenate([p[3:], p[:3]]) for p in (_plucker(ln, scale) for ln in lines)])
    _, s, vt = np.linalg.svd(a, full_matrices=True)
    if int(np.sum(s > rtol * s[0])) != 3:
        return False
    basis = vt[3:]  # 3-D reciprocal complement; transversals are its points on the Klein quadric
    q = np.array([[float(x[:3] @ y[3:] + y[:3] @ x[3:]) / 2 for y in basis] for x in basis])
    # a regulus: the quadric restricted to the complement is a non-degenerate conic with real points
    eig = np.linalg.eigvalsh(q)
    return bool(eig[0] < -rtol and eig[-1] > rtol)

"""Lines and planes in space, and the lines that meet given lines (pure numpy).

A line has a unit ``direction`` and a ``point``; its Plücker coordinates are ``[direction;
moment]`` with ``moment = point x direction`` about the frame origin. For a revolute joint this is
exactly the seed's joint screw ``S_i = [e_i; e_i x r_i]`` (Eq. 4; ``r_i`` points from the axis to
the reference origin). Units: metres, in whatever frame the points are given.
"""

from __future__ import annotations

from collections.abc import Sequence
from dataclasses import dataclass

import numpy as np

from yumi_pin.errors import InputError
from yumi_pin.geometry.rotations import cross3
from yumi_pin.immutable import read_only
from yumi_pin.tolerances import TRANSVERSAL_RTOL
from yumi_pin.validation import real_array

__all__ = [
    "Line",
    "LineTests",
    "Plane",
    "closest_points",
    "infinitely_many_transversals",
    "klein_matrix",
    "line_from_plucker",
    "meeting_point",
    "regulus_transversals",
    "scaled_plucker",
    "transversals",
]


@dataclass(frozen=True, eq=False)
class Line:
    """A directed line: unit ``direction`` and a ``point`` on it (metres, in the stated frame).

    Both are stored as read-only float arrays of shape (3,); ``ValueError`` unless each is 3 finite
    real numbers and the direction is not zero.
    """

    direction: np.ndarray
    point: np.ndarray

    def __post_init__(self) -> None:
        for name in ("direction", "point"):
            v = real_array(getattr(self, name), f"a line's {name}", "3 real numbers")
            if v.shape != (3,) or not np.all(np.isfinite(v)):
                raise InputError(f"a line's {name} must be 3 finite numbers, got {v.tolist()!r:.80}")
        if not np.any(self.direction):
            raise InputError("a line's direction must not be the zero vector")
        object.__setattr__(self, "direction", read_only(self.direction))
        object.__setattr__(self, "point", read_only(self.point))

    @property
    def moment(self) -> np.ndarray:
        """Moment ``point x direction`` about the frame origin."""
        return cross3(self.point, self.direction)

    @property
    def plucker(self) -> np.ndarray:
        """Plücker coordinates ``[direction; moment]``: the line's zero-pitch unit screw."""
        return np.concatenate([self.direction, self.moment])


@dataclass(frozen=True, eq=False)
class Plane:
    """A plane: unit ``normal`` and a ``point`` on it (metres), read-only arrays."""

    normal: np.ndarray
    point: np.ndarray

    def __post_init__(self) -> None:
        object.__setattr__(self, "normal", read_only(self.normal))
        object.__setattr__(self, "point", read_only(self.point))


def closest_points(a: Line, b: Line, angle_tol: float = 1e-12) -> tuple[np.ndarray, np.ndarray]:
    """The point of ``a`` nearest ``b`` and the point of ``b`` nearest ``a``. For parallel lines
    (the sine of their angle below ``angle_tol``), the foot on ``a`` of ``b``'s point, and that point."""
    d = np.cross(a.direction, b.direction)
    dd = float(d @ d)
    r = b.point - a.point
    if dd < angle_tol**2:
        t = float(r @ a.direction)
        return a.point + t * a.direction, b.point.copy()
    ta = float(np.cross(r, b.direction) @ d) / dd
    tb = float(np.cross(r, a.direction) @ d) / dd
    return a.point + ta * a.direction, b.point + tb * b.direction


def meeting_point(a: Line, b: Line, angle_tol: float = 1e-6) -> np.ndarray | None:
    """The point of ``a`` nearest ``b`` (where they meet, if they do), or None if they are parallel."""
    if float(np.linalg.norm(np.cross(a.direction, b.direction))) < angle_tol:
        return None
    return closest_points(a, b)[0]


class LineTests:
    """Tests on lines with tolerances relative to their size, so metres and millimetres agree.

    ``rtol`` is the angle tolerance (rad); times the spread of the lines' points it is the length
    tolerance.
    """

    def __init__(self, lines: Sequence[Line], rtol: float) -> None:
        self.lines = list(lines)
        pts = np.array([ln.point for ln in self.lines])
        self.scale = max(float(np.max(np.linalg.norm(pts - pts.mean(axis=0), axis=1))), 1e-300)
        self.angle_tol = rtol
        self.length_tol = rtol * self.scale

    def parallel(self, a: Line, b: Line) -> bool:
        return float(np.linalg.norm(np.cross(a.direction, b.direction))) < self.angle_tol

    def closest_points(self, a: Line, b: Line) -> tuple[np.ndarray, np.ndarray]:
        return closest_points(a, b, self.angle_tol)

    def meet(self, a: Line, b: Line) -> np.ndarray | None:
        """The common point of two non-parallel lines, or None if they are skew."""
        if self.parallel(a, b):
            return None
        pa, pb = self.closest_points(a, b)
        return 0.5 * (pa + pb) if np.linalg.norm(pa - pb) < self.length_tol else None

    def same(self, a: Line, b: Line) -> bool:
        pa, pb = self.closest_points(a, b)
        return self.parallel(a, b) and float(np.linalg.norm(pa - pb)) < self.length_tol

    def plane_of(self, lines: Sequence[Line]) -> Plane | None:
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


def scaled_plucker(ln: Line, scale: float) -> np.ndarray:
    """``[direction; moment / scale]``: Plücker coordinates with the moment made unit-free."""
    return np.concatenate([ln.direction, ln.moment / scale])


def klein_matrix(lines: Sequence[Line], scale: float) -> np.ndarray:
    """Rows ``[m/scale; d]`` per line: ``x`` meets line ``k`` iff row k . x = 0 (the reciprocal product)."""
    return np.array([np.concatenate([p[3:], p[:3]]) for p in (scaled_plucker(ln, scale) for ln in lines)])


def transversals(
    lines: Sequence[Line], scale: float = 1.0, rtol: float = TRANSVERSAL_RTOL
) -> list[np.ndarray]:
    """Plücker vectors ``[d; m/scale]`` of the lines meeting every line of ``lines`` when there are
    finitely many (the real roots of the Klein quadric on the reciprocal complement); [] if none
    or infinitely many. Vectors are unit norm; ``d`` is ~0 for a line at infinity."""
    a = klein_matrix(lines, scale)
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


def infinitely_many_transversals(lines: Sequence[Line], scale: float, rtol: float = TRANSVERSAL_RTOL) -> bool:
    """True when infinitely many lines meet all of ``lines`` (four lines of a regulus)."""
    _, s, vt = np.linalg.svd(klein_matrix(lines, scale), full_matrices=True)
    if int(np.sum(s > rtol * s[0])) != 3:
        return False
    basis = vt[3:]  # 3-D reciprocal complement; transversals are its points on the Klein quadric
    q = np.array([[float(x[:3] @ y[3:] + y[:3] @ x[3:]) / 2 for y in basis] for x in basis])
    # a regulus: the quadric restricted to the complement is a non-degenerate conic with real points
    eig = np.linalg.eigvalsh(q)
    return bool(eig[0] < -rtol and eig[-1] > rtol)


def regulus_transversals(lines: Sequence[Line], count: int = 3) -> list[Line]:
    """``count`` lines that meet the first three of ``lines`` (pairwise skew), through points of the
    first spread over the stretch nearest the others. For lines of a regulus these transversals
    belong to the opposite regulus, so they meet every line of it (what a drawing of a regulus shows).
    """
    a, others = lines[0], lines[1:]
    g = LineTests(lines, 1e-9)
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


def line_from_plucker(x: np.ndarray, scale: float = 1.0, tol: float = 1e-6) -> Line | None:
    """The line of Plücker vector ``[d; m/scale]``, or None for a line at infinity (|d| < ``tol``)."""
    d, m = x[:3], x[3:] * scale
    nd = np.linalg.norm(d)
    if nd < tol:
        return None
    d = d / nd
    m = m / nd
    return Line(direction=d, point=np.cross(d, m))

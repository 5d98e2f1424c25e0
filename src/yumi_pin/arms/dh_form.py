"""A chain of joint axis lines put in DH form (the seed's Eq. 1), for :mod:`yumi_pin.arms.urdf_import`.

Frames (metres, radians; at q = 0, in the base link B): joint i's axis line, with its signed
direction, is the z axis of DH frame F_(i-1). x_i runs along the common normal from axis i to
axis i+1 (a >= 0); intersecting axes: x_i = +-(z_(i-1) x z_i), the sign turning x_(i-1) least;
parallel axes: the normal through F_(i-1)'s origin (d_i = 0), and x_i = x_(i-1) where they
coincide. DH numbers are clean: below 5e-14 is 0, within 5e-14 of a multiple of 90 deg is that
multiple, the rest has 15 significant digits.
"""

from __future__ import annotations

import math

import numpy as np

from yumi_pin.arms.dh import DHRow, dh_frames

__all__ = ["dh_form"]

_PARALLEL = 1e-9  # sine of the angle between two axes below which they are parallel
_ON_LINE = 5e-14  # m (and of a unit vector): a frame's z axis on a joint axis; coincident axes
_SNAP = 5e-14  # DH numbers below are 0, angles this near a multiple of pi/2 are one (14 snaps < 1e-12)
_DEGENERATE_X = 1e-6  # B's x axis this close to axis 1 cannot give F0's x axis; B's y axis does


def _frame(x: np.ndarray, z: np.ndarray, origin: np.ndarray) -> np.ndarray:
    for _ in range(2):  # twice: x may start near z, and F must be orthonormal to rounding
        x = x - (x @ z) * z
        x = x / np.linalg.norm(x)
    out = np.eye(4)
    out[:3, 0], out[:3, 1], out[:3, 2], out[:3, 3] = x, np.cross(z, x), z, origin
    return out


def _on_line(pose: np.ndarray, point: np.ndarray, axis: np.ndarray) -> bool:
    """The z axis of ``pose`` lies on the line (point, signed axis)."""
    off = np.linalg.norm(np.cross(pose[:3, 3] - point, axis))
    return bool(np.linalg.norm(pose[:3, 2] - axis) <= _ON_LINE and off <= _ON_LINE)


def _first_frame(point: np.ndarray, axis: np.ndarray) -> np.ndarray | None:
    """F0 in B, or None when F0 is B."""
    if _on_line(np.eye(4), point, axis):
        return None
    ex, ey = np.eye(3)[0], np.eye(3)[1]
    x = ex if np.linalg.norm(np.cross(ex, axis)) > _DEGENERATE_X else ey
    return _frame(x, axis, point - (point @ axis) * axis)


def _next_frame(prev: np.ndarray, point: np.ndarray, axis: np.ndarray) -> np.ndarray:
    """F_i in B from F_(i-1) and the line (point, signed direction) of the next axis: the DH step."""
    o, xp, yp, zp = prev[:3, 3], prev[:3, 0], prev[:3, 1], prev[:3, 2]
    c = np.cross(zp, axis)
    s = np.linalg.norm(c)
    if s > _PARALLEL:  # the common normal
        w0, b = o - point, zp @ axis
        t = (b * (axis @ w0) - zp @ w0) / (s * s)
        foot = point + ((axis @ w0) + b * t) * axis
        x, gap = c / s, (foot - (o + t * zp)) @ (c / s)
        # from line i-1 to line i; intersecting: the sign that turns x_(i-1) least, +90 deg on a tie
        sign = gap if abs(gap) >= _SNAP else (x @ xp if abs(x @ xp) > _ON_LINE else x @ yp)
        return _frame(math.copysign(1.0, sign) * x, axis, foot)
    foot = point + ((o - point) @ axis) * axis  # parallel: the normal through o_(i-1)
    gap = foot - o - ((foot - o) @ axis) * axis
    return _frame(gap if np.linalg.norm(gap) > _ON_LINE else xp, axis, foot)


def _clean(value: float, angle: bool) -> float:
    if not math.isfinite(value):
        return value
    if abs(value) < _SNAP:
        return 0.0
    if angle:
        k = round(value / (math.pi / 2))
        if abs(value - k * math.pi / 2) < _SNAP:
            return (0.0, math.pi / 2, math.pi, -math.pi / 2)[k % 4]
    return float(f"{value:.15g}")


def _row(i: int, t: np.ndarray) -> DHRow:
    """DH row i from F_i in F_(i-1) (which has the DH form up to rounding)."""
    theta = math.atan2(t[1, 0], t[0, 0])
    alpha = math.atan2(t[2, 1], t[2, 2])
    a = t[0, 3] * math.cos(theta) + t[1, 3] * math.sin(theta)
    return DHRow(i, _clean(theta, True), _clean(float(t[2, 3]), False), _clean(a, False), _clean(alpha, True))


def _stored(pose: np.ndarray | None) -> tuple[tuple[float, ...], ...] | None:
    return None if pose is None else tuple(tuple(float(v) + 0.0 for v in row) for row in pose)


def dh_form(lines, tip_pose) -> tuple[list[DHRow], tuple | None, tuple | None]:
    """DH rows, ``urdf_base_pose`` and ``urdf_tip_pose`` of the axis lines and the tip (in B)."""
    first = _first_frame(*lines[0])
    frames = [np.eye(4) if first is None else first]
    for point, axis in lines[1:]:
        frames.append(_next_frame(frames[-1], point, axis))
    tip_on_axis = _on_line(tip_pose, *lines[-1])
    frames.append(tip_pose if tip_on_axis else _next_frame(frames[-1], tip_pose[:3, 3], tip_pose[:3, 2]))
    rows = [_row(i, np.linalg.solve(frames[i - 1], frames[i])) for i in range(1, len(frames))]
    base_pose = _stored(first)
    flange = (np.eye(4) if first is None else np.array(base_pose)) @ dh_frames([0.0] * len(rows), rows)[-1]
    return rows, base_pose, None if tip_on_axis else _stored(np.linalg.solve(flange, tip_pose))

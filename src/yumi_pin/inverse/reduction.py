"""The reduction of the 7R inverse kinematics to two equations in (q2, q6), vectorised.

YuMi's axes 1 and 3 always meet, and so do its axes 5 and 7: each pair is perpendicular to the axis
between them (2, resp. 6), and their common normals with it leave from one point of it (d2 = d6 = 0),
so both lie in one plane normal to the middle axis, tangent to one circle of radius |a2| (|a6|) about
that point. Two tangents of a circle meet; where they meet, ``X13`` and ``X57``, slides along each
axis by ``|a| tan(theta/2)`` from its point of tangency, theta the middle joint's angle (the axes
coincide at theta = 0 and are parallel at theta = pi). The arm's data say which joints these are
(:attr:`yumi_pin.Arm.shoulder`, :attr:`yumi_pin.Arm.wrist`); :func:`structure` checks the geometry.

With q2 and q6 given, everything else follows in closed form (the subproblems of Paden-Kahan type):

1. ``X13`` is a point of axis 1, fixed in the base; ``X57`` a point of axis 7, fixed in the tool
   frame, so both are known in the base frame from the pose.
2. ``|X57 - X13|`` depends on q4 alone (q3 turns about an axis through X13, q5 about one through
   X57): ``A cos q4 + B sin q4 = C``, two solutions.
3. The direction of ``X57 - X13`` gives q3 (its component along axis 1, ``P cos q3 + Q sin q3 = E``,
   two solutions) and then q1 (a rotation about axis 1).
4. The orientation of tool0 gives q5 and q7 (a ZXZ-like decomposition about axes 5 and 7).

Two numbers are left over: ``r1``, the angle between axes 5 and 7 that the base side makes minus the
one q6 makes (zero where the pose is reached: then position follows), and ``r2``, the arm angle
minus the one asked for. The solutions of the IK are the common zeros of (r1, r2) on the four
branches (the signs of the two ``acos``). Joint values in radians, lengths in metres, base frame.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

from yumi_pin.arms import Arm
from yumi_pin.arms.dh import DHRow, cos_sin, dh_transform, exact_cos_sin
from yumi_pin.errors import InputError
from yumi_pin.geometry import Line, closest_points
from yumi_pin.kinematics.model import memo

__all__ = ["BRANCHES", "Structure", "Target", "evaluate", "psi_of", "structure", "target"]

#: The two signs of each acos: (q4 sign, q3 sign) per branch.
BRANCHES: tuple[tuple[int, int], ...] = ((1, 1), (1, -1), (-1, 1), (-1, -1))


def _rx(alpha: float) -> np.ndarray:
    c, s = exact_cos_sin(alpha)
    return np.array([[1.0, 0.0, 0.0], [0.0, c, -s], [0.0, s, c]])


def _rz(theta: np.ndarray) -> np.ndarray:
    """(N, 3, 3) rotations about z."""
    c, s = np.cos(theta), np.sin(theta)
    out = np.zeros((*np.shape(theta), 3, 3))
    out[..., 0, 0], out[..., 0, 1], out[..., 1, 0], out[..., 1, 1], out[..., 2, 2] = c, -s, s, c, 1.0
    return out


@dataclass(frozen=True)
class Meeting:
    """Where two axes that meet for every value of the joint between them meet.

    The meeting point is ``before0 + before_tan * tan(theta/2)`` along the earlier axis (z of
    F(k-2), from its origin) and ``after0 + after_tan * tan(theta/2)`` along the later one (z of
    F(k), from its origin); theta the middle joint k's DH angle.
    """

    joint: int
    before0: float
    before_tan: float
    after0: float
    after_tan: float


def _meeting(rows: tuple[DHRow, ...], k: int) -> Meeting:
    """Fit and check :class:`Meeting` for the middle joint ``k`` (1-based) from the DH rows."""
    prev, mid = rows[k - 2], rows[k - 1]
    inv_prev = np.linalg.inv(dh_transform(prev, -prev.theta_offset))  # F(k-2) in F(k-1): q-free

    def meet(theta: float) -> tuple[float, float, float]:
        t = dh_transform(mid, theta - mid.theta_offset)
        p1, u1 = inv_prev[:3, 3], inv_prev[:3, 2]
        p2, u2 = t[:3, 3], t[:3, 2]
        x1, x2 = closest_points(Line(u1, p1), Line(u2, p2))
        return float((x1 - p1) @ u1), float((x2 - p2) @ u2), float(np.linalg.norm(x1 - x2))

    fits = []
    for theta in (0.7, -1.3):
        b, a, gap = meet(theta)
        if gap > 1e-9:
            raise InputError(f"axes {k - 1} and {k + 1} do not meet for every value of joint {k}")
        fits.append((theta, b, a))
    (t1, b1, a1), (t2, b2, a2) = fits
    tan1, tan2 = math.tan(t1 / 2), math.tan(t2 / 2)
    bt, at = (b1 - b2) / (tan1 - tan2), (a1 - a2) / (tan1 - tan2)
    m = Meeting(k, b1 - bt * tan1, bt, a1 - at * tan1, at)
    b, a, _ = meet(2.1)
    tan3 = math.tan(1.05)
    if abs(m.before0 + m.before_tan * tan3 - b) > 1e-9 or abs(m.after0 + m.after_tan * tan3 - a) > 1e-9:
        raise InputError(f"the meeting point of axes {k - 1} and {k + 1} does not follow tan(q{k}/2)")
    return m


@dataclass(frozen=True, eq=False)
class Structure:
    """What the reduction needs from an arm: its DH rows, the two meetings, S and the arm angle's
    parts (:attr:`yumi_pin.Arm.arm_angle`)."""

    rows: tuple[DHRow, ...]
    shoulder: Meeting
    wrist: Meeting
    shoulder_point: np.ndarray  # S, fixed in the base
    elbow_axis: int
    reach: float  # no W is farther from S than this (m): the links from S to W end to end


def structure(arm: Arm) -> Structure:
    """The :class:`Structure` of ``arm`` (memoised on the arm); ``ValueError`` naming what is missing
    if its geometry is not YuMi's kind (7 revolute joints, axes 1-3 and 5-7 meeting through joints 2
    and 6, no offset after joint 7, the arm angle's shoulder point on axis 1 and its elbow axis 4)."""
    return memo(arm, "_ik_structure", _structure)


def _structure(arm: Arm) -> Structure:
    why = f"the closed-form IK needs YuMi's kind of arm; the arm {arm.name!r}"
    if arm.nq != 7:
        raise InputError(f"{why} has {arm.nq} joints, not 7")
    if arm.shoulder is None or arm.wrist is None or arm.arm_angle is None or arm.wcp != 6:
        raise InputError(f"{why} has no shoulder, wrist, arm angle or WCP at F6")
    if (arm.shoulder.joint, arm.wrist.joint) != (2, 6):
        raise InputError(f"{why} has its shoulder at joint {arm.shoulder.joint}, wrist at {arm.wrist.joint}")
    if arm.arm_angle.shoulder_joint != 1 or arm.arm_angle.elbow_axis != 4:
        raise InputError(f"{why} measures its arm angle with other joints")
    rows = tuple(arm.dh)
    if abs(rows[6].a) > 1e-15:
        raise InputError(f"{why} has an offset a7 = {rows[6].a} after its last joint")
    value = Structure(
        rows=rows,
        shoulder=_meeting(rows, 2),
        wrist=_meeting(rows, 6),
        shoulder_point=np.array([0.0, 0.0, rows[0].d]),
        elbow_axis=4,
        reach=abs(rows[0].a) + sum(abs(r.d) + abs(r.a) for r in rows[1:6]),
    )
    return value


@dataclass(frozen=True, eq=False)
class Target:
    """A tool0 pose prepared for :func:`evaluate`: ``rotation`` (3x3), ``wcp`` W and ``axis7`` (the
    unit direction of axis 7), base frame; and the arm angle's fixed parts for this pose: ``seed``
    (which convention), ``a1``, ``a2`` (ABB: ``psi = atan2(a1 . h4, a2 . h4)``; seed: ``a2`` is the
    reference-plane normal n) and ``reference`` (unit e_r)."""

    rotation: np.ndarray
    wcp: np.ndarray
    axis7: np.ndarray
    seed: bool
    a1: np.ndarray
    a2: np.ndarray
    reference: np.ndarray


def target(
    s: Structure, pose: np.ndarray, seed: bool, reference: np.ndarray, axis1: bool
) -> tuple[Target, float]:
    """The :class:`Target` of ``pose`` (4x4, tool0 in the base frame) and the sine of the angle between
    S-W and the reference direction (0: the arm angle is undefined for every solution)."""
    rotation = pose[:3, :3]
    z6 = rotation @ _rx(s.rows[6].alpha).T[:, 2]
    w = pose[:3, 3] - s.rows[6].d * z6
    u = w - s.shoulder_point
    e = u / np.linalg.norm(u) if np.linalg.norm(u) > 0 else u
    c = np.cross(e, reference)
    sine = float(np.linalg.norm(c))
    if seed:
        m = np.cross(reference, w if axis1 else u)  # the seed's Eq. (15); S is on axis 1
        norm = np.linalg.norm(m)
        n = m / norm if norm > 0 else m
        return Target(rotation, w, z6, True, np.zeros(3), n, reference), sine
    return Target(rotation, w, z6, False, -np.cross(e, c), -c, reference), sine


def psi_of(t: Target, h4: np.ndarray, sign: float | None = None) -> np.ndarray:
    """The arm angle (rad) of unit elbow-axis directions ``h4`` (N, 3) at the pose ``t``
    (:func:`yumi_pin.arm_angle`'s formulas with S and W fixed by the pose).

    The seed's angle takes its sign from ``h4 . e_r`` and so jumps from phi to -phi where that dot
    product changes sign. With ``sign`` (+1 or -1) that factor is held fixed instead: a continuous
    angle, equal to the seed's wherever ``sign(h4 . e_r)`` is ``sign`` (ignored for ABB's)."""
    if t.seed:
        factor = np.sign(h4 @ t.reference) if sign is None else sign
        return np.arctan2(factor * np.linalg.norm(np.cross(t.a2, h4), axis=-1), h4 @ t.a2)
    return np.arctan2(h4 @ t.a1, h4 @ t.a2)


def _rx_v(ca: float, sa: float, v: tuple) -> tuple:
    return v[0], ca * v[1] - sa * v[2], sa * v[1] + ca * v[2]


def _rz_v(c, s, v: tuple) -> tuple:
    return c * v[0] - s * v[1], s * v[0] + c * v[1], v[2]


def _dot(u: tuple, v: tuple):
    return u[0] * v[0] + u[1] * v[1] + u[2] * v[2]


def evaluate(
    s: Structure, t: Target, q2: np.ndarray, q6: np.ndarray, branch: np.ndarray, joints: bool = True
) -> dict:
    """For each (q2, q6, branch) the other joints in closed form and the residuals.

    ``q2``, ``q6`` radians and ``branch`` integers 0..3 (:data:`BRANCHES`), arrays that broadcast
    together (N,) or, for a grid, (1, n2, 1), (1, 1, n6), (4, 1, 1): what depends on q2 or q6 alone is
    then computed once per grid line. Returns a dict of arrays of the broadcast shape S: ``q``
    (S, 7), ``r1`` (rad), ``h4`` (S, 3), ``excess`` (S): how far the argument of an acos is beyond
    +-1 (0 where both have solutions; the acos is then clipped, which continues the branch past its
    fold), ``valid`` (S) bool (``excess == 0`` and no step degenerate);
    ``q`` is left out unless ``joints``. Elementwise arithmetic on components throughout: stacked
    3x3 products are far slower in numpy.
    """
    r = s.rows
    ca, sa = zip(*(exact_cos_sin(row.alpha) for row in r), strict=True)
    q2 = np.asarray(q2, dtype=float)
    q6 = np.asarray(q6, dtype=float)
    branch = np.asarray(branch)
    e4 = np.where(branch < 2, 1.0, -1.0)
    e3 = np.where(branch % 2 == 0, 1.0, -1.0)
    th2, th6 = q2 + r[1].theta_offset, q6 + r[5].theta_offset
    tan2, tan6 = np.tan(th2 / 2), np.tan(th6 / 2)
    (c2, s2), (c6, s6) = cos_sin(th2), cos_sin(th6)
    sh, wr = s.shoulder, s.wrist
    h13 = sh.before0 + sh.before_tan * tan2  # along axis 1 (z of F0) from the base origin
    s13 = sh.after0 + sh.after_tan * tan2  # along axis 3 (z of F2) from the origin of F2
    s57 = wr.after0 + wr.after_tan * tan6  # along axis 7 (z of F6) from W
    h57 = wr.before0 + wr.before_tan * tan6  # along axis 5 (z of F4) from the origin of F4
    w, z6 = t.wcp, t.axis7
    v = (w[0] + s57 * z6[0], w[1] + s57 * z6[1], w[2] + s57 * z6[2] - h13)  # X57 - X13
    # X57 in F2 for th3 = 0 is y0 + cos th4 yc + sin th4 ys; |X57 - X13| fixes th4
    g1, g2, g3 = r[3].a, -h57 * sa[3], h57 * ca[3]
    y0 = (np.full_like(h57, r[2].a), -(r[3].d + g3) * sa[2], r[2].d + (r[3].d + g3) * ca[2] - s13)
    yc = (np.full_like(h57, g1), g2 * ca[2], g2 * sa[2])
    ys = (-g2, g1 * ca[2] + 0 * g2, g1 * sa[2] + 0 * g2)
    a, b = 2 * _dot(y0, yc), 2 * _dot(y0, ys)
    c = _dot(v, v) - _dot(y0, y0) - (g1 * g1 + g2 * g2)
    with np.errstate(invalid="ignore", divide="ignore"):
        k4 = c / np.hypot(a, b)
    th4 = np.arctan2(b, a) + e4 * np.arccos(np.clip(k4, -1.0, 1.0))
    c4, s4 = np.cos(th4), np.sin(th4)
    yp = tuple(y0[i] + c4 * yc[i] + s4 * ys[i] for i in range(3))
    # the direction: Rz(-th1) v = N Rz(th3) Y', N = Rx(al1) Rz(th2) Rx(al2); n = N^T e_z
    n = (sa[0] * s2, sa[0] * c2 * ca[1] + ca[0] * sa[1], -sa[0] * c2 * sa[1] + ca[0] * ca[1])
    p_ = n[0] * yp[0] + n[1] * yp[1]
    q_ = n[1] * yp[0] - n[0] * yp[1]
    e_ = v[2] - n[2] * yp[2]
    with np.errstate(invalid="ignore", divide="ignore"):
        k3 = e_ / np.hypot(p_, q_)
    th3 = np.arctan2(q_, p_) + e3 * np.arccos(np.clip(k3, -1.0, 1.0))
    c3, s3 = np.cos(th3), np.sin(th3)

    def n_of(u: tuple) -> tuple:
        return _rx_v(ca[0], sa[0], _rz_v(c2, s2, _rx_v(ca[1], sa[1], u)))

    big_v = n_of(_rz_v(c3, s3, yp))
    th1 = np.arctan2(v[1], v[0]) - np.arctan2(big_v[1], big_v[0])
    c1, s1 = np.cos(th1), np.sin(th1)

    def r03(u: tuple) -> tuple:
        return _rz_v(c1, s1, n_of(_rz_v(c3, s3, _rx_v(ca[2], sa[2], u))))

    zero, one = np.zeros_like(c4), np.ones_like(c4)
    h4 = r03((zero, zero, one))
    x4 = r03((c4, s4, zero))
    y4 = r03((-s4 * ca[3], c4 * ca[3], sa[3] * one))
    z4 = r03((s4 * sa[3], -c4 * sa[3], ca[3] * one))
    g = t.rotation @ _rx(r[6].alpha).T  # R06 Rz(th7)
    m02, m12, m22 = _dot(x4, z6), _dot(y4, z6), _dot(z4, z6)
    m20, m21 = _dot(z4, g[:, 0]), _dot(z4, g[:, 1])
    k02, k12 = sa[5] * s6, -ca[4] * sa[5] * c6 - sa[4] * ca[5]
    k20, k21 = sa[4] * s6, sa[4] * c6 * ca[5] + ca[4] * sa[5]
    k22 = -sa[4] * c6 * sa[5] + ca[4] * ca[5]
    r1 = np.arccos(np.clip(m22, -1.0, 1.0)) - np.arccos(np.clip(k22, -1.0, 1.0))
    excess = np.fmax(np.fmax(np.abs(k4) - 1.0, np.abs(k3) - 1.0), 0.0)
    valid = np.isfinite(excess) & (np.hypot(v[0], v[1]) > 1e-12)
    excess = np.where(valid, excess, np.inf)
    shape = np.broadcast_shapes(np.shape(q2), np.shape(q6), np.shape(branch))
    out = {
        "r1": np.broadcast_to(r1, shape),
        "h4": np.stack([np.broadcast_to(c, shape) for c in h4], axis=-1),
        "excess": np.broadcast_to(excess, shape),
        "valid": np.broadcast_to(valid & (excess == 0), shape),
    }
    if joints:
        th5 = np.arctan2(m12, m02) - np.arctan2(k12, k02)
        th7 = np.arctan2(k21, k20) - np.arctan2(m21, m20)
        thetas = np.stack([np.broadcast_to(x, shape) for x in (th1, th2, th3, th4, th5, th6, th7)], axis=-1)
        q = thetas - np.array([row.theta_offset for row in r])
        out["q"] = (q + np.pi) % (2 * np.pi) - np.pi
    return out


def pose_errors(frames: np.ndarray, pose: np.ndarray) -> np.ndarray:
    """(N, 6): tool0 position error (m) and rotation error vector (rad, ``0.5 sum x_i x x*_i``)."""
    tool = frames[:, -1]
    out = np.empty((len(frames), 6))
    out[:, :3] = pose[:3, 3] - tool[:, :3, 3]
    r, g = tool[:, :3, :3], pose[:3, :3]
    # sum over columns j of r[:, :, j] x g[:, j]
    out[:, 3] = 0.5 * (r[:, 1, :] @ g[2, :] - r[:, 2, :] @ g[1, :])
    out[:, 4] = 0.5 * (r[:, 2, :] @ g[0, :] - r[:, 0, :] @ g[2, :])
    out[:, 5] = 0.5 * (r[:, 0, :] @ g[1, :] - r[:, 1, :] @ g[0, :])
    return out

"""ABB RAPID ``robtarget`` and ``jointtarget`` literals, as a YuMi programmer pastes them from RobotStudio.

A robtarget ``[[x,y,z],[q1,q2,q3,q4],[cf1,cf4,cf6,cfx],[eax_a,...,eax_f]]`` is the flange frame
(tool0) in the base frame: millimetres, a unit quaternion w first, four configuration integers and
six external axes; for YuMi ``eax_a`` is the arm angle in degrees (RobotStudio's convention,
:func:`yumi_pin.arm_angle`), an unused axis ``9E9`` (written ``9E+09``). A jointtarget
``[[a1,...,a6],[eax_a,...,eax_f]]`` is in degrees, ABB axes 1..6; for YuMi ABB axis 7 (seed joint
q3) is ``eax_a``. The parsers take a bare literal or a declaration (``CONST``/``PERS``/``VAR``, maybe
``LOCAL``/``TASK``, ``name := [...];``), any whitespace, ``!`` comments, ``+`` signs, exponents;
any malformed text raises :class:`RapidError` with one line saying what is wrong and where.

Configuration data. ABB documents cf1, cf4, cf6 as the quadrants ``floor(angle_deg / 90)`` of axes
1, 4, 6 (YuMi: q1, q5, q7). YuMi's cfx is not documented in any source yumi-pin has, so yumi-pin
WRITES its own encoding of its label ``(s2, s6, sdet)`` (:func:`yumi_pin.config_label`) there --
``cfx = 4*(s2 < 0) + 2*(s6 < 0) + (sdet < 0)``, 0..7, a component 0 (on a boundary) counting as
+1 -- which is not ABB's: a cfx from RobotStudio need not mean this. READING keeps the digits as
written; :func:`quadrant_matches` checks only the three documented quadrants and :func:`cfx_label`
decodes yumi-pin's cfx; neither chooses an inverse-kinematics solution. Joint values: radians, seed
order (ABB axes 1, 2, 7, 3, 4, 5, 6); poses: 4x4 matrices in metres."""

from __future__ import annotations

import math
import re
from collections.abc import Sequence
from dataclasses import dataclass

import numpy as np
import pinocchio as pin
from numpy.typing import ArrayLike

from yumi_pin.arms import Arm, resolve
from yumi_pin.errors import InputError
from yumi_pin.geometry import matrix_to_quaternion, unit_quaternion
from yumi_pin.immutable import read_only
from yumi_pin.validation import is_finite_number, real_array

__all__ = [
    "DIGITS",
    "JointTarget",
    "RapidError",
    "RobTarget",
    "cfx_label",
    "format_jointtarget",
    "format_robtarget",
    "parse_jointtarget",
    "parse_robtarget",
    "quadrant_matches",
    "robtarget_conf",
]

#: Decimal places :func:`format_robtarget` and :func:`format_jointtarget` write for every number (mm,
#: quaternion components, degrees). The quaternion sets it: rounding each component to d decimals
#: turns the rotation by up to 2 * 2 * 0.5e-d rad, 2e-10 rad at d = 10 (d = 9 misses a 1e-9 rad round
#: trip). The controller keeps a RAPID num in single precision: this makes text round trips exact.
DIGITS = 10
#: The value RAPID uses for an unused external axis.
UNUSED = 9e9
MAX_TEXT = 20_000  # characters: far more than any literal with comments needs
_NUMBER = re.compile(r"[+-]?(?:[0-9]+\.?[0-9]*|\.[0-9]+)(?:[eE][+-]?[0-9]+)?", re.ASCII)
_NON_FINITE = re.compile(r"[+-]?(?:inf|infinity|nan)", re.ASCII | re.IGNORECASE)
_IDENT = re.compile(r"[A-Za-z][A-Za-z0-9_]{0,31}", re.ASCII)
_DECL = re.compile(
    r"(?:(?:LOCAL|TASK)\s+)?(CONST|PERS|VAR)\s+([A-Za-z][A-Za-z0-9_]*)\s+([A-Za-z][A-Za-z0-9_]*)\s*(:=)?",
    re.ASCII | re.IGNORECASE,
)
_TOKEN = re.compile(r"\[|\]|,|[^\[\],\s](?:[^\[\],]*[^\[\],\s])?")  # an atom: no outer whitespace


class RapidError(InputError):
    """A RAPID literal that cannot be read, or values that cannot be written as one (a ``ValueError``)."""


@dataclass(frozen=True, eq=False)
class RobTarget:
    """A robtarget: the flange frame (tool0) in the base frame.

    - ``position``: (3,) metres, base frame, read-only (RAPID writes millimetres);
    - ``quaternion``: (4,) ``w, x, y, z``, unit (normalised on reading), read-only;
    - ``conf``: ``(cf1, cf4, cf6, cfx)`` as written (see the module docstring);
    - ``external``: the six external axes as written (degrees, or 9E9 for unused).
    """

    position: np.ndarray
    quaternion: np.ndarray
    conf: tuple[int, int, int, int]
    external: tuple[float, ...]

    def __post_init__(self) -> None:
        object.__setattr__(self, "position", read_only(self.position))
        object.__setattr__(self, "quaternion", read_only(self.quaternion))
        object.__setattr__(self, "conf", tuple(int(c) for c in self.conf))
        object.__setattr__(self, "external", tuple(float(e) for e in self.external))

    @property
    def pose(self) -> np.ndarray:
        """A new 4x4 homogeneous matrix, metres: tool0 in the base frame."""
        out = np.eye(4)
        out[:3, :3] = pin.Quaternion(*self.quaternion).toRotationMatrix()  # (w, x, y, z) constructor
        out[:3, 3] = self.position
        return out

    @property
    def arm_angle(self) -> float | None:
        """The arm angle (rad, RobotStudio's convention) from ``eax_a``; None when eax_a is 9E9 (unused)."""
        a = self.external[0]
        return None if _unused(a) else math.radians(a)


@dataclass(frozen=True, eq=False)
class JointTarget:
    """A jointtarget: ``q`` (7,) radians in seed order, read-only; ``external`` the six external
    values as written (degrees or 9E9; for YuMi ``eax_a`` is ABB axis 7, seed joint q3, also in q)."""

    q: np.ndarray
    external: tuple[float, ...]

    def __post_init__(self) -> None:
        object.__setattr__(self, "q", read_only(self.q))
        object.__setattr__(self, "external", tuple(float(e) for e in self.external))


def parse_robtarget(text: str) -> RobTarget:
    """Read a robtarget literal or declaration: position in metres, the quaternion (w first) normalised if
    its norm is within 1e-3 of 1 (RobotStudio prints ~6 digits), conf and external axes as written."""
    kind = "robtarget"
    groups = _groups(text, kind)
    if len(groups) != 4:
        shape = "[[x,y,z],[q1..q4],[cf1,cf4,cf6,cfx],[eax_a..eax_f]]"
        raise RapidError(f"{kind}: expected 4 groups {shape}, got {len(groups)}")
    names = ("position", "orientation", "confdata", "external axes")
    sizes = ((3, "[x,y,z]"), (4, "[q1,q2,q3,q4]"), (4, "[cf1,cf4,cf6,cfx]"), (6, "[eax_a..eax_f]"))
    pos, quat, conf, ext = (
        _numbers(g, kind, n, *size) for g, n, size in zip(groups, names, sizes, strict=True)
    )
    try:
        unit = unit_quaternion(quat)
    except InputError as exc:
        raise RapidError(f"{kind}: {exc}") from None
    conf = tuple(_integer(v, kind, name) for v, name in zip(conf, ("cf1", "cf4", "cf6", "cfx"), strict=True))
    return RobTarget(np.array(pos) / 1000.0, unit, conf, tuple(ext))


def parse_jointtarget(text: str, *, arm: Arm | None = None) -> JointTarget:
    """Read a jointtarget literal or declaration (degrees) into ``q`` (rad, the arm's seed order).

    ABB axes 1..6 are the robot group; for an arm with more, axis 7 is ``eax_a`` (and so on). Every
    axis the arm has must be used (not 9E9). :class:`RapidError` if malformed.
    """
    arm = resolve(arm)
    kind = "jointtarget"
    groups = _groups(text, kind)
    if len(groups) != 2:
        raise RapidError(f"{kind}: expected 2 groups [[a1..a6],[eax_a..eax_f]], got {len(groups)}")
    robax = _numbers(groups[0], kind, "robot axes", 6, "[a1..a6]", what="robot axes")
    extax = _numbers(groups[1], kind, "external axes", 6, "[eax_a..eax_f]", what="external axes")
    q = []
    for axis, (group, index) in zip((j.vendor_axis for j in arm.joints), _axis_slots(arm), strict=True):
        value = (robax, extax)[group][index]
        if _unused(value):
            where = f"axis {axis}" + (f" (eax_{'abcdef'[index]})" if group else "")
            raise RapidError(f"{kind}: {where} is 9E9 (unused) but {arm.title} needs it")
        q.append(math.radians(value))
    return JointTarget(q=np.array(q), external=tuple(extax))


def _unused(value: float) -> bool:
    return abs(value - UNUSED) <= 1e-6 * UNUSED  # 9E9 as printed in single precision too


def _axis_slots(arm: Arm) -> list[tuple[int, int]]:
    """(group, index) of each joint's ABB axis: axes 1..6 in the robot group, 7..12 external."""
    axes = [j.vendor_axis for j in arm.joints]
    if sorted(axes) != list(range(1, len(axes) + 1)) or len(axes) > 12:
        raise RapidError(f"jointtarget: the arm {arm.name!r} has vendor axes {axes}, not 1..n (n <= 12)")
    return [(0, a - 1) if a <= 6 else (1, a - 7) for a in axes]


def _groups(text: object, kind: str) -> list[list[str]]:
    """The literal of ``text`` as its groups, each a list of atoms (stripped strings)."""
    root: list = []
    stack = [root]
    want = True  # whether a value may come next
    for m in _TOKEN.finditer(_literal(text, kind)):
        tok, at = m.group(), m.start()
        if tok == "]" and len(stack) == 1:
            raise RapidError(f"{kind}: unbalanced brackets (']' at character {at} closes nothing)")
        if root and len(stack) == 1:  # the literal is closed
            what = "',' outside the brackets" if tok == "," else f"text after the literal: {_show(tok)}"
            raise RapidError(f"{kind}: {what}, at character {at}")
        if not want and tok not in ",]":
            raise RapidError(f"{kind}: a ',' is missing before {_show(tok)} at character {at}")
        if tok == "[":
            if len(stack) == 3:
                raise RapidError(f"{kind}: brackets nested too deep at character {at} (groups hold numbers)")
            stack[-1].append(new := [])
            stack.append(new)
        elif tok in ",]":
            if want and (tok == "," or stack[-1]):
                raise RapidError(f"{kind}: a value is missing before {tok!r} at character {at}")
            if tok == "]":
                stack.pop()
        else:
            stack[-1].append(tok)
        want = tok in ("[", ",")
    if len(stack) > 1:
        raise RapidError(f"{kind}: unbalanced brackets ({len(stack) - 1} '[' left open)")
    for i, g in enumerate(root[0], start=1):
        if not isinstance(g, list):
            raise RapidError(f"{kind}: group {i} must be a bracketed list, got {_show(g)}")
    return root[0]


def _literal(text: object, kind: str) -> str:
    """The bracketed part of ``text``: comments and a declaration of ``kind`` stripped."""
    if not isinstance(text, str):
        raise RapidError(f"{kind}: expected the text of a literal (a str), got {type(text).__name__}")
    if len(text) > MAX_TEXT:
        raise RapidError(f"{kind}: the text is {len(text)} characters long, more than {MAX_TEXT}")
    body = re.sub(r"![^\n]*", "", text).strip()
    if not body:
        raise RapidError(f"{kind}: the text is empty")
    body = body.removesuffix(";").rstrip()
    decl = _DECL.match(body)
    if decl:
        _, dtype, name, assign = decl.groups()
        if dtype.lower() != kind:
            raise RapidError(f"{kind}: the declaration of {name} is a {dtype}, not a {kind}")
        if not assign:
            raise RapidError(f"{kind}: the declaration of {name} has no ':=' and value")
        body = body[decl.end() :].strip()
    if ";" in body:
        raise RapidError(f"{kind}: ';' inside the literal, at character {body.index(';')}")
    if not body.startswith("["):
        raise RapidError(f"{kind}: expected a bracketed literal [...] or a declaration, got {_show(body)}")
    return body


def _numbers(group: list[str], kind: str, name: str, size: int, shape: str, what: str = "") -> list[float]:
    """The atoms of one group as floats: ``size`` finite numbers, or a :class:`RapidError`."""
    out = []
    for j, atom in enumerate(group, start=1):
        if _NON_FINITE.fullmatch(atom):
            raise RapidError(f"{kind}: non-finite value {_show(atom)} in the {name} (value {j})")
        if not _NUMBER.fullmatch(atom):
            hint = " (a ',' missing?)" if all(_NUMBER.fullmatch(p) for p in atom.split()) else ""
            raise RapidError(f"{kind}: {_show(atom)} in the {name} (value {j}) is not a number{hint}")
        value = float(atom)
        if not math.isfinite(value):
            raise RapidError(f"{kind}: non-finite value {_show(atom)} in the {name} (value {j})")
        out.append(value)
    if len(out) != size:
        raise RapidError(f"{kind}: expected {size} {what or 'values in the ' + name}, got {len(out)} {shape}")
    return out


def _integer(value: float, kind: str, name: str) -> int:
    if value != int(value) or abs(value) > 2**31:
        raise RapidError(f"{kind}: {name} must be an integer (within 2**31), got {value:g}")
    return int(value)


def _show(atom: str) -> str:
    """An atom for a one-line message: ASCII, quoted, at most ~40 characters."""
    return ascii(atom if len(atom) <= 40 else atom[:37] + "...")


def _quadrants(q: ArrayLike, arm: Arm) -> tuple[int, int, int]:
    """ABB's quadrant numbers ``floor(deg / 90)`` of axes 1, 4 and 6 at ``q`` (rad, seed order)."""
    try:
        q = arm.joint_vector(q)
    except ValueError as exc:
        raise RapidError(str(exc)) from None
    seed = arm.from_vendor_axis
    if not {1, 4, 6} <= seed.keys():
        raise RapidError(f"the arm {arm.name!r} has no ABB axes 1, 4 and 6")
    return tuple(math.floor(math.degrees(q[seed[axis] - 1]) / 90.0) for axis in (1, 4, 6))


def robtarget_conf(
    q: ArrayLike, label: Sequence[float], *, arm: Arm | None = None
) -> tuple[int, int, int, int]:
    """The confdata yumi-pin writes for a solution ``q`` (rad, seed order) with label ``(s2, s6, sdet)``.

    cf1, cf4, cf6 are the quadrants ``floor(deg / 90)`` of ABB axes 1, 4, 6 (YuMi: q1, q5, q7);
    cfx is yumi-pin's own encoding of the label, not ABB's: ``4*(s2 < 0) + 2*(s6 < 0) + (sdet < 0)``
    (a component 0, exactly on a boundary, counts as +1).
    """
    arm = resolve(arm)
    try:
        signs = [float(s) for s in label]
    except (TypeError, ValueError):
        raise RapidError(f"a configuration label is three signs (s2, s6, sdet), got {label!r}") from None
    if len(signs) != 3 or not all(math.isfinite(s) for s in signs):
        raise RapidError(f"a configuration label is three finite signs (s2, s6, sdet), got {label!r}")
    s2, s6, sdet = signs
    return (*_quadrants(q, arm), 4 * (s2 < 0) + 2 * (s6 < 0) + (sdet < 0))


def quadrant_matches(q: ArrayLike, conf: Sequence[int], *, arm: Arm | None = None) -> bool | np.ndarray:
    """True when ``q`` (rad, seed order) is in the quadrants cf1, cf4, cf6 of ``conf`` (ABB axes 1, 4, 6).

    Only the three documented quadrants are checked; cfx is ignored (see :func:`cfx_label`). An (N, n)
    stack gives (N,) bools. Choosing among inverse-kinematics solutions is the caller's job.
    """
    arm = resolve(arm)
    conf = tuple(conf)
    if len(conf) not in (3, 4):
        raise RapidError(f"conf must be (cf1, cf4, cf6[, cfx]), got {len(conf)} values")
    rows = np.asarray(q) if np.ndim(q) == 2 else [q]
    found = np.array([_quadrants(row, arm) == tuple(conf[:3]) for row in rows], dtype=bool)
    return found if np.ndim(q) == 2 else bool(found[0])


def cfx_label(cfx: int) -> tuple[int, int, int]:
    """Decode yumi-pin's cfx (0..7) into the label ``(s2, s6, sdet)``, each +1 or -1.

    yumi-pin's encoding, not ABB's (whose meaning of cfx for YuMi is undocumented); it does not
    pick a solution, the caller does. :class:`RapidError` (a ``ValueError``) outside 0..7.
    """
    if not (_real(cfx, integer=True) and 0 <= cfx <= 7):
        raise RapidError(f"cfx must be an integer 0..7 (yumi-pin's label encoding), got {cfx!r}")
    return tuple(-1 if int(cfx) & bit else 1 for bit in (4, 2, 1))


def format_robtarget(
    pose: ArrayLike, arm_angle: float, conf: Sequence[int], *, name: str | None = None, digits: int = DIGITS
) -> str:
    """The robtarget of ``pose`` (4x4, metres, tool0 in the base frame) and ``arm_angle`` (rad).

    Millimetres, quaternion w first (``w >= 0``), ``conf`` as given (:func:`robtarget_conf`), the
    arm angle in degrees in eax_a and ``9E+09`` in the others. ``digits`` decimal places for every
    number (default :data:`DIGITS` = 10, enough for parse -> format -> parse to reproduce the pose to
    1e-9 m and 1e-9 rad). With ``name``, a declaration ``CONST robtarget name:=[...];``.
    """
    digits = _digits(digits)
    try:
        t = real_array(pose, "robtarget: the pose", "a 4x4 matrix of numbers (real)")
    except ValueError as exc:  # said as RAPID's error
        raise RapidError(str(exc)) from None
    if t.shape != (4, 4) or not np.all(np.isfinite(t)):
        raise RapidError(f"robtarget: the pose must be a finite 4x4 matrix, got shape {t.shape}")
    r = t[:3, :3]
    if not (np.allclose(r.T @ r, np.eye(3), atol=1e-6) and np.linalg.det(r) > 0):
        raise RapidError("robtarget: the pose's rotation is not a rotation matrix (within 1e-6)")
    if not _real(arm_angle):
        raise RapidError(f"robtarget: the arm angle must be a finite number (radians), got {arm_angle!r:.60}")
    conf = tuple(conf) if isinstance(conf, list | tuple | np.ndarray) else (conf,)  # None, 1: refused below
    if len(conf) != 4 or not all(_real(c, integer=True) for c in conf):
        raise RapidError(f"robtarget: conf must be 4 integers (cf1, cf4, cf6, cfx), got {conf!r}")
    quat = matrix_to_quaternion(r)
    pos, quat, psi = (
        [_num(v, digits) for v in vs]
        for vs in (t[:3, 3] * 1e3, quat / np.linalg.norm(quat), [math.degrees(arm_angle)])
    )
    return _declare("robtarget", name, [pos, quat, [str(int(c)) for c in conf], psi + ["9E+09"] * 5])


def format_jointtarget(
    q: ArrayLike, *, arm: Arm | None = None, name: str | None = None, digits: int = DIGITS
) -> str:
    """The jointtarget of ``q`` (rad, seed order): degrees, ABB axes 1..6, axis 7 as eax_a, unused ones
    ``9E+09``; ``digits`` decimals (default 10: 1e-12 rad); with ``name``, a CONST declaration."""
    arm = resolve(arm)
    digits = _digits(digits)
    try:
        q = arm.joint_vector(q)
    except ValueError as exc:
        raise RapidError(f"jointtarget: {exc}") from None
    values = [["9E+09"] * 6, ["9E+09"] * 6]
    for value, (group, index) in zip(q, _axis_slots(arm), strict=True):
        values[group][index] = _num(math.degrees(value), digits)
    return _declare("jointtarget", name, values)


def _declare(kind: str, name: str | None, groups: list[list[str]]) -> str:
    literal = "[" + ",".join("[" + ",".join(g) + "]" for g in groups) + "]"
    if name is None:
        return literal
    if not isinstance(name, str) or not _IDENT.fullmatch(name):
        raise RapidError(f"{kind}: name must be a RAPID identifier (a letter, then up to 31 of A-Za-z0-9_)")
    return f"CONST {kind} {name}:={literal};"


def _digits(digits: int) -> int:
    if not (_real(digits, integer=True) and 1 <= digits <= 15):
        raise RapidError(f"digits must be an integer 1..15, got {digits!r}")
    return digits


def _real(x: object, integer: bool = False) -> bool:
    """True for a finite real number (an integer with ``integer``); a bool is not a number here."""
    kinds = (int, np.integer) if integer else (int, float, np.integer, np.floating)
    return isinstance(x, kinds) and not isinstance(x, bool) and (integer or is_finite_number(x))


def _num(value: float, digits: int) -> str:
    """``value`` with ``digits`` decimals, trailing zeros dropped (``302``, ``0.5``, ``-1.25``)."""
    s = f"{value:.{digits}f}".rstrip("0").rstrip(".")
    return "0" if s in ("-0", "") else s

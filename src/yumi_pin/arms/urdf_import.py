"""Import an arm from a serial chain of a URDF file: :meth:`yumi_pin.Arm.from_urdf` (:func:`import_chain`).

``xml.etree.ElementTree`` reads the tree (links, joint types, mimic tags; malformed XML is reported
with its line), Pinocchio's URDF parser (fixed base) every number: placements, signed axes, limits,
speeds. Every problem is a :class:`URDFImportError` (a ``ValueError``) naming the file.

Frames (metres, radians; at q = 0, in the base link B): joint i's axis line, with its SIGNED URDF
direction, is the z axis of DH frame F_(i-1), so joint values are the URDF's (same sign and zero).
Then the usual DH construction for the seed's Eq. 1, ``Tz(d) Rz(q + theta_offset) Tx(a) Rx(alpha)``:
x_i along the common normal from axis i to axis i+1 (a >= 0); intersecting axes: x_i = +-(z_(i-1) x
z_i), the sign turning x_(i-1) least (+90 deg on a tie); parallel axes (sine < 1e-9): the normal
through F_(i-1)'s origin (d_i = 0), and x_i = x_(i-1) where they coincide. F0 is B when B's z axis
lies on axis 1 (line and direction, to 5e-14); otherwise its z is on axis 1, its origin the foot of
B's origin, its x B's x (B's y if B's x is within 1e-6 of axis 1) made perpendicular, and
``Arm.urdf_base_pose`` is F0 in B. F_n is the tip link T when T's z axis lies on the last axis (the
last row's theta and d absorb T's turn and offset); otherwise T's z line serves as one more axis, and
``Arm.urdf_tip_pose`` is T in F_n. ``Arm.urdf_tip_in_base(q)`` is T in B.

DH numbers are clean: below 5e-14 is 0, within 5e-14 of a multiple of 90 deg is that multiple, the
rest has 15 significant digits (rounding leaves ~1e-16; real offsets of 5e-13, from pi/2 written to
11 digits, are kept: zeroing them would move the tip by 2e-12). The arm is checked against
Pinocchio's model of the file at four poses and refused if off by more than 1e-9.
"""

from __future__ import annotations

import math
import os
import sys
import tempfile
import threading
import xml.etree.ElementTree as ET
from collections import namedtuple
from collections.abc import Callable
from dataclasses import replace
from pathlib import Path
from typing import TypeVar

import numpy as np
import pinocchio as pin

from yumi_pin.arms.dh_form import dh_form
from yumi_pin.arms.parts import VELOCITY_PLACEHOLDER
from yumi_pin.errors import InputError
from yumi_pin.files import input_file

__all__ = ["URDFImportError", "import_chain"]

_SELF_CHECK = 1e-9  # m (per m of reach) and of a rotation's entries: the arm against Pinocchio's model
_SHOWN = 20  # link names listed in an error
T = TypeVar("T")
_REVOLUTE = ("revolute", "continuous")
_STDERR_LOCK = threading.Lock()


class URDFImportError(InputError):
    """A URDF file, or the chain asked for, cannot be imported as an arm; the message says why."""


_Joint = namedtuple("_Joint", "name kind parent child mimic")  # one <joint> of the file (mimic: bool)


def _local(tag: object) -> str:
    return tag.rsplit("}", 1)[-1] if isinstance(tag, str) else ""


def _read(path: Path) -> ET.Element:
    """The file's XML root, or an error naming the file (and the line of malformed XML). ``path``
    has passed :func:`yumi_pin.files.input_file`."""
    try:
        data = path.read_bytes()
    except OSError as exc:  # changed since the check
        raise URDFImportError(f"{path}: cannot be read ({exc.strerror or exc})") from None
    if not data.strip():
        raise URDFImportError(f"{path}: the file is empty")
    try:
        root = ET.fromstring(data)
    except ET.ParseError as exc:
        line, column = exc.position
        what = str(exc).split(": line ")[0].removeprefix("not well-formed (").removesuffix(")")
        raise URDFImportError(f"{path}, line {line}: not well-formed XML ({what}, column {column})") from None
    if _local(root.tag) != "robot":
        raise URDFImportError(f"{path}: the root element is <{_local(root.tag)}>, not <robot>: not a URDF")
    return root


def _parse(path: Path) -> pin.Model:
    """Pinocchio's model of the file. Its parser (urdfdom) says what is wrong on stderr: that text is
    caught and becomes the error's message (and goes on to stderr when the file is accepted)."""
    with _STDERR_LOCK, tempfile.TemporaryFile() as captured:
        sys.stderr.flush()
        saved = os.dup(2)
        os.dup2(captured.fileno(), 2)
        try:
            model, error = pin.buildModelFromUrdf(str(path)), None
        except Exception as exc:  # whatever the C++ parser throws is the file's problem
            model, error = None, exc
        finally:
            os.dup2(saved, 2)
            os.close(saved)
        captured.seek(0)
        text = captured.read().decode("utf-8", errors="replace")
    if error is None:
        if text:
            os.write(2, text.encode())
        return model
    details = [ln.split("Error:", 1)[1].strip() for ln in text.splitlines() if "Error:" in ln]
    reason = "; ".join(d for d in details if d) or str(error) or type(error).__name__
    raise URDFImportError(f"{path}: Pinocchio's URDF parser rejects the file: {reason}")


def _tree(root: ET.Element) -> tuple[list[str], dict[str, _Joint], dict[str, list[_Joint]]]:
    """Links (file order), the joint above each link, and the joints below each link."""
    links = [el.get("name", "") for el in root if _local(el.tag) == "link"]
    above: dict[str, _Joint] = {}
    below: dict[str, list[_Joint]] = {}
    for el in (el for el in root if _local(el.tag) == "joint"):
        ends: dict[str, str] = {}
        for c in el:  # the first <parent> and <child>, as urdfdom reads them
            ends.setdefault(_local(c.tag), c.get("link", ""))
        mimic = any(_local(c.tag) == "mimic" for c in el)
        joint = _Joint(
            el.get("name", ""), el.get("type", ""), ends.get("parent", ""), ends.get("child", ""), mimic
        )
        above.setdefault(joint.child, joint)
        below.setdefault(joint.parent, []).append(joint)
    return links, above, below


def _default_tip(base: str, above: dict[str, _Joint], below: dict[str, list[_Joint]], where: str) -> str:
    """The rule of :func:`arm_from_urdf` for ``tip=None``."""
    drives = [j for js in below.values() for j in js if j.kind in _REVOLUTE and not j.mimic]
    driven: set[str] = set()  # links whose subtree holds a driving joint
    for j in drives:
        link = j.parent
        while link not in driven and len(driven) <= len(above):
            driven.add(link)
            link = above[link].parent if link in above else link
    link, last, ways = base, None, []
    for _ in above:  # at most one step per joint, whatever the file's tree
        ways = [j for j in below.get(link, []) if j in drives or j.child in driven]
        if len(ways) != 1:
            break
        last, link = (ways[0] if ways[0] in drives else last), ways[0].child
    if last is None:
        forks = ", ".join(repr(j.child) for j in ways)
        raise URDFImportError(
            f"{where}: no single chain of revolute joints starts at the base {base!r} (at link {link!r} "
            f"it {'forks into ' + forks if len(ways) > 1 else 'ends'}); pass tip= the link to end the arm at"
        )
    ends, stack, steps = [], [last.child], 0
    while stack and steps <= len(above):
        link, steps = stack.pop(), steps + 1
        fixed = [j.child for j in below.get(link, []) if j.kind == "fixed"]
        stack += fixed
        ends += [] if fixed or link == last.child else [link]
    return ends[0] if len(ends) == 1 else last.child


def _chain(base: str, tip: str, above: dict[str, _Joint], where: str) -> list[_Joint]:
    """The revolute and continuous joints from ``base`` down to ``tip``, base first."""
    chain, link = [], tip
    while link != base:
        if link not in above or len(chain) > len(above):
            raise URDFImportError(f"{where}: the tip {tip!r} is not below the base {base!r} in the tree")
        chain.append(above[link])
        link = above[link].parent
    for j in chain:
        if j.kind not in (*_REVOLUTE, "fixed") or j.mimic:
            what = (
                "mimics another joint" if j.mimic else f"is {j.kind}; arm joints are revolute or continuous"
            )
            raise URDFImportError(f"{where}: joint {j.name!r} between {base!r} and {tip!r} {what}")
    chain = [j for j in reversed(chain) if j.kind in _REVOLUTE]
    if not chain:
        raise URDFImportError(f"{where}: no revolute joint between {base!r} and {tip!r}")
    return chain


def _check_link(name: object, role: str, links: list[str], where: str) -> str:
    if not isinstance(name, str) or name not in links:
        more = f" and {len(links) - _SHOWN} more" if len(links) > _SHOWN else ""
        shown = ", ".join(repr(n) for n in links[:_SHOWN]) + more
        raise URDFImportError(f"{where}: no link {name!r} for the {role}; the file's links: {shown}")
    return name


def _config(model: pin.Model, joints: list[int], q) -> np.ndarray:
    """Pinocchio's configuration with the chain at ``q`` (rad) and every other joint at neutral."""
    config = pin.neutral(model)
    for jid, value in zip(joints, q, strict=True):
        k = model.joints[jid].idx_q
        if model.joints[jid].nq == 2:  # continuous: (cos, sin)
            config[k : k + 2] = math.cos(value), math.sin(value)
        else:
            config[k] = value
    return config


def _tip_in_base(model: pin.Model, data: pin.Data, config: np.ndarray, base: int, tip: int) -> np.ndarray:
    pin.framesForwardKinematics(model, data, config)
    return data.oMf[base].actInv(data.oMf[tip]).homogeneous


def _free(name: str, taken: set[str]) -> str:
    return _free(name + "_dh", taken) if name in taken else name


def _chain_lines(model, data, chain, fb, ft, where) -> tuple[list[int], list, np.ndarray]:
    """Pinocchio's joint ids of the chain, its axis lines (point, signed unit direction) in the base
    link B at q = 0, and the tip link in B at q = 0."""
    ids = [model.getJointId(j.name) if model.existJointName(j.name) else 0 for j in chain]
    for j, jid in zip(chain, ids, strict=True):
        if jid == 0 or (model.joints[jid].nv, model.joints[jid].nq) != (1, 1 + (j.kind == "continuous")):
            raise URDFImportError(f"{where}: Pinocchio's model disagrees with the XML at {j.name!r}")
    tip_pose = _tip_in_base(model, data, _config(model, ids, [0.0] * len(ids)), fb, ft)
    lines = []
    for j, jid in zip(chain, ids, strict=True):
        s = np.asarray(data.joints[jid].S).reshape(6)  # the joint's screw in its own frame
        if not abs(np.linalg.norm(s[3:]) - 1.0) <= 1e-9:
            raise URDFImportError(f"{where}: joint {j.name!r} has no usable axis (zero or not finite)")
        joint_in_base = data.oMf[fb].actInv(data.oMi[jid])
        lines.append((joint_in_base.act(np.cross(s[3:], s[:3])), joint_in_base.rotation @ s[3:]))
    if not all(np.all(np.isfinite(v)) for v in (tip_pose, *(u for line in lines for u in line))):
        raise URDFImportError(f"{where}: the chain has placements that are not finite")
    return ids, lines, tip_pose


def _limits(model: pin.Model, chain: list[_Joint], ids: list[int]) -> tuple[list, list, list]:
    """Lower and upper limits (rad) and speeds (rad/s) of the chain's joints."""
    lower, upper, speed = [], [], []
    for j, jid in zip(chain, ids, strict=True):
        k, vel = model.joints[jid].idx_q, float(model.velocityLimit[model.joints[jid].idx_v])
        continuous = j.kind == "continuous"
        lower.append(-2 * math.pi if continuous else float(model.lowerPositionLimit[k]))
        upper.append(2 * math.pi if continuous else float(model.upperPositionLimit[k]))
        speed.append(vel if math.isfinite(vel) and vel > 0 else VELOCITY_PLACEHOLDER)
    return lower, upper, speed


def import_chain(
    path: str | os.PathLike,
    base: str | None = None,
    tip: str | None = None,
    *,
    name: str | None = None,
    from_dh: Callable[..., T],
) -> T:
    """The arm (DH form, made by ``from_dh``: :meth:`yumi_pin.Arm.from_dh`, which
    :meth:`yumi_pin.Arm.from_urdf` hands in) of the chain from link ``base`` to link ``tip`` of a URDF.

    ``base`` defaults to the URDF's root link. ``tip`` defaults to the end of the one chain of
    revolute joints: from ``base`` walk down while exactly one child's subtree holds revolute or
    continuous joints (mimic joints do not count); the last such joint passed ends the arm, and the
    tip is the one link ending the links reached from its child through fixed joints only (a flange,
    a TCP) or, without exactly one such link, that child. ``name`` defaults to the robot's name.

    The chain's joints must be revolute or continuous (fixed joints between them allowed); all other
    joints are held at Pinocchio's neutral configuration (none moves the chain relative to its base).
    Kept: joint names, limits (rad; -2 pi .. 2 pi for a continuous joint, (cos q, sin q) to
    Pinocchio), speeds (rad/s; :meth:`Arm.from_dh`'s placeholder where the file gives 0 or none),
    ``urdf_base_pose`` and ``urdf_tip_pose`` (4x4, metres; module docstring); vendor axes are 1..n.
    ``base_link``/``tool_link`` are the URDF's names where F0 is the base and F_n the tip, otherwise
    ``base_link``/``tool0`` (``_dh`` appended while the file has such a link). Raises
    :class:`URDFImportError` (a ``ValueError``) naming the file and the problem.
    """
    try:
        path = input_file(path, "URDF")
    except ValueError as exc:
        raise URDFImportError(str(exc)) from None
    where, root = str(path), _read(path)
    model = _parse(path)
    links, above, below = _tree(root)
    roots = [n for n in links if n not in above]
    base = _check_link(base if base is not None else (roots[0] if roots else None), "base", links, where)
    tip = _default_tip(base, above, below, where) if tip is None else tip
    tip = _check_link(tip, "tip", links, where)
    if tip == base:
        raise URDFImportError(f"{where}: the base and the tip are the same link {base!r}")
    chain = _chain(base, tip, above, where)
    if not all(model.existFrame(link, pin.FrameType.BODY) for link in (base, tip)):
        raise URDFImportError(f"{where}: Pinocchio's model of the file lacks the link {base!r} or {tip!r}")
    fb, ft = model.getFrameId(base, pin.FrameType.BODY), model.getFrameId(tip, pin.FrameType.BODY)
    data = model.createData()
    with np.errstate(all="ignore"):
        ids, lines, tip_pose = _chain_lines(model, data, chain, fb, ft, where)
        rows, base_pose, tip_stored = dh_form(lines, tip_pose)
    robot = root.get("name") or model.name or path.stem
    n = len(rows)
    taken = {"base", "wcp", *(f"F{i}" for i in range(n + 1)), *(f"link_{i}" for i in range(1, n + 1))}
    taken |= {j.name for j in chain}
    base_link = base if base_pose is None and base not in taken else _free("base_link", taken | set(links))
    tool_link = tip if tip_stored is None and tip not in taken else _free("tool0", taken | set(links))
    comment = (
        f" Generated by yumi-pin from the chain {base} to {tip} of the URDF {path.name} ({robot}), in DH "
        "form: joint frames link_1 .., no geometry of the source. Units: metres, radians. "
    )
    comment = "- ".join(comment.split("--"))  # an XML comment must not hold "--"
    try:
        arm = from_dh(
            name if name is not None else robot,
            rows,
            *_limits(model, chain, ids),
            title=f"{robot} ({base} to {tip}, from {path.name})",
            joint_names=[j.name for j in chain],
        )
        arm = replace(arm, base_link=base_link, tool_link=tool_link, urdf_comment=comment)
        arm = replace(arm, urdf_base_pose=base_pose, urdf_tip_pose=tip_stored)
    except ValueError as exc:
        raise URDFImportError(f"{where}: the chain from {base!r} to {tip!r} makes no arm: {exc}") from None
    scale = max(1.0, float(np.abs(tip_pose[:3, 3]).max()))
    for k in range(4):  # the arm against Pinocchio's model of the file, at q = 0 and three more poses
        q = [0.0 if k == 0 else 2.0 * math.sin(k * (i + 1) + 0.5) for i in range(n)]
        with np.errstate(all="ignore"):
            gap = np.abs(arm.urdf_tip_in_base(q) - _tip_in_base(model, data, _config(model, ids, q), fb, ft))
        if not gap.max() <= _SELF_CHECK * scale:
            raise URDFImportError(
                f"{where}: the chain from {base!r} to {tip!r} has no DH form to {_SELF_CHECK:g} "
                f"(off by {gap.max():.3g} at q = {q}); are two axes nearly, but not exactly, parallel?"
            )
    return arm

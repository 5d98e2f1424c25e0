"""Generate the URDF of an arm from its DH table (:class:`yumi_pin.arms.Arm`).

Structure (ROS-Industrial style; the names are YuMi's, from ``yumi_pin.YUMI``)::

    base_link (F0) -j1_abb1-> link_1 -j2_abb2-> link_2 -j3_abb7-> link_3 -j4_abb3-> link_4
        -j5_abb4-> link_5 -j6_abb5-> link_6 -fixed-> wcp (F6) -j7_abb6-> link_7 -fixed-> tool0 (F7)

For YuMi, joint ``j<i>_abb<k>`` is the seed's joint i, ABB's axis k. The frame of ``link_i`` has its z axis
on joint axis i and its origin at the foot of the common normal with axis i+1 (for link_7: at the
flange); in DH terms it is ``F_{i-1} Tz(d_i) Rz(theta_i)``, so the DH frame is
``F_i = link_i Tx(a_i) Rx(alpha_i)``. The ``wcp`` link (the WCP frame, for an arm with one) sits on
the chain rather than hanging off it, so ``tool0`` is the one leaf: tools that take the leaf links
for end effectors (roboticstoolbox) find only it. The forward kinematics is that of the URDF with
the WCP as a leaf to the last bit or two (tested), since a URDF reader's cos(pi/2) is 6e-17, not 0.

Visual geometry is primitives: a cylinder on every joint axis and bars along the common normals
(the offsets a, b, c) and along the upper arm, forearm and wrist. The collision shapes are the
bars cut back by :data:`_JOINT_CLEARANCE` at every joint, the base column and the flange plate
(no housings): so two links meet only where the arm folds onto itself, not where the chain turns
at a joint (sampled over the limits by the tests). Inertials are those of the visual primitives,
solid, at the density of aluminium: plausible values that physics tools accept, not identified
parameters of the real arm. A ``<mujoco>`` element carries MuJoCo's compiler hints (keep the fixed
frames as bodies, keep the visual shapes); other URDF readers ignore it.
"""

from __future__ import annotations

import math
import xml.etree.ElementTree as ET
from dataclasses import dataclass
from pathlib import Path

import numpy as np
import pinocchio as pin

from yumi_pin.arms.arm import Arm
from yumi_pin.arms.dh import dh_head, dh_tail, exact_cos_sin
from yumi_pin.arms.registry import resolve
from yumi_pin.files import output_file, write_text

__all__ = ["urdf_string", "write_urdf"]

# Presentation sizes (m): radii of the drawn primitives. They are not kinematic dimensions.
_HOUSING_RADIUS = 0.016
_HOUSING_LENGTH = 0.05
_OFFSET_RADIUS = 0.009
_ARM_RADIUS = 0.013  # bars longer than _LONG_BAR (upper arm, forearm)
_PEDESTAL_RADIUS = 0.04
_LONG_BAR = 0.1
_SHORTEST_BAR = 1e-6  # shorter offsets are not drawn (a 1 um bar has no direction worth the name)
# Collision shapes stop this far (m) short of every joint: the housings are drawn but not checked,
# and what is checked cannot meet at a joint within the limits (tested over random poses).
_JOINT_CLEARANCE = 0.05
_FLANGE_RADIUS = 0.02
_FLANGE_THICKNESS = 0.008
_DENSITY = 2700.0  # kg/m^3, aluminium
_Z = (0.0, 0.0, 1.0)

_MATERIALS = {
    "yumi_grey": (0.82, 0.83, 0.85, 1.0),
    "joint_dark": (0.25, 0.27, 0.30, 1.0),
    "flange_yellow": (0.95, 0.70, 0.10, 1.0),
}


@dataclass(frozen=True)
class _Cylinder:
    radius: float
    length: float
    centre: tuple[float, float, float]
    axis: tuple[float, float, float]  # unit vector the cylinder's z is turned onto
    material: str

    def rpy(self) -> tuple[float, float, float]:
        ux, uy, uz = self.axis
        return (math.atan2(-uy, math.hypot(ux, uz)), math.atan2(ux, uz), 0.0)

    def mass(self) -> float:
        return _DENSITY * math.pi * self.radius**2 * self.length

    def inertia(self) -> np.ndarray:
        """Inertia about the cylinder's centre, in the link frame: A 1 + (C - A) u u^T."""
        m, r, h = self.mass(), self.radius, self.length
        across, along = m * (3 * r**2 + h**2) / 12, m * r**2 / 2
        u = np.array(self.axis)
        return across * np.eye(3) + (along - across) * np.outer(u, u)


def _bar(start: np.ndarray, vector: np.ndarray, material: str = "yumi_grey") -> _Cylinder:
    length = float(np.linalg.norm(vector))
    radius = _ARM_RADIUS if length > _LONG_BAR else _OFFSET_RADIUS
    centre = start + vector / 2
    return _Cylinder(radius, length, _tuple(centre), _tuple(vector / length), material)


def _tuple(v: np.ndarray) -> tuple[float, float, float]:
    return (float(v[0]), float(v[1]), float(v[2]))


def _trimmed(bar: _Cylinder, start: float, end: float) -> list[_Cylinder]:
    """``bar`` shortened by ``start`` at its start and ``end`` at its end (m); nothing if too short."""
    length = bar.length - start - end
    if length <= _SHORTEST_BAR:
        return []
    u = np.array(bar.axis)
    centre = np.array(bar.centre) + u * (start - end) / 2
    return [_Cylinder(bar.radius, length, _tuple(centre), bar.axis, bar.material)]


def _link_shapes(arm: Arm) -> tuple[dict[str, list[_Cylinder]], dict[str, list[_Cylinder]]]:
    """Primitive shapes of every moving or base link, in that link's frame: (visual, collision).

    The collision shapes are the visual ones with every bar cut back by :data:`_JOINT_CLEARANCE`
    where it meets a joint housing, so that the shapes of links that are not neighbours on the chain
    do not overlap where the chain folds on itself at a joint (as the forearm bar and the wrist's
    housing did): what is left collides only where the links themselves would.
    """
    rows, links = arm.dh, arm.link_names
    # the body of the robot: a column from the base frame up to the shoulder housing on axis 1
    column = rows[0].d - _HOUSING_LENGTH / 2
    shapes: dict[str, list[_Cylinder]] = {arm.base_link: []}
    if column > 0:
        shapes[arm.base_link].append(
            _Cylinder(_PEDESTAL_RADIUS, column, (0.0, 0.0, column / 2), _Z, "yumi_grey")
        )
    # the column's top is _HOUSING_LENGTH / 2 below the shoulder; its collision shape stops short of it
    collision = {
        arm.base_link: [
            cut
            for shape in shapes[arm.base_link]
            for cut in _trimmed(shape, 0.0, _JOINT_CLEARANCE - _HOUSING_LENGTH / 2)
        ]
    }
    for i, row in enumerate(rows):
        name = links[i]
        if i == len(rows) - 1:
            # link_7's frame is at the flange; draw the flange plate just behind it.
            plate = _Cylinder(
                _FLANGE_RADIUS,
                _FLANGE_THICKNESS,
                (0.0, 0.0, -_FLANGE_THICKNESS / 2),
                _Z,
                "flange_yellow",
            )
            shapes[name] = [plate]
            collision[name] = [plate]
            continue
        parts = [_Cylinder(_HOUSING_RADIUS, _HOUSING_LENGTH, (0.0, 0.0, 0.0), _Z, "joint_dark")]
        cut: list[_Cylinder] = []  # no housing: see _JOINT_CLEARANCE
        corner = np.array([row.a, 0.0, 0.0])
        next_d = rows[i + 1].d
        has_offset, has_reach = abs(row.a) > _SHORTEST_BAR, abs(next_d) > _SHORTEST_BAR
        if has_offset:
            bar = _bar(np.zeros(3), corner)
            parts.append(bar)
            # its end meets the next joint's housing when no bar continues from the corner
            cut += _trimmed(bar, _JOINT_CLEARANCE, 0.0 if has_reach else _JOINT_CLEARANCE)
        if has_reach:
            ca, sa = exact_cos_sin(row.alpha)
            bar = _bar(corner, next_d * np.array([0.0, -sa, ca]))
            parts.append(bar)
            # from the corner, the joint is |a| away already
            cut += _trimmed(bar, max(0.0, _JOINT_CLEARANCE - abs(row.a)), _JOINT_CLEARANCE)
        shapes[name] = parts
        collision[name] = cut
    return shapes, collision


def _fmt(x: float, digits: int | None = None) -> str:
    """Shortest round-trip repr (or ``digits`` significant digits); no ``-0``."""
    x = float(x)
    if x == 0.0:
        return "0"
    return repr(x) if digits is None else f"{x:.{digits}g}"


def _vec(values, digits: int | None = None) -> str:
    return " ".join(_fmt(v, digits) for v in values)


def _rpy(rotation: np.ndarray) -> tuple[float, float, float]:
    """URDF rpy (R = Rz(y) Ry(p) Rx(r)) of a rotation matrix."""
    r, p, y = pin.rpy.matrixToRpy(rotation)
    return (float(r), float(p), float(y))


def _origin(parent: ET.Element, xyz, rpy=(0.0, 0.0, 0.0), digits=None) -> None:
    ET.SubElement(parent, "origin", xyz=_vec(xyz, digits), rpy=_vec(rpy, digits))


def _placement(parent: ET.Element, pose: np.ndarray) -> None:
    _origin(parent, pose[:3, 3], _rpy(pose[:3, :3]))


def _add_link(
    robot: ET.Element, name: str, shapes: list[_Cylinder], collision: list[_Cylinder] | None = None
) -> None:
    link = ET.SubElement(robot, "link", name=name)
    collision = shapes if collision is None else collision
    if not shapes:
        return
    masses = np.array([s.mass() for s in shapes])
    centres = np.array([s.centre for s in shapes])
    mass = float(masses.sum())
    com = masses @ centres / mass
    inertia = np.zeros((3, 3))
    for s, m, c in zip(shapes, masses, centres, strict=True):
        r = c - com
        inertia += s.inertia() + m * (r @ r * np.eye(3) - np.outer(r, r))
    inertial = ET.SubElement(link, "inertial")
    _origin(inertial, com, digits=10)
    ET.SubElement(inertial, "mass", value=_fmt(mass, 10))
    entries = {"ixx": (0, 0), "ixy": (0, 1), "ixz": (0, 2), "iyy": (1, 1), "iyz": (1, 2), "izz": (2, 2)}
    ET.SubElement(inertial, "inertia", {key: _fmt(inertia[ij], 10) for key, ij in entries.items()})
    for tag, drawn in (("visual", shapes), ("collision", collision)):
        for k, s in enumerate(drawn):
            el = ET.SubElement(link, tag, name=f"{name}_{tag}_{k}")
            _origin(el, s.centre, s.rpy())
            geometry = ET.SubElement(el, "geometry")
            ET.SubElement(geometry, "cylinder", radius=_fmt(s.radius, 10), length=_fmt(s.length, 10))
            if tag == "visual":
                ET.SubElement(el, "material", name=s.material)


def _joint(robot: ET.Element, name: str, kind: str, parent: str, child: str, pose: np.ndarray) -> ET.Element:
    joint = ET.SubElement(robot, "joint", name=name, type=kind)
    _placement(joint, pose)
    ET.SubElement(joint, "parent", link=parent)
    ET.SubElement(joint, "child", link=child)
    return joint


def urdf_string(arm: Arm | str | None = None) -> str:
    """The URDF of ``arm`` (default: YuMi) as a string; for YuMi exactly the content of
    ``urdf/yumi_single_arm.urdf``."""
    arm = resolve(arm)
    robot = ET.Element("robot", name=arm.urdf_name or arm.name)
    robot.append(ET.Comment(arm.urdf_comment))
    # MuJoCo's URDF compiler: keep the fixed frames (tool0, wcp) as bodies and the visual shapes
    # (they do not collide there: MuJoCo gives visual shapes no contacts). Other URDF readers ignore it.
    mujoco = ET.SubElement(robot, "mujoco")
    ET.SubElement(mujoco, "compiler", fusestatic="false", discardvisual="false")
    for name, rgba in _MATERIALS.items():
        material = ET.SubElement(robot, "material", name=name)
        ET.SubElement(material, "color", rgba=_vec(rgba))

    shapes, collision = _link_shapes(arm)
    links = arm.link_names
    _add_link(robot, arm.base_link, shapes[arm.base_link], collision[arm.base_link])
    parents = [arm.base_link, *links[:-1]]
    origins = list(arm.joint_origins)
    # The WCP frame sits on the chain, between link_k and joint k+1, not as a leaf: tools that take
    # the leaf links for end effectors (roboticstoolbox) then find only tool0.
    on_chain = arm.wcp is not None and arm.wcp < arm.nq
    if on_chain:
        parents[arm.wcp] = "wcp"
        origins[arm.wcp] = dh_head(arm.dh[arm.wcp])
    for i, (joint, parent, child) in enumerate(zip(arm.joints, parents, links, strict=True)):
        _add_link(robot, child, shapes[child], collision[child])
        el = _joint(robot, joint.name, "revolute", parent, child, origins[i])
        ET.SubElement(el, "axis", xyz="0 0 1")
        ET.SubElement(
            el,
            "limit",
            lower=_fmt(joint.lower),
            upper=_fmt(joint.upper),
            velocity=_fmt(joint.velocity),
            effort=_fmt(arm.effort),
        )
        if on_chain and child == links[arm.wcp - 1]:
            _add_link(robot, "wcp", [])
            _joint(robot, "wcp_fixed", "fixed", child, "wcp", dh_tail(arm.dh[arm.wcp - 1]))

    if arm.wcp is not None and not on_chain:
        _add_link(robot, "wcp", [])
        _joint(robot, "wcp_fixed", "fixed", links[-1], "wcp", dh_tail(arm.dh[-1]))
    _add_link(robot, arm.tool_link, [])
    _joint(robot, f"{arm.tool_link}_fixed", "fixed", links[-1], arm.tool_link, dh_tail(arm.dh[-1]))

    ET.indent(robot, space="  ")
    return '<?xml version="1.0"?>\n' + ET.tostring(robot, encoding="unicode") + "\n"


def write_urdf(path: str | Path, arm: Arm | str | None = None) -> Path:
    """Write :func:`urdf_string` of ``arm`` to ``path`` (parent folders are created); return the path.
    ``ValueError`` naming the problem for a path that cannot be written
    (:func:`yumi_pin.files.output_file`)."""
    output_file(path, "URDF", parents=True)  # before the text is made
    return write_text(path, urdf_string(arm), "URDF", parents=True)

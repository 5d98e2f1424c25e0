"""Arm.from_urdf: arms imported from URDF files (example-robot-data's, the repository's own, written
here) match Pinocchio's model of the same file; and every bad file or chain is a clear ValueError."""

from __future__ import annotations

import math
import pickle
import tempfile
import xml.etree.ElementTree as ET
from pathlib import Path

import numpy as np
import pinocchio as pin
import pytest
from hypothesis import HealthCheck, assume, given, settings
from hypothesis import strategies as st

import yumi_pin.arms
from yumi_pin import YUMI, Arm
from yumi_pin.arms import URDFImportError
from yumi_pin.kinematics.model import arm_model

REPO = Path(__file__).resolve().parents[2]
YUMI_URDF = REPO / "urdf" / "yumi_single_arm.urdf"
IIWA_URDF = REPO / "urdf" / "iiwa14.urdf"


# ---- helpers: the reference is Pinocchio's own model of the file ---------------------------------


def reference(model: pin.Model, joints, base: str, tip: str):
    """``pose(q)``: tip link in base link by Pinocchio's model of the source file, the chain's
    ``joints`` at q (continuous ones as (cos, sin)), every other joint at neutral; and ``jac(q)``:
    the 6 x n Jacobian of the tip, LOCAL, of the chain's joints."""
    data = model.createData()
    ids = [model.getJointId(name) for name in joints]
    fb, ft = model.getFrameId(base, pin.FrameType.BODY), model.getFrameId(tip, pin.FrameType.BODY)

    def config(q):
        c = pin.neutral(model)
        for jid, v in zip(ids, q, strict=True):
            k = model.joints[jid].idx_q
            if model.joints[jid].nq == 2:
                c[k : k + 2] = math.cos(v), math.sin(v)
            else:
                c[k] = v
        return c

    def pose(q):
        pin.framesForwardKinematics(model, data, config(q))
        return data.oMf[fb].actInv(data.oMf[ft]).homogeneous

    def jac(q):
        j = np.reshape(pin.computeFrameJacobian(model, data, config(q), ft, pin.LOCAL), (6, model.nv))
        return j[:, [model.joints[i].idx_v for i in ids]]

    return pose, jac


def own_model_pose_and_jacobian(arm: Arm, q):
    """The tip pose (in the source's base link) and the tip's LOCAL Jacobian, from the package's own
    Pinocchio model of the imported arm (its generated URDF; frame ``arm.tool_link`` is F_n)."""
    model = arm_model(arm)
    data = model.createData()
    frame = model.getFrameId(arm.tool_link)
    jac = np.reshape(
        pin.computeFrameJacobian(model, data, np.asarray(q, dtype=float), frame, pin.LOCAL), (6, -1)
    )
    pin.framesForwardKinematics(model, data, np.asarray(q, dtype=float))
    base = np.eye(4) if arm.urdf_base_pose is None else np.array(arm.urdf_base_pose)
    tip = np.eye(4) if arm.urdf_tip_pose is None else np.array(arm.urdf_tip_pose)
    return base @ data.oMf[frame].homogeneous @ tip, pin.SE3(tip).inverse().action @ jac


def draw(rng, arm: Arm, n: int) -> np.ndarray:
    return rng.uniform(arm.lower, arm.upper, size=(n, arm.nq))


def check_against(arm: Arm, source: pin.Model, base: str, tip: str, rng, n: int = 100) -> None:
    pose, jac = reference(source, arm.joint_names, base, tip)
    worst = worst_own = worst_sv = 0.0
    for q in draw(rng, arm, n):
        expected = pose(q)
        worst = max(worst, np.abs(arm.urdf_tip_in_base(q) - expected).max())
        own, own_jac = own_model_pose_and_jacobian(arm, q)
        worst_own = max(worst_own, np.abs(own - expected).max())
        ref_jac = jac(q)
        sv_own, sv_ref = (np.linalg.svd(j, compute_uv=False) for j in (own_jac, ref_jac))
        worst_sv = max(worst_sv, np.abs(sv_own - sv_ref).max(), np.abs(own_jac - ref_jac).max())
    assert worst < 1e-12, f"urdf_tip_in_base off by {worst:.3g}"
    assert worst_own < 1e-12, f"arm_model off by {worst_own:.3g}"
    assert worst_sv < 1e-10, f"singular values off by {worst_sv:.3g}"


def root_link(path: Path) -> str:
    root = ET.parse(path).getroot()
    children = {el.find("child").get("link") for el in root.findall("joint")}
    return next(el.get("name") for el in root.findall("link") if el.get("name") not in children)


def urdf_limits(path: Path, names) -> list[tuple[float, float, float]]:
    """(lower, upper, velocity) of the named joints, read from the file's XML."""
    joints = {el.get("name"): el for el in ET.parse(path).getroot().findall("joint")}
    out = []
    for name in names:
        lim = joints[name].find("limit")
        out.append((float(lim.get("lower")), float(lim.get("upper")), float(lim.get("velocity"))))
    return out


# ---- example-robot-data ---------------------------------------------------------------------------


@pytest.fixture(scope="module")
def erd():
    return pytest.importorskip("example_robot_data")


def erd_robot(erd, name: str):
    """example-robot-data's robot ``name`` (its own Pinocchio model) and the path of its URDF."""
    try:
        robot = erd.load(name)
    except (OSError, ValueError) as exc:
        pytest.skip(f"example-robot-data has no usable {name!r}: {exc}")
    path = Path(robot.urdf)
    if not path.is_file():
        pytest.skip(f"example-robot-data's {name!r} URDF is missing: {path}")
    return robot, path


@pytest.fixture(scope="module")
def panda(erd):
    return erd_robot(erd, "panda")


def test_panda_to_link8(panda, rng):
    robot, path = panda
    arm = Arm.from_urdf(path, base="panda_link0", tip="panda_link8")
    assert arm.nq == 7
    assert arm.joint_names == tuple(f"panda_joint{i}" for i in range(1, 8))
    assert [(j.lower, j.upper, j.velocity) for j in arm.joints] == urdf_limits(path, arm.joint_names)
    assert [j.vendor_axis for j in arm.joints] == list(range(1, 8))
    # panda_link0's z axis is joint 1's and panda_link8's z lies on joint 7's: both frames are DH frames
    assert arm.urdf_base_pose is None and arm.urdf_tip_pose is None
    assert (arm.base_link, arm.tool_link) == ("panda_link0", "panda_link8")
    assert arm.name == "panda" and arm.title == "panda (panda_link0 to panda_link8, from panda.urdf)"
    assert arm.urdf_file is None and arm.cases is None and arm.wcp is None and arm.arm_angle is None
    # clean numbers: the panda's DH table, signed as the URDF's axes
    assert [(r.d, r.a) for r in arm.dh] == [
        (0.333, 0.0),
        (0.0, 0.0),
        (0.316, 0.0825),
        (0.0, 0.0825),
        (0.384, 0.0),
        (0.0, 0.088),
        (0.107, 0.0),
    ]
    assert all(r.alpha in (0.0, math.pi / 2, -math.pi / 2, math.pi) for r in arm.dh)
    # against example-robot-data's own model (fingers at neutral): pose, own model, Jacobian
    check_against(arm, robot.model, "panda_link0", "panda_link8", rng)
    _, jac = reference(robot.model, arm.joint_names, "panda_link0", "panda_link8")
    q = draw(rng, arm, 1)[0]
    assert np.linalg.matrix_rank(own_model_pose_and_jacobian(arm, q)[1]) == 6 == np.linalg.matrix_rank(jac(q))
    data = robot.model.createData()
    full = pin.neutral(robot.model)
    full[:7] = q
    pin.framesForwardKinematics(robot.model, data, full)
    link8 = data.oMf[robot.model.getFrameId("panda_link8")].homogeneous  # panda_link0 is the world
    assert np.abs(arm.urdf_tip_in_base(q) - link8).max() < 1e-12


def test_panda_default_tip_is_the_tcp(panda, rng):
    robot, path = panda
    arm = Arm.from_urdf(path)  # root panda_link0; the fingers are prismatic; link8 -> hand -> hand_tcp fixed
    assert (arm.base_link, arm.tool_link) == ("panda_link0", "panda_hand_tcp")
    assert arm.nq == 7 and arm.urdf_tip_pose is None
    assert math.isclose(arm.dh[-1].theta_offset, -math.pi / 4, abs_tol=1e-15)  # the hand's -45 deg
    assert math.isclose(arm.dh[-1].d, 0.107 + 0.1034, abs_tol=1e-15)
    check_against(arm, robot.model, "panda_link0", "panda_hand_tcp", rng, n=30)


#: example-robot-data's 7-DOF arms: (robot, base, tip, what tip=None should pick or None to skip that)
SEVEN_DOF = [
    ("xarm7", None, None, "link_eef"),
    ("baxter", "base", "left_gripper", None),
    ("baxter", "base", "right_gripper", None),
    ("talos", "torso_2_link", "gripper_left_base_link", None),
    ("tiago", "torso_lift_link", "arm_tool_link", None),
    ("tiago_pro", "torso_lift_link", "arm_left_tool_link", None),
]


@pytest.mark.parametrize(("robot_name", "base", "tip", "default_tip"), SEVEN_DOF, ids=lambda v: str(v))
def test_other_seven_dof_arms(erd, robot_name, base, tip, default_tip, rng):
    robot, path = erd_robot(erd, robot_name)
    arm = Arm.from_urdf(path, base=base, tip=tip)
    assert arm.nq == 7
    assert [(j.lower, j.upper) for j in arm.joints] == [lim[:2] for lim in urdf_limits(path, arm.joint_names)]
    base_link = base or root_link(path)
    check_against(arm, robot.model, base_link, tip or default_tip, rng, n=40)
    if default_tip is not None:
        assert f"to {default_tip}," in arm.title


def test_baxter_default_tip_stops_where_the_hand_forks(erd):
    _, path = erd_robot(erd, "baxter")
    with pytest.raises(URDFImportError, match=r"at link 'torso' it forks into 'head', 'right_arm_mount'"):
        Arm.from_urdf(path)
    # from the arm mount: seven joints to left_wrist; its fixed links (camera, gripper, ...) fork
    arm = Arm.from_urdf(path, base="left_arm_mount")
    assert arm.nq == 7 and "left_arm_mount to left_wrist" in arm.title


def test_kinova_continuous_joints(erd, rng):
    robot, path = erd_robot(erd, "kinova")  # 6 joints, three of them continuous
    arm = Arm.from_urdf(path)
    kinds = {el.get("name"): el.get("type") for el in ET.parse(path).getroot().findall("joint")}
    continuous = [kinds[n] == "continuous" for n in arm.joint_names]
    assert arm.nq == 6 and sum(continuous) == 3
    for j, c in zip(arm.joints, continuous, strict=True):
        assert (j.lower, j.upper) == (-2 * math.pi, 2 * math.pi) if c else j.upper < 2 * math.pi
    assert "(base to j2s6s200_link_6," in arm.title  # link_6's fixed children (fingers, tool) fork
    assert arm.urdf_base_pose is not None and arm.base_link == "base_link"  # axis 1 is -z of base
    check_against(arm, robot.model, "base", "j2s6s200_link_6", rng, n=40)


# ---- the repository's own URDFs -------------------------------------------------------------------


def test_yumi_generated_urdf_round_trip(rng):
    arm = Arm.from_urdf(YUMI_URDF)
    assert (arm.base_link, arm.tool_link) == ("base_link", "tool0")  # tool0 is F7, base_link F0
    assert arm.urdf_base_pose is None and arm.urdf_tip_pose is None
    assert arm.joint_names == YUMI.joint_names
    assert np.array_equal(arm.lower, YUMI.lower) and np.array_equal(arm.upper, YUMI.upper)
    assert np.array_equal(arm.velocity, YUMI.velocity)
    worst = max(np.abs(arm.dh_frames(q)[-1] - YUMI.dh_frames(q)[-1]).max() for q in draw(rng, YUMI, 200))
    assert worst < 1e-12
    # the DH frames in between may differ by the sign choice of x_i, never the axes (z of F0..F6)
    q = draw(rng, YUMI, 1)[0]
    assert np.abs(arm.dh_frames(q)[:-1, :3, 2] - YUMI.dh_frames(q)[:-1, :3, 2]).max() < 1e-12


def test_iiwa_urdf_if_present(rng):
    if not IIWA_URDF.is_file():
        pytest.skip(f"{IIWA_URDF} does not exist yet")
    arm = Arm.from_urdf(IIWA_URDF)
    assert arm.nq == 7
    model = pin.buildModelFromUrdf(str(IIWA_URDF))
    base, tip = arm.title.split(" (")[1].split(", from")[0].split(" to ")
    check_against(arm, model, base, tip, rng, n=50)
    iiwa = getattr(yumi_pin.arms, "IIWA", None)
    if iiwa is not None and arm.urdf_base_pose is None and arm.urdf_tip_pose is None:
        q = draw(rng, iiwa, 50)
        assert max(np.abs(arm.dh_frames(x)[-1] - iiwa.dh_frames(x)[-1]).max() for x in q) < 1e-12


# ---- hand-written URDFs ---------------------------------------------------------------------------


def joint(name, parent, child, xyz="0 0 0", rpy="0 0 0", axis="0 0 1", kind="revolute", extra=""):
    limit = '<limit lower="-2.5" upper="2.0" effort="10" velocity="1.5"/>' if kind == "revolute" else ""
    ax = f'<axis xyz="{axis}"/>' if kind not in ("fixed", "floating") else ""
    return (
        f'<joint name="{name}" type="{kind}"><parent link="{parent}"/><child link="{child}"/>'
        f'<origin xyz="{xyz}" rpy="{rpy}"/>{ax}{limit}{extra}</joint>'
    )


def robot(name, joints, extra_links=()) -> str:
    links = {"base"} | set(extra_links)
    for j in joints:
        links |= set(ET.fromstring(j).find("parent").attrib.values()) | set(
            ET.fromstring(j).find("child").attrib.values()
        )
    body = "\n  ".join([*(f'<link name="{n}"/>' for n in sorted(links)), *joints])
    return f'<?xml version="1.0"?>\n<robot name="{name}">\n  {body}\n</robot>\n'


#: base not on axis 1 (offset and tilted), axes of both signs and along x, y and skew, fixed joints
#: in between, a continuous joint, and a tip turned off the last axis.
SKEWED = [
    joint("j1", "base", "l1", "0.1 -0.05 0.2", "0.3 -0.2 0.4", "0 0 -1"),
    joint("j2", "l1", "l2", "0 0.02 0.15", "1.5707963267948966 0 0", "1 0 0"),
    joint("f2", "l2", "l2b", "0.01 0 0.1", "0 0.1 0", kind="fixed"),
    joint("j3", "l2b", "l3", "0 0 0.25", "0 0 0", "0 1 0"),
    joint("j4", "l3", "l4", "0.03 0 0.2", "-0.7 0 0", "0.6 0 0.8", kind="continuous"),
    joint("j5", "l4", "l5", "0 0 0.2", "0 0 0", "0 0 -1"),
    joint("j6", "l5", "l6", "0 0 0", "0 -1.5707963267948966 0", "0 -1 0"),
    joint("j7", "l6", "l7", "0.05 0 0.1", "0 0 0", "0 0 1"),
    joint("flange", "l7", "tip", "0.02 0.01 0.08", "0.4 0.3 -0.2", kind="fixed"),
]
#: axes 2, 3 and 4 parallel (a planar elbow), axis 5 coincident with 4 but reversed, 6 meeting 5
PARALLEL = [
    joint("p1", "base", "l1", "0 0 0.3"),
    joint("p2", "l1", "l2", "0 0.1 0.05", "1.5707963267948966 0 0"),
    joint("p3", "l2", "l3", "0.4 0 0"),
    joint("p4", "l3", "l4", "0.35 0.02 -0.03"),
    joint("p5", "l4", "l5", "0 0 0.1", "3.141592653589793 0 0"),
    joint("p6", "l5", "l6", "0 0 0.07", "0 1.5707963267948966 0"),
    joint("p7", "l6", "tip", "0.1 0 0", "0 -1.5707963267948966 0"),
]


def write(tmp_path: Path, text: str, name: str = "robot.urdf") -> Path:
    path = tmp_path / name
    path.write_text(text, encoding="utf-8")
    return path


def test_skewed_base_signed_axes_and_turned_tip(tmp_path, rng):
    path = write(tmp_path, robot("skewed", SKEWED))
    arm = Arm.from_urdf(path)
    assert arm.title == "skewed (base to tip, from robot.urdf)"
    assert arm.joint_names == ("j1", "j2", "j3", "j4", "j5", "j6", "j7")
    assert arm.urdf_base_pose is not None and arm.urdf_tip_pose is not None
    assert (arm.base_link, arm.tool_link) == ("base_link", "tool0")  # they are not the file's links
    assert (arm.joints[3].lower, arm.joints[3].upper) == (-2 * math.pi, 2 * math.pi)  # continuous
    assert [(j.lower, j.upper, j.velocity) for j in arm.joints if j.name != "j4"] == [(-2.5, 2.0, 1.5)] * 6
    base_pose = np.array(arm.urdf_base_pose)
    assert np.allclose(base_pose[:3, :3] @ base_pose[:3, :3].T, np.eye(3), atol=1e-15)
    check_against(arm, pin.buildModelFromUrdf(str(path)), "base", "tip", rng)
    # continuous: beyond +-pi too
    pose, _ = reference(pin.buildModelFromUrdf(str(path)), arm.joint_names, "base", "tip")
    q = np.array([0.1, -0.2, 0.3, 5.5, -0.4, 0.5, -6.0])
    assert np.abs(arm.urdf_tip_in_base(q) - pose(q)).max() < 1e-12


def test_parallel_coincident_and_intersecting_axes(tmp_path, rng):
    path = write(tmp_path, robot("planar", PARALLEL))
    arm = Arm.from_urdf(path)
    rows = arm.dh  # rows[i] is F_(i+1) in F_i: from axis i+1 to axis i+2
    assert arm.urdf_base_pose is None and arm.urdf_tip_pose is None  # base z is axis 1; tip z is axis 7
    assert rows[0].a == 0.0 and rows[0].d == 0.35  # axes 1 and 2 meet, 0.3 + 0.05 up
    assert (rows[1].alpha, rows[1].d, rows[1].theta_offset) == (0.0, 0.0, 0.0)  # 2 -> 3 parallel
    assert rows[1].a == pytest.approx(0.4, abs=1e-15)
    assert rows[2].alpha == 0.0 and rows[2].d == 0.0  # 3 -> 4 parallel: the normal through o_2
    assert rows[2].a == pytest.approx(math.hypot(0.35, 0.02), abs=1e-15)
    assert (rows[3].alpha, rows[3].a, rows[3].d) == (math.pi, 0.0, 0.0)  # 4, 5 coincide, reversed
    assert rows[4].a == 0.0  # 5 and 6 meet
    check_against(arm, pin.buildModelFromUrdf(str(path)), "base", "tip", rng)


def test_repeatable_and_picklable(tmp_path):
    path = write(tmp_path, robot("skewed", SKEWED))
    arm = Arm.from_urdf(path)
    again = Arm.from_urdf(str(path))
    assert again == arm and hash(again) == hash(arm)
    copy = pickle.loads(pickle.dumps(arm))
    assert copy == arm and hash(copy) == hash(arm)
    assert copy.urdf_base_pose == arm.urdf_base_pose and copy.urdf_tip_pose == arm.urdf_tip_pose
    q = np.linspace(-1, 1, 7)
    assert np.array_equal(copy.urdf_tip_in_base(q), arm.urdf_tip_in_base(q))
    assert Arm.from_urdf(path, name="other").name == "other"


def test_arms_not_from_urdf_have_identity_poses(rng):
    q = draw(rng, YUMI, 1)[0]
    assert YUMI.urdf_base_pose is None and YUMI.urdf_tip_pose is None
    assert np.array_equal(YUMI.urdf_tip_in_base(q), YUMI.dh_frames(q)[-1])


# ---- errors ---------------------------------------------------------------------------------------


def test_missing_file_directory_empty_and_not_a_robot(tmp_path):
    with pytest.raises(URDFImportError, match=r"nope\.urdf: no such file"):
        Arm.from_urdf(tmp_path / "nope.urdf")
    with pytest.raises(URDFImportError, match="is a folder, not a file"):
        Arm.from_urdf(tmp_path)
    with pytest.raises(URDFImportError, match="the file is empty"):
        Arm.from_urdf(write(tmp_path, "  \n"))
    with pytest.raises(URDFImportError, match=r"root element is <sdf>, not <robot>"):
        Arm.from_urdf(write(tmp_path, '<sdf version="1.6"/>'))


def test_malformed_xml_names_the_line(tmp_path):
    lines = robot("skewed", SKEWED).splitlines()
    lines[5] = lines[5].replace("<link", "<link <", 1)  # line 6
    path = write(tmp_path, "\n".join(lines), "broken.urdf")
    with pytest.raises(URDFImportError, match=r"broken\.urdf, line 6: not well-formed XML \(") as err:
        Arm.from_urdf(path)
    assert isinstance(err.value, ValueError)


def test_pinocchio_rejects_the_file_with_urdfdoms_reason(tmp_path):
    text = robot("bad", SKEWED).replace('<limit lower="-2.5" upper="2.0" effort="10" velocity="1.5"/>', "", 1)
    with pytest.raises(
        URDFImportError, match=r"Pinocchio's URDF parser rejects .*\[j1\].*does not specify limits"
    ):
        Arm.from_urdf(write(tmp_path, text))
    two_roots = '<robot name="r"><link name="a"/><link name="b"/></robot>'
    with pytest.raises(URDFImportError, match="root"):
        Arm.from_urdf(write(tmp_path, two_roots))


def test_unknown_links_are_listed(tmp_path):
    path = write(tmp_path, robot("skewed", SKEWED))
    with pytest.raises(URDFImportError, match=r"no link 'hand' for the tip; the file's links: 'base', 'l1'"):
        Arm.from_urdf(path, tip="hand")
    with pytest.raises(URDFImportError, match=r"no link 'world' for the base; .*'tip'"):
        Arm.from_urdf(path, base="world")
    many = [joint(f"j{i}", f"k{i - 1}" if i else "base", f"k{i}") for i in range(30)]
    with pytest.raises(URDFImportError, match=r"and 11 more$"):
        Arm.from_urdf(write(tmp_path, robot("long", many), "long.urdf"), tip="nope")


def test_chain_problems(tmp_path):
    path = write(tmp_path, robot("skewed", SKEWED))
    with pytest.raises(URDFImportError, match=r"the tip 'l2' is not below the base 'l5'"):
        Arm.from_urdf(path, base="l5", tip="l2")
    with pytest.raises(URDFImportError, match="the same link 'l3'"):
        Arm.from_urdf(path, base="l3", tip="l3")
    with pytest.raises(URDFImportError, match=r"no revolute joint between 'l2' and 'l2b'"):
        Arm.from_urdf(path, base="l2", tip="l2b")
    slide = [*SKEWED[:3], joint("slide", "l2b", "l3", axis="0 0 1", kind="prismatic"), *SKEWED[4:]]
    slide[3] = slide[3].replace("</joint>", '<limit lower="0" upper="1" effort="1" velocity="1"/></joint>')
    path = write(tmp_path, robot("slide", slide), "slide.urdf")
    with pytest.raises(URDFImportError, match=r"joint 'slide' between 'base' and 'tip' is prismatic"):
        Arm.from_urdf(path)
    assert Arm.from_urdf(path, base="l3").nq == 4  # below the slide it is an arm
    free = [joint("float", "base", "b2", kind="floating"), *[j.replace('"base"', '"b2"', 1) for j in SKEWED]]
    with pytest.raises(URDFImportError, match=r"joint 'float' .* is floating"):
        Arm.from_urdf(write(tmp_path, robot("free", free), "free.urdf"))
    mimic = [*SKEWED]
    mimic[4] = mimic[4].replace("</joint>", '<mimic joint="j3" multiplier="2"/></joint>')
    with pytest.raises(URDFImportError, match=r"joint 'j4' .* mimics another joint"):
        Arm.from_urdf(write(tmp_path, robot("mimic", mimic), "mimic.urdf"))


def test_default_tip_needs_one_chain(tmp_path):
    fork = [
        joint("a1", "base", "a", "0 0.2 0"),
        joint("b1", "base", "b", "0 -0.2 0"),
        joint("fixed", "base", "c", kind="fixed"),
    ]
    path = write(tmp_path, robot("two_arms", fork))
    with pytest.raises(URDFImportError, match=r"at link 'base' it forks into 'a', 'b'\); pass tip="):
        Arm.from_urdf(path)
    assert Arm.from_urdf(path, tip="b").joint_names == ("b1",)
    # after the last revolute joint, fixed links that fork: the tip is that joint's child
    hand = [
        *PARALLEL,
        joint("cam", "tip", "camera", kind="fixed"),
        joint("tcp", "tip", "tcp_link", kind="fixed"),
    ]
    assert Arm.from_urdf(write(tmp_path, robot("hand", hand), "hand.urdf")).title.startswith(
        "hand (base to tip,"
    )
    one = [*PARALLEL, joint("tcp", "tip", "tcp_link", "0 0 0.1", kind="fixed")]
    arm = Arm.from_urdf(write(tmp_path, robot("one", one), "one.urdf"))
    assert arm.tool_link == "tcp_link" and arm.urdf_tip_pose is None


# ---- property: random chains of any geometry import exactly -----------------------------------

_ANGLE = st.one_of(
    st.sampled_from([0.0, math.pi / 2, -math.pi / 2, math.pi]),
    st.floats(0.05, 3.1).flatmap(lambda v: st.sampled_from([v, -v])),
)
_LENGTH = st.one_of(st.sampled_from([0.0, 0.1, -0.2]), st.floats(-0.5, 0.5))
_COMPONENT = st.one_of(st.just(0.0), st.floats(0.05, 1.0).flatmap(lambda v: st.sampled_from([v, -v])))
_AXIS = st.one_of(  # along x, y, z or well off them: nearly parallel axes have no exact DH form
    st.sampled_from(["0 0 1", "0 0 -1", "1 0 0", "0 -1 0"]),
    st.tuples(*[_COMPONENT] * 3).filter(any).map(lambda v: " ".join(map(repr, v))),
)


@st.composite
def chains(draw):
    joints, parent = [], "base"
    for i in range(1, draw(st.integers(1, 8)) + 1):
        if draw(st.booleans()) and i > 1:  # a fixed joint between two revolute ones
            xyz, rpy = (" ".join(repr(draw(x)) for x in [g] * 3) for g in (_LENGTH, _ANGLE))
            joints.append(joint(f"f{i}", parent, f"m{i}", xyz, rpy, kind="fixed"))
            parent = f"m{i}"
        xyz, rpy = (" ".join(repr(draw(x)) for x in [g] * 3) for g in (_LENGTH, _ANGLE))
        kind = draw(st.sampled_from(["revolute", "revolute", "continuous"]))
        joints.append(joint(f"j{i}", parent, f"l{i}", xyz, rpy, draw(_AXIS), kind=kind))
        parent = f"l{i}"
    xyz, rpy = (" ".join(repr(draw(x)) for x in [g] * 3) for g in (_LENGTH, _ANGLE))
    joints.append(joint("flange", parent, "tip", xyz, rpy, kind="fixed"))
    return robot("random", joints)


@settings(max_examples=120, deadline=None, suppress_health_check=[HealthCheck.too_slow])
@given(chains(), st.integers(0, 2**32 - 1))
def test_random_chains_match_pinocchio(text, seed):
    with tempfile.TemporaryDirectory() as folder:
        path = Path(folder) / "random.urdf"
        path.write_text(text, encoding="utf-8")
        arm = Arm.from_urdf(path)
        model = pin.buildModelFromUrdf(str(path))
    assert arm.tool_link in ("tip", "tool0")
    # nearly parallel consecutive axes put the common normal far away (DH's own ill-conditioning)
    assume(all(abs(math.sin(r.alpha)) < 1e-12 or abs(math.sin(r.alpha)) > 0.05 for r in arm.dh))
    pose, jac = reference(model, arm.joint_names, "base", "tip")
    for q in np.random.default_rng(seed).uniform(arm.lower, arm.upper, size=(5, arm.nq)):
        assert np.abs(arm.urdf_tip_in_base(q) - pose(q)).max() < 1e-12
        own, own_jac = own_model_pose_and_jacobian(arm, q)
        assert np.abs(own - pose(q)).max() < 1e-12 and np.abs(own_jac - jac(q)).max() < 1e-10
    for r in arm.dh:  # the construction: a >= 0 along the common normal, clean right angles
        assert r.a >= 0.0 and -math.pi <= r.theta_offset <= math.pi and -math.pi <= r.alpha <= math.pi


# ---- fuzz: anything in the file is an Arm or a ValueError -----------------------------------------

VALID = robot("skewed", SKEWED)


def _import(text: str):
    with tempfile.TemporaryDirectory() as folder:
        path = Path(folder) / "fuzz.urdf"
        path.write_bytes(text.encode("utf-8", errors="surrogatepass") if isinstance(text, str) else text)
        try:
            return Arm.from_urdf(path)
        except URDFImportError as exc:
            assert str(exc)
            return exc


@settings(max_examples=150, deadline=None, suppress_health_check=[HealthCheck.too_slow])
@given(st.one_of(st.text(max_size=300), st.binary(max_size=300)))
def test_fuzz_random_files(text):
    result = _import(text)
    assert isinstance(result, Arm | URDFImportError)


_NUMBERS = st.sampled_from(
    ["0", "-1", "1e308", "-1e308", "nan", "inf", "1e-300", "x", "", "0 0", "1 2 3 4", "2"]
)


@settings(max_examples=300, deadline=None, suppress_health_check=[HealthCheck.too_slow])
@given(st.data())
def test_fuzz_mutated_urdf(data):
    text = VALID
    for _ in range(data.draw(st.integers(1, 4))):
        kind = data.draw(
            st.sampled_from(["cut", "insert", "number", "number", "attribute", "duplicate", "tag"])
        )
        i = data.draw(st.integers(0, len(text)))
        if kind == "cut":
            text = text[:i] + text[i + data.draw(st.integers(1, 40)) :]
        elif kind == "insert":
            text = text[:i] + data.draw(st.text(max_size=10)) + text[i:]
        elif kind == "number":
            quotes = [k for k, c in enumerate(text) if c == '"']
            if len(quotes) >= 2:
                k = data.draw(st.integers(0, len(quotes) // 2 - 1)) * 2
                text = text[: quotes[k] + 1] + data.draw(_NUMBERS) + text[quotes[k + 1] :]
        elif kind == "attribute":
            text = text.replace(
                data.draw(st.sampled_from(['type="revolute"', '"l3"', '"base"', 'name="j5"', "rpy="])),
                data.draw(st.sampled_from(['type="prismatic"', '"l5"', '"tip"', 'name="j1"', "xyz=", ""])),
                1,
            )
        elif kind == "duplicate":
            lines = text.splitlines()
            k = data.draw(st.integers(0, len(lines) - 1))
            text = "\n".join([*lines[:k], lines[k], *lines[k:]])
        else:
            text = text.replace(
                data.draw(st.sampled_from(["<axis", "<limit", "<origin", "<parent", "<child", "</joint>"])),
                data.draw(st.sampled_from(["<mimic", "<axes", "<limit", "", "<child", "<joint>"])),
                1,
            )
    result = _import(text)
    assert isinstance(result, Arm | URDFImportError)
    if isinstance(result, Arm):  # whatever it imported is what Pinocchio makes of the file
        with tempfile.TemporaryDirectory() as folder:
            path = Path(folder) / "fuzz.urdf"
            path.write_text(text, encoding="utf-8")
            model = pin.buildModelFromUrdf(str(path))
        links = [el.get("name") for el in ET.fromstring(text.encode()) if el.tag == "link"]
        ends = [
            (b, t) for b in links for t in links if result.title.endswith(f" ({b} to {t}, from fuzz.urdf)")
        ]
        q = np.linspace(-1.0, 1.0, result.nq)
        gaps = [
            np.abs(result.urdf_tip_in_base(q) - reference(model, result.joint_names, *e)[0](q)).max()
            for e in ends
        ]
        assert min(gaps) < 1e-9

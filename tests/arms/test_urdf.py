"""The generated URDF: committed file, and the same arm in Pinocchio, yourdfpy and MuJoCo."""

from __future__ import annotations

import math
import xml.etree.ElementTree as ET
from pathlib import Path

import mujoco
import numpy as np
import pinocchio as pin
import pytest
import yourdfpy

from yumi_pin import YUMI
from yumi_pin.arms import urdf_string, write_urdf
from yumi_pin.kinematics import URDF_PATH

COMMITTED = Path(__file__).resolve().parents[2] / "urdf" / "yumi_single_arm.urdf"
DH_TABLE, JOINTS, JOINT_NAMES, LINK_NAMES = YUMI.dh, YUMI.joints, YUMI.joint_names, YUMI.link_names
BASE_LINK, TOOL_LINK, WCP_LINK = YUMI.base_link, YUMI.tool_link, YUMI.wcp_link


@pytest.fixture(scope="module")
def mj() -> tuple[mujoco.MjModel, mujoco.MjData]:
    model = mujoco.MjModel.from_xml_path(URDF_PATH)  # a str; the URDF's hints keep tool0 and wcp
    return model, mujoco.MjData(model)


@pytest.fixture(scope="module")
def ydf() -> yourdfpy.URDF:
    return yourdfpy.URDF.load(str(URDF_PATH), build_scene_graph=True, load_meshes=False)


def test_committed_file_is_what_the_generator_writes(tmp_path):
    assert COMMITTED.read_text(encoding="utf-8") == urdf_string()
    assert isinstance(URDF_PATH, str)
    assert Path(URDF_PATH).read_text(encoding="utf-8") == urdf_string()
    written = write_urdf(tmp_path / "sub" / "arm.urdf")
    assert written.read_text(encoding="utf-8") == urdf_string()


def test_structure_names_and_limits():
    root = ET.fromstring(urdf_string())
    links = [el.get("name") for el in root.iter("link")]
    assert links[0] == BASE_LINK
    assert set(links) == {BASE_LINK, *LINK_NAMES, WCP_LINK, TOOL_LINK}
    revolute = [el for el in root.iter("joint") if el.get("type") == "revolute"]
    assert [el.get("name") for el in revolute] == list(JOINT_NAMES)
    assert JOINT_NAMES[2] == "j3_abb7"  # seed joint 3 is ABB axis 7
    for el, joint in zip(revolute, JOINTS, strict=True):
        limit = el.find("limit")
        assert float(limit.get("lower")) == joint.lower
        assert float(limit.get("upper")) == joint.upper
        assert float(limit.get("velocity")) == joint.velocity
        assert float(limit.get("effort")) > 0


def test_pinocchio_loads_model_and_geometry():
    model, collision, visual = pin.buildModelsFromUrdf(str(URDF_PATH))
    assert model.nq == 7 and model.nv == 7
    assert [model.names[i] for i in range(1, model.njoints)] == list(JOINT_NAMES)
    assert visual.ngeoms > collision.ngeoms > 0  # the housings are drawn, not checked
    np.testing.assert_allclose(model.lowerPositionLimit, [j.lower for j in JOINTS])
    np.testing.assert_allclose(model.upperPositionLimit, [j.upper for j in JOINTS])
    np.testing.assert_allclose(model.velocityLimit, [j.velocity for j in JOINTS])
    for inertia in model.inertias[1:]:
        assert inertia.mass > 0
        moments = np.linalg.eigvalsh(inertia.inertia)
        assert moments.min() > 0
        # physically realisable: each principal moment at most the sum of the other two
        assert moments[2] <= moments[0] + moments[1] + 1e-15


def test_yourdfpy_validates(ydf):
    assert ydf.validate()
    assert list(ydf.actuated_joint_names) == list(JOINT_NAMES)


def test_offsets_are_drawn(ydf):
    # every non-zero common normal a_i is a bar of that length on link_i
    for row, name in zip(DH_TABLE, LINK_NAMES, strict=True):
        if row.a == 0:
            continue
        lengths = [v.geometry.cylinder.length for v in ydf.link_map[name].visuals if v.geometry.cylinder]
        assert any(math.isclose(length, abs(row.a)) for length in lengths), name


def test_mujoco_imports_it(mj):
    model, _ = mj
    assert model.njnt == 7
    assert [model.joint(i).name for i in range(model.njnt)] == list(JOINT_NAMES)
    np.testing.assert_allclose(model.jnt_range, [[j.lower, j.upper] for j in JOINTS], atol=1e-12)
    moving = [model.body(name).id for name in LINK_NAMES]
    assert np.all(model.body_mass[moving] > 0)
    # the URDF's compiler hints: tool0 and wcp stay bodies, the visual shapes have no contacts
    assert {TOOL_LINK, WCP_LINK} <= {model.body(i).name for i in range(model.nbody)}
    visual = [i for i in range(model.ngeom) if "_visual_" in model.geom(i).name]
    assert visual and not model.geom_contype[visual].any() and not model.geom_conaffinity[visual].any()


def test_the_wcp_is_on_the_chain_so_tool0_is_the_only_leaf():
    root = ET.fromstring(urdf_string())
    parents = {el.find("parent").get("link") for el in root.iter("joint")}
    leaves = [el.get("name") for el in root.iter("link") if el.get("name") not in parents]
    assert leaves == [TOOL_LINK]
    joint7 = next(el for el in root.iter("joint") if el.get("name") == JOINT_NAMES[6])
    assert joint7.find("parent").get("link") == WCP_LINK


def test_fk_is_that_of_the_urdf_with_the_wcp_as_a_leaf(random_poses):
    """Moving the WCP onto the chain changed no frame beyond the last bit: the composed placement
    of joint 7 (wcp_fixed then joint 7) rounds differently from the one origin it replaced, since
    every URDF reader turns rpy = pi/2 into cos(pi/2) = 6e-17, not 0."""
    leaf = ET.fromstring(urdf_string())
    joints = {el.get("name"): el for el in leaf.iter("joint")}
    joint7, wcp = joints[JOINT_NAMES[6]], joints["wcp_fixed"]
    joint7.find("parent").set("link", LINK_NAMES[5])  # as before 0.6: the WCP a leaf off link_6
    tail = YUMI.joint_origins[6]
    joint7.find("origin").set("xyz", " ".join(repr(float(v)) for v in tail[:3, 3]))
    joint7.find("origin").set("rpy", " ".join(repr(float(v)) for v in pin.rpy.matrixToRpy(tail[:3, :3])))
    assert wcp.find("parent").get("link") == LINK_NAMES[5]
    old = pin.buildModelFromXML(ET.tostring(leaf, encoding="unicode"))
    new = pin.buildModelFromUrdf(URDF_PATH)
    old_data, new_data = old.createData(), new.createData()
    for q in random_poses(200, full_circle=True):
        pin.framesForwardKinematics(old, old_data, q)
        pin.framesForwardKinematics(new, new_data, q)
        for name in (TOOL_LINK, WCP_LINK):
            a = old_data.oMf[old.getFrameId(name)].homogeneous
            b = new_data.oMf[new.getFrameId(name)].homogeneous
            np.testing.assert_allclose(b, a, rtol=0, atol=4.5e-16)


def _mujoco_pose(mj, q, body: str) -> np.ndarray:
    model, data = mj
    data.qpos[:] = q
    mujoco.mj_kinematics(model, data)
    bid = model.body(body).id
    pose = np.eye(4)
    pose[:3, :3] = data.xmat[bid].reshape(3, 3)
    pose[:3, 3] = data.xpos[bid]
    return pose


def test_three_tools_agree_with_the_dh_product(random_poses, mj, ydf):
    model = pin.buildModelFromUrdf(str(URDF_PATH))
    data = model.createData()
    tool = model.getFrameId(TOOL_LINK)
    wcp = model.getFrameId(WCP_LINK)
    for q in random_poses(100, full_circle=True):
        dh = YUMI.dh_frames(q)
        pin.framesForwardKinematics(model, data, q)
        np.testing.assert_allclose(data.oMf[tool].homogeneous, dh[7], rtol=0, atol=1e-12)
        np.testing.assert_allclose(data.oMf[wcp].homogeneous, dh[6], rtol=0, atol=1e-12)
        ydf.update_cfg(dict(zip(JOINT_NAMES, q, strict=True)))
        np.testing.assert_allclose(ydf.get_transform(TOOL_LINK, BASE_LINK), dh[7], rtol=0, atol=1e-12)
        np.testing.assert_allclose(ydf.get_transform(WCP_LINK, BASE_LINK), dh[6], rtol=0, atol=1e-12)
        np.testing.assert_allclose(_mujoco_pose(mj, q, TOOL_LINK), dh[7], rtol=0, atol=1e-12)
        np.testing.assert_allclose(_mujoco_pose(mj, q, WCP_LINK), dh[6], rtol=0, atol=1e-12)

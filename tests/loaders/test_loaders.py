"""The loaders: each returns the tool's own object, built from the committed URDF and SRDF; the
MuJoCo model simulates (nothing moves at rest in zero gravity); roboticstoolbox finds tool0."""

from __future__ import annotations

import subprocess
import sys

import numpy as np
import pinocchio as pin
import pytest

import yumi_pin
import yumi_pin.kinematics
import yumi_pin.loaders
from yumi_pin import IIWA, YUMI, fk
from yumi_pin.kinematics.collision import self_collision
from yumi_pin.kinematics.srdf import srdf_string
from yumi_pin.loaders import BACKENDS, load_robot

ARMS = [YUMI, IIWA]


@pytest.mark.parametrize("arm", ARMS, ids=lambda a: a.name)
def test_pinocchio_robot_wrapper(arm, random_poses):
    robot = load_robot("pinocchio", arm)
    assert isinstance(robot, pin.RobotWrapper)
    np.testing.assert_array_equal(robot.q0, arm.reference_posture)
    np.testing.assert_array_equal(robot.model.referenceConfigurations["reference"], arm.reference_posture)
    for q in random_poses(20):
        robot.framesForwardKinematics(q)
        tool = robot.data.oMf[robot.model.getFrameId(arm.tool_link)].homogeneous
        np.testing.assert_allclose(tool, fk(q, arm=arm), rtol=0, atol=1e-12)
    # the collision model checks exactly the pairs self_collision checks
    data = robot.collision_model.createData()
    for q in np.random.default_rng(3).uniform(arm.lower, arm.upper, (500, arm.nq)):
        hit = pin.computeCollisions(robot.model, robot.data, robot.collision_model, data, q, False)
        assert hit == bool(self_collision(q, arm=arm))


@pytest.fixture(scope="module")
def mujoco():
    return pytest.importorskip("mujoco")


@pytest.mark.parametrize("arm", ARMS, ids=lambda a: a.name)
def test_mujoco_model_has_tool0_wcp_and_the_keyframe(mujoco, arm, random_poses):
    model = load_robot("mujoco", arm)
    assert isinstance(model, mujoco.MjModel)
    names = {model.body(i).name for i in range(model.nbody)}
    assert {arm.tool_link, "wcp", *arm.link_names} <= names
    np.testing.assert_allclose(model.key("reference").qpos, arm.reference_posture)
    data = mujoco.MjData(model)
    for q in (
        random_poses(20) if arm is YUMI else np.random.default_rng(2).uniform(arm.lower, arm.upper, (20, 7))
    ):
        data.qpos[:] = q
        mujoco.mj_kinematics(model, data)
        body = model.body(arm.tool_link).id
        np.testing.assert_allclose(data.xpos[body], fk(q, arm=arm)[:3, 3], rtol=0, atol=1e-12)


@pytest.mark.parametrize("source", ["load_robot", "urdf"])
@pytest.mark.parametrize("arm", ARMS, ids=lambda a: a.name)
def test_mujoco_holds_still_at_rest_in_zero_gravity(mujoco, arm, source):
    """From rest, in zero gravity, one simulated second at five random collision-free poses within
    the limits moves no joint by more than 1e-6 rad (contacts between overlapping shapes would):
    the loader's model, and the URDF file as MuJoCo reads it by itself."""
    from yumi_pin.kinematics.model import urdf_path

    if source == "urdf":
        model = mujoco.MjModel.from_xml_path(str(urdf_path(arm)))
    else:
        model = load_robot("mujoco", arm)
    model.opt.gravity[:] = 0.0
    rng = np.random.default_rng(2026)
    poses = [q for q in rng.uniform(arm.lower, arm.upper, (50, arm.nq)) if not self_collision(q, arm=arm)][:5]
    assert len(poses) == 5
    steps = round(1.0 / model.opt.timestep)
    for q in poses:
        data = mujoco.MjData(model)
        data.qpos[:] = q
        for _ in range(steps):
            mujoco.mj_step(model, data)
        assert np.abs(data.qpos - q).max() <= 1e-6, np.degrees(q).round(1)


def test_mujoco_excludes_the_srdf_pairs(mujoco):
    from yumi_pin.kinematics.srdf import read_disabled_pairs

    model = load_robot("mujoco")
    excluded = {
        frozenset((model.body(b1).name, model.body(b2).name))
        for b1, b2 in (divmod(int(s), 1 << 16) for s in model.exclude_signature)
    }
    assert excluded == {frozenset((d.link1, d.link2)) for d in read_disabled_pairs()}


def test_yourdfpy_urdf(random_poses):
    yourdfpy = pytest.importorskip("yourdfpy")
    robot = load_robot("yourdfpy")
    assert isinstance(robot, yourdfpy.URDF)
    for q in random_poses(20):
        robot.update_cfg(dict(zip(YUMI.joint_names, q, strict=True)))
        np.testing.assert_allclose(robot.get_transform("tool0", "base_link"), fk(q), rtol=0, atol=1e-12)


def test_an_arm_the_package_ships_no_file_for():
    variant = yumi_pin.arms.yumi.variant(a=0, b=0, c=0)
    robot = load_robot("pinocchio", variant)
    np.testing.assert_array_equal(robot.q0, variant.reference_posture)
    q = np.array(variant.reference_posture)
    robot.framesForwardKinematics(q)
    np.testing.assert_allclose(
        robot.data.oMf[robot.model.getFrameId("tool0")].homogeneous, fk(q, arm=variant), atol=1e-12
    )


def test_roboticstoolbox_finds_tool0(random_poses):
    """roboticstoolbox takes the leaf links for end effectors: with the WCP on the chain, the only
    one is tool0, and ``fkine`` is yumi-pin's ``fk``."""
    rtb = pytest.importorskip("roboticstoolbox")
    import warnings

    with warnings.catch_warnings():
        warnings.simplefilter("ignore", DeprecationWarning)  # Robot.URDF's own deprecation note
        robot = rtb.Robot.URDF(yumi_pin.kinematics.URDF_PATH)
    assert [link.name for link in robot.ee_links] == ["tool0"]
    for q in random_poses(20):
        np.testing.assert_allclose(robot.fkine(q).A, fk(q), rtol=0, atol=1e-12)


def test_unknown_backend():
    with pytest.raises(ValueError, match="unknown backend 'gazebo'; the backends are pinocchio, mujoco"):
        load_robot("gazebo")
    with pytest.raises(ValueError, match="unknown backend"):
        load_robot(None)  # type: ignore[arg-type]


@pytest.mark.parametrize("backend", [b for b, spec in BACKENDS.items() if spec.extra])
def test_a_missing_tool_names_its_extra(backend):
    """Run where the tool cannot be imported (its module blocked in sys.modules): one line naming
    the extra, from the API and from the CLI."""
    extra = BACKENDS[backend].extra
    code = (
        f"import sys; sys.modules[{backend!r}] = None\n"
        "import yumi_pin.loaders\n"
        "try:\n"
        f"    yumi_pin.loaders.load_robot({backend!r})\n"
        "except ImportError as exc:\n"
        "    print(type(exc).__name__, exc)\n"
    )
    out = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, check=True).stdout
    assert out.startswith("MissingExtraError ") and out.count("\n") == 1
    assert out.endswith(f"needs {backend}, not installed here: pip install 'yumi-pin[{extra}]'\n")


def test_the_mjcf_command_names_the_missing_extra():
    code = (
        "import sys; sys.modules['mujoco'] = None\nfrom yumi_pin.cli import main\nsys.exit(main(['mjcf']))\n"
    )
    run = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True)
    assert run.returncode == 2 and run.stdout == ""
    assert run.stderr.count("\n") == 1 and "pip install 'yumi-pin[mujoco]'" in run.stderr


def test_import_yumi_pin_loads_no_optional_tool():
    code = (
        "import sys, yumi_pin, yumi_pin.loaders, yumi_pin.cli\n"
        "heavy = ('meshcat', 'PIL', 'yourdfpy', 'trimesh', 'mujoco', 'matplotlib', 'roboticstoolbox')\n"
        "print(sorted(m for m in sys.modules if m.split('.')[0] in heavy))\n"
    )
    out = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, check=True).stdout
    assert out == "[]\n"


def test_the_readme_section_runs(tmp_path, monkeypatch):
    """The README's "Use it from ..." section: its Python block runs (tests/test_docs.py runs every
    README block; this one needs each tool) and its commands exit 0 and write what they say."""
    import re
    from pathlib import Path

    from yumi_pin.cli import main

    readme = (Path(__file__).resolve().parents[2] / "README.md").read_text(encoding="utf-8")
    section = readme.split("## Use it from Pinocchio, MuJoCo, yourdfpy or roboticstoolbox", 1)[1]
    section = section.split("\n## ", 1)[0]
    monkeypatch.chdir(tmp_path)
    (python,) = re.findall(r"```python\n(.*?)\n```", section, flags=re.DOTALL)
    exec(compile(python, "README.md", "exec"), {})
    (bash,) = re.findall(r"```bash\n(.*?)\n```", section, flags=re.DOTALL)
    for line in bash.splitlines():
        argv = line.split("#", 1)[0].split()
        assert argv[0] == "yumi-pin"
        assert main(argv[1:]) == 0, line
        out = tmp_path / argv[argv.index("-o") + 1]
        assert out.stat().st_size > 0
    assert "<mujoco" in (tmp_path / "yumi.xml").read_text(encoding="utf-8")
    assert (tmp_path / "iiwa14.srdf").read_text(encoding="utf-8") == srdf_string(IIWA)

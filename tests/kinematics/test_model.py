"""The Pinocchio model: forward kinematics, DH frames, Jacobians, input checking, RobotStudio."""

from __future__ import annotations

import numpy as np
import pinocchio as pin
import pytest

from yumi_pin import YUMI, fk, jacobian, within_limits
from yumi_pin.geometry import matrix_to_rpy
from yumi_pin.kinematics import (
    as_joint_vector,
    build_model,
    frame_placement,
    frames,
    joint_placements,
    load_models,
    urdf_path,
)


def test_build_model_has_dh_frames():
    model = build_model(urdf=urdf_path())  # the committed file: the same model as the generated URDF
    assert model.nq == 7
    for name in (*YUMI.dh_frame_names, "base_link", "tool0", "wcp"):
        assert model.existFrame(name)
    assert build_model() is not model  # a fresh model every call
    assert [f.name for f in build_model().frames] == [f.name for f in model.frames]
    model, collision, visual = load_models()
    assert visual.ngeoms > collision.ngeoms > 0  # the housings are drawn, not checked


def test_fk_and_frames_equal_the_dh_product(random_poses):
    for q in random_poses(200, full_circle=True):
        dh = YUMI.dh_frames(q)
        np.testing.assert_allclose(fk(q), dh[7], rtol=0, atol=1e-12)
        np.testing.assert_allclose(frames(q), dh, rtol=0, atol=1e-12)
        np.testing.assert_allclose(frame_placement(q, "wcp")[:3, 3], dh[6][:3, 3], rtol=0, atol=1e-12)


def test_joint_placements_lie_on_the_dh_axes(random_poses):
    q = random_poses(1)[0]
    dh = YUMI.dh_frames(q)
    for i, pose in enumerate(joint_placements(q)):
        # joint frame i: z along z_{i-1}, origin = F_{i-1} moved by d_i along it
        np.testing.assert_allclose(pose[:3, 2], dh[i][:3, 2], atol=1e-14)
        offset = pose[:3, 3] - dh[i][:3, 3]
        np.testing.assert_allclose(offset, YUMI.dh[i].d * dh[i][:3, 2], atol=1e-14)


def _twist(before: np.ndarray, after: np.ndarray) -> np.ndarray:
    """[v; w] of the screw motion taking ``before`` to ``after`` (spatial, base origin)."""
    return pin.log6(pin.SE3(after) * pin.SE3(before).inverse()).vector


def test_jacobian_columns_are_the_screw_motions_of_fk(random_poses):
    # Moving one joint is a rotation about a fixed line, so log(T(q + h e_i) T(q)^-1) / h is that
    # joint's twist exactly, for any h: an independent check of the Jacobian's meaning.
    h = 0.4
    for q in random_poses(20, full_circle=True):
        j = jacobian(q)
        for i in range(7):
            dq = np.zeros(7)
            dq[i] = h
            np.testing.assert_allclose(j[:, i], _twist(fk(q), fk(q + dq)) / h, rtol=0, atol=1e-12)


def test_jacobian_in_other_frames(random_poses):
    model = build_model()
    data = model.createData()
    tool = model.getFrameId("tool0")
    for q in random_poses(20, full_circle=True):
        pin.computeJointJacobians(model, data, q)
        pin.updateFramePlacements(model, data)
        local = pin.getFrameJacobian(model, data, tool, pin.ReferenceFrame.LOCAL)
        aligned = pin.getFrameJacobian(model, data, tool, pin.ReferenceFrame.LOCAL_WORLD_ALIGNED)
        np.testing.assert_allclose(jacobian(q, "tool0"), local, atol=1e-12)
        np.testing.assert_allclose(jacobian(q, "F7"), local, atol=1e-12)
        np.testing.assert_allclose(jacobian(q, "base", point="tool0"), aligned, atol=1e-12)
        f4 = pin.SE3(frames(q)[4])
        np.testing.assert_allclose(jacobian(q, "F4"), f4.inverse().toActionMatrix() @ jacobian(q), atol=1e-12)
        swapped = jacobian(q, "F4", angular_first=True)
        np.testing.assert_array_equal(swapped, np.vstack([jacobian(q, "F4")[3:], jacobian(q, "F4")[:3]]))


def test_unknown_frame_is_a_clear_error():
    with pytest.raises(ValueError, match=r"unknown frame 'F9'.*known frames: base, tool0"):
        jacobian(np.zeros(7), "F9")


@pytest.mark.parametrize(
    ("bad", "message"),
    [
        ([0.0] * 6, "7 joint values .* got 6 values"),
        ([0.0] * 8, "got 8 values"),
        (np.zeros((7, 1)), r"shape \(7, 1\)"),
        ("abcdefg", "7 numbers"),
        ([0, 0, "x", 0, 0, 0, 0], "7 numbers"),
        ([0, 0, 0, np.nan, 0, 0, 0], "finite numbers, got q4=nan"),
        ([0, np.inf, 0, 0, 0, 0, -np.inf], "q2=inf, q7=-inf"),
        (None, "got None"),
    ],
)
def test_bad_poses_raise_value_error(bad, message):
    with pytest.raises(ValueError, match=message):
        as_joint_vector(bad)
    with pytest.raises(ValueError):
        fk(bad)
    with pytest.raises(ValueError):
        jacobian(bad)


def test_within_limits():
    assert within_limits(np.zeros(7))
    assert within_limits(YUMI.lower) and within_limits(YUMI.upper)
    for i in range(7):
        q = np.zeros(7)
        q[i] = YUMI.upper[i] + 1e-6
        assert not within_limits(q)
        assert within_limits(q, tol=1e-5)
        q[i] = YUMI.lower[i] - 1e-6
        assert not within_limits(q)
    # out-of-limit poses are still valid mathematics
    assert fk(YUMI.upper + 1.0).shape == (4, 4)


def test_robotstudio_tool0_positions_and_rpy(robotstudio):
    # RobotStudio prints 0.01 mm and 0.01 deg: the model must reproduce the printed digits
    # (within half a unit of the last one).
    for row in robotstudio:
        q = np.radians([row[f"q{i}"] for i in range(1, 8)])
        pose = fk(q)
        np.testing.assert_allclose(pose[:3, 3] * 1000, [row["x_mm"], row["y_mm"], row["z_mm"]], atol=0.005)
        rpy = np.degrees(matrix_to_rpy(pose[:3, :3]))
        printed = np.array([row["roll_deg"], row["pitch_deg"], row["yaw_deg"]])
        wrapped = (rpy - printed + 180) % 360 - 180
        np.testing.assert_allclose(wrapped, 0, atol=0.005)
        # the printed RPY is the same rotation (the rotation angle between them is tiny)
        printed_rot = pin.rpy.rpyToMatrix(*np.radians(printed))
        angle = np.degrees(np.linalg.norm(pin.log3(printed_rot.T @ pose[:3, :3])))
        assert angle < 0.01


def test_results_do_not_alias_the_shared_model_data():
    zero = fk(np.zeros(7))
    j_zero = jacobian(np.zeros(7))
    j_zero[:3] /= 2.0  # callers may scale rows in place
    fk(np.ones(7))
    jacobian(np.ones(7))
    np.testing.assert_allclose(zero[:3, 3] * 1000, [341.5, 0, 598], atol=1e-9)
    np.testing.assert_allclose(jacobian(np.zeros(7))[:3], 2.0 * j_zero[:3])


def test_the_deprecated_builders_warn_and_name_the_one_way():
    import yumi_pin.kinematics as k

    with pytest.warns(DeprecationWarning, match="is yumi_pin.kinematics.build_model"):
        model = k.load_model()
    assert [f.name for f in model.frames] == [f.name for f in build_model().frames]
    q = np.radians([10.0, 20, 30, 40, 50, 60, 70])
    with pytest.warns(DeprecationWarning, match="is yumi_pin.kinematics.frames"):
        assert np.array_equal(k.dh_frames(q), YUMI.dh_frames(q))

"""Configuration labels (seed Section 5) and the "kinematic limitation" boundary det J_-3 = 0."""

from __future__ import annotations

import math

import numpy as np
import pinocchio as pin
import pytest

from yumi_pin import arm_angle, config_label, fk, jacobian, kinematic_limitation, within_limits
from yumi_pin.kinematics import dimensionless_jacobian, null_space, singular_value_ratio
from yumi_pin.seed import paper_example
from yumi_pin.singularities import ConfigLabel, jacobian_minor


def test_ik_solutions_share_pose_and_arm_angle(ik_solutions):
    first = fk(ik_solutions[0][0])
    np.testing.assert_allclose(
        first[:3, 3] * 1000, [-49.1494481967, -158.4621785236, 269.5925526902], atol=1e-9
    )
    assert math.degrees(arm_angle(ik_solutions[0][0], "abb", "z")) == pytest.approx(8.149789, abs=5e-7)
    for q, inside in ik_solutions:
        pose = fk(q)
        # rounded to 0.001 deg: a few micrometres and thousandths of a degree
        assert np.linalg.norm(pose[:3, 3] - first[:3, 3]) < 1e-5
        assert math.degrees(np.linalg.norm(pin.log3(first[:3, :3].T @ pose[:3, :3]))) < 5e-3
        assert math.degrees(arm_angle(q, "abb", "z")) == pytest.approx(8.149789, abs=5e-3)
        assert within_limits(q) == inside


def test_the_four_solutions_within_limits_carry_four_labels(ik_solutions):
    labels = [config_label(q) for q, inside in ik_solutions if inside]
    assert len(labels) == 4
    assert len(set(labels)) == 4  # so they cannot all carry the same label
    assert all(0 not in label for label in labels)


def test_label_fields_and_text():
    label = config_label(np.radians([10.0, -20, 30, -40, 50, 60, 70]))
    assert isinstance(label, ConfigLabel) and isinstance(label, tuple)
    assert label.q2 == -1 and label.q6 == 1 and label.det in (-1, 1)
    assert str(label) == "(-, +, " + ("+" if label.det > 0 else "-") + ")"


def test_det_sign_is_frame_and_point_invariant_but_flips_with_pinocchio_row_order(random_poses):
    for q in random_poses(100):
        sign = config_label(q).det
        for frame, point in [
            ("base", None),
            ("tool0", None),
            ("seed_F4", None),
            ("base", "wcp"),
            ("F5", "tool0"),
        ]:
            j = jacobian(q, frame, point, angular_first=True)
            assert np.sign(np.linalg.det(np.delete(j, 2, axis=1))) == sign
            j = jacobian(q, frame, point)  # [linear; angular]
            assert np.sign(np.linalg.det(np.delete(j, 2, axis=1))) == -sign


def test_minor_is_the_seed_screw_form_determinant(random_poses):
    q = random_poses(1)[0]
    j = dimensionless_jacobian(q, angular_first=True)
    for joint in range(1, 8):
        assert jacobian_minor(q, joint) == pytest.approx(np.linalg.det(np.delete(j, joint - 1, axis=1)))
    with pytest.raises(ValueError, match=r"joint must be 1\.\.7"):
        jacobian_minor(q, 0)


def test_det_sign_is_the_sign_of_joint_3_in_the_self_motion(random_poses):
    for q in random_poses(100):
        assert np.sign(null_space(q)[2, 0]) == config_label(q).det


def test_crossing_q2_zero_flips_the_first_sign(random_poses):
    q = random_poses(1)[0]
    q[1] = 1e-3
    plus = config_label(q)
    q[1] = -1e-3
    assert config_label(q).q2 == -plus.q2 == -1


def test_fig4_is_close_to_the_boundary_but_not_singular(random_poses):
    q = paper_example("Fig4").q
    lim = kinematic_limitation(q)
    assert lim.boundary is not None
    assert abs(jacobian_minor(lim.boundary, 3)) < 1e-12
    assert math.degrees(lim.distance) < 2.0
    assert singular_value_ratio(q) > 1e-3  # J has full rank: not a kinematic singularity
    assert singular_value_ratio(lim.boundary) > 1e-3  # nor is the boundary point found
    # random poses within the limits are rarely this close
    distances = [kinematic_limitation(p).distance for p in random_poses(100)]
    assert np.nanmedian(distances) > 5 * lim.distance
    assert np.mean(np.array(distances) < lim.distance) < 0.05


def test_boundary_point_is_a_local_nearest_point(random_poses):
    for q in random_poses(20):
        lim = kinematic_limitation(q)
        assert lim.boundary is not None
        assert abs(jacobian_minor(lim.boundary, 3)) < 1e-12
        # the step from q is normal to the surface (parallel to the gradient of the minor there)
        h = 1e-6
        grad = np.array(
            [
                (jacobian_minor(lim.boundary + h * e, 3) - jacobian_minor(lim.boundary - h * e, 3)) / (2 * h)
                for e in np.eye(7)
            ]
        )
        step = lim.boundary - q
        cos = abs(step @ grad) / (np.linalg.norm(step) * np.linalg.norm(grad))
        assert cos == pytest.approx(1.0, abs=1e-6)
        assert lim.distance == pytest.approx(np.linalg.norm(step))
        assert np.sign(lim.det) == config_label(q).det


def test_the_wrist_boundary_is_not_taken_for_the_third_one():
    # det J_-3 vanishes on all of q6 = 0 (axes 5 and 7 coincide): that is ABB's second boundary
    q = np.radians([30.0, 30, 30, 30, 30, 0.5, 30])
    assert abs(jacobian_minor(q, 3)) < 0.02  # close to zero because q6 is
    lim = kinematic_limitation(q)
    # the old answer would be |q6| = 0.5 deg, the way to q6 = 0
    assert abs(lim.boundary[5]) > math.radians(1) and math.degrees(lim.distance) > 10
    assert abs(jacobian_minor(lim.boundary, 3)) < 1e-12
    on_wrist = q.copy()
    on_wrist[5] = 0.0
    assert kinematic_limitation(on_wrist).distance == pytest.approx(lim.distance, abs=0.01)


def test_labels_and_minors_need_seven_joints():
    from yumi_pin import Arm

    six = Arm.from_dh("six", [(0.0, 0.3, 0.0, -math.pi / 2)] * 6, -3, 3)
    with pytest.raises(ValueError, match="needs a 7-joint arm; the arm 'six' has 6"):
        jacobian_minor(np.zeros(6), arm=six)
    with pytest.raises(ValueError, match="configuration labels need a 7-joint arm"):
        config_label(np.zeros(6), arm=six)
    q = np.radians([10.0, -20, 30, -40, 50, 60, 70])
    assert jacobian_minor(q) == jacobian_minor(q, 3)  # the arm's redundant joint by default

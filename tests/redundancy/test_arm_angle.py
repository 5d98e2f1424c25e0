"""The arm angle in both conventions, its gradient and the augmented Jacobian."""

from __future__ import annotations

import numpy as np
import pytest

from yumi_pin import ArmAngleError, arm_angle, jacobian, within_limits
from yumi_pin.errors import RepresentationSingularityError
from yumi_pin.kinematics import frame_placement
from yumi_pin.redundancy import (
    arm_angle_geometry,
    arm_angle_jacobian,
    augmented_jacobian,
    reference_direction,
    representation_measure,
)

REFERENCES = ["z", "y", "axis1", [0.3, -0.2, 0.9]]


def _q(row: dict[str, float]) -> np.ndarray:
    return np.radians([row[f"q{i}"] for i in range(1, 8)])


def test_robotstudio_arm_angles_both_references(robotstudio):
    for row in robotstudio:
        q = _q(row)
        assert np.degrees(arm_angle(q, "abb", "z")) == pytest.approx(row["psi_z_deg"], abs=0.005)
        assert np.degrees(arm_angle(q, "abb", "y")) == pytest.approx(row["psi_y_deg"], abs=0.005)
        # RobotStudio's default: axis 1 is the base z of a table-top arm
        assert np.degrees(arm_angle(q, "abb", "axis1")) == pytest.approx(row["psi_z_deg"], abs=0.005)


def test_seed_formula_column(robotstudio):
    for row in robotstudio:
        assert np.degrees(arm_angle(_q(row), "seed", "axis1")) == pytest.approx(
            row["psi_seed_deg"], abs=0.005
        )


def test_row_6_is_where_the_conventions_disagree(robotstudio):
    q = _q(robotstudio[5])
    abb, seed = np.degrees(arm_angle(q, "abb")), np.degrees(arm_angle(q, "seed", "axis1"))
    assert abb > 19 and seed < -19  # opposite signs: the seed's sign(h4 . e0) term


def test_seed_axis1_is_its_equation_15_and_equals_z(random_poses):
    for q in random_poses(200):
        g = arm_angle_geometry(q)
        e0 = np.array([0.0, 0.0, 1.0])
        n = np.cross(e0, g.wcp) / np.linalg.norm(np.cross(e0, g.wcp))  # Eq. (15), w from the base origin
        phi = np.arctan2(np.sign(g.h4 @ e0) * np.linalg.norm(np.cross(n, g.h4)), n @ g.h4)  # Eq. (14)
        assert arm_angle(q, "seed", "axis1") == pytest.approx(phi, abs=1e-12)
        assert arm_angle(q, "seed", "z") == pytest.approx(phi, abs=1e-12)


def test_geometry_points_are_the_shoulder_and_the_wcp(random_poses):
    q = random_poses(1)[0]
    g = arm_angle_geometry(q)
    np.testing.assert_allclose(g.shoulder, frame_placement(q, "link_1")[:3, 3], atol=0)
    np.testing.assert_allclose(g.wcp, frame_placement(q, "wcp")[:3, 3], atol=1e-15)
    np.testing.assert_allclose(g.h4, frame_placement(q, "F3")[:3, 2], atol=0)
    assert g.shoulder[:2] == pytest.approx([0, 0]) and g.shoulder[2] > 0.3


@pytest.mark.parametrize("reference", REFERENCES, ids=str)
def test_conventions_differ_by_at_most_the_tilt_of_h4_out_of_the_normal_plane(random_poses, reference):
    # The seed measures the 3D angle between h4 and the reference-plane normal, ABB the angle of h4's
    # projection onto the plane normal to SW: they differ by at most the angle of h4 out of that plane,
    # and the seed's is the one nearer 90 deg.
    for q in random_poses(300):
        g = arm_angle_geometry(q, reference)
        abb, seed = arm_angle(q, "abb", reference), arm_angle(q, "seed", reference)
        tilt = np.arcsin(abs(g.e_sw @ g.h4))
        assert abs(abs(seed) - abs(abb)) <= tilt + 1e-12
        assert abs(abs(seed) - np.pi / 2) <= abs(abs(abb) - np.pi / 2) + 1e-12
        if tilt < 1e-2 and 1e-2 < abs(abb) < np.pi - 1e-2:
            assert np.sign(seed) == np.sign(abb)


def test_conventions_agree_on_the_x7_rows_where_h4_is_nearly_normal_to_sw(robotstudio):
    for row in robotstudio[:5]:
        q = _q(row)
        g = arm_angle_geometry(q)
        assert abs(g.e_sw @ g.h4) < 5e-3
        assert abs(arm_angle(q, "abb") - arm_angle(q, "seed")) <= np.arcsin(abs(g.e_sw @ g.h4)) + 1e-12
    q = _q(robotstudio[5])
    g = arm_angle_geometry(q)
    assert abs(g.e_sw @ g.h4) > 0.05


@pytest.fixture
def wcp_above_shoulder() -> np.ndarray:
    """A pose with the WCP straight above the shoulder: solve W_x = 0 over q4 (W_y = 0 by symmetry)."""
    q = np.radians([0.0, -20, 0, -60, 0, 30, 0])
    for _ in range(30):
        w = frame_placement(q, "wcp")[0, 3]
        dq = np.zeros(7)
        dq[3] = 1e-7
        q[3] -= w * 1e-7 / (frame_placement(q + dq, "wcp")[0, 3] - w)
    assert abs(frame_placement(q, "wcp")[0, 3]) < 1e-14
    assert within_limits(q)
    return q


def test_representation_singularity_is_a_typed_error(wcp_above_shoulder):
    q = wcp_above_shoulder
    for convention in ("abb", "seed"):
        assert representation_measure(q, convention, "z") < 1e-12
        with pytest.raises(RepresentationSingularityError):
            arm_angle(q, convention, "axis1")
        with pytest.raises(RepresentationSingularityError, match="undefined") as info:
            arm_angle(q, convention, "z")
        assert info.value.measure < 1e-12 and "reference direction" in info.value.reason
        with pytest.raises(RepresentationSingularityError):
            arm_angle_jacobian(q, convention, "z")
    # the world y reference avoids it, as the seed says
    assert np.degrees(arm_angle(q, "abb", "y")) == pytest.approx(90.0, abs=1e-9)
    assert representation_measure(q, "abb", "y") > 0.5


def test_representation_singularity_near_it_is_continuous_in_y(wcp_above_shoulder):
    q = wcp_above_shoulder
    near = q + np.radians([0, 0, 0, 1e-3, 0, 0, 0])
    assert 0 < representation_measure(near, "abb", "z") < 1e-4
    assert arm_angle(near, "abb", "y") == pytest.approx(arm_angle(q, "abb", "y"), abs=1e-4)


@pytest.mark.parametrize(
    ("kwargs", "message"),
    [
        ({"convention": "kuka"}, "unknown arm-angle convention 'kuka'"),
        ({"reference": "x"}, "unknown reference 'x'"),
        ({"reference": [0, 0, 0]}, "zero vector"),
        ({"reference": [1, 2]}, "3 finite numbers"),
        ({"reference": [1, np.nan, 0]}, "3 finite numbers"),
    ],
)
def test_bad_arguments_name_the_problem(kwargs, message):
    with pytest.raises(ValueError, match=message):
        arm_angle(np.zeros(7), **kwargs)


def test_reference_vector_is_normalised():
    np.testing.assert_allclose(reference_direction([0, 0, 5]), [0, 0, 1])
    q = np.radians([20.0] * 7)
    assert arm_angle(q, reference=[0, 3, 0]) == arm_angle(q, reference="y")


def _finite_difference(convention, reference, q, h=1e-6):
    rows = []
    for i in range(7):
        step = np.zeros(7)
        step[i] = h
        up, down = arm_angle(q + step, convention, reference), arm_angle(q - step, convention, reference)
        rows.append(np.remainder(up - down + np.pi, 2 * np.pi) - np.pi)
    return np.array(rows) / (2 * h)


@pytest.mark.parametrize("convention", ["abb", "seed"])
@pytest.mark.parametrize("reference", REFERENCES, ids=str)
def test_gradient_against_finite_differences(random_poses, convention, reference):
    for q in random_poses(100):
        g = arm_angle_jacobian(q, convention, reference)
        assert g.shape == (1, 7)
        np.testing.assert_allclose(g[0], _finite_difference(convention, reference, q), atol=1e-6)
        assert g[0, 6] == 0.0  # joint 7 moves neither the WCP nor axis 4


def test_seed_gradient_refuses_where_its_sign_flips():
    # At q = 0, h4 is horizontal (h4 . e0 = 0): Eq. (14) jumps there.
    q = np.zeros(7)
    assert arm_angle_geometry(q).h4 @ [0, 0, 1] == 0
    with pytest.raises(ArmAngleError, match="not differentiable"):
        arm_angle_jacobian(q, "seed")
    arm_angle_jacobian(q, "abb")  # ABB's is smooth there


def test_augmented_jacobian(random_poses):
    q = random_poses(1)[0]
    a = augmented_jacobian(q)
    assert a.shape == (7, 7)
    np.testing.assert_allclose(a[:6], jacobian(q), atol=0)
    np.testing.assert_allclose(a[6], arm_angle_jacobian(q)[0], atol=0)
    np.testing.assert_allclose(augmented_jacobian(q, "seed", "y", "tool0")[:6], jacobian(q, "tool0"), atol=0)
    assert abs(np.linalg.det(a)) > 1e-6


def test_h4_along_sw_is_abb_s_other_representation_singularity():
    # found by minimising |e_SW x h4|; it lies outside the joint limits (q2, q6 beyond them)
    q = np.radians(
        [
            28.2316666771,
            192.3499936783,
            135.3318658872,
            87.6234995792,
            -20.9179707153,
            195.5447960955,
            -60.9966170869,
        ]
    )
    assert not within_limits(q)
    g = arm_angle_geometry(q)
    assert np.linalg.norm(np.cross(g.e_sw, g.h4)) < 1e-10
    with pytest.raises(RepresentationSingularityError) as info:
        arm_angle(q, "abb", "z")
    assert "joint axis 4 is parallel to the line from the shoulder to the WCP" in info.value.reason
    assert np.isfinite(arm_angle(q, "seed", "z"))  # the seed's formula has no such case


def test_reference_y_has_its_own_representation_singularity_within_the_limits():
    # SW along the base y axis: found by solving e_SW . x = e_SW . z = 0 over q2 and q4
    q = np.radians([42.74, 38.4069008998, 55.4, 27.4521468845, 246.52, 21.17, 88.74])
    assert within_limits(q)
    assert representation_measure(q, "abb", "y") < 1e-11
    with pytest.raises(RepresentationSingularityError):
        arm_angle(q, "abb", "y")
    assert np.isfinite(arm_angle(q, "abb", "z"))  # and z is fine there


@pytest.mark.parametrize("shoulder_joint", [1, 2, 3])
@pytest.mark.parametrize("convention", ["abb", "seed"])
def test_gradient_when_the_shoulder_point_moves_with_the_joints(random_poses, shoulder_joint, convention):
    # an arm whose shoulder point is the origin of joint frame 2 or 3 (it moves with q1, q2):
    # the gradient carries dS/dq
    import dataclasses

    from yumi_pin import YUMI
    from yumi_pin.arms import ArmAngleSpec

    arm = dataclasses.replace(YUMI, name="moving_s", arm_angle=ArmAngleSpec(shoulder_joint, 4))
    for q in random_poses(20):
        for reference in ("z", "axis1", [0.3, -0.2, 0.9]):
            try:
                g = arm_angle_jacobian(q, convention, reference, arm=arm)[0]
            except ArmAngleError:
                continue
            h = 1e-6
            fd = []
            for i in range(7):
                step = np.zeros(7)
                step[i] = h
                up = arm_angle(q + step, convention, reference, arm=arm)
                down = arm_angle(q - step, convention, reference, arm=arm)
                fd.append(np.remainder(up - down + np.pi, 2 * np.pi) - np.pi)
            np.testing.assert_allclose(g, np.array(fd) / (2 * h), atol=1e-6)

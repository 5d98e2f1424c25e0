"""Null space, the arm-angle self-motion, and moving along it (seed Section 4.2)."""

from __future__ import annotations

import math

import numpy as np
import pinocchio as pin
import pytest

from yumi_pin import (
    AlgorithmicSingularityError,
    ArmAngleError,
    arm_angle,
    fk,
    jacobian,
    move_arm_angle,
    self_motion,
)
from yumi_pin.kinematics import null_space
from yumi_pin.redundancy import arm_angle_jacobian, arm_angle_rate
from yumi_pin.seed import paper_example
from yumi_pin.singularities import jacobian_minor


def test_null_space_is_one_dimensional_off_singularities(random_poses):
    for q in random_poses(100):
        n = null_space(q)
        assert n.shape == (7, 1)
        assert np.linalg.norm(n) == pytest.approx(1.0)
        assert np.max(np.abs(jacobian(q) @ n)) < 1e-13


def test_null_space_is_oriented_by_the_minors(random_poses):
    for q in random_poses(50):
        n = null_space(q)[:, 0]
        minors = np.array([jacobian_minor(q, i) for i in range(1, 8)])
        cross = minors * np.array([1, -1, 1, -1, 1, -1, 1])
        np.testing.assert_allclose(n, cross / np.linalg.norm(cross), atol=1e-9)


def test_null_space_is_two_dimensional_at_a_rank_5_pose():
    q = paper_example("A1a").q  # L3 = L5 and L1 = L3: exactly rank 5 as printed
    n = null_space(q)
    assert n.shape == (7, 2)
    np.testing.assert_allclose(n.T @ n, np.eye(2), atol=1e-12)
    assert np.max(np.abs(jacobian(q) @ n)) < 1e-12
    with pytest.raises(ArmAngleError, match="kinematic singularity: J has rank 5"):
        self_motion(q)


@pytest.mark.parametrize("convention", ["abb", "seed"])
def test_self_motion_keeps_tool0_and_turns_the_arm_angle(random_poses, convention):
    for q in random_poses(50):
        v = self_motion(q, convention)
        assert np.max(np.abs(jacobian(q) @ v)) < 1e-12 * max(1.0, np.linalg.norm(v))
        assert float(arm_angle_jacobian(q, convention)[0] @ v) == pytest.approx(1.0, abs=1e-12)


@pytest.mark.parametrize(("convention", "reference"), [("abb", "z"), ("abb", "y"), ("seed", "axis1")])
def test_move_arm_angle_holds_tool0(random_poses, convention, reference):
    moved = 0
    for q in random_poses(12):
        try:
            q_new = move_arm_angle(q, math.radians(25), convention, reference)
        except ArmAngleError as exc:
            # Along a self-motion loop the arm angle has extrema (augmentation singularities), and the
            # seed's angle jumps where h4 . e_r changes sign: a target beyond them is refused, saying why.
            assert "augmentation singularity" in str(exc) or "jumps" in str(exc)
            continue
        moved += 1
        start, end = fk(q), fk(q_new)
        assert np.linalg.norm(end[:3, 3] - start[:3, 3]) < 1e-9
        assert np.linalg.norm(pin.log3(start[:3, :3].T @ end[:3, :3])) < 1e-9
        turned = math.remainder(
            arm_angle(q_new, convention, reference) - arm_angle(q, convention, reference), 2 * math.pi
        )
        assert turned == pytest.approx(math.radians(25), abs=1e-9)
        assert np.linalg.norm(q_new - q) > 0.1
    assert moved >= 6


def test_move_arm_angle_both_ways_returns(random_poses):
    q = random_poses(1)[0]
    there = move_arm_angle(q, math.radians(40))
    back = move_arm_angle(there, -math.radians(40))
    np.testing.assert_allclose(back, q, atol=1e-8)


def test_move_arm_angle_rejects_bad_input():
    q = np.radians([20.0] * 7)
    with pytest.raises(ValueError, match="finite"):
        move_arm_angle(q, math.inf)
    with pytest.raises(ValueError, match="max_step"):
        move_arm_angle(q, 0.1, max_step=0)


@pytest.mark.parametrize(
    ("joint", "pair", "direction"),
    [(1, (0, 2), (1.0, -1.0)), (5, (4, 6), (1.0, -1.0))],
    ids=["shoulder q2=0: joints 1 and 3", "wrist q6=0: joints 5 and 7"],
)
def test_counter_rotation_at_q2_or_q6_zero_keeps_pose_and_arm_angle(random_poses, joint, pair, direction):
    # Seed 4.2: with q2 = 0 (q6 = 0) axes 1 and 3 (5 and 7) coincide; turning those joints at the same
    # speed in opposite directions keeps the pose, and the arm angle, so the arm angle is locked.
    for q in random_poses(30):
        q[joint] = 0.0
        v = np.zeros(7)
        v[list(pair)] = direction
        v /= np.linalg.norm(v)
        n = null_space(q)
        assert n.shape == (7, 1)
        assert abs(n[:, 0] @ v) == pytest.approx(1.0, abs=1e-9)  # the only self-motion
        for angle in (0.3, -1.0, 2.5):
            q_turned = q + angle * v
            np.testing.assert_allclose(fk(q_turned), fk(q), atol=1e-12)
            for convention in ("abb", "seed"):
                assert arm_angle(q_turned, convention) == pytest.approx(arm_angle(q, convention), abs=1e-12)
        with pytest.raises(AlgorithmicSingularityError, match="does not change the arm angle"):
            self_motion(q)
        with pytest.raises(
            ArmAngleError, match=r"moved the arm angle by 0\.000 of 10\.000 deg.*does not change"
        ):
            move_arm_angle(q, math.radians(10))


def test_fig4_kinematic_limitation_is_an_arm_angle_maximum():
    # The seed: at Fig. 4 the controller "cannot rotate the arm angle in one direction". Raising the
    # arm angle stops at an extremum along the self-motion; lowering it is free.
    q = paper_example("Fig4").q
    with pytest.raises(ArmAngleError, match=r"moved the arm angle by 0\.1\d\d of 10\.000 deg.*augmentation"):
        move_arm_angle(q, math.radians(10))
    down = move_arm_angle(q, math.radians(-10))
    np.testing.assert_allclose(fk(down), fk(q), atol=1e-9)
    # near the stop, joint 3 stops moving along the self-motion too: det J_-3 -> 0 with the rate
    near = move_arm_angle(q, math.radians(0.156), max_step=math.radians(0.01))
    assert abs(arm_angle_rate(near)) < 0.15 * abs(arm_angle_rate(q))
    assert abs(jacobian_minor(near, 3)) < 0.15 * abs(jacobian_minor(q, 3))


def test_moving_the_arm_angle_uses_the_arms_own_tool_frame(random_poses):
    import dataclasses

    from yumi_pin import YUMI

    flange = dataclasses.replace(YUMI, name="flange", tool_link="flange")
    q = random_poses(1)[0]
    moved = move_arm_angle(q, math.radians(5), arm=flange)
    np.testing.assert_allclose(moved, move_arm_angle(q, math.radians(5)), atol=1e-12)


def test_the_self_motion_needs_seven_joints():
    from yumi_pin import Arm

    six = Arm.from_dh("six", [(0.0, 0.3, 0.0, -math.pi / 2)] * 6, -3, 3)
    for fn in (self_motion, arm_angle_rate):
        with pytest.raises(ValueError, match=r"needs a 7-joint arm.*'six' has 6"):
            fn(np.zeros(6), arm=six)
    with pytest.raises(ValueError, match="tol must be a finite number of at least 1e-15"):
        move_arm_angle(np.radians([20.0] * 7), 0.1, tol=0)
    with pytest.raises(ValueError, match="arm-angle change must be a finite number"):
        move_arm_angle(np.radians([20.0] * 7), "0.1")


@pytest.mark.parametrize("q2", [0.0, 1e-12, 1e-9, 1e-6, 5e-4])
def test_near_an_algorithmic_singularity_the_self_motion_is_refused(q2):
    # within ALGORITHMIC_TOL of the shoulder singularity the rates would be huge (1e-9: 4e8 rad/s)
    q = np.radians([30, 0, 30, -30, 30, 30, 30])
    q[1] = q2
    with pytest.raises(AlgorithmicSingularityError, match="does not change the arm angle"):
        self_motion(q)


def test_beyond_the_tolerance_the_self_motion_is_given():
    q = np.radians([30, 0, 30, -30, 30, 30, 30])
    q[1] = 1e-2
    v = self_motion(q)
    assert np.allclose(jacobian(q) @ v, 0, atol=1e-9)
    with pytest.raises(ValueError, match="tol must be a non-negative number"):
        self_motion(q, tol=-1.0)

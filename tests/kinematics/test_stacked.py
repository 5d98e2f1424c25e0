"""Batched kinematics: an (N, n) stack gives, pose by pose, the per-pose (Pinocchio) results to 1e-12."""

import math

import numpy as np
import pytest

import yumi_pin as y
import yumi_pin.errors
import yumi_pin.kinematics
from yumi_pin import YUMI, Arm
from yumi_pin.kinematics.stacked import joint_stack, stacked_screws

H = math.pi / 2
EIGHT = Arm.from_dh("eight", [(0, 0.2, 0.05, -H), (0, 0, 0.1, H)] * 4, -3, 3)


@pytest.fixture
def stack(random_poses):
    q = random_poses(60, full_circle=True)
    q[0] = 0.0  # q2 = q6 = 0 too: the algorithmic singularities
    return q


def test_fk_and_frames(stack):
    fk, frames = y.fk(stack), yumi_pin.kinematics.frames(stack)
    assert fk.shape == (60, 4, 4) and frames.shape == (60, 8, 4, 4)
    for i, q in enumerate(stack):
        np.testing.assert_allclose(fk[i], y.fk(q), rtol=0, atol=1e-12)
        np.testing.assert_allclose(frames[i], yumi_pin.kinematics.frames(q), rtol=0, atol=1e-12)


@pytest.mark.parametrize(
    ("frame", "point", "angular_first"),
    [
        ("base", None, False),
        ("tool0", None, False),
        ("base", "tool0", True),
        ("seed_F4", None, True),
        ("link_3", "wcp", False),
    ],
)
def test_jacobian_in_every_frame(stack, frame, point, angular_first):
    j = y.jacobian(stack, frame, point, angular_first)
    assert j.shape == (60, 6, 7)
    for i, q in enumerate(stack):
        np.testing.assert_allclose(j[i], y.jacobian(q, frame, point, angular_first), rtol=0, atol=1e-12)


def test_screws_and_joint_axes(stack):
    s = stacked_screws(stack)
    axes = y.joint_axes(stack, "F4")
    assert axes.directions.shape == axes.points.shape == (60, 7, 3) and len(axes) == 60
    for i, q in enumerate(stack):
        np.testing.assert_allclose(s[i], y.State(q).screws, rtol=0, atol=1e-12)
        for k, line in enumerate(y.joint_axes(q, "F4")):
            np.testing.assert_allclose(axes.directions[i, k], line.direction, rtol=0, atol=1e-12)
            np.testing.assert_allclose(axes.points[i, k], line.point, rtol=0, atol=1e-12)


@pytest.mark.parametrize("convention", ["abb", "seed"])
@pytest.mark.parametrize("reference", ["z", "y", "axis1", (0.3, -1.0, 2.0)])
def test_arm_angle(stack, convention, reference):
    psi = y.arm_angle(stack, convention, reference)
    assert psi.shape == (60,)
    for i, q in enumerate(stack):
        try:
            expected = y.arm_angle(q, convention, reference)
        except yumi_pin.errors.RepresentationSingularityError:
            assert np.isnan(psi[i])
            continue
        assert psi[i] == pytest.approx(expected, abs=1e-12)


def test_arm_angle_is_nan_where_undefined():
    q = np.radians([0.0, -20, 0, -60, 0, 30, 0])
    for _ in range(30):  # q4 that puts the WCP straight above the shoulder (W_x = 0; W_y = 0 by symmetry)
        w = yumi_pin.kinematics.frame_placement(q, "wcp")[0, 3]
        dq = np.zeros(7)
        dq[3] = 1e-7
        q[3] -= w * 1e-7 / (yumi_pin.kinematics.frame_placement(q + dq, "wcp")[0, 3] - w)
    with pytest.raises(yumi_pin.errors.RepresentationSingularityError):
        y.arm_angle(q)
    psi = y.arm_angle(np.stack([q, q + 0.1]))
    assert np.isnan(psi[0]) and np.isfinite(psi[1])


def test_config_labels(stack):
    labels = y.config_label(stack)
    assert labels.shape == (60, 3)
    for i, q in enumerate(stack):
        assert tuple(labels[i]) == tuple(y.config_label(q))


def test_another_arm(rng):
    q = rng.uniform(-2, 2, (20, 8))
    fk, j = y.fk(q, arm=EIGHT), y.jacobian(q, arm=EIGHT)
    for i in range(20):
        np.testing.assert_allclose(fk[i], y.fk(q[i], arm=EIGHT), rtol=0, atol=1e-12)
        np.testing.assert_allclose(j[i], y.jacobian(q[i], arm=EIGHT), rtol=0, atol=1e-12)


@pytest.mark.parametrize(
    ("bad", "message"),
    [
        (np.zeros((3, 6)), r"\(N, 7\) array .* got shape \(3, 6\)"),
        (np.zeros((2, 3, 7)), r"got shape \(2, 3, 7\)"),
        ([[0.0] * 7, [0.0] * 6 + [math.nan]], r"pose 1 \(0-based\) is not finite: q7=nan"),
        ([["a"] * 7], "array of numbers"),
    ],
)
def test_bad_stacks_are_refused_by_name(bad, message):
    with pytest.raises(ValueError, match=message):
        joint_stack(bad, YUMI)
    with pytest.raises(ValueError, match=message):
        y.fk(bad) if np.ndim(bad) == 2 else joint_stack(bad, YUMI)

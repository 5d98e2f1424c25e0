"""Algorithmic singularities: shoulder, wrist, augmentation, representation."""

from __future__ import annotations

import math

import numpy as np
import pytest

from yumi_pin import ALGORITHMIC_NAMES, algorithmic_singularities, arm_angle, fk, jacobian
from yumi_pin.kinematics import frame_placement, null_space, singular_value_ratio
from yumi_pin.redundancy import arm_angle_jacobian, arm_angle_rate
from yumi_pin.tolerances import ALGORITHMIC_TOL

# docs/sources.md: J well conditioned, [J; d psi/dq] nearly singular (RobotStudio, e_r = z)
AUGMENTATION_EXAMPLE_DEG = (0, -31.12, 61.30, -65.33, -132.67, -20.55, 0)


def test_augmentation_example():
    q = np.radians(AUGMENTATION_EXAMPLE_DEG)
    found = algorithmic_singularities(q, "abb", "z")
    assert list(found) == ["augmentation"]
    assert found.measures["augmentation"] < ALGORITHMIC_TOL
    assert found.measures["shoulder"] > 0.5 and found.measures["wrist"] > 0.3
    # J keeps full rank: its ratio is far above the seed's singular examples (1.2e-4 or less)
    assert singular_value_ratio(q) > 1e-3
    assert null_space(q).shape == (7, 1)


def _self_motion_curve(q: np.ndarray, s: float, steps: int = 20) -> np.ndarray:
    """The pose reached by following the unit self-motion for joint-space arc length ``s``."""
    target = fk(q)[:3, 3]
    rot = fk(q)[:3, :3]
    n_prev = null_space(q)[:, 0]
    for _ in range(steps):
        n = null_space(q)[:, 0]
        n = n if n @ n_prev >= 0 else -n
        q, n_prev = q + (s / steps) * n, n
        for _ in range(10):  # hold tool0 (least-norm Newton on the 6x7 Jacobian)
            pose = fk(q)
            err_p = target - pose[:3, 3]
            skew = rot @ pose[:3, :3].T
            err_w = 0.5 * np.array(
                [skew[2, 1] - skew[1, 2], skew[0, 2] - skew[2, 0], skew[1, 0] - skew[0, 1]]
            )
            q = q + np.linalg.pinv(jacobian(q)) @ np.concatenate([err_p, err_w])
    return q


def test_augmentation_example_is_an_extremum_of_the_arm_angle_along_the_self_motion():
    q = np.radians(AUGMENTATION_EXAMPLE_DEG)
    psi = arm_angle(q)
    sides = [arm_angle(_self_motion_curve(q, s)) - psi for s in (-0.02, 0.02)]
    assert np.sign(sides[0]) == np.sign(sides[1])  # both below (or both above): psi cannot pass


@pytest.mark.parametrize(("joint", "name"), [(1, "shoulder"), (5, "wrist")])
def test_q2_or_q6_zero_detected_at_random_other_joints(random_poses, joint, name):
    for q in random_poses(200):
        q[joint] = 0.0
        found = algorithmic_singularities(q)
        assert name in found
        assert found.measures[name] == 0.0
        assert "augmentation" not in found  # the counter-rotation locks the arm angle: reported as name


def test_both_at_once(random_poses):
    q = random_poses(1)[0]
    q[1] = q[5] = 0.0
    assert {"shoulder", "wrist"} <= set(algorithmic_singularities(q))


def _representation_sine(q: np.ndarray) -> float:
    sw = frame_placement(q, "wcp")[:3, 3] - frame_placement(q, "link_1")[:3, 3]
    sw /= np.linalg.norm(sw)
    h4 = frame_placement(q, "F3")[:3, 2]
    return min(np.linalg.norm(np.cross(sw, [0, 0, 1])), np.linalg.norm(np.cross(sw, h4)))


def test_no_false_positives_at_random_poses(random_poses):
    # A random pose is reported only where it truly is within the tolerance, judged independently:
    # q2 and q6 directly, and the augmentation by |det [J; d psi/dq]| / sqrt(det J J^T), which equals
    # |d psi/dq . n| for the unit null vector n.
    empty = 0
    for q in random_poses(500):
        found = algorithmic_singularities(q)
        j = jacobian(q)
        aug = abs(np.linalg.det(np.vstack([j, arm_angle_jacobian(q)]))) / math.sqrt(np.linalg.det(j @ j.T))
        assert found.measures["augmentation"] == pytest.approx(aug, rel=1e-6)
        assert found.measures["representation"] == pytest.approx(_representation_sine(q), rel=1e-9)
        truth = {
            "shoulder": abs(q[1]) < ALGORITHMIC_TOL,
            "wrist": abs(q[5]) < ALGORITHMIC_TOL,
            "augmentation": aug < ALGORITHMIC_TOL
            and abs(q[1]) >= ALGORITHMIC_TOL
            and abs(q[5]) >= ALGORITHMIC_TOL,
            "representation": _representation_sine(q) < ALGORITHMIC_TOL,
        }
        assert set(found) == {name for name in ALGORITHMIC_NAMES if truth[name]}, np.degrees(q)
        empty += len(found) == 0
    assert empty >= 490


def test_tolerance_and_measure_in_radians():
    q = np.radians([10.0, 0.5, 20, -40, 30, 60, 0])
    found = algorithmic_singularities(q)
    assert "shoulder" not in found
    assert found.measures["shoulder"] == pytest.approx(math.radians(0.5))
    assert "shoulder" in algorithmic_singularities(q, tol=math.radians(1))
    q[1] = -2 * math.pi + 1e-4  # wrapped: q2 = 1e-4 rad
    assert algorithmic_singularities(q).measures["shoulder"] == pytest.approx(1e-4)
    with pytest.raises(ValueError, match="tol"):
        algorithmic_singularities(q, tol=-1)


def test_representation_detected():
    q = np.radians([0.0, -20, 0, -60, 0, 30, 0])
    for _ in range(30):  # put the WCP above the shoulder: W_x = 0 over q4
        w = frame_placement(q, "wcp")[0, 3]
        dq = np.zeros(7)
        dq[3] = 1e-7
        q[3] -= w * 1e-7 / (frame_placement(q + dq, "wcp")[0, 3] - w)
    found = algorithmic_singularities(q)
    assert list(found) == ["representation"]
    assert math.isnan(found.measures["augmentation"])  # the arm angle has no gradient there
    assert list(algorithmic_singularities(q, reference="y")) == []


def test_result_behaves_like_a_list_of_names_and_serialises():
    q = np.zeros(7)
    found = algorithmic_singularities(q)
    assert list(found) == ["shoulder", "wrist"]
    d = found.to_dict()
    assert d["names"] == ["shoulder", "wrist"] and d["convention"] == "abb" and d["reference"] == "z"
    with pytest.raises(TypeError):
        found.measures["shoulder"] = 1.0  # read-only


def test_q4_minus_90_is_not_an_algorithmic_singularity(random_poses):
    # Seed 4.2: with axes 3 and 5 coincident the self-motion is the 3-5 counter-rotation, which is the
    # arm-angle motion itself, so the arm angle can still be changed.
    for q in random_poses(50):
        q[3] = -math.pi / 2
        found = algorithmic_singularities(q)
        assert "augmentation" not in found
        n = null_space(q)[:, 0]
        assert abs(n @ np.array([0, 0, 1, 0, -1, 0, 0]) / math.sqrt(2)) == pytest.approx(1.0, abs=1e-9)
        assert found.measures["augmentation"] > 0.5


def test_augmentation_example_is_within_0_001_deg_of_an_exact_one():
    # project onto d psi/dq . n = 0 (the nearest point on the linearised surface, iterated)
    q = np.radians(AUGMENTATION_EXAMPLE_DEG)
    x = q.copy()
    h = 1e-6
    for _ in range(30):
        f = arm_angle_rate(x)
        g = np.array([(arm_angle_rate(x + h * e) - arm_angle_rate(x - h * e)) / (2 * h) for e in np.eye(7)])
        x = q - ((f + g @ (q - x)) / (g @ g)) * g
    assert abs(arm_angle_rate(x)) < 1e-10
    assert math.degrees(np.linalg.norm(x - q)) < 0.001
    assert singular_value_ratio(x) > 1e-3  # and J still has full rank there

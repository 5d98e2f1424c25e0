"""Rotations and vector products: cross3, roll-pitch-yaw, quaternions."""

from __future__ import annotations

import numpy as np
import pinocchio as pin
import pytest

from yumi_pin.geometry import cross3, matrix_to_quaternion, matrix_to_rpy


def test_cross3_is_numpys_cross(rng):
    a, b = rng.normal(size=(5, 7, 3)), rng.normal(size=(7, 3))
    np.testing.assert_allclose(cross3(a, b), np.cross(a, b), atol=1e-15)
    np.testing.assert_allclose(cross3(a[0, 0], b[0]), np.cross(a[0, 0], b[0]), atol=1e-15)


def test_matrix_to_rpy_round_trip(rng):
    for _ in range(200):
        rot = pin.exp3(rng.normal(size=3))
        np.testing.assert_allclose(pin.rpy.rpyToMatrix(*matrix_to_rpy(rot)), rot, atol=1e-12)
    locked = pin.rpy.rpyToMatrix(0.3, np.pi / 2, 1.0)
    r, p, y = matrix_to_rpy(locked)
    assert r == 0.0 and p == pytest.approx(np.pi / 2)
    np.testing.assert_allclose(pin.rpy.rpyToMatrix(r, p, y), locked, atol=1e-12)


def test_quaternion_has_w_first_and_non_negative(rng):
    for _ in range(100):
        rot = pin.exp3(rng.normal(size=3))
        w, x, y, z = matrix_to_quaternion(rot)
        assert w >= 0 and (w * w + x * x + y * y + z * z) == pytest.approx(1.0)
        back = pin.Quaternion(w, x, y, z).toRotationMatrix()
        np.testing.assert_allclose(back, rot, atol=1e-12)


def test_a_pose_from_a_position_and_rpy_or_a_quaternion():
    from yumi_pin.geometry import matrix_to_quaternion, matrix_to_rpy, pose_matrix, unit_quaternion

    rpy = np.radians([10.0, -20.0, 30.0])
    pose = pose_matrix([0.1, 0.2, 0.3], rpy=rpy)
    np.testing.assert_allclose(matrix_to_rpy(pose[:3, :3]), rpy, atol=1e-12)
    np.testing.assert_array_equal(pose[:3, 3], [0.1, 0.2, 0.3])
    again = pose_matrix([0.1, 0.2, 0.3], quaternion=1.0005 * matrix_to_quaternion(pose[:3, :3]))
    np.testing.assert_allclose(again, pose, atol=1e-12)  # a quaternion rounded as RAPID prints it
    for bad, message in (
        ([2, 0, 0, 0], "quaternion norm 2 is not 1"),
        ([0, 0, 0], "four finite numbers"),
        ([np.nan, 0, 0, 1], "four finite numbers"),
    ):
        with pytest.raises(ValueError, match=message):
            unit_quaternion(bad)
    with pytest.raises(ValueError, match="one of them"):
        pose_matrix([0, 0, 0])

"""Joint-space slices of the atlas: the distance to the singular set on a grid, curves by case."""

from __future__ import annotations

import math

import numpy as np
import pytest

from yumi_pin import IIWA, YUMI
from yumi_pin.atlas import UNLISTED, default_slices, joint_slice


@pytest.fixture(scope="module")
def iiwa_slices():
    return default_slices(IIWA, steps=13)


def test_the_iiwa_shoulder_slice_shows_table_4s_curves(iiwa_slices):
    shoulder = iiwa_slices[0]
    assert shoulder.joints == (3, 4) and shoulder.base[1] == 0.0
    # q2 = 0: A where cos q3 = 0, AB where sin q4 = 0 (A and B together: the arm straight up)
    a = np.degrees(shoulder.labels["A"])
    np.testing.assert_allclose(np.abs(a[:, 0]), 90, atol=1e-9)
    ab = np.degrees(shoulder.labels["AB"])
    np.testing.assert_allclose(np.sin(np.radians(ab[:, 1])), 0, atol=1e-9)
    assert UNLISTED not in shoulder.labels
    # the distance vanishes on the curves and nowhere else by much
    assert np.nanmin(shoulder.distance) < 1e-9
    far = shoulder.distance[np.isfinite(shoulder.distance)].max()
    assert math.degrees(far) > 10


def test_the_wrist_slice_sweeps_the_joints_before_the_wrist(iiwa_slices):
    wrist = iiwa_slices[1]
    assert wrist.joints == (4, 5) and wrist.base[5] == 0.0
    c = np.degrees(wrist.labels["C"])
    np.testing.assert_allclose(np.abs(c[:, 1]), 90, atol=1e-9)


def test_yumi_slices_have_the_seed_cases_and_unlisted_curves():
    shoulder = joint_slice(YUMI, (3, 4), np.radians([30, 0, 30, 30, 30, 30, 30]), steps=13)
    assert "A1a" in shoulder.labels  # q4 = -90: axes 3 and 5 coincide
    np.testing.assert_allclose(np.degrees(shoulder.labels["A1a"])[:, 1], -90, atol=1e-9)
    d = shoulder.to_dict()
    assert d["joints"] == [3, 4] and len(d["x_deg"]) == 13


def test_bad_slices_are_refused():
    with pytest.raises(ValueError, match="joints"):
        joint_slice(YUMI, (3, 3))
    with pytest.raises(ValueError, match="joints"):
        joint_slice(YUMI, (0, 8))
    with pytest.raises(ValueError, match="steps"):
        joint_slice(YUMI, (3, 4), steps=2)

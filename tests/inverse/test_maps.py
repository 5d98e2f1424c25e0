"""The arm-angle map against a dense sweep of ik, and best_arm_angle against the sweep."""

from __future__ import annotations

import math

import numpy as np
import pytest

import yumi_pin
from yumi_pin.inverse import criterion

Q_DEG = (-16.6, -8.1, -93.2, 79.1, 175.8, 37.8, 199.8)  # the published pose (tests/data/ik_solutions.csv)


@pytest.fixture(scope="module")
def pose():
    return yumi_pin.fk(np.radians(Q_DEG))


@pytest.fixture(scope="module")
def amap(pose):
    return yumi_pin.arm_angle_map(pose)


def test_the_map_agrees_with_a_dense_sweep_of_ik(pose, amap):
    ends = [e for i in amap.intervals if not i.full for e in (i.start, i.end)]
    checked = 0
    for psi in np.radians(np.arange(-180.0, 180.0, 0.5)):
        if any(abs(math.remainder(psi - e, 2 * math.pi)) < 2e-3 for e in ends):
            continue  # within the bisection's reach of an end
        have = {tuple(s.config) for s in yumi_pin.ik(pose, psi)}
        for label in {tuple(i.config) for i in amap.intervals} | have:
            assert amap.feasible(psi, label) == (label in have), (math.degrees(psi), label)
        checked += 1
    assert checked > 600


def test_interval_ends_are_where_solutions_stop(pose, amap):
    assert amap.intervals
    for i in amap.intervals:
        assert not i.full and i.start < i.end
        for inside, outside in ((i.start, i.start - 2e-3), (i.end, i.end + 2e-3)):
            labels_in = {tuple(s.config) for s in yumi_pin.ik(pose, inside)}
            assert tuple(i.config) in labels_in
            if not amap.feasible(outside, i.config):
                assert tuple(i.config) not in {tuple(s.config) for s in yumi_pin.ik(pose, outside)}


def test_the_generating_joints_sit_in_their_configuration_s_interval(pose, amap):
    q = np.radians(Q_DEG)
    assert amap.feasible(yumi_pin.arm_angle(q), yumi_pin.config_label(q))
    for i in amap.intervals:
        assert all(s.config == i.config for s in i.samples)
        assert i.min_margin == pytest.approx(min(s.margin for s in i.samples))
        assert i.min_margin >= -1e-12  # within the limits


def test_nearest(amap):
    psi = math.radians(150)
    n = amap.nearest(psi)
    assert n is not None and not amap.feasible(psi)
    gap = abs(math.remainder(n - psi, 2 * math.pi))
    for i in amap.intervals:
        for e in (i.start, i.end):
            assert gap <= abs(math.remainder(e - psi, 2 * math.pi)) + 1e-12
    assert amap.nearest(psi, (1, -1, 1)) is None


def test_best_arm_angle_beats_a_sweep(pose, amap):
    label = yumi_pin.config_label(np.radians(Q_DEG))
    best = yumi_pin.best_arm_angle(pose, label, amap=amap)
    assert best is not None and best.solution.config == label
    assert best.criterion == pytest.approx(criterion(best.solution))
    assert best.criterion == pytest.approx(min(best.margin, best.singular_distance))
    sweep = []
    for psi in np.radians(np.arange(-180.0, 180.0, 1.0)):
        sweep += [criterion(s) for s in yumi_pin.ik(pose, psi, config=label)]
    assert sweep and best.criterion >= max(sweep) - 1e-3
    assert yumi_pin.ik(pose, best.arm_angle, config=label)  # it is a solution


def test_a_pose_with_no_solutions_has_an_empty_map():
    far = np.eye(4)
    far[:3, 3] = [2.0, 0.0, 0.3]
    m = yumi_pin.arm_angle_map(far, singular_distance=False, step=math.radians(10))
    assert not m.intervals and not m.samples and m.nearest(0.0) is None
    assert yumi_pin.best_arm_angle(far, step=math.radians(10)) is None


@pytest.mark.parametrize("step", [0.0, -1.0, math.nan, 1.0, "2"])
def test_bad_steps(pose, step):
    with pytest.raises(ValueError, match="step"):
        yumi_pin.arm_angle_map(pose, step=step)

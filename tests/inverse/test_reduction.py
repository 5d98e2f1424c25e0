"""The reduction to (q2, q6): the meeting points of axes 1-3 and 5-7, and the closed-form joints."""

from __future__ import annotations

import math

import numpy as np
import pytest

import yumi_pin
from yumi_pin.arms.dh import dh_frames
from yumi_pin.arms.yumi import variant
from yumi_pin.inverse.reduction import BRANCHES, evaluate, pose_errors, structure, target
from yumi_pin.inverse.search import wrap

ARM = yumi_pin.YUMI


@pytest.mark.parametrize("theta", [-2.5, -0.7, 0.3, 1.9])
def test_the_meeting_points_lie_on_both_axes(theta):
    s = structure(ARM)
    q = np.zeros(7)
    q[1], q[5] = theta, -theta
    f = ARM.dh_frames(q)
    tan = math.tan(theta / 2)
    for meet, a, b in ((s.shoulder, 0, 2), (s.wrist, 4, 6)):
        th = q[meet.joint - 1] + ARM.dh[meet.joint - 1].theta_offset
        tan = math.tan(th / 2)
        on_a = f[a][:3, 3] + (meet.before0 + meet.before_tan * tan) * f[a][:3, 2]
        on_b = f[b][:3, 3] + (meet.after0 + meet.after_tan * tan) * f[b][:3, 2]
        assert np.allclose(on_a, on_b, atol=1e-12)


def test_the_meetings_are_the_dh_table_s_numbers():
    s = structure(ARM)
    dh = ARM.dh
    assert s.shoulder.before0 == pytest.approx(dh[0].d)
    assert abs(s.shoulder.before_tan) == pytest.approx(abs(dh[1].a))
    assert s.wrist.before0 == pytest.approx(dh[4].d)
    assert abs(s.wrist.after_tan) == pytest.approx(abs(dh[5].a))
    assert s.reach == pytest.approx(sum(abs(r.d) + abs(r.a) for r in dh[1:6]) + abs(dh[0].a))


def test_one_branch_gives_back_the_joints_and_zero_residual():
    s = structure(ARM)
    rng = np.random.default_rng(5)
    for _ in range(50):
        q = rng.uniform(ARM.lower, ARM.upper)
        pose = yumi_pin.fk(q)
        t, _ = target(s, pose, False, np.array([0.0, 0.0, 1.0]), False)
        out = evaluate(s, t, np.full(4, q[1]), np.full(4, q[5]), np.arange(len(BRANCHES)))
        hits = [b for b in range(4) if np.max(np.abs(wrap(out["q"][b] - q))) < 1e-9]
        assert len(hits) == 1
        b = hits[0]
        assert out["valid"][b] and abs(out["r1"][b]) < 1e-9
        assert np.allclose(out["h4"][b], ARM.dh_frames(q)[3][:3, 2], atol=1e-9)


def test_the_residuals_read_the_one_dh_chain():
    q = np.random.default_rng(1).uniform(-3, 3, (5, 7))
    frames = dh_frames(q, ARM.dh)
    for k in range(5):
        assert np.allclose(frames[k], ARM.dh_frames(q[k]), atol=1e-14)
        assert np.allclose(pose_errors(frames[k : k + 1], yumi_pin.fk(q[k])), 0.0, atol=1e-14)


def test_arms_of_another_kind_are_refused():
    with pytest.raises(ValueError, match="joints, not 7"):
        structure(yumi_pin.Arm.from_dh("two", [(0, 0.1, 0.0, 1.5708), (0, 0, 0.2, 0)], [-1, -1], [1, 1]))
    srs = variant(a=0.0, b=0.0, c=0.0)
    assert structure(srs).shoulder.before_tan == 0.0  # an SRS arm: the meeting points stay put

"""The one DH chain (arms/dh.py): Eq. (2) for one pose or a stack, against the plain product of
Eq. (3) matrices and against Pinocchio."""

from __future__ import annotations

import math

import numpy as np
import pytest

from yumi_pin import IIWA, YUMI
from yumi_pin.arms.dh import cos_sin, dh_chain, dh_frames, dh_transform, exact_cos_sin
from yumi_pin.kinematics import State


def _product(q, rows) -> np.ndarray:
    out = [np.eye(4)]
    for i, row in enumerate(rows):
        out.append(out[-1] @ dh_transform(row, float(q[i])))
    return np.array(out)


@pytest.mark.parametrize("arm", [YUMI, IIWA], ids=lambda a: a.name)
def test_one_pose_and_a_stack_are_the_product_and_pinocchio(arm):
    rng = np.random.default_rng(4)
    q = np.vstack([np.zeros(7), np.radians([30, 0, 30, -90, 30, 0, 30]), rng.uniform(-3.2, 3.2, (30, 7))])
    stack = dh_frames(q, arm.dh)
    assert stack.shape == (len(q), 8, 4, 4)
    for k in range(len(q)):
        assert np.array_equal(dh_frames(q[k], arm.dh), stack[k])  # a pose is a stack of one
        assert np.abs(stack[k] - _product(q[k], arm.dh)).max() < 1e-14
        assert np.abs(stack[k] - np.array(State(q[k], arm=arm).frames)).max() < 1e-12
    chain = dh_chain(q, arm.dh)
    assert np.array_equal(chain.pos, stack[:, :, :3, 3])
    joint = chain.pos[:, :-1] + np.array([r.d for r in arm.dh])[:, None] * chain.rot[:, :-1, :, 2]
    assert np.allclose(chain.joint_pos, joint, atol=1e-15)


def test_right_angles_are_exact_elementwise_as_for_one_angle():
    angles = np.array(
        [0.0, math.pi / 2, -math.pi / 2, math.pi, -math.pi, 3 * math.pi / 2, 2 * math.pi, 1.0, -2.5]
    )
    c, s = cos_sin(angles)
    for k, a in enumerate(angles):
        assert (c[k], s[k]) == exact_cos_sin(float(a))
    assert c[1] == 0.0 and s[2] == -1.0 and c[3] == -1.0
    grid = cos_sin(np.full((2, 3), -math.pi / 2))
    assert grid[0].shape == (2, 3) and np.all(grid[0] == 0.0) and np.all(grid[1] == -1.0)


def test_at_a_right_angle_joint_value_the_frames_have_no_rounding():
    q = np.radians([0.0, 0.0, 0.0, -90.0, 0.0, 0.0, 0.0])
    f = dh_frames(q, YUMI.dh)
    # every entry of every rotation is 0 or +-1 (all twists and joint values are right angles)
    rot = f[:, :3, :3]
    assert np.all(np.isin(np.abs(rot), [0.0, 1.0]))

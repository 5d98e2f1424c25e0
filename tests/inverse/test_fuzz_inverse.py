"""Fuzzing ik, arm_angle_map, best_arm_angle and escape: a ValueError naming the problem, or a valid
answer whose every solution is exact; never another exception."""

from __future__ import annotations

import math
import warnings

import numpy as np
import pinocchio as pin
from hypothesis import HealthCheck, given, settings
from hypothesis import strategies as st

import yumi_pin
import yumi_pin.errors
import yumi_pin.redundancy
from test_fuzz_api import anything

# derandomize: the same examples every run, so CI cannot land or fail on luck
FUZZ = settings(
    max_examples=40, deadline=None, derandomize=True, suppress_health_check=[HealthCheck.too_slow]
)

junk = anything  # the API fuzz's values of every kind
angle = st.floats(-4.0, 4.0, allow_nan=False)
joints = st.lists(st.floats(-3.2, 3.2, allow_nan=False), min_size=7, max_size=7)
position = st.lists(st.floats(-1e6, 1e6, allow_nan=False), min_size=3, max_size=3)


def _pose(rpy, xyz) -> np.ndarray:
    t = np.eye(4)
    t[:3, :3] = pin.rpy.rpyToMatrix(*rpy)
    t[:3, 3] = xyz
    return t


def _exact(result, pose) -> None:
    for s in result:
        assert np.allclose(yumi_pin.fk(s.q), pose, atol=1e-9)
        assert max(s.position_error, s.rotation_error, s.arm_angle_error) < 1e-10


@FUZZ
@given(
    pose=st.one_of(junk, st.lists(st.lists(st.floats(allow_nan=True), min_size=4, max_size=4), max_size=5)),
    psi=st.one_of(junk, angle),
    config=st.one_of(st.none(), junk, st.tuples(*[st.sampled_from([1, -1, 0, 2])] * 3)),
    convention=st.sampled_from(["abb", "seed", "other", 3]),
    reference=st.one_of(st.sampled_from(["z", "y", "axis1", "x"]), junk),
)
def test_ik_on_anything(pose, psi, config, convention, reference):
    with warnings.catch_warnings():
        warnings.simplefilter("error")  # a numpy warning is silent nonsense on its way
        try:
            result = yumi_pin.ik(pose, psi, convention, reference, config=config)
        except ValueError as exc:
            assert str(exc)
            return
    _exact(result, np.asarray(pose, dtype=float))


@FUZZ
@given(rpy=st.tuples(angle, angle, angle), xyz=position, psi=angle, limits=st.booleans())
def test_ik_on_any_rigid_pose(rpy, xyz, psi, limits):
    pose = _pose(rpy, np.asarray(xyz) * 1e-3)  # mm: near the arm, and far from it
    with warnings.catch_warnings():
        warnings.simplefilter("error")
        try:
            result = yumi_pin.ik(pose, psi, within_limits=limits)
        except yumi_pin.errors.RepresentationSingularityError:
            return
    _exact(result, pose)
    if not len(result):
        assert result.reason


@FUZZ
@given(q=joints, psi=angle, convention=st.sampled_from(["abb", "seed"]))
def test_ik_gives_back_any_joints(q, psi, convention):
    q = np.array(q)
    pose = yumi_pin.fk(q)
    try:
        psi = yumi_pin.arm_angle(q, convention)
        yumi_pin.redundancy.arm_angle_jacobian(q, convention)
    except yumi_pin.ArmAngleError:
        return
    g = yumi_pin.redundancy.arm_angle_geometry(q)
    if convention == "seed" and abs(g.h4 @ g.reference) < 1e-3:
        return  # the seed's angle jumps where h4 . e_r = 0 (docs/ik.md): q sits on the jump
    result = yumi_pin.ik(pose, psi, convention, within_limits=False)
    _exact(result, pose)
    near = [
        s for s in result if np.max(np.abs(np.remainder(s.q - q + math.pi, 2 * math.pi) - math.pi)) < 1e-6
    ]
    # q itself, unless q is on a continuum (q2 or q6 within 1e-8 rad of 0: the solutions at this arm
    # angle are one to within the exactness) or near a singular pose
    on_continuum = min(abs(math.remainder(q[1], 2 * math.pi)), abs(math.remainder(q[5], 2 * math.pi))) < 1e-8
    assert near or on_continuum or yumi_pin.classify(q).distance < 0.05


@settings(max_examples=10, deadline=None, derandomize=True)
@given(step=st.one_of(junk, st.floats(0.05, 0.8)), config=st.one_of(st.none(), junk))
def test_arm_angle_map_on_anything(step, config):
    pose = yumi_pin.fk(np.radians([-16.6, -8.1, -93.2, 79.1, 175.8, 37.8, 199.8]))
    try:
        m = yumi_pin.arm_angle_map(pose, config=config, step=step, singular_distance=False)
    except ValueError as exc:
        assert str(exc)
        return
    for i in m.intervals:
        assert i.start < i.end and (config is None or tuple(i.config) == tuple(config))


@settings(max_examples=15, deadline=None, derandomize=True)
@given(q=st.one_of(joints, junk), clearance=st.one_of(junk, st.floats(1e-3, 0.3)))
def test_escape_on_anything(q, clearance):
    try:
        e = yumi_pin.escape(q, clearance, other_solutions=False)
    except ValueError as exc:
        assert str(exc)
        return
    assert e.pose_error < 1e-10
    assert e.escaped == (e.singular_distance >= e.clearance)

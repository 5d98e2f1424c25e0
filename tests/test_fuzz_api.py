"""Fuzzing the API this release adds (Arm.from_dh, arm=, State, tol=): a clear ValueError naming the
problem, or a valid answer; never another exception, never silent nonsense."""

from __future__ import annotations

import math

import numpy as np
import pytest
from hypothesis import HealthCheck, given, settings
from hypothesis import strategies as st

import yumi_pin
import yumi_pin.seed
from yumi_pin import YUMI, Arm, State
from yumi_pin.arms import resolve
from yumi_pin.tolerances import MAX_TOL

FUZZ = settings(max_examples=60, deadline=None, suppress_health_check=[HealthCheck.too_slow])

anything = st.one_of(
    st.none(),
    st.booleans(),
    st.integers(-(10**20), 10**20),
    st.floats(allow_nan=True, allow_infinity=True),
    st.text(max_size=5),
    st.complex_numbers(allow_nan=False, allow_infinity=False, max_magnitude=10),
    st.lists(st.floats(allow_nan=True, allow_infinity=True), max_size=9),
)
number = st.floats(min_value=-10.0, max_value=10.0, allow_nan=False)
rows = st.lists(st.lists(number, min_size=4, max_size=4), min_size=1, max_size=9)


@FUZZ
@given(rows=st.one_of(rows, anything, st.lists(anything, max_size=9)), lower=anything, upper=anything)
def test_from_dh_builds_an_arm_or_says_why_not(rows, lower, upper):
    try:
        arm = Arm.from_dh("fuzz", rows, lower, upper)
    except ValueError as exc:
        assert str(exc)
        return
    assert arm.nq == len(rows) and np.all(arm.lower <= arm.upper)


@FUZZ
@given(rows=rows, data=st.data())
def test_any_arm_from_dh_has_a_working_model(rows, data):
    n = len(rows)
    arm = Arm.from_dh("fuzz", rows, -math.pi, math.pi)
    q = np.array(data.draw(st.lists(number, min_size=n, max_size=n)))
    state = State(q, arm)
    np.testing.assert_allclose(state.frames, arm.dh_frames(q), atol=1e-9)
    assert state.jacobian().shape == (6, n) and np.all(np.isfinite(state.jacobian("tool0")))
    with pytest.raises(ValueError, match=f"a pose must be {n} joint values"):
        State(np.zeros(n + 1), arm)


@FUZZ
@given(q=anything)
def test_state_takes_a_pose_or_says_why_not(q):
    try:
        state = State(q)
    except ValueError as exc:
        assert "pose" in str(exc)
        return
    assert state.q.shape == (7,) and np.all(np.isfinite(state.q))


@FUZZ
@given(tol=anything)
def test_classify_tolerance_is_checked(tol):
    q = yumi_pin.seed.paper_example("Fig4").q
    try:
        result = yumi_pin.classify(q, tol=tol)
    except ValueError as exc:
        message = str(exc)
        assert "tol must be a non-negative number of radians" in message or (
            "the tolerance must be at most" in message and float(tol) > MAX_TOL
        ), message
        return
    expected = yumi_pin.TOL if tol is None else float(tol)
    assert expected <= MAX_TOL
    assert result.tol == expected
    assert result.singular == (expected >= result.distance)  # Fig. 4 is 50 deg from a singular pose


@FUZZ
@given(arm=anything)
def test_arm_arguments_are_checked(arm):
    with pytest.raises(ValueError, match="arm must be an Arm or one of yumi"):
        resolve(arm if arm is not None else "none")
    if arm is not None:
        with pytest.raises(ValueError, match="arm must be an Arm"):
            yumi_pin.fk(np.zeros(7), arm=arm)


def test_both_tolerances_at_once_is_an_error():
    with pytest.raises(ValueError, match="not both"):
        yumi_pin.classify(np.zeros(7), tol=0.01, tol_deg=0.5)
    assert yumi_pin.classify(np.zeros(7), tol_deg=0.5).tol == pytest.approx(math.radians(0.5))
    assert yumi_pin.classify(np.zeros(7), tol=math.radians(0.5)).tol_deg == 0.5
    assert YUMI.within_limits(np.zeros(7))

"""The validators of :mod:`yumi_pin.validation`: one per kind of input, shared by the API and the CLI."""

from __future__ import annotations

import math

import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

from yumi_pin import validation as v


@pytest.mark.parametrize(
    ("value", "message"),
    [
        (np.zeros(7, complex), r"got complex numbers \(dtype complex128\)"),
        (np.ones(7, bool), r"got booleans \(dtype bool\)"),
        (np.array([1, 2, 3, 4, 5, 6, "7"], object), r"got Python objects \(dtype object\)"),
        (np.zeros(7, "m8[s]"), r"got time differences \(dtype timedelta64\[s\]\)"),
        (np.zeros(7, "M8[D]"), r"got dates \(dtype datetime64\[D\]\)"),
        (np.array(["1"] * 7), r"got strings"),
        ("1,2,3,4,5,6,7", "got the text"),
        (None, "got None"),
        ([[1, 2], [3]], "not a ragged list"),
        ([0.0] * 6, "7 joint values .* got 6 values"),
        ([0, 0, math.nan, 0, 0, 0, math.inf], "finite numbers, got q3=nan, q7=inf"),
        ([0, 0, 0, 0, 0, 0, 1e15], r"within \+-1e\+06 rad .* got q7=1000000000000000.0"),
    ],
)
def test_joint_vector_refuses_what_is_not_a_pose_by_name(value, message):
    with pytest.raises(ValueError, match=message):
        v.joint_vector(value, 7)


def test_joint_vector_takes_integers_and_floats_up_to_the_bound():
    np.testing.assert_array_equal(v.joint_vector(np.arange(7, dtype=np.int16), 7), np.arange(7.0))
    q = v.joint_vector([v.MAX_JOINT, -v.MAX_JOINT, 0, 0, 0, 0, 0], 7)
    assert q.dtype == float and q[0] == v.MAX_JOINT


def test_joint_stack_names_the_row():
    q = np.zeros((3, 7))
    q[2, 4] = 2e6
    with pytest.raises(ValueError, match=r"pose 2 \(0-based\): q5=2000000.0"):
        v.joint_stack(q, 7)
    with pytest.raises(ValueError, match=r"\(N, 7\) array"):
        v.joint_stack(np.zeros(7), 7)
    with pytest.raises(ValueError, match="complex"):
        v.joint_stack(np.zeros((2, 7), complex), 7)


@settings(max_examples=200, deadline=None, derandomize=True)
@given(
    direction=st.lists(st.floats(min_value=-1, max_value=1), min_size=3, max_size=3).filter(
        lambda d: max(map(abs, d)) > 1e-3
    ),
    exponent=st.integers(-300, 300),
)
def test_a_direction_is_the_same_at_any_length(direction, exponent):
    """Scale first: 1e-300 and 1e300 times a vector normalise to the same unit vector."""
    d = np.array(direction)
    expected = d / np.linalg.norm(d)
    scaled = v.direction(d * 10.0**exponent)
    np.testing.assert_allclose(scaled, expected, atol=1e-15)
    assert np.linalg.norm(scaled) == pytest.approx(1.0, abs=1e-15)


@pytest.mark.parametrize(
    ("value", "message"),
    [
        ([0, 0, 0], "zero vector"),
        ([1, 0, math.nan], "3 finite numbers"),
        ([1, 0], "3 finite numbers"),
        ([1j, 0, 0], "complex"),
        ("x", "the text"),
    ],
)
def test_bad_directions_are_named(value, message):
    with pytest.raises(ValueError, match=message):
        v.direction(value, "a reference direction")


@pytest.mark.parametrize("bad", [math.nan, math.inf, -1.0, True, "1", 1j, None, [1.0], np.array([0.1, 0.2])])
def test_tolerances_and_lengths(bad):
    with pytest.raises(ValueError, match="tol must be a"):
        v.positive(bad, "tol", "radians")
    with pytest.raises(ValueError, match="rtol must be a relative tolerance"):
        v.relative(bad, "rtol")
    assert v.positive(np.float32(0.5), "tol", "radians") == 0.5
    assert v.non_negative(0, "tol", "radians") == 0.0
    with pytest.raises(ValueError, match="from 0 up to 1"):
        v.relative(1.0)


def test_step_floors_and_whole_numbers():
    with pytest.raises(ValueError, match=r"max_step must be a finite number of at least 0\.0001 radians"):
        v.at_least(1e-300, 1e-4, "max_step", "radians")
    assert v.at_least(1e-4, 1e-4, "max_step", "radians") == 1e-4
    for bad in (True, 1.5, "3", -1, 10**9, None):
        with pytest.raises(ValueError, match="max_iter must be a whole number from 1 to 100"):
            v.whole(bad, "max_iter", 1, 100)
    assert v.whole(np.int64(7), "max_iter", 1, 100) == 7 and v.whole(7.0, "max_iter", 1, 100) == 7

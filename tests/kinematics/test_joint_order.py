"""ABB's joint order: from_abb and to_abb (one pose, stacks), the arm's vendor order, RAPID's field
names, and the same permutation as the jointtarget parser; every mistake a ValueError."""

from __future__ import annotations

import math
import warnings

import numpy as np
import pytest
from hypothesis import HealthCheck, given, settings
from hypothesis import strategies as st

import yumi_pin
import yumi_pin.errors
import yumi_pin.kinematics
from test_fuzz_api import anything
from yumi_pin import IIWA, YUMI, Arm, State
from yumi_pin.inverse.rapid import format_jointtarget, parse_jointtarget
from yumi_pin.kinematics import from_abb, to_abb
from yumi_pin.kinematics.joints import AbbJoints, abb_axis_names, from_abb_order, to_abb_order

FUZZ = settings(
    max_examples=60, deadline=None, derandomize=True, suppress_health_check=[HealthCheck.too_slow]
)
angle = st.floats(-10.0, 10.0, allow_nan=False)
SEVEN = list(range(1, 8))


def _arm(vendor_axes, n: int = 7) -> Arm:
    """An arm of ``n`` joints with the vendor's axis numbers ``vendor_axes`` (default 1..n)."""
    rows = [(0.0, 0.1 * (i % 2), 0.05, (-1) ** i * math.pi / 2) for i in range(n)]
    return Arm.from_dh("custom", rows, -3, 3, vendor_axes=vendor_axes)


def test_yumi_in_abb_order_by_hand():
    # q1..q7 = 1..7 deg: ABB axes 1..6 are q1 q2 q4 q5 q6 q7, eax_a (axis 7) is q3
    q = np.radians(SEVEN)
    axes, eax_a = to_abb(q)
    np.testing.assert_array_equal(np.degrees(axes).round(12), [1, 2, 4, 5, 6, 7])
    assert isinstance(eax_a, float) and math.degrees(eax_a) == pytest.approx(3)
    np.testing.assert_array_equal(from_abb(np.radians([1, 2, 4, 5, 6, 7]), np.radians(3)), q)
    assert YUMI.vendor_order == (0, 1, 3, 4, 5, 6, 2)
    assert abb_axis_names() == ("rax_1", "rax_2", "rax_3", "rax_4", "rax_5", "rax_6", "eax_a")
    np.testing.assert_array_equal(to_abb_order(q), np.radians([1, 2, 4, 5, 6, 7, 3]))
    # the named tuple says what each part is, and unpacks into from_abb
    found = to_abb(q)
    assert isinstance(found, AbbJoints) and found.eax_a == eax_a
    np.testing.assert_array_equal(from_abb(*found), q)
    assert yumi_pin.kinematics.from_abb is from_abb and "to_abb" in yumi_pin.kinematics.__all__


def test_the_same_permutation_as_a_rapid_jointtarget(random_poses):
    # one source of truth: the jointtarget's fields rax_1..rax_6, eax_a are to_abb's parts
    for q in random_poses(20):
        text = format_jointtarget(q)
        robax, extax = (g.strip("[]").split(",") for g in text[1:-1].split("],["))
        axes, eax_a = to_abb(q)
        np.testing.assert_allclose(np.radians([float(v) for v in robax]), axes, atol=1e-12)
        assert math.radians(float(extax[0])) == pytest.approx(eax_a, abs=1e-12)
        np.testing.assert_allclose(parse_jointtarget(text).q, from_abb(axes, eax_a), atol=1e-12)


def test_stacks(random_poses):
    q = random_poses(50)
    axes, eax_a = to_abb(q)
    assert axes.shape == (50, 6) and eax_a.shape == (50,)
    np.testing.assert_array_equal(from_abb(axes, eax_a), q)
    for i in (0, 17, 49):  # pose by pose, the same
        one = to_abb(q[i])
        np.testing.assert_array_equal(one.axes_1_to_6, axes[i])
        assert one.eax_a == eax_a[i]
    empty = from_abb(np.zeros((0, 6)), np.zeros(0))
    assert empty.shape == (0, 7)
    np.testing.assert_array_equal(from_abb_order(to_abb_order(q)), q)


def test_a_state_and_python_numbers():
    state = State(np.radians([10, 20, 30, 40, 50, 60, 70]))
    axes, eax_a = to_abb(state)
    np.testing.assert_allclose(np.degrees(axes), [10, 20, 40, 50, 60, 70])
    assert math.degrees(eax_a) == pytest.approx(30)
    q = from_abb([0, 1, 2, 3, 4, 5], 6)  # lists and ints are numbers too
    assert q.dtype == float and q.tolist() == [0, 1, 6, 2, 3, 4, 5]
    with pytest.raises(yumi_pin.errors.ArmMismatchError):
        to_abb(state, arm=IIWA)


@FUZZ
@given(q=st.lists(angle, min_size=7, max_size=7), n=st.integers(1, 4))
def test_round_trips(q, n):
    stack = np.tile(q, (n, 1)) + np.arange(n)[:, None]
    for arm in (YUMI, IIWA):
        np.testing.assert_array_equal(from_abb(*to_abb(stack, arm=arm), arm=arm), stack)
        np.testing.assert_array_equal(from_abb(*to_abb(stack[0], arm=arm), arm=arm), stack[0])
        np.testing.assert_array_equal(to_abb_order(from_abb_order(stack, arm=arm), arm=arm), stack)


def test_an_arm_numbered_like_its_vendor_is_the_identity(random_poses):
    q = random_poses(5)
    assert IIWA.vendor_order == tuple(range(7))
    axes, eax_a = to_abb(q, arm=IIWA)
    np.testing.assert_array_equal(np.column_stack([axes, eax_a]), q)
    np.testing.assert_array_equal(from_abb(q[:, :6], q[:, 6], arm=IIWA), q)


def test_six_and_fewer_axes_have_no_eax_a():
    six = _arm(None, 6)
    q = np.arange(6) / 10
    assert to_abb(q, arm=six) == (pytest.approx(q), None)
    np.testing.assert_array_equal(from_abb(q, arm=six), q)
    with pytest.raises(ValueError, match="no axis 7: leave out eax_a"):
        from_abb(q, 0.5, arm=six)
    four = _arm((2, 1, 4, 3), 4)  # a vendor that numbers the first two joints the other way round
    np.testing.assert_array_equal(from_abb([10, 20, 30, 40], arm=four), [20, 10, 40, 30])
    assert abb_axis_names(four) == ("rax_1", "rax_2", "rax_3", "rax_4")


def test_arms_without_an_abb_order():
    gap = _arm((1, 2, 3, 4, 5, 6, 8))  # unique vendor numbers, but not 1..7
    with pytest.raises(ValueError, match=r"no vendor axis order: its vendor axis numbers are \[1, 2, .*8\]"):
        gap.vendor_order  # noqa: B018
    for call in (lambda: to_abb(np.zeros(7), arm=gap), lambda: from_abb(np.zeros(6), 0.0, arm=gap)):
        with pytest.raises(ValueError, match="no vendor axis order"):
            call()
    eight = _arm(None, 8)
    with pytest.raises(ValueError, match=r"take ABB axes 1\.\.6 and eax_a; the arm 'custom' has 8 axes"):
        to_abb(np.zeros(8), arm=eight)
    assert abb_axis_names(eight)[6:] == ("eax_a", "eax_b")  # the whole-vector form still works
    np.testing.assert_array_equal(to_abb_order(np.arange(8.0), arm=eight), np.arange(8.0))


@pytest.mark.parametrize(
    ("axes", "eax_a", "message"),
    [
        (np.zeros(7), 0.0, r"axes_1_to_6 must be 6 ABB axes 1..6 \(rax_1, .*got shape \(7,\)"),
        (np.zeros((2, 2, 6)), np.zeros((2, 2)), r"or an \(N, 6\) stack of them; got shape \(2, 2, 6\)"),
        (np.zeros(6), None, "the arm 'yumi' has an axis 7: give eax_a"),
        (np.zeros(6), [0.0, 1.0], r"eax_a must be one number to go with axes_1_to_6 of shape \(6,\)"),
        (np.zeros((3, 6)), 0.0, r"eax_a must be \(3,\) numbers, one per pose,"),
        ([0, 0, math.nan, 0, 0, 0], 0.0, r"axes_1_to_6\[2\] \(rax_3\) is nan: joint values must be finite"),
        (np.zeros(6), math.inf, "eax_a is inf"),
        (np.ones((2, 6)), [0, -math.inf], r"eax_a\[1\] is -inf"),
        (np.ones(6) * 1j, 0.0, "axes_1_to_6 must be real numbers .*complex128"),
        (np.zeros(6), 1j, "eax_a must be real numbers .*complex128"),
        ([None] * 6, 0.0, "dtype object"),
        (["1"] * 6, 0.0, "dtype <U1"),  # np.asarray(..., dtype=float) would take it
        ([True] * 6, 0.0, "dtype bool"),
        ([[1, 2], [3]], 0.0, "must be an array of numbers"),
    ],
)
def test_from_abb_says_what_is_wrong(axes, eax_a, message):
    with pytest.raises(ValueError, match=message):
        from_abb(axes, eax_a)


@pytest.mark.parametrize(
    ("q", "message"),
    [
        (np.zeros(6), r"q must be 7 joint values \(q1..q7\), or an \(N, 7\) stack of them; got shape \(6,\)"),
        (np.zeros((2, 7)) * [1, 1, 1, 1, 1, math.nan, 1], r"q\[0, 5\] \(q6\) is nan"),
        (np.ones(7) * 1j, "q must be real numbers .*complex128"),
        (7.0, r"got shape \(\)"),
    ],
)
def test_to_abb_says_what_is_wrong(q, message):
    with pytest.raises(ValueError, match=message):
        to_abb(q)


@FUZZ
@given(
    axes=st.one_of(anything, st.lists(anything, max_size=7)),
    eax_a=anything,
    arm=st.sampled_from([YUMI, IIWA]),
)
def test_from_abb_on_anything(axes, eax_a, arm):
    with warnings.catch_warnings():
        warnings.simplefilter("error")  # a numpy warning (a dropped imaginary part) is silent nonsense
        try:
            q = from_abb(axes, eax_a, arm=arm)
        except ValueError as exc:
            assert str(exc) and "\n" not in str(exc)
            return
    assert q.shape == (7,) and np.all(np.isfinite(q))
    np.testing.assert_array_equal(from_abb(*to_abb(q, arm=arm), arm=arm), q)


@FUZZ
@given(q=st.one_of(anything, st.lists(anything, max_size=8)))
def test_to_abb_on_anything(q):
    with warnings.catch_warnings():
        warnings.simplefilter("error")
        try:
            axes, eax_a = to_abb(q)
        except ValueError as exc:
            assert str(exc) and "\n" not in str(exc)
            return
    assert axes.shape == (6,) and isinstance(eax_a, float)

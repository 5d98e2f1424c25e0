"""Fuzzing the batch API: any input gives a clear ValueError naming the problem or a valid answer."""

from __future__ import annotations

import numpy as np
from hypothesis import HealthCheck, given, settings
from hypothesis import strategies as st
from hypothesis.extra import numpy as hnp

import yumi_pin as y
from yumi_pin.batch import check_path, classify_batch, clearance, screen

FUZZ = settings(
    max_examples=60, deadline=None, suppress_health_check=[HealthCheck.too_slow], derandomize=True
)

values = st.one_of(
    st.floats(allow_nan=True, allow_infinity=True),
    st.floats(-4, 4),
    st.sampled_from([0.0, 1e300, -1e300, 5e-324, np.pi]),
)
stacks = st.one_of(
    hnp.arrays(float, st.tuples(st.integers(0, 6), st.sampled_from([7, 7, 7, 6, 8])), elements=values),
    hnp.arrays(float, st.tuples(st.integers(1, 3)), elements=values),
    hnp.arrays(float, st.tuples(st.integers(1, 2), st.integers(1, 2), st.just(7)), elements=values),
    st.lists(st.lists(st.one_of(values, st.text(max_size=2), st.none()), max_size=8), max_size=3),
    st.one_of(st.none(), st.text(max_size=4), st.booleans(), st.integers()),
)
options = st.fixed_dictionaries(
    {},
    optional={
        "tol": st.one_of(st.none(), values, st.text(max_size=2)),
        "engine": st.sampled_from(["auto", "numba", "numpy", "fast", ""]),
        "chunk": st.one_of(st.integers(-2, 5), st.floats(0, 3), st.none(), st.booleans()),
    },
)


def ndim(q) -> int:
    try:
        return np.ndim(q)
    except ValueError:  # ragged
        return -1


def _check(fn, q, kwargs):
    try:
        out = fn(q, **kwargs)
    except ValueError as exc:
        text = str(exc)
        assert text and "\n" not in text
        assert any(word in text for word in ("pose", "tol", "engine", "chunk", "stack", "joint", "t ")), text
        return None
    return out


@FUZZ
@given(q=stacks, kwargs=options)
def test_screen_and_clearance(q, kwargs):
    flags = _check(screen, q, kwargs)
    if flags is None:
        return
    n = 1 if ndim(q) == 1 else len(q)
    assert np.shape(flags) == (() if ndim(q) == 1 else (n,))
    rest = {k: v for k, v in kwargs.items() if k != "tol"}
    c = _check(clearance, q, rest)
    assert c is not None and np.all(np.asarray(c) >= 0) and np.all(np.isfinite(c))


@settings(max_examples=25, deadline=None, suppress_health_check=[HealthCheck.too_slow], derandomize=True)
@given(q=stacks, kwargs=options)
def test_classify_batch_and_check_path(q, kwargs):
    if ndim(q) == 2 and len(q) > 3:
        q = q[:3]  # the full analysis of a flagged pose takes a while
    kwargs.pop("chunk", None)
    result = _check(classify_batch, q, kwargs)
    if result is not None:
        assert len(result) == (1 if ndim(q) == 1 else len(q))
        assert set(np.unique(result.rank)) <= {3, 4, 5, 6}
    if ndim(q) == 2:
        report = _check(check_path, q, kwargs)
        if report is not None:
            assert len(report) == len(q)


@FUZZ
@given(q=stacks)
def test_batched_kinematics(q):
    if ndim(q) != 2:
        return
    for fn in (y.fk, y.jacobian, y.arm_angle, y.config_label):
        out = _check(fn, q, {})
        if out is not None:
            assert len(out) == len(q)

"""Figures below what the computation resolves are reported as 0.0 (yumi_pin.resolution)."""

from __future__ import annotations

import math

import numpy as np

from yumi_pin.resolution import resolved


def test_a_figure_below_its_floor_is_zero_and_one_above_it_is_kept():
    assert resolved(3.6e-17, 1e-12) == 0.0 and isinstance(resolved(3.6e-17, 1e-12), float)
    assert resolved(-2e-13, 1e-12) == 0.0 and math.copysign(1.0, resolved(-2e-13, 1e-12)) == 1.0
    assert resolved(1e-12, 1e-12) == 1e-12 and resolved(-0.5, 1e-12) == -0.5


def test_arrays_keep_their_shape_and_nan_stays_nan():
    values = np.array([[1e-17, -1e-16, 2.0], [np.nan, -3e-12, 0.0]])
    out = resolved(values, 1e-12)
    assert out.shape == values.shape and out is not values
    np.testing.assert_array_equal(out, [[0.0, 0.0, 2.0], [np.nan, -3e-12, 0.0]])
    assert not np.signbit(out[0, 1]) and values[0, 0] == 1e-17  # no negative zero; the input is untouched

"""The seed's example poses shipped as package data."""

from __future__ import annotations

import numpy as np
import pytest

from yumi_pin.seed import paper_example, paper_examples


def test_all_examples_are_there():
    cases = [ex.case for ex in paper_examples()]
    table2 = ["A1a", "A1b", "A1c", "A2a", "A2b", "A3a", "A3b", "A3c", "A4a", "A4b"]
    table3 = ["B1a", "B1b", "B1c", "B2a", "B2b", "B3a", "B3b", "B3c", "B4a", "B4b", "B4c"]
    assert cases == [*table2, *table3, "C", "Fig4"]
    for ex in paper_examples():
        assert ex.category == (ex.case[0] if ex.case != "Fig4" else "none")
        assert ex.singular == (ex.case != "Fig4")
        assert len(ex.q_deg) == 7
        np.testing.assert_allclose(np.degrees(ex.q), ex.q_deg)


def test_values_match_the_seed():
    # Spot checks against the seed's Tables 2-3 and Fig. 4 caption.
    assert paper_example("A2a").q_deg == (30, 0, 0, -66.52, 90, 90, 30)
    assert paper_example("B3b").q_deg == (30, -34.93, 51.72, 0, -85.71, 0, 30)
    assert paper_example("C").q_deg == (30, 30, 0, -71.42, 0, 30, 30)
    assert paper_example("Fig4").q_deg == (30, -89.48, 17.32, -62.73, 122, 80.72, 30)
    assert paper_example("A1b").q_deg == paper_example("B1b").q_deg  # the same condition
    assert paper_example("a3c").case == "A3c"
    assert "regulus" in paper_example("B3c").condition


def test_category_a_has_q2_zero_and_b_has_q6_zero():
    for ex in paper_examples():
        if ex.category == "A":
            assert ex.q_deg[1] == 0
        if ex.category == "B":
            assert ex.q_deg[5] == 0


def test_unknown_case():
    with pytest.raises(ValueError, match=r"no example pose for case 'Z9'.*A1a, A1b"):
        paper_example("Z9")

"""The main job: the seed's examples, classified, and the singular-value measure."""

from __future__ import annotations

from yumi_pin import classify
from yumi_pin.kinematics import singular_value_ratio
from yumi_pin.seed import paper_examples, tables


def test_one_row_per_example_in_order():
    rows = tables()
    assert [r.case for r in rows] == [ex.case for ex in paper_examples()]
    for row, ex in zip(rows, paper_examples(), strict=True):
        assert row.q_deg == ex.q_deg
        assert row.condition == ex.condition
        assert row.sv_ratio == singular_value_ratio(ex.q)
        result = classify(ex.q)
        assert (row.rank, row.cases, row.distance_deg) == (
            result.rank,
            result.cases,
            result.distance_deg,
        )
        assert set(row.to_dict()) == {
            "case",
            "category",
            "seed_rank",
            "condition",
            "q_deg",
            "sv_ratio",
            "rank",
            "cases",
            "distance_deg",
            "agrees",
        }


def test_every_example_agrees_with_the_seed():
    rows = tables()
    assert all(r.agrees for r in rows), [r.case for r in rows if not r.agrees]
    both = {r.case: r.cases for r in rows}
    assert both["A1b"] == both["B1b"] == ("A1b", "B1b")


def test_a_tighter_tolerance_makes_rows_disagree():
    # A1c's printed pose is 0.257 deg from the pose where L2 = L7: at 0.2 deg it is not in its case
    rows = {r.case: r for r in tables(tol_deg=0.2)}
    assert not rows["A1c"].agrees and not rows["B4c"].agrees
    assert rows["A1a"].agrees and rows["Fig4"].agrees


def test_singular_examples_are_far_closer_to_singular_than_fig4():
    rows = {r.case: r for r in tables()}
    fig4 = rows.pop("Fig4").sv_ratio
    assert all(r.sv_ratio < fig4 / 10 for r in rows.values())

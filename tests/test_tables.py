"""The main job: the seed's examples with the singular-value measure."""

from __future__ import annotations

from yumi_pin import paper_examples, singular_value_ratio, tables


def test_one_row_per_example_in_order():
    rows = tables()
    assert [r.case for r in rows] == [ex.case for ex in paper_examples()]
    for row, ex in zip(rows, paper_examples(), strict=True):
        assert row.q_deg == ex.q_deg
        assert row.condition == ex.condition
        assert row.sv_ratio == singular_value_ratio(ex.q)
        assert set(row.to_dict()) == {"case", "category", "seed_rank", "condition", "q_deg", "sv_ratio"}


def test_singular_examples_are_far_closer_to_singular_than_fig4():
    rows = {r.case: r for r in tables()}
    fig4 = rows.pop("Fig4").sv_ratio
    assert all(r.sv_ratio < fig4 / 10 for r in rows.values())

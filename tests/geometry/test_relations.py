"""Line geometry of dependent lines, on constructed lines and in metres or millimetres."""

from __future__ import annotations

import numpy as np
import pytest

from yumi_pin.geometry import Line, describe, transversals


def line(d, p) -> Line:
    d = np.asarray(d, dtype=float)
    return Line(direction=d / np.linalg.norm(d), point=np.asarray(p, dtype=float))


def test_coincident():
    rel = describe((1, 3), [line([0, 0, 1], [1, 2, 0]), line([0, 0, -1], [1, 2, 5])])
    assert rel.kind == "coincident" and rel.text == "L1, L3 coincide"
    assert describe((1, 3), [line([0, 0, 1], [1, 2, 0]), line([0, 0, 1], [1, 2.1, 0])]).kind == "dependent"


def test_three_lines():
    parallel = [line([1, 0, 0], [0, y, 0]) for y in (0, 1, 3)]
    rel = describe((2, 4, 7), parallel)
    assert rel.kind == "parallel and coplanar"
    assert abs(rel.planes["P"].normal @ [0, 0, 1]) == pytest.approx(1)
    pencil = [line([np.cos(a), np.sin(a), 0], [1, 1, 2]) for a in (0.1, 1.0, 2.0)]
    rel = describe((2, 5, 7), pencil)
    assert rel.kind == "concurrent and coplanar"
    np.testing.assert_allclose(rel.points["common point"], [1, 1, 2], atol=1e-12)


def test_four_lines():
    coplanar = [line([np.cos(a), np.sin(a), 0], [a, 2 * a, 0]) for a in (0.1, 1.0, 2.0, 2.5)]
    assert describe((1, 3, 5, 7), coplanar).kind == "coplanar"
    # two pencils: L_a, L_b through A in the plane z = 0, L_c, L_d through B in the plane x = 0, with
    # A and B on the common line of the two planes (the y axis)
    a, b = np.array([0, 0.0, 0]), np.array([0, 1.0, 0])
    pencils = [line([1, 0, 0], a), line([1, 1, 0], a), line([0, 1, 1], b), line([0, 0, 1], b)]
    rel = describe((2, 3, 5, 6), pencils)
    assert rel.kind == "two planar pencils with a common line"
    np.testing.assert_allclose(sorted([rel.points["A"][1], rel.points["B"][1]]), [0, 1], atol=1e-12)
    np.testing.assert_allclose(abs(rel.lines["AB"].direction @ [0, 1, 0]), 1, atol=1e-12)
    # a regulus: four rulings of the hyperboloid x^2 + y^2 - z^2 = 1
    rulings = [line([-np.sin(t), np.cos(t), 1], [np.cos(t), np.sin(t), 0]) for t in (0.0, 1.0, 2.0, 4.0)]
    assert describe((2, 3, 4, 7), rulings).kind == "belong to a regulus"


def meets(a: Line, b: Line) -> float:
    """The reciprocal product of two lines: zero when they meet (or are parallel)."""
    return float(a.direction @ b.moment + b.direction @ a.moment)


def test_regulus_transversals_meet_all_four_lines():
    rulings = [line([-np.sin(t), np.cos(t), 1], [np.cos(t), np.sin(t), 0]) for t in (0.0, 1.0, 2.0, 4.0)]
    rel = describe((2, 3, 4, 7), rulings)
    assert sorted(rel.lines) == ["T1", "T2", "T3"]
    for t in rel.lines.values():
        assert all(abs(meets(t, ln)) < 1e-9 for ln in rulings)
        # the opposite regulus of x^2 + y^2 - z^2 = 1: every point of a transversal is on it
        for s in (-2.0, 0.5, 3.0):
            x, y, z = t.point + s * t.direction
            assert x * x + y * y - z * z == pytest.approx(1, abs=1e-9)
    points = np.array([t.point for t in rel.lines.values()])
    assert np.min(np.linalg.norm(points[1:] - points[:-1], axis=1)) > 0.1  # three different lines


@pytest.mark.parametrize("case", ["A3b", "B3b", "B3c"])
def test_the_seeds_reguli_come_with_transversals(case):
    from yumi_pin import classify, joint_axes
    from yumi_pin.seed import paper_example

    c = classify(paper_example(case).q)
    reguli = [r for r in c.relations if r.kind == "belong to a regulus"]
    axes = joint_axes(c.nearest)
    assert reguli
    for rel in reguli:
        assert len(rel.lines) == 3
        for t in rel.lines.values():
            assert all(abs(meets(t, axes[i - 1])) < 1e-6 for i in rel.axes)  # metres; exact pose


def test_five_lines_meet_two_lines():
    la, lb = line([0, 0, 1], [0, 0, 0]), line([1, 0, 0], [0, 1, 2])  # skew: 1 apart along y
    rng = np.random.default_rng(3)
    five = []
    for _ in range(5):  # lines through a point of La and a point of Lb
        p, r = la.point + rng.normal() * la.direction, lb.point + rng.normal() * lb.direction
        five.append(line(r - p, p))
    rel = describe((2, 3, 4, 5, 6), five)
    assert rel.kind == "concurrent with two skew lines"
    for found in rel.lines.values():
        same = [abs(abs(found.direction @ ref.direction) - 1) < 1e-9 for ref in (la, lb)]
        assert any(same)
        for ln in five:  # it meets every line
            assert abs(found.direction @ ln.moment + ln.direction @ found.moment) < 1e-9
    assert len(transversals(five)) == 2


def test_millimetres_give_the_same_relations():
    a, b = np.array([0, 0.0, 0]), np.array([0, 0.3, 0])
    pencils = [line([1, 0, 0], a), line([1, 1, 0], a), line([0, 1, 1], b), line([0, 0, 1], b)]
    metres = describe((2, 3, 5, 6), pencils)
    mm = describe((2, 3, 5, 6), [Line(ln.direction, ln.point * 1000) for ln in pencils])
    assert metres.kind == mm.kind
    np.testing.assert_allclose(mm.points["B"], metres.points["B"] * 1000, atol=1e-9)


def test_to_dict_is_json_ready():
    rel = describe((1, 3), [line([0, 0, 1], [1, 2, 0]), line([0, 0, 1], [1, 2, 4])])
    d = rel.to_dict()
    assert d["axes"] == [1, 3] and d["kind"] == "coincident"
    assert d["lines"]["common line"]["point"] == [1.0, 2.0, 0.0]

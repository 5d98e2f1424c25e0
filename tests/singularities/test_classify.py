"""Kinematic singularity classification: the seed's Tables 2-3 and C, combinations, unlisted poses."""

from __future__ import annotations

import math

import numpy as np
import pytest

from yumi_pin import YUMI, classify, jacobian, joint_axes, within_limits
from yumi_pin.kinematics import dimensionless_jacobian
from yumi_pin.seed import UNLISTED_SINGULAR_DEG, paper_example, paper_examples
from yumi_pin.singularities import balanced_screws, circuits, jacobian_minor, nearest_singular, screw_rank

SINGULAR = [ex for ex in paper_examples() if ex.singular]
CASES = YUMI.cases.as_dict()
CASE_KINDS = {c.name: c.kinds for c in YUMI.cases}
UNLISTED_DEG = UNLISTED_SINGULAR_DEG["generic"]  # docs/sources.md


@pytest.mark.parametrize("ex", SINGULAR, ids=lambda ex: ex.case)
def test_every_example_is_in_its_case(ex):
    result = classify(ex.q)
    assert result.singular and result.listed
    assert result.rank == ex.rank == 5
    assert ex.case in result.cases
    if ex.case in ("A1b", "B1b"):
        assert result.cases == ("A1b", "B1b")
    assert result.distance_deg <= 0.3
    # the pose classified is exactly singular, and the case's two circuits are circuits there
    assert screw_rank(dimensionless_jacobian(result.nearest, angular_first=True)) == 5
    first, second = CASES[ex.case]
    assert first in result.circuits and second in result.circuits


@pytest.mark.parametrize("ex", SINGULAR, ids=lambda ex: ex.case)
def test_the_30_degree_entries_are_arbitrary(ex, rng):
    # the seed's footnote: each joint value of +-30 deg can be replaced with an arbitrary value
    arbitrary = [i for i, v in enumerate(ex.q_deg) if abs(v) == 30]
    assert 0 in arbitrary and 6 in arbitrary
    for _ in range(3):
        q = ex.q.copy()
        q[arbitrary] = rng.uniform(-math.pi, math.pi, len(arbitrary))
        result = classify(q)
        assert result.singular and ex.case in result.cases, (np.degrees(q), result.cases)


def test_fig4_is_not_singular():
    result = classify(paper_example("Fig4").q)
    assert not result.singular and result.rank == 6 and result.cases == ()
    # a regular pose makes no claim about the catalogue: not listed: false, which reads as unlisted
    assert result.listed is None and result.to_dict()["listed"] is None
    assert result.distance_deg > 5  # several degrees from any singular pose
    assert result.lost_motion == ()


@pytest.mark.parametrize(
    ("q_deg", "labels"),
    [
        ((30, 0, 30, -90, 30, 0, 30), {"A1a", "A1b"}),  # L1 = L3 = L5 = L7
        ((30, 0, 110.57, -107.81, 69.27, 0, 30), {"A1b", "A4a"}),  # A4a's example with q6 = 0
        ((30, 0, 99.09, 34.29, -80.53, 0, 30), {"A1b", "A3a"}),  # A3a's example with q6 = 0
    ],
    ids=["A1a+A1b", "A1b+A4a", "A1b+A3a"],
)
def test_combinations_have_rank_4(q_deg, labels):
    result = classify(np.radians(q_deg))
    assert result.rank == 4
    assert labels <= set(result.cases)
    assert len(result.lost_motion) == 2
    # every label reported holds at the pose classified
    for name in result.cases:
        assert all(c in result.circuits for c in CASES[name])
    assert screw_rank(dimensionless_jacobian(result.nearest, angular_first=True)) == 4


def test_unlisted_singular_pose():
    result = classify(np.radians(UNLISTED_DEG))
    assert result.singular and result.rank == 5
    assert result.listed is False and result.cases == ()
    assert result.circuits and all(len(c) == 6 for c in result.circuits)
    assert all(r.kind == "belong to a linear complex" for r in result.relations)
    assert result.to_dict()["listed"] is False


def test_random_poses_are_regular(random_poses):
    for q in random_poses(1000):
        result = classify(q)
        assert not result.singular, np.degrees(q)
        assert result.rank == 6 and result.cases == () and result.circuits == ()


@pytest.mark.parametrize("ex", SINGULAR, ids=lambda ex: ex.case)
def test_the_geometry_is_the_seeds(ex):
    result = classify(ex.q)
    first, second = CASES[ex.case]
    kinds = {r.axes: r for r in result.relations}
    assert (kinds[first].kind, kinds[second].kind) == CASE_KINDS[ex.case]
    axes = joint_axes(result.nearest)
    for rel in result.relations:
        lines = [axes[i - 1] for i in rel.axes]
        _check_relation(rel, lines)
    if ex.case in ("A3a", "B3a"):  # the seed: L2 and L6 meet at A, L3 and L5 at B
        _check_pencils(kinds[second], axes, (2, 6), (3, 5))
    if ex.case == "A3c":  # L2 and L6 meet at A, L5 and L7 at B
        _check_pencils(kinds[second], axes, (2, 6), (5, 7))


def _on_line(point, ln) -> bool:
    return np.linalg.norm(np.cross(point - ln.point, ln.direction)) < 1e-9


def _meets(a, b) -> bool:
    return abs(a.direction @ b.moment + b.direction @ a.moment) < 1e-9


def _check_relation(rel, lines):
    if rel.kind == "coincident":
        assert all(_on_line(ln.point, lines[0]) for ln in lines)
        assert abs(abs(lines[0].direction @ lines[1].direction) - 1) < 1e-12
    if rel.kind in ("parallel and coplanar", "concurrent and coplanar", "coplanar"):
        plane = rel.planes["P"]
        for ln in lines:
            assert (
                abs(ln.direction @ plane.normal) < 1e-9
                and abs((ln.point - plane.point) @ plane.normal) < 1e-9
            )
    if rel.kind == "parallel and coplanar":
        assert all(np.linalg.norm(np.cross(lines[0].direction, ln.direction)) < 1e-9 for ln in lines)
    if rel.kind == "concurrent and coplanar":
        assert all(_on_line(rel.points["common point"], ln) for ln in lines)
    if rel.kind == "concurrent with two skew lines":
        assert rel.lines  # at least one transversal at a finite place
        for transversal in rel.lines.values():
            assert all(_meets(transversal, ln) for ln in lines)
        if len(rel.lines) == 2:
            la, lb = rel.lines.values()
            assert not _meets(la, lb) or np.linalg.norm(np.cross(la.direction, lb.direction)) < 1e-9
    if rel.kind == "belong to a regulus":
        s = np.array([ln.plucker for ln in lines]).T
        assert np.linalg.matrix_rank(balanced_screws(s), tol=1e-8) == 3


def _check_pencils(rel, axes, pair_a, pair_b):
    assert rel.kind == "two planar pencils with a common line"
    a, b = rel.points["A"], rel.points["B"]
    pairs = {frozenset(pair_a), frozenset(pair_b)}
    found = {
        frozenset(i for i in rel.axes if _on_line(a, axes[i - 1])),
        frozenset(i for i in rel.axes if _on_line(b, axes[i - 1])),
    }
    assert found == pairs
    line_ab = rel.lines["AB"]
    for plane in rel.planes.values():
        assert abs(line_ab.direction @ plane.normal) < 1e-9 and abs((a - plane.point) @ plane.normal) < 1e-9


@pytest.mark.parametrize("ex", [paper_example(c) for c in ("A2a", "B3c", "C")], ids=lambda ex: ex.case)
def test_q1_and_q7_do_not_matter(ex):
    base = classify(ex.q)
    for q1, q7 in ((-2.0, 1.0), (2.9, -3.0)):
        q = ex.q.copy()
        q[0], q[6] = q1, q7
        other = classify(q)
        assert (other.rank, other.cases, other.circuits) == (base.rank, base.cases, base.circuits)
        assert other.distance_deg == pytest.approx(base.distance_deg, abs=1e-9)
        np.testing.assert_allclose(other.nearest[1:6], base.nearest[1:6], atol=1e-9)
        assert (other.nearest[0], other.nearest[6]) == pytest.approx((q1, q7), abs=1e-12)


@pytest.mark.parametrize("ex", SINGULAR, ids=lambda ex: ex.case)
def test_units_do_not_matter(ex):
    x = classify(ex.q).nearest
    metres = dimensionless_jacobian(x, length=1.0, angular_first=True)  # moments in metres
    millimetres = metres.copy()
    millimetres[3:] *= 1000
    assert (
        circuits(millimetres) == circuits(metres) == circuits(dimensionless_jacobian(x, angular_first=True))
    )
    assert screw_rank(millimetres) == screw_rank(metres) == 5


def test_lost_motion_is_reciprocal_to_every_joint_screw():
    poses = [ex.q for ex in SINGULAR] + [np.radians([30, 0, 30, -90, 30, 0, 30])]  # the last has rank 4
    for q in poses:
        result = classify(q)
        assert len(result.lost_motion) == 6 - result.rank
        j = jacobian(result.nearest)  # [linear; angular] about the base origin
        for w in result.lost_motion:
            # power of the wrench on every joint twist: force . v + moment . omega = 0
            assert np.max(np.abs(j.T @ w.vector)) < 1e-9
            if w.axis is not None:
                moment_from_axis = np.cross(w.axis.point, w.force) + w.pitch * w.force
                np.testing.assert_allclose(moment_from_axis, w.moment, atol=1e-12)


def test_result_interface():
    result = classify(paper_example("A2b").q)
    d = result.to_dict()
    for key in (
        "rank",
        "singular",
        "cases",
        "listed",
        "circuits",
        "conditions",
        "distance_deg",
        "nearest",
        "lost_motion",
    ):
        assert key in d
    assert d["circuits"] == [list(c) for c in result.circuits]
    assert (
        d["conditions"] == list(result.conditions)
        and "L2, L5, L7 are concurrent and coplanar" in d["conditions"]
    )
    assert np.allclose(d["nearest"], result.nearest)
    with pytest.raises(ValueError, match="tol_deg"):
        classify(result.q, tol_deg=-1)
    with pytest.raises(ValueError, match="7 joint values"):
        classify([0, 0, 0])


def test_tolerance_decides():
    ex = paper_example("A2b")  # its printed pose is 0.146 deg from its case's exact pose
    assert "A2b" in classify(ex.q, tol_deg=0.15).cases
    assert "A2b" not in classify(ex.q, tol_deg=0.14).cases


def test_q2_zero_singular_poses_outside_the_seeds_category_a():
    # L1 = L3 and det J_-3 = 0 (solved over q4), within the joint limits: no case of Table 2 holds
    q = np.radians(UNLISTED_SINGULAR_DEG["q2_zero"])
    assert within_limits(q)
    result = classify(q)
    assert result.singular and result.rank == 5 and not result.listed and result.cases == ()
    assert (1, 3) in result.circuits
    assert all(len(c) == 6 for c in result.circuits if c != (1, 3))
    assert abs(jacobian_minor(q, 3)) < 1e-7  # printed to 1e-6 deg


def test_q6_zero_singular_poses_outside_the_seeds_category_b():
    # L5 = L7 and the other six screws dependent (det J_-7 = 0, solved over q4): no case of Table 3
    q = np.radians([30.0, -40, 50, -60, 20, 0, 30])
    for _ in range(50):
        h = 1e-7
        d = (jacobian_minor(q + h * np.eye(7)[3], 7) - jacobian_minor(q - h * np.eye(7)[3], 7)) / (2 * h)
        q[3] -= jacobian_minor(q, 7) / d
    assert abs(jacobian_minor(q, 7)) < 1e-13 and within_limits(q)
    result = classify(q)
    assert result.singular and result.rank == 5 and not result.listed and result.cases == ()
    assert (5, 7) in result.circuits
    assert all(len(c) == 6 for c in result.circuits if c != (5, 7))


def test_b4c_and_a1c_are_farther_than_0_2_deg_from_their_cases():
    b4c, a1c = paper_example("B4c").q, paper_example("A1c").q
    # B4c: an independent projection onto det J_-7 = 0 (q6 = 0 held, so L5 = L7) gives the distance
    x = b4c.copy()
    for _ in range(30):
        h, f = 1e-7, jacobian_minor(x, 7)
        g = np.array(
            [(jacobian_minor(x + h * e, 7) - jacobian_minor(x - h * e, 7)) / (2 * h) for e in np.eye(7)]
        )
        g[5] = 0.0
        x = b4c - ((f + g @ (b4c - x)) / (g @ g)) * g
    result = classify(b4c)
    assert math.degrees(np.linalg.norm(x - b4c)) == pytest.approx(result.singular_distance_deg, abs=1e-6)
    assert 0.2 < result.singular_distance_deg < 0.3
    assert not classify(b4c, tol_deg=0.2).singular
    assert 0.2 < classify(a1c).case_distances_deg["A1c"] < 0.3
    assert "A1c" not in classify(a1c, tol_deg=0.25).cases and "A1c" in classify(a1c, tol_deg=0.26).cases


# ---- poses a little off exactly singular ones (issue: where the singular set's strata meet) ---------

RANK_4_COMBINATIONS = {
    "A1a+A1b": (30, 0, 30, -90, 30, 0, 30),
    "A1b+A4a": (30, 0, 110.57, -107.81, 69.27, 0, 30),
    "A1b+A3a": (30, 0, 99.09, 34.29, -80.53, 0, 30),
}


def _perturbed(x: np.ndarray, rng: np.random.Generator, count: int) -> list[tuple[np.ndarray, float]]:
    """``count`` poses 0.05 to 0.25 deg (joint-space norm) from ``x`` in random directions."""
    out = []
    for _ in range(count):
        d = rng.normal(size=7)
        magnitude = math.radians(rng.uniform(0.05, 0.25))
        out.append((x + magnitude * d / np.linalg.norm(d), magnitude))
    return out


@pytest.mark.parametrize("name", RANK_4_COMBINATIONS)
def test_poses_near_a_rank_4_combination_are_singular_with_rank_4(name, rng):
    exact = classify(np.radians(RANK_4_COMBINATIONS[name]))
    assert exact.rank == 4 and exact.distance_deg < 0.3
    for q, magnitude in _perturbed(exact.nearest, rng, 8):
        result = classify(q)
        assert result.singular and result.rank == 4, (name, np.degrees(q))
        assert set(exact.cases) <= set(result.cases)
        assert result.distance <= magnitude + 1e-9  # the rank-4 pose found is no farther than the one we left


@pytest.mark.parametrize("ex", SINGULAR, ids=lambda ex: ex.case)
def test_poses_near_every_example_are_in_its_case(ex, rng):
    exact = classify(ex.q).nearest  # where the example's case holds exactly
    for q, _ in _perturbed(exact, rng, 5):
        result = classify(q)
        assert result.singular and ex.case in result.cases, (ex.case, np.degrees(q), result.cases)


def test_the_reported_pose_near_a1b_with_a4a():
    # 0.05 deg from (30, 0, 110.456, -108.023, 69.31, 0, 30): q2 = q6 = 0, rank 4 (A1b with A4a). The
    # nearest-pose solve creeps along q2 = q6 = 0 there, with a residual of 4e-13 and steps of 1e-9 rad.
    q = np.radians([30, -0.042, 110.456, -108.023, 69.31, 0.028, 30])
    result = classify(q)
    assert result.singular and result.rank == 4
    assert {"A1b", "A4a"} <= set(result.cases)
    assert result.distance_deg < 0.1
    generic = nearest_singular(q)
    assert generic.converged and generic.stalled and generic.residual < 1e-9
    assert abs(generic.q[1]) < 1e-12 and abs(generic.q[5]) < 1e-12


def test_results_cross_processes():
    import copy
    import pickle
    from concurrent.futures import ProcessPoolExecutor
    from multiprocessing import get_context

    result = classify(paper_example("B3b").q)
    back = pickle.loads(pickle.dumps(result))
    assert back.to_dict() == result.to_dict() and copy.deepcopy(result).cases == result.cases
    assert (
        back.relations[1].lines["T1"].direction.tolist() == result.relations[1].lines["T1"].direction.tolist()
    )
    with pytest.raises(TypeError):
        back.case_distances["B3b"] = 0.0  # still read-only
    qs = [paper_example(c).q for c in ("A2a", "Fig4")]
    with ProcessPoolExecutor(2, mp_context=get_context("spawn")) as pool:
        remote = list(pool.map(classify, qs))
    assert [r.to_dict() for r in remote] == [classify(q).to_dict() for q in qs]


def test_an_exactly_singular_pose_is_singular_at_zero_tolerance():
    q = paper_example("A1a").q  # exact as printed (L1 = L3 = L5)
    result = classify(q, tol=0.0)
    assert result.singular and result.rank == 5 and "A1a" in result.cases
    assert not classify(paper_example("A2b").q, tol=0.0).singular  # printed to 0.01 deg: 0.146 deg off


def test_arms_of_six_or_eight_joints_are_classified_and_fewer_are_refused(rng):
    from yumi_pin import Arm

    h = math.pi / 2
    six = Arm.from_dh(
        "six",
        [(0, 0.3, 0, -h), (0, 0, 0.3, 0), (0, 0, 0.05, -h), (0, 0.3, 0, h), (0, 0, 0, -h), (0, 0.1, 0, 0)],
        -3,
        3,
    )
    wrist_aligned = np.array([0.3, -0.5, 0.4, 0.2, 0.0, 0.7])  # q5 = 0: axes 4 and 6 line up
    result = classify(wrist_aligned, arm=six)
    assert result.singular and result.rank == 5 and (4, 6) in result.circuits
    assert not classify(np.array([0.3, -0.5, 0.4, 0.2, 0.6, 0.7]), arm=six).singular
    eight = Arm.from_dh("eight", [(0, 0.2, 0.05, -h), (0, 0, 0.1, h)] * 4, -3, 3)
    assert classify(rng.uniform(-1, 1, 8), arm=eight).rank in (5, 6)
    with pytest.raises(ValueError, match="six joints or more; the arm 'five' has 5"):
        classify(np.zeros(5), arm=Arm.from_dh("five", [(0, 0.1, 0.1, h)] * 5, -3, 3))

"""The lowest rank of an arm's joint screws, found by a search: the seed's rank claims checked."""

from __future__ import annotations

import dataclasses
import importlib
import itertools
import json
import math

import numpy as np
import pytest

from yumi_pin import IIWA, YUMI, Arm, State, joint_axes, lowest_rank
from yumi_pin.singularities import LowestRank, circuits, screw_rank
from yumi_pin.singularities.dependencies import balanced_screws

# the module, not the function of the same name that yumi_pin.singularities exports
module = importlib.import_module("yumi_pin.singularities.lowest_rank")

WRIST_AND_ELBOW = {(1, 3), (1, 5), (1, 7), (3, 5), (3, 7), (5, 7)}


@pytest.fixture(scope="module")
def iiwa() -> LowestRank:
    return lowest_rank(IIWA)


@pytest.fixture(scope="module")
def yumi() -> LowestRank:
    return lowest_rank(YUMI)


def _search(result: LowestRank, rank: int):
    """The search of ``result`` aimed at ``rank``."""
    (found,) = [s for s in result.searches if result.full_rank - s.k == rank]
    return found


def test_the_iiwa_loses_three_dofs(iiwa):
    assert (iiwa.arm, iiwa.joints, iiwa.full_rank, iiwa.rank) == ("iiwa", tuple(range(1, 8)), 6, 3)
    screws = State(iiwa.q, IIWA).screws  # checked again, on the package's own screws
    assert screw_rank(screws) == 3
    pairs = {c for c in circuits(screws) if len(c) == 2}
    assert len(pairs & WRIST_AND_ELBOW) >= 3 and pairs <= WRIST_AND_ELBOW
    assert set(iiwa.circuits) == set(circuits(screws))
    assert iiwa.singular_values[3] < 1e-12 < iiwa.singular_values[2]
    # the seed's example, q = 0 (the arm stretched straight up), is such a pose too
    assert screw_rank(State(np.zeros(7), IIWA).screws) == 3
    assert _search(iiwa, 3).reached > 0 and _search(iiwa, 3).best < 1e-12
    # rank 2 is not reached: best 0.319 (seed 0); a margin ten times below that is asserted
    print("iiwa, rank 2: best objective", _search(iiwa, 2).best)
    assert _search(iiwa, 2).reached == 0 and _search(iiwa, 2).best > 0.03


def test_yumi_loses_at_most_two_dofs(yumi):
    assert (yumi.arm, yumi.full_rank, yumi.rank) == ("yumi", 6, 4)
    screws = State(yumi.q, YUMI).screws
    assert screw_rank(screws) == 4
    assert {(1, 3), (5, 7)} <= set(circuits(screws))  # A1b: both coincidences at once
    assert _search(yumi, 4).reached > 0 and _search(yumi, 4).best < 1e-12
    rank3 = _search(yumi, 3)
    # observed 9.885e-3 (seed 0, 64 starts; 9.885e-3..1.006e-2 for seeds 0-2), at q2 = 0, q3 = 180,
    # q4 = -90, q5 = q6 = 0 deg (L1 = L3 = L5 = L7): a margin ten times below that is asserted
    print("YuMi, rank 3: best objective", rank3.best, "at (deg)", np.degrees(rank3.q).round(2))
    assert rank3.reached == 0 and rank3.best > 1e-3


def test_yumi_s2_to_s5_drop_only_by_the_coincidence_of_l3_and_l5():
    # The brief expected S2..S5 never to drop below rank 4. They do, to rank 3, but only through the
    # circuit {3, 5} (L3 = L5 at q4 = -90 deg: the second circuit of the seed's A1a and B1a); every
    # rank-3 landing of 1024 starts (513 of them) had that circuit alone, none a circuit of all four,
    # and the others stayed at f_1 >= 9.86e-3. Rank 2 is never reached: best 0.195 (seed 0).
    result = lowest_rank(YUMI, joints=(5, 2, 4, 3))
    assert result.joints == (2, 3, 4, 5) and result.full_rank == 4
    assert result.rank == 3 and result.circuits == ((3, 5),)
    assert math.isclose(math.degrees(result.q[3]), -90, abs_tol=1e-6)
    print("YuMi S2..S5, rank 2: best objective", _search(result, 2).best)
    assert _search(result, 2).reached == 0 and _search(result, 2).best > 0.02


@pytest.mark.parametrize("within", [False, True])
def test_yumi_s1_s3_coincide_at_q2_zero(within):
    # a positive control: the search finds a drop that exists (the shoulder's coincident axes)
    result = lowest_rank(YUMI, joints=[1, 3], starts=16, within_limits=within)
    assert (result.full_rank, result.rank, result.circuits) == (2, 1, ((1, 3),))
    assert abs(result.q[1]) < 1e-7
    # checked on the lines themselves: L3 is L1. (Not with screw_rank on State.screws[:, [0, 2]]:
    # their moments about the base origin, on L1, are both ~1e-16 there, and the balancing, which
    # divides by the larger, blows them up to unit size; the search takes moments about another point.)
    l1, l3 = joint_axes(result.q, arm=YUMI)[0], joint_axes(result.q, arm=YUMI)[2]
    assert np.linalg.norm(np.cross(l1.direction, l3.direction)) < 1e-12
    assert np.linalg.norm(np.cross(l3.point - l1.point, l1.direction)) < 1e-12


def test_a_planar_arm_of_three_joints():
    # three parallel axes: rank 3, and 2 when they are coplanar (q2 = 0 or 180 deg)
    arm = Arm.from_dh("planar", [(0, 0, 0.4, 0), (0, 0, 0.3, 0), (0, 0, 0.2, 0)], -math.pi, math.pi)
    result = lowest_rank(arm, starts=8)
    assert (result.full_rank, result.rank, result.circuits) == (3, 2, ((1, 2, 3),))
    assert math.isclose(abs(math.cos(result.q[1])), 1, abs_tol=1e-9)


def test_scale_free():
    mm = Arm.from_dh(
        "yumi_mm",
        [(r.theta_offset, r.d * 1000, r.a * 1000, r.alpha) for r in YUMI.dh],
        YUMI.lower,
        YUMI.upper,
        length=YUMI.length * 1000,
    )
    metres, millimetres = lowest_rank(YUMI, starts=16), lowest_rank(mm, starts=16)
    assert metres.rank == millimetres.rank == 4
    assert math.isclose(_search(metres, 3).best, _search(millimetres, 3).best, rel_tol=1e-3)


def test_reproducible_for_a_seed(yumi):
    again = lowest_rank(YUMI)
    assert again.to_dict() == yumi.to_dict()
    other = lowest_rank(YUMI, seed=1, starts=8)
    assert not np.array_equal(other.searches[0].q, yumi.searches[0].q)


def test_within_limits_stays_within_limits():
    result = lowest_rank(IIWA, within_limits=True)
    assert result.within_limits and result.rank == 3
    for q in [result.q, *(s.q for s in result.searches)]:
        assert IIWA.within_limits(q)
    result = lowest_rank(YUMI, within_limits=True, starts=16)
    assert result.rank == 4
    assert all(YUMI.within_limits(q) for q in [result.q, *(s.q for s in result.searches)])


def test_free_search_reports_poses_in_minus_pi_to_pi(yumi):
    for q in [yumi.q, *(s.q for s in yumi.searches)]:
        assert np.all(np.abs(q) <= math.pi)


def test_the_result_is_read_only_and_json_ready(iiwa):
    report = json.loads(json.dumps(iiwa.to_dict()))
    assert report["rank"] == 3 and report["arm"] == "iiwa" and report["joints"] == list(range(1, 8))
    np.testing.assert_allclose(report["q_deg"], np.degrees(iiwa.q))
    assert [s["k"] for s in report["searches"]] == [1, 2, 3, 4, 5]
    assert report["searches"][2]["reached"] == _search(iiwa, 3).reached
    assert [tuple(c) for c in report["circuits"]] == list(iiwa.circuits)
    with pytest.raises(ValueError):
        iiwa.q[0] = 1.0
    with pytest.raises(ValueError):
        iiwa.searches[0].q[0] = 1.0
    with pytest.raises(dataclasses.FrozenInstanceError):
        iiwa.rank = 2  # type: ignore[misc]


def test_the_derivatives_are_those_of_balanced_screws(rng):
    # the search's own balanced screws and derivatives, against balanced_screws and central
    # differences, at random poses
    q = rng.uniform(-math.pi, math.pi, size=(6, 7))
    for arm, cols in itertools.product((YUMI, IIWA), ([0, 1, 2, 3, 4, 5, 6], [1, 2, 3, 4], [0, 2])):
        cols = np.array(cols)
        a, da = module._balanced(q, arm, cols)
        expected = [balanced_screws(s[:, cols]) for s in module._screws(q, arm)]
        np.testing.assert_allclose(a, expected, atol=1e-14)
        h = 1e-6
        for p in range(7):
            e = np.zeros(7)
            e[p] = h
            fd = (module._balanced(q + e, arm, cols)[0] - module._balanced(q - e, arm, cols)[0]) / (2 * h)
            np.testing.assert_allclose(da[:, p], fd, atol=1e-8)


@pytest.mark.parametrize(
    "kwargs, message",
    [
        ({"joints": [1]}, "at least 2 joints"),
        ({"joints": []}, "at least 2 joints"),
        ({"joints": [0, 1]}, "joint 0 is out of range"),
        ({"joints": [1, 8]}, "joint 8 is out of range"),
        ({"joints": [1, 3, 3]}, "3 given more than once"),
        ({"joints": [1, 2.0]}, "whole joint numbers"),
        ({"joints": [1, True]}, "whole joint numbers"),
        ({"joints": "13"}, "sequence of joint numbers"),
        ({"joints": 3}, "sequence of joint numbers"),
        ({"starts": 0}, "starts must be a whole number >= 1"),
        ({"starts": 2.5}, "starts must be a whole number >= 1"),
        ({"starts": True}, "starts must be a whole number >= 1"),
        ({"seed": -1}, "seed must be a whole number >= 0"),
        ({"seed": 1.0}, "seed must be a whole number >= 0"),
        ({"seed": "0"}, "seed must be a whole number >= 0"),
        ({"within_limits": "yes"}, "within_limits must be True or False"),
        ({"arm": "nope"}, "arm must be an Arm"),
    ],
)
def test_bad_arguments_say_what_is_wrong(kwargs, message):
    with pytest.raises(ValueError, match=message):
        lowest_rank(**kwargs)


def test_numpy_integers_are_whole_numbers():
    result = lowest_rank("yumi", joints=np.array([1, 3]), starts=np.int64(4), seed=np.int32(3))
    assert result.joints == (1, 3) and result.starts == 4 and result.seed == 3
    assert isinstance(result.starts, int) and isinstance(result.joints[0], int)

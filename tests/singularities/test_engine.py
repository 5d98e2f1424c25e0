"""The classification engine gives each row of a stack the verdict of that pose alone
(yumi_pin.singularities.engine)."""

from __future__ import annotations

import math

import numpy as np
import pytest

from yumi_pin import YUMI, Arm
from yumi_pin.seed import UNLISTED_SINGULAR_DEG, paper_examples
from yumi_pin.singularities.engine import Verdict, verdicts
from yumi_pin.tolerances import TOL

EXAMPLES = paper_examples()


def reference_verdicts(q, tol, arm=None):
    """Each pose alone: a stack of one at a time, as classify runs it."""
    return [verdicts(row[None], tol, arm)[0] for row in np.asarray(q, dtype=float)]


RANK_4_DEG = [  # tests/singularities/test_classify.py: A1a+A1b, A1b+A4a, A1b+A3a
    (30, 0, 30, -90, 30, 0, 30),
    (30, 0, 110.57, -107.81, 69.27, 0, 30),
    (30, 0, 99.09, 34.29, -80.53, 0, 30),
]
EXACT = ("rank", "singular", "cases", "listed", "circuits")


def assert_same(ref: list[Verdict], got: list[Verdict], q: np.ndarray) -> None:
    """Equal verdicts: labels exactly, distances and poses to 1e-9 rad."""
    assert len(ref) == len(got)
    for a, b, row in zip(ref, got, q, strict=True):
        where = np.degrees(row).round(4).tolist()
        assert [getattr(a, f) for f in EXACT] == [getattr(b, f) for f in EXACT], where
        for f in ("distance", "singular_distance"):
            x, y = getattr(a, f), getattr(b, f)
            assert (math.isnan(x) and math.isnan(y)) or abs(x - y) <= 1e-9, (f, x, y, where)
        assert (a.nearest is None) == (b.nearest is None), where
        if a.nearest is not None:
            np.testing.assert_allclose(b.nearest, a.nearest, rtol=0, atol=1e-9, err_msg=str(where))
        assert set(a.case_distances) == set(b.case_distances), where
        for k, v in a.case_distances.items():
            assert abs(b.case_distances[k] - v) <= 1e-9, (k, where)


def _perturbed(q: np.ndarray, rng: np.random.Generator, low_deg: float, high_deg: float) -> np.ndarray:
    d = rng.normal(size=q.size)
    return q + math.radians(rng.uniform(low_deg, high_deg)) * d / np.linalg.norm(d)


def _variant(q: np.ndarray, rng: np.random.Generator) -> np.ndarray:
    """A pose 0.02-0.2 deg from q, with q1 and q7 (which do not change the axes' geometry) at random."""
    out = _perturbed(q, rng, 0.02, 0.2)
    out[[0, -1]] = rng.uniform(YUMI.lower[[0, -1]], YUMI.upper[[0, -1]])
    return out


@pytest.fixture(scope="module")
def mix() -> np.ndarray:
    """Every seed example and a variant of each, the unlisted singular poses, the rank-4 combinations
    and poses near them, random poses within the limits and regular poses (radians)."""
    rng = np.random.default_rng(20261216)
    rows = [e.q for e in EXAMPLES]
    rows += [_variant(e.q, rng) for e in EXAMPLES if e.singular]
    rows += [np.radians(v) for v in UNLISTED_SINGULAR_DEG.values()]
    rank4 = [np.radians(v) for v in RANK_4_DEG]
    rows += rank4 + [_perturbed(x, rng, 0.05, 0.25) for x in rank4 for _ in range(2)]
    rows += list(rng.uniform(YUMI.lower, YUMI.upper, size=(4, YUMI.nq)))
    regular = next(e.q for e in EXAMPLES if not e.singular)
    rows += [regular, _variant(regular, rng), np.radians([10.0, -40, 20, -30, 50, 60, -10])]
    return np.array(rows)


def test_the_mix_at_the_default_tolerance(mix):
    got = verdicts(mix, TOL)
    assert_same(reference_verdicts(mix, TOL), got, mix)
    assert sum(v.singular for v in got) >= 40 and any(v.rank == 4 for v in got)  # the mix is what it says


@pytest.mark.parametrize("tol", [0.0, math.radians(0.6)], ids=["zero", "0.6deg"])
def test_other_tolerances(mix, tol):
    q = np.concatenate([mix[: len(EXAMPLES)], np.radians(RANK_4_DEG)])
    assert_same(reference_verdicts(q, tol), verdicts(q, tol), q)


def test_an_arm_without_a_catalogue_and_arms_of_six_and_eight_joints():
    rng = np.random.default_rng(7)
    h = math.pi / 2
    six = Arm.from_dh(
        "six",
        [(0, 0.3, 0, -h), (0, 0, 0.3, 0), (0, 0, 0.05, -h), (0, 0.3, 0, h), (0, 0, 0, -h), (0, 0.1, 0, 0)],
        -3,
        3,
    )
    aligned = np.array([0.3, -0.5, 0.4, 0.2, 0.0, 0.7])  # q5 = 0: axes 4 and 6 line up
    q6 = np.array([aligned, _perturbed(aligned, rng, 0.05, 0.2), [0.3, -0.5, 0.4, 0.2, 0.6, 0.7]])
    got = verdicts(q6, TOL, arm=six)
    assert_same(reference_verdicts(q6, TOL, arm=six), got, q6)
    assert got[0].singular and (4, 6) in got[0].circuits and got[0].listed is None
    eight = Arm.from_dh("eight", [(0, 0.2, 0.05, -h), (0, 0, 0.1, h)] * 4, -3, 3)
    q8 = rng.uniform(-1, 1, size=(3, 8))
    assert_same(reference_verdicts(q8, TOL, arm=eight), verdicts(q8, TOL, arm=eight), q8)


def test_inputs():
    assert verdicts(np.zeros((0, YUMI.nq)), TOL) == []
    with pytest.raises(ValueError, match="tol"):
        verdicts(np.zeros((1, YUMI.nq)), -1.0)
    with pytest.raises(ValueError, match="six joints or more"):
        h = math.pi / 2
        verdicts(np.zeros((1, 5)), TOL, arm=Arm.from_dh("five", [(0, 0.1, 0.1, h)] * 5, -3, 3))


def test_q1_and_q7_do_not_change_the_answer_to_the_last_bit(mix):
    # the engine solves from q1 = q7 = 0 and adds them back: whole turns (or any values) of the two
    # joints that do not move the axes' relative geometry give the same verdict, digit for digit
    turned = mix.copy()
    turned[:, 0] += 2 * math.pi
    turned[:, -1] -= 4 * math.pi
    for a, b, q in zip(verdicts(mix, TOL), verdicts(turned, TOL), mix, strict=True):
        assert [getattr(a, f) for f in EXACT] == [getattr(b, f) for f in EXACT]
        assert a.distance == b.distance or (math.isnan(a.distance) and math.isnan(b.distance)), q
        assert a.singular_distance == b.singular_distance or math.isnan(a.singular_distance)
        if a.nearest is not None:
            np.testing.assert_array_equal(a.nearest[1:-1], b.nearest[1:-1])

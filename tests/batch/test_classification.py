"""classify_batch equals classify pose by pose, whatever the chunking, the workers or the packing."""

import math

import numpy as np
import pytest

import yumi_pin as y
from conftest import RANK4_DEG
from yumi_pin import YUMI, Arm
from yumi_pin.batch import BatchClassification, analyse, classify_batch
from yumi_pin.seed import UNLISTED_SINGULAR_DEG, paper_examples
from yumi_pin.tolerances import TOL


@pytest.fixture(scope="module")
def mixed() -> np.ndarray:
    """The seed's examples, random variants of them, the unlisted and rank-4 poses, random poses."""
    rng = np.random.default_rng(31)
    ex = np.array([e.q for e in paper_examples()])
    variants = []
    for q in ex:
        d = rng.normal(size=7)
        variants.append(q + math.radians(rng.uniform(0.02, 0.2)) * d / np.linalg.norm(d))
    special = [np.radians(v) for v in UNLISTED_SINGULAR_DEG.values()] + [np.radians(v) for v in RANK4_DEG]
    return np.vstack([ex, variants, special, rng.uniform(YUMI.lower, YUMI.upper, (400, 7))])


@pytest.fixture(scope="module")
def batch(mixed) -> BatchClassification:
    return classify_batch(mixed)


def test_equal_to_classify_on_every_flagged_pose(mixed, batch):
    idx = np.flatnonzero(batch.flagged)
    # nearly every example, variant and special pose (a regular one may be cleared), and a random one
    assert idx.size >= 48 and np.any(idx >= 51)
    expected = analyse(mixed[idx], TOL, method="reference")
    for i, v in zip(idx, expected, strict=True):
        assert batch.rank[i] == v.rank and batch.singular[i] == v.singular, i
        assert batch.case_labels(i) == v.cases and bool(batch.listed[i]) == bool(v.listed), i
        assert batch.circuit_sets(i) == v.circuits, i
        for got, want in ((batch.distance[i], v.distance), (batch.singular_distance[i], v.singular_distance)):
            assert (math.isnan(got) and math.isnan(want)) or abs(got - want) <= 1e-9, i
        if v.nearest is not None:
            np.testing.assert_allclose(batch.nearest[i], v.nearest, rtol=0, atol=1e-9)


def test_what_screening_clears_classify_calls_regular(mixed, batch):
    cleared = np.flatnonzero(~batch.flagged)
    assert cleared.size > 300
    for i in cleared[::8]:
        assert not y.classify(mixed[i]).singular
    assert np.all(batch.rank[cleared] == 6) and not batch.singular[cleared].any()
    assert np.all(np.isnan(batch.distance[cleared])) and np.all(batch.clearance[cleared] > TOL)


def test_the_examples_are_in_their_cases(batch):
    for i, ex in enumerate(paper_examples()):
        if ex.rank < 6:
            assert batch.singular[i] and ex.case in batch.case_labels(i), ex.case
        else:
            assert not batch.singular[i]
    assert batch.rank[-400 - 3 : -400].tolist() == [4, 4, 4]  # the rank-4 combinations
    unlisted = len(paper_examples()) * 2
    assert batch.singular[unlisted] and not batch.listed[unlisted] and batch.case_labels(unlisted) == ()


def test_chunks_workers_and_packing_do_not_change_the_result(mixed, batch):
    part = mixed[:60]
    ref = classify_batch(part)
    for other in (
        classify_batch(part, chunk=7),
        classify_batch(part, engine="numpy"),
        classify_batch(part, workers=2),
    ):
        for name in ("flagged", "rank", "singular", "listed", "cases", "circuits"):
            np.testing.assert_array_equal(getattr(other, name), getattr(ref, name))
        np.testing.assert_allclose(other.distance, ref.distance, rtol=0, atol=1e-9, equal_nan=True)
    back = BatchClassification.from_array(batch.to_array(), batch.tol, YUMI)
    joined = BatchClassification.concatenate([classify_batch(mixed[:30]), classify_batch(mixed[30:60])])
    for other in (back, joined):
        n = len(other)
        for name in (
            "q",
            "flagged",
            "rank",
            "singular",
            "listed",
            "cases",
            "distance",
            "nearest",
            "clearance",
        ):
            np.testing.assert_array_equal(getattr(other, name), getattr(batch, name)[:n])
        assert [other.circuit_sets(i) for i in range(n)] == [batch.circuit_sets(i) for i in range(n)]


def test_progress_counts_every_pose(mixed):
    done = []
    classify_batch(mixed[:80], progress=done.append)
    assert sum(done) == 80


def test_records_and_interface(batch):
    r = batch.record(0)
    assert r["cases"] == ["A1a"] and r["singular"] and r["listed"] is True and r["circuits"][0] == [1, 3]
    assert len(list(batch.records())) == len(batch)
    regular = int(np.flatnonzero(~batch.singular)[0])
    assert batch.record(regular)["listed"] is None  # no claim about a regular pose, not "unlisted"
    with pytest.raises(ValueError, match="read-only"):
        batch.rank[0] = 3
    single = classify_batch(paper_examples()[0].q)
    assert len(single) == 1 and single.case_labels(0) == ("A1a",)
    empty = classify_batch(np.zeros((0, 7)))
    assert len(empty) == 0 and empty.circuits.shape == (0, 0)


def test_an_arm_without_a_catalogue():
    h = math.pi / 2
    six = Arm.from_dh(
        "six",
        [(0, 0.3, 0, -h), (0, 0, 0.3, 0), (0, 0, 0.05, -h), (0, 0.3, 0, h), (0, 0, 0, -h), (0, 0.1, 0, 0)],
        -3,
        3,
    )
    q = np.array([[0.3, -0.5, 0.4, 0.2, 0.0, 0.7], [0.3, -0.5, 0.4, 0.2, 0.6, 0.7]])
    r = classify_batch(q, arm=six)
    assert r.singular.tolist() == [True, False] and r.rank[0] == 5 and (4, 6) in r.circuit_sets(0)
    assert not r.has_catalogue and r.record(0)["listed"] is None


@pytest.mark.parametrize(
    ("kwargs", "message"),
    [
        ({"workers": 0}, "workers must be a positive whole number"),
        ({"workers": True}, "workers must be a positive whole number"),
        ({"method": "magic"}, "unknown method 'magic'"),
        ({"engine": "cuda"}, "unknown engine 'cuda'"),
        ({"tol_deg": -1}, "tol_deg must be a non-negative number"),
    ],
)
def test_bad_options_are_refused_by_name(kwargs, message):
    with pytest.raises(ValueError, match=message):
        classify_batch(np.array([e.q for e in paper_examples()[:3]]), **kwargs)

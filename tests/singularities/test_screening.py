"""Screening never misses a pose classify calls singular; either kernel and any chunks decide alike."""

import math

import numpy as np
import pytest

import yumi_pin as y
from conftest import RANK4_DEG
from yumi_pin import YUMI, Arm
from yumi_pin.kinematics.stacked import stacked_screws
from yumi_pin.seed import UNLISTED_SINGULAR_DEG, paper_examples
from yumi_pin.singularities import kernels, nearest_singular
from yumi_pin.singularities.bounds import screen_bound
from yumi_pin.singularities.nearest import nearest_singular_rows
from yumi_pin.singularities.screening import clearance, screen
from yumi_pin.tolerances import TOL


@pytest.fixture(scope="module")
def singular_poses() -> np.ndarray:
    """Exactly singular poses: the pose classified for every singular example, the unlisted ones, the
    rank-4 combinations, and random poses projected onto the singular set."""
    starts = [e.q for e in paper_examples() if e.rank < 6]
    starts += [np.radians(v) for v in UNLISTED_SINGULAR_DEG.values()] + [np.radians(v) for v in RANK4_DEG]
    out = [y.classify(q).nearest for q in starts]
    rng = np.random.default_rng(7)
    for q in rng.uniform(YUMI.lower, YUMI.upper, (40, 7)):
        sol = nearest_singular(q)
        if sol.converged:
            out.append(np.array(sol.q))
    return np.array(out)


def _sigma(q: np.ndarray) -> np.ndarray:
    """The screened measure's exact value: the smallest singular value of S~ (q1 = 0, moments about p)."""
    q = np.atleast_2d(q).copy()
    q[:, 0] = 0.0
    return np.linalg.svd(stacked_screws(q, point=screen_bound().point), compute_uv=False)[:, -1]


def _steepest(x: np.ndarray) -> np.ndarray:
    """The unit direction in which the measure grows fastest from near x (central differences)."""
    base = x.copy()
    base[1] += 1e-3  # off the singular pose, where the smallest singular value is differentiable
    g = np.zeros(7)
    for k in range(1, 6):
        e = np.zeros(7)
        e[k] = 1e-6
        g[k] = (_sigma(base + e)[0] - _sigma(base - e)[0]) / 2e-6
    return g / np.linalg.norm(g)


def test_the_poses_are_exactly_singular(singular_poses):
    assert len(singular_poses) > 40
    assert np.all(_sigma(singular_poses) < 1e-7)


@pytest.mark.parametrize("engine", ["numba", "numpy"])
@pytest.mark.parametrize("tol_deg", [0.3, 0.05, 1.0])
def test_never_misses_a_pose_just_inside_the_tolerance(singular_poses, engine, tol_deg):
    tol = math.radians(tol_deg)
    rng = np.random.default_rng(11)
    near = []
    for x in singular_poses:
        directions = [_steepest(x), *rng.normal(size=(6, 7))]
        for d in directions:
            near.append(x + 0.999 * tol * d / np.linalg.norm(d))
    near = np.array(near)
    assert np.all(screen(near, tol=tol, engine=engine))


def test_what_classify_calls_singular_is_flagged(singular_poses):
    rng = np.random.default_rng(12)
    picks = singular_poses[rng.choice(len(singular_poses), 12, replace=False)]
    near = np.array([x + 0.99 * TOL * _steepest(x) for x in picks])
    singular = np.array([y.classify(q).singular for q in near])
    assert singular.sum() >= 6  # most stay singular (classify may find a nearer case)
    assert np.all(screen(near)[singular])


def test_random_poses_flagged_rarely_and_clearance_is_a_lower_bound(random_poses):
    q = random_poses(3000)
    flags = screen(q)
    assert flags.mean() < 0.01  # the false-positive rate: ~0.25% at 0.3 deg (docs/batch.md)
    sample = q[:150]
    c = clearance(sample)
    for qi, ci in zip(sample, c, strict=True):
        found = y.classify(qi)
        if found.singular_distance is not None:
            assert ci <= found.singular_distance + 1e-12
    assert np.all(c > 0)


def test_numba_and_numpy_decide_alike(singular_poses, random_poses):
    rng = np.random.default_rng(13)
    q = np.vstack(
        [
            random_poses(20000),
            singular_poses[rng.integers(0, len(singular_poses), 2000)]
            + rng.normal(scale=0.01, size=(2000, 7)),
        ]
    )
    for tol in (0.0, TOL, 0.05):
        np.testing.assert_array_equal(screen(q, tol=tol, engine="numba"), screen(q, tol=tol, engine="numpy"))
    s1, l1 = kernels.numba_measures(q[:500], screen_bound())
    s2, l2 = kernels.numpy_measures(q[:500], screen_bound())
    np.testing.assert_allclose(s1, s2, rtol=1e-9, atol=1e-15)
    np.testing.assert_allclose(l1, l2, rtol=1e-12)


def test_the_measure_is_a_lower_bound_of_the_smallest_singular_value(random_poses):
    q = random_poses(2000)
    sigma_lb, _ = kernels.numpy_measures(q, screen_bound())
    exact = _sigma(q)
    assert np.all(sigma_lb <= exact * (1 + 1e-9))
    assert np.all(sigma_lb >= exact * 6 ** (-1 / 16) * (1 - 1e-9))


def test_chunks_do_not_change_the_result(random_poses):
    q = random_poses(5000)
    whole = screen(q)
    for engine in ("numba", "numpy"):
        for chunk in (1, 7, 999, 10**6):
            if chunk == 1 and engine == "numpy":
                np.testing.assert_array_equal(screen(q[:300], chunk=1, engine=engine), whole[:300])
                continue
            np.testing.assert_array_equal(screen(q, chunk=chunk, engine=engine), whole)


def test_zero_tolerance_flags_exact_singularities_only(singular_poses, random_poses):
    assert np.all(screen(singular_poses, tol=0.0))
    assert not screen(random_poses(2000), tol=0.0).any()


def test_a_single_pose_and_other_arms():
    assert screen(paper_examples()[0].q) is True
    h = math.pi / 2
    six = Arm.from_dh(
        "six",
        [(0, 0.3, 0, -h), (0, 0, 0.3, 0), (0, 0, 0.05, -h), (0, 0.3, 0, h), (0, 0, 0, -h), (0, 0.1, 0, 0)],
        -3,
        3,
    )
    assert screen(np.array([0.3, -0.5, 0.4, 0.2, 0.0, 0.7]), arm=six)  # q5 = 0: axes 4 and 6 line up
    assert not screen(np.array([0.3, -0.5, 0.4, 0.2, 0.6, 0.7]), arm=six)


@pytest.mark.parametrize(
    ("kwargs", "error", "message"),
    [
        ({"engine": "gpu"}, ValueError, "unknown engine 'gpu'"),
        ({"chunk": 0}, ValueError, "chunk must be a positive whole number"),
        ({"chunk": 2.5}, ValueError, "chunk must be a positive whole number"),
        ({"tol": -1.0}, ValueError, "tol must be a non-negative number"),
        ({"tol_deg": math.nan}, ValueError, "tol_deg must be a non-negative number"),
        ({"tol": 0.1, "tol_deg": 1.0}, ValueError, "not both"),
    ],
)
def test_bad_options_are_refused_by_name(kwargs, error, message):
    with pytest.raises(error, match=message):
        screen(np.zeros((3, 7)), **kwargs)


def test_bad_poses_are_refused_by_row():
    q = np.zeros((4, 7))
    q[2, 5] = math.inf
    with pytest.raises(ValueError, match=r"pose 2 \(0-based\) is not finite: q6=inf"):
        screen(q)
    with pytest.raises(ValueError, match="six joints or more"):
        screen(np.zeros((2, 5)), arm=Arm.from_dh("five", [(0, 0.1, 0.1, math.pi / 2)] * 5, -3, 3))


def test_the_global_lipschitz_bound_holds(random_poses):
    q = random_poses(5000, full_circle=True)
    _, _, c, _ = kernels._parts(q, screen_bound())
    per_pose = np.sqrt(np.trace(c, axis1=1, axis2=2))
    assert np.all(per_pose <= screen_bound().lip_global)


def _projected(arm, rng, count: int) -> np.ndarray:
    """Exactly singular poses of ``arm``: random poses projected onto its singular set."""
    sol = nearest_singular_rows(rng.uniform(-np.pi, np.pi, (count, arm.nq)), arm=arm)
    return np.array(sol.q[sol.converged])


@pytest.mark.parametrize("arm", [YUMI, y.IIWA], ids=["yumi", "iiwa"])
def test_the_second_test_never_clears_a_pose_near_a_singular_one(arm):
    # many singular poses of each arm, each moved 0.999 tol in 24 random directions and in the
    # directions of the joints one at a time: the second test alone, and screen as a whole, flag them all
    rng = np.random.default_rng(21)
    x = _projected(arm, rng, 120)
    assert len(x) > 80
    b = screen_bound(arm)
    for tol_deg in (0.3, 2.0):
        tol = math.radians(tol_deg)
        d = rng.normal(size=(len(x), 24, arm.nq))
        d = np.concatenate([d, np.broadcast_to(np.eye(arm.nq), (len(x), arm.nq, arm.nq))], axis=1)
        d /= np.linalg.norm(d, axis=2, keepdims=True)
        near = (x[:, None, :] + 0.999 * tol * d).reshape(-1, arm.nq)
        assert np.all(kernels.numpy_refine(near, b, tol)), tol_deg
        assert np.all(screen(near, tol=tol, arm=arm)), tol_deg


def test_the_second_test_clears_most_of_what_the_first_flags(random_poses):
    q = random_poses(20000)
    b = screen_bound()
    inv, ok, c, trace = kernels._parts(q, b)
    sigma, lip = kernels._exact(inv, ok, c)
    first = kernels._flagged(sigma, lip, kernels.ROUNDING_ALLOWANCE * trace, b, TOL)
    second = screen(q, engine="numpy")
    assert not np.any(second & ~first)  # it only clears
    assert second.sum() < 0.1 * first.sum()  # ~5% flagged by the first, ~0.25% by both


def test_the_refined_clearance_is_a_lower_bound_and_clears_what_screen_clears(random_poses):
    q = random_poses(400)
    c = clearance(q, refine_below=math.pi)  # the second test's root for every pose
    for tol in (TOL, math.radians(1.0)):
        cleared = ~screen(q, tol=tol)
        assert np.all(c[cleared] > tol * (1 - 1e-9))
    for qi, ci in zip(q[:60], c[:60], strict=True):
        found = y.classify(qi).singular_distance
        assert found is None or ci <= found + 1e-12
    first = clearance(q, refine_below=0.0)
    assert np.all(c >= first) and np.median(c / first) > 1.5


def test_auto_takes_numpy_where_loading_the_compiled_kernel_would_cost_more():
    """Below COMPILED_MIN poses a fresh process would spend longer loading numba than the numpy
    kernel takes; the choice is the stack's size alone (a Dask worker chooses as this process)."""
    from yumi_pin.singularities.screening import COMPILED_MIN, engine_of

    pytest.importorskip("numba")
    assert engine_of("auto", COMPILED_MIN - 1) == "numpy" and engine_of("auto", COMPILED_MIN) == "numba"
    screen(np.zeros((2, 7)), engine="numba")  # loaded or not, the same choice
    assert engine_of("auto", COMPILED_MIN - 1) == "numpy" and engine_of("auto", None) == "numba"

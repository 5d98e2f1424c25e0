"""The distance to the nearest singular pose: the multi-start's nearest (above), the certified
clearance (below), checked against an independent multi-start (SLSQP) (yumi_pin.singularities.distance)."""

from __future__ import annotations

import math

import numpy as np
import pytest
from scipy.optimize import minimize

import yumi_pin as y
from yumi_pin import YUMI, Arm
from yumi_pin.kinematics.stacked import stacked_screws
from yumi_pin.singularities import screw_rank
from yumi_pin.singularities.distance import distance_to_singular, nearest_found, sheets

# the issue's poses: one local solve said 62.861 deg and "none found"
Q6_ZERO = np.radians([30, 30, 30, -12, 36, 0, 30])
Q2_ZERO = np.radians([30, 0, 120, 72, 30, 30, 30])


def slsqp_nearest(q: np.ndarray, arm: Arm = YUMI, starts: int = 12, seed: int = 0) -> float:
    """An independent multi-start: SLSQP on min |x - q|^2 with J(x)^T w = 0, |w| = 1, from q and
    ``starts`` random perturbations of it; the nearest converged, verified singular pose (rad)."""
    rng = np.random.default_rng(seed)
    n = arm.nq

    def screws(x: np.ndarray) -> np.ndarray:
        return stacked_screws(np.clip(x, -1e3, 1e3)[None, :n], arm=arm)[0]

    constraints = [
        {"type": "eq", "fun": lambda z: screws(z[:n]).T @ z[n:]},
        {"type": "eq", "fun": lambda z: z[n:] @ z[n:] - 1.0},
    ]
    best = math.inf
    inits = [q] + [q + rng.normal(scale=s, size=n) for s in (0.3, 0.6, 1.0) for _ in range(starts // 3)]
    for x0 in inits:
        w0 = np.linalg.svd(screws(x0).T)[2][-1]
        r = minimize(
            lambda z: np.sum((z[:n] - q) ** 2),
            np.concatenate([x0, w0]),
            constraints=constraints,
            method="SLSQP",
            options={"maxiter": 300, "ftol": 1e-12},
        )
        x = r.x[:n]
        if r.success and np.max(np.abs(screws(x).T @ r.x[n:])) < 1e-9 and screw_rank(screws(x)) < 6:
            best = min(best, float(np.linalg.norm(x - q)))
    return best


def test_the_sheets_are_where_neighbouring_axes_coincide():
    assert sheets() == ((1, 0.0), (3, -math.pi / 2), (5, 0.0))  # q2 = 0, q4 = -90 deg, q6 = 0
    assert [k for k, _ in sheets(y.IIWA)] == [1, 1, 3, 3, 5, 5]  # q2, q4, q6 at 0 and 180 deg
    h = math.pi / 2
    skew = Arm.from_dh("skew", [(0, 0.2, 0.05, h / 3), (0, 0.1, 0.1, h / 2)] * 3 + [(0, 0.1, 0, 0)], -3, 3)
    assert sheets(skew) == ()


def test_the_issues_poses():
    c = y.classify(Q6_ZERO)
    # q6 is 0 already: q2 = 0 too is singular (L1 = L3 and L5 = L7), 30 deg away
    assert not c.singular and c.singular_distance_deg <= 30 + 1e-9
    assert screw_rank(y.State(c.nearest).screws) < 6
    assert 0 < c.clearance_deg < c.singular_distance_deg
    # one local solve found none here; the multi-start finds one, the thorough one about 21 deg away
    c2 = y.classify(Q2_ZERO)
    assert c2.singular_distance is not None and c2.singular_distance_deg <= 30 + 1e-9
    thorough = distance_to_singular(Q2_ZERO, thorough=True)
    assert thorough.distance <= slsqp_nearest(Q2_ZERO) + 1e-6
    assert math.degrees(thorough.distance) < 21
    assert 0 < thorough.clearance < thorough.distance


def test_against_an_independent_multi_start():
    rng = np.random.default_rng(8)
    q = rng.uniform(YUMI.lower, YUMI.upper, (12, YUMI.nq))
    reference = np.array([slsqp_nearest(p) for p in q])
    _, found, default = nearest_found(q)
    thorough = distance_to_singular(q, thorough=True)
    assert found.all()
    assert np.sum(default <= reference + 1e-6) >= 10  # steps 1-2 find the nearest for most poses
    assert np.all(thorough.distance <= reference + 1e-6)  # the thorough search for all of them
    assert np.all(thorough.clearance <= reference)  # and the certified bound is below the truth
    assert np.all(thorough.distance <= default + 1e-12)


def test_never_none_found_for_an_arm_with_sheets():
    rng = np.random.default_rng(3)
    for arm in (YUMI, y.IIWA):
        q = rng.uniform(-np.pi, np.pi, (60, arm.nq))
        x, found, d = nearest_found(q, arm)
        assert found.all(), arm.name
        assert np.all(np.isfinite(d)) and np.all(d <= np.linalg.norm(x - q, axis=1) + 1e-12)


def test_one_pose_and_a_stack_agree():
    rng = np.random.default_rng(4)
    q = rng.uniform(YUMI.lower, YUMI.upper, (5, YUMI.nq))
    stack = distance_to_singular(q)
    for i, p in enumerate(q):
        one = distance_to_singular(p)
        assert one.distance == stack.distance[i] and one.clearance == stack.clearance[i]
        np.testing.assert_array_equal(one.nearest, stack.nearest[i])
    assert isinstance(one.distance, float) and stack.distance.shape == (5,)


@pytest.mark.parametrize("bad", ["yes", 1, None])
def test_thorough_must_be_a_bool(bad):
    with pytest.raises(ValueError, match="thorough must be True or False"):
        distance_to_singular(Q6_ZERO, thorough=bad)
    with pytest.raises(ValueError, match="thorough must be True or False"):
        y.classify(Q6_ZERO, thorough=bad)

"""The atlas: random starts projected onto the singular set and classified."""

from __future__ import annotations

import math

import numpy as np
import pinocchio as pin
import pytest

from yumi_pin import IIWA, YUMI, classify
from yumi_pin.arms.yumi import variant
from yumi_pin.atlas import atlas, landings, starts
from yumi_pin.kinematics import as_state
from yumi_pin.kinematics.model import urdf_path
from yumi_pin.singularities import nearest_singular
from yumi_pin.singularities.dependencies import screw_rank


@pytest.fixture(scope="module")
def yumi_atlas():
    return atlas(YUMI, samples=60, seed=7)


@pytest.fixture(scope="module")
def iiwa_atlas():
    return atlas(IIWA, samples=60, seed=7)


def test_reproducible_for_a_fixed_seed(yumi_atlas):
    again = atlas(YUMI, samples=60, seed=7, workers=2)
    np.testing.assert_array_equal(again.starts, yumi_atlas.starts)
    np.testing.assert_array_equal(again.landings, yumi_atlas.landings)
    assert again.to_dict() | {"wall_time_s": 0} == yumi_atlas.to_dict() | {"wall_time_s": 0}
    other = atlas(YUMI, samples=60, seed=8)
    assert not np.array_equal(other.starts, yumi_atlas.starts)


def test_every_landing_is_an_exactly_singular_pose_near_its_start(yumi_atlas):
    kept = yumi_atlas.kept
    assert kept.sum() >= 55 and np.all(kept == (yumi_atlas.solves > 0))
    compared = 0
    for k in np.flatnonzero(kept):
        q0, x, how = yumi_atlas.starts[k], yumi_atlas.landings[k], yumi_atlas.solves[k]
        assert screw_rank(as_state(x).screws) <= (5 if how == 1 else 4)
        assert np.all(x >= -math.pi) and np.all(x < math.pi)
        if k % 4 == 0 or how == 2:
            # classify's own solve, pose by pose: the same iteration, rounded in another order. Where
            # it converges with margin (in at most half of its 200 steps) the batch's lands on the same
            # pose (mod 2 pi): the last steps of both are below PROJECTION_STEP_TOL (1e-7 rad) and
            # shrink by 0.9 a step or more (a step that does not is halved), so each landing is within
            # 9e-7 rad of the fixed point. A solve that wanders for most of its steps, where sheets of
            # the set cross, can end either way on either side, as on two machines.
            solo = nearest_singular(q0)
            decided = solo.converged and solo.iterations <= 100
            if how == 1 and decided:
                step = np.remainder(solo.q - x + math.pi, 2 * math.pi) - math.pi
                assert np.abs(step).max() < 2e-6
                compared += 1
            if how == 2:  # the rank-5 solve failed there
                assert not decided
    assert compared >= 10  # of the 15 or so landings looked at
    assert np.all(np.isnan(yumi_atlas.landings[~kept]))
    assert yumi_atlas.singular == kept.sum()


def test_landings_are_classified_as_classify_does(yumi_atlas):
    r = yumi_atlas.result
    for i in range(0, len(r), 6):
        c = classify(r.q[i])
        assert c.rank == r.rank[i] and c.singular == r.singular[i]
        assert c.cases == r.case_labels(i)


def test_the_iiwa_lands_only_in_table_4_cases(iiwa_atlas):
    assert iiwa_atlas.singular > 40
    assert iiwa_atlas.unlisted == 0 and iiwa_atlas.unlisted_fraction == 0.0
    assert iiwa_atlas.families == ()
    found = {c.name for c in iiwa_atlas.cases if c.count}
    assert {"A", "B", "C"} <= found
    for c in iiwa_atlas.cases:
        if c.count:
            assert c.name in classify(c.example, arm=IIWA).cases


def test_yumi_lands_mostly_outside_the_seeds_cases(yumi_atlas):
    # the seed's claim "all but one ... require q2 = 0 or q6 = 0" checked on the landings
    assert yumi_atlas.unlisted_fraction > 0.5
    generic = yumi_atlas.families[0]
    assert len(generic.circuits) == 7 and all(len(c) == 6 for c in generic.circuits)
    q = generic.example
    assert abs(q[1]) > math.radians(1) and abs(q[5]) > math.radians(1)
    # an independent check with Pinocchio on the committed URDF: J (6 x 7) has rank 5 there
    model = pin.buildModelFromUrdf(str(urdf_path(YUMI)))
    data = model.createData()
    j = pin.computeFrameJacobian(model, data, q, model.getFrameId("tool0"), pin.LOCAL_WORLD_ALIGNED)
    sv = np.linalg.svd(j, compute_uv=False)
    assert sv[-1] < 1e-12 * sv[0] and sv[-2] > 1e-3 * sv[0]


def test_fractions_and_counts_add_up(yumi_atlas):
    d = yumi_atlas.to_dict()
    assert sum(yumi_atlas.ranks.values()) == d["singular"]
    assert d["unlisted"] == sum(f["count"] for f in d["unlisted_families"])
    listed = int(np.sum(yumi_atlas.result.listed & yumi_atlas.result.singular))
    assert listed + d["unlisted"] == d["singular"]
    for c in d["cases"].values():
        assert c["fraction"] == pytest.approx(c["count"] / d["singular"])
    assert d["lowest_rank"] == min(yumi_atlas.ranks) and d["lost_dof"] == {
        str(6 - int(k)): v for k, v in d["ranks"].items()
    }


def test_within_limits_keeps_landings_within_limits():
    a = atlas(IIWA, samples=40, seed=3, within_limits=True)
    assert np.all(a.starts >= IIWA.lower) and np.all(a.starts <= IIWA.upper)
    kept = a.landings[a.kept]
    assert np.all(kept >= IIWA.lower) and np.all(kept <= IIWA.upper)
    assert a.landed == len(a.result)


def test_an_arm_without_a_catalogue_reports_every_singular_landing_as_unlisted():
    srs = variant(a=0.0, b=0.0, c=0.0)
    a = atlas(srs, samples=20, seed=1)
    assert a.cases == () and a.unlisted == a.singular > 0


def test_the_dask_cluster_gives_the_same_atlas():
    distributed = pytest.importorskip("distributed")
    local = atlas(IIWA, samples=30, seed=5)
    with (
        distributed.LocalCluster(
            n_workers=2, threads_per_worker=1, host="127.0.0.1", dashboard_address=None
        ) as c,
        distributed.Client(c),
    ):
        remote = atlas(IIWA, samples=30, seed=5, dask=True)
    np.testing.assert_array_equal(remote.landings, local.landings)
    assert remote.to_dict() | {"wall_time_s": 0} == local.to_dict() | {"wall_time_s": 0}


def test_landings_of_nothing_and_bad_arguments():
    assert landings(np.zeros((0, 7))).shape == (0, 7)
    for kwargs, message in [
        ({"samples": 0}, "samples"),
        ({"samples": 2.5}, "samples"),
        ({"seed": -1}, "seed"),
        ({"workers": 0}, "workers"),
    ]:
        with pytest.raises(ValueError, match=message):
            atlas(YUMI, **kwargs)
    assert starts(YUMI, 5, 1).shape == (5, 7)

"""Self-collision and the SRDF: the committed files are what the generator writes, Pinocchio reads
them, and the collision shapes collide where links meet and nowhere else within the limits."""

from __future__ import annotations

import itertools
import threading
from pathlib import Path

import numpy as np
import pinocchio as pin
import pytest
from hypothesis import HealthCheck, given, settings
from hypothesis import strategies as st

import yumi_pin
import yumi_pin.kinematics
from yumi_pin import IIWA, YUMI, within_limits
from yumi_pin.kinematics import SRDF_PATH, arm_model
from yumi_pin.kinematics.collision import collision_model, self_collision
from yumi_pin.kinematics.link_pairs import disabled_pairs, link_pairs
from yumi_pin.kinematics.srdf import REFERENCE, read_disabled_pairs, srdf_string, write_srdf
from yumi_pin.seed import paper_examples

URDF_DIR = Path(__file__).resolve().parents[2] / "urdf"
ARMS = [YUMI, IIWA]


@pytest.mark.parametrize("arm", ARMS, ids=lambda a: a.name)
def test_committed_srdf_is_what_the_generator_writes(arm, tmp_path):
    assert (URDF_DIR / arm.srdf_file).read_text(encoding="utf-8") == srdf_string(arm)
    assert write_srdf(tmp_path / "a" / "b.srdf", arm).read_text(encoding="utf-8") == srdf_string(arm)


def test_srdf_path_is_a_str_naming_the_committed_file():
    assert isinstance(SRDF_PATH, str) and Path(SRDF_PATH).resolve() == (URDF_DIR / YUMI.srdf_file).resolve()


@pytest.mark.parametrize("arm", ARMS, ids=lambda a: a.name)
def test_pinocchio_reads_the_srdf(arm):
    srdf = str(yumi_pin.kinematics.model.srdf_path(arm))
    model, collision, _ = yumi_pin.kinematics.load_models(arm=arm)
    collision.addAllCollisionPairs()
    everything = len(collision.collisionPairs)
    pin.removeCollisionPairs(model, collision, srdf)
    pin.loadReferenceConfigurations(model, srdf)
    np.testing.assert_array_equal(model.referenceConfigurations[REFERENCE], arm.reference_posture)
    # what is left is what the package checks
    kept = {
        frozenset(model.frames[collision.geometryObjects[k].parentFrame].name for k in (p.first, p.second))
        for p in collision.collisionPairs
    }
    off = {frozenset((d.link1, d.link2)) for d in read_disabled_pairs(arm)}
    assert kept == {frozenset(p) for p in link_pairs(arm)} - off
    assert len(collision.collisionPairs) < everything


@pytest.mark.parametrize("arm", ARMS, ids=lambda a: a.name)
def test_the_reference_posture_is_regular_within_the_limits_and_free(arm):
    q = np.array(arm.reference_posture)
    assert within_limits(q, arm=arm)
    assert (
        yumi_pin.kinematics.singular_value_ratio(q, arm=arm) > 0.1
    )  # the median over random poses is about 0.05
    assert self_collision(q, arm=arm) == ()


def test_no_collision_at_the_seed_examples():
    examples = [e for e in paper_examples() if within_limits(e.q)]
    assert len(examples) == len(paper_examples())  # all of them are within the limits
    assert all(self_collision(e.q) == () for e in examples)


@pytest.mark.parametrize("arm", ARMS, ids=lambda a: a.name)
def test_no_pair_collides_at_every_pose_and_neighbours_never(arm):
    reasons = {frozenset((d.link1, d.link2)): d.reason for d in disabled_pairs(arm, samples=2000, seed=7)}
    assert "Always" not in reasons.values() and "Default" not in reasons.values()
    # every pair of links with only shape-less links between them is left out as adjacent
    shaped = [name for name in (arm.base_link, *arm.link_names) if any(name in p for p in link_pairs(arm))]
    for a, b in itertools.pairwise(shaped):
        assert reasons[frozenset((a, b))] == "Adjacent"
    # and over fresh poses, with all pairs checked, two links two or three joints apart never meet
    model = arm_model(arm)
    geometry = collision_model(arm, disabled=())
    data, geometry_data = model.createData(), geometry.createData()
    index = {name: i for i, name in enumerate((arm.base_link, *arm.link_names))}
    rng = np.random.default_rng(11)
    for q in rng.uniform(arm.lower, arm.upper, (3000, arm.nq)):
        pin.computeCollisions(model, data, geometry, geometry_data, q, False)
        for k, result in enumerate(geometry_data.collisionResults):
            if result.isCollision():
                pair = geometry.collisionPairs[k]
                a, b = (
                    model.frames[geometry.geometryObjects[i].parentFrame].name
                    for i in (pair.first, pair.second)
                )
                assert abs(index[a] - index[b]) > 3, (a, b, np.degrees(q).round(1))


def test_the_hand_meets_the_base():
    # fold the arm down onto its own column: the flange (link_7) meets the base
    found = [
        q for q in np.random.default_rng(3).uniform(YUMI.lower, YUMI.upper, (3000, 7)) if self_collision(q)
    ]
    assert found, "no pose of 3000 brings a checked pair together"
    pairs = {p for q in found for p in self_collision(q)}
    assert pairs <= {("base_link", "link_4"), ("base_link", "link_7")}
    # the pairs are real contacts: the shapes' distance is zero or less there
    q = found[0]
    model, geometry = arm_model(), collision_model()
    data, geometry_data = model.createData(), geometry.createData()
    pin.computeDistances(model, data, geometry, geometry_data, q)
    assert min(r.min_distance for r in geometry_data.distanceResults) <= 0


def test_a_stack_gives_one_tuple_per_pose():
    q = np.array([YUMI.reference_posture, np.zeros(7)])
    assert self_collision(q) == [(), ()]
    assert self_collision(np.empty((0, 7))) == []


@pytest.mark.parametrize(
    "bad, message",
    [
        (np.zeros(6), "7 joint values"),
        (np.full(7, np.nan), "finite"),
        ("seven", "7 numbers"),
        (np.zeros((2, 6)), "(N, 7)"),
    ],
)
def test_bad_poses_are_refused(bad, message):
    with pytest.raises(ValueError, match=message.replace("(", r"\(").replace(")", r"\)")):
        self_collision(bad)


def test_threads_share_the_model_safely():
    rng = np.random.default_rng(5)
    poses = rng.uniform(YUMI.lower, YUMI.upper, (400, 7))
    expected = self_collision(poses)
    results: dict[int, list] = {}

    def work(k: int) -> None:
        results[k] = [self_collision(q) for q in poses]

    threads = [threading.Thread(target=work, args=(k,)) for k in range(4)]
    for t in threads:
        t.start()
    for t in threads:
        t.join()
    assert all(r == expected for r in results.values())


def test_an_arm_without_a_file_computes_its_pairs():
    variant = yumi_pin.arms.yumi.variant(a=0, b=0, c=0)
    assert variant.srdf_file is None
    assert read_disabled_pairs(variant) == disabled_pairs(variant)
    assert self_collision(variant.reference_posture, arm=variant) == ()


@settings(max_examples=80, deadline=None, suppress_health_check=[HealthCheck.too_slow])
@given(
    q=st.one_of(
        st.none(),
        st.text(max_size=4),
        st.complex_numbers(allow_nan=False, allow_infinity=False, max_magnitude=10),
        st.lists(st.floats(allow_nan=True, allow_infinity=True), max_size=9),
        st.lists(st.lists(st.floats(-10, 10), min_size=6, max_size=8), max_size=3),
    )
)
def test_fuzz_self_collision(q):
    try:
        result = self_collision(q)
    except ValueError as exc:
        assert "pose" in str(exc)
        return
    pairs = [result] if isinstance(result, tuple) else result
    links = {YUMI.base_link, *YUMI.link_names}
    assert all(isinstance(p, tuple) and all(a in links and b in links for a, b in p) for p in pairs)

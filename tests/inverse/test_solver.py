"""yumi_pin.ik: complete (the published set, random round trips), exact, filtered, and clear about
poses and arm angles it cannot solve."""

from __future__ import annotations

import csv
import math
from pathlib import Path

import numpy as np
import pinocchio as pin
import pytest

import yumi_pin
import yumi_pin.arms
import yumi_pin.singularities
from yumi_pin.errors import RepresentationSingularityError
from yumi_pin.inverse.search import wrap

DATA = Path(__file__).parents[1] / "data" / "ik_solutions.csv"
EXACT = 1e-10


def published() -> tuple[np.ndarray, np.ndarray]:
    rows = list(csv.DictReader(line for line in DATA.open(encoding="utf-8") if not line.startswith("#")))
    q = np.radians([[float(r[f"q{i}"]) for i in range(1, 8)] for r in rows])
    return q, np.array([r["within_limits"] == "1" for r in rows])


def same(a: np.ndarray, b: np.ndarray, tol: float) -> bool:
    return float(np.max(np.abs(wrap(np.asarray(a) - np.asarray(b))))) < tol


def matches(solutions, q: np.ndarray, tol: float = 1e-6) -> list:
    return [s for s in solutions if same(s.q, q, tol)]


def check_exact(result, pose: np.ndarray, psi: float, convention="abb", reference="z") -> None:
    """Every solution reproduces the pose and the arm angle, checked independently here."""
    for s in result:
        err = pin.SE3(yumi_pin.fk(s.q)).actInv(pin.SE3(pose))
        assert np.linalg.norm(err.translation) < EXACT
        assert np.linalg.norm(pin.log3(err.rotation)) < EXACT
        assert abs(wrap(yumi_pin.arm_angle(s.q, convention, reference) - psi)) < EXACT
        assert max(s.position_error, s.rotation_error, s.arm_angle_error) < EXACT
    qs = result.q
    for i in range(len(qs)):  # duplicates merged
        for j in range(i):
            assert not same(qs[i], qs[j], 1e-6)


@pytest.fixture(scope="module")
def published_pose():
    q, inside = published()
    pose = yumi_pin.fk(q[0])  # the first is the given pose, its 0.1 deg digits exact
    psi = yumi_pin.arm_angle(q[0])
    return q, inside, pose, psi


def test_the_published_arm_angle_is_the_file_header_s(published_pose):
    _, _, pose, psi = published_pose
    assert math.degrees(psi) == pytest.approx(8.149789, abs=1e-6)
    assert pose[:3, 3] * 1e3 == pytest.approx([-49.1494481967, -158.4621785236, 269.5925526902], abs=1e-9)


def test_all_ten_published_solutions_without_limits(published_pose):
    q, inside, pose, psi = published_pose
    result = yumi_pin.ik(pose, psi, within_limits=False)
    assert len(result) == 10
    check_exact(result, pose, psi)
    for k, qk in enumerate(q):  # published to 0.001 deg
        found = matches(result, qk, math.radians(1.5e-3))
        assert len(found) == 1, k
        assert found[0].within_limits == bool(inside[k])


def test_the_four_within_the_limits(published_pose):
    q, inside, pose, psi = published_pose
    result = yumi_pin.ik(pose, psi)
    assert len(result) == 4 and all(s.within_limits for s in result)
    for qk in q[inside]:
        assert len(matches(result, qk, math.radians(1.5e-3))) == 1
    for s in result:  # each representative within the limits, and q among them
        assert len(s.alternatives) >= 1
        assert all(yumi_pin.YUMI.within_limits(a) for a in s.alternatives)
        assert any(np.allclose(a, s.q) for a in s.alternatives)
    given = matches(result, q[0])[0]  # q7 = 199.8 deg is also -160.2 deg: both listed
    assert len(given.alternatives) == 4
    assert any(np.allclose(a, q[0]) for a in given.alternatives)


def test_the_configuration_filter(published_pose):
    _, _, pose, psi = published_pose
    everything = yumi_pin.ik(pose, psi, within_limits=False)
    labels = {tuple(s.config) for s in everything}
    assert len(labels) >= 5
    for label in labels | {(1, -1, 1)}:
        kept = yumi_pin.ik(pose, psi, within_limits=False, config=label)
        expected = [s for s in everything if tuple(s.config) == label]
        assert len(kept) == len(expected)
        assert all(tuple(s.config) == label for s in kept)
        for s in expected:
            assert len(matches(kept, s.q)) == 1
        assert (kept.reason is None) == bool(expected)


def test_the_configuration_label_is_config_label(published_pose):
    _, _, pose, psi = published_pose
    for s in yumi_pin.ik(pose, psi, within_limits=False):
        assert tuple(s.config) == tuple(yumi_pin.config_label(s.q))


def test_500_random_poses_give_back_their_joints():
    rng = np.random.default_rng(2026)
    arm = yumi_pin.YUMI
    missed = []
    for _ in range(500):
        q = rng.uniform(arm.lower, arm.upper)
        pose, psi = yumi_pin.fk(q), yumi_pin.arm_angle(q)
        result = yumi_pin.ik(pose, psi)
        check_exact(result, pose, psi)
        found = matches(result, q)
        if len(found) != 1:
            missed.append(np.degrees(q).round(3).tolist())
            continue
        assert any(np.allclose(a, q, atol=1e-6) for a in found[0].alternatives)  # q itself, not q mod 2 pi
    assert not missed


@pytest.mark.parametrize(
    ("convention", "reference"),
    [("seed", "axis1"), ("seed", "z"), ("abb", "y"), ("seed", "y"), ("abb", (0.3, -0.5, 0.8))],
)
def test_every_convention_and_reference(convention, reference):
    rng = np.random.default_rng(7)
    for _ in range(40):
        q = rng.uniform(yumi_pin.YUMI.lower, yumi_pin.YUMI.upper)
        pose = yumi_pin.fk(q)
        psi = yumi_pin.arm_angle(q, convention, reference)
        result = yumi_pin.ik(pose, psi, convention, reference, within_limits=False)
        check_exact(result, pose, psi, convention, reference)
        assert len(matches(result, q)) == 1


def test_without_limits_the_counts_are_even_and_up_to_fourteen():
    rng = np.random.default_rng(3)
    counts = []
    for _ in range(40):
        q = rng.uniform(yumi_pin.YUMI.lower, yumi_pin.YUMI.upper)
        result = yumi_pin.ik(yumi_pin.fk(q), yumi_pin.arm_angle(q), within_limits=False)
        assert len(matches(result, q)) == 1
        counts.append(len(result))
    assert set(counts) <= {2, 4, 6, 8, 10, 12, 14}  # solutions come in pairs away from singular poses
    assert max(counts) >= 8


def test_a_pose_out_of_reach():
    pose = np.eye(4)
    pose[:3, 3] = [2.0, 0.0, 0.3]
    result = yumi_pin.ik(pose, 0.3)
    assert len(result) == 0
    assert "out of reach" in result.reason and result.nearest_arm_angle is None
    assert "out of reach" in yumi_pin.ik(pose, 0.3, within_limits=False).reason


def test_an_arm_angle_the_pose_cannot_take_names_the_nearest(published_pose):
    _, _, pose, _ = published_pose
    amap = yumi_pin.arm_angle_map(pose, singular_distance=False)
    psi = math.radians(150.0)
    assert not amap.feasible(psi)
    result = yumi_pin.ik(pose, psi)
    assert len(result) == 0
    assert "nearest arm angle" in result.reason
    nearest = result.nearest_arm_angle
    assert nearest == pytest.approx(amap.nearest(psi), abs=1e-5)  # both bisected to 2 deg / 2**14
    assert len(yumi_pin.ik(pose, nearest)) >= 1
    assert f"{math.degrees(nearest):.4f}" in result.reason
    # with a configuration: the nearest arm angle of that configuration
    label = (-1, 1, 1)
    only = yumi_pin.ik(pose, psi, config=label)
    assert len(only) == 0 and str(yumi_pin.singularities.ConfigLabel(*label)) in only.reason
    assert any(tuple(s.config) == label for s in yumi_pin.ik(pose, only.nearest_arm_angle))


def test_a_configuration_the_pose_never_has(published_pose):
    _, _, pose, psi = published_pose
    result = yumi_pin.ik(pose, psi, config=(1, -1, 1))
    assert len(result) == 0 and "at any arm angle" in result.reason and "(+, -, +)" in result.reason


def test_a_representation_singularity_raises_the_typed_error():
    # W straight above the shoulder: e_SW is the reference z, for every solution
    s = np.array([0.0, 0.0, yumi_pin.YUMI.dh[0].d])
    pose = np.eye(4)
    pose[:3, 3] = s + [0.0, 0.0, 0.35] + yumi_pin.YUMI.dh[6].d * pose[:3, 2]
    with pytest.raises(RepresentationSingularityError, match="parallel to the reference"):
        yumi_pin.ik(pose, 0.0)
    assert len(yumi_pin.ik(pose, 0.0, reference="y", within_limits=False)) >= 0  # another reference works


def test_a_solution_at_an_algorithmic_singularity_says_so():
    q = np.radians([10.0, 0.0, 20.0, 40.0, 50.0, 60.0, 70.0])  # q2 = 0: axes 1 and 3 coincide
    result = yumi_pin.ik(yumi_pin.fk(q), yumi_pin.arm_angle(q))
    on = [s for s in result if s.family]
    assert len(on) == 1
    s = on[0]
    assert s.family == ((1, 3),) and "shoulder" in s.algorithmic
    # it stands for the continuum q1 + t, q3 - t, which holds q's q1 + q3
    assert wrap(s.q[0] + s.q[2] - (q[0] + q[2])) == pytest.approx(0.0, abs=1e-9)
    assert np.allclose(s.q[[1, 3, 4, 5, 6]], q[[1, 3, 4, 5, 6]], atol=1e-9)
    assert s.q[0] == pytest.approx(s.q[2], abs=0.01)  # the member farthest from the limits (equal ranges)
    wrist = np.radians([10.0, 30.0, 20.0, 40.0, 50.0, 0.0, 70.0])
    found = [s for s in yumi_pin.ik(yumi_pin.fk(wrist), yumi_pin.arm_angle(wrist)) if s.family]
    assert [s.family for s in found] == [((5, 7),)] and "wrist" in found[0].algorithmic


@pytest.mark.parametrize(
    "bad",
    [np.eye(3), np.full((4, 4), np.nan), np.diag([1.0, 1.0, -1.0, 1.0]), 2 * np.eye(4), "pose"],
)
def test_malformed_poses(bad):
    with pytest.raises(ValueError, match="pose"):
        yumi_pin.ik(bad, 0.0)


def test_malformed_arguments(published_pose):
    _, _, pose, psi = published_pose
    for kwargs, what in [
        ({"config": (1, 1)}, "config"),
        ({"config": (1, 0, 1)}, "config"),
        ({"config": "+++"}, "config"),
        ({"convention": "kuka"}, "convention"),
        ({"reference": "x"}, "reference"),
        ({"reference": (0, 0, 0)}, "zero"),
    ]:
        with pytest.raises(ValueError, match=what):
            yumi_pin.ik(pose, psi, **kwargs)
    for bad in (math.nan, math.inf, "1", None):
        with pytest.raises(ValueError, match="arm angle"):
            yumi_pin.ik(pose, bad)


def test_results_are_read_only_values(published_pose):
    _, _, pose, psi = published_pose
    result = yumi_pin.ik(pose, psi)
    s = result[0]
    with pytest.raises(ValueError):
        s.q[0] = 1.0
    with pytest.raises(AttributeError):
        s.config = (1, 1, 1)
    assert s.singular_distance > 0 and s.to_dict()["singular_distance"] == s.singular_distance


def test_another_arm_an_srs_variant():
    arm = yumi_pin.arms.yumi.variant(a=0.0, b=0.0, c=0.0)
    rng = np.random.default_rng(11)
    for _ in range(20):
        q = rng.uniform(arm.lower, arm.upper)
        # q4 = -90 deg stretches this arm straight, a singular pose (docs/ik.md: near one, the grid
        # can miss a solution); keep the random poses 5 deg from it
        q[3] = -math.pi / 2 + math.copysign(max(abs(q[3] + math.pi / 2), math.radians(5)), q[3] + math.pi / 2)
        pose = yumi_pin.fk(q, arm=arm)
        psi = yumi_pin.arm_angle(q, arm=arm)
        result = yumi_pin.ik(pose, psi, arm=arm)
        assert len(matches(result, q)) == 1
        for s in result:
            assert np.allclose(yumi_pin.fk(s.q, arm=arm), pose, atol=1e-10)


def test_an_arm_of_another_kind_is_refused():
    six = yumi_pin.Arm.from_dh(
        "six",
        [yumi_pin.arms.DHRow(i, 0.0, 0.1, 0.05, math.pi / 2) for i in range(1, 7)],
        lower=[-3.0] * 6,
        upper=[3.0] * 6,
    )
    with pytest.raises(ValueError, match="7"):
        yumi_pin.ik(np.eye(4), 0.0, arm=six)


def many_solutions() -> dict[int, tuple[np.ndarray, np.ndarray]]:
    path = DATA.parent / "ik_many_solutions.csv"
    rows = list(csv.DictReader(line for line in path.open(encoding="utf-8") if not line.startswith("#")))
    out: dict[int, tuple[list, list]] = {}
    for r in rows:
        given, published = out.setdefault(int(r["example"]), ([], []))
        (given if r["kind"] == "given" else published).append([float(r[f"q{i}"]) for i in range(1, 8)])
    return {k: (np.array(g[0]), np.array(p)) for k, (g, p) in out.items()}


@pytest.mark.parametrize(
    ("example", "ours"),
    # 13: one solution more than the published 13; 11: two published solutions 1.2e-5 rad apart are one
    [(11, 10), (12, 12), (13, 14), (14, 14)],
)
def test_elias_and_wen_s_poses_with_many_solutions(example, ours):
    q, published = many_solutions()[example]
    pose, psi = yumi_pin.fk(q), yumi_pin.arm_angle(q)
    result = yumi_pin.ik(pose, psi, within_limits=False)
    check_exact(result, pose, psi)
    assert len(result) == ours
    assert len(matches(result, q)) == 1
    for p in published:  # every published solution is one of ours, to their 1e-6-rad polish
        assert len(matches(result, p, 2e-5)) == 1


@pytest.mark.parametrize(
    "q",
    [
        # its root lies in a thin strip where branch 3 has solutions between cell corners all just
        # past the fold (q3 turns by pi across the cell): found by the deeper refinement of strips
        (0.0, 1.5, 0.125, -1.6875, 0.0, -2.953125, 0.0),
        # its root sits next to the seed's sign jump (h4 . e_r = 0): found by following the angle
        # with its sign held
        (0.0, 1.5, 0.25, -1.6875, 0.0, -2.9375, 0.0),
        # fold cells with q3 turning by pi across them: found by refining them further (the last
        # two where the branch's region with solutions pinches to a line across the cell)
        (0.0, -1.75, 0.125, -1.65625, 0.0, -2.9375, 0.0),
        (0.0, 1.5, 0.125, -1.65625, 0.0, -2.953125, 0.0),
        (0.0, -1.65625, 0.125, -1.65625, 0.0, -2.9453125, 0.0),
    ],
)
def test_seed_convention_roots_the_grid_once_missed(q):
    # found by tests/inverse/test_fuzz_inverse.py::test_ik_gives_back_any_joints
    q = np.array(q)
    for convention in ("seed", "abb"):
        result = yumi_pin.ik(
            yumi_pin.fk(q), yumi_pin.arm_angle(q, convention), convention, within_limits=False
        )
        assert min(np.abs(wrap(s.q - q)).max() for s in result) < 1e-9


def test_on_the_iiwa_every_solution_is_exact_but_some_are_missed(rng):
    # the solver runs on KUKA's iiwa (zero offsets) and every solution it returns is exact; it was
    # built for YuMi, and within the iiwa's limits it misses about one pose in twenty (14 of 300 in
    # a run while this was written, some near singular poses, some not): not complete there
    iiwa = yumi_pin.IIWA
    found = 0
    for q in rng.uniform(iiwa.lower, iiwa.upper, size=(40, 7)):
        pose, psi = yumi_pin.fk(q, arm=iiwa), yumi_pin.arm_angle(q, arm=iiwa)
        result = yumi_pin.ik(pose, psi, arm=iiwa)
        for s in result:
            assert np.abs(yumi_pin.fk(s.q, arm=iiwa) - pose).max() < 1e-9
            assert abs(wrap(yumi_pin.arm_angle(s.q, arm=iiwa) - psi)) < 1e-9
            assert iiwa.within_limits(s.q)
        found += any(np.abs(wrap(s.q - q)).max() < 1e-9 for s in result)
    assert found >= 34

"""KUKA's LBR iiwa 14 R820: its data, its generated URDF, and the seed's Table 4 as its catalogue."""

from __future__ import annotations

import math
from pathlib import Path

import mujoco
import numpy as np
import pinocchio as pin
import pytest

from yumi_pin import IIWA, arm_angle, classify
from yumi_pin.arms import ARMS, resolve, urdf_string
from yumi_pin.arms.iiwa import ALPHA_DEG, D
from yumi_pin.geometry import describe
from yumi_pin.kinematics import as_state
from yumi_pin.kinematics.model import urdf_path
from yumi_pin.singularities.dependencies import circuits, screw_rank

COMMITTED = Path(__file__).resolve().parents[2] / "urdf" / "iiwa14.urdf"

#: Table 4's conditions as printed: joint -> the angle (deg) that makes its sine or cosine vanish.
PRINTED = {
    "A": {2: 0, 3: 90},
    "B": {4: 0},
    "C": {5: 90, 6: 0},
    "D": {2: 0, 6: 0},
    "AB": {2: 0, 3: 90, 4: 0},
    "AD": {2: 0, 3: 90, 5: 90, 6: 0},
    "BC": {4: 0, 6: 0},
    "ABCD": {2: 0, 3: 90, 4: 0, 5: 90, 6: 0},
}
PRINTED_RANK = {"A": 5, "B": 5, "C": 5, "D": 5, "AB": 4, "AD": 4, "BC": 4, "ABCD": 3}


def _pose(conditions: dict[int, float], rng: np.random.Generator) -> np.ndarray:
    q = rng.uniform(-2.0, 2.0, 7)
    for joint, deg in conditions.items():
        q[joint - 1] = math.radians(deg)
    return q


def test_the_iiwa_is_a_built_in_arm():
    assert ARMS["iiwa"] is IIWA and resolve("iiwa") is IIWA
    assert IIWA.nq == 7 and all(r.a == 0 and r.theta_offset == 0 for r in IIWA.dh)
    assert [r.d for r in IIWA.dh] == list(D)
    assert [round(math.degrees(r.alpha), 12) for r in IIWA.dh] == list(ALPHA_DEG)
    assert np.degrees(IIWA.upper).round(9).tolist() == [170, 120, 170, 120, 170, 120, 175]
    np.testing.assert_array_equal(IIWA.lower, -IIWA.upper)


def test_committed_urdf_is_what_the_generator_writes():
    assert COMMITTED.read_text(encoding="utf-8") == urdf_string(IIWA)
    assert urdf_path(IIWA).read_text(encoding="utf-8") == urdf_string(IIWA)


def test_urdf_in_pinocchio_is_the_dh_product(rng):
    model = pin.buildModelFromUrdf(str(COMMITTED))
    data = model.createData()
    assert [model.names[i] for i in range(1, model.njoints)] == list(IIWA.joint_names)
    np.testing.assert_array_equal(model.lowerPositionLimit, IIWA.lower)
    np.testing.assert_array_equal(model.velocityLimit, IIWA.velocity)
    tool, wcp = model.getFrameId(IIWA.tool_link), model.getFrameId("wcp")
    for q in rng.uniform(IIWA.lower, IIWA.upper, size=(50, 7)):
        pin.framesForwardKinematics(model, data, q)
        dh = IIWA.dh_frames(q)
        np.testing.assert_allclose(data.oMf[tool].homogeneous, dh[7], rtol=0, atol=1e-12)
        np.testing.assert_allclose(data.oMf[wcp].homogeneous, dh[6], rtol=0, atol=1e-12)
        # the zero-offset geometry: S, E and W are where the upper arm and forearm say
        np.testing.assert_allclose(dh[2][:3, 3], [0, 0, D[0]], atol=1e-12)
        np.testing.assert_allclose(np.linalg.norm(dh[4][:3, 3] - dh[2][:3, 3]), D[2], atol=1e-12)
        np.testing.assert_allclose(np.linalg.norm(dh[6][:3, 3] - dh[4][:3, 3]), D[4], atol=1e-12)


def test_zero_position_is_straight_up():
    tool = IIWA.dh_frames(np.zeros(7))[7]
    np.testing.assert_allclose(tool[:3, 3], [0, 0, sum(D)], atol=1e-15)


def test_mujoco_compiles_the_urdf(rng):
    model = mujoco.MjModel.from_xml_path(str(COMMITTED))
    assert model.njnt == 7
    np.testing.assert_allclose(model.jnt_range, np.column_stack([IIWA.lower, IIWA.upper]), atol=1e-12)


@pytest.mark.parametrize("case", ["A", "B", "C", "D", "AD"])
def test_table_4_rows_that_hold_are_classified_into_their_case(case, rng):
    for _ in range(5):
        q = _pose(PRINTED[case], rng)
        result = classify(q, arm=IIWA)
        assert result.rank == PRINTED_RANK[case]
        assert case in result.cases and result.listed
        assert result.distance < 1e-9


@pytest.mark.parametrize(
    ("case", "rank", "classified"), [("AB", 5, "AB"), ("BC", 5, "BC"), ("ABCD", 4, "BD")]
)
def test_table_4_rows_that_do_not_hold_as_printed(case, rank, classified, rng):
    # AB and BC have rank 5, not 4: the arm is straight through the shoulder or the wrist; the
    # printed ABCD has rank 4 (1, 3, 5, 7 coincide, axis 4 normal to the plane of 2 and 6)
    for _ in range(5):
        q = _pose(PRINTED[case], rng)
        assert screw_rank(as_state(q, IIWA).screws) == rank != PRINTED_RANK[case]
        result = classify(q, arm=IIWA)
        assert result.rank == rank and classified in result.cases
        assert "ABCD" not in result.cases


def test_what_holds_instead_bd_rank_4_and_abcd_rank_3(rng):
    for _ in range(5):
        bd = _pose({2: 0, 4: 0, 6: 0}, rng)
        result = classify(bd, arm=IIWA)
        assert result.rank == 4 and "BD" in result.cases and "ABCD" not in result.cases
        stretched = _pose({2: 0, 3: 0, 4: 0, 5: 0, 6: 0}, rng)  # sin q3 = sin q5 = 0: 2, 4, 6 parallel
        result = classify(stretched, arm=IIWA)
        assert result.rank == 3 and "ABCD" in result.cases
        assert (2, 4, 6) in result.circuits
    # KUKA's zero position is the rank-3 pose
    assert screw_rank(as_state(np.zeros(7), IIWA).screws) == 3


def test_one_free_condition_is_not_singular(rng):
    for conditions in ({2: 0}, {6: 0}, {2: 0, 3: 0}, {5: 0, 6: 0}):
        assert screw_rank(as_state(_pose(conditions, rng), IIWA).screws) == 6


def test_catalogue_kinds_are_what_the_lines_do(rng):
    examples = {**PRINTED, "BD": {2: 0, 4: 0, 6: 0}, "ABCD": {2: 0, 3: 0, 4: 0, 5: 0, 6: 0}}
    for case in IIWA.cases:
        state = as_state(_pose(examples[case.name], rng), IIWA)
        found = circuits(state.screws)
        axes = state.joint_axes
        for circuit, kind in zip(case.circuits, case.kinds, strict=True):
            assert circuit in found
            assert describe(circuit, [axes[i - 1] for i in circuit]).kind == kind


def test_the_arm_angle_is_the_shoulder_elbow_wrist_angle(rng):
    # the seed's Eq. (14) with the arm plane taken through S, E and W themselves: the same angle
    offsets = []
    for q in rng.uniform(IIWA.lower, IIWA.upper, size=(50, 7)):
        frames = IIWA.dh_frames(q)
        s, e, w = frames[2][:3, 3], frames[4][:3, 3], frames[6][:3, 3]
        e0 = frames[0][:3, 2]
        plane = np.cross(e - s, w - s)
        plane *= np.sign(q[3]) / np.linalg.norm(plane)  # S E W turns the other way when q4 < 0
        n = np.cross(e0, w) / np.linalg.norm(np.cross(e0, w))
        sew = math.atan2(np.sign(plane @ e0) * np.linalg.norm(np.cross(n, plane)), n @ plane)
        offsets.append(math.remainder(arm_angle(q, "seed", "axis1", arm=IIWA) - sew, 2 * math.pi))
    np.testing.assert_allclose(offsets, 0, atol=1e-9)

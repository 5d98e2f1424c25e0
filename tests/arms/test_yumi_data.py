"""YuMi's data, the one source of truth: the DH table, limits and numbering (``yumi_pin.arms.yumi``)."""

from __future__ import annotations

import math
import re
from pathlib import Path

import numpy as np
import pytest

import yumi_pin
from yumi_pin import YUMI
from yumi_pin.arms import dh_head, dh_tail, dh_transform, exact_cos_sin
from yumi_pin.arms.yumi import DIMENSIONS, SEED_TO_ABB_AXIS

SRC = Path(yumi_pin.__file__).parent
YUMI_DATA = SRC / "arms" / "yumi"
DH_TABLE, JOINTS = YUMI.dh, YUMI.joints
ABB_AXIS_TO_SEED = YUMI.from_vendor_axis


def test_dimensions_are_the_sources_in_metres():
    mm = {"a": 30, "b": 40.5, "c": 27, "d": 306, "e": 251.5, "f": 265, "g": 36}
    for name, value in mm.items():
        assert getattr(DIMENSIONS, name) == pytest.approx(value / 1000, abs=1e-15)


def test_dh_table_is_the_seeds_table_1():
    k = DIMENSIONS
    expected = [
        (0, k.d, -k.a, -90),
        (0, 0, k.a, 90),
        (0, k.e, k.b, -90),
        (-90, 0, k.b, -90),
        (180, k.f, k.c, -90),
        (0, 0, -k.c, 90),
        (0, k.g, 0, 0),
    ]
    assert [r.joint for r in DH_TABLE] == list(range(1, 8))
    for row, (offset, d, a, alpha) in zip(DH_TABLE, expected, strict=True):
        assert math.degrees(row.theta_offset) == pytest.approx(offset)
        assert (row.d, row.a) == (d, a)
        assert math.degrees(row.alpha) == pytest.approx(alpha)


def test_zero_pose_puts_tool0_where_robotstudio_does():
    tool0 = YUMI.dh_frames(np.zeros(7))[-1]
    np.testing.assert_allclose(tool0[:3, 3] * 1000, [341.5, 0, 598], atol=1e-9)


def test_dh_frames_are_rigid_transforms(random_poses):
    for q in random_poses(20, full_circle=True):
        for frame in YUMI.dh_frames(q):
            rot = frame[:3, :3]
            np.testing.assert_allclose(rot @ rot.T, np.eye(3), atol=1e-14)
            assert np.linalg.det(rot) == pytest.approx(1.0)
            np.testing.assert_array_equal(frame[3], [0, 0, 0, 1])


def test_joint_axis_i_is_z_of_frame_i_minus_1(random_poses):
    # Rotating joint i about z_{i-1} leaves F_{i-1} and the z_{i-1} axis of every later frame's
    # parent chain in place: F_{i-1} does not depend on q_i.
    q = random_poses(1)[0]
    base = YUMI.dh_frames(q)
    for i in range(7):
        moved = q.copy()
        moved[i] += 0.3
        np.testing.assert_allclose(YUMI.dh_frames(moved)[: i + 1], base[: i + 1], atol=1e-15)
        assert not np.allclose(YUMI.dh_frames(moved)[i + 1], base[i + 1])


def test_head_and_tail_compose_eq_3(rng):
    for row in DH_TABLE:
        q = rng.uniform(-np.pi, np.pi)
        np.testing.assert_array_equal(dh_head(row, q) @ dh_tail(row), dh_transform(row, q))


def test_numbering_and_limits_match_the_sources():
    assert SEED_TO_ABB_AXIS == {1: 1, 2: 2, 3: 7, 4: 3, 5: 4, 6: 5, 7: 6}
    assert {ABB_AXIS_TO_SEED[v]: v for v in ABB_AXIS_TO_SEED.values()} == SEED_TO_ABB_AXIS
    limits = [
        (-168.5, 168.5, 180),
        (-143.5, 43.5, 180),
        (-168.5, 168.5, 180),
        (-123.5, 80, 180),
        (-290, 290, 400),
        (-88, 138, 400),
        (-229, 229, 400),
    ]
    for joint, (lo, hi, speed) in zip(JOINTS, limits, strict=True):
        assert math.degrees(joint.lower) == pytest.approx(lo)
        assert math.degrees(joint.upper) == pytest.approx(hi)
        assert math.degrees(joint.velocity) == pytest.approx(speed)
        assert joint.name == f"j{joint.number}_abb{joint.abb_axis}"
    assert not YUMI.lower.flags.writeable
    assert YUMI.to_vendor_axis == SEED_TO_ABB_AXIS


@pytest.mark.parametrize("k", range(-8, 9))
def test_exact_cos_sin_is_exact_at_right_angles(k):
    c, s = exact_cos_sin(k * math.pi / 2)
    assert (c, s) == ((1.0, 0.0), (0.0, 1.0), (-1.0, 0.0), (0.0, -1.0))[k % 4]
    assert exact_cos_sin(0.3) == (math.cos(0.3), math.sin(0.3))


def _literals(mm: float) -> list[str]:
    """The ways a dimension could be restated in code: metres and millimetres."""
    metres = f"{mm / 1000:.6f}".rstrip("0")
    return [metres, f"{mm:g}/1000", f"{mm:g}e-3"]


def test_no_other_module_restates_a_dimension_or_limit():
    values_mm = [30, 40.5, 27, 306, 251.5, 265, 36]
    limit_values = ["168.5", "143.5", "43.5", "123.5", "290", "138", "229"]
    patterns = [re.escape(lit) for mm in values_mm for lit in _literals(mm)]
    patterns += [rf"(?<![\d.]){re.escape(v)}(?![\d.])" for v in limit_values]
    offenders = []
    for path in SRC.rglob("*.py"):
        if path.parent == YUMI_DATA:
            continue  # arms/yumi: where they are stated
        text = path.read_text(encoding="utf-8")
        for pattern in patterns:
            if re.search(pattern, text):
                offenders.append(f"{path.relative_to(SRC)}: {pattern}")
    assert not offenders, offenders


@pytest.mark.parametrize(
    ("symbol", "delta_mm", "out_at_least"),
    [("a", 0.5, 5), ("a", -0.5, 5), ("b", 0.5, 1), ("c", 0.5, 4), ("c", -0.5, 6)],
)
def test_half_a_millimetre_off_moves_examples_out_of_their_cases(symbol, delta_mm, out_at_least):
    # docs/sources.md: the dimensions are pinned down by the seed's examples, not only by RobotStudio
    # (every example is in its case with the arm as it is: tests/seed/test_tables.py)
    import dataclasses

    from yumi_pin import classify
    from yumi_pin.arms.yumi import table1
    from yumi_pin.seed import paper_examples

    dims = dataclasses.replace(DIMENSIONS, **{symbol: getattr(DIMENSIONS, symbol) + delta_mm / 1000})
    arm = dataclasses.replace(YUMI, name="changed", dh=table1(dims))
    singular = [ex for ex in paper_examples() if ex.singular]
    out = [ex.case for ex in singular if ex.case not in classify(ex.q, arm=arm).cases]
    assert len(out) >= out_at_least, out


def test_half_a_millimetre_less_b_keeps_the_cases_but_not_the_ratios():
    import dataclasses

    from yumi_pin.arms.yumi import table1
    from yumi_pin.kinematics import singular_value_ratio
    from yumi_pin.seed import paper_examples

    dims = dataclasses.replace(DIMENSIONS, b=DIMENSIONS.b - 0.0005)
    arm = dataclasses.replace(YUMI, name="changed", dh=table1(dims))
    singular = [ex for ex in paper_examples() if ex.singular]
    assert max(singular_value_ratio(ex.q) for ex in singular) < 1.25e-4
    assert max(singular_value_ratio(ex.q, arm=arm) for ex in singular) > 2.5e-4

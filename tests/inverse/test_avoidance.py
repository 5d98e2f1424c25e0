"""escape() on every example of the seed's Tables 2-3, its Section 4.3 claim, and category C."""

from __future__ import annotations

import math

import numpy as np
import pytest

import yumi_pin
import yumi_pin.seed
from yumi_pin.inverse.avoidance import ESCAPE_CLEARANCE

TABLES = [e for e in yumi_pin.seed.paper_examples() if e.category in ("A", "B")]
#: The seed: "the only end-effector poses that cannot be reached in a joint position that does not
#: correspond to a kinematic singularity" have two of q2 = 0, q4 = -90 deg, q6 = 0.
TWO_OF_THREE = {"A1a", "A1b", "B1a", "B1b"}


def _two_of_three(q_deg) -> bool:
    return sum((abs(q_deg[1]) < 1e-9, abs(q_deg[3] + 90) < 1e-9, abs(q_deg[5]) < 1e-9)) >= 2


def test_the_seed_s_list_is_what_two_of_three_conditions_pick():
    assert {e.case for e in TABLES if _two_of_three(e.q_deg)} == TWO_OF_THREE


@pytest.fixture(scope="module")
def escapes():
    return {e.case: (e, yumi_pin.escape(e.q)) for e in TABLES}


@pytest.mark.parametrize("case", [e.case for e in TABLES])
def test_every_table_example_is_escaped_with_tool0_held(escapes, case):
    example, out = escapes[case]
    assert out.escaped and out.singular_distance >= ESCAPE_CLEARANCE
    assert out.pose_error < 1e-10
    assert np.allclose(yumi_pin.fk(out.q), yumi_pin.fk(example.q), atol=1e-10)
    assert not yumi_pin.classify(out.q).singular
    assert example.category in out.category  # A1b is B1b too: "AB"
    assert out.joint_motion == pytest.approx(
        np.linalg.norm(np.remainder(out.q - example.q + np.pi, 2 * np.pi) - np.pi)
    )


@pytest.mark.parametrize("case", [e.case for e in TABLES if e.case not in TWO_OF_THREE])
def test_the_seed_s_self_motions_escape_the_others(escapes, case):
    example, out = escapes[case]
    assert out.motion in ("1-3 self-motion", "5-7 self-motion", "arm angle")
    assert out.joint_motion == pytest.approx(min(v for v in out.attempts.values() if v is not None))
    # as Section 4.3 says, the counter-rotation leaves the singularity (1 deg clear of it)
    motion = "1-3 self-motion" if example.category == "A" else "5-7 self-motion"
    assert yumi_pin.escape(example.q, clearance=math.radians(1)).attempts[motion] is not None


def test_b4c_the_5_7_counter_rotation_stays_within_5_deg():
    """Found here: along the whole 5-7 counter-rotation B4c stays within about 4 deg of the singular
    set, so at the default 5 deg clearance only the arm angle escapes it."""
    example = yumi_pin.seed.paper_example("B4c")
    out = yumi_pin.escape(example.q)
    assert out.attempts["5-7 self-motion"] is None and out.motion == "arm angle"


@pytest.mark.parametrize("case", sorted(TWO_OF_THREE))
def test_two_of_three_no_self_motion_escapes_but_another_solution_does(escapes, case):
    """What yumi-pin finds about the seed's claim: true of every motion that holds tool0 (the
    counter-rotations and the arm angle), not of the pose: it has solutions far from singular."""
    _, out = escapes[case]
    assert all(v is None for v in out.attempts.values()), out.attempts
    assert out.motion == "another solution" and out.escaped
    assert "another solution" in out.reason
    stay = yumi_pin.escape(out.start, other_solutions=False)
    assert not stay.escaped and stay.motion is None and np.array_equal(stay.q, stay.start)


def test_a_pose_already_clear_stays():
    q = np.radians([-16.6, -8.1, -93.2, 79.1, 175.8, 37.8, 199.8])
    out = yumi_pin.escape(q)
    assert out.escaped and out.motion is None and out.joint_motion == 0.0 and np.array_equal(out.q, q)


def test_category_c_is_left_by_another_solution():
    """The seed: category C is generally left by the arm angle. Its example's self-motion is a
    closed loop a fraction of a degree across, so the arm angle cannot take it 5 deg away."""
    c = yumi_pin.seed.paper_example("C")
    out = yumi_pin.escape(c.q)
    assert out.attempts["arm angle"] is None
    assert out.escaped and out.motion == "another solution"
    # the loop: at the arm angle +-0.1 deg the pose has no solution near the example
    psi = yumi_pin.arm_angle(c.q)
    for d in (-0.1, 0.1):
        near = [s for s in yumi_pin.ik(yumi_pin.fk(c.q), psi + math.radians(d), within_limits=False)]
        assert all(np.max(np.abs(np.remainder(s.q - c.q + np.pi, 2 * np.pi) - np.pi)) > 0.5 for s in near)


@pytest.mark.parametrize("bad", [0.0, -1.0, math.nan, "5"])
def test_bad_clearance(bad):
    with pytest.raises(ValueError, match="clearance"):
        yumi_pin.escape(np.zeros(7), clearance=bad)

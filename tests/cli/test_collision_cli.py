"""``yumi-pin collisions``: the pairs of links that meet at a pose, in either joint order."""

from __future__ import annotations

import json

import numpy as np
from hypothesis import HealthCheck, given, settings
from hypothesis import strategies as st

from conftest import option_lists, run_main
from yumi_pin import YUMI
from yumi_pin.cli import main
from yumi_pin.kinematics.collision import checked_pairs, self_collision

FOLDED = ["0", "-130", "165", "70", "0", "0", "0"]  # seed order: the forearm down on the column


def run(capsys, *argv: str) -> tuple[int, str, str]:
    code = main(list(argv))
    out, err = capsys.readouterr()
    return code, out, err


def test_a_folded_pose_collides_and_the_reference_does_not(capsys):
    code, out, _ = run(capsys, "collisions", "--json", *FOLDED)
    record = json.loads(out)
    assert code == 0 and record["colliding"] == [["base_link", "link_4"]]
    assert record["checked"] == [list(p) for p in checked_pairs()] and record["within_limits"] is True
    assert self_collision(np.radians([float(v) for v in FOLDED])) == (("base_link", "link_4"),)
    reference = [str(v) for v in np.degrees(YUMI.reference_posture)]
    code, out, _ = run(capsys, "collisions", *reference)
    assert code == 0 and out.splitlines()[-1] == "colliding: none"


def test_abb_order_gives_the_same_answer(capsys):
    abb = [FOLDED[i] for i in YUMI.vendor_order]  # axes 1..6, then axis 7 (seed q3)
    code, out, _ = run(capsys, "collisions", "--abb", "--json", *abb)
    record = json.loads(out)
    assert code == 0 and record["colliding"] == [["base_link", "link_4"]]
    assert record["q_deg"] == [float(v) for v in FOLDED] and record["q_abb_deg"]["eax_a"] == 165.0
    code, out, _ = run(capsys, "collisions", "--abb", *abb)
    assert out.startswith("ABB rax_1..rax_6, eax_a (deg): 0.0000  -130.0000  70.0000")


def test_outside_the_limits_is_said(capsys):
    code, out, _ = run(capsys, "collisions", "400", "0", "0", "0", "0", "0", "0")
    assert code == 0 and "(outside the joint limits)" in out.splitlines()[0]


FUZZ = settings(
    max_examples=60,
    deadline=None,
    suppress_health_check=[HealthCheck.too_slow, HealthCheck.function_scoped_fixture],
)
number = st.one_of(st.floats(-400, 400).map(str), st.sampled_from(["nan", "inf", "1e400", "x", "", "-"]))
junk = st.one_of(st.sampled_from(["", "-", "--", "\x00", "1e999"]), st.text(max_size=4))
OPTIONS = [["--rad"], ["--abb"], ["--json"], ["--arm", st.sampled_from(["yumi", "iiwa", "nope"])]]


@FUZZ
@given(q=st.lists(number, max_size=9), rest=option_lists(OPTIONS, junk, max_clauses=3))
def test_fuzz_collisions(q, rest):
    code, out, text = run_main(["collisions", *rest, "--", *q] if q else ["collisions", *rest])
    assert code in (0, 2) and "Traceback" not in text, (q, rest, code, text)
    if code == 2:
        assert text.count("\n") == 1 and ": error: " in text, (q, rest, text)
    elif "--json" in rest:
        json.loads(out)

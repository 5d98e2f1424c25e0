"""``--arm NAME`` and ``--urdf PATH --base LINK --tip LINK`` on the commands that take an arm."""

from __future__ import annotations

import contextlib
import io
import json

import pytest
from hypothesis import HealthCheck, given, settings
from hypothesis import strategies as st

from conftest import option_lists
from yumi_pin import IIWA
from yumi_pin.arms import urdf_string
from yumi_pin.cli import main
from yumi_pin.kinematics.model import urdf_path

IIWA_URDF = str(urdf_path(IIWA))
A_POSE = ["30", "0", "90", "30", "30", "30", "30"]  # Table 4's case A


def run(capsys, *argv: str) -> tuple[int, str, str]:
    code = main(list(argv))
    out, err = capsys.readouterr()
    return code, out, err


def test_urdf_and_joints_of_the_iiwa(capsys):
    code, out, _ = run(capsys, "urdf", "--arm", "iiwa")
    assert code == 0 and out == urdf_string(IIWA)
    code, out, _ = run(capsys, "joints", "--arm", "iiwa", "--json")
    rows = json.loads(out)
    assert [r["name"] for r in rows] == list(IIWA.joint_names) and rows[6]["upper_deg"] == pytest.approx(175)
    code, out, _ = run(capsys, "joints", "--arm", "iiwa")
    assert code == 0 and "iiwa_joint_7" in out and "ABB" not in out


def test_classify_the_iiwa_by_name_and_from_its_urdf(capsys):
    code, out, _ = run(capsys, "classify", "--arm", "iiwa", "--json", *A_POSE)
    d = json.loads(out)
    assert code == 0 and d["arm"] == "iiwa" and d["rank"] == 5 and d["cases"] == ["A"]
    code, out, _ = run(capsys, "classify", "--urdf", IIWA_URDF, "--tip", "tool0", *A_POSE)
    assert code == 0 and "rank 5" in out and "no case catalogue" in out


def test_classify_file_and_check_path_on_the_iiwa(capsys, tmp_path):
    path = tmp_path / "p.csv"
    path.write_text("q1,q2,q3,q4,q5,q6,q7\n" + ",".join(A_POSE) + "\n10,20,30,40,50,60,70\n")
    code, out, _ = run(
        capsys, "classify", "--arm", "iiwa", "--file", str(path), "--format", "jsonl", "--quiet"
    )
    records = [json.loads(line) for line in out.splitlines()]
    assert code == 0 and records[0]["cases"] == ["A"] and not records[1]["singular"]
    code, out, _ = run(capsys, "check-path", "--arm", "iiwa", str(path), "--quiet")
    assert code == 1 and "MEETS A SINGULARITY" in out
    code, out, _ = run(capsys, "check-path", "--urdf", IIWA_URDF, str(path), "--quiet")
    assert code == 1 and "no configuration labels" in out


def test_escape_on_the_iiwa(capsys):
    code, out, _ = run(capsys, "escape", "--arm", "iiwa", "--json", *A_POSE)
    d = json.loads(out)
    assert code == 0 and d["escaped"] and d["motion"] == "1-3 self-motion" and d["category"] == "A"


@pytest.mark.parametrize(
    ("argv", "message"),
    [
        (["classify", "--arm", "kuka", *A_POSE], "built-in arms"),
        (["classify", "--base", "base_link", *A_POSE], "go with --urdf"),
        (["classify", "--arm", "iiwa", "--urdf", IIWA_URDF, *A_POSE], "not both"),
        (["classify", "--urdf", "missing.urdf", *A_POSE], "missing.urdf"),
        (["classify", "--urdf", IIWA_URDF, "--tip", "nope", *A_POSE], "nope"),
        (["classify", "--urdf", "", *A_POSE], "--urdf"),
        (["joints", "--arm", "yumi,iiwa"], "built-in arms"),
        (["escape", "--arm", "iiwa", "--rapid", *A_POSE], "YuMi only"),
    ],
)
def test_mistakes_exit_2_in_one_line(capsys, argv, message):
    code, out, err = run(capsys, *argv)
    assert code == 2 and message in err and err.count("\n") == 1 and out == ""


def test_a_bad_urdf_names_its_line(capsys, tmp_path):
    bad = tmp_path / "bad.urdf"
    bad.write_text("<robot name='x'>\n  <link name='a'>\n</robot>\n")
    code, _, err = run(capsys, "joints", "--urdf", str(bad))
    assert code == 2 and "line 3" in err and err.count("\n") == 1


FUZZ = settings(
    max_examples=40,
    deadline=None,
    suppress_health_check=[HealthCheck.too_slow, HealthCheck.function_scoped_fixture],
)
junk = st.one_of(st.sampled_from(["", "-", "--", "nan", "\x00", ",", "yumi,", "iiwa "]), st.text(max_size=5))
ARM_OPTIONS = [
    ["--arm", st.sampled_from(["yumi", "iiwa", "kuka", "yumi,iiwa", "IIWA"])],
    ["--urdf", st.sampled_from([IIWA_URDF, "missing.urdf", "", "."])],
    ["--base", st.sampled_from(["base_link", "link_3", "nope"])],
    ["--tip", st.sampled_from(["tool0", "link_2", "wcp", "nope"])],
    ["--json"],
]


@FUZZ
@given(
    command=st.sampled_from(["urdf", "joints"]),
    rest=option_lists(ARM_OPTIONS, junk),
)
def test_fuzz_the_arm_options(command, rest):
    out, err = io.StringIO(), io.StringIO()
    with contextlib.redirect_stdout(out), contextlib.redirect_stderr(err):
        code = main([command, *rest])
    text = err.getvalue()
    assert code in (0, 2) and "Traceback" not in text, (rest, code, text)
    if code == 2:
        assert text.count("\n") == 1 and ": error: " in text, (rest, text)

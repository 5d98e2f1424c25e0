"""``yumi-pin lowest-rank``: what it prints, its exit codes and one-line errors; then fuzzed."""

from __future__ import annotations

import contextlib
import io
import json
from pathlib import Path

import numpy as np
import pytest
from hypothesis import HealthCheck, given, settings
from hypothesis import strategies as st

from conftest import option_lists
from yumi_pin import IIWA, YUMI, lowest_rank
from yumi_pin.cli import main

IIWA_URDF = Path(__file__).resolve().parents[2] / "urdf" / "iiwa14.urdf"


def run(capsys, *argv: str) -> tuple[int, str, str]:
    code = main(list(argv))
    out, err = capsys.readouterr()
    return code, out, err


def test_the_iiwa_in_text(capsys):
    code, out, err = run(capsys, "lowest-rank", "--arm", "iiwa", "--starts", "16")
    assert code == 0 and err == ""
    lines = out.splitlines()
    assert lines[0].startswith("KUKA LBR iiwa 14 R820: joint screws 1, 2, 3, 4, 5, 6, 7, rank 6")
    assert [ln.split(":")[0] for ln in lines if ln.startswith("k=")] == [f"k={k}" for k in range(1, 6)]
    assert any(ln.startswith("k=3: rank 3 reached from ") for ln in lines)
    assert any(ln.startswith("k=4: rank 2 not reached; best objective ") for ln in lines)
    assert "lowest rank found: 3" in lines
    (pose,) = [ln for ln in lines if "pose q1..q7 (deg):" in ln]
    q_deg = np.array(pose.split(":")[1].split(), dtype=float)
    assert np.allclose(np.sin(np.radians(q_deg[[1, 3, 5]])), 0, atol=1e-6)  # q2, q4, q6: 0 or 180 deg
    (found,) = [ln for ln in lines if "circuits" in ln]
    assert "{1, 3}" in found and "{5, 7}" in found
    assert "evidence, not proof: rank 2 was missed by" in out


def test_yumi_by_default_and_a_subset(capsys):
    code, out, _ = run(capsys, "lowest-rank", "--starts", "16")
    assert code == 0 and "ABB IRB 14050" in out and "lowest rank found: 4" in out
    assert "k=3: rank 3 not reached" in out
    code, out, _ = run(capsys, "lowest-rank", "--joints", "2, 3,4,5", "--starts", "16")
    assert code == 0 and "joint screws 2, 3, 4, 5, rank 4" in out
    assert "lowest rank found: 3" in out and "circuits (dependent joint screws, joint numbers): {3, 5}" in out


def test_json_is_the_api_result(capsys):
    argv = ["lowest-rank", "--joints", "1,3", "--starts", "8", "--seed", "5", "--json"]
    code, out, err = run(capsys, *argv)
    assert code == 0 and err == ""
    report = json.loads(out)
    expected = lowest_rank(YUMI, joints=(1, 3), starts=8, seed=5).to_dict()
    assert report == json.loads(json.dumps(expected))
    assert report["rank"] == 1 and report["circuits"] == [[1, 3]] and report["seed"] == 5
    np.testing.assert_allclose(report["q_deg"], np.degrees(report["q"]))


def test_within_limits(capsys):
    code, out, _ = run(capsys, "lowest-rank", "--arm", "iiwa", "--within-limits", "--starts", "8", "--json")
    report = json.loads(out)
    assert code == 0 and report["within_limits"] is True
    assert IIWA.within_limits(report["q"]) and all(IIWA.within_limits(s["q"]) for s in report["searches"])
    code, out, _ = run(capsys, "lowest-rank", "--within-limits", "--starts", "4")
    assert code == 0 and "Searched within the joint limits" in out


def test_a_urdf_arm(capsys):
    code, out, err = run(capsys, "lowest-rank", "--urdf", str(IIWA_URDF), "--starts", "16", "--json")
    assert code == 0 and err == "", err
    assert json.loads(out)["rank"] == 3


@pytest.mark.parametrize(
    "argv, message",
    [
        (["--urdf", "missing.urdf"], "--urdf: missing.urdf"),
        (["--arm", "nope"], "--arm 'nope'"),
        (["--arm", "iiwa", "--urdf", "x.urdf"], "not both"),
        (["--tip", "tool0"], "--base and --tip go with --urdf"),
        (["--joints", "1"], "at least 2 joints"),
        (["--joints", "1,1"], "1 given more than once"),
        (["--joints", "0,2"], "joint 0 is out of range"),
        (["--joints", "2,x"], "give joint numbers 1..7 separated by commas"),
        (["--joints", ""], "give joint numbers"),
        (["--starts", "0"], "give 1..4096 starts"),
        (["--starts", "99999"], "give 1..4096 starts"),
        (["--starts", "2.5"], "--starts '2.5': give a whole number"),
        (["--seed", "-1"], "seed must be a whole number >= 0"),
        (["--seed", "s"], "--seed 's': give a whole number"),
        (["--nope"], "unrecognized arguments"),
    ],
)
def test_bad_input_exits_2_with_one_line(capsys, argv, message):
    code, out, err = run(capsys, "lowest-rank", *argv)
    assert code == 2 and out == "" and message in err and err.count("\n") == 1, err
    assert "Traceback" not in err


# ---- fuzzing: random options, always a few starts; 0 or 2 and never a traceback ------------------

FUZZ = settings(max_examples=40, deadline=None, suppress_health_check=[HealthCheck.too_slow])
junk = st.one_of(
    st.sampled_from(
        ["", "-", "--", "nan", "-inf", "1e999", "0", "-1", "3", "2.5", "\x00", "\U0001f916", ","]
    ),
    st.text(max_size=6),
)
OPTIONS = [
    ["--arm", st.sampled_from(["yumi", "iiwa", "YUMI"])],
    ["--urdf", st.sampled_from([str(IIWA_URDF), "missing.urdf", ".", ""])],
    ["--base", st.sampled_from(["base_link", "link_2", "nope"])],
    ["--tip", st.sampled_from(["tool0", "link_4", "nope"])],
    ["--joints", st.sampled_from(["2,3,4,5", "1,3", "1", "1,1", "7,1", "0,8", "1,2,3,4,5,6,7"])],
    ["--starts", st.sampled_from(["1", "2", "3", "0", "-2"])],
    ["--seed", st.sampled_from(["0", "1", "12345678901234567890", "-5"])],
    ["--within-limits"],
    ["--json"],
]


@FUZZ
@given(rest=option_lists(OPTIONS, junk))
def test_fuzz_lowest_rank(rest):
    # "--starts 2" first: a later --starts in ``rest`` overrides it, with few starts or junk
    argv = ["lowest-rank", "--starts", "2", *rest]
    out, err = io.StringIO(), io.StringIO()
    with contextlib.redirect_stdout(out), contextlib.redirect_stderr(err):
        code = main(argv)
    text = err.getvalue()
    assert code in (0, 2) and "Traceback" not in text, (argv, code, text)
    if code == 2:
        assert text.count("\n") == 1 and "error: " in text, (argv, text)
        assert out.getvalue() == "", argv
    else:
        assert text == "" and out.getvalue(), (argv, text)
        if out.getvalue().startswith("{"):  # --json
            assert json.loads(out.getvalue())["rank"] >= 1
        else:
            assert "lowest rank found: " in out.getvalue()

"""``yumi-pin atlas``: the report, --json, --out, the arms, and fuzzed options."""

from __future__ import annotations

import contextlib
import io
import json
import os

import pytest
from hypothesis import HealthCheck, given, settings
from hypothesis import strategies as st

from conftest import option_lists
from yumi_pin.cli import main


def run(capsys, *argv: str) -> tuple[int, str, str]:
    code = main(list(argv))
    out, err = capsys.readouterr()
    return code, out, err


def test_json_for_one_arm(capsys):
    code, out, err = run(capsys, "atlas", "--arm", "iiwa", "--samples", "20", "--seed", "2", "--json")
    assert code == 0 and err == ""
    d = json.loads(out)
    assert d["arm"] == "iiwa" and d["samples"] == 20 and d["seed"] == 2
    assert d["unlisted_fraction"] == 0.0 and set(d["cases"]) == {
        "A",
        "B",
        "C",
        "D",
        "AB",
        "AD",
        "BC",
        "BD",
        "ABCD",
    }
    assert d["lowest_rank"] in (3, 4, 5) and d["wall_time_s"] > 0
    again = json.loads(run(capsys, "atlas", "--arm", "iiwa", "--samples", "20", "--seed", "2", "--json")[1])
    assert again | {"wall_time_s": 0} == d | {"wall_time_s": 0}


def test_the_report_in_degrees_for_two_arms(capsys):
    code, out, _ = run(capsys, "atlas", "--arm", "yumi,iiwa", "--samples", "15")
    assert code == 0
    assert "ABB IRB 14050" in out and "KUKA LBR iiwa 14 R820" in out
    assert "unlisted" in out and "lowest rank seen" in out and "(deg)" in out


def test_out_writes_the_plots_and_the_json(capsys, tmp_path):
    code, out, _ = run(
        capsys, "atlas", "--arm", "yumi,iiwa", "--samples", "10", "--out", str(tmp_path), "--slice-steps", "7"
    )
    assert code == 0
    for name in ("atlas-cases-yumi-iiwa.png", "atlas-slices-yumi.png", "atlas-slices-iiwa.png"):
        assert (tmp_path / name).read_bytes()[:8] == b"\x89PNG\r\n\x1a\n"
    assert json.loads((tmp_path / "atlas-iiwa.json").read_text())["samples"] == 10
    assert "wrote" in out


def test_a_urdf_arm(capsys):
    from yumi_pin.kinematics.model import urdf_path

    if not hasattr(__import__("yumi_pin").Arm, "from_urdf"):
        pytest.skip("Arm.from_urdf is not there")
    code, out, _ = run(capsys, "atlas", "--urdf", str(urdf_path("iiwa")), "--samples", "10", "--json")
    assert code == 0
    d = json.loads(out)
    assert d["cases"] == {} and d["unlisted"] == d["singular"]


@pytest.mark.parametrize(
    ("argv", "message"),
    [
        (["--arm", "puma"], "built-in arms"),
        (["--arm", "yumi,puma"], "built-in arms"),
        (["--arm", "yumi,yumi"], "once each"),
        (["--arm", "yumi", "--urdf", "x.urdf"], "not both"),
        (["--base", "link_1"], "--urdf"),
        (["--samples", "0"], "--samples"),
        (["--samples", "many"], "whole number"),
        (["--seed", "-1"], "--seed"),
        (["--urdf", "missing.urdf"], "missing.urdf"),
    ],
)
def test_mistakes_exit_2_in_one_line(capsys, argv, message):
    code, out, err = run(capsys, "atlas", *argv)
    assert code == 2 and message in err and err.count("\n") == 1 and out == ""


def test_out_cannot_be_a_file(capsys, tmp_path):
    target = tmp_path / "f.txt"
    target.write_text("x")
    code, _, err = run(capsys, "atlas", "--samples", "3", "--out", str(target))
    assert code == 2 and "is a file" in err


FUZZ = settings(
    max_examples=25,
    deadline=None,
    suppress_health_check=[HealthCheck.too_slow, HealthCheck.function_scoped_fixture],
)
junk = st.one_of(
    st.sampled_from(["", "-", "--", "nan", "-1", "0", "1e999", "\x00", "yumi,", ",", "x.png"]),
    st.text(max_size=5),
)
OPTIONS = [
    ["--arm", st.sampled_from(["yumi", "iiwa", "yumi,iiwa"])],
    ["--samples", st.sampled_from(["1", "3", "5"])],
    ["--seed", st.sampled_from(["0", "9"])],
    ["--within-limits"],
    ["--json"],
    ["--quiet"],
    ["--workers", st.sampled_from(["1", "2"])],
    ["--slice-steps", st.sampled_from(["3", "5"])],
    ["--urdf", st.sampled_from(["missing.urdf", "bad.urdf", ""])],
    ["--base", st.sampled_from(["base_link", "nope"])],
    ["--tip", st.sampled_from(["tool0", "nope"])],
]


@FUZZ
@given(rest=option_lists(OPTIONS, junk))
def test_fuzz_atlas(tmp_path_factory, rest):
    folder = tmp_path_factory.mktemp("atlas")
    (folder / "bad.urdf").write_text("<robot name='x'><link name='a'/><joint name='j' type='revolute'>")
    if "--samples" not in rest:
        rest = [*rest, "--samples", "2"]
    out, err = io.StringIO(), io.StringIO()
    here = os.getcwd()
    os.chdir(folder)
    try:
        with contextlib.redirect_stdout(out), contextlib.redirect_stderr(err):
            code = main(["atlas", *rest])
    finally:
        os.chdir(here)
    text = err.getvalue()
    assert code in (0, 2) and "Traceback" not in text, (rest, code, text)
    if code == 2:
        assert text.count("\n") == 1 and ": error: " in text, (rest, text)
    else:
        assert text == "", (rest, text)


def test_dask_on_a_loopback_cluster(capsys):
    pytest.importorskip("distributed")
    argv = ("atlas", "--arm", "iiwa", "--samples", "12", "--seed", "4", "--json")
    local = json.loads(run(capsys, *argv)[1])
    code, out, err = run(capsys, *argv, "--dask", "local", "--workers", "2")
    assert code == 0, err
    assert json.loads(out) | {"wall_time_s": 0} == local | {"wall_time_s": 0}


def test_dask_scheduler_that_is_not_there(capsys):
    pytest.importorskip("distributed")
    code, _out, err = run(capsys, "atlas", "--samples", "2", "--dask", "tcp://127.0.0.1:9")
    assert code == 2 and "cannot reach the scheduler" in err and err.count("\n") == 1

"""The inverse-kinematics commands ``ik``, ``arm-angles`` and ``escape``, in process: what they find,
what they print, their exit codes, and one-line usage errors for every mistake; then fuzzed."""

from __future__ import annotations

import dataclasses
import json
import math

import numpy as np
import pytest
from hypothesis import HealthCheck, assume, given, settings
from hypothesis import strategies as st

from conftest import run_main, warnings_only
from yumi_pin import arm_angle, config_label, fk
from yumi_pin.cli import main
from yumi_pin.geometry import matrix_to_quaternion, matrix_to_rpy
from yumi_pin.inverse import IKSolution
from yumi_pin.inverse.rapid import parse_jointtarget, parse_robtarget

# A pose with 4 solutions within the joint limits and 10 without at its arm angle (RobotStudio's).
Q_DEG = (-16.6, -8.1, -93.2, 79.1, 175.8, 37.8, 199.8)
Q = np.radians(Q_DEG)
POSE = fk(Q)
PSI_DEG = math.degrees(arm_angle(Q))
XYZ = [repr(float(v)) for v in POSE[:3, 3] * 1000]  # full precision: the solutions agree to 1e-6 deg
QUAT = [repr(float(v)) for v in matrix_to_quaternion(POSE[:3, :3])]
RPY = [repr(float(v)) for v in np.degrees(matrix_to_rpy(POSE[:3, :3]))]
POSE_ARGS = ["--xyz", *XYZ, "--quat", *QUAT]
ROBTARGET = f"[[{','.join(XYZ)}],[{','.join(QUAT)}],[0,0,0,0],[{PSI_DEG!r},9E9,9E9,9E9,9E9,9E9]]"
# the same joints as a jointtarget: ABB axes 1, 2, 3, 4, 5, 6 are q1, q2, q4, q5, q6, q7; eax_a is q3
JOINTTARGET = "[[-16.6,-8.1,79.1,175.8,37.8,199.8],[-93.2,9E9,9E9,9E9,9E9,9E9]]"
FAR_POSE = ["--xyz", "2000", "0", "0", "--rpy", "0", "0", "0"]
SINGULAR = ["30", "0", "30", "-90", "30", "30", "30"]  # A1a: q2 = 0 and q4 = -90 deg


def run(capsys, *argv: str) -> tuple[int, str, str]:
    code = main(list(argv))
    out, err = capsys.readouterr()
    return code, out, err


def wrapped(a, b) -> np.ndarray:
    """a - b (deg), each joint wrapped to [-180, 180)."""
    return (np.asarray(a, float) - np.asarray(b, float) + 180.0) % 360.0 - 180.0


def same_joints(a, b, tol: float = 1e-6) -> bool:
    return bool(np.max(np.abs(wrapped(a, b))) <= tol)


def strict_json(text: str):
    """``text`` parsed as strict JSON: one object on one line, no NaN or Infinity."""

    def reject(constant: str):
        raise AssertionError(f"{constant} in the JSON output: not JSON")

    assert text.endswith("\n") and text.count("\n") == 1
    return json.loads(text, parse_constant=reject)


def ik_json(capsys, *argv: str) -> tuple[int, dict]:
    code, out, err = run(capsys, "ik", *argv, "--json")
    assert err == ""
    return code, strict_json(out)


def test_the_pose_data_is_the_documented_one():
    np.testing.assert_allclose(
        POSE[:3, 3] * 1000, [-49.1494481967, -158.4621785236, 269.5925526902], atol=1e-9
    )
    q = matrix_to_quaternion(POSE[:3, :3])
    np.testing.assert_allclose(q, [0.34137043, 0.81990142, 0.39295674, -0.23835454], atol=1e-8)
    assert PSI_DEG == pytest.approx(8.149789, abs=1e-6)


# ---- ik ---------------------------------------------------------------------------------------------


@pytest.mark.parametrize(
    "pose",
    [POSE_ARGS, ["--xyz", *XYZ, "--rpy", *RPY], ["--quat", *QUAT, "--xyz", *XYZ]],
    ids=["xyz-quat", "xyz-rpy", "quat-first"],
)
def test_ik_finds_the_generating_joints(capsys, pose):
    code, report = ik_json(capsys, *pose, "--arm-angle", repr(PSI_DEG))
    assert code == 0
    assert report["arm_angle_deg"] == pytest.approx(PSI_DEG)
    assert report["within_limits_only"] is True and report["reason"] is None
    assert len(report["solutions"]) == 4
    assert all(s["within_limits"] for s in report["solutions"])
    assert sum(same_joints(s["q_deg"], Q_DEG) for s in report["solutions"]) == 1
    for s in report["solutions"]:
        np.testing.assert_allclose(fk(np.radians(s["q_deg"])), POSE, atol=1e-9)
        assert s["arm_angle_deg"] == pytest.approx(PSI_DEG, abs=1e-8)
        assert s["position_error_mm"] < 1e-6


def test_ik_from_a_robtarget_takes_the_arm_angle_from_eax_a(capsys):
    code, report = ik_json(capsys, "--robtarget", ROBTARGET)
    assert code == 0
    assert report["arm_angle_deg"] == pytest.approx(PSI_DEG)
    assert len(report["solutions"]) == 4
    assert any(same_joints(s["q_deg"], Q_DEG) for s in report["solutions"])
    declared = f"CONST robtarget p10 := {ROBTARGET};  ! pasted from RobotStudio"
    code, again = ik_json(capsys, "--robtarget", declared)
    assert code == 0 and again["solutions"] == report["solutions"]
    # --arm-angle overrides eax_a
    code, other = ik_json(capsys, "--robtarget", ROBTARGET, "--arm-angle", "60")
    assert code == 0 and other["arm_angle_deg"] == pytest.approx(60.0)
    assert not any(same_joints(s["q_deg"], Q_DEG, 1e-3) for s in other["solutions"])


def test_ik_all_gives_the_ten_solutions(capsys):
    code, report = ik_json(capsys, *POSE_ARGS, "--arm-angle", repr(PSI_DEG), "--all")
    assert code == 0 and report["within_limits_only"] is False
    solutions = report["solutions"]
    assert len(solutions) == 10
    assert sum(s["within_limits"] for s in solutions) == 4
    assert any(same_joints(s["q_deg"], Q_DEG) for s in solutions)
    for s in solutions:
        np.testing.assert_allclose(fk(np.radians(s["q_deg"])), POSE, atol=1e-9)
    code, out, _ = run(capsys, "ik", *POSE_ARGS, "--arm-angle", repr(PSI_DEG), "--all")
    assert code == 0 and "10 solution(s) with or without the joint limits" in out
    assert out.count("[outside the limits]") == 6


def test_ik_config_keeps_exactly_the_matching_solution(capsys):
    label = config_label(Q)
    assert tuple(label) == (-1, 1, 1)
    code, report = ik_json(capsys, *POSE_ARGS, "--arm-angle", repr(PSI_DEG), "--config", "-", "+", "+")
    assert code == 0 and report["config"] == [-1, 1, 1]
    assert len(report["solutions"]) == 1
    (s,) = report["solutions"]
    assert s["config"] == [-1, 1, 1] and same_joints(s["q_deg"], Q_DEG)
    code, again = ik_json(capsys, *POSE_ARGS, "--arm-angle", repr(PSI_DEG), "--config", "-1", "1", "+1")
    assert code == 0 and again["solutions"] == report["solutions"]
    code, out, _ = run(capsys, "ik", *POSE_ARGS, "--arm-angle", repr(PSI_DEG), "--config", "-", "+", "+")
    assert code == 0 and "1 solution(s) within the joint limits with configuration (-, +, +)" in out


def test_ik_rapid_texts_parse_back_to_the_pose_and_joints(capsys):
    code, report = ik_json(capsys, *POSE_ARGS, "--arm-angle", repr(PSI_DEG))
    code, out, err = run(capsys, "ik", *POSE_ARGS, "--arm-angle", repr(PSI_DEG), "--rapid")
    assert code == 0 and err == ""
    lines = [line.strip() for line in out.splitlines()]
    robtargets = [line.split(None, 1)[1] for line in lines if line.startswith("robtarget ")]
    jointtargets = [line.split(None, 1)[1] for line in lines if line.startswith("jointtarget ")]
    assert len(robtargets) == len(jointtargets) == len(report["solutions"]) == 4
    for text, s in zip(robtargets, report["solutions"], strict=True):
        target = parse_robtarget(text)
        np.testing.assert_allclose(target.position, POSE[:3, 3], atol=1e-6)
        np.testing.assert_allclose(target.pose[:3, :3], POSE[:3, :3], atol=1e-5)  # 6-decimal quaternion
        assert math.degrees(target.arm_angle) == pytest.approx(PSI_DEG, abs=1e-5)
        assert text == s["robtarget"]
    for text, s in zip(jointtargets, report["solutions"], strict=True):
        q_deg = np.degrees(parse_jointtarget(text).q)
        assert same_joints(q_deg, s["q_deg"], 1e-5)
        np.testing.assert_allclose(fk(np.radians(q_deg)), POSE, atol=1e-6)
        assert text == s["jointtarget"]
    assert any(same_joints(np.degrees(parse_jointtarget(t).q), Q_DEG, 1e-5) for t in jointtargets)


@pytest.mark.parametrize(
    "pose",
    [
        FAR_POSE,
        ["--xyz", "1e300", "0", "0", "--rpy", "0", "0", "0"],
        ["--robtarget", "[[1e300,0,0],[1,0,0,0],[0,0,0,0],[0,9E9,9E9,9E9,9E9,9E9]]"],
    ],
    ids=["2 m", "1e300 mm", "robtarget 1e300 mm"],
)
def test_ik_out_of_reach_exits_1_and_says_so(capsys, pose):
    code, out, err = run(capsys, "ik", *pose, "--arm-angle", "0")
    assert code == 1 and err == ""
    assert "0 solution(s)" in out and "out of reach" in out
    code, report = ik_json(capsys, *pose, "--arm-angle", "0")
    assert code == 1 and report["solutions"] == [] and "out of reach" in report["reason"]


def test_ik_at_an_infeasible_arm_angle_names_the_nearest_one(capsys):
    code, out, err = run(capsys, "ik", *POSE_ARGS, "--arm-angle", "100")
    assert code == 1 and err == ""
    assert "no solution within the joint limits at arm angle 100.0000 deg" in out
    assert "the nearest arm angle with one is 85.20" in out
    code, out, _ = run(capsys, "ik", *POSE_ARGS, "--arm-angle", "100", "--json")
    report = strict_json(out)
    nearest = report["nearest_arm_angle_deg"]
    assert code == 1 and report["solutions"] == [] and f"{nearest:.4f}" in report["reason"]
    code, again = ik_json(capsys, *POSE_ARGS, "--arm-angle", repr(nearest))
    assert code == 0 and again["solutions"]


# ---- arm-angles -------------------------------------------------------------------------------------


def _contains(interval: dict, psi_deg: float, tol: float = 1e-9) -> bool:
    if interval["full_circle"]:
        return True
    width = interval["end_deg"] - interval["start_deg"]
    return (psi_deg - interval["start_deg"] + tol) % 360.0 <= width + 2 * tol


def test_arm_angles_json_contains_the_generating_arm_angle(capsys):
    code, out, err = run(capsys, "arm-angles", *POSE_ARGS, "--step", "10", "--json", "--best")
    assert code == 0 and err == ""
    report = strict_json(out)
    assert report["step_deg"] == pytest.approx(10) and report["within_limits_only"] is True
    label = list(config_label(Q))
    mine = [i for i in report["intervals"] if i["config"] == label]
    assert any(_contains(i, PSI_DEG) for i in mine)
    # the other three solutions at PSI lie in intervals of their configurations too
    _, solutions = ik_json(capsys, *POSE_ARGS, "--arm-angle", repr(PSI_DEG))
    for s in solutions["solutions"]:
        assert any(_contains(i, PSI_DEG) for i in report["intervals"] if i["config"] == s["config"])
    for i in report["intervals"]:
        assert i["min_margin_deg"] >= 0 and i["min_singular_distance_deg"] >= 0
    # --best: one arm angle per configuration, inside (to the edge refinement) one of its intervals
    assert sorted(tuple(b["config"]) for b in report["best"]) == sorted(
        {tuple(i["config"]) for i in report["intervals"]}
    )
    for b in report["best"]:
        q = np.radians(b["q_deg"])
        np.testing.assert_allclose(fk(q), POSE, atol=1e-9)
        assert list(config_label(q)) == b["config"]
        assert math.degrees(arm_angle(q)) == pytest.approx(b["arm_angle_deg"], abs=1e-6)
        assert any(
            _contains(i, b["arm_angle_deg"], 0.01) for i in report["intervals"] if i["config"] == b["config"]
        )
    code, out, _ = run(capsys, "arm-angles", *FAR_POSE, "--step", "10", "--json")
    assert code == 1 and strict_json(out)["intervals"] == []


def test_arm_angles_text_names_the_labels_alike(capsys):
    code, out, err = run(capsys, "arm-angles", *POSE_ARGS, "--step", "45", "--best")
    assert code == 0 and err == ""
    assert "  (-, +, +)  " in out and "best arm angle of (-, +, +): " in out and "(-1, 1, 1)" not in out


def test_arm_angles_plot_writes_a_png(capsys, tmp_path):
    target = tmp_path / "out.png"
    code, out, err = run(
        capsys, "arm-angles", *POSE_ARGS, "--step", "20", "--no-distance", "--plot", str(target)
    )
    assert code == 0
    assert "(-, +, +)" in out and f"wrote {target}" in err
    data = target.read_bytes()
    assert len(data) > 1000 and data.startswith(b"\x89PNG\r\n\x1a\n")
    # --json and --plot together: stdout stays one JSON object
    target = tmp_path / "far.svg"
    code, out, err = run(capsys, "arm-angles", *FAR_POSE, "--plot", str(target), "--json")
    assert code == 1 and strict_json(out)["intervals"] == [] and target.stat().st_size > 0


def test_arm_angles_bad_plot_names_fail_before_the_sweep(capsys, tmp_path):
    for name in ("out.txt", "out", "", str(tmp_path)):
        code, out, err = run(capsys, "arm-angles", *POSE_ARGS, "--plot", name)
        assert code == 2 and out == "" and err.startswith("yumi-pin arm-angles: error: --plot")
        assert err.count("\n") == 1
    code, _, err = run(capsys, "arm-angles", *FAR_POSE, "--plot", str(tmp_path / "no" / "dir" / "x.png"))
    assert code == 2 and "cannot write" in err and err.count("\n") == 1
    assert list(tmp_path.iterdir()) == []


# ---- escape -----------------------------------------------------------------------------------------


def test_escape_a_singular_pose_reports_what_it_did(capsys):
    code, out, err = run(capsys, "escape", *SINGULAR, "--json")
    assert err == ""
    report = strict_json(out)
    assert code == (0 if report["escaped"] else 1)
    assert report["start_deg"] == pytest.approx([float(v) for v in SINGULAR])
    assert report["category"] == "A" and report["clearance_deg"] == pytest.approx(5)
    assert set(report["attempts_deg"]) >= {"1-3 self-motion", "arm angle"}
    q = np.radians(report["q_deg"])
    if report["escaped"]:
        assert report["motion"] in ("1-3 self-motion", "5-7 self-motion", "arm angle", "another solution")
        assert report["singular_distance_deg"] >= report["clearance_deg"] - 1e-9
        np.testing.assert_allclose(fk(q), fk(np.radians([float(v) for v in SINGULAR])), atol=1e-9)
        assert report["pose_error"] < 1e-9
        assert report["joint_motion_deg"] == pytest.approx(
            np.linalg.norm(wrapped(report["q_deg"], report["start_deg"]))
        )
    else:
        assert report["reason"] and report["motion"] is None
    assert same_joints(np.degrees(parse_jointtarget(report["jointtarget"]).q), report["q_deg"], 1e-5)


def test_escape_without_a_jump_cannot_leave_a1a(capsys):
    code, out, err = run(capsys, "escape", *SINGULAR, "--no-jump")
    assert code == 1 and err == ""
    assert "cannot be escaped" in out and "does not reach the clearance" in out
    code, out, _ = run(capsys, "escape", *SINGULAR, "--no-jump", "--json")
    report = strict_json(out)
    assert code == 1 and report["escaped"] is False and report["q_deg"] == report["start_deg"]


def test_escape_a_regular_pose_has_nothing_to_do(capsys):
    q_deg = [str(v) for v in Q_DEG]
    code, out, err = run(capsys, "escape", *q_deg, "--rapid")
    assert code == 0 and err == ""
    assert "nothing to do" in out and "category none" in out
    line = next(line for line in out.splitlines() if line.startswith("jointtarget "))
    assert same_joints(np.degrees(parse_jointtarget(line.split(None, 1)[1]).q), Q_DEG, 1e-5)
    code, out, _ = run(capsys, "escape", *q_deg, "--json")
    report = strict_json(out)
    assert code == 0 and report["escaped"] is True and report["motion"] is None
    assert report["joint_motion_deg"] == 0 and report["q_deg"] == pytest.approx(Q_DEG)
    code, out, _ = run(capsys, "escape", "--rad", *map(str, Q), "--json")
    assert code == 0 and strict_json(out)["start_deg"] == pytest.approx(Q_DEG)


def test_escape_reads_a_jointtarget(capsys):
    code, out, err = run(capsys, "escape", "--jointtarget", JOINTTARGET, "--json")
    assert code == 0 and err == ""
    report = strict_json(out)
    assert report["start_deg"] == pytest.approx(Q_DEG, abs=1e-9)
    assert report["motion"] is None and report["escaped"] is True
    declared = f"CONST jointtarget home := {JOINTTARGET};"
    code, out, _ = run(capsys, "escape", "--jointtarget", declared)
    assert code == 0 and "nothing to do" in out and "-93.2000" in out


def test_escape_says_so_when_no_nearest_singular_pose_is_found(capsys, monkeypatch):
    """A search for the nearest singular pose that does not converge gives an infinite distance
    (yumi_pin.inverse.escape does so): null in the JSON (Infinity is not JSON), words in the text."""
    import yumi_pin.cli.inverse as cli

    solve = cli.escape
    monkeypatch.setattr(
        cli, "escape", lambda *a, **k: dataclasses.replace(solve(*a, **k), singular_distance=math.inf)
    )
    code, out, err = run(capsys, "escape", *map(str, Q_DEG), "--json")
    report = strict_json(out)
    assert code == 0 and err == "" and report["singular_distance_deg"] is None
    code, out, _ = run(capsys, "escape", *map(str, Q_DEG))
    assert code == 0 and "nothing to do" in out and "inf" not in out


def test_ik_json_is_strict_when_a_distance_is_not_found(capsys, monkeypatch):
    """IKSolution.singular_distance is NaN when the search finds no singular pose: null in the JSON."""
    monkeypatch.setattr(IKSolution, "singular_distance", property(lambda self: math.nan))
    code, report = ik_json(capsys, *POSE_ARGS, "--arm-angle", repr(PSI_DEG))
    assert code == 0 and len(report["solutions"]) == 4
    assert all(s["singular_distance_deg"] is None for s in report["solutions"])


def test_text_output_has_no_negative_zero(capsys):
    code, out, _ = run(capsys, "escape", "-1e-136", *map(str, Q_DEG[1:]))
    assert code == 0 and "-0.0000" not in out and "    0.0000" in out
    # an absurd joint value (found by the fuzz below; it once printed -inf) is refused up front
    code, out, err = run(capsys, "escape", "--no-jump", "0", "-2e307", "0", "0", "81", "81", "0")
    assert code == 2 and out == "" and "q2 = -2e+307 degrees is beyond +-5.73e+07 degrees" in err


# ---- usage errors -----------------------------------------------------------------------------------

PSI = ["--arm-angle", "0"]
RT_TAIL = "[0,0,0,0],[0,9E9,9E9,9E9,9E9,9E9]]"
Q7 = ["1", "2", "3", "4", "5", "6", "7"]
STEP = ["--step", "20", "--no-distance"]


@pytest.mark.parametrize(
    ("argv", "message"),
    [
        # the pose
        (["ik", *PSI], "give the pose as --xyz X Y Z (mm)"),
        (["ik", "--rpy", "0", "0", "0", *PSI], "give the pose as --xyz X Y Z (mm)"),
        (["ik", *POSE_ARGS, "--robtarget", ROBTARGET], "--robtarget, not both"),
        (["ik", "--xyz", "1", "2", "--quat", *QUAT, *PSI], "--xyz takes 3 numbers (millimetres), got 2"),
        (
            ["ik", "--xyz", "1", "2", "3", "4", "--quat", *QUAT, *PSI],
            "--xyz takes 3 numbers (millimetres), got 4",
        ),
        (["ik", "--xyz", "1", "x", "3", "--quat", *QUAT, *PSI], "--xyz: 'x' is not a number"),
        (["ik", "--xyz", "1", "", "3", "--quat", *QUAT, *PSI], "--xyz: '' is not a number"),
        (["ik", "--xyz", "1", "nan", "3", "--quat", *QUAT, *PSI], "--xyz: 'nan' is not a finite number"),
        (["ik", "--xyz", "1", "2", "inf", "--quat", *QUAT, *PSI], "--xyz: 'inf' is not a finite number"),
        (["ik", "--xyz", "-inf", "2", "3", "--quat", *QUAT, *PSI], "--xyz: '-inf' is not a finite number"),
        (["ik", "--xyz", "1e999", "2", "3", "--quat", *QUAT, *PSI], "--xyz: '1e999' is not a finite number"),
        (["ik", "--xyz", *XYZ, "--rpy", "0", "nan", "0", *PSI], "--rpy: 'nan' is not a finite number"),
        (["ik", "--xyz", *XYZ, "--rpy", "0", "0", *PSI], "--rpy takes 3 numbers (degrees), got 2"),
        (["ik", "--xyz", *XYZ, *PSI], "give the orientation as --rpy R P Y (deg) or --quat W X Y Z"),
        (["ik", *POSE_ARGS, "--rpy", "0", "0", "0", *PSI], "--quat W X Y Z, one of them"),
        (["ik", "--xyz", *XYZ, "--quat", "2", "0", "0", "0", *PSI], "--quat: quaternion norm 2 is not 1"),
        (["ik", "--xyz", *XYZ, "--quat", "0", "0", "0", "0", *PSI], "--quat: quaternion norm 0 is not 1"),
        (
            ["ik", "--xyz", *XYZ, "--quat", "1e200", "1e200", "0", "0", *PSI],
            "quaternion norm 1.41421e+200 is not 1",
        ),
        (["ik", "--xyz", *XYZ, "--quat", "1", "0", "0", *PSI], "--quat takes 4 numbers (w x y z), got 3"),
        (["ik", "--xyz", "--quat", *QUAT, *PSI], "argument --xyz: expected at least one argument"),
        # the configuration
        ([*["ik", *POSE_ARGS, *PSI], "--config", "+", "x", "-"], "--config takes three signs s2 s6 sdet"),
        ([*["ik", *POSE_ARGS, *PSI], "--config", "+", "-"], "each + or - (or 1, -1), got + -"),
        ([*["ik", *POSE_ARGS, *PSI], "--config", "2", "1", "1"], "got 2 1 1"),
        ([*["ik", *POSE_ARGS, *PSI], "--config", "+", "+", "+", "+"], "got + + + +"),
        # the arm angle
        (["ik", *POSE_ARGS], "give --arm-angle DEG (or a robtarget whose eax_a holds it)"),
        (["ik", "--robtarget", ROBTARGET.replace(repr(PSI_DEG), "9E9", 1)], "give --arm-angle DEG"),
        (["ik", "--robtarget", ROBTARGET.replace(repr(PSI_DEG), "9E+09", 1)], "give --arm-angle DEG"),
        (["ik", *POSE_ARGS, "--arm-angle", "nan"], "--arm-angle: 'nan' is not a finite number"),
        (["ik", *POSE_ARGS, "--arm-angle", "ten"], "--arm-angle: 'ten' is not a number"),
        (["ik", *POSE_ARGS, "--arm-angle"], "argument --arm-angle: expected one argument"),
        (["ik", "--robtarget", ROBTARGET, "--convention", "seed"], "use --convention abb or --arm-angle"),
        (["ik", *POSE_ARGS, *PSI, "--convention", "kuka"], "invalid choice: 'kuka'"),
        # malformed robtargets
        (["ik", "--robtarget", "[[1,2,3],[1,0,0,0]]", *PSI], "robtarget: expected 4 groups"),
        (["ik", "--robtarget", "[[1,2,3],[1,0,0,0]," + RT_TAIL[:-1], *PSI], "robtarget: unbalanced brackets"),
        (
            ["ik", "--robtarget", "[[1,2,3],[1,0,0,0]," + RT_TAIL + "]", *PSI],
            "robtarget: unbalanced brackets",
        ),
        (["ik", "--robtarget", "[[1,2,x],[1,0,0,0]," + RT_TAIL, *PSI], "'x' in the position"),
        (
            ["ik", "--robtarget", "[[1,2],[1,0,0,0]," + RT_TAIL, *PSI],
            "expected 3 values in the position, got 2",
        ),
        (
            ["ik", "--robtarget", "[[1,2,3],[2,0,0,0]," + RT_TAIL, *PSI],
            "robtarget: quaternion norm 2 is not 1",
        ),
        (
            ["ik", "--robtarget", "[[1,2,3],[1,0,0,0],[0.5,0,0,0],[0,0,0,0,0,0]]", *PSI],
            "cf1 must be an integer",
        ),
        (["ik", "--robtarget", "[[1,2,3],[1,0,0,0],[0,0,0,0],[nan,0,0,0,0,0]]"], "non-finite value 'nan'"),
        (["ik", "--robtarget", "[[1,2,3] [1,0,0,0]," + RT_TAIL, *PSI], "a ',' is missing"),
        (["ik", "--robtarget", "[[1,2,3],[1,0,0,0]," + RT_TAIL + " x", *PSI], "text after the literal"),
        (["ik", "--robtarget", "", *PSI], "robtarget: the text is empty"),
        (["ik", "--robtarget", "hello", *PSI], "robtarget: expected a bracketed literal"),
        (["ik", "--robtarget", "[" * 30000, *PSI], "more than 20000"),
        (["ik", "--robtarget", ROBTARGET, "--rpy", "0", "0", "0"], "--robtarget holds the orientation"),
        # the reference
        (["ik", *POSE_ARGS, *PSI, "--reference", "q"], "--reference 'q': use z, y, axis1 or a non-zero"),
        (["ik", *POSE_ARGS, *PSI, "--reference", "0,0,0"], "--reference '0,0,0'"),
        (["ik", *POSE_ARGS, *PSI, "--reference", "1,2"], "--reference '1,2'"),
        (["arm-angles", *POSE_ARGS, "--reference", "1,nan,0"], "--reference '1,nan,0'"),
        (["escape", *Q7, "--reference", "zz"], "--reference 'zz'"),
        # arm-angles
        (["arm-angles", "--quat", *QUAT], "give the pose as --xyz"),
        (["arm-angles", *POSE_ARGS, "--step", "0"], "--step must be between 0.05 and 45 degrees, got 0"),
        (["arm-angles", *POSE_ARGS, "--step", "100"], "--step must be between 0.05 and 45 degrees, got 100"),
        (["arm-angles", *POSE_ARGS, "--step", "-2"], "--step must be between 0.05 and 45 degrees, got -2"),
        (["arm-angles", *POSE_ARGS, "--step", "abc"], "--step: 'abc' is not a number"),
        (["arm-angles", *POSE_ARGS, "--step", "inf"], "--step: 'inf' is not a finite number"),
        (["arm-angles", *POSE_ARGS, "--best", "--no-distance"], "leave out --no-distance and --all"),
        (["arm-angles", *POSE_ARGS, "--best", "--all"], "leave out --no-distance and --all"),
        (["arm-angles", *POSE_ARGS, *STEP, "--plot", "map.txt"], "use a .png, .svg or .pdf file name"),
        (["arm-angles", *POSE_ARGS, *STEP, "--plot", ""], "--plot needs a file name"),
        (["arm-angles", *POSE_ARGS, *STEP, "--config", "+", "+"], "--config takes three signs"),
        # escape
        (["escape", "1", "2", "3", "4", "5", "6"], "a pose is 7 joint values q1..q7 in degrees, got 6"),
        (["escape"], "a pose is 7 joint values q1..q7 in degrees, got 0"),
        (["escape", *Q7, "8"], "got 8"),
        (["escape", "1", "2", "3", "x", "5", "6", "7"], "q4: 'x' is not a number"),
        (["escape", "1", "2", "3", "nan", "5", "6", "inf"], "finite numbers, got q4=nan, q7=inf"),
        (["escape", *Q7, "--jointtarget", JOINTTARGET], "give the joint values or --jointtarget, not both"),
        (["escape", "--jointtarget", JOINTTARGET, "--rad"], "--rad is for joint values typed as numbers"),
        (["escape", "--jointtarget", "junk"], "jointtarget: expected a bracketed literal"),
        (["escape", "--jointtarget", "[[0,0,0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]]"], "axis 7 (eax_a) is 9E9"),
        (
            ["escape", "--jointtarget", "[[0,0,0,0,0],[0,9E9,9E9,9E9,9E9,9E9]]"],
            "jointtarget: expected 6 robot axes, got 5",
        ),
        (
            ["escape", *Q7, "--clearance", "0"],
            "--clearance must be more than 0 and at most 90 degrees, got 0",
        ),
        (["escape", *Q7, "--clearance", "-5"], "at most 90 degrees, got -5"),
        (["escape", *Q7, "--clearance", "1000"], "at most 90 degrees, got 1000"),
        (["escape", *Q7, "--clearance", "nan"], "--clearance: 'nan' is not a finite number"),
        (["escape", *Q7, "--clearance", "five"], "--clearance: 'five' is not a number"),
    ],
)
def test_usage_errors_are_one_line_and_exit_2(capsys, argv, message):
    code, out, err = run(capsys, *argv)
    assert code == 2
    assert out == ""
    assert err.startswith(f"yumi-pin {argv[0]}: error: "), err
    assert message in err
    assert "Traceback" not in err and err.count("\n") == 1 and err.endswith("\n")


@pytest.mark.parametrize(
    "argv",
    [["ik", *POSE_ARGS, *PSI, "--step", "2"], ["arm-angles", *POSE_ARGS, *PSI], ["escape", *Q7, "--all"]],
)
def test_an_option_of_another_command_is_one_line(capsys, argv):
    code, out, err = run(capsys, *argv)
    assert code == 2 and out == "" and "unrecognized arguments" in err and err.count("\n") == 1


def test_reference_vectors_of_any_scale(capsys):
    """A direction is a direction: 1e300,1e300,0 does not overflow and 1e-200,1e-200,0 is not 'zero'."""
    psi = repr(math.degrees(arm_angle(Q, "abb", [1.0, 1.0, 0.0])))
    _, base = ik_json(capsys, *POSE_ARGS, "--arm-angle", psi, "--reference", "1,1,0")
    assert any(same_joints(s["q_deg"], Q_DEG) for s in base["solutions"])
    for text in ("1e300,1e300,0", "1e-200,1e-200,0", "5,5,0"):
        code, report = ik_json(capsys, *POSE_ARGS, "--arm-angle", psi, "--reference", text)
        assert code == 0 and report["solutions"] == base["solutions"]


# ---- fuzzing ----------------------------------------------------------------------------------------
# Random argument lists: option names, each followed by about as many values as it takes, and junk
# tokens. Whatever they are, main returns 0, 1 or 2 and never raises; a 2 is one line on stderr; a 0
# or 1 leaves stderr empty (but for the note of a plot written). Prefixes of valid options, before or
# after the random part, get the calls past the parser; each is chosen to keep a call fast.

FUZZ = settings(max_examples=40, deadline=None, suppress_health_check=[HealthCheck.too_slow])

WORDS = ["", " ", "-", "--", "+", "-1", "+1", "1e999", "-inf", "NaN", "9E9", "9E+09", "0x10", "1_000"]
WORDS += ["\u0661\u0662", "\u22121", "\x00", "\U0001f916", "1,0,0", "0,0,0", "1,2", "z", "y", "axis1"]
WORDS += ["abb", "seed", "out.png", "out.txt", "[[", "[]", "CONST robtarget p := [[", ROBTARGET, JOINTTARGET]
junk = st.one_of(
    st.floats(allow_nan=True, allow_infinity=True).map(repr),  # nan, inf, 1e+308, -0.0, 5e-324
    st.floats(-800, 800).map(lambda v: f"{v:g}"),  # plausible millimetres and degrees
    st.integers(-400, 400).map(str),
    st.sampled_from(WORDS),
    st.text(max_size=8),
)


def _args(options: dict[str, tuple[int, st.SearchStrategy]]):
    """Argument lists from ``options`` (name: how many values it takes, a strategy of valid values):
    either valid options with the right number of valid values, or options with about the right
    number of mostly valid values mixed with junk tokens."""

    def noisy(n: int, valid: st.SearchStrategy) -> st.SearchStrategy:
        size = st.one_of(st.just(n), st.integers(max(0, n - 1), n + 1))
        return size.flatmap(lambda k: st.lists(st.one_of(valid, valid, valid, junk), min_size=k, max_size=k))

    def clauses(values, extra):
        return st.one_of(
            *[values(n, v).map(lambda vs, name=name: [name, *vs]) for name, (n, v) in options.items()], *extra
        )

    clean = clauses(lambda n, v: st.lists(v, min_size=n, max_size=n), [])
    mixed = clauses(noisy, [junk.map(lambda v: [v])])
    flat = lambda cs: [token for c in cs for token in c]  # noqa: E731
    return st.one_of(st.lists(clean, max_size=3).map(flat), st.lists(mixed, max_size=5).map(flat))


number = st.one_of(st.floats(-800, 800).map(lambda v: f"{v:g}"), st.integers(-400, 400).map(str))
unit = st.floats(-1, 1).map(repr)
NONE = st.nothing()


@pytest.fixture(scope="module")
def fuzz_dir(tmp_path_factory):
    """The working folder of the fuzzed calls (module-scoped: hypothesis reruns the test body)."""
    return tmp_path_factory.mktemp("fuzz")


def _fuzz(argv: list[str], cwd) -> None:
    code, out, text = run_main(argv, cwd)  # cwd: a drawn --plot name writes into a temporary folder
    assert isinstance(code, int) and code in (0, 1, 2), (argv, code, text)
    assert "Traceback" not in text, (argv, text)
    if code == 2:
        assert text.count("\n") == 1 and text.endswith("\n") and ": error: " in text, (argv, text)
    else:
        others = [line for line in text.splitlines() if not line.startswith("wrote ")]
        assert warnings_only("\n".join(others)), (argv, text)
        if "--json" in argv:
            strict_json(out)


POSE_OPTIONS = {
    "--xyz": (3, number),
    "--rpy": (3, number),
    "--quat": (4, st.one_of(unit, st.sampled_from(["1", "0"]))),
    "--robtarget": (1, st.sampled_from([ROBTARGET, ROBTARGET.replace(repr(PSI_DEG), "9E9", 1)])),
    "--config": (3, st.sampled_from(["+", "-", "1", "-1", "+1"])),
    "--all": (0, NONE),
    "--json": (0, NONE),
    "--convention": (1, st.sampled_from(["abb", "seed"])),
    "--reference": (1, st.sampled_from(["z", "y", "axis1", "1,0,0", "0,0.6,0.8", "-1,2,3", "1e300,1,0"])),
    "--abb": (0, NONE),
}
# Prefixes, before or after the random part (later options win): none; a pose out of reach within
# the limits, either side; a reachable pose without the limits, last, so its pose and arm angle
# stand. --all is never drawn: a random pose without the limits at an arm angle with no solution
# can sweep for the nearest feasible arm angle for tens of seconds.
IK_PREFIXES = st.one_of(
    st.tuples(st.just([]), st.just(False)),
    st.tuples(st.just([*FAR_POSE, "--arm-angle", "0"]), st.booleans()),
    st.tuples(st.just([*POSE_ARGS, "--all", "--arm-angle", repr(PSI_DEG)]), st.just(True)),
)
IK_OPTIONS = {k: v for k, v in POSE_OPTIONS.items() if k != "--all"}
IK_OPTIONS |= {"--arm-angle": (1, number), "--rapid": (0, NONE)}


@FUZZ
@given(prefix_last=IK_PREFIXES, rest=_args(IK_OPTIONS))
def test_fuzz_ik(fuzz_dir, prefix_last, rest):
    prefix, last = prefix_last
    _fuzz(["ik", *rest, *prefix] if last else ["ik", *prefix, *rest], fuzz_dir)


MAP_OPTIONS = {k: v for k, v in POSE_OPTIONS.items() if k != "--all"} | {
    "--step": (1, st.sampled_from(["10", "20", "30", "45"])),
    "--plot": (1, st.sampled_from(["map.png", "map.svg", "map.pdf", "MAP.PNG"])),
    "--best": (0, NONE),
    "--no-distance": (0, NONE),
}
# a sweep of ~1 s (test_arm_angles_* sweep finer; --all, every configuration, takes several)
FAST = ["--step", "45", "--no-distance"]


def _slow_step(argv: list[str]) -> bool:
    """Whether the --step that counts (the last) is a valid step under 10 deg: many seconds."""
    values = [argv[i + 1] for i, a in enumerate(argv[:-1]) if a == "--step"]
    try:
        return 0.05 <= float(values[-1]) < 10
    except (IndexError, ValueError):
        return False


@FUZZ
@given(prefix=st.sampled_from([[], FAR_POSE, POSE_ARGS]), last=st.booleans(), rest=_args(MAP_OPTIONS))
def test_fuzz_arm_angles(fuzz_dir, prefix, last, rest):
    argv = ["arm-angles", *rest, *prefix, *FAST] if last else ["arm-angles", *FAST, *prefix, *rest]
    assume(not _slow_step(argv))
    _fuzz(argv, fuzz_dir)


ESCAPE_OPTIONS = {
    "--rad": (0, NONE),
    "--jointtarget": (1, st.sampled_from([JOINTTARGET, "[[0,0,0,0,0,0],[0,9E9,9E9,9E9,9E9,9E9]]"])),
    "--clearance": (1, st.floats(0.5, 30).map(repr)),
    "--no-jump": (0, NONE),
    "--convention": (1, st.sampled_from(["abb", "seed"])),
    "--reference": (1, st.sampled_from(["z", "y", "axis1", "1,0,0", "0,0.6,0.8"])),
    "--json": (0, NONE),
    "--rapid": (0, NONE),
    "--abb": (0, NONE),
    "--arm": (1, st.sampled_from(["yumi", "iiwa", "kuka"])),
    "--urdf": (1, st.sampled_from(["missing.urdf", ""])),
}
angle = st.one_of(
    st.floats(-200, 200).map(repr),
    st.integers(-180, 180).map(str),
    st.sampled_from(["0", "-90", "90", "1e300"]),
)
joint = st.one_of(angle, angle, angle, junk)


@FUZZ
@given(
    q=st.one_of(*(st.lists(j, min_size=7, max_size=7) for j in (angle, joint)), st.lists(joint, max_size=9)),
    last=st.booleans(),
    rest=_args(ESCAPE_OPTIONS),
)
def test_fuzz_escape(fuzz_dir, q, last, rest):
    # --no-jump: the jump to another solution of a singular pose (q = 0, hypothesis's favourite)
    # searches for seconds; test_escape_a_singular_pose_reports_what_it_did covers it
    argv = ["escape", "--no-jump", *rest, *q] if last else ["escape", "--no-jump", *q, *rest]
    _fuzz(argv, fuzz_dir)

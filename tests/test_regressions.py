"""One regression test per cause the hardening issue (15) lists, outside the pose and output files
(those are in tests/cli/test_files_cli.py): each once ended in a traceback, a hang, or wrong or
invalid output. See docs/reliability.md."""

from __future__ import annotations

import json
import math
import threading
import time

import numpy as np
import pytest

import yumi_pin
import yumi_pin.arms
import yumi_pin.geometry
import yumi_pin.inverse.rapid
import yumi_pin.kinematics
import yumi_pin.kinematics.collision
import yumi_pin.kinematics.srdf
import yumi_pin.seed
import yumi_pin.singularities
from conftest import run_main
from yumi_pin import YUMI
from yumi_pin.tolerances import MOVE_MAX_STEP_FLOOR, MOVE_MAX_STEPS

POSE = ["10", "20", "30", "40", "50", "60", "70"]


def strict_json(text: str):
    """``json.loads`` that refuses NaN and Infinity, as any JSON parser but Python's does."""

    def refuse(name):
        raise ValueError(f"not JSON: {name}")

    return json.loads(text, parse_constant=refuse)


def one_error_line(code: int, err: str, *needles: str) -> None:
    lines = err.strip().splitlines()
    assert code == 2 and len(lines) == 1 and "error:" in lines[0], err
    assert "Traceback" not in err
    for needle in needles:
        assert needle in lines[0], lines[0]


# ---- reference directions --------------------------------------------------------------------


@pytest.mark.parametrize("scale", ["1e-13", "1e-300", "1e154", "1e300"])
def test_a_reference_direction_of_any_length_is_the_same_direction(scale):
    """``--reference 1e-13,0,0`` once passed the CLI and raised in the library; one longer than
    1e154 overflowed and the arm angle came out "undefined" with exit 0."""
    code, out, err = run_main(["fk", *POSE, "--reference", f"{scale},{scale},0", "--json"])
    assert code == 0, err
    plain = strict_json(run_main(["fk", *POSE, "--reference", "1,1,0", "--json"])[1])
    assert strict_json(out)["arm_angle_deg"] == pytest.approx(plain["arm_angle_deg"], abs=1e-12)
    assert plain["arm_angle_deg"]["abb"] is not None
    q = np.radians([float(v) for v in POSE])
    expected = yumi_pin.arm_angle(q, reference=[1.0, 1.0, 0.0])
    assert yumi_pin.arm_angle(q, reference=[float(scale)] * 2 + [0.0]) == pytest.approx(expected, abs=1e-12)


# ---- overflow ---------------------------------------------------------------------------------


def test_show_refuses_a_timeout_time_sleep_cannot_take():
    """``show A2a --timeout 1e10`` once raised OverflowError after the server had started."""
    code, out, err = run_main(["show", "A2a", "--timeout", "1e10"])
    one_error_line(code, err, "--timeout", "at most")
    assert out == ""


def test_joint_values_that_overflow_are_refused_up_front():
    """``fk --rad --json 1e308 0 0 0 0 0 0`` once printed ``Infinity`` (invalid JSON), and "inf"
    in text."""
    for argv in (["fk", "--rad", "--json", "1e308", *["0"] * 6], ["fk", "--rad", "1e308", *["0"] * 6]):
        code, out, err = run_main(argv)
        one_error_line(code, err, "q1 = 1e+308 radians is beyond")
        assert out == ""
    code, _, err = run_main(["classify", "1e15", *["0"] * 6])
    one_error_line(code, err, "q1 = 1e+15 degrees is beyond")
    with pytest.raises(ValueError, match="within"):
        yumi_pin.fk([1e308, 0, 0, 0, 0, 0, 0])


def test_json_output_has_no_nan_or_infinity():
    from yumi_pin.cli.json_output import dumps

    text = dumps({"a": [1.0, math.nan], "b": {"c": math.inf}, "d": np.float64(-math.inf), "e": np.arange(2)})
    out = strict_json(text)
    assert out["a"] == [1.0, None] and out["b"] == {"c": None} and out["d"] is None and out["e"] == [0, 1]
    assert out["null_reasons"] == {
        "a[1]": "not a finite number (nan)",
        "b.c": "not a finite number (inf)",
        "d": "not a finite number (-inf)",
    }
    assert "null_reasons" not in strict_json(dumps({"a": 1.0}))


# ---- the tolerance 0 ------------------------------------------------------------------------


def test_tol_zero_classifies_an_exactly_singular_pose_as_singular():
    """``classify 0 0 0 0 0 0 0 --tol-deg 0`` once called an exactly singular pose regular. The
    distance found to it is rounding (~1e-16 rad), within the solver's own precision."""
    code, out, err = run_main(["classify", *["0"] * 7, "--tol-deg", "0", "--json"])
    assert code == 0, err
    report = strict_json(out)
    assert report["singular"] is True and report["rank"] == 5 and report["tol_deg"] == 0
    assert yumi_pin.classify(np.zeros(7), tol=0).singular
    # and one rounding-sized step away it is regular at tol 0 (the test can fail)
    assert not yumi_pin.classify(np.full(7, 1e-6), tol=0).singular


# ---- joint limits ---------------------------------------------------------------------------


@pytest.mark.parametrize("command", ["classify", "arm-angle", "fk", "collisions", "escape"])
def test_a_pose_outside_the_limits_is_said(command):
    """A pose outside the joint limits (400 deg) was once accepted silently by classify,
    arm-angle and show."""
    pose = ["400", "20", "30", "40", "50", "60", "70"]
    code, out, err = run_main([command, *pose])
    assert code in (0, 1), err
    warning = [line for line in err.splitlines() if "warning:" in line]
    assert len(warning) == 1
    assert "q1 = 400.0000 deg is 231.5000 deg above its upper limit 168.5000 deg" in warning[0]
    code, out, err = run_main([command, *pose, "--json"])
    assert code in (0, 1) and "warning" not in err
    assert strict_json(out)["within_limits"] is False
    code, out, err = run_main([command, *pose, "--strict-limits"])
    one_error_line(code, err, "outside the joint limits (--strict-limits)", "q1 = 400.0000 deg")
    code, out, err = run_main([command, *POSE, "--strict-limits", "--json"])
    assert code in (0, 1) and err == "" and strict_json(out)["within_limits"] is True


def test_show_says_a_pose_outside_the_limits(tmp_path):
    pose = ["0", "0", "0", "0", "0", "200", "0"]
    code, out, err = run_main(["show", "--deg", *pose, "--html", str(tmp_path / "p.html")])
    assert code == 0 and out.startswith("wrote "), err
    assert "q6 = 200.0000 deg is 62.0000 deg above its upper limit 138.0000 deg" in err
    code, _, err = run_main(["show", "--deg", *pose, "--html", str(tmp_path / "q.html"), "--strict-limits"])
    one_error_line(code, err, "outside the joint limits")
    assert not (tmp_path / "q.html").exists()


def test_the_api_results_carry_the_limits_flag():
    inside = np.radians([10.0, 20, 30, 40, 50, 60, 70])
    outside = inside + np.array([0, 0, 0, 0, 0, 0, 2 * math.pi])  # q7 = 430 deg: the same pose, outside
    for q, flag in ((inside, True), (outside, False)):
        assert yumi_pin.classify(q).within_limits is flag
        assert yumi_pin.classify(q).to_dict()["within_limits"] is flag
        assert yumi_pin.algorithmic_singularities(q).within_limits is flag
        assert yumi_pin.kinematic_limitation(q).within_limits is flag
        assert yumi_pin.escape(q).start_within_limits is flag
    batch = yumi_pin.classify_batch(np.stack([inside, outside]))
    assert batch.within_limits.tolist() == [True, False]
    assert [batch.record(i)["within_limits"] for i in range(2)] == [True, False]
    np.testing.assert_array_equal(
        YUMI.outside_limits(outside), [0, 0, 0, 0, 0, 0, outside[6] - YUMI.upper[6]]
    )


# ---- the Python API -------------------------------------------------------------------------


@pytest.mark.parametrize("dtype", [complex, bool, object, "m8[s]"])
def test_the_api_refuses_arrays_that_are_not_real_numbers(dtype):
    """Complex arrays were once cast silently (a ComplexWarning, wrong answers)."""
    q = np.zeros(7, dtype=dtype)
    for fn in (
        yumi_pin.fk,
        yumi_pin.classify,
        yumi_pin.jacobian,
        yumi_pin.arm_angle,
        yumi_pin.kinematics.collision.self_collision,
    ):
        with pytest.raises(ValueError, match=r"must be 7 numbers .*dtype"):
            fn(q)
    with pytest.raises(ValueError, match="dtype"):
        yumi_pin.classify_batch(np.zeros((2, 7), dtype=dtype))


def _within(seconds: float, fn):
    """``fn()``'s result or exception, failing the test if it has not returned after ``seconds``."""
    box: dict = {}

    def run():
        try:
            box["value"] = fn()
        except Exception as exc:
            box["error"] = exc

    worker = threading.Thread(target=run, daemon=True)
    worker.start()
    worker.join(seconds)
    assert not worker.is_alive(), f"still running after {seconds} s"
    return box


def test_move_arm_angle_with_a_tiny_max_step_returns_or_raises_promptly():
    """``move_arm_angle(q, 0.1, max_step=1e-300)`` once never returned."""
    q = np.radians([10.0, 20, 30, 40, 50, 60, 70])
    start = time.perf_counter()
    box = _within(5, lambda: yumi_pin.move_arm_angle(q, 0.1, max_step=1e-300))
    assert isinstance(box["error"], ValueError) and "at least 0.0001" in str(box["error"])
    assert time.perf_counter() - start < 1.0
    # at the floor it gets there, in 0.01 / 1e-4 = 100 steps: within a second (the bound;
    # about 0.1 s here, so the margin is tenfold on a noisy machine)
    start = time.perf_counter()
    box = _within(10, lambda: yumi_pin.move_arm_angle(q, 0.01, max_step=MOVE_MAX_STEP_FLOOR))
    assert time.perf_counter() - start < 1.0
    moved = box["value"]
    assert yumi_pin.arm_angle(moved) - yumi_pin.arm_angle(q) == pytest.approx(0.01, abs=1e-9)
    np.testing.assert_allclose(yumi_pin.fk(moved), yumi_pin.fk(q), atol=1e-9)


def test_move_arm_angle_gives_up_after_its_step_cap():
    q = np.radians([10.0, 20, 30, 40, 50, 60, 70])
    delta = 1.5 * MOVE_MAX_STEPS * MOVE_MAX_STEP_FLOOR  # more steps than the cap
    box = _within(30, lambda: yumi_pin.move_arm_angle(q, delta, max_step=MOVE_MAX_STEP_FLOOR))
    error = box["error"]
    assert isinstance(error, yumi_pin.ArmAngleError) and f"in {MOVE_MAX_STEPS} steps" in str(error)


@pytest.mark.parametrize(
    ("call", "message"),
    [
        (
            lambda q: yumi_pin.kinematics.singular_values(q, length=0),
            "length must be a positive number of metres",
        ),
        (
            lambda q: yumi_pin.kinematics.dimensionless_jacobian(q, length=0),
            "length must be a positive number",
        ),
        (lambda q: yumi_pin.singularities.circuits(np.zeros((6, 7))), "screw 1 is the zero screw"),
        (lambda q: yumi_pin.singularities.circuits(np.full((6, 7), np.nan)), "screws must be finite numbers"),
        (lambda q: yumi_pin.within_limits(q, tol=math.nan), "tol must be a non-negative number"),
        (lambda q: yumi_pin.kinematics.null_space(q, rtol=math.nan), "rtol must be a relative tolerance"),
        (lambda q: yumi_pin.singularities.lost_motion(q, rank=-1), "rank must be a whole number 0..6"),
        (lambda q: yumi_pin.nearest_singular(q, max_iter=0), "max_iter must be a whole number from 1"),
        (lambda q: yumi_pin.nearest_singular(q, corank=True), "corank must be 1 or 2"),
    ],
)
def test_the_api_says_what_is_wrong_with_a_tolerance_length_or_count(call, message):
    """``singular_values(q, length=0)`` and ``circuits`` of zeros or NaN once ended in "SVD did not
    converge"; ``dimensionless_jacobian(q, length=0)`` returned inf; ``within_limits(q, tol=nan)``,
    ``null_space(q, rtol=nan)``, ``lost_motion(q, rank=-1)`` accepted nonsense."""
    with pytest.raises(ValueError, match=message):
        call(np.radians([10.0, 20, 30, 40, 50, 60, 70]))


def test_circuits_of_huge_and_tiny_screws_are_those_of_the_screws():
    s = yumi_pin.State(np.zeros(7)).screws
    expected = yumi_pin.singularities.circuits(s)
    assert expected  # the zero pose is singular
    assert (
        yumi_pin.singularities.circuits(s * 1e300) == expected
        and yumi_pin.singularities.circuits(s * 1e-300) == expected
    )


# ---- found by the fuzz suite as it landed (tests/test_fuzz_cli.py, tests/test_fuzz_api_all.py) --


def test_no_command_is_one_error_line():
    code, out, err = run_main([])
    one_error_line(code, err, "give a command")
    assert "fk" in out  # the help, listing the commands


def test_a_warning_does_not_come_before_a_later_mistake():
    code, _, err = run_main(["fk", *["0"] * 6, "400", "--reference", "x"])
    one_error_line(code, err, "--reference 'x'")


@pytest.mark.parametrize("text", ["\x85", "\u2028", "\x9b"])
def test_messages_stay_one_line_with_any_control_character(text):
    code, _, err = run_main(["urdf", text])
    one_error_line(code, err)
    assert text not in err


def test_a_tolerance_beyond_180_deg_is_refused():
    """``check-path p.csv --tol-deg 1e10`` and ``classify_batch(q, tol_deg=1e10)`` once overflowed."""
    with pytest.raises(ValueError, match=r"at most 3\.14159 rad"):
        yumi_pin.classify_batch(np.zeros((2, 7)), tol_deg=1e10)
    with pytest.raises(ValueError, match="at most"):
        yumi_pin.classify(np.zeros(7), tol=4.0)
    code, _, err = run_main(["classify", *POSE, "--tol-deg", "1e10"])
    one_error_line(code, err, "must be at most 180 degrees")
    code, out, _ = run_main(["tables", "--tol-deg", "-0"])
    assert "within 0 deg" in out and "within -0 deg" not in out  # -0 is 0


def test_the_sign_of_an_exactly_zero_minor_is_zero():
    """At q2 = q6 = 0, det J_-3 is exactly zero; rounding gave it either sign, and the label
    flipped with a turn of q1."""
    q = np.radians([0, 0, 0, 0, 114.59155902616465, 0, 0])
    turned = q + np.array([2 * math.pi, 0, 0, 0, 0, 0, 0])
    assert tuple(yumi_pin.config_label(q)) == tuple(yumi_pin.config_label(turned)) == (0, 0, 0)
    np.testing.assert_array_equal(yumi_pin.config_label(np.stack([q, turned]))[:, 2], [0, 0])
    assert yumi_pin.config_label(np.radians([10.0, 20, 30, 40, 50, 60, 70]))[2] != 0


def test_the_lost_motion_is_the_same_at_a_turn_of_q1():
    for q, arm in ((np.radians([160.6967116933954, 0, 0, 0, 0, 0, 0]), YUMI), (np.zeros(7), yumi_pin.IIWA)):
        turned = q + np.array([2 * math.pi, 0, 0, 0, 0, 0, 0])
        a = np.array([w.vector for w in yumi_pin.singularities.lost_motion(q, arm=arm)])
        b = np.array([w.vector for w in yumi_pin.singularities.lost_motion(turned, arm=arm)])
        assert len(a) == len(b) >= 1
        np.testing.assert_allclose(a, b, atol=1e-9)


@pytest.mark.parametrize(
    ("call", "exception", "message"),
    [
        (lambda: yumi_pin.arms.write_urdf("/proc/version"), ValueError, "cannot write"),
        (lambda: yumi_pin.kinematics.srdf.write_srdf("/proc/nope/x"), ValueError, "/proc/nope"),
        (lambda: yumi_pin.seed.paper_example(None), ValueError, "case must be a case label"),
        (lambda: yumi_pin.geometry.describe((), []), ValueError, "lines must be one or more Line"),
        (lambda: yumi_pin.geometry.describe(None, []), ValueError, "axes must be joint numbers"),
        (lambda: yumi_pin.geometry.matrix_to_rpy(np.zeros(9)), ValueError, "3x3"),
        (lambda: yumi_pin.geometry.matrix_to_rpy(np.eye(3) + 1j), ValueError, "complex"),
        (lambda: yumi_pin.geometry.matrix_to_rpy(np.full((3, 3), np.nan)), ValueError, "finite"),
        (
            lambda: yumi_pin.inverse.rapid.format_robtarget(yumi_pin.fk(np.zeros(7)), 0.1, None),
            ValueError,
            "conf must be",
        ),
        (lambda: yumi_pin.classify_batch(np.zeros((2, 7)), progress=1), ValueError, "progress must be"),
        (lambda: yumi_pin.ik(yumi_pin.fk(np.zeros(7)).astype(complex), 0.0), ValueError, "complex"),
        (
            lambda: yumi_pin.inverse.rapid.format_robtarget(yumi_pin.fk(np.zeros(7)), 10**400, (0, 0, 0, 4)),
            ValueError,
            "finite",
        ),
        (
            lambda: yumi_pin.kinematics.srdf.srdf_string(samples=10**20),
            ValueError,
            "samples must be a whole number",
        ),
        (
            lambda: yumi_pin.kinematics.singular_values(np.zeros(7), length=5e-324),
            ValueError,
            "positive number of metres, at least 1e-09",
        ),
    ],
)
def test_the_api_raises_value_error_naming_the_problem(call, exception, message):
    with pytest.raises(exception, match=message):
        call()


@pytest.mark.parametrize("command", [["classify", "--file"], ["check-path"]])
def test_a_file_with_poses_outside_the_limits_is_said(tmp_path, command):
    path = tmp_path / "poses.csv"
    path.write_text("q1,q2,q3,q4,q5,q6,q7\n10,20,30,40,50,60,70\n400,20,30,40,50,60,70\n", encoding="utf-8")
    code, out, err = run_main([*command, str(path)])
    assert code in (0, 1) and out
    warning = "1 of 2 poses are outside" if command[0] == "classify" else "1 of 2 samples are outside"
    assert err.count("\n") == 1 and warning in err and "line 3: q1 = 400.0000 deg" in err
    code, out, err = run_main([*command, str(path), "--json"])
    assert code in (0, 1) and err == ""
    report = strict_json(out)
    flags = [r["within_limits"] for r in (report if command[0] == "classify" else report["sample_by_sample"])]
    assert flags == [True, False]
    code, _, err = run_main([*command, str(path), "--strict-limits"])
    one_error_line(code, err, "line 3 is outside the joint limits (--strict-limits)")

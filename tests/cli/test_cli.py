"""The yumi-pin command line, in process and as the installed console script."""

from __future__ import annotations

import csv
import io
import json
import shutil
import subprocess
import sys
from pathlib import Path

import numpy as np
import pytest

from yumi_pin import algorithmic_singularities, arm_angle, classify, config_label, fk, kinematic_limitation
from yumi_pin.arms import urdf_string
from yumi_pin.cli import main
from yumi_pin.seed import UNLISTED_SINGULAR_DEG, paper_examples


def run(capsys, *argv: str) -> tuple[int, str, str]:
    code = main(list(argv))
    out, err = capsys.readouterr()
    return code, out, err


def test_fk_json_in_degrees(capsys):
    q_deg = [104, -31, 1, -18, -55, 117, 69]
    code, out, _ = run(capsys, "fk", *map(str, q_deg), "--json")
    assert code == 0
    report = json.loads(out)
    pose = fk(np.radians(q_deg))
    np.testing.assert_allclose(report["position_mm"], pose[:3, 3] * 1000)
    np.testing.assert_allclose(report["position_mm"], [32.02, 91.43, 763.94], atol=0.005)
    np.testing.assert_allclose(report["rpy_deg"], [157.59, 43.43, 170.70], atol=0.005)
    np.testing.assert_allclose(report["matrix_m"], pose)  # the 4x4 pose in metres, as fk returns it
    assert "matrix" not in report  # one unit per field: no key without one
    w, x, y, z = report["quaternion_wxyz"]
    assert w >= 0 and np.isclose(w * w + x * x + y * y + z * z, 1)
    assert report["within_limits"] is True
    assert report["q_deg"] == q_deg


def test_fk_rad_and_text(capsys):
    code, out, _ = run(capsys, "fk", "--rad", *(["0"] * 7))
    assert code == 0
    assert "341.5000  0.0000  598.0000" in out
    assert "0.0000  90.0000  0.0000" in out
    code, out, _ = run(capsys, "fk", *(["200"] * 7))
    assert "within joint limits: no" in out
    code, out, _ = run(capsys, "fk", "-1e-3", "-.5", "-40", "0", "0", "0", "-2E+1", "--json")
    assert code == 0
    assert json.loads(out)["q_deg"] == [-0.001, -0.5, -40, 0, 0, 0, -20]
    code, _, err = run(capsys, "fk", "0", "0", "0", "-inf", "0", "0", "0")
    assert code == 2 and "q4=-inf" in err


@pytest.mark.parametrize(
    ("argv", "message"),
    [
        (["fk", "1", "2", "3"], "a pose is 7 joint values q1..q7 in degrees, got 3"),
        (["fk", "1", "2", "3", "x", "5", "6", "7"], "q4: 'x' is not a number"),
        (["fk", "1", "2", "3", "nan", "5", "6", "inf"], "finite numbers, got q4=nan, q7=inf"),
        (["arm-angle", "1", "2"], "a pose is 7 joint values q1..q7 in degrees, got 2"),
        (["arm-angle", *["0"] * 7, "--reference", "x"], "--reference 'x': use z, y, axis1 or a non-zero"),
        (["arm-angle", *["0"] * 7, "--reference", "0,0,0"], "non-zero direction X,Y,Z"),
        (["arm-angle", *["0"] * 7, "--reference", "1,2"], "--reference '1,2'"),
        (["fk", *["0"] * 7, "--reference", "1,0,nan"], "--reference '1,0,nan'"),
        (["arm-angle", *["0"] * 7, "--convention", "kuka"], "invalid choice: 'kuka'"),
        (["fk", *["0"] * 7, "--bogus"], "unrecognized arguments: --bogus"),
        (["classify", "1", "2"], "a pose is 7 joint values q1..q7 in degrees, got 2"),
        (["classify", *["0"] * 7, "--tol-deg", "-1"], "non-negative number of degrees"),
        (["classify", "--file", "/nonexistent/poses.csv"], "no such file"),
    ],
)
def test_bad_input_is_one_line_and_exit_2(capsys, argv, message):
    code, out, err = run(capsys, *argv)
    assert code == 2
    assert out == ""
    assert message in err
    assert "Traceback" not in err and err.count("\n") == 1


def test_urdf_stdout_and_file(capsys, tmp_path):
    code, out, _ = run(capsys, "urdf")
    assert code == 0 and out == urdf_string()
    target = tmp_path / "out" / "arm.urdf"
    code, _, err = run(capsys, "urdf", "-o", str(target))
    assert code == 0 and target.read_text() == urdf_string()
    assert str(target) in err


def test_urdf_unwritable_path(capsys, tmp_path):
    blocker = tmp_path / "file"
    blocker.write_text("")
    code, _, err = run(capsys, "urdf", "-o", str(blocker / "arm.urdf"))
    assert code == 2 and "cannot write" in err


def test_tables(capsys):
    code, out, _ = run(capsys, "tables")
    assert code == 0
    for ex in paper_examples():
        assert ex.case in out and ex.condition in out
    assert "all 23 examples agree with the seed" in out
    code, out, _ = run(capsys, "tables", "--json")
    assert code == 0
    rows = json.loads(out)
    assert [r["case"] for r in rows] == [ex.case for ex in paper_examples()]
    assert all(r["sv_ratio"] < 1e-3 for r in rows if r["case"] != "Fig4")
    assert all(r["agrees"] for r in rows)


def test_tables_exits_non_zero_when_an_example_disagrees(capsys):
    code, out, _ = run(capsys, "tables", "--tol-deg", "0.2")
    assert code == 1
    assert "2 of 23 examples disagree with the seed: A1c, B4c" in out
    code, out, _ = run(capsys, "tables", "--json", "--tol-deg", "0.2")
    assert code == 1 and not all(r["agrees"] for r in json.loads(out))


def test_joints(capsys):
    code, out, _ = run(capsys, "joints", "--json")
    assert code == 0
    rows = json.loads(out)
    assert [r["abb_axis"] for r in rows] == [1, 2, 7, 3, 4, 5, 6]
    assert rows[3]["lower_deg"] == pytest.approx(-123.5)


def test_no_command_prints_help(capsys):
    code, out, _ = run(capsys)
    assert code == 2 and "usage: yumi-pin" in out


def test_module_and_console_script():
    done = subprocess.run(
        [sys.executable, "-m", "yumi_pin", "fk", "0", "0", "0", "0", "0", "0", "0", "--json"],
        capture_output=True,
        text=True,
        check=True,
    )
    assert json.loads(done.stdout)["position_mm"] == pytest.approx([341.5, 0, 598])
    beside = Path(sys.executable).with_name("yumi-pin")  # the venv's bin, even when not activated
    script = str(beside) if beside.exists() else shutil.which("yumi-pin")
    assert script is not None, "the yumi-pin console script is not installed"
    done = subprocess.run([script, "fk", "1", "2"], capture_output=True, text=True)
    assert done.returncode == 2 and "got 2" in done.stderr and "Traceback" not in done.stderr


def test_fk_json_has_arm_angle_and_configuration(capsys):
    q_deg = [104, -31, 1, -18, -55, 117, 69]
    q = np.radians(q_deg)
    _, out, _ = run(capsys, "fk", *map(str, q_deg), "--json")
    report = json.loads(out)
    assert report["arm_angle_reference"] == "z"
    assert report["arm_angle_deg"]["abb"] == pytest.approx(19.58, abs=0.005)  # RobotStudio
    assert report["arm_angle_deg"]["seed"] == pytest.approx(-19.92, abs=0.005)
    assert report["config_label"] == list(config_label(q))
    _, out, _ = run(capsys, "fk", *map(str, q_deg), "--json", "--reference", "y")
    assert json.loads(out)["arm_angle_deg"]["abb"] == pytest.approx(-165.56, abs=0.005)
    _, out, _ = run(capsys, "fk", *map(str, q_deg))
    assert "abb (RobotStudio): 19.5774" in out and "seed (Eq. 14):     -19.9248" in out
    assert f"sign det J_-3): {config_label(q)}" in out


def test_arm_angle_command_matches_the_api(capsys):
    q_deg = [0, -31.12, 61.30, -65.33, -132.67, -20.55, 0]
    q = np.radians(q_deg)
    code, out, _ = run(capsys, "arm-angle", *map(str, q_deg), "--json")
    assert code == 0
    report = json.loads(out)
    assert report["arm_angle_deg"]["abb"] == pytest.approx(np.degrees(arm_angle(q, "abb")), abs=1e-12)
    assert report["arm_angle_deg"]["seed"] == pytest.approx(np.degrees(arm_angle(q, "seed")), abs=1e-12)
    found = algorithmic_singularities(q)
    assert report["algorithmic_singularities"]["names"] == ["augmentation"] == list(found)
    measures = report["algorithmic_singularities"]["measures"]
    assert measures["shoulder_abs_q2_deg"] == pytest.approx(31.12)
    assert measures["augmentation_rad_per_rad"] == pytest.approx(found.measures["augmentation"])
    assert report["config_label"] == list(config_label(q))
    lim = kinematic_limitation(q)
    assert report["kinematic_limitation"]["distance_deg"] == pytest.approx(np.degrees(lim.distance))
    code, out, _ = run(capsys, "arm-angle", *map(str, q_deg))
    assert code == 0
    assert "algorithmic singularities (abb, tol 0.001): augmentation" in out
    assert f"abb (RobotStudio): {np.degrees(arm_angle(q)):.4f}" in out


def test_arm_angle_command_options(capsys):
    q_deg = ["104", "-31", "1", "-18", "-55", "117", "69"]
    _, out, _ = run(capsys, "arm-angle", *q_deg, "--convention", "seed", "--json")
    report = json.loads(out)
    assert list(report["arm_angle_deg"]) == ["seed"]
    assert report["algorithmic_singularities"]["convention"] == "seed"
    _, out, _ = run(capsys, "arm-angle", *q_deg, "--reference", "0,1,0", "--json")
    report = json.loads(out)
    assert report["reference"] == [0.0, 1.0, 0.0]
    assert report["arm_angle_deg"]["abb"] == pytest.approx(-165.56, abs=0.005)
    q_rad = [str(v) for v in np.radians([float(v) for v in q_deg])]
    _, out, _ = run(capsys, "arm-angle", "--rad", *q_rad, "--json")
    assert json.loads(out)["arm_angle_deg"]["abb"] == pytest.approx(19.58, abs=0.005)


def test_arm_angle_command_at_a_representation_singularity(capsys):
    # q = 0 except q2, q4, q6 chosen so the WCP is straight above the shoulder (see test_arm_angles)
    code, out, _ = run(capsys, "arm-angle", "0", "-20", "0", "-52.251669397876", "0", "30", "0", "--json")
    assert code == 0
    report = json.loads(out)
    assert report["arm_angle_deg"] == {"abb": None, "seed": None}
    assert "representation singularity" in report["undefined"]["abb"]
    assert "representation" in report["algorithmic_singularities"]["names"]
    assert report["algorithmic_singularities"]["measures"]["augmentation_rad_per_rad"] is None
    _, out, _ = run(capsys, "arm-angle", "0", "-20", "0", "-52.251669397876", "0", "30", "0")
    assert "representation singularity: the line from the shoulder to the WCP" in out
    _, out, _ = run(capsys, "fk", "0", "-20", "0", "-52.251669397876", "0", "30", "0", "--json")
    assert json.loads(out)["arm_angle_deg"]["abb"] is None


def test_classify_one_pose(capsys):
    ex = next(e for e in paper_examples() if e.case == "A3a")
    code, out, _ = run(capsys, "classify", *map(str, ex.q_deg), "--json")
    assert code == 0
    report = json.loads(out)
    expected = classify(ex.q).to_dict()
    for key in ("rank", "singular", "cases", "listed", "circuits", "conditions", "distance_deg", "nearest"):
        assert (
            report[key] == pytest.approx(expected[key])
            if key in ("distance_deg", "nearest")
            else report[key] == expected[key]
        )
    assert report["cases"] == ["A3a"] and len(report["lost_motion"]) == 1
    code, out, _ = run(capsys, "classify", *map(str, ex.q_deg))
    assert code == 0 and "singular, rank 5: A3a" in out and "two planar pencils" in out
    code, out, _ = run(capsys, "classify", "--rad", *map(str, ex.q))
    assert "singular, rank 5: A3a" in out
    code, out, _ = run(capsys, "classify", "30", "-89.48", "17.32", "-62.73", "122", "80.72", "30")
    assert code == 0 and "regular (rank 6)" in out


def test_listed_is_a_claim_about_singular_poses_only(capsys, tmp_path):
    # a regular pose is neither listed nor unlisted: null, not false (which reads as "unlisted")
    fig4 = ["30", "-89.48", "17.32", "-62.73", "122", "80.72", "30"]
    _, out, _ = run(capsys, "classify", *fig4, "--json")
    report = json.loads(out)
    assert report["singular"] is False and report["listed"] is None
    unlisted = UNLISTED_SINGULAR_DEG["generic"]
    _, out, _ = run(capsys, "classify", *map(repr, unlisted), "--json")
    assert json.loads(out)["singular"] is True and json.loads(out)["listed"] is False
    path = tmp_path / "two.csv"
    path.write_text("q1,q2,q3,q4,q5,q6,q7\n" + ",".join(fig4) + "\n" + ",".join(map(repr, unlisted)) + "\n")
    _, out, _ = run(capsys, "classify", "--file", str(path), "--json")
    assert [r["listed"] for r in json.loads(out)] == [None, False]
    _, out, _ = run(capsys, "classify", "--file", str(path), "--format", "csv")
    assert [row["listed"] for row in csv.DictReader(io.StringIO(out))] == ["", "false"]


def test_classify_csv_and_npy_files(capsys, tmp_path):
    poses = [ex.q_deg for ex in paper_examples()]
    csv_path = tmp_path / "poses.csv"
    csv_path.write_text("q1,q2,q3,q4,q5,q6,q7\n" + "\n".join(",".join(map(str, q)) for q in poses) + "\n")
    code, out, _ = run(capsys, "classify", "--file", str(csv_path), "--json")
    assert code == 0
    reports = json.loads(out)
    assert len(reports) == len(poses)
    np.testing.assert_allclose([r["q_deg"] for r in reports], poses, atol=1e-12)
    for r, ex in zip(reports, paper_examples(), strict=True):
        assert (ex.case in r["cases"]) if ex.singular else not r["singular"]
    npy_path = tmp_path / "poses.npy"
    np.save(npy_path, np.radians(np.array(poses[:3])))
    code, out, _ = run(capsys, "classify", "--file", str(npy_path), "--rad", "--json")
    assert [r["cases"] for r in json.loads(out)] == [r["cases"] for r in reports[:3]]
    code, out, _ = run(capsys, "classify", "--file", str(csv_path))
    assert code == 0 and "line 2" in out and "A1a" in out and "unlisted" not in out


@pytest.mark.parametrize(
    ("content", "message"),
    [
        ("q1,q2,q3,q4,q5,q6,q7\n1,2,3,4,5,6,7\n1,2,x,4,5,6,7\n", "line 3: q3: 'x' is not a number"),
        ("q1,q2,q3,q4,q5,q6,q7\n1,2,3,4,5,6\n", "line 2: 6 values, but the header has 7 columns"),
        ("a,b,c\n1,2,3\n", "line 1: the header must name q1..q7 (the seed's order) or rax_1..rax_6, eax_a"),
        ("q1,q2,q3\n1,2,3\n", "line 1: the header must name q1..q7; missing q4, q5, q6, q7"),
        ("", "empty"),
        ("q1,q2,q3,q4,q5,q6,q7\n", "no poses after the header"),
        ("q1,q2,q3,q4,q5,q6,q7\n1,2,3,nan,5,6,7\n", "line 2: a pose must be 7 finite numbers"),
    ],
)
def test_classify_bad_files_name_the_line(capsys, tmp_path, content, message):
    path = tmp_path / "bad.csv"
    path.write_text(content)
    code, out, err = run(capsys, "classify", "--file", str(path))
    assert code == 2
    assert message in err and "Traceback" not in err and err.count("\n") == 1
    # the whole file is checked before the work starts: nothing is classified or written
    assert "line " not in out


def test_classify_csv_from_a_spreadsheet(capsys, tmp_path):
    # a byte-order mark, Windows line ends, upper-case names, extra columns in any order, comments
    path = tmp_path / "sheet.csv"
    rows = [
        "# exported",
        "name,Q7,Q6,Q5,Q4,Q3,Q2,Q1",
        "A1a,30,30,30,-90,30,0,30",
        "Fig4,30,80.72,122,-62.73,17.32,-89.48,30",
    ]
    path.write_bytes(("\ufeff" + "\r\n".join(rows) + "\r\n").encode("utf-8"))
    code, out, _ = run(capsys, "classify", "--file", str(path), "--json")
    assert code == 0
    reports = json.loads(out)
    assert reports[0]["cases"] == ["A1a"] and not reports[1]["singular"]


def test_classify_bad_npy(capsys, tmp_path):
    path = tmp_path / "bad.npy"
    np.save(path, np.zeros((3, 6)))
    code, _, err = run(capsys, "classify", "--file", str(path))
    assert code == 2 and "expected an n x 7 array" in err
    path.write_bytes(b"not numpy")
    code, _, err = run(capsys, "classify", "--file", str(path))
    assert code == 2 and "not a readable .npy array" in err
    code, _, err = run(capsys, "classify", "1", "2", "3", "4", "5", "6", "7", "--file", str(path))
    assert code == 2 and "not both" in err


# ---- show and gallery (meshcat scenes) ------------------------------------------------------------


def test_show_html_writes_one_self_contained_page(capsys, tmp_path):
    out = tmp_path / "b3b.html"
    code, text, err = run(capsys, "show", "B3b", "--html", str(out))
    assert code == 0 and err == "" and str(out) in text
    page = out.read_text(encoding="utf-8")
    assert "MeshCat.Viewer" in page and "Case B3b" in page and "belong to a regulus" in page
    code, _, _ = run(
        capsys,
        "show",
        "--deg",
        "30",
        "0",
        "100.28",
        "71.62",
        "10.92",
        "52.33",
        "30",
        "--arm-angle",
        "both",
        "--html",
        str(tmp_path / "pose.html"),
    )
    page = (tmp_path / "pose.html").read_text(encoding="utf-8")
    assert code == 0 and "A2b" in page and "psi (ABB)" in page and "phi (Eq. 14)" in page
    code, _, _ = run(capsys, "show", "fig3", "--html", str(tmp_path / "fig3.html"))
    assert code == 0 and "Fig. 3: the arm angle" in (tmp_path / "fig3.html").read_text(encoding="utf-8")


@pytest.mark.parametrize(
    ("argv", "message"),
    [
        (["show"], "say what to show"),
        (["show", "A9"], "unknown case 'A9'"),
        (["show", "--deg", "1", "2", "3"], "7 joint values"),
        (["show", "--deg", "1", "2", "3", "4", "5", "6", "x"], "q7: 'x' is not a number"),
        (["show", "A2a", "--deg", *["0"] * 7], "not both"),
        (["show", "fig3", "--arm-angle", "abb"], "gallery figure"),
        (["show", "A2a", "--html", "/nonexistent/dir/x.html"], "cannot write"),
        (["show", "A2a", "--arm-angle", "ABB"], "invalid choice"),
        (["gallery", "--out", "/dev/null"], "not a folder"),
        (["gallery", "--out", ""], "needs a folder name"),
        (["show", "A2a", "--html", ""], "needs a file name"),
        (["show", "A2a", "--timeout", "-1"], "non-negative number of seconds"),
        (["show", "A2a", "--timeout", "nan"], "non-negative number of seconds"),
        (["show", "A2a", "--port", "70000"], "not a port number"),
        (["show", "A2a", "--port", "0"], "not a port number"),
        (["show", "fig3", "--reference", "y"], "gallery figure"),
        (["show", "fig2a", "--tol-deg", "0.2"], "gallery figure"),
        (["gallery", "--out", "x", "--only", "fig5"], "no figure 'fig5'"),
    ],
)
def test_show_and_gallery_mistakes_are_one_line_and_exit_2(capsys, argv, message):
    code, _, err = run(capsys, *argv)
    assert code == 2 and message in err and len(err.strip().splitlines()) == 1 and "Traceback" not in err


def test_gallery_command(capsys, tmp_path):
    argv = ["gallery", "--out", str(tmp_path / "g"), "--only", "fig2a", "FIG4", "--no-thumbnails"]
    code, out, _ = run(capsys, *argv)
    assert code == 0 and "2 figure pages and an index" in out and "Chromium" not in out
    assert sorted(p.name for p in (tmp_path / "g").iterdir()) == ["fig2a.html", "fig4.html", "index.html"]


def test_gallery_pictures_its_pages_by_default(chromium, capsys, tmp_path):
    code, out, _ = run(capsys, "gallery", "--out", str(tmp_path), "--only", "fig2b")
    assert code == 0 and str(tmp_path / "thumbs" / "fig2b.png") in out
    assert (tmp_path / "thumbs" / "fig2b.png").read_bytes()[:8] == b"\x89PNG\r\n\x1a\n"
    assert '<img src="thumbs/fig2b.png"' in (tmp_path / "index.html").read_text(encoding="utf-8")


def test_show_serves_the_scene_until_interrupted(tmp_path):
    """The installed console script: prints the URL, serves meshcat's page, stops on Ctrl-C."""
    import signal
    import urllib.request

    exe = Path(sys.executable).with_name("yumi-pin")
    # Ctrl-C in a terminal: SIGINT at its default, whatever this process inherited (a job started in
    # the background, as `nohup ... &`, has it ignored, and its children would never see the SIGINT)
    proc = subprocess.Popen(
        [str(exe), "show", "A2b"],
        stdout=subprocess.PIPE,
        stderr=subprocess.PIPE,
        text=True,
        preexec_fn=lambda: signal.signal(signal.SIGINT, signal.SIG_DFL),
    )
    try:
        line = proc.stdout.readline()
        assert "serving at http://127.0.0.1:" in line, line + proc.stderr.read()
        url = line.split("serving at ")[1].split()[0]
        with urllib.request.urlopen(url, timeout=10) as response:
            assert response.status == 200 and b"main.min.js" in response.read()
        proc.send_signal(signal.SIGINT)
        out, err = proc.communicate(timeout=20)
    finally:
        if proc.poll() is None:
            proc.kill()
    assert proc.returncode == 0 and "stopped" in out and "Traceback" not in err


def test_a_browser_draws_the_served_scene(chromium, tmp_path):
    """``show`` without --html: a real browser opens the printed URL and gets the scene over meshcat's
    websocket."""
    from conftest import drawn_pixels
    from yumi_pin.viz import screenshot

    exe = Path(sys.executable).with_name("yumi-pin")
    proc = subprocess.Popen([str(exe), "show", "B3b", "--timeout", "120"], stdout=subprocess.PIPE, text=True)
    try:
        line = proc.stdout.readline()
        url = line.split("serving at ")[1].split()[0]
        lit, other = drawn_pixels(screenshot(url, tmp_path / "served.png", (1000, 700)))
    finally:
        proc.kill()
        proc.wait(timeout=20)
    assert lit > 500 and other > 5000


def test_show_fig4_takes_either_convention_and_a_negative_reference_vector(capsys, tmp_path):
    code, _, err = run(capsys, "show", "Fig4", "--arm-angle", "seed", "--html", str(tmp_path / "f.html"))
    page = (tmp_path / "f.html").read_text(encoding="utf-8")
    assert code == 0 and err == "" and "Fig. 4" in page and "phi (Eq. 14)" in page
    code, out, err = run(capsys, "arm-angle", *["10"] * 7, "--reference", "-0.8,0.1,0.5")
    assert code == 0 and err == "" and "reference -0.8,0.1,0.5" in out


def test_gallery_only_writes_each_figure_once(capsys, tmp_path):
    code, out, _ = run(capsys, "gallery", "--out", str(tmp_path), "--only", "fig3", "FIG3", "--no-thumbnails")
    assert code == 0 and "1 figure page and an index" in out
    assert (tmp_path / "index.html").read_text(encoding="utf-8").count('href="fig3.html"') == 1


@pytest.mark.parametrize(
    "argv", [["ik", "--xyz", "0", "0", "--rapid", "\n"], ["classify", "--file", "a\nb.csv"], ["fk", "\x00"]]
)
def test_errors_stay_one_line_with_control_characters(capsys, argv):
    code, out, err = run(capsys, *argv)
    assert code == 2 and out == "" and err.count("\n") == 1 and ": error: " in err

"""``--abb``: joint values typed and printed in ABB's order (axes 1..6, then axis 7 = eax_a), and
files whose header (or .npy field names) say ABB's order; round trips against the seed's order,
one-line errors, and fuzzing of the flag and the header."""

from __future__ import annotations

import argparse
import csv
import io
import json
import math
import subprocess
import sys

import numpy as np
import pytest
from hypothesis import HealthCheck, event, given, settings
from hypothesis import strategies as st

from conftest import option_lists, run_main, warnings_only
from yumi_pin import YUMI
from yumi_pin.cli import main
from yumi_pin.cli.app import build_parser
from yumi_pin.inverse.rapid import parse_jointtarget
from yumi_pin.kinematics import from_abb, to_abb

ABB = ("rax_1", "rax_2", "rax_3", "rax_4", "rax_5", "rax_6", "eax_a")
#: The seed's A2b example (deg, q1..q7), and the same pose in ABB's order (axes 1..6, eax_a).
SEED_DEG = (30.0, 0.0, 100.28, 71.62, 10.92, 52.33, 30.0)
ABB_DEG = (30.0, 0.0, 71.62, 10.92, 52.33, 30.0, 100.28)
#: Elias & Wen's pose (deg), whose tool0 the ik tests solve for.
IK_DEG = (-16.6, -8.1, -93.2, 79.1, 175.8, 37.8, 199.8)


def run(capsys, *argv: str) -> tuple[int, str, str]:
    code = main(list(argv))
    out, err = capsys.readouterr()
    return code, out, err


def words(values) -> list[str]:
    return [repr(float(v)) for v in values]


def abb_words(q_deg) -> list[str]:
    """Joint values (deg, the seed's order) as ABB-order command-line words."""
    axes, eax_a = to_abb(np.asarray(q_deg, dtype=float))  # a permutation: any unit
    return words([*axes, eax_a])


def test_abb_order_by_hand():
    assert abb_words(SEED_DEG) == words(ABB_DEG)


def assert_abb(obj: dict, seed_deg) -> None:
    """``obj`` is ``{"rax_1": .., .., "eax_a": ..}`` in this order, the seed's values permuted."""
    assert list(obj) == list(ABB)
    axes, eax_a = to_abb(np.asarray(seed_deg, dtype=float))
    np.testing.assert_allclose(list(obj.values()), [*axes, eax_a], rtol=0, atol=1e-9)


# ---- commands that take joint values -----------------------------------------------------


@pytest.mark.parametrize("command", ["fk", "arm-angle", "classify"])
def test_typed_in_abb_order_same_result_as_the_seed_order(capsys, command):
    _, seed, _ = run(capsys, command, *map(str, SEED_DEG), "--json")
    code, abb, err = run(capsys, command, "--abb", *map(str, ABB_DEG), "--json")
    assert code == 0 and err == ""
    seed, abb = json.loads(seed), json.loads(abb)
    assert_abb(abb.pop("q_abb_deg"), seed["q_deg"])
    if command == "classify":
        assert_abb(abb.pop("nearest_abb_deg"), seed["nearest_deg"])
    assert abb == seed  # the seed-order keys stay, with the same values
    assert abb["q_deg"] == pytest.approx(SEED_DEG)


def test_text_prints_abb_order_with_abb_headings(capsys):
    code, out, _ = run(capsys, "fk", "--abb", *map(str, ABB_DEG))
    head = out.splitlines()[0]
    assert code == 0 and head.startswith("ABB rax_1..rax_6, eax_a (deg):")
    assert [float(v) for v in head.split(":")[1].split()] == pytest.approx(ABB_DEG)
    _, seed, _ = run(capsys, "fk", *map(str, SEED_DEG))
    assert seed.splitlines()[0].startswith("q1..q7 (deg):") and seed.splitlines()[1:] == out.splitlines()[1:]
    code, out, _ = run(capsys, "arm-angle", "--abb", *map(str, ABB_DEG))
    assert [float(v) for v in out.splitlines()[0].split(":")[1].split()] == pytest.approx(ABB_DEG)
    code, out, _ = run(capsys, "classify", "--abb", *map(str, ABB_DEG))
    lines = out.splitlines()
    assert [float(v) for v in lines[0].split(":")[1].split()] == pytest.approx(ABB_DEG)
    assert "singular, rank 5: A2b" in out and "(ABB rax_1..rax_6, eax_a, deg):" in lines[2]
    nearest = [float(v) for v in lines[3].split()]
    assert nearest[-1] == pytest.approx(100.28, abs=0.3) and nearest[2] == pytest.approx(71.62, abs=0.3)
    assert "circuits, seed joint numbers" in out and "{1, 3}: L1, L3 coincide" in out


def test_radians_and_another_arm(capsys):
    _, seed, _ = run(capsys, "classify", "--rad", *words(np.radians(SEED_DEG)), "--json")
    _, abb, _ = run(capsys, "classify", "--rad", "--abb", *words(np.radians(ABB_DEG)), "--json")
    assert json.loads(abb)["cases"] == json.loads(seed)["cases"] == ["A2b"]
    # the iiwa is numbered like its vendor: --abb changes nothing but the names
    q = ["10", "-20", "30", "40", "50", "60", "70"]
    _, seed, _ = run(capsys, "classify", "--arm", "iiwa", *q, "--json")
    _, abb, _ = run(capsys, "classify", "--arm", "iiwa", "--abb", *q, "--json")
    abb = json.loads(abb)
    assert list(abb.pop("q_abb_deg").values()) == pytest.approx([10, -20, 30, 40, 50, 60, 70])
    assert list(abb.pop("nearest_abb_deg").values()) == abb["nearest_deg"]
    assert abb == json.loads(seed)


def test_escape_in_abb_order(capsys):
    start_seed = SEED_DEG  # A2b: escaped by the 1-3 self-motion (the jump search is slower)
    _, seed, _ = run(capsys, "escape", *map(str, start_seed), "--no-jump", "--json")
    code, abb, _ = run(capsys, "escape", "--abb", *abb_words(start_seed), "--no-jump", "--json")
    assert code == 0
    seed, abb = json.loads(seed), json.loads(abb)
    assert_abb(abb.pop("start_abb_deg"), start_seed)
    escaped = abb.pop("q_abb_deg")
    assert_abb(escaped, seed["q_deg"])
    assert abb == seed
    # the jointtarget printed is in ABB's order: read back, it starts where the escape ended
    code, again, _ = run(capsys, "escape", "--abb", "--jointtarget", abb["jointtarget"], "--json")
    assert json.loads(again)["start_abb_deg"] == pytest.approx(escaped, abs=1e-5)
    code, text, _ = run(capsys, "escape", "--abb", *abb_words(start_seed), "--no-jump")
    first, _, q_line = text.splitlines()[:3]
    assert first.startswith("start (ABB rax_1..rax_6, eax_a, deg):")
    assert q_line.startswith("q (ABB rax_1..rax_6, eax_a, deg):")
    assert [float(v) for v in first.split(":")[1].split()[:7]] == pytest.approx(
        list(map(float, abb_words(start_seed)))
    )
    assert [float(v) for v in q_line.split(":")[1].split()] == pytest.approx(list(escaped.values()), abs=1e-4)


# ---- commands that print joint values ------------------------------------------------------


def _ik_pose_args() -> list[str]:
    from yumi_pin import arm_angle, fk
    from yumi_pin.geometry import matrix_to_quaternion

    q = np.radians(IK_DEG)
    pose = fk(q)
    return [
        "--xyz",
        *words(pose[:3, 3] * 1000),
        "--quat",
        *words(matrix_to_quaternion(pose[:3, :3])),
        "--arm-angle",
        repr(math.degrees(arm_angle(q))),
    ]


def test_ik_prints_solutions_in_abb_order(capsys):
    argv = ["ik", *_ik_pose_args(), "--config", "-", "+", "+"]
    _, seed, _ = run(capsys, *argv, "--json")
    code, abb, _ = run(capsys, *argv, "--abb", "--json")
    assert code == 0
    (s,) = json.loads(seed)["solutions"]
    (a,) = json.loads(abb)["solutions"]
    assert_abb(a.pop("q_abb_deg"), s["q_deg"])
    for got, want in zip(a.pop("alternatives_abb_deg"), s["alternatives_deg"], strict=True):
        assert_abb(got, want)
    assert a == s
    # the jointtarget (ABB's order by definition) holds the q_abb_deg values
    q = parse_jointtarget(a["jointtarget"]).q
    np.testing.assert_allclose(np.degrees(q), s["q_deg"], atol=1e-5)
    code, text, _ = run(capsys, *argv, "--abb")
    head, legend, row = text.splitlines()[1:4]
    assert "ABB rax_1..rax_6, eax_a (deg)" in head and "margin  to singular (deg)" in head
    assert "in brackets the certified bound" in legend
    values = [float(v) for v in row.split()[3:10]]
    assert values == pytest.approx(
        [*to_abb(np.array(s["q_deg"]))[0], to_abb(np.array(s["q_deg"]))[1]], abs=1e-4
    )
    assert values[-1] == pytest.approx(-93.2, abs=1e-3)  # q3 last, as ABB's axis 7


def test_arm_angles_best_in_abb_order(capsys):
    argv = ["arm-angles", *_ik_pose_args()[:9], "--config", "-", "+", "+", "--best", "--step", "20"]
    _, seed, _ = run(capsys, *argv, "--json")
    code, abb, _ = run(capsys, *argv, "--abb", "--json")
    assert code == 0
    (s,), (a,) = json.loads(seed)["best"], json.loads(abb)["best"]
    assert_abb(a.pop("q_abb_deg"), s["q_deg"])
    assert a == s
    code, text, _ = run(capsys, *argv, "--abb")
    best = next(line for line in text.splitlines() if line.startswith("best arm angle"))
    values = [float(v) for v in best.split("ABB axes =")[1].split()]
    assert values == pytest.approx(
        [*to_abb(np.array(s["q_deg"]))[0], to_abb(np.array(s["q_deg"]))[1]], abs=1e-4
    )


@pytest.mark.parametrize(
    "command",
    ["fk", "arm-angle", "classify", "check-path", "escape", "ik", "arm-angles", "show", "collisions"],
)
def test_every_joint_command_has_abb_in_its_help(command):
    sub = next(a for a in build_parser()._actions if isinstance(a, argparse._SubParsersAction))
    text = sub.choices[command].format_help()
    assert "--abb" in text and "rax_1..rax_6, eax_a" in " ".join(text.split())


def test_show_takes_abb_order(capsys, tmp_path):
    pytest.importorskip("meshcat")
    seed = ["30", "0", "30", "-90", "30", "30", "30"]
    abb = [seed[i] for i in YUMI.vendor_order]
    pages = [tmp_path / "seed.html", tmp_path / "abb.html"]
    for page, argv in zip(pages, (["--deg", *seed], ["--abb", "--deg", *abb]), strict=True):
        code, _, err = run(capsys, "show", *argv, "--html", str(page))
        assert code == 0, err
    caption = "q = (30.00, 0.00, 30.00, -90.00, 30.00, 30.00, 30.00) deg"
    assert all(caption in page.read_text(encoding="utf-8") for page in pages)
    code, _, err = run(capsys, "show", "--abb", "A2a")
    assert code == 2 and "--abb goes with --deg" in err


# ---- files -------------------------------------------------------------------------------------


def _poses(n: int = 12) -> np.ndarray:
    """The A2b example and random poses within the limits (deg, the seed's order)."""
    rng = np.random.default_rng(14)
    return np.vstack([SEED_DEG, np.degrees(rng.uniform(YUMI.lower, YUMI.upper, (n - 1, 7)))])


def _write_csv(path, header: list[str], rows: np.ndarray) -> None:
    path.write_text(",".join(header) + "\n" + "".join(",".join(map(repr, r)) + "\n" for r in rows.tolist()))


def _abb_columns(q_deg: np.ndarray) -> np.ndarray:
    axes, eax_a = to_abb(q_deg)
    return np.column_stack([axes, eax_a])


@pytest.fixture(scope="module")
def files(tmp_path_factory):
    """The same poses as a seed-order CSV, an ABB-header CSV (shuffled columns, mixed case, a t
    column), a structured .npy with ABB's field names, and a plain .npy in ABB's order."""
    folder = tmp_path_factory.mktemp("abb")
    q = _poses()
    t = np.arange(len(q)) * 0.5
    _write_csv(folder / "seed.csv", ["t", *(f"q{i}" for i in range(1, 8))], np.column_stack([t, q]))
    abb = _abb_columns(q)
    order = [6, 2, 0, 5, 1, 4, 3]  # any column order
    header = ["EAX_A", "rax_3", "Rax_1", "rax_6", "rax_2", "RAX_5", "rax_4", "t"]
    _write_csv(folder / "abb.csv", header, np.column_stack([abb[:, order], t]))
    fields = np.zeros(len(q), dtype=[(name, "f8") for name in (*ABB[::-1], "t")])
    for k, name in enumerate(ABB):
        fields[name] = abb[:, k]
    fields["t"] = t
    np.save(folder / "abb_fields.npy", fields)
    np.save(folder / "abb_plain.npy", abb)
    np.save(folder / "seed_plain.npy", q)
    return folder


@pytest.mark.parametrize(
    ("name", "flag"), [("abb.csv", []), ("abb_fields.npy", []), ("abb_plain.npy", ["--abb"])]
)
def test_classify_file_in_abb_order_equals_the_seed_order(capsys, files, name, flag):
    _, seed, _ = run(capsys, "classify", "--file", str(files / "seed.csv"), "--format", "jsonl")
    code, abb, err = run(capsys, "classify", "--file", str(files / name), *flag, "--format", "jsonl")
    assert code == 0 and err == ""
    seed = [json.loads(line) for line in seed.splitlines()]
    abb = [json.loads(line) for line in abb.splitlines()]
    assert len(abb) == len(seed) == 12 and abb[0]["cases"] == ["A2b"]
    for a, s in zip(abb, seed, strict=True):
        if flag:  # --abb prints ABB's order too
            assert_abb(a.pop("q_abb_deg"), s["q_deg"])
            nearest = a.pop("nearest_abb_deg")
            assert (nearest is None) == (s["nearest_deg"] is None)
        np.testing.assert_allclose(a.pop("q_deg"), s.pop("q_deg"), atol=1e-12)
        a.pop("pose"), s.pop("pose")  # "line 2" against "row 0"
        assert a.keys() == s.keys() and a["cases"] == s["cases"] and a["rank"] == s["rank"]


def test_classify_file_csv_output_in_abb_order(capsys, files):
    code, out, _ = run(capsys, "classify", "--file", str(files / "abb.csv"), "--abb", "--format", "csv")
    assert code == 0
    rows = list(csv.DictReader(io.StringIO(out)))
    head = list(rows[0])
    assert head[1:8] == [f"{n}_deg" for n in ABB] and f"nearest_{ABB[0]}_deg" in head
    assert [float(rows[0][f"{n}_deg"]) for n in ABB] == pytest.approx(ABB_DEG)
    assert rows[0]["listed"] == "true"
    regular = next(r for r in rows if r["singular"] == "false")
    assert regular["listed"] == ""  # no claim about a regular pose


def test_check_path_reads_abb_files(capsys, files):
    _, seed, _ = run(capsys, "check-path", str(files / "seed.csv"), "--json")
    for name in ("abb.csv", "abb_fields.npy"):  # the t column comes through from both
        code, abb, err = run(capsys, "check-path", str(files / name), "--json")
        assert json.loads(abb) == json.loads(seed) and code == 1 and err == ""  # A2b: meets a singularity
    code, abb, _ = run(capsys, "check-path", str(files / "abb.csv"), "--abb", "--json")
    samples = json.loads(abb)["sample_by_sample"]
    for s, expected in zip(samples, json.loads(seed)["sample_by_sample"], strict=True):
        assert_abb(s.pop("q_abb_deg"), expected["q_deg"])
        assert s == expected
    out_path = files / "samples.csv"
    run(capsys, "check-path", str(files / "abb.csv"), "--abb", "--samples", str(out_path))
    rows = list(csv.DictReader(out_path.open()))
    assert list(rows[0])[2:9] == [f"{n}_deg" for n in ABB] and "margin_eax_a_deg" in rows[0]
    assert [float(rows[0][f"{n}_deg"]) for n in ABB] == pytest.approx(ABB_DEG)
    code, text, _ = run(capsys, "check-path", str(files / "abb.csv"), "--abb")
    _, plain, _ = run(capsys, "check-path", str(files / "seed.csv"))
    (least,) = [line for line in text.splitlines() if line.startswith("least joint-limit margin")]
    (seed_least,) = [line for line in plain.splitlines() if line.startswith("least joint-limit margin")]
    joint = int(seed_least.split("(q")[1].split(",")[0])  # the seed's joint, and ABB's name beside it
    name = ABB[YUMI.joints[joint - 1].vendor_axis - 1]
    assert least == seed_least.replace(f"(q{joint},", f"(q{joint} = ABB {name},")


HEAD = "rax_1,rax_2,rax_3,rax_4,rax_5,rax_6,eax_a\n"
SPAN = "rax_1..rax_6, eax_a"


@pytest.mark.parametrize(
    ("content", "flag", "message"),
    [
        (
            "q1,q2,q3,q4,q5,q6,q7\n1,2,3,4,5,6,7\n",
            ["--abb"],
            "line 1: --abb says ABB's order, but the header",
        ),
        (
            "rax_1,rax_2,rax_3,rax_4,rax_5,rax_6\n1,2,3,4,5,6\n",
            [],
            f"line 1: the header names ABB's axes {SPAN}; missing eax_a",
        ),
        ("q1,rax_2\n1,2\n", [], f"line 1: the header names both q1..q7 (the seed's order) and {SPAN}"),
        (HEAD.replace("\n", ",RAX_1\n") + "1," * 7 + "1\n", [], "line 1: the header names rax_1 twice"),
        ("# comment\n\nx,y\n1,2\n", [], f"line 3: the header must name q1..q7 (the seed's order) or {SPAN}"),
        (
            HEAD + "1,2,3,4,5,6,7\n1,2,3,4,5,6,nan\n",
            [],
            "line 3: a pose must be 7 finite numbers, got eax_a=nan",
        ),
        (HEAD + "1,2,3,4,x,6,7\n", ["--abb"], "line 2: rax_5: 'x' is not a number"),
    ],
)
def test_bad_abb_headers_are_one_line_naming_file_and_line(capsys, tmp_path, content, flag, message):
    path = tmp_path / "bad.csv"
    path.write_text(content)
    for command in (["classify", "--file", str(path)], ["check-path", str(path)]):
        code, _, err = run(capsys, *command, *flag)
        assert code == 2 and f"{path} {message}" in err and err.count("\n") == 1, err


def test_bad_npy_files(capsys, tmp_path):
    path = tmp_path / "bad.npy"
    cases = [
        (np.zeros(2, dtype=[("rax_1", "f8"), ("q2", "f8")]), "names both q1..q7"),
        (np.zeros(2, dtype=[(n, "c16") for n in ABB]), "field 'rax_1' holds complex128, not one real number"),
        (np.zeros(2, dtype=[("a", "f8")]), "the array's fields must name q1..q7 (the seed's order) or"),
        (np.zeros((2, 7)) * 1j, "the array holds complex numbers (complex128), not real numbers"),
        (np.zeros(2, dtype=[(n, "f8") for n in (f"q{i}" for i in range(1, 8))]), "--abb says ABB's order"),
    ]
    for data, message in cases:
        np.save(path, data)
        code, _, err = run(capsys, "classify", "--file", str(path), "--abb")
        assert code == 2 and message in err and err.count("\n") == 1, (message, err)
    nan = np.zeros((3, 7))
    nan[2, 6] = math.nan
    np.save(path, nan)
    code, out, err = run(capsys, "classify", "--file", str(path), "--abb")
    assert code == 2 and "row 2: a pose must be 7 finite numbers, got eax_a=nan" in err
    assert "row " not in out  # the file is checked before any pose is classified


SIX = ["1", "2", "3", "4", "5", "6"]


@pytest.mark.parametrize(
    ("argv", "message"),
    [
        (
            ["fk", "--abb", "1", "2", "3"],
            f"a pose is 7 joint values in ABB's order ({SPAN}) in degrees, got 3",
        ),
        (["arm-angle", "--abb", "1", "2", "x", "4", "5", "6", "7"], "rax_3: 'x' is not a number"),
        (["classify", "--abb", *SIX, "nan"], "a pose must be 7 finite numbers, got eax_a=nan"),
        (["escape", "--abb", "--rad", *SIX, "inf"], "got eax_a=inf"),
        (["classify", "--abb", *SIX, "7", "--file", "x.csv"], "not both"),
    ],
)
def test_abb_mistakes_are_one_line_and_exit_2(capsys, argv, message):
    code, _, err = run(capsys, *argv)
    assert code == 2 and message in err and err.count("\n") == 1 and "Traceback" not in err


def test_as_a_subprocess():
    done = subprocess.run(
        [sys.executable, "-m", "yumi_pin", "fk", "--abb", *map(str, ABB_DEG), "--json"],
        capture_output=True,
        text=True,
        check=True,
    )
    report = json.loads(done.stdout)
    assert list(report["q_abb_deg"]) == list(ABB)
    assert list(report["q_abb_deg"].values()) == pytest.approx(ABB_DEG)
    expected = from_abb(np.radians(ABB_DEG[:6]), math.radians(ABB_DEG[6]))
    np.testing.assert_allclose(np.radians(report["q_deg"]), expected, atol=1e-12)
    assert report["q_deg"] == pytest.approx(SEED_DEG)


# ---- fuzzing -------------------------------------------------------------------------------------

FUZZ = settings(
    max_examples=40,
    deadline=None,
    derandomize=True,
    suppress_health_check=[HealthCheck.too_slow, HealthCheck.function_scoped_fixture],
)
junk = st.one_of(
    st.sampled_from(["", "-", "--", "nan", "\x00", ",", "rax_1", "eax_a", "1e400"]), st.text(max_size=5)
)
number = st.floats(-200, 200, allow_nan=False).map(repr)
OPTIONS = [["--abb"], ["--rad"], ["--json"], ["--arm", st.sampled_from(["yumi", "iiwa"])]]


def _fuzz(argv: list[str], cwd=None) -> tuple[int, str]:
    code, out, text = run_main(argv, cwd)
    assert code in (0, 1, 2) and "Traceback" not in text, (argv, code, text)
    if code == 2:
        assert text.count("\n") == 1 and ": error: " in text, (argv, text)
    else:
        assert warnings_only(text), (argv, text)
    return code, out


@FUZZ
@given(
    command=st.sampled_from(["fk", "arm-angle", "classify"]),
    rest=option_lists(OPTIONS, junk),
    values=st.one_of(
        st.lists(number, min_size=7, max_size=7), st.lists(st.one_of(number, number, junk), max_size=8)
    ),
)
def test_fuzz_the_abb_flag(command, rest, values):
    code, out = _fuzz([command, *rest, *values])
    event(f"exit {code}")
    if code == 0 and "--json" in rest and "--abb" in rest:
        assert list(json.loads(out)["q_abb_deg"]) == list(ABB)
        event("--abb --json answered")


#: Column names a fuzzed header is made of: ABB's, the seed's, t, and near misses.
NAMES = [*ABB, *(f"q{i}" for i in range(1, 8)), "t", "eax_b", "rax_7", "rax_0", " rax_1 ", "RAX_2", ""]


@FUZZ
@given(
    header=st.lists(st.sampled_from(NAMES), max_size=9),
    full=st.booleans(),
    data=st.data(),
    flags=st.lists(st.sampled_from(["--abb", "--rad"]), max_size=2, unique=True),
)
def test_fuzz_the_file_header(tmp_path_factory, header, full, data, flags):
    if full:  # often every one of ABB's names, shuffled, in any case, with other columns
        names = data.draw(st.permutations([n.upper() if data.draw(st.booleans()) else n for n in ABB]))
        header = names + data.draw(st.lists(st.sampled_from(["t", "eax_b", "rax_7", "x", ""]), max_size=2))
        if data.draw(st.integers(0, 3)) == 0:
            header.append(data.draw(st.sampled_from(NAMES)))  # sometimes one that conflicts
    rows = data.draw(
        st.lists(st.lists(number, min_size=len(header), max_size=len(header)), min_size=1, max_size=3)
    )
    damage = data.draw(st.sampled_from(["none", "none", "none", "junk", "short", "long"]))
    if damage == "junk" and header:
        rows[-1][data.draw(st.integers(0, len(header) - 1))] = data.draw(junk)
    elif damage in ("short", "long"):
        rows[-1] = rows[-1][:-1] if damage == "short" else [*rows[-1], "1"]
    folder = tmp_path_factory.mktemp("fuzz")
    (folder / "p.csv").write_text(",".join(header) + "\n" + "".join(",".join(r) + "\n" for r in rows))
    code, out = _fuzz(["classify", "--file", "p.csv", "--format", "jsonl", *flags], folder)
    names = [h.strip().lower() for h in header]
    if code != 0 or not all(names.count(n) == 1 for n in ABB) or any(n.startswith("q") for n in names):
        return
    event("a complete ABB header, read")
    # read in ABB's order: each pose is its row's values, permuted into q1..q7
    for line, row in zip(out.splitlines(), rows, strict=True):
        values = np.array([float(row[names.index(n)]) for n in ABB])
        q_deg = from_abb(values[:6], values[6])  # a permutation: any unit
        expected = np.degrees(q_deg) if "--rad" in flags else q_deg
        np.testing.assert_allclose(json.loads(line)["q_deg"], expected, rtol=1e-12, atol=1e-9)

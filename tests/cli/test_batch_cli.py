"""``classify --file`` on the batch engine (formats, streaming, bad rows) and ``check-path``."""

from __future__ import annotations

import csv
import json
import math

import numpy as np
import pytest
from hypothesis import HealthCheck, given, settings
from hypothesis import strategies as st

import yumi_pin as y
from conftest import option_lists, run_main, warnings_only
from yumi_pin import pose_files as poses
from yumi_pin.cli import main
from yumi_pin.seed import paper_example, paper_examples


def run(capsys, *argv: str) -> tuple[int, str, str]:
    code = main(list(argv))
    out, err = capsys.readouterr()
    return code, out, err


def no_constants(text: str):
    def reject(constant: str):
        raise AssertionError(f"{constant} in the JSON output: not JSON")

    return json.loads(text, parse_constant=reject)


FLOATS = ("clearance_deg", "distance_deg", "singular_distance_deg", "nearest_deg")


def assert_same_records(got: list[dict], expected: list[dict]) -> None:
    """The same decisions pose by pose, the numbers to 1e-9: the vectorised analysis of a pose can
    differ in the last bits with the other poses of its batch."""
    assert len(got) == len(expected)
    for a, b in zip(got, expected, strict=True):
        for key in FLOATS:
            if b[key] is None:
                assert a[key] is None, key
            else:
                assert np.allclose(a[key], b[key], rtol=1e-9, atol=1e-9), key
        assert {k: v for k, v in a.items() if k not in FLOATS} == {
            k: v for k, v in b.items() if k not in FLOATS
        }


@pytest.fixture(scope="module")
def poses_csv(tmp_path_factory):
    """The seed's examples and 40 random poses (degrees), as a CSV file."""
    rng = np.random.default_rng(51)
    q = np.vstack(
        [[e.q_deg for e in paper_examples()], np.degrees(rng.uniform(y.YUMI.lower, y.YUMI.upper, (40, 7)))]
    )
    path = tmp_path_factory.mktemp("batch") / "poses.csv"
    path.write_text(
        "q1,q2,q3,q4,q5,q6,q7\n" + "".join(",".join(repr(float(v)) for v in row) + "\n" for row in q)
    )
    return path, q


def test_every_format_says_the_same(capsys, poses_csv, tmp_path):
    path, q = poses_csv
    code, out, err = run(capsys, "classify", "--file", str(path), "--format", "jsonl")
    assert code == 0 and err == ""
    lines = [no_constants(line) for line in out.splitlines()]
    assert len(lines) == len(q) and lines[0]["pose"] == "line 2"
    code, out, _ = run(capsys, "classify", "--file", str(path), "--json")
    assert no_constants(out) == lines
    target = tmp_path / "out.csv"
    code, out, _ = run(capsys, "classify", "--file", str(path), "--format", "csv", "--output", str(target))
    assert code == 0 and out == ""
    rows = list(csv.DictReader(target.open()))
    assert [r["cases"].split() for r in rows] == [r["cases"] for r in lines]
    assert [r["singular"] == "true" for r in rows] == [r["singular"] for r in lines]
    for r, row in zip(rows, q, strict=True):
        assert [float(r[f"q{k}_deg"]) for k in range(1, 8)] == pytest.approx(row, abs=1e-9)
    for ex, r in zip(paper_examples(), lines, strict=False):
        assert (ex.case in r["cases"]) if ex.rank < 6 else not r["singular"]
        expected = y.classify(ex.q)
        assert r["rank"] == expected.rank and r["listed"] == expected.listed
        assert r["circuits"] == [list(c) for c in expected.circuits]
        if expected.singular:
            assert r["distance_deg"] == pytest.approx(expected.distance_deg, abs=1e-7)
    code, out, _ = run(
        capsys, "classify", "--file", str(path), "--workers", "2", "--engine", "numpy", "--format", "jsonl"
    )
    other = [no_constants(line) for line in out.splitlines()]
    assert code == 0 and len(other) == len(lines)
    assert code == 0
    assert_same_records(other, lines)


def test_streamed_in_chunks_with_the_same_result(capsys, poses_csv, monkeypatch, tmp_path):
    path, q = poses_csv
    code, whole, _ = run(capsys, "classify", "--file", str(path), "--format", "jsonl")
    monkeypatch.setattr(poses, "CHUNK_ROWS", 7)
    monkeypatch.setattr(poses.iter_pose_chunks, "__defaults__", (False, None, 7, False))
    monkeypatch.setattr(poses.checked_pose_chunks, "__defaults__", (False, None, 7, False))
    code, chunked, _ = run(capsys, "classify", "--file", str(path), "--format", "jsonl")
    assert code == 0
    assert_same_records(
        [json.loads(x) for x in chunked.splitlines()], [json.loads(x) for x in whole.splitlines()]
    )
    monkeypatch.setattr(poses.reading, "KEPT_ROWS", 10)  # too long to keep from the checking pass: read again
    code, again, _ = run(capsys, "classify", "--file", str(path), "--format", "jsonl")
    assert code == 0 and again == chunked
    npy = tmp_path / "poses.npy"
    np.save(npy, np.radians(q))
    code, out, _ = run(capsys, "classify", "--file", str(npy), "--rad", "--format", "jsonl")
    assert [json.loads(x)["cases"] for x in out.splitlines()] == [
        json.loads(x)["cases"] for x in whole.splitlines()
    ]
    assert json.loads(out.splitlines()[3])["pose"] == "row 3"


def test_a_bad_row_is_named_before_anything_is_classified_or_written(capsys, tmp_path, monkeypatch):
    monkeypatch.setattr(poses.iter_pose_chunks, "__defaults__", (False, None, 3, False))  # chunks of 3 rows
    good = [",".join(map(str, e.q_deg)) for e in paper_examples()[:5]]
    path = tmp_path / "bad.csv"
    path.write_text("q1,q2,q3,q4,q5,q6,q7\n" + "\n".join(good) + "\n1,2,3,4,5,oops,7\n" + good[0] + "\n")
    target = tmp_path / "out.json"
    code, out, err = run(capsys, "classify", "--file", str(path), "--json", "--output", str(target))
    assert code == 2 and out == ""
    assert err.count("\n") == 1 and "line 7: q6: 'oops' is not a number" in err and "Traceback" not in err
    assert not target.exists()  # the whole file is checked first: no output file is started
    npy = tmp_path / "bad.npy"
    q = np.radians([e.q_deg for e in paper_examples()[:5]])
    q[4, 2] = np.nan
    np.save(npy, q)
    code, out, err = run(capsys, "classify", "--file", str(npy), "--rad", "--format", "jsonl")
    assert code == 2 and "row 4: a pose must be 7 finite numbers, got q3=nan" in err
    assert out == ""


@pytest.mark.parametrize(
    ("argv", "message"),
    [
        (["--format", "xml"], "invalid choice: 'xml'"),
        (["--workers", "0"], "must be a whole number from 1 to 1024"),
        (["--workers", "two"], "is not a whole number"),
        (["--engine", "gpu"], "invalid choice: 'gpu'"),
        (["--output", "/nonexistent/dir/out.csv"], "cannot write"),
    ],
)
def test_bad_options_exit_2_with_one_line(capsys, poses_csv, argv, message):
    code, out, err = run(capsys, "classify", "--file", str(poses_csv[0]), *argv)
    assert code == 2 and message in err and err.count("\n") == 1 and out == ""


def test_one_pose_refuses_file_options(capsys):
    code, _, err = run(capsys, "classify", *map(str, paper_examples()[0].q_deg), "--format", "csv")
    assert code == 2 and "for --file" in err


def _path_file(tmp_path, q_deg: np.ndarray, t: np.ndarray | None) -> str:
    path = tmp_path / "path.csv"
    head = ("t," if t is not None else "") + "q1,q2,q3,q4,q5,q6,q7\n"
    rows = [
        (f"{float(t[i])!r}," if t is not None else "") + ",".join(repr(float(v)) for v in q)
        for i, q in enumerate(q_deg)
    ]
    path.write_text(head + "\n".join(rows) + "\n")
    return str(path)


def test_check_path_through_a_singular_pose_exits_1(capsys, tmp_path):
    x = np.array(y.classify(paper_example("A2b").q).nearest)
    step = np.radians([5, 10, -8, 6, -5, 7, 3])
    s = np.linspace(0, 1, 41)
    q = np.degrees((x + step) - 2 * step * s[:, None])
    path = _path_file(tmp_path, q, 2 * s)
    png, samples = tmp_path / "path.png", tmp_path / "samples.csv"
    code, out, err = run(capsys, "check-path", path, "--plot", str(png), "--samples", str(samples))
    assert code == 1 and err == ""
    assert (
        "MEETS A SINGULARITY" in out and "A2b, rank 5; closest at sample 20" in out and "t = 1.000 s" in out
    )
    assert png.stat().st_size > 10_000 and png.read_bytes()[:4] == b"\x89PNG"
    rows = list(csv.DictReader(samples.open()))
    assert len(rows) == 41 and rows[20]["singular"] == "true" and rows[20]["cases"] == "A2b"
    code, out, _ = run(capsys, "check-path", path, "--json")
    report = no_constants(out)
    assert code == 1 and report["meets_singularity"] and report["singular_segments"][0]["closest"] == 20


def test_check_path_that_avoids_them_exits_0(capsys, tmp_path):
    a, b = np.array([10, -60, 40, -70, 40, 50, 0.0]), np.array([40, -40, 70, -50, 70, 70, 20.0])
    q = a + (b - a) * np.linspace(0, 1, 30)[:, None]
    code, out, err = run(capsys, "check-path", _path_file(tmp_path, q, None))
    assert code == 0 and err == "" and "no sample within the tolerance" in out and "30 samples" in out
    npy = tmp_path / "path.npy"
    np.save(npy, np.radians(q))
    code, out, _ = run(capsys, "check-path", str(npy), "--rad", "--json")
    assert code == 0 and not no_constants(out)["meets_singularity"]


@pytest.mark.parametrize(
    ("content", "message"),
    [
        ("t,q1,q2,q3,q4,q5,q6,q7\n0,1,2,3,4,5,6,7\n-1,1,2,3,4,5,6,7\n", "t must not decrease"),
        ("t,q1,q2,q3,q4,q5,q6,q7\n0,1,2,3,4,5,6,7\nx,1,2,3,4,5,6,7\n", "line 3: t: 'x' is not a number"),
        ("t,q1,q2,q3,q4,q5,q6,q7\ninf,1,2,3,4,5,6,7\n", "line 2: a pose must be 7 finite numbers, got t=inf"),
        ("q1,q2\n1,2\n", "missing q3"),
    ],
)
def test_check_path_bad_files(capsys, tmp_path, content, message):
    path = tmp_path / "bad.csv"
    path.write_text(content)
    code, out, err = run(capsys, "check-path", str(path))
    assert code == 2 and message in err and err.count("\n") == 1 and out == ""


# ---- fuzzing: random options on a small file; 0, 1 or 2 and never a traceback ---------------------

FUZZ = settings(
    max_examples=30,
    deadline=None,
    suppress_health_check=[HealthCheck.too_slow, HealthCheck.function_scoped_fixture],
)
junk = st.one_of(
    st.sampled_from(
        ["", "-", "--", "nan", "-inf", "1e999", "0", "-1", "3", "2.5", "\x00", "\U0001f916", "csv", "x.png"]
    ),
    st.text(max_size=6),
)
CLASSIFY_OPTIONS = [
    ["--format", st.sampled_from(["table", "csv", "json", "jsonl"])],
    ["--json"],
    ["--quiet"],
    ["--rad"],
    ["--abb"],
    ["--workers", st.sampled_from(["1", "2"])],
    ["--engine", st.sampled_from(["auto", "numba", "numpy"])],
    ["--tol-deg", st.sampled_from(["0", "0.3", "1", "5"])],
    ["--output", st.sampled_from(["out.txt", "-"])],
    ["--arm", st.sampled_from(["yumi", "iiwa", "kuka", "yumi,iiwa"])],
    ["--urdf", st.sampled_from(["missing.urdf", "bad.urdf", ""])],
    ["--base", st.sampled_from(["base_link", "nope"])],
]
PATH_OPTIONS = [
    ["--json"],
    ["--quiet"],
    ["--rad"],
    ["--abb"],
    ["--tol-deg", st.sampled_from(["0", "0.3", "2"])],
    ["--jump-deg", st.sampled_from(["0", "1", "45"])],
    ["--plot", st.sampled_from(["p.png", "p.svg", "p.txt"])],
    ["--samples", st.sampled_from(["s.csv", "-"])],
    ["--engine", st.sampled_from(["numpy", "auto"])],
    ["--arm", st.sampled_from(["yumi", "iiwa", "kuka"])],
    ["--urdf", st.sampled_from(["missing.urdf", "bad.urdf"])],
    ["--tip", st.sampled_from(["tool0", "nope"])],
]


def _fuzz(argv: list[str], cwd) -> None:
    code, _, text = run_main(argv, cwd)
    assert code in (0, 1, 2) and "Traceback" not in text, (argv, code, text)
    if code == 2:
        assert text.count("\n") == 1 and ": error: " in text, (argv, text)
    else:
        assert warnings_only(text), (argv, text)


@pytest.fixture(scope="module")
def fuzz_files(tmp_path_factory):
    folder = tmp_path_factory.mktemp("fuzz")
    q = np.array([e.q_deg for e in paper_examples()[:3]] + [[10, -60, 40, -70, 40, 50, 0]])
    (folder / "p.csv").write_text(
        "t,q1,q2,q3,q4,q5,q6,q7\n" + "".join(f"{i},{','.join(map(str, r))}\n" for i, r in enumerate(q))
    )
    np.save(folder / "p.npy", np.radians(q))
    (folder / "bad.urdf").write_text("<robot name='x'><link name='a'/>\n<joint name='j' type='revolute'>")
    return folder


@FUZZ
@given(file=st.sampled_from(["p.csv", "p.npy", "missing.csv", ""]), rest=option_lists(CLASSIFY_OPTIONS, junk))
def test_fuzz_classify_file(fuzz_files, file, rest):
    _fuzz(["classify", "--file", file, *rest], fuzz_files)


@FUZZ
@given(file=st.sampled_from(["p.csv", "p.npy", "missing.csv"]), rest=option_lists(PATH_OPTIONS, junk))
def test_fuzz_check_path(fuzz_files, file, rest):
    _fuzz(["check-path", file, *rest], fuzz_files)


def test_the_progress_bar_goes_to_a_terminal_only(capsys, poses_csv):
    from yumi_pin.cli.batch import progress_bar

    with progress_bar(10, quiet=False) as advance:  # stderr is captured, not a terminal: no bar
        advance(10)
    assert capsys.readouterr().err == ""
    assert math.isfinite(1.0)

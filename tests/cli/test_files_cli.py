"""Bad file paths and bad pose files on the command line (issue 15: no traceback on any input): one
regression test per cause, each a one-line usage error (exit 2) naming the file and the problem, and
a fuzz test of ``classify --file`` on random bytes, CSV text and ``.npy`` headers."""

from __future__ import annotations

import csv
import os
import time
from pathlib import Path

import numpy as np
import pytest
from hypothesis import HealthCheck, given, settings
from hypothesis import strategies as st

import yumi_pin
import yumi_pin.kinematics
from conftest import run_main
from yumi_pin import pose_files as poses

HEADER = "q1,q2,q3,q4,q5,q6,q7\n"
POSE = "30,0,30,-90,30,0,30\n"
LONG = "x" * 300  # over the 255 bytes a file or folder name may have


def refused(argv: list[str], cwd: Path | None, *needles: str) -> str:
    """Run the command line; assert a usage error of one line holding every needle; return it."""
    code, out, err = run_main(argv, cwd)
    assert code == 2, (argv, code, out, err)
    assert err.count("\n") == 1 and err.endswith("\n"), err
    assert err.startswith(f"yumi-pin {argv[0]}: error: ") and "Traceback" not in err, err
    for needle in needles:
        assert needle in err, (needle, err)
    return err


def classify_refuses(path: Path | str, *needles: str) -> str:
    """``classify --file path`` is refused, naming ``path`` and the problem; the progress bar's count
    of the same file does not raise (it says None when it cannot tell)."""
    err = refused(["classify", "--file", str(path)], None, *needles)  # absolute paths: any folder
    assert str(path) in err
    count = poses.count_poses(str(path))
    assert count is None or (isinstance(count, int) and count >= 0)
    return err


# ---- 1. a CSV field over the csv module's limit, and a line over ours -----------------------------


def test_a_csv_field_over_the_csv_limit_names_the_line(tmp_path):
    limit = csv.field_size_limit()
    path = tmp_path / "big.csv"
    path.write_text(HEADER + POSE + '"' + "1" * (limit + 10) + '",0,30,-90,30,0,30\n')
    classify_refuses(path, "big.csv line 3: a field is longer than the CSV reader's limit of 131072")
    assert csv.field_size_limit() == limit  # the process-wide limit is left alone


def test_a_line_over_the_line_limit_names_the_line(tmp_path):
    path = tmp_path / "long.csv"
    path.write_text("# a comment\n" + HEADER + "1," * (poses.MAX_LINE // 2 + 1) + "1\n" + POSE)
    classify_refuses(path, "long.csv line 3: longer than 1048576 characters")


def test_a_long_value_is_shown_cut_short(tmp_path):
    path = tmp_path / "wide.csv"
    path.write_text(HEADER + "y" * 100_000 + ",0,30,-90,30,0,30\n")
    err = classify_refuses(path, "wide.csv line 2: q1: 'yyyy", "... (100000 characters) is not a number")
    assert len(err) < 300


# ---- 2. a name over the system's limit ------------------------------------------------------------


@pytest.mark.parametrize(
    "argv",
    [
        ["classify", "--file", "{tmp}/{long}.csv"],
        ["check-path", "{tmp}/{long}.csv"],
        ["classify", "--urdf", "{tmp}/{long}.urdf", *["0"] * 7],
        ["urdf", "-o", "{tmp}/{long}.urdf"],
        ["srdf", "-o", "{tmp}/{long}/yumi.srdf"],
        ["atlas", "--samples", "3", "--out", "{tmp}/{long}"],
    ],
)
def test_a_name_over_255_bytes_is_named(tmp_path, argv):
    argv = [a.format(tmp=tmp_path, long=LONG) for a in argv]
    refused(argv, tmp_path, "characters): a name in the path is 30", "bytes long, over the limit of 255")


def test_a_gallery_folder_name_over_255_bytes_is_named(tmp_path):
    pytest.importorskip("meshcat", reason="the viz extra: pip install 'yumi-pin[viz]'")
    err = refused(
        ["gallery", "--out", f"{tmp_path}/{LONG}"], tmp_path, "a name in the path is 300 bytes long"
    )
    assert "cannot create /" in err and not any(tmp_path.iterdir())


# ---- 3. a .npy that is empty, an .npz, corrupt, or claims more than it holds ------------------------


def test_an_empty_npy(tmp_path):
    (tmp_path / "e.npy").write_bytes(b"")
    classify_refuses(tmp_path / "e.npy", "e.npy: not a readable .npy array (the file is empty)")


def test_an_npz_renamed_npy(tmp_path):
    np.savez(tmp_path / "z.npz", q=np.zeros((2, 7)))
    (tmp_path / "z.npz").rename(tmp_path / "z.npy")
    classify_refuses(tmp_path / "z.npy", "z.npy: not a readable .npy array (a zip archive, an .npz perhaps")


def test_an_npy_with_a_corrupt_header(tmp_path):
    np.save(tmp_path / "c.npy", np.zeros((3, 7)))
    data = bytearray((tmp_path / "c.npy").read_bytes())
    data[10:20] = b"{{{{{{{{{{"
    (tmp_path / "c.npy").write_bytes(bytes(data))
    classify_refuses(tmp_path / "c.npy", "c.npy: not a readable .npy array (")


def test_an_npy_cut_short(tmp_path):
    np.save(tmp_path / "s.npy", np.zeros((3, 7)))
    (tmp_path / "s.npy").write_bytes((tmp_path / "s.npy").read_bytes()[:-8])
    classify_refuses(tmp_path / "s.npy", "s.npy: the header claims 21 values but the file holds 160 bytes")


def test_a_tiny_npy_claiming_a_trillion_rows_is_refused_before_any_memory(tmp_path):
    header = b"{'descr': '<f8', 'fortran_order': False, 'shape': (1000000000000, 7), }"
    header += b" " * (-(10 + len(header) + 1) % 64) + b"\n"
    (tmp_path / "t.npy").write_bytes(
        b"\x93NUMPY\x01\x00" + len(header).to_bytes(2, "little") + header + b"\0" * 56
    )
    start = time.perf_counter()
    classify_refuses(tmp_path / "t.npy", "header claims 7000000000000 values but the file holds 56 bytes")
    assert time.perf_counter() - start < 5


# ---- 4. dtypes that are not real numbers, and a pickle that must never be read -----------------------


@pytest.mark.parametrize(
    ("dtype", "what"),
    [
        ("complex128", "complex numbers (complex128)"),
        ("timedelta64[s]", "time spans (timedelta64[s])"),
        ("datetime64[s]", "dates (datetime64[s])"),
        ("bool", "booleans (bool)"),
        ("<U4", "text (<U4)"),
        ("S4", "bytes (|S4)"),
        ("V8", "raw records (|V8)"),
    ],
)
def test_an_npy_of_other_than_real_numbers_names_its_dtype(tmp_path, dtype, what):
    np.save(tmp_path / "d.npy", np.zeros((2, 7), dtype=dtype))
    classify_refuses(tmp_path / "d.npy", f"d.npy: the array holds {what}, not real numbers")


class Trap:
    """Unpickled, it creates the file ``marker``: proof that a pickle was read."""

    def __init__(self, marker: str) -> None:
        self.marker = marker

    def __reduce__(self):
        return (open, (self.marker, "w"))


def test_an_object_npy_is_refused_without_being_unpickled(tmp_path):
    marker = tmp_path / "unpickled"
    np.save(tmp_path / "o.npy", np.array([[Trap(str(marker))] * 7], dtype=object), allow_pickle=True)
    classify_refuses(tmp_path / "o.npy", "o.npy: the array holds Python objects (object), which are not read")
    refused(["check-path", str(tmp_path / "o.npy")], tmp_path, "holds Python objects")
    assert not marker.exists()
    np.load(tmp_path / "o.npy", allow_pickle=True)  # the trap works: loading with pickles springs it
    assert marker.exists()


def test_a_structured_npy_with_an_object_field_is_refused(tmp_path):
    marker = tmp_path / "unpickled"
    records = np.zeros(2, dtype=[*[(f"q{i}", float) for i in range(1, 8)], ("note", object)])
    records["note"] = [Trap(str(marker))] * 2
    np.save(tmp_path / "r.npy", records, allow_pickle=True)
    classify_refuses(tmp_path / "r.npy", "r.npy: the array holds Python objects")
    assert not marker.exists()


# ---- 5. a folder, a device, a FIFO, a missing file: each named as such ------------------------------


def test_a_folder_is_named_a_folder(tmp_path):
    (tmp_path / "poses.csv").mkdir()
    classify_refuses(tmp_path / "poses.csv", "poses.csv: is a folder, not a file")
    refused(["check-path", str(tmp_path)], tmp_path, "is a folder, not a file")


@pytest.mark.skipif(not os.path.exists("/dev/null"), reason="no /dev/null here")
def test_dev_null_is_not_a_regular_file():
    err = refused(["classify", "--file", "/dev/null"], Path("/"), "/dev/null: is not a regular file")
    assert "no such file" not in err
    assert poses.count_poses("/dev/null") is None


@pytest.mark.skipif(not hasattr(os, "mkfifo"), reason="no FIFOs here")
def test_a_fifo_is_refused_without_waiting_for_a_writer(tmp_path):
    os.mkfifo(tmp_path / "pipe.csv")
    classify_refuses(tmp_path / "pipe.csv", "pipe.csv: is not a regular file (it is a FIFO)")
    assert poses.count_poses(str(tmp_path / "pipe.csv")) is None


def test_a_missing_file_and_a_file_in_the_way(tmp_path):
    classify_refuses(tmp_path / "nope.csv", "nope.csv: no such file")
    (tmp_path / "f").write_text("x")
    classify_refuses(tmp_path / "f" / "p.csv", "no such file (", "f is a file, not a folder)")


def test_an_empty_file_name():
    refused(["classify", "--file", ""], Path("."), "the pose file path is empty")


def test_a_file_that_is_not_utf8(tmp_path):
    (tmp_path / "b.csv").write_bytes(bytes(range(128, 256)))
    classify_refuses(tmp_path / "b.csv", "b.csv: not UTF-8 text (invalid start byte)")
    (tmp_path / "c.csv").write_bytes((HEADER + POSE * 3000).encode() + b"\xff\n")
    code, _, err = run_main(["classify", "--file", str(tmp_path / "c.csv")], tmp_path)
    assert code == 2 and "c.csv: cannot read past line " in err and err.count("\n") == 1


# ---- 6. CSV line numbers: only \n, \r\n and \r end a line ------------------------------------------


@pytest.mark.parametrize("odd", ["\f", "\v", "\x1c", "\x1d", "\x1e", "\u2028", "\u2029", "\x85"])
def test_line_numbers_do_not_drift_on_characters_splitlines_splits_at(tmp_path, odd):
    path = tmp_path / "odd.csv"
    text = (
        f"# a comment{odd}with{odd}breaks\nname,{HEADER}a{odd}b{odd}c,{POSE}plain,{POSE}x,1,2,oops,4,5,6,7\n"
    )
    assert len(text.splitlines()) > 5  # str.splitlines would count more lines
    path.write_text(text, encoding="utf-8")
    classify_refuses(path, "odd.csv line 5: q3: 'oops' is not a number")
    path.write_text(text.replace("x,1,2,oops,4,5,6,7\n", ""), encoding="utf-8")  # the good rows alone
    code, out, _ = run_main(["classify", "--file", str(path), "--format", "jsonl"], tmp_path)
    assert code == 0 and out.count('"line 3"') == 1 and out.count('"line 4"') == 1


def test_old_mac_line_ends_are_lines_too(tmp_path):
    path = tmp_path / "mac.csv"
    path.write_bytes((HEADER + POSE + POSE + "1,2,oops,4,5,6,7\n").replace("\n", "\r").encode())
    classify_refuses(path, "mac.csv line 4: q3: 'oops' is not a number")
    assert poses.count_poses(str(path)) == 3


# ---- the API says the same ------------------------------------------------------------------------


def test_load_model_says_the_file_does_not_exist(tmp_path, capfd):
    with pytest.raises(ValueError, match=r"nope\.urdf: no such file$"):
        yumi_pin.kinematics.build_model(urdf=str(tmp_path / "nope.urdf"))
    with pytest.raises(ValueError, match="is a folder, not a file"):
        yumi_pin.kinematics.build_model(urdf=tmp_path)
    assert "does not exist" not in capfd.readouterr().err  # Pinocchio never got to say it


def test_an_output_that_is_a_folder_or_under_a_file(tmp_path):
    (tmp_path / "f").write_text("x")
    refused(["urdf", "-o", str(tmp_path)], tmp_path, "cannot write", "it is a folder")
    refused(["srdf", "-o", f"{tmp_path}/f/a/x.srdf"], tmp_path, "f is a file, not a folder")
    refused(["urdf", "-o", f"{tmp_path}/new/"], tmp_path, "ends in '/', so it names a folder")
    refused(["atlas", "--samples", "3", "--out", f"{tmp_path}/f"], tmp_path, "f is a file, not a folder")


# ---- fuzz: random files to classify ---------------------------------------------------------------

FUZZ = settings(
    max_examples=150,
    deadline=None,
    derandomize=True,
    suppress_health_check=[HealthCheck.too_slow, HealthCheck.function_scoped_fixture],
)
CELLS = st.one_of(
    st.sampled_from(["30", "-90", "0", "1e999", "nan", "", " ", '"', '"1,2"', "#", "\x00", "x", "1_0"]),
    st.text(st.characters(codec="utf-8"), max_size=5),
)
GOOD_ROW = st.lists(st.sampled_from(["30", "-90", "0", "10.5", "-1e-3", " 7 "]), min_size=7, max_size=7)
CSV_TEXT = st.tuples(
    st.sampled_from(
        [HEADER, HEADER, "t," + HEADER, "rax_1,rax_2,rax_3,rax_4,rax_5,rax_6,eax_a\n", "a,b\n", ""]
    ),
    st.lists(st.one_of(GOOD_ROW, st.lists(CELLS, max_size=9)).map(",".join), max_size=6),
    st.sampled_from(["\n", "\r\n", "\r", "\f\n", "\u2028\n"]),
).map(lambda t: t[0] + "".join(line + t[2] for line in t[1]))
DESCRS = st.sampled_from(
    [
        "'<f8'",
        "'<i4'",
        "'|b1'",
        "'|O'",
        "'<c16'",
        "'<U3'",
        "'<m8[s]'",
        "'|V0'",
        "5",
        "[('q1', '<f8')]",
        repr([(f"q{i}", "<f8") for i in range(1, 8)]),  # a record of the seven joints: 56 bytes
        "'>f4'",
    ]
)
SHAPES = st.one_of(
    st.lists(st.integers(-2, 10**13), max_size=3).map(lambda s: repr(tuple(s))),
    st.sampled_from(["(2, 7)", "(7,)", "()", "[2, 7]", "(1.5, 7)", "None"]),
)
NPY_HEADERS = st.tuples(
    st.sampled_from([b"\x01\x00", b"\x02\x00", b"\x03\x00", b"\x07\x00"]),
    DESCRS,
    st.sampled_from(["False", "True", "0"]),
    SHAPES,
    st.one_of(st.binary(max_size=120), st.binary(min_size=112, max_size=112)),  # 112: 2 x 7 float64
).map(
    lambda t: (
        b"\x93NUMPY"
        + t[0]
        + _header(f"{{'descr': {t[1]}, 'fortran_order': {t[2]}, 'shape': {t[3]}, }}".encode(), t[0])
        + t[4]
    )
)


def _header(text: bytes, version: bytes) -> bytes:
    size = 2 if version == b"\x01\x00" else 4
    text += b" " * (-(6 + 2 + size + len(text) + 1) % 64) + b"\n"
    return len(text).to_bytes(size, "little") + text


@pytest.fixture(scope="module")
def fuzz_folder(tmp_path_factory) -> Path:
    return tmp_path_factory.mktemp("files-fuzz")


@FUZZ
@given(
    content=st.one_of(
        st.tuples(st.sampled_from(["f.csv", "f.npy", "f.txt"]), st.binary(max_size=300)),
        st.tuples(st.just("f.csv"), CSV_TEXT.map(lambda s: s.encode("utf-8"))),
        st.tuples(st.just("f.npy"), NPY_HEADERS),
    ),
    options=st.sampled_from([[], ["--rad"], ["--abb"], ["--format", "jsonl"]]),
)
def test_fuzz_classify_file(fuzz_folder, content, options):
    name, data = content
    path = fuzz_folder / name
    path.write_bytes(data)
    code, _, err = run_main(["classify", "--file", name, *options], fuzz_folder)
    assert code in (0, 2) and "Traceback" not in err, (data, code, err)
    if code == 2:
        assert err.count("\n") == 1 and err.startswith("yumi-pin classify: error: "), (data, err)
    count = poses.count_poses(str(path))  # never raises
    assert count is None or (isinstance(count, int) and count >= 0)

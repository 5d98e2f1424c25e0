"""``yumi_pin.files``: one test per kind of bad path, for files to read, files to write and folders to
write into, and the ``.npy`` header check; the good paths pass and come back as ``Path``."""

from __future__ import annotations

import os
import socket
from pathlib import Path

import numpy as np
import pytest

from yumi_pin import files
from yumi_pin.files import NAME_MAX, input_file, npy_header, output_file, output_folder

LONG_NAME = "x" * (NAME_MAX + 45)
ROOT = hasattr(os, "geteuid") and os.geteuid() == 0


@pytest.fixture
def place(tmp_path: Path) -> Path:
    """A folder with a file ``f.txt`` in it."""
    (tmp_path / "f.txt").write_text("x")
    return tmp_path


def _no_access(monkeypatch, denied: Path) -> None:
    """``os.access`` says no for ``denied`` (the permission tests also run as root, who may read all)."""
    real = os.access
    monkeypatch.setattr(files.os, "access", lambda p, mode: Path(p) != denied and real(p, mode))


# ---- input_file -----------------------------------------------------------------------------------


def test_input_file_accepts_a_readable_file_as_str_or_path(place):
    assert input_file(str(place / "f.txt")) == place / "f.txt"
    assert input_file(place / "f.txt") == place / "f.txt"


@pytest.mark.parametrize("bad", [3, None, b"f.txt", ["f.txt"], 2.5])
def test_input_file_refuses_what_is_no_path(bad):
    with pytest.raises(ValueError, match=r"the pose file path must be a str or os\.PathLike, got "):
        input_file(bad, "pose file")


@pytest.mark.parametrize("bad", ["", "   ", "\t\n"])
def test_input_file_refuses_an_empty_or_blank_name(bad):
    with pytest.raises(ValueError, match="the URDF path is empty"):
        input_file(bad, "URDF")


def test_input_file_refuses_a_nul_byte(place):
    with pytest.raises(ValueError, match="the path holds a NUL byte"):
        input_file(f"{place}/f\x00.txt")


def test_input_file_refuses_a_name_over_the_systems_limit(place):
    with pytest.raises(
        ValueError, match=rf"a name in the path is {len(LONG_NAME)} bytes long, over the limit"
    ):
        input_file(place / LONG_NAME)


def test_input_file_refuses_a_path_over_the_systems_limit(place):
    with pytest.raises(ValueError, match=r"the path is 6[0-9]{3} bytes long, over the limit of 4095"):
        input_file(str(place) + "/x" * 3000)


def test_input_file_refuses_a_name_the_file_system_cannot_encode():
    with pytest.raises(ValueError, match="cannot be encoded for the file system"):
        input_file("pose\ud800.csv")


def test_input_file_names_a_missing_file(place):
    with pytest.raises(ValueError, match=r"nope\.csv: no such file$"):
        input_file(place / "nope.csv")


def test_input_file_names_the_file_in_the_way(place):
    with pytest.raises(ValueError, match=r"no such file \(.*f\.txt is a file, not a folder\)"):
        input_file(place / "f.txt" / "poses.csv")


def test_input_file_names_a_broken_link(place):
    (place / "link.csv").symlink_to(place / "gone.csv")
    with pytest.raises(ValueError, match=r"link\.csv: is a broken symbolic link"):
        input_file(place / "link.csv")


def test_input_file_refuses_a_folder(place):
    with pytest.raises(ValueError, match="is a folder, not a file"):
        input_file(place)


@pytest.mark.skipif(not os.path.exists("/dev/null"), reason="no /dev/null here")
def test_input_file_refuses_a_device():
    with pytest.raises(ValueError, match=r"/dev/null: is not a regular file \(it is a character device\)"):
        input_file("/dev/null")


@pytest.mark.skipif(not hasattr(os, "mkfifo"), reason="no FIFOs here")
def test_input_file_refuses_a_fifo(place):
    os.mkfifo(place / "pipe")
    with pytest.raises(ValueError, match=r"pipe: is not a regular file \(it is a FIFO\)"):
        input_file(place / "pipe")  # and does not open it (that would wait for a writer)


def test_input_file_refuses_a_socket(tmp_path):
    if not hasattr(socket, "AF_UNIX") or len(str(tmp_path)) > 90:
        pytest.skip("no Unix sockets here, or the temporary folder's path is too long for one")
    with socket.socket(socket.AF_UNIX) as sock:
        sock.bind(str(tmp_path / "s"))
        with pytest.raises(ValueError, match=r"is not a regular file \(it is a socket\)"):
            input_file(tmp_path / "s")


def test_input_file_refuses_an_unreadable_file(place, monkeypatch):
    _no_access(monkeypatch, place / "f.txt")
    with pytest.raises(ValueError, match=r"f\.txt: cannot be read \(permission denied\)"):
        input_file(place / "f.txt")


# ---- output_file ----------------------------------------------------------------------------------


def test_output_file_accepts_a_new_file_an_existing_one_and_a_device(place):
    assert output_file(place / "new.urdf") == place / "new.urdf"
    assert output_file(str(place / "f.txt")) == place / "f.txt"
    if os.path.exists("/dev/null"):
        assert output_file("/dev/null") == Path("/dev/null")


@pytest.mark.parametrize("bad", ["", "  "])
def test_output_file_refuses_an_empty_name(bad):
    with pytest.raises(ValueError, match="the output path is empty"):
        output_file(bad)


def test_output_file_refuses_what_is_no_path():
    with pytest.raises(ValueError, match=r"the output path must be a str or os\.PathLike, got int"):
        output_file(7)


def test_output_file_refuses_a_nul_byte(place):
    with pytest.raises(ValueError, match=r"cannot write .*: the path holds a NUL byte"):
        output_file(f"{place}/a\x00b")


def test_output_file_refuses_a_name_over_the_systems_limit(place):
    with pytest.raises(ValueError, match=r"cannot write .*: a name in the path is 300 bytes long"):
        output_file(place / LONG_NAME)


def test_output_file_refuses_a_folder(place):
    with pytest.raises(ValueError, match=r"cannot write .*: it is a folder$"):
        output_file(place)


def test_output_file_refuses_a_name_ending_in_a_separator(place):
    with pytest.raises(ValueError, match="the path ends in '/', so it names a folder"):
        output_file(f"{place}/new/")


def test_output_file_names_a_missing_folder(place):
    with pytest.raises(ValueError, match=r"cannot write .*: folder .*nope does not exist$"):
        output_file(place / "nope" / "x.urdf")
    assert output_file(place / "nope" / "deeper" / "x.urdf", parents=True) == place / "nope/deeper/x.urdf"


@pytest.mark.parametrize("parents", [False, True])
def test_output_file_names_a_file_in_the_way(place, parents):
    with pytest.raises(ValueError, match=r"cannot write .*: .*f\.txt is a file, not a folder$"):
        output_file(place / "f.txt" / "a" / "x.urdf", parents=parents)


@pytest.mark.parametrize("parents", [False, True])
def test_output_file_refuses_a_folder_it_may_not_write_in(place, monkeypatch, parents):
    _no_access(monkeypatch, place)
    with pytest.raises(ValueError, match=r"folder .* is not writable \(permission denied\)"):
        output_file(place / ("x.urdf" if not parents else "new/x.urdf"), parents=parents)


def test_output_file_refuses_a_file_it_may_not_write(place, monkeypatch):
    _no_access(monkeypatch, place / "f.txt")
    with pytest.raises(ValueError, match=r"cannot write .*f\.txt: permission denied"):
        output_file(place / "f.txt")


# ---- output_folder --------------------------------------------------------------------------------


def test_output_folder_accepts_an_existing_or_a_new_folder(place):
    assert output_folder(place, "gallery") == place
    assert output_folder(str(place / "a" / "b"), "gallery") == place / "a" / "b"


def test_output_folder_refuses_an_empty_name():
    with pytest.raises(ValueError, match="the --out folder path is empty"):
        output_folder(" ", "--out folder")


def test_output_folder_refuses_a_nul_byte(place):
    with pytest.raises(ValueError, match=r"cannot create .*: the path holds a NUL byte"):
        output_folder(f"{place}/g\x00")


def test_output_folder_refuses_a_name_over_the_systems_limit(place):
    with pytest.raises(ValueError, match=r"cannot create .*: a name in the path is 300 bytes long"):
        output_folder(place / LONG_NAME)


def test_output_folder_refuses_a_file(place):
    with pytest.raises(ValueError, match=r"f\.txt is a file, not a folder$"):
        output_folder(place / "f.txt")


@pytest.mark.skipif(not os.path.exists("/dev/null"), reason="no /dev/null here")
def test_output_folder_refuses_a_device():
    with pytest.raises(
        ValueError, match=r"/dev/null exists and is not a folder \(it is a character device\)"
    ):
        output_folder("/dev/null")


def test_output_folder_names_a_file_in_the_way(place):
    with pytest.raises(ValueError, match=r"cannot create .*: .*f\.txt is a file, not a folder$"):
        output_folder(place / "f.txt" / "gallery" / "more")


def test_output_folder_refuses_a_folder_it_may_not_write_in(place, monkeypatch):
    _no_access(monkeypatch, place)
    with pytest.raises(ValueError, match=r"cannot write into .*: permission denied"):
        output_folder(place)
    with pytest.raises(ValueError, match=r"cannot create .*: folder .* is not writable"):
        output_folder(place / "new")


# ---- npy_header -----------------------------------------------------------------------------------


def _npy(path: Path, header: bytes, payload: bytes = b"", version: bytes = b"\x01\x00") -> Path:
    """A .npy file of this header text (padded as numpy pads it) and payload."""
    size = 2 if version == b"\x01\x00" else 4
    pad = -(6 + 2 + size + len(header) + 1) % 64
    text = header + b" " * pad + b"\n"
    path.write_bytes(b"\x93NUMPY" + version + len(text).to_bytes(size, "little") + text + payload)
    return path


def test_npy_header_reads_shape_and_dtype_without_loading(tmp_path):
    np.save(tmp_path / "a.npy", np.zeros((5, 7), dtype=np.float32))
    assert npy_header(tmp_path / "a.npy") == ((5, 7), np.dtype(np.float32))


def test_npy_header_reads_format_3(tmp_path):
    with pytest.warns(UserWarning, match="format 3.0"):  # numpy's note: for non-Latin-1 field names
        np.save(tmp_path / "a.npy", np.zeros(3, dtype=[("q1", float), ("名", float)]))
    assert npy_header(tmp_path / "a.npy")[0] == (3,)


def test_npy_header_checks_the_path_first(tmp_path):
    with pytest.raises(ValueError, match="is a folder, not a file"):
        npy_header(tmp_path)


@pytest.mark.parametrize(
    ("content", "message"),
    [
        (b"", r"not a readable \.npy array \(the file is empty\)"),
        (b"PK\x03\x04rest", r"a zip archive, an \.npz perhaps"),
        (b"not numpy at all", "the magic string is not correct"),
        (b"\x93NUMPY\x09\x00", "format version 9.0 is not one numpy reads"),
        (b"\x93NUMPY\x01\x00\xff\x00{'descr'", "EOF"),
    ],
)
def test_npy_header_refuses_what_is_no_npy(tmp_path, content, message):
    (tmp_path / "a.npy").write_bytes(content)
    with pytest.raises(ValueError, match=message):
        npy_header(tmp_path / "a.npy")


def test_npy_header_refuses_a_header_it_cannot_parse(tmp_path):
    _npy(tmp_path / "a.npy", b"{'descr': '<f8', 'fortran_order': False, 'shape': (3, 7)")
    with pytest.raises(ValueError, match=r"not a readable \.npy array \([Cc]annot parse (the )?header"):
        npy_header(tmp_path / "a.npy")


def test_npy_header_refuses_a_negative_dimension(tmp_path):
    _npy(tmp_path / "a.npy", b"{'descr': '<f8', 'fortran_order': False, 'shape': (-3, 7), }")
    with pytest.raises(ValueError, match=r"the header gives the shape \(-3, 7\)"):
        npy_header(tmp_path / "a.npy")


def test_npy_header_refuses_python_objects(tmp_path):
    _npy(tmp_path / "a.npy", b"{'descr': '|O', 'fortran_order': False, 'shape': (1, 7), }", b"\x80" * 64)
    with pytest.raises(ValueError, match=r"holds Python objects \(object\), which are not read"):
        npy_header(tmp_path / "a.npy")


def test_npy_header_refuses_a_claim_the_file_cannot_hold(tmp_path):
    path = _npy(
        tmp_path / "a.npy", b"{'descr': '<f8', 'fortran_order': False, 'shape': (1000000000000, 7), }"
    )
    with pytest.raises(ValueError, match="header claims 7000000000000 values but the file holds 0 bytes"):
        npy_header(path)
    np.save(tmp_path / "b.npy", np.zeros((4, 7)))
    (tmp_path / "b.npy").write_bytes((tmp_path / "b.npy").read_bytes()[:-1])  # one byte short
    with pytest.raises(ValueError, match="header claims 28 values but the file holds 223 bytes"):
        npy_header(tmp_path / "b.npy")

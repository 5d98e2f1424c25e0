"""Pose files read from Python (:mod:`yumi_pin.pose_files`); the command line's use of them is in
tests/cli/test_files_cli.py and tests/cli/test_batch_cli.py."""

from __future__ import annotations

import itertools
import math

import numpy as np
import pytest
from hypothesis import HealthCheck, given, settings
from hypothesis import strategies as st

import yumi_pin
from yumi_pin import pose_files
from yumi_pin.kinematics.joints import to_abb_order

Q_DEG = np.array([[10.0, -20, 30, -40, 50, 60, -70], [1, 2, 3, 4, 5, 6, 7], [0, 0, 0, -90, 0, 0, 0]])


def test_a_csv_in_degrees_reads_as_radians_in_chain_order(tmp_path):
    path = tmp_path / "q.csv"
    path.write_text(
        "q1,q2,q3,q4,q5,q6,q7\n" + "\n".join(",".join(map(repr, r)) for r in Q_DEG.tolist()) + "\n"
    )
    poses = pose_files.read_poses(path)
    assert np.array_equal(poses.q, np.radians(Q_DEG)) and poses.t is None
    assert poses.labels == ["line 2", "line 3", "line 4"]


def test_abb_names_in_any_order_and_a_time_column(tmp_path):
    abb = np.degrees(to_abb_order(np.radians(Q_DEG)))
    names = list(yumi_pin.kinematics.joints.abb_axis_names())
    path = tmp_path / "abb.csv"
    columns = [6, 0, 1, 2, 3, 4, 5]  # eax_a first
    rows = [",".join([repr(0.5 * i)] + [repr(r[c]) for c in columns]) for i, r in enumerate(abb.tolist())]
    path.write_text("t," + ",".join(names[c].upper() for c in columns) + "\n" + "\n".join(rows) + "\n")
    poses = pose_files.read_poses(path, time_column=True)
    assert np.allclose(poses.q, np.radians(Q_DEG), atol=1e-15) and np.array_equal(poses.t, [0.0, 0.5, 1.0])


def test_a_plain_npy_in_radians_and_in_abb_order(tmp_path):
    path = tmp_path / "q.npy"
    np.save(path, np.radians(Q_DEG))
    assert np.array_equal(pose_files.read_poses(path, radians=True).q, np.radians(Q_DEG))
    np.save(path, to_abb_order(np.radians(Q_DEG)))
    assert np.allclose(pose_files.read_poses(path, radians=True, abb=True).q, np.radians(Q_DEG), atol=1e-15)


def test_chunks_are_the_whole_file_in_pieces(tmp_path):
    path = tmp_path / "q.npy"
    q = np.random.default_rng(3).uniform(-1, 1, (23, 7))
    np.save(path, q)
    chunks = list(pose_files.iter_pose_chunks(path, radians=True, rows=5))
    assert [len(c.q) for c in chunks] == [5, 5, 5, 5, 3]
    assert np.array_equal(np.concatenate([c.q for c in chunks]), q) and chunks[1].labels[0] == "row 5"
    assert pose_files.count_poses(path) == 23


@pytest.mark.parametrize(
    ("text", "message"),
    [
        ("q1,q2,q3,q4,q5,q6,q7\n1,2,3,4,5,6,7\n1,2,3,x,5,6,7\n", "line 3: q4: 'x' is not a number"),
        ("q1,q2,q3,q4,q5,q6,q7\n1,2,3,4,5,6\n", "line 2: 6 values, but the header has 7 columns"),
        ("q1,q2,q3,q4,q5,q6\n1,2,3,4,5,6\n", "must name q1..q7; missing q7"),
        ("q1,q2,q3,q4,q5,q6,q7\n1,2,3,4,5,6,nan\n", "line 2: a pose must be 7 finite numbers, got q7=nan"),
        ("", "empty"),
    ],
)
def test_a_bad_file_raises_one_input_error_naming_the_line(tmp_path, text, message):
    path = tmp_path / "bad.csv"
    path.write_text(text)
    with pytest.raises(pose_files.PoseFileError, match=r"bad\.csv") as err:
        pose_files.read_poses(path)
    assert message in str(err.value) and "\n" not in str(err.value)
    assert isinstance(err.value, yumi_pin.InputError) and isinstance(err.value, ValueError)


def test_the_checking_pass_refuses_a_bad_last_line_before_handing_out_anything(tmp_path):
    path = tmp_path / "late.csv"
    good = "\n".join(",".join(["1"] * 7) for _ in range(20))
    path.write_text("q1,q2,q3,q4,q5,q6,q7\n" + good + "\n1,2,3,4,5,6,1e300\n")
    handed = list(itertools.islice(pose_files.iter_pose_chunks(path, rows=8), 2))  # lazily: pieces first
    assert len(handed) == 2
    with pytest.raises(pose_files.PoseFileError, match=r"line 22: q7 = 1e\+300 degrees is beyond"):
        pose_files.checked_pose_chunks(path, rows=8)


def test_abb_is_named_as_the_caller_spells_it(tmp_path):
    path = tmp_path / "q.csv"
    path.write_text("q1,q2,q3,q4,q5,q6,q7\n1,2,3,4,5,6,7\n")
    with pytest.raises(pose_files.PoseFileError, match="line 1: abb=True says ABB's order"):
        pose_files.read_poses(path, abb=True)
    with pytest.raises(pose_files.PoseFileError, match="leave out --abb"):
        pose_files.read_poses(path, abb=True, abb_name="--abb")


def test_joint_bound_is_max_joint_in_either_unit():
    assert pose_files.joint_bound(True) == yumi_pin.validation.MAX_JOINT
    assert pose_files.joint_bound(False) == math.degrees(yumi_pin.validation.MAX_JOINT)


_CELL = st.one_of(
    st.floats(allow_nan=True, allow_infinity=True).map(repr),
    st.integers(-(10**12), 10**12).map(str),
    st.sampled_from(
        ["", " ", "x", "1e999", "-0", "nan", '"1"', '"', "q1", "t", "rax_1", "eax_a", "\x00", "\u2028"]
    ),
)
_LINE = st.lists(_CELL, max_size=9).map(",".join)
_HEADER = st.sampled_from(
    ["q1,q2,q3,q4,q5,q6,q7", "t,q1,q2,q3,q4,q5,q6,q7", "rax_1,rax_2,rax_3,rax_4,rax_5,rax_6,eax_a", "q1,q2"]
)


@settings(
    max_examples=150,
    deadline=None,
    derandomize=True,
    suppress_health_check=[HealthCheck.function_scoped_fixture],
)
@given(
    header=_HEADER,
    lines=st.lists(_LINE, max_size=6),
    npy=st.booleans(),
    radians=st.booleans(),
    abb=st.booleans(),
)
def test_fuzz_read_poses(tmp_path, header, lines, npy, radians, abb):
    """Any file: finite poses in radians, one per good line, or one line of PoseFileError."""
    path = tmp_path / ("f.npy" if npy else "f.csv")
    text = "\n".join([header, *lines]) + "\n"
    path.write_bytes(text.encode("utf-8", "surrogatepass"))  # as .npy: not an array, refused
    try:
        poses = pose_files.read_poses(path, radians=radians, time_column=True, abb=abb)
    except pose_files.PoseFileError as exc:
        assert str(exc) and "\n" not in str(exc) and "Traceback" not in str(exc)
        return
    assert not npy and poses.q.shape == (len(poses.labels), 7) and np.isfinite(poses.q).all()
    assert np.all(np.abs(poses.q) <= yumi_pin.validation.MAX_JOINT)

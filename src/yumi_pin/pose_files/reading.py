"""Reading a pose file whole, a chunk at a time, or checked first; counting its poses."""

from __future__ import annotations

import os
from collections.abc import Iterator
from pathlib import Path

import numpy as np

from yumi_pin.arms import Arm, resolve
from yumi_pin.files import input_file, npy_header
from yumi_pin.pose_files.csv_text import csv_chunks
from yumi_pin.pose_files.npy import npy_chunks
from yumi_pin.pose_files.rows import ABB_NAME, PoseChunk, PoseFileError

__all__ = ["CHUNK_ROWS", "KEPT_ROWS", "checked_pose_chunks", "count_poses", "iter_pose_chunks", "read_poses"]

#: Rows read (and classified, and written) at a time.
CHUNK_ROWS: int = 50_000
#: :func:`checked_pose_chunks` keeps a file of at most this many rows from its checking pass (about
#: 60 MB); a longer one is read again, so memory stays flat.
KEPT_ROWS: int = 1_000_000


def iter_pose_chunks(
    path: str | os.PathLike[str],
    radians: bool = False,
    arm: Arm | None = None,
    rows: int = CHUNK_ROWS,
    time_column: bool = False,
    *,
    abb: bool = False,
    abb_name: str = ABB_NAME,
) -> Iterator[PoseChunk]:
    """The poses of a ``.csv`` (a header naming q1..q7 or ABB's rax_1..rax_6, eax_a; with
    ``time_column``, an optional ``t`` in seconds) or ``.npy`` (n x 7 in the seed's order, or ABB's
    with ``abb``; or a structured array with those field names) file, ``rows`` at a time: joint
    values in radians (the file's in degrees unless ``radians``), chain order. With ``abb``, a
    header naming q1..q7 is an error (the two say different orders). Raises :class:`PoseFileError`
    naming the file (and line or row); ``abb_name`` is how messages name ``abb``."""
    arm = resolve(arm)
    path = _checked(path)
    if path.suffix.lower() == ".npy":
        yield from npy_chunks(path, radians, arm, rows, abb, time_column, abb_name)
    else:
        yield from csv_chunks(path, radians, arm, rows, time_column, abb, abb_name)


def checked_pose_chunks(
    path: str | os.PathLike[str],
    radians: bool = False,
    arm: Arm | None = None,
    rows: int = CHUNK_ROWS,
    time_column: bool = False,
    *,
    abb: bool = False,
    abb_name: str = ABB_NAME,
) -> list[PoseChunk] | Iterator[PoseChunk]:
    """:func:`iter_pose_chunks`, with the whole file read and checked first: a bad line anywhere is
    refused (:class:`PoseFileError`) before any work starts, within a second or two for 100,000
    rows. The chunks of a file of at most :data:`KEPT_ROWS` rows are kept from that pass; a longer
    file is read again, a chunk at a time."""
    kept: list[PoseChunk] | None = []
    count = 0
    for chunk in iter_pose_chunks(path, radians, arm, rows, time_column, abb=abb, abb_name=abb_name):
        count += len(chunk.q)
        if kept is not None and count <= KEPT_ROWS:
            kept.append(chunk)
        else:
            kept = None
    if kept is not None:
        return kept
    return iter_pose_chunks(path, radians, arm, rows, time_column, abb=abb, abb_name=abb_name)


def read_poses(
    path: str | os.PathLike[str],
    radians: bool = False,
    arm: Arm | None = None,
    time_column: bool = False,
    *,
    abb: bool = False,
    abb_name: str = ABB_NAME,
) -> PoseChunk:
    """The whole file (:func:`iter_pose_chunks`) as one :class:`PoseChunk`: ``q`` (N, n) radians in
    chain order, ``labels`` and, when every row has a time (``time_column`` and a ``t`` column),
    ``t`` (N,) seconds."""
    chunks = list(iter_pose_chunks(path, radians, arm, CHUNK_ROWS, time_column, abb=abb, abb_name=abb_name))
    times = [c.t for c in chunks]
    t = None if any(x is None for x in times) else np.concatenate(times)
    return PoseChunk([label for c in chunks for label in c.labels], np.concatenate([c.q for c in chunks]), t)


def _checked(path: str | os.PathLike[str]) -> Path:
    """The pose file's path, checked by :func:`yumi_pin.files.input_file`."""
    try:
        return input_file(path, "pose file")
    except ValueError as exc:
        raise PoseFileError(str(exc)) from None


def count_poses(path: str | os.PathLike[str]) -> int | None:
    """About how many poses the file holds (for a progress bar): a ``.npy``'s rows (from its header,
    checked as :func:`iter_pose_chunks` checks it), a ``.csv``'s lines minus the header; None if it
    cannot tell (the file is refused: :func:`iter_pose_chunks` says why)."""
    try:
        path = _checked(path)
        if path.suffix.lower() == ".npy":
            shape, dtype = npy_header(path)
            return 1 if not shape or (len(shape) == 1 and dtype.names is None) else shape[0]
        lines = returns = 0
        with path.open("rb") as handle:
            while block := handle.read(1 << 24):
                lines += block.count(b"\n")
                returns += block.count(b"\r")
        return max((lines or returns) - 1, 0)  # a file of old Mac line ends has only returns
    except (PoseFileError, ValueError, OSError):
        return None

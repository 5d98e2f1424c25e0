"""Poses from a CSV file: a header naming the joints (and optionally t), then a pose a line; read
a line at a time, each line checked, bad lines named by number."""

from __future__ import annotations

import csv
from collections.abc import Iterator
from pathlib import Path

import numpy as np

from yumi_pin.arms import Arm
from yumi_pin.pose_files.rows import Columns, PoseChunk, PoseFileError, columns, first_bad, not_finite

__all__ = ["MAX_LINE", "csv_chunks"]

#: The longest line of a CSV pose file (characters, without its end); a pose takes a few hundred.
MAX_LINE: int = 1 << 20


def _lines(handle) -> Iterator[str]:
    """The lines of a text file opened with ``newline=""``, split at ``\\n``, ``\\r\\n`` and ``\\r`` only
    (not at the form feeds, U+2028 ... that ``str.splitlines`` splits at), each read at most
    :data:`MAX_LINE` characters (and its end) at a time: a longer one comes in pieces, the first
    without its end."""
    while line := handle.readline(MAX_LINE + 2):
        yield line


def _cells(line: str) -> tuple[list[str], str | None]:
    """A line's comma-separated values (CSV quoting if it has a quote; none for a blank line or a
    comment), or no values and the problem."""
    text = line.rstrip("\r\n")
    if len(text) > MAX_LINE:
        return [], f"longer than {MAX_LINE} characters: not a line of poses"
    if not text.strip() or text.lstrip().startswith("#"):
        return [], None
    if '"' not in text:
        return text.split(","), None
    try:
        return next(csv.reader([text])), None
    except csv.Error as exc:  # a quoted field over the csv module's limit (131072 characters)
        if "field limit" in str(exc):
            return [], f"a field is longer than the CSV reader's limit of {csv.field_size_limit()} characters"
        return [], f"not CSV ({exc})"


def _value(cell: str) -> str:
    """A value for a message: quoted (its spaces and tabs trimmed, other characters escaped), cut
    short when long."""
    text = cell.strip(" \t")
    return repr(text) if len(text) <= 40 else f"{text[:30]!r}... ({len(text)} characters)"


def csv_chunks(
    path: Path, radians: bool, arm: Arm, rows: int, time_column: bool, abb: bool, abb_name: str
) -> Iterator[PoseChunk]:
    nq = arm.nq
    try:
        handle = path.open(encoding="utf-8-sig", newline="")  # a spreadsheet may start with a BOM
    except OSError as exc:
        raise PoseFileError(f"{path}: cannot be read ({exc.strerror or exc})") from None
    n = 0  # lines read
    found: Columns | None = None
    labels: list[str] = []
    values: list[list[float]] = []
    seen = 0

    def flush() -> PoseChunk:
        arr = np.array(values, dtype=float).reshape(-1, len(cols))
        q = arr[:, :nq] if radians else np.radians(arr[:, :nq])
        return PoseChunk(list(labels), q, arr[:, nq] if found.timed else None)

    with handle:
        try:
            for line in _lines(handle):
                n += 1
                cells, problem = _cells(line)
                if problem is None and not cells:  # a blank line or a comment
                    continue
                if problem is None and found is None:  # the header
                    found = columns(cells, arm, abb, time_column, f"{path} line {n}", abb_name=abb_name)
                    cols, width = found.index, len(cells)
                    continue
                if problem is None and len(cells) != width:
                    problem = f"{len(cells)} values, but the header has {width} columns"
                elif problem is None:
                    row = []
                    for c, name in zip(cols, found.names, strict=True):
                        try:
                            row.append(float(cells[c]))
                        except ValueError:
                            problem = f"{name.lower()}: {_value(cells[c])} is not a number"
                            break
                    else:
                        if first_bad(np.array([row]), nq, radians) is not None:
                            problem = not_finite(np.array(row), [m.lower() for m in found.names], nq, radians)
                if problem is not None:
                    if values:
                        yield flush()
                    raise PoseFileError(f"{path} line {n}: {problem}")
                labels.append(f"line {n}")
                values.append(row)
                seen += 1
                if len(values) == rows:
                    yield flush()
                    labels.clear()
                    values.clear()
        except UnicodeDecodeError as exc:
            if values:
                yield flush()
            if n == 0:
                raise PoseFileError(
                    f"{path}: not UTF-8 text ({exc.reason}): not a CSV file of poses"
                ) from None
            raise PoseFileError(f"{path}: cannot read past line {n}: not UTF-8 text ({exc.reason})") from None
        except OSError as exc:
            raise PoseFileError(f"{path}: cannot read past line {n} ({exc.strerror or exc})") from None
    if found is None:
        raise PoseFileError(f"{path}: empty (expected a header q1..q{nq} and one pose a row)")
    if values:
        yield flush()
    if seen == 0:
        raise PoseFileError(f"{path}: no poses after the header")

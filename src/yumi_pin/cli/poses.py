"""Reading poses from a file, in chunks: ``.csv`` (a header naming the joints, optionally t) or ``.npy``.

For ``classify --file`` and ``check-path``. The joints are named in the seed's order ``q1..q7`` or in
ABB's, as RAPID's jointtarget names them: ``rax_1..rax_6, eax_a`` (axes 1..6, then axis 7, YuMi's
q3); any order of the columns, any case. A CSV header (or the field names of a structured ``.npy``)
says which, so a file with ABB's names needs no ``--abb``; a plain ``.npy`` (an n x 7 array) is in
the seed's order, or ABB's with ``--abb``. Every chunk handed out is in chain order (the seed's),
radians.

Files are read a chunk at a time, so memory stays flat on a file of ten million rows (a ``.npy`` is
memory-mapped). A bad row ends the reading with a :class:`UsageError` naming the file and the line
(``.csv``, 1-based) or row (``.npy``, 0-based), after the rows before it have been handed out
(``classify --file`` reads the whole file once first, :func:`yumi_pin.cli.batch.checked_pose_chunks`,
so a bad line is refused before any work).

Any file is refused in one line, never a traceback: the path by :func:`yumi_pin.files.input_file`
(missing, a folder, /dev/null ...); a ``.npy``'s header by :func:`yumi_pin.files.npy_header`,
against the file's size, before anything is mapped (no pickles: ``allow_pickle=False``; only real
numbers); a CSV's lines are read at most :data:`MAX_LINE` characters at a time, split at ``\\n``,
``\\r\\n`` and ``\\r`` only (as the csv module does: a form feed or U+2028 inside a line does not
move the line numbers).
"""

from __future__ import annotations

import csv
import math
import warnings
from collections.abc import Iterator, Sequence
from dataclasses import dataclass
from pathlib import Path

import numpy as np

from yumi_pin.arms import YUMI, Arm
from yumi_pin.cli.args import UsageError, joint_bound, too_large
from yumi_pin.cli.joint_order import JointOrder, read_abb
from yumi_pin.files import input_file, npy_header
from yumi_pin.kinematics.joints import abb_axis_names

__all__ = [
    "CHUNK_ROWS",
    "MAX_LINE",
    "PoseChunk",
    "count_poses",
    "iter_pose_chunks",
]

#: Rows read (and classified, and written) at a time.
CHUNK_ROWS: int = 50_000
#: The longest line of a CSV pose file (characters, without its end); a pose takes a few hundred.
MAX_LINE: int = 1 << 20
#: What a .npy of each dtype kind holds, when it is not real numbers.
_NOT_REAL = {
    "b": "booleans",
    "c": "complex numbers",
    "m": "time spans",
    "M": "dates",
    "O": "Python objects",
    "S": "bytes",
    "U": "text",
    "V": "raw records",
}


@dataclass(frozen=True)
class PoseChunk:
    """Consecutive poses of a file: ``labels`` ("line 7", "row 3"), ``q`` (m, n) radians in chain
    order and, when the file has a time column, ``t`` (m,) seconds (else None)."""

    labels: list[str]
    q: np.ndarray
    t: np.ndarray | None = None


@dataclass(frozen=True)
class _Columns:
    """Where a file's joint values are: ``index`` of the column of each joint (chain order), then of
    t if there is one; ``names``: those columns' names as the file spells them (for messages)."""

    index: list[int]
    names: list[str]
    timed: bool


def _columns(
    header: Sequence[str], arm: Arm, abb: bool, time_column: bool, where: str, what: str = "the header"
) -> _Columns:
    """The joint columns a header (or a structured array's field names) names: ``q1..qn`` (the
    seed's order) or ABB's ``rax_1..rax_6, eax_a``, any order, any case. ``where`` starts each
    error message (the file, and the line), ``what`` names the header in it."""
    names = [h.strip().lower() for h in header]
    n = arm.nq
    seed = [f"q{i}" for i in range(1, n + 1)]
    try:
        vendor = list(abb_axis_names(arm))
    except ValueError:  # an arm without a vendor axis order: the seed's names only
        vendor = []
    span = JointOrder(arm, True).span if vendor else ""
    has_seed, has_vendor = any(s in names for s in seed), any(v in names for v in vendor)
    if has_seed and has_vendor:
        raise UsageError(
            f"{where}: {what} names both q1..q{n} (the seed's order) and {span} (ABB's); give one"
        )
    if has_vendor:
        wanted = [vendor[j.vendor_axis - 1] for j in arm.joints]  # ABB's name of each joint, chain order
        missing = [v for v in vendor if v not in names]
        if missing:
            raise UsageError(f"{where}: {what} names ABB's axes {span}; missing {', '.join(missing)}")
    else:
        if has_seed and abb:
            raise UsageError(
                f"{where}: --abb says ABB's order, but {what} names q1..q{n} (the seed's order): "
                f"rename them {span}, or leave out --abb"
            )
        wanted = seed
        missing = [s for s in seed if s not in names]
        if missing and not has_seed and vendor:
            raise UsageError(
                f"{where}: {what} must name q1..q{n} (the seed's order) or {span} (ABB's), "
                "in any order; it names none of them"
            )
        if missing:
            raise UsageError(f"{where}: {what} must name q1..q{n}; missing {', '.join(missing)}")
    twice = next((w for w in wanted if names.count(w) > 1), None)
    if twice is not None:
        raise UsageError(f"{where}: {what} names {twice} twice")
    index = [names.index(w) for w in wanted]
    timed = time_column and "t" in names
    if timed:
        index.append(names.index("t"))
    return _Columns(index, [header[i].strip() for i in index], timed)


def _first_bad(values: np.ndarray, nq: int, radians: bool) -> int | None:
    """The index of the first row of ``values`` with a value that is not finite, or a joint value
    (the first ``nq`` columns) beyond :func:`yumi_pin.cli.args.joint_bound`; or None."""
    bad = ~np.isfinite(values).all(axis=1) | (np.abs(values[:, :nq]) > joint_bound(radians)).any(axis=1)
    if not bad.any():
        return None
    return int(np.argmax(bad))


def _not_finite(row: np.ndarray, names: Sequence[str], nq: int, radians: bool) -> str:
    """What is wrong with ``row``: a value that is not finite, or a joint value too large."""
    which = ", ".join(f"{name}={v}" for name, v in zip(names, row, strict=True) if not math.isfinite(v))
    if which:
        return f"a pose must be {nq} finite numbers, got {which}"
    big = next(k for k in range(nq) if abs(row[k]) > joint_bound(radians))
    return too_large(names[big], float(row[big]), radians)


def _brief(exc: BaseException) -> str:
    """An exception's message for one of ours: its first line, at most 160 characters."""
    text = (str(exc).splitlines() or [type(exc).__name__])[0]
    return text if len(text) <= 160 else text[:150] + " ..."


def _npy_chunks(
    path: Path, radians: bool, arm: Arm, rows: int, abb: bool, time_column: bool
) -> Iterator[PoseChunk]:
    nq = arm.nq
    unit = "radians" if radians else "degrees"
    try:
        dtype = npy_header(path)[1]
    except ValueError as exc:
        raise UsageError(str(exc)) from None
    if dtype.names is None and dtype.kind not in "iuf":
        what = _NOT_REAL.get(dtype.kind, "values")
        raise UsageError(
            f"{path}: the array holds {what} ({dtype}), not real numbers: expected an n x {nq} array "
            f"of joint values in {unit}"
        )
    try:
        with warnings.catch_warnings():  # numpy's note on a header written by Python 2: not ours
            warnings.simplefilter("ignore")
            data = np.load(path, mmap_mode="r", allow_pickle=False)  # never a pickle
    except (OSError, ValueError) as exc:
        raise UsageError(f"{path}: not a readable .npy array ({_brief(exc)})") from None
    fields = data.dtype.names
    if fields is not None:  # a structured array: its field names say the order
        cols = _columns(fields, arm, abb, time_column, str(path), "the array's fields")
        chosen = [fields[i] for i in cols.index]
        for f in chosen:
            kind = data.dtype[f]
            if kind.shape != () or kind.kind not in "iuf":
                raise UsageError(f"{path}: field {f!r} holds {kind}, not one real number per pose")
        if data.ndim == 0:
            data = data.reshape(1)
        if data.ndim != 1:
            raise UsageError(
                f"{path}: a structured array must hold one record per pose (1-D), got shape {data.shape}"
            )
        names, vendor_order = cols.names, False

        def block_of(start: int) -> np.ndarray:
            part = data[start : start + rows]
            return np.column_stack([np.asarray(part[f], dtype=float) for f in chosen]).reshape(
                -1, len(chosen)
            )

    else:
        if data.ndim == 1 and data.shape == (nq,):
            data = data[None, :]
        if data.ndim != 2 or data.shape[1] != nq or data.dtype.kind not in "iuf":
            raise UsageError(
                f"{path}: expected an n x {nq} array of joint values in {unit}, got {data.dtype} {data.shape}"
            )
        order = JointOrder(arm, abb)
        names, vendor_order, cols = list(order.names), abb, None

        def block_of(start: int) -> np.ndarray:
            return np.array(data[start : start + rows], dtype=float)

    if len(data) == 0:
        raise UsageError(f"{path}: no poses")
    for start in range(0, len(data), rows):
        block = block_of(start)
        labels = [f"row {i}" for i in range(start, start + len(block))]
        bad = _first_bad(block, nq, radians)
        good = block if bad is None else block[:bad]
        if len(good):
            q = read_abb(good, arm) if vendor_order else good[:, :nq]
            q = q if radians else np.radians(q)
            t = good[:, nq] if cols is not None and cols.timed else None
            yield PoseChunk(labels[: len(good)], q, t)
        if bad is not None:
            raise UsageError(f"{path}: row {start + bad}: {_not_finite(block[bad], names, nq, radians)}")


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


def _csv_chunks(
    path: Path, radians: bool, arm: Arm, rows: int, time_column: bool, abb: bool
) -> Iterator[PoseChunk]:
    nq = arm.nq
    try:
        handle = path.open(encoding="utf-8-sig", newline="")  # a spreadsheet may start with a BOM
    except OSError as exc:
        raise UsageError(f"{path}: cannot be read ({exc.strerror or exc})") from None
    n = 0  # lines read
    columns: _Columns | None = None
    labels: list[str] = []
    values: list[list[float]] = []
    seen = 0

    def flush() -> PoseChunk:
        arr = np.array(values, dtype=float).reshape(-1, len(cols))
        q = arr[:, :nq] if radians else np.radians(arr[:, :nq])
        return PoseChunk(list(labels), q, arr[:, nq] if columns.timed else None)

    with handle:
        try:
            for line in _lines(handle):
                n += 1
                cells, problem = _cells(line)
                if problem is None and not cells:  # a blank line or a comment
                    continue
                if problem is None and columns is None:  # the header
                    columns = _columns(cells, arm, abb, time_column, f"{path} line {n}")
                    cols, width = columns.index, len(cells)
                    continue
                if problem is None and len(cells) != width:
                    problem = f"{len(cells)} values, but the header has {width} columns"
                elif problem is None:
                    row = []
                    for c, name in zip(cols, columns.names, strict=True):
                        try:
                            row.append(float(cells[c]))
                        except ValueError:
                            problem = f"{name.lower()}: {_value(cells[c])} is not a number"
                            break
                    else:
                        if _first_bad(np.array([row]), nq, radians) is not None:
                            problem = _not_finite(
                                np.array(row), [m.lower() for m in columns.names], nq, radians
                            )
                if problem is not None:
                    if values:
                        yield flush()
                    raise UsageError(f"{path} line {n}: {problem}")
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
                raise UsageError(f"{path}: not UTF-8 text ({exc.reason}): not a CSV file of poses") from None
            raise UsageError(f"{path}: cannot read past line {n}: not UTF-8 text ({exc.reason})") from None
        except OSError as exc:
            raise UsageError(f"{path}: cannot read past line {n} ({exc.strerror or exc})") from None
    if columns is None:
        raise UsageError(f"{path}: empty (expected a header q1..q{nq} and one pose a row)")
    if values:
        yield flush()
    if seen == 0:
        raise UsageError(f"{path}: no poses after the header")


def iter_pose_chunks(
    path_text: str,
    radians: bool,
    arm: Arm = YUMI,
    rows: int = CHUNK_ROWS,
    time_column: bool = False,
    *,
    abb: bool = False,
) -> Iterator[PoseChunk]:
    """The poses of a ``.csv`` (a header naming q1..q7 or ABB's rax_1..rax_6, eax_a; with
    ``time_column``, an optional ``t`` in seconds) or ``.npy`` (n x 7 in the seed's order, or ABB's
    with ``abb``; or a structured array with those field names) file, ``rows`` at a time: joint
    values in radians (the file's in degrees unless ``radians``), chain order. With ``abb``, a
    header naming q1..q7 is an error (the two say different orders). Raises :class:`UsageError`
    naming the file (and line or row)."""
    path = _checked(path_text)
    if path.suffix.lower() == ".npy":
        yield from _npy_chunks(path, radians, arm, rows, abb, time_column)
    else:
        yield from _csv_chunks(path, radians, arm, rows, time_column, abb)


def _checked(path_text: str) -> Path:
    """The pose file's path, checked by :func:`yumi_pin.files.input_file`."""
    try:
        return input_file(path_text, "pose file")
    except ValueError as exc:
        raise UsageError(str(exc)) from None


def count_poses(path_text: str) -> int | None:
    """About how many poses the file holds (for a progress bar): a ``.npy``'s rows (from its header,
    checked as :func:`iter_pose_chunks` checks it), a ``.csv``'s lines minus the header; None if it
    cannot tell (the file is refused: :func:`iter_pose_chunks` says why)."""
    try:
        path = _checked(path_text)
        if path.suffix.lower() == ".npy":
            shape, dtype = npy_header(path)
            return 1 if not shape or (len(shape) == 1 and dtype.names is None) else shape[0]
        lines = returns = 0
        with path.open("rb") as handle:
            while block := handle.read(1 << 24):
                lines += block.count(b"\n")
                returns += block.count(b"\r")
        return max((lines or returns) - 1, 0)  # a file of old Mac line ends has only returns
    except (UsageError, ValueError, OSError):
        return None

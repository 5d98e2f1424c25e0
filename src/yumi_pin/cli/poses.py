"""Reading poses from a file, in chunks: ``.csv`` (a header naming q1..q7, optionally t) or ``.npy``.

For ``classify --file`` and ``check-path``. Files are read a chunk at a time, so memory stays
flat on a file of ten million rows (a ``.npy`` is memory-mapped). A bad row ends the reading with a
:class:`UsageError` naming the file and the line (``.csv``, 1-based) or row (``.npy``, 0-based),
after the rows before it have been handed out, so their results are not lost.
"""

from __future__ import annotations

import csv
import math
from collections.abc import Iterator
from dataclasses import dataclass
from pathlib import Path

import numpy as np

from yumi_pin.arms import YUMI, Arm
from yumi_pin.cli.args import UsageError

__all__ = ["CHUNK_ROWS", "PoseChunk", "count_poses", "iter_pose_chunks"]

#: Rows read (and classified, and written) at a time.
CHUNK_ROWS: int = 50_000


@dataclass(frozen=True)
class PoseChunk:
    """Consecutive poses of a file: ``labels`` ("line 7", "row 3"), ``q`` (m, n) radians and, when the
    file has a time column, ``t`` (m,) seconds (else None)."""

    labels: list[str]
    q: np.ndarray
    t: np.ndarray | None = None


def _first_bad(q: np.ndarray) -> int | None:
    """The index of the first row of ``q`` that is not finite, or None."""
    bad = ~np.isfinite(q).all(axis=1)
    if not bad.any():
        return None
    return int(np.argmax(bad))


def _not_finite(row: np.ndarray, nq: int) -> str:
    which = ", ".join(f"q{i + 1}={row[i]}" for i in range(nq) if not math.isfinite(row[i]))
    return f"a pose must be {nq} finite numbers, got {which}"


def _npy_chunks(path: Path, radians: bool, arm: Arm, rows: int) -> Iterator[PoseChunk]:
    nq = arm.nq
    unit = "radians" if radians else "degrees"
    try:
        data = np.load(path, mmap_mode="r", allow_pickle=False)
    except (OSError, ValueError) as exc:
        raise UsageError(f"{path}: not a readable .npy array ({exc})") from None
    if data.ndim == 1 and data.shape == (nq,):
        data = data[None, :]
    if data.ndim != 2 or data.shape[1] != nq or not np.issubdtype(data.dtype, np.number):
        raise UsageError(
            f"{path}: expected an n x {nq} array of joint values in {unit}, got {data.dtype} {data.shape}"
        )
    if len(data) == 0:
        raise UsageError(f"{path}: no poses")
    for start in range(0, len(data), rows):
        block = np.array(data[start : start + rows], dtype=float)
        q = block if radians else np.radians(block)
        labels = [f"row {i}" for i in range(start, start + len(q))]
        bad = _first_bad(q)
        if bad is not None:
            if bad:
                yield PoseChunk(labels[:bad], q[:bad])
            raise UsageError(f"{path}: row {start + bad}: {_not_finite(block[bad], nq)}")
        yield PoseChunk(labels, q)


def _cells(line: str) -> list[str]:
    return line.split(",") if '"' not in line else next(csv.reader([line]))


def _csv_chunks(path: Path, radians: bool, arm: Arm, rows: int, time_column: bool) -> Iterator[PoseChunk]:
    nq = arm.nq
    try:
        handle = path.open(encoding="utf-8-sig", newline="")  # a spreadsheet may start with a BOM
    except OSError as exc:
        raise UsageError(f"{path}: cannot read ({exc})") from None
    with handle:
        lines = enumerate(handle, start=1)
        try:
            header_line, header = next(
                (n, s) for n, s in lines if s.strip() and not s.lstrip().startswith("#")
            )
        except StopIteration:
            raise UsageError(f"{path}: empty (expected a header q1..q{nq} and one pose a row)") from None
        except UnicodeDecodeError as exc:
            raise UsageError(f"{path}: cannot read ({exc})") from None
        names = [h.strip().lower() for h in _cells(header.rstrip("\r\n"))]
        wanted = [f"q{i}" for i in range(1, nq + 1)]
        missing = [w for w in wanted if w not in names]
        if missing:
            raise UsageError(
                f"{path} line {header_line}: the header must name q1..q{nq}; missing {', '.join(missing)}"
            )
        cols = [names.index(w) for w in wanted]
        t_col = names.index("t") if time_column and "t" in names else None
        if t_col is not None:
            cols.append(t_col)
        labels: list[str] = []
        values: list[list[float]] = []
        seen = 0

        def flush() -> PoseChunk:
            arr = np.array(values, dtype=float).reshape(-1, len(cols))
            q = arr[:, :nq] if radians else np.radians(arr[:, :nq])
            return PoseChunk(list(labels), q, None if t_col is None else arr[:, nq])

        try:
            for n, line in lines:
                text = line.strip()
                if not text or text.startswith("#"):
                    continue
                cells = _cells(line.rstrip("\r\n"))
                problem = None
                if len(cells) != len(names):
                    problem = f"{len(cells)} values, but the header has {len(names)} columns"
                else:
                    row = []
                    for c in cols:
                        try:
                            row.append(float(cells[c]))
                        except ValueError:
                            problem = f"{names[c]}: {cells[c].strip()!r} is not a number"
                            break
                    else:
                        if not all(math.isfinite(v) for v in row):
                            what = [
                                f"{names[c]}={v}"
                                for c, v in zip(cols, row, strict=True)
                                if not math.isfinite(v)
                            ]
                            problem = f"a pose must be {nq} finite numbers, got {', '.join(what)}"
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
            raise UsageError(f"{path}: cannot read past line {n}: {exc}") from None
        if values:
            yield flush()
        if seen == 0:
            raise UsageError(f"{path}: no poses after the header")


def iter_pose_chunks(
    path_text: str, radians: bool, arm: Arm = YUMI, rows: int = CHUNK_ROWS, time_column: bool = False
) -> Iterator[PoseChunk]:
    """The poses of a ``.csv`` (header naming q1..q7; with ``time_column``, an optional ``t`` in
    seconds) or ``.npy`` (n x 7) file, ``rows`` at a time, joint values in radians (the file's in
    degrees unless ``radians``). Raises :class:`UsageError` naming the file (and line or row)."""
    path = Path(path_text)
    if not path.is_file():
        raise UsageError(f"{path}: no such file")
    if path.suffix.lower() == ".npy":
        yield from _npy_chunks(path, radians, arm, rows)
    else:
        yield from _csv_chunks(path, radians, arm, rows, time_column)


def count_poses(path_text: str) -> int | None:
    """About how many poses the file holds (for a progress bar): a ``.npy``'s rows, a ``.csv``'s
    non-empty lines minus the header; None if it cannot tell."""
    path = Path(path_text)
    try:
        if path.suffix.lower() == ".npy":
            return int(np.load(path, mmap_mode="r", allow_pickle=False).shape[0])
        lines = 0
        with path.open("rb") as handle:
            while block := handle.read(1 << 24):
                lines += block.count(b"\n")
        return max(lines - 1, 0)
    except (OSError, ValueError, IndexError):
        return None

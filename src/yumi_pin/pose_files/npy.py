"""Poses from a ``.npy``: an n x 7 array (the seed's order, or ABB's with ``abb``) or a structured
array whose field names say the order; memory-mapped, read a chunk at a time, never a pickle."""

from __future__ import annotations

import warnings
from collections.abc import Iterator
from pathlib import Path

import numpy as np

from yumi_pin.arms import Arm
from yumi_pin.files import npy_header
from yumi_pin.kinematics.joints import abb_axis_names
from yumi_pin.pose_files.rows import PoseChunk, PoseFileError, columns, first_bad, from_abb, not_finite

__all__ = ["npy_chunks"]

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


def _brief(exc: BaseException) -> str:
    """An exception's message for one of ours: its first line, at most 160 characters."""
    text = (str(exc).splitlines() or [type(exc).__name__])[0]
    return text if len(text) <= 160 else text[:150] + " ..."


def npy_chunks(
    path: Path, radians: bool, arm: Arm, rows: int, abb: bool, time_column: bool, abb_name: str
) -> Iterator[PoseChunk]:
    nq = arm.nq
    unit = "radians" if radians else "degrees"
    try:
        dtype = npy_header(path)[1]
    except ValueError as exc:
        raise PoseFileError(str(exc)) from None
    if dtype.names is None and dtype.kind not in "iuf":
        what = _NOT_REAL.get(dtype.kind, "values")
        raise PoseFileError(
            f"{path}: the array holds {what} ({dtype}), not real numbers: expected an n x {nq} array "
            f"of joint values in {unit}"
        )
    try:
        with warnings.catch_warnings():  # numpy's note on a header written by Python 2: not ours
            warnings.simplefilter("ignore")
            data = np.load(path, mmap_mode="r", allow_pickle=False)  # never a pickle
    except (OSError, ValueError) as exc:
        raise PoseFileError(f"{path}: not a readable .npy array ({_brief(exc)})") from None
    fields = data.dtype.names
    if fields is not None:  # a structured array: its field names say the order
        cols = columns(fields, arm, abb, time_column, str(path), "the array's fields", abb_name)
        chosen = [fields[i] for i in cols.index]
        for f in chosen:
            kind = data.dtype[f]
            if kind.shape != () or kind.kind not in "iuf":
                raise PoseFileError(f"{path}: field {f!r} holds {kind}, not one real number per pose")
        if data.ndim == 0:
            data = data.reshape(1)
        if data.ndim != 1:
            raise PoseFileError(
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
            raise PoseFileError(
                f"{path}: expected an n x {nq} array of joint values in {unit}, got {data.dtype} {data.shape}"
            )
        names = list(abb_axis_names(arm)) if abb else [f"q{i}" for i in range(1, nq + 1)]
        vendor_order, cols = abb, None

        def block_of(start: int) -> np.ndarray:
            return np.array(data[start : start + rows], dtype=float)

    if len(data) == 0:
        raise PoseFileError(f"{path}: no poses")
    for start in range(0, len(data), rows):
        block = block_of(start)
        labels = [f"row {i}" for i in range(start, start + len(block))]
        bad = first_bad(block, nq, radians)
        good = block if bad is None else block[:bad]
        if len(good):
            q = from_abb(good, arm, abb_name) if vendor_order else good[:, :nq]
            q = q if radians else np.radians(q)
            t = good[:, nq] if cols is not None and cols.timed else None
            yield PoseChunk(labels[: len(good)], q, t)
        if bad is not None:
            raise PoseFileError(f"{path}: row {start + bad}: {not_finite(block[bad], names, nq, radians)}")

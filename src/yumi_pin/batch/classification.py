"""Classification of many poses: screening first, the full analysis only where screening flags a pose.

:func:`classify_batch` returns column arrays (:class:`BatchClassification`) equal, pose by pose, to
:func:`yumi_pin.classify` in rank, singular, cases and listed, and in distances for every flagged
pose. Poses that screening clears are regular by the bound of :mod:`yumi_pin.singularities.bounds`; for
them the columns say so (rank 6, not singular) without solving for the nearest singular pose
(``distance`` NaN), and ``clearance`` gives a certified lower bound of that distance.

A Dask array of poses (:func:`classify_dask`, :func:`classify_blocks`; the ``dask`` extra) is mapped
block by block (``dask.array.map_blocks``): each worker unpickles the arm (its fields only) and
builds its own model and data, so nothing is shared between workers; with a
``distributed.Client`` connected, the blocks run on its workers (``docs/batch.md``).

Joint values in radians; distances in radians (joint-space Euclidean norm).
"""

from __future__ import annotations

import os
from collections.abc import Callable
from concurrent.futures import ProcessPoolExecutor

import numpy as np
from numpy.typing import ArrayLike

from yumi_pin.arms import Arm, resolve
from yumi_pin.batch.columns import BatchClassification, circuit_slots, joint_mask
from yumi_pin.errors import InputError
from yumi_pin.singularities.engine import Verdict, verdicts
from yumi_pin.singularities.screening import clearance, pose_stack, screen
from yumi_pin.validation import callback, tolerance

__all__ = [
    "ANALYSIS_CHUNK",
    "BatchClassification",
    "analyse",
    "circuit_slots",
    "classify_batch",
    "classify_blocks",
    "classify_dask",
]

#: Flagged poses handed to the analysis at a time (and to a worker process at a time).
ANALYSIS_CHUNK: int = 256

Progress = Callable[[int], None]


def analyse(
    q: np.ndarray, tol: float, arm: Arm | None = None, *, method: str = "vectorised"
) -> list[Verdict]:
    """The full analysis of every row of ``q`` ((M, n), rad) at ``tol`` (rad): one :class:`Verdict`
    each, equal to :func:`yumi_pin.classify` (the same engine,
    :func:`yumi_pin.singularities.engine.verdicts`). ``method``: ``"vectorised"`` (all rows in one
    stack) or ``"reference"`` (a stack of one pose at a time, as ``classify`` runs it; the same
    results, slower)."""
    arm = resolve(arm)
    _method(method)
    q = np.asarray(q, dtype=float)
    if len(q) == 0:
        return []
    if method == "vectorised":
        return verdicts(q, tol, arm)
    return [verdicts(row[None], tol, arm)[0] for row in q]


def _method(method: str) -> str:
    if method not in ("vectorised", "reference"):
        raise InputError(f"unknown method {method!r}; use 'vectorised' or 'reference'")
    return method


def _analyse_job(args: tuple) -> list[Verdict]:
    q, tol, arm, method = args
    return analyse(q, tol, arm, method=method)


def _workers(workers: int | None) -> int:
    if workers is None:
        return 1
    if isinstance(workers, bool) or not isinstance(workers, int | np.integer) or workers < 1:
        raise InputError(f"workers must be a positive whole number, got {workers!r}")
    return int(min(workers, os.cpu_count() or 1, 64))


def classify_batch(
    q: ArrayLike,
    *,
    tol: float | None = None,
    tol_deg: float | None = None,
    arm: Arm | None = None,
    engine: str = "auto",
    chunk: int | None = None,
    workers: int | None = None,
    method: str = "vectorised",
    progress: Progress | None = None,
) -> BatchClassification:
    """Classify every pose of ``q``: screening (:func:`yumi_pin.batch.screen`), then the full analysis
    (:func:`yumi_pin.classify`'s, vectorised) of the poses it flags.

    Args:
        q: an (N, n) stack of poses (rad), a single pose (n,), or a Dask array of shape (N, n)
            (:func:`classify_dask`: blocks of rows, on the workers).
        tol, tol_deg: the tolerance (rad or deg; default 0.3 deg), as for ``classify``.
        arm: the arm (default YuMi).
        engine, chunk: screening's (results do not depend on them).
        workers: processes for the analysis of flagged poses (default 1: in this process).
        method: ``"vectorised"`` or ``"reference"`` (``classify`` pose by pose; the same results).
        progress: called with the number of poses finished, as they finish.

    Returns:
        A :class:`BatchClassification`.
    """
    if _is_dask(q):
        return classify_dask(q, tol=tol, tol_deg=tol_deg, arm=arm, engine=engine, method=method)
    arm = resolve(arm)
    t = tolerance(tol, tol_deg)
    n_workers = _workers(workers)
    _method(method)
    progress = callback(progress)
    stack, _ = pose_stack(q, arm)
    n = len(stack)
    flagged = screen(stack, tol=t, arm=arm, engine=engine, chunk=chunk) if n else np.zeros(0, bool)
    # the second test's root where the first's is below the tolerance: what screening cleared has a
    # clearance above the tolerance
    clear = clearance(stack, arm=arm, engine=engine, chunk=chunk, refine_below=t + 1e-6) if n else np.zeros(0)
    idx = np.flatnonzero(flagged)
    if progress is not None:
        progress(n - idx.size)
    jobs = [(stack[idx[i : i + ANALYSIS_CHUNK]], t, arm, method) for i in range(0, idx.size, ANALYSIS_CHUNK)]
    verdicts: list[Verdict] = []
    if n_workers > 1 and len(jobs) > 1:
        with ProcessPoolExecutor(n_workers) as pool:
            for part in pool.map(_analyse_job, jobs):
                verdicts += part
                if progress is not None:
                    progress(len(part))
    else:
        for job in jobs:
            part = _analyse_job(job)
            verdicts += part
            if progress is not None:
                progress(len(part))
    return _columns(stack, flagged, clear, idx, verdicts, t, arm)


def _columns(
    stack, flagged, clear, idx, verdicts: list[Verdict], tol: float, arm: Arm
) -> BatchClassification:
    n, nq = stack.shape
    names = () if arm.cases is None else tuple(arm.cases.names)
    bit = {name: 1 << k for k, name in enumerate(names)}
    rank = np.full(n, 6, dtype=np.int8)
    singular = np.zeros(n, dtype=bool)
    listed = np.zeros(n, dtype=bool)
    cases = np.zeros(n, dtype=np.uint64)
    width = max((len(v.circuits) for v in verdicts), default=0)
    circuits = np.zeros((n, width), dtype=np.uint16)
    distance = np.full(n, np.nan)
    singular_distance = np.full(n, np.nan)
    nearest = np.full((n, nq), np.nan)
    for i, v in zip(idx, verdicts, strict=True):
        rank[i] = v.rank
        singular[i] = v.singular
        listed[i] = bool(v.listed)
        cases[i] = sum(bit[c] for c in v.cases)
        for k, c in enumerate(v.circuits):
            circuits[i, k] = joint_mask(c)
        distance[i] = v.distance
        singular_distance[i] = v.singular_distance
        if v.nearest is not None:
            nearest[i] = v.nearest
    return BatchClassification(
        q=stack,
        flagged=flagged,
        rank=rank,
        singular=singular,
        listed=listed,
        cases=cases,
        circuits=circuits,
        distance=distance,
        singular_distance=singular_distance,
        nearest=nearest,
        clearance=clear,
        tol=tol,
        arm=arm,
    )


def _is_dask(q: object) -> bool:
    return type(q).__module__.startswith("dask.")


# ---- a Dask array: blocks of poses classified where the array's blocks live ---------------------


def _block(q: np.ndarray, tol: float, arm: Arm, engine: str, method: str) -> np.ndarray:
    return classify_batch(q, tol=tol, arm=arm, engine=engine, method=method).to_array()


def classify_blocks(
    q,
    *,
    tol: float | None = None,
    tol_deg: float | None = None,
    arm: Arm | None = None,
    engine: str = "auto",
    method: str = "vectorised",
):
    """The packed columns (:meth:`BatchClassification.to_array`) of every pose of the Dask array ``q``,
    as a lazy Dask array of the same row blocks (nothing is computed until asked)."""
    import dask.array as da

    arm = resolve(arm)
    t = tolerance(tol, tol_deg)
    if not isinstance(q, da.Array):
        raise InputError(f"q must be a dask.array.Array, got {type(q).__name__}")
    if q.ndim != 2 or q.shape[1] != arm.nq:
        raise InputError(f"a stack of poses must be an (N, {arm.nq}) array, got shape {q.shape}")
    q = q.astype(float).rechunk({1: arm.nq})  # whole rows in every block
    width = 8 + 2 * arm.nq + circuit_slots(arm.nq)
    return q.map_blocks(
        _block, t, arm, engine, method, dtype=float, chunks=(q.chunks[0], (width,)), meta=np.empty((0, width))
    )


def classify_dask(
    q,
    *,
    tol: float | None = None,
    tol_deg: float | None = None,
    arm: Arm | None = None,
    engine: str = "auto",
    method: str = "vectorised",
) -> BatchClassification:
    """:func:`yumi_pin.batch.classify_batch` of the Dask array ``q`` ((N, n), radians), computed on
    the current Dask scheduler (a ``distributed.Client``'s workers when one is connected)."""
    arm = resolve(arm)
    t = tolerance(tol, tol_deg)
    packed = classify_blocks(q, tol=t, arm=arm, engine=engine, method=method).compute()
    return BatchClassification.from_array(packed, t, arm)

"""Classification of many poses: screening first, the full analysis only where screening flags a pose.

:func:`classify_batch` returns column arrays (:class:`BatchClassification`) equal, pose by pose, to
:func:`yumi_pin.classify` in rank, singular, cases and listed, and in distances for every flagged
pose. Poses that screening clears are regular by the bound of :mod:`yumi_pin.singularities.bounds`; for
them the columns say so (rank 6, not singular) without solving for the nearest singular pose
(``distance`` NaN), and ``clearance`` gives a certified lower bound of that distance.

Joint values in radians; distances in radians (joint-space Euclidean norm).
"""

from __future__ import annotations

import math
import os
from collections.abc import Callable, Iterator, Sequence
from concurrent.futures import ProcessPoolExecutor
from dataclasses import dataclass, field
from functools import cached_property

import numpy as np
from numpy.typing import ArrayLike

from yumi_pin.arms import Arm, resolve
from yumi_pin.errors import InputError
from yumi_pin.immutable import read_only
from yumi_pin.singularities.engine import Verdict, verdicts
from yumi_pin.singularities.screening import clearance, pose_stack, screen
from yumi_pin.validation import callback, tolerance

__all__ = ["ANALYSIS_CHUNK", "BatchClassification", "analyse", "circuit_slots", "classify_batch"]

#: Flagged poses handed to the analysis at a time (and to a worker process at a time).
ANALYSIS_CHUNK: int = 256

Progress = Callable[[int], None]


def circuit_slots(nq: int) -> int:
    """The most circuits a pose of an ``nq``-joint arm can have: circuits form an antichain of subsets,
    so at most ``C(nq, nq // 2)`` (Sperner's theorem; YuMi: 35). The width of the packed form."""
    return math.comb(nq, nq // 2)


def _mask(joints: Sequence[int]) -> int:
    return sum(1 << (j - 1) for j in joints)


def _joints(mask: int) -> tuple[int, ...]:
    return tuple(i + 1 for i in range(mask.bit_length()) if mask >> i & 1)


@dataclass(frozen=True, eq=False)
class BatchClassification:
    """The classification of N poses, as columns (read-only arrays).

    - ``q`` (N, n): the poses (rad); ``flagged`` (N,): screening's decision (the full analysis ran);
    - ``rank`` (N,): rank of J at the pose classified, 6 where regular;
    - ``singular`` (N,), ``listed`` (N,): as :class:`yumi_pin.Classification`, as booleans
      (``listed`` is False where the Classification's is None: a regular pose, or an arm without a
      catalogue, see ``has_catalogue``; :meth:`record` gives None there);
    - ``cases`` (N,) uint64: bit i set when ``case_names[i]`` holds (:meth:`case_labels`);
    - ``circuits`` (N, K) uint16: each circuit as a bit mask of joints (bit j-1 for joint j), in
      ``classify``'s order, 0 after the last (:meth:`circuit_sets`);
    - ``distance``, ``singular_distance`` (N,): as ``classify`` (rad) for flagged poses, NaN where
      ``classify`` gives None or the pose was not flagged; ``nearest`` (N, n): the pose classified,
      NaN rows likewise;
    - ``clearance`` (N,): a certified lower bound (rad) of the distance to any singular pose
      (:func:`yumi_pin.batch.clearance`);
    - ``tol`` (rad), ``arm``, ``case_names``; ``within_limits`` (N,), a property: each pose within
      the arm's joint limits.
    """

    q: np.ndarray
    flagged: np.ndarray
    rank: np.ndarray
    singular: np.ndarray
    listed: np.ndarray
    cases: np.ndarray
    circuits: np.ndarray
    distance: np.ndarray
    singular_distance: np.ndarray
    nearest: np.ndarray
    clearance: np.ndarray
    tol: float
    arm: Arm = field(repr=False)

    def __post_init__(self) -> None:
        for name in (
            "q",
            "flagged",
            "rank",
            "singular",
            "listed",
            "cases",
            "circuits",
            "distance",
            "singular_distance",
            "nearest",
            "clearance",
        ):
            arr = np.array(getattr(self, name))
            arr.flags.writeable = False
            object.__setattr__(self, name, arr)

    def __len__(self) -> int:
        return len(self.q)

    @cached_property
    def within_limits(self) -> np.ndarray:
        """(N,) bool, read-only: whether each pose of :attr:`q` is within the arm's joint limits
        (computed once)."""
        return read_only(np.all((self.q >= self.arm.lower) & (self.q <= self.arm.upper), axis=1), copy=False)

    @cached_property
    def case_names(self) -> tuple[str, ...]:
        """The arm's case labels in catalogue order (bit i of ``cases`` is ``case_names[i]``)."""
        return () if self.arm.cases is None else tuple(self.arm.cases.names)

    @property
    def has_catalogue(self) -> bool:
        """Whether the arm has a catalogue of cases (else ``listed`` means nothing)."""
        return self.arm.cases is not None

    def case_labels(self, i: int) -> tuple[str, ...]:
        """The cases of pose ``i``, in catalogue order."""
        bits = int(self.cases[i])
        return tuple(name for k, name in enumerate(self.case_names) if bits >> k & 1)

    def circuit_sets(self, i: int) -> tuple[tuple[int, ...], ...]:
        """The circuits of pose ``i`` as 1-based joint tuples, as :attr:`yumi_pin.Classification.circuits`."""
        return tuple(_joints(int(m)) for m in self.circuits[i] if m)

    def record(self, i: int) -> dict:
        """Pose ``i`` as a dict: radians, lists, None for NaN (JSON-ready)."""

        def num(x: float) -> float | None:
            return None if math.isnan(x) else float(x)

        nearest = self.nearest[i]
        return {
            "q": self.q[i].tolist(),
            "within_limits": bool(self.within_limits[i]),
            "flagged": bool(self.flagged[i]),
            "rank": int(self.rank[i]),
            "singular": bool(self.singular[i]),
            "cases": list(self.case_labels(i)),
            "listed": bool(self.listed[i]) if self.has_catalogue and self.singular[i] else None,
            "circuits": [list(c) for c in self.circuit_sets(i)],
            "distance": num(self.distance[i]),
            "singular_distance": num(self.singular_distance[i]),
            "nearest": None if np.isnan(nearest).any() else nearest.tolist(),
            "clearance": float(self.clearance[i]),
        }

    def records(self) -> Iterator[dict]:
        """:meth:`record` of every pose, in order."""
        return (self.record(i) for i in range(len(self)))

    # ---- a plain float matrix, for worker processes and Dask blocks ------------------------

    def to_array(self) -> np.ndarray:
        """The columns packed into one float array, (N, 8 + 2n + K) with K = :func:`circuit_slots`."""
        n = self.arm.nq
        slots = np.zeros((len(self), circuit_slots(n)))
        slots[:, : self.circuits.shape[1]] = self.circuits
        return np.column_stack(
            [
                self.flagged,
                self.rank,
                self.singular,
                self.listed,
                self.cases.astype(float),
                self.distance,
                self.singular_distance,
                self.clearance,
                self.q,
                self.nearest,
                slots,
            ]
        )

    @classmethod
    def from_array(cls, packed: np.ndarray, tol: float, arm: Arm) -> BatchClassification:
        """The inverse of :meth:`to_array`."""
        n = arm.nq
        p = np.asarray(packed, dtype=float).reshape(-1, 8 + 2 * n + circuit_slots(n))
        circuits = p[:, 8 + 2 * n :].astype(np.uint16)
        width = int(np.max(np.count_nonzero(circuits, axis=1), initial=0))
        return cls(
            q=p[:, 8 : 8 + n],
            flagged=p[:, 0].astype(bool),
            rank=p[:, 1].astype(np.int8),
            singular=p[:, 2].astype(bool),
            listed=p[:, 3].astype(bool),
            cases=p[:, 4].astype(np.uint64),
            circuits=circuits[:, :width],
            distance=p[:, 5],
            singular_distance=p[:, 6],
            nearest=p[:, 8 + n : 8 + 2 * n],
            clearance=p[:, 7],
            tol=tol,
            arm=arm,
        )

    @classmethod
    def concatenate(cls, parts: Sequence[BatchClassification]) -> BatchClassification:
        """One result of several, in order (same arm and tolerance)."""
        if not parts:
            raise InputError("nothing to concatenate")
        first = parts[0]
        width = max(p.circuits.shape[1] for p in parts)
        circuits = np.zeros((sum(len(p) for p in parts), width), dtype=np.uint16)
        row = 0
        for p in parts:
            circuits[row : row + len(p), : p.circuits.shape[1]] = p.circuits
            row += len(p)

        def cat(name: str) -> np.ndarray:
            return np.concatenate([getattr(p, name) for p in parts])

        return cls(
            q=cat("q"),
            flagged=cat("flagged"),
            rank=cat("rank"),
            singular=cat("singular"),
            listed=cat("listed"),
            cases=cat("cases"),
            circuits=circuits,
            distance=cat("distance"),
            singular_distance=cat("singular_distance"),
            nearest=cat("nearest"),
            clearance=cat("clearance"),
            tol=first.tol,
            arm=first.arm,
        )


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
            (:func:`yumi_pin.batch.distributed.classify_dask`: blocks of rows, on the workers).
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
        from yumi_pin.batch.distributed import classify_dask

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
            circuits[i, k] = _mask(c)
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

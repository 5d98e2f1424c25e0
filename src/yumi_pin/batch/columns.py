"""What the batch engine returns: :class:`BatchClassification`, the classification of N poses as columns.

Joint values in radians; distances in radians (joint-space Euclidean norm).
"""

from __future__ import annotations

import math
from collections.abc import Iterator, Sequence
from dataclasses import dataclass, field
from functools import cached_property

import numpy as np

from yumi_pin.arms import Arm
from yumi_pin.errors import InputError
from yumi_pin.immutable import read_only

__all__ = ["BatchClassification", "circuit_slots", "joint_mask"]


def circuit_slots(nq: int) -> int:
    """The most circuits a pose of an ``nq``-joint arm can have: circuits form an antichain of subsets,
    so at most ``C(nq, nq // 2)`` (Sperner's theorem; YuMi: 35). The width of the packed form."""
    return math.comb(nq, nq // 2)


def joint_mask(joints: Sequence[int]) -> int:
    """A circuit as a bit mask: bit j-1 for joint j (the packed form of ``circuits``)."""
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

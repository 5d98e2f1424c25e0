"""The atlas of an arm's singular set: where random poses land when projected onto it (the seed's
Sections 3 and 6, counted rather than listed).

From N random starts, each start is projected onto the singular set (the nearest pose of rank 5 or
less, :func:`yumi_pin.singularities.nearest_singular`, run for all starts at once by the batch
engine), and each landing is classified (:func:`yumi_pin.batch.classify_batch`). The atlas counts
how often each of the arm's cases holds at a landing, how often a landing is singular but in none
of them (``unlisted``: grouped into families by their circuits), the ranks and lost DOFs seen, and
keeps one example pose per case and per family. Joint values in radians; a fixed seed gives the
same atlas with any number of workers or on Dask.

A landing is where the nearest singular pose of a start lies, so the fractions are those of the
singular set's strata weighted by how much of joint space lies nearest to each: a measure of how
often a random motion meets each kind of singularity first, not a volume of the singular set.
"""

from __future__ import annotations

import math
import time
from collections import Counter
from collections.abc import Callable
from concurrent.futures import ProcessPoolExecutor
from dataclasses import dataclass, field

import numpy as np

from yumi_pin.arms import Arm, resolve
from yumi_pin.batch import BatchClassification, classify_batch
from yumi_pin.errors import InputError
from yumi_pin.immutable import read_only
from yumi_pin.singularities.nearest import nearest_singular_rows

__all__ = ["Atlas", "CaseCount", "Family", "atlas", "landings", "starts"]

#: Starts projected per job (the vectorised projection's stack; also a Dask block).
LANDING_CHUNK = 64


@dataclass(frozen=True)
class CaseCount:
    """One case of the arm's catalogue in an atlas: ``count`` landings where it holds, ``fraction``
    of the singular landings, and an ``example`` landing (rad; None when never seen)."""

    name: str
    count: int
    fraction: float
    example: np.ndarray | None

    def __post_init__(self) -> None:
        object.__setattr__(self, "example", read_only(self.example))

    def to_dict(self) -> dict:
        return {
            "count": self.count,
            "fraction": self.fraction,
            "example_deg": None if self.example is None else np.degrees(self.example).tolist(),
        }


@dataclass(frozen=True)
class Family:
    """Singular landings in none of the arm's cases with the same ``circuits`` (1-based joints) and
    rank: ``count``, ``fraction`` of the singular landings, and an ``example`` landing (rad)."""

    circuits: tuple[tuple[int, ...], ...]
    rank: int
    count: int
    fraction: float
    example: np.ndarray

    def __post_init__(self) -> None:
        object.__setattr__(self, "example", read_only(self.example))

    def to_dict(self) -> dict:
        return {
            "circuits": [list(c) for c in self.circuits],
            "rank": self.rank,
            "count": self.count,
            "fraction": self.fraction,
            "example_deg": np.degrees(self.example).tolist(),
        }


@dataclass(frozen=True, eq=False)
class Atlas:
    """What :func:`atlas` found. Fractions are of the singular landings.

    - ``arm``; ``samples``, ``seed``, ``within_limits``: how it was drawn;
    - ``starts`` (N, n), ``landings`` (N, n; NaN rows where the projection failed), rad;
    - ``landed``: projections that converged (and, with ``within_limits``, landed within limits);
      ``solves`` (N,): 1 where the projection onto the singular set converged, 2 where it failed
      and the projection onto the rank-4 set landed instead (:func:`landings`), 0 where neither;
    - ``result``: the :class:`yumi_pin.batch.BatchClassification` of the landings kept;
    - ``singular``: landings classified singular; ``cases``: one :class:`CaseCount` per case of the
      arm's catalogue (empty without one); ``unlisted``: singular landings in none of them (for an
      arm without a catalogue: every singular landing), ``families``: those grouped by circuits;
    - ``ranks``: landings per rank; ``lowest_rank``; ``wall_time`` (s).
    """

    arm: Arm
    samples: int
    seed: int
    within_limits: bool
    starts: np.ndarray
    landings: np.ndarray
    result: BatchClassification
    cases: tuple[CaseCount, ...]
    families: tuple[Family, ...]
    ranks: dict[int, int]
    wall_time: float
    kept: np.ndarray = field(repr=False)
    solves: np.ndarray = field(repr=False)

    def __post_init__(self) -> None:
        for name in ("starts", "landings"):
            object.__setattr__(self, name, read_only(getattr(self, name)))
        object.__setattr__(self, "kept", read_only(np.asarray(self.kept, dtype=bool), copy=False))
        object.__setattr__(self, "solves", read_only(np.asarray(self.solves, dtype=int), copy=False))

    @property
    def landed(self) -> int:
        return int(self.kept.sum())

    @property
    def singular(self) -> int:
        return int(self.result.singular.sum())

    @property
    def unlisted(self) -> int:
        return sum(f.count for f in self.families)

    @property
    def unlisted_fraction(self) -> float:
        return self.unlisted / self.singular if self.singular else 0.0

    @property
    def lowest_rank(self) -> int | None:
        return min(self.ranks) if self.ranks else None

    def to_dict(self) -> dict:
        """JSON-ready (poses in degrees)."""
        return {
            "arm": self.arm.name,
            "title": self.arm.title,
            "samples": self.samples,
            "seed": self.seed,
            "within_limits": self.within_limits,
            "landed": self.landed,
            "landed_on_rank_4_set": int(np.sum(self.kept & (self.solves == 2))),
            "singular": self.singular,
            "cases": {c.name: c.to_dict() for c in self.cases},
            "unlisted": self.unlisted,
            "unlisted_fraction": self.unlisted_fraction,
            "unlisted_families": [f.to_dict() for f in self.families],
            "ranks": {str(r): n for r, n in sorted(self.ranks.items())},
            "lost_dof": {str(6 - r): n for r, n in sorted(self.ranks.items())},
            "lowest_rank": self.lowest_rank,
            "wall_time_s": self.wall_time,
        }


def starts(arm: Arm | str | None = None, samples: int = 300, seed: int = 0, within_limits: bool = False):
    """The atlas's random starts (rad), (samples, n): uniform within the joint limits with
    ``within_limits``, else uniform in [-pi, pi) per joint; ``numpy.random.default_rng(seed)``."""
    arm = resolve(arm)
    if isinstance(samples, bool) or not isinstance(samples, int | np.integer) or samples < 1:
        raise InputError(f"samples must be a whole number >= 1, got {samples!r}")
    if isinstance(seed, bool) or not isinstance(seed, int | np.integer) or seed < 0:
        raise InputError(f"seed must be a whole number >= 0, got {seed!r}")
    rng = np.random.default_rng(int(seed))
    if within_limits:
        return rng.uniform(arm.lower, arm.upper, size=(int(samples), arm.nq))
    return rng.uniform(-math.pi, math.pi, size=(int(samples), arm.nq))


def _land(job: tuple[np.ndarray, Arm]) -> np.ndarray:
    q, arm = job
    first = nearest_singular_rows(q, arm=arm)
    x, ok = np.array(first.q), first.converged
    how = np.where(ok, 1.0, 0.0)
    redo = np.flatnonzero(~ok)
    if redo.size:  # the rank-5 solve fails where strata meet: project onto the rank-4 set instead
        second = nearest_singular_rows(q[redo], 2, arm=arm)
        x2, ok2 = second.q, second.converged
        x[redo[ok2]], how[redo[ok2]] = x2[ok2], 2.0
    x = np.remainder(x + math.pi, 2 * math.pi) - math.pi  # the same pose, each joint in [-pi, pi)
    x[how == 0] = np.nan
    return np.column_stack([x, how])


def landings(
    q: np.ndarray,
    arm: Arm | str | None = None,
    *,
    workers: int = 1,
    dask: bool = False,
    solves: bool = False,
) -> np.ndarray | tuple[np.ndarray, np.ndarray]:
    """The nearest singular pose (rad) of every row of ``q`` (N, n), each joint wrapped to [-pi, pi).

    Where the projection onto the singular set (rank 5 or less) does not converge, as where its
    strata meet, the row is projected onto the set of rank 4 or less instead: a singular pose near
    the start, not always the nearest. NaN rows where that fails too. Computed in this process, in
    ``workers`` processes, or (``dask``) as blocks on the current Dask scheduler (a
    ``distributed.Client``'s workers when one is connected). With ``solves``, also which solve
    landed each row (N,): 1 (rank 5 or less), 2 (rank 4 or less) or 0 (none).
    """
    arm = resolve(arm)
    q = np.asarray(q, dtype=float)
    jobs = [(q[i : i + LANDING_CHUNK], arm) for i in range(0, len(q), LANDING_CHUNK)]
    if not jobs:
        out = np.zeros((0, arm.nq + 1))
    elif dask:
        import dask
        import dask.array as da

        width = arm.nq + 1
        blocks = [
            da.from_delayed(dask.delayed(_land)(j), shape=(len(j[0]), width), dtype=float) for j in jobs
        ]
        out = da.concatenate(blocks).compute()
    elif workers > 1 and len(jobs) > 1:
        with ProcessPoolExecutor(workers) as pool:
            out = np.concatenate(list(pool.map(_land, jobs)))
    else:
        out = np.concatenate([_land(job) for job in jobs])
    x, how = out[:, : arm.nq], out[:, arm.nq].astype(int)
    return (x, how) if solves else x


def atlas(
    arm: Arm | str | None = None,
    *,
    samples: int = 300,
    seed: int = 0,
    within_limits: bool = False,
    workers: int = 1,
    dask: bool = False,
    tol: float | None = None,
    progress: Callable[[int], None] | None = None,
) -> Atlas:
    """The atlas of the arm's singular set from ``samples`` random starts (see the module docstring).

    Args:
        arm: the arm (default YuMi; ``"iiwa"``; any :class:`yumi_pin.Arm`, e.g. from a URDF).
        samples, seed: how many starts, and the seed of their generator (:func:`starts`).
        within_limits: starts within the joint limits, and only landings within them are kept.
        workers: processes (the projections and the classification); ``dask``: run both on the
            current Dask scheduler instead.
        tol: the classification tolerance (rad; default 0.3 deg), as for ``classify``.
        progress: called with the number of landings classified, as they finish.

    Returns:
        An :class:`Atlas`; the same for the same arguments, whatever ``workers`` and ``dask``.
    """
    arm = resolve(arm)
    if isinstance(workers, bool) or not isinstance(workers, int) or workers < 1:
        raise InputError(f"workers must be a whole number >= 1, got {workers!r}")
    began = time.perf_counter()
    q0 = starts(arm, samples, seed, within_limits)
    x, how = landings(q0, arm, workers=workers, dask=dask, solves=True)
    kept = how > 0
    if within_limits:
        kept &= np.all((x >= arm.lower) & (x <= arm.upper), axis=1)
    rows = x[kept]
    if dask:
        import dask.array as da

        result = classify_batch(da.from_array(rows, chunks=(LANDING_CHUNK, arm.nq)), tol=tol, arm=arm)
    else:
        result = classify_batch(rows, tol=tol, arm=arm, workers=workers, progress=progress)
    wall = time.perf_counter() - began
    return _summary(arm, samples, seed, within_limits, q0, x, how, kept, result, wall)


def _summary(arm, samples, seed, within_limits, q0, x, how, kept, result, wall) -> Atlas:
    singular = np.flatnonzero(result.singular)
    total = max(len(singular), 1)
    cases = []
    for bit, name in enumerate(result.case_names):
        hits = [i for i in singular if int(result.cases[i]) >> bit & 1]
        example = result.nearest[hits[0]] if hits else None
        cases.append(CaseCount(name, len(hits), len(hits) / total, example))
    groups: dict[tuple, list[int]] = {}
    for i in singular:
        if result.has_catalogue and result.listed[i]:
            continue
        key = (result.circuit_sets(i), int(result.rank[i]))
        groups.setdefault(key, []).append(int(i))
    families = sorted(
        (Family(c, r, len(ix), len(ix) / total, result.nearest[ix[0]]) for (c, r), ix in groups.items()),
        key=lambda f: (-f.count, f.rank, f.circuits),
    )
    ranks = dict(sorted(Counter(int(result.rank[i]) for i in singular).items()))
    return Atlas(
        arm,
        samples,
        seed,
        within_limits,
        q0,
        x,
        result,
        tuple(cases),
        tuple(families),
        ranks,
        wall,
        kept,
        how,
    )

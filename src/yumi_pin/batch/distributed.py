"""The batch engine on a Dask array: blocks of poses classified where the array's blocks live.

:func:`classify_dask` maps :func:`yumi_pin.batch.classify_batch` over the row blocks of an (N, n)
Dask array (``dask.array.map_blocks``); each worker unpickles the arm (its fields only) and builds
its own Pinocchio model and data, so nothing is shared between workers. With a
``distributed.Client`` connected, the blocks run on its workers: processes on this machine
(``LocalCluster``) or machines of a cluster (``docs/batch.md``). Needs the ``dask`` extra
(``dask[array]`` and ``distributed``).
"""

from __future__ import annotations

import numpy as np

from yumi_pin.arms import Arm, resolve
from yumi_pin.batch.classification import BatchClassification, circuit_slots, classify_batch
from yumi_pin.errors import InputError
from yumi_pin.validation import tolerance

__all__ = ["classify_blocks", "classify_dask"]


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

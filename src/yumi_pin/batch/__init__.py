"""The batch engine: many poses at once (the seed's analysis at millions of poses a second).

- :func:`screen`: which poses could be singular within a tolerance, never missing one that
  :func:`yumi_pin.classify` calls singular (the bound: :mod:`yumi_pin.singularities.bounds`); compiled
  with numba when installed (the ``fast`` extra), numpy otherwise, the same decisions;
- :func:`clearance`: a certified lower bound of the distance to any singular pose, per pose;
- :func:`classify_batch`: column arrays (:class:`BatchClassification`) equal to ``classify`` pose
  by pose, the full analysis only where screening flags a pose;
- :func:`check_path`: a joint trajectory checked sample by sample, with its segments near a
  singular pose, its configuration changes and arm-angle jumps (:class:`PathReport`);
- :func:`yumi_pin.batch.classification.classify_dask`: the same on a Dask array, across processes
  or machines (``classify_batch`` and ``check_path`` take one too).

Batched kinematics (``fk``, ``jacobian``, ``joint_axes``, ``arm_angle``, ``config_label`` on an
(N, n) stack) live with the per-pose functions. Joint values in radians.
"""

from __future__ import annotations

from yumi_pin.batch.classification import BatchClassification, analyse, classify_batch
from yumi_pin.batch.paths import PathReport, Segment, check_path
from yumi_pin.singularities.bounds import ScreenBound, screen_bound
from yumi_pin.singularities.engine import Verdict
from yumi_pin.singularities.screening import clearance, screen

__all__ = [
    "BatchClassification",
    "PathReport",
    "ScreenBound",
    "Segment",
    "Verdict",
    "analyse",
    "check_path",
    "classify_batch",
    "clearance",
    "screen",
    "screen_bound",
]

"""Singularities: circuits and rank of the joint screws, the arm's cases, the nearest singular pose,
lost motion (wrenches), classification (the seed's Section 3), the algorithmic singularities
(Section 4.2), and ABB's configuration labels and third boundary (Section 5)."""

from __future__ import annotations

from yumi_pin.singularities.algorithmic import (
    ALGORITHMIC_NAMES,
    ALGORITHMIC_TOL,
    AlgorithmicSingularities,
    algorithmic_singularities,
)
from yumi_pin.singularities.cases import cases_of, nearly_dependent
from yumi_pin.singularities.classification import Classification, classify
from yumi_pin.singularities.config_labels import (
    ConfigLabel,
    KinematicLimitation,
    config_label,
    jacobian_minor,
    kinematic_limitation,
)
from yumi_pin.singularities.dependencies import balanced_screws, circuits, screw_rank
from yumi_pin.singularities.lowest_rank import LowestRank, lowest_rank
from yumi_pin.singularities.nearest import nearest_singular, nearest_with_circuits
from yumi_pin.singularities.projection import Projection, project
from yumi_pin.singularities.wrench import Wrench, lost_motion

__all__ = [
    "ALGORITHMIC_NAMES",
    "ALGORITHMIC_TOL",
    "AlgorithmicSingularities",
    "Classification",
    "ConfigLabel",
    "KinematicLimitation",
    "LowestRank",
    "Projection",
    "Wrench",
    "algorithmic_singularities",
    "balanced_screws",
    "cases_of",
    "circuits",
    "classify",
    "config_label",
    "jacobian_minor",
    "kinematic_limitation",
    "lost_motion",
    "lowest_rank",
    "nearest_singular",
    "nearest_with_circuits",
    "nearly_dependent",
    "project",
    "screw_rank",
]

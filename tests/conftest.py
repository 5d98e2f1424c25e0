"""Shared fixtures: random poses, the RobotStudio figures and the facts file's IK solutions."""

from __future__ import annotations

import csv
from pathlib import Path

import numpy as np
import pytest

from yumi_pin import LOWER_LIMITS, UPPER_LIMITS

DATA = Path(__file__).parent / "data"
REPO = Path(__file__).resolve().parents[1]


@pytest.fixture
def rng() -> np.random.Generator:
    return np.random.default_rng(20261213)


@pytest.fixture
def random_poses(rng: np.random.Generator):
    """``random_poses(n)``: n poses (radians) uniform within the joint limits, or in [-pi, pi]
    for every joint with ``full_circle=True``."""

    def draw(n: int, full_circle: bool = False) -> np.ndarray:
        if full_circle:
            return rng.uniform(-np.pi, np.pi, size=(n, 7))
        return rng.uniform(LOWER_LIMITS, UPPER_LIMITS, size=(n, 7))

    return draw


@pytest.fixture(scope="session")
def robotstudio() -> list[dict[str, float]]:
    """Rows of yumi-facts.md section 4 (degrees, millimetres)."""
    with open(DATA / "robotstudio_figures.csv", encoding="utf-8") as fh:
        lines = [line for line in fh if not line.startswith("#")]
    return [{k: float(v) for k, v in row.items()} for row in csv.DictReader(lines)]


@pytest.fixture(scope="session")
def ik_solutions() -> list[tuple[np.ndarray, bool]]:
    """yumi-facts.md section 6: ten IK solutions of one pose and arm angle: (q in rad, within limits)."""
    with open(DATA / "ik_solutions.csv", encoding="utf-8") as fh:
        rows = list(csv.DictReader(line for line in fh if not line.startswith("#")))
    return [(np.radians([float(r[f"q{i}"]) for i in range(1, 8)]), r["within_limits"] == "1") for r in rows]

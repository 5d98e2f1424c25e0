"""Cost of classification against the solves and decompositions it is made of, in the same run.

Run: ``.venv/bin/python benchmarks/bench_classification.py`` (writes
``benchmarks/results/classification.json``). ``classify`` on a regular pose is one nearest-singular
solve; on a singular pose it adds a solve per candidate case, the combinations and the circuits.
"""

from __future__ import annotations

import json
import platform
from pathlib import Path

import numpy as np
import pinocchio as pin
from bench_model import best_of  # the same timing loop as the model benchmark

import yumi_pin
import yumi_pin.kinematics
import yumi_pin.seed
from yumi_pin.singularities import circuits, nearest_singular

RESULTS = Path(__file__).parent / "results" / "classification.json"


def main() -> None:
    rng = np.random.default_rng(0)
    regular = rng.uniform(yumi_pin.YUMI.lower, yumi_pin.YUMI.upper, size=(100, 7))
    examples = np.array([ex.q for ex in yumi_pin.seed.paper_examples() if ex.singular])
    nearest = np.array([yumi_pin.classify(q).nearest for q in examples])
    # 0.05-0.25 deg from the seed's rank-4 combinations (A1b with A1a, A3a, A4a), where the singular
    # set's strata meet and the nearest-pose solves are hardest
    combinations = np.radians(
        [
            (30, 0, 30, -90, 30, 0, 30),
            (30, 0, 99.09, 34.29, -80.53, 0, 30),
            (30, 0, 110.57, -107.81, 69.27, 0, 30),
        ]
    )
    directions = rng.normal(size=(30, 7))
    directions /= np.linalg.norm(directions, axis=1, keepdims=True)
    sizes = np.radians(rng.uniform(0.05, 0.25, size=(30, 1)))
    near_rank_4 = np.repeat(combinations, 10, axis=0) + sizes * directions

    def svd(q):
        return np.linalg.svd(yumi_pin.kinematics.dimensionless_jacobian(q, angular_first=True))

    cases = {
        "classify, random regular poses vs nearest_singular": (yumi_pin.classify, nearest_singular, regular),
        "classify, the seed's examples vs nearest_singular": (yumi_pin.classify, nearest_singular, examples),
        "classify, near rank-4 combinations vs nearest_singular": (
            yumi_pin.classify,
            nearest_singular,
            near_rank_4,
        ),
        "circuits at exactly singular poses vs one SVD of J": (
            lambda q: circuits(yumi_pin.kinematics.dimensionless_jacobian(q, angular_first=True)),
            svd,
            nearest,
        ),
    }
    rows = []
    for name, (ours, baseline, sample) in cases.items():
        ours_us, base_us = best_of(ours, sample, 2) * 1e6, best_of(baseline, sample, 2) * 1e6
        rows.append(
            {
                "function": name,
                "poses": len(sample),
                "us": ours_us,
                "baseline_us": base_us,
                "ratio": ours_us / base_us,
            }
        )
        ratio = ours_us / base_us
        print(f"{name:<56} {ours_us / 1000:8.2f} ms   baseline {base_us / 1000:8.2f} ms   x{ratio:6.1f}")
    RESULTS.parent.mkdir(exist_ok=True)
    meta = {"machine": platform.platform(), "python": platform.python_version(), "pinocchio": pin.__version__}
    RESULTS.write_text(json.dumps({**meta, "results": rows}, indent=2) + "\n")
    print(f"wrote {RESULTS}")


if __name__ == "__main__":
    main()

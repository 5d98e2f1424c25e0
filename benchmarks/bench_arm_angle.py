"""Cost of the arm angle, its analytic gradient and the configuration measures, against baselines.

Run: ``.venv/bin/python benchmarks/bench_arm_angle.py`` (writes ``benchmarks/results/arm_angle.json``).
Each function is timed beside a baseline in the same run: the arm angle against the forward
kinematics it needs, the analytic gradient against the central finite difference it replaces
(14 arm-angle evaluations), the measures against the Jacobian they start from.
"""

from __future__ import annotations

import json
import math
import platform
from pathlib import Path

import numpy as np
import pinocchio as pin
from bench_model import best_of  # the same timing loop as the model benchmark

import yumi_pin
import yumi_pin.redundancy

RESULTS = Path(__file__).parent / "results" / "arm_angle.json"


def finite_difference_gradient(q: np.ndarray, h: float = 1e-6) -> np.ndarray:
    out = np.empty(7)
    for i in range(7):
        step = np.zeros(7)
        step[i] = h
        out[i] = math.remainder(yumi_pin.arm_angle(q + step) - yumi_pin.arm_angle(q - step), 2 * math.pi) / (
            2 * h
        )
    return out


def main() -> None:
    rng = np.random.default_rng(0)
    poses = rng.uniform(yumi_pin.YUMI.lower, yumi_pin.YUMI.upper, size=(500, 7))
    cases = {
        "arm_angle (abb)": (yumi_pin.arm_angle, yumi_pin.fk, poses),
        "arm_angle (seed)": (lambda q: yumi_pin.arm_angle(q, "seed"), yumi_pin.fk, poses),
        "arm_angle_jacobian (analytic) vs finite differences": (
            yumi_pin.redundancy.arm_angle_jacobian,
            finite_difference_gradient,
            poses,
        ),
        "algorithmic_singularities vs jacobian": (
            yumi_pin.algorithmic_singularities,
            yumi_pin.jacobian,
            poses,
        ),
        "config_label vs jacobian": (yumi_pin.config_label, yumi_pin.jacobian, poses),
        "kinematic_limitation vs config_label": (
            yumi_pin.kinematic_limitation,
            yumi_pin.config_label,
            poses[:100],
        ),
        "move_arm_angle 10 deg vs 10 x self_motion": (
            lambda q: yumi_pin.move_arm_angle(q, math.radians(10)),
            lambda q: [yumi_pin.self_motion(q) for _ in range(10)],
            poses[:20],
        ),
    }
    rows = []
    for name, (ours, baseline, sample) in cases.items():
        if name.startswith("move_arm_angle"):  # only poses whose path is free of singularities
            sample = np.array([q for q in sample if _moves(q)])
        ours_us, base_us = best_of(ours, sample, 3) * 1e6, best_of(baseline, sample, 3) * 1e6
        ratio = ours_us / base_us
        rows.append(
            {"function": name, "poses": len(sample), "us": ours_us, "baseline_us": base_us, "ratio": ratio}
        )
        print(f"{name:<52} {ours_us:10.1f} us   baseline {base_us:10.1f} us   x{ratio:6.2f}")
    RESULTS.parent.mkdir(exist_ok=True)
    meta = {"machine": platform.platform(), "python": platform.python_version(), "pinocchio": pin.__version__}
    RESULTS.write_text(json.dumps({**meta, "results": rows}, indent=2) + "\n")
    print(f"wrote {RESULTS}")


def _moves(q: np.ndarray) -> bool:
    try:
        yumi_pin.move_arm_angle(q, math.radians(10))
    except yumi_pin.ArmAngleError:
        return False
    return True


if __name__ == "__main__":
    main()

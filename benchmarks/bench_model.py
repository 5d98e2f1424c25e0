"""Cost of yumi-pin's model functions against the raw Pinocchio calls they wrap.

Run: ``.venv/bin/python benchmarks/bench_model.py`` (writes ``benchmarks/results/model.json``).
Each yumi-pin function is timed beside its baseline in the same run, so the ratio (the cost of
input checking, frame lookup, copies and, for a q-only call, a new ``pinocchio.Data``: the
package keeps none between calls, so that any thread may call it) is meaningful on a noisy
machine; absolute times are not. The rows "your own Data" show the cost without a new Data.
"""

from __future__ import annotations

import json
import platform
import time
from pathlib import Path

import numpy as np
import pinocchio as pin

import yumi_pin
import yumi_pin.kinematics

RESULTS = Path(__file__).parent / "results" / "model.json"


def best_of(fn, poses: np.ndarray, repeat: int = 5) -> float:
    """Best mean time per call (seconds) over ``repeat`` passes through ``poses``."""
    best = float("inf")
    for _ in range(repeat):
        start = time.perf_counter()
        for q in poses:
            fn(q)
        best = min(best, (time.perf_counter() - start) / len(poses))
    return best


def main() -> None:
    rng = np.random.default_rng(0)
    poses = rng.uniform(yumi_pin.YUMI.lower, yumi_pin.YUMI.upper, size=(2000, 7))
    model = yumi_pin.kinematics.build_model()
    data = model.createData()
    tool = model.getFrameId("tool0")

    def raw_fk(q):
        pin.framesForwardKinematics(model, data, q)
        return data.oMf[tool].homogeneous

    def raw_jacobian(q):
        return pin.computeFrameJacobian(model, data, q, tool, pin.ReferenceFrame.WORLD)

    shared = yumi_pin.kinematics.arm_model(yumi_pin.YUMI)
    own = pin.Data(shared)

    cases = {
        "fk": (yumi_pin.fk, raw_fk),
        "fk, your own Data (State(q, data=own).fk)": (lambda q: yumi_pin.State(q, data=own).fk, raw_fk),
        "a new pinocchio.Data (what a q-only call adds)": (lambda q: pin.Data(shared), raw_fk),
        "jacobian": (yumi_pin.jacobian, raw_jacobian),
        "jacobian, your own Data": (lambda q: yumi_pin.State(q, data=own).jacobian(), raw_jacobian),
        "dh_frames (numpy, no Pinocchio)": (yumi_pin.YUMI.dh_frames, raw_fk),
        "seed_screws (closed form)": (yumi_pin.kinematics.seed_screws, raw_jacobian),
        "singular_value_ratio": (yumi_pin.kinematics.singular_value_ratio, raw_jacobian),
    }
    rows = []
    for name, (ours, baseline) in cases.items():
        ours_us, base_us = best_of(ours, poses) * 1e6, best_of(baseline, poses) * 1e6
        ratio = ours_us / base_us
        rows.append({"function": name, "us": ours_us, "baseline_us": base_us, "ratio": ratio})
        print(f"{name:<50} {ours_us:8.2f} us   baseline {base_us:7.2f} us   x{ratio:5.1f}")
    RESULTS.parent.mkdir(exist_ok=True)
    RESULTS.write_text(
        json.dumps(
            {
                "machine": platform.platform(),
                "python": platform.python_version(),
                "pinocchio": pin.__version__,
                "poses": len(poses),
                "results": rows,
            },
            indent=2,
        )
        + "\n"
    )
    print(f"wrote {RESULTS}")


if __name__ == "__main__":
    main()

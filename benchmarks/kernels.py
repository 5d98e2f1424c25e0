"""How far the nearest singular pose depends on the BLAS kernel: the same starts, two kernels.

Run: ``.venv/bin/python benchmarks/kernels.py [--n 150]`` (writes ``benchmarks/results/kernels.json``).
numpy's OpenBLAS picks its kernel by CPU, so another machine rounds differently;
``OPENBLAS_CORETYPE=Prescott`` forces another kernel on this one. For each built-in arm, ``--n``
starts drawn uniformly within the joint limits (seed 1) are projected onto the singular set
(:func:`yumi_pin.singularities.nearest_singular`) in two fresh processes, one per kernel, and the
landings compared: how many converge on one kernel only, and how many converge on both but land
more than 1e-9 or 1e-6 rad apart (largest joint difference), or at distances more than 1e-8 rad apart.
docs/reliability.md quotes the figures (docs/reliability_page.py reads this file).
"""

from __future__ import annotations

import argparse
import json
import os
import platform
import subprocess
import sys
import time
from pathlib import Path

import numpy as np

RESULTS = Path(__file__).parent / "results" / "kernels.json"
KERNELS = {"default": None, "Prescott": "Prescott"}


def landings(arm_name: str, n: int) -> np.ndarray:
    """Rows (q (7), converged, distance) of the projections of ``n`` starts (this process's kernel)."""
    import yumi_pin
    from yumi_pin.singularities import nearest_singular

    arm = yumi_pin.arms.resolve(arm_name)
    starts = np.random.default_rng(1).uniform(arm.lower, arm.upper, size=(n, arm.nq))
    rows = []
    for q in starts:
        p = nearest_singular(q, arm=arm)
        rows.append([*p.q, float(p.converged), p.distance])
    return np.array(rows)


def _run(kernel: str | None, arm_name: str, n: int, out: Path) -> None:
    env = {k: v for k, v in os.environ.items() if k not in ("OPENBLAS_CORETYPE", "OPENBLAS_L2_SIZE")}
    if kernel is not None:
        env["OPENBLAS_CORETYPE"] = kernel
    code = f"import sys; sys.path.insert(0, {str(Path(__file__).parent)!r}); import kernels, numpy; "
    code += f"numpy.save({str(out)!r}, kernels.landings({arm_name!r}, {n}))"
    subprocess.run([sys.executable, "-c", code], env=env, check=True)


def compare(a: np.ndarray, b: np.ndarray) -> dict:
    """The agreement of two kernels' landings (rows of :func:`landings`)."""
    nq = a.shape[1] - 2
    conv_a, conv_b = a[:, nq] == 1, b[:, nq] == 1
    both = conv_a & conv_b
    apart = np.abs(a[:, :nq] - b[:, :nq]).max(axis=1)
    return {
        "starts": len(a),
        "converged": {"default": int(conv_a.sum()), "Prescott": int(conv_b.sum())},
        "converged_on_one_kernel_only": int((conv_a != conv_b).sum()),
        "both_converged_apart_over_1e-9_rad": int((both & (apart > 1e-9)).sum()),
        "both_converged_apart_over_1e-6_rad": int((both & (apart > 1e-6)).sum()),
        "both_converged_distances_apart_over_1e-8_rad": int(
            (both & (np.abs(a[:, nq + 1] - b[:, nq + 1]) > 1e-8)).sum()
        ),
        "largest_apart_rad": float(apart[both].max()) if both.any() else None,
    }


def main(argv: list[str] | None = None) -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--n", type=int, default=150, help="starts per arm (default 150)")
    args = parser.parse_args(argv)
    import yumi_pin

    report = {
        "machine": platform.platform(),
        "python": platform.python_version(),
        "numpy": np.__version__,
        "yumi_pin": yumi_pin.__version__,
        "seed": 1,
        "arms": {},
    }
    start = time.perf_counter()
    tmp = RESULTS.parent / ".kernels"
    tmp.mkdir(parents=True, exist_ok=True)
    for arm_name in ("yumi", "iiwa"):
        got = {}
        for label, kernel in KERNELS.items():
            out = tmp / f"{arm_name}-{label}.npy"
            _run(kernel, arm_name, args.n, out)
            got[label] = np.load(out)
            out.unlink()
        report["arms"][arm_name] = compare(got["default"], got["Prescott"])
        print(arm_name, report["arms"][arm_name], flush=True)
    tmp.rmdir()
    report["wall_time_s"] = time.perf_counter() - start
    RESULTS.write_text(json.dumps(report, indent=2) + "\n", encoding="utf-8")
    print(f"wrote {RESULTS}")


if __name__ == "__main__":
    main()

"""Throughput of the batch engine, against the loop a user would write, measured in one run.

Run: ``.venv/bin/python benchmarks/bench_batch.py`` (writes ``benchmarks/results/batch.json``;
``--quick`` for a smaller run). The issue's targets, each checked in the results file:

- ``screen``: at least 10 M poses/s on two cores (issue 24; it was 3 M), reported beside the bare
  per-pose loop (Pinocchio ``computeFrameJacobian`` + ``numpy.linalg.svd``) on the same poses;
  at most 1% false positives at the default tolerance;
- ``classify_batch``: at least 2,000 poses/s on poses screening flags (the seed's examples, random
  variants of them, unlisted singular poses);
- 10 M poses screened in chunks of 250,000 with peak memory under 500 MB (a fresh process; its peak
  resident set, which includes the interpreter, numpy, numba and Pinocchio).

Also: the false-positive rate of screening on uniform random poses within the limits (flagged but
regular by ``classify``), numba against numpy (speed, and the same decisions), and ``check_path``.
"""

from __future__ import annotations

import json
import math
import platform
import subprocess
import sys
import time
from pathlib import Path

import numpy as np
import pinocchio as pin

import yumi_pin
from yumi_pin import YUMI
from yumi_pin.batch import check_path, classify_batch, screen
from yumi_pin.kinematics import arm_model
from yumi_pin.seed import UNLISTED_SINGULAR_DEG, paper_examples
from yumi_pin.singularities.kernels import have_numba

RESULTS = Path(__file__).parent / "results" / "batch.json"
QUICK = "--quick" in sys.argv
N_BARE = 5_000 if QUICK else 20_000
N_SCREEN = 1_000_000 if QUICK else 4_000_000
N_NUMPY = 200_000 if QUICK else 500_000
N_MEMORY = 1_000_000 if QUICK else 10_000_000
N_FP = 20_000 if QUICK else 100_000
N_FLAGGED_VARIANTS = 8 if QUICK else 20  # random variants per example


def bare_loop(q: np.ndarray) -> float:
    """Poses/s of the loop a user would write: a Pinocchio Jacobian and an SVD per pose."""
    model = arm_model(YUMI)
    data = model.createData()
    frame = model.getFrameId(YUMI.tool_link)
    start = time.perf_counter()
    for row in q:
        j = pin.computeFrameJacobian(model, data, row, frame, pin.LOCAL_WORLD_ALIGNED)
        np.linalg.svd(j, compute_uv=False)
    return len(q) / (time.perf_counter() - start)


def rate(fn, n: int, repeat: int = 3) -> float:
    best = math.inf
    for _ in range(repeat):
        start = time.perf_counter()
        fn()
        best = min(best, time.perf_counter() - start)
    return n / best


def flagged_mix(rng: np.random.Generator) -> np.ndarray:
    """The seed's singular examples, random variants of them (0.02-0.2 deg, random q1 and q7) and the
    unlisted singular poses: poses screening flags."""
    ex = [e.q for e in paper_examples() if e.rank < 6]
    out = list(ex) + [np.radians(v) for v in UNLISTED_SINGULAR_DEG.values()]
    for q in ex:
        for _ in range(N_FLAGGED_VARIANTS):
            d = rng.normal(size=7)
            v = q + math.radians(rng.uniform(0.02, 0.2)) * d / np.linalg.norm(d)
            v[0], v[6] = rng.uniform(YUMI.lower[0], YUMI.upper[0]), rng.uniform(YUMI.lower[6], YUMI.upper[6])
            out.append(v)
    return np.array(out)


MEMORY_SCRIPT = """
import sys, time, numpy as np
from yumi_pin import YUMI
from yumi_pin.batch import screen
def peak_mb():  # VmHWM: this process's peak resident set (ru_maxrss carries the parent's over a fork)
    line = next(x for x in open("/proc/self/status") if x.startswith("VmHWM:"))
    return int(line.split()[1]) / 1024
n, chunk = int(sys.argv[1]), 250_000
rng = np.random.default_rng(5)
screen(np.zeros((10, 7)))  # compile (or load the cache) before timing
before = peak_mb()
start, flagged = time.perf_counter(), 0
for done in range(0, n, chunk):
    flagged += int(screen(rng.uniform(YUMI.lower, YUMI.upper, (min(chunk, n - done), 7))).sum())
seconds = time.perf_counter() - start
print(seconds, flagged, peak_mb(), before)
"""


def machine() -> dict:
    """Where a benchmark ran: the platform and the versions that matter."""
    return {
        "machine": platform.platform(),
        "python": platform.python_version(),
        "pinocchio": pin.__version__,
        "yumi_pin": yumi_pin.__version__,
    }


def main() -> None:
    rng = np.random.default_rng(2026)
    out: dict = {**machine(), "numba": have_numba(), "quick": QUICK}
    q = rng.uniform(YUMI.lower, YUMI.upper, (N_SCREEN, 7))
    screen(q[:10])  # compile
    bare = bare_loop(q[:N_BARE])
    fast = rate(lambda: screen(q), N_SCREEN)
    first_only = rate(lambda: screen(q, refine=False), N_SCREEN)
    slow = rate(
        lambda: [screen(q[i : i + 10_000], engine="numpy") for i in range(0, N_NUMPY, 10_000)], N_NUMPY, 2
    )
    same = bool(np.array_equal(screen(q[:N_NUMPY]), screen(q[:N_NUMPY], engine="numpy")))
    out["screen"] = {
        "poses_per_s_numba": fast,
        "poses_per_s_numba_first_test_only": first_only,
        "poses_per_s_numpy": slow,
        "bare_loop_poses_per_s": bare,
        "ratio_to_bare_loop": fast / bare,
        "numpy_ratio_to_bare_loop": slow / bare,
        "numba_and_numpy_decide_alike": same,
        "target_poses_per_s": 10e6,
        "met": fast >= 10e6,
    }
    print(json.dumps(out["screen"], indent=1), flush=True)

    fp_q = q[:N_FP]
    flags = screen(fp_q)
    result = classify_batch(fp_q[flags])
    out["false_positives"] = {
        "poses": N_FP,
        "flagged": int(flags.sum()),
        "singular_by_classify": int(result.singular.sum()),
        "false_positive_rate": float((flags.sum() - result.singular.sum()) / N_FP),
        "target_false_positive_rate": 0.01,
        "met": float((flags.sum() - result.singular.sum()) / N_FP) <= 0.01,
        "tol_deg": 0.3,
        "by_tolerance": {},
    }
    for tol_deg in (0.05, 0.1, 1.0):
        out["false_positives"]["by_tolerance"][str(tol_deg)] = float(screen(fp_q, tol_deg=tol_deg).mean())
    print(json.dumps(out["false_positives"], indent=1), flush=True)

    mix = flagged_mix(rng)
    assert screen(mix).all()
    classify_batch(mix[:5])
    t0 = time.perf_counter()
    batch = classify_batch(mix)
    vec = len(mix) / (time.perf_counter() - t0)
    sub = mix[:: max(1, len(mix) // 40)]
    t0 = time.perf_counter()
    ref = classify_batch(sub, method="reference")
    per_pose = len(sub) / (time.perf_counter() - t0)
    sub_batch = classify_batch(sub)
    agree = bool(
        np.array_equal(ref.rank, sub_batch.rank)
        and np.array_equal(ref.singular, sub_batch.singular)
        and np.array_equal(ref.cases, sub_batch.cases)
        and np.allclose(ref.distance, sub_batch.distance, rtol=0, atol=1e-9, equal_nan=True)
    )
    out["classify_batch_flagged"] = {
        "poses": len(mix),
        "singular": int(batch.singular.sum()),
        "poses_per_s": vec,
        "reference_poses_per_s": per_pose,
        "reference_poses": len(sub),
        "speed_up": vec / per_pose,
        "equal_to_reference": agree,
        "target_poses_per_s": 2000,
        "met": vec >= 2000,
    }
    print(json.dumps(out["classify_batch_flagged"], indent=1), flush=True)

    proc = subprocess.run(
        [sys.executable, "-c", MEMORY_SCRIPT, str(N_MEMORY)], capture_output=True, text=True, check=True
    )
    seconds, n_flagged, peak_mb, imports_mb = proc.stdout.split()
    out["ten_million"] = {
        "poses": N_MEMORY,
        "seconds": float(seconds),
        "poses_per_s": N_MEMORY / float(seconds),
        "flagged": int(n_flagged),
        "chunk": 250_000,
        "peak_rss_mb": float(peak_mb),
        "rss_after_imports_mb": float(imports_mb),
        "target_mb": 500,
        "met": float(peak_mb) < 500,
    }
    print(json.dumps(out["ten_million"], indent=1), flush=True)

    x = np.array(yumi_pin.classify(paper_examples()[4].q).nearest)
    step = np.radians([5, 10, -8, 6, -5, 7, 3])
    path = (x + step) - 2 * step * np.linspace(0, 1, 1001)[:, None]
    t0 = time.perf_counter()
    report = check_path(path)
    out["check_path"] = {
        "samples": len(path),
        "seconds": time.perf_counter() - t0,
        "samples_per_s": len(path) / (time.perf_counter() - t0),
        "flagged": int(report.classification.flagged.sum()),
        "meets_singularity": report.meets_singularity,
    }
    print(json.dumps(out["check_path"], indent=1), flush=True)
    RESULTS.parent.mkdir(exist_ok=True)
    RESULTS.write_text(json.dumps(out, indent=2) + "\n")
    print(f"wrote {RESULTS}")


if __name__ == "__main__":
    main()

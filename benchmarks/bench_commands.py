"""The commands users run, timed as they run them: a fresh process, cold (numba compiles) and warm.

Run: ``.venv/bin/python benchmarks/bench_commands.py`` (writes ``benchmarks/results/commands.json``;
``--quick`` for a smaller run). Measured in one run, against the bare per-pose loop a user would
write (Pinocchio ``computeFrameJacobian`` + ``numpy.linalg.svd``), on this machine:

- ``yumi-pin classify --file`` of 100,000 uniform poses within the limits (``.npy``, CSV out), in
  a fresh process: cold (an empty numba cache: the first process ever) and warm (the cache the
  cold run left); the issue's target is at least 0.5x the bare loop's poses/s, warm;
- ``yumi-pin classify`` of one pose and ``yumi-pin check-path`` of 200 samples (both engines), fresh;
- in-process: ``screen``'s rate on 10 M poses (target 10 M/s on two cores) and its false-positive
  rate on uniform poses (target at most 1%), and ``classify_batch`` on poses screening flags
  (target 2,000/s);
- whether a second process loads the compiled kernel from the disk cache (no compile).
"""

from __future__ import annotations

import json
import os
import subprocess
import sys
import tempfile
import time
from pathlib import Path

import numpy as np

import yumi_pin
import yumi_pin.seed
from yumi_pin import YUMI
from yumi_pin.batch import classify_batch, screen

sys.path.insert(0, str(Path(__file__).parent))
from bench_batch import bare_loop, flagged_mix, machine

RESULTS = Path(__file__).parent / "results" / "commands.json"
QUICK = "--quick" in sys.argv
N_FILE = 20_000 if QUICK else 100_000
N_SCREEN = 2_000_000 if QUICK else 10_000_000
N_BARE = 5_000 if QUICK else 20_000


def command(argv: list[str], cache: str) -> tuple[float, str]:
    """``python -m yumi_pin ARGV`` in a fresh process with numba's cache at ``cache``: (seconds, stderr)."""
    env = dict(os.environ, NUMBA_CACHE_DIR=cache, NUMBA_DEBUG_CACHE="1")
    start = time.perf_counter()
    done = subprocess.run(
        [sys.executable, "-m", "yumi_pin", *argv], env=env, capture_output=True, text=True, check=False
    )
    seconds = time.perf_counter() - start
    if done.returncode not in (0, 1):
        raise SystemExit(f"{argv}: exit {done.returncode}\n{done.stderr[-2000:]}")
    return seconds, done.stdout


def main() -> None:
    rng = np.random.default_rng(2026)
    out: dict = {**machine(), "cores": os.cpu_count(), "quick": QUICK}
    q = rng.uniform(YUMI.lower, YUMI.upper, (N_FILE, 7))
    bare = bare_loop(q[:N_BARE])
    out["bare_loop_poses_per_s"] = bare
    with tempfile.TemporaryDirectory() as tmp:
        poses, csv = Path(tmp) / "q.npy", Path(tmp) / "c.csv"
        np.save(poses, q)
        cache = str(Path(tmp) / "numba-cache")
        argv = ["classify", "--file", str(poses), "--rad", "--format", "csv", "--output", str(csv), "--quiet"]
        cold, _ = command(argv, cache)
        warm, warm_log = command(argv, cache)
        rows = sum(1 for _ in csv.open()) - 1
        out["classify_file"] = {
            "poses": N_FILE,
            "rows_written": rows,
            "cold_s": cold,
            "warm_s": warm,
            "cold_poses_per_s": N_FILE / cold,
            "warm_poses_per_s": N_FILE / warm,
            "warm_ratio_to_bare_loop": N_FILE / warm / bare,
            "cold_ratio_to_bare_loop": N_FILE / cold / bare,
            "second_process_loads_the_cache": "data loaded" in warm_log and "data saved" not in warm_log,
            "target_ratio": 0.5,
            "met": N_FILE / warm / bare >= 0.5,
        }
        print(json.dumps(out["classify_file"], indent=1), flush=True)
        one = ["classify", "30", "30", "30", "-12", "36", "0", "30"]
        out["classify_one_pose_s"] = {"warm": command(one, cache)[0]}
        x = np.degrees(np.array(yumi_pin.classify(yumi_pin.seed.paper_example("A2b").q).nearest))
        path = Path(tmp) / "path.csv"
        s = np.linspace(0, 1, 200)[:, None]
        samples = x + np.array([5, 10, -8, 6, -5, 7, 3]) * (1 - 2 * s)
        path.write_text(
            "q1,q2,q3,q4,q5,q6,q7\n" + "\n".join(",".join(f"{v:.6f}" for v in r) for r in samples)
        )
        out["check_path_200_s"] = {
            "auto": command(["check-path", str(path), "--quiet"], cache)[0],
            "numpy": command(["check-path", str(path), "--quiet", "--engine", "numpy"], cache)[0],
        }
        print(json.dumps({k: out[k] for k in ("classify_one_pose_s", "check_path_200_s")}), flush=True)

    big = rng.uniform(YUMI.lower, YUMI.upper, (N_SCREEN, 7))
    screen(big[:100_000])  # load the kernel
    start = time.perf_counter()
    flags = screen(big)
    rate = N_SCREEN / (time.perf_counter() - start)
    start = time.perf_counter()
    screen(big, refine=False)
    first_only = N_SCREEN / (time.perf_counter() - start)
    flagged = classify_batch(big[:100_000][flags[:100_000]])
    fp = float((flags[:100_000].sum() - flagged.singular.sum()) / 100_000)
    out["screen"] = {
        "poses": N_SCREEN,
        "poses_per_s": rate,
        "poses_per_s_first_test_only": first_only,
        "target_poses_per_s": 10e6,
        "met_rate": rate >= 10e6,
        "flagged_fraction": float(flags.mean()),
        "false_positive_rate": fp,
        "target_false_positive_rate": 0.01,
        "met_false_positives": fp <= 0.01,
    }
    print(json.dumps(out["screen"], indent=1), flush=True)
    mix = flagged_mix(rng)
    classify_batch(mix[:5])
    start = time.perf_counter()
    classify_batch(mix)
    per_s = len(mix) / (time.perf_counter() - start)
    out["flagged"] = {
        "poses": len(mix),
        "poses_per_s": per_s,
        "target_poses_per_s": 2000,
        "met": per_s >= 2000,
    }
    print(json.dumps(out["flagged"], indent=1), flush=True)
    RESULTS.parent.mkdir(exist_ok=True)
    RESULTS.write_text(json.dumps(out, indent=1) + "\n", encoding="utf-8")
    print(f"wrote {RESULTS}")


if __name__ == "__main__":
    main()

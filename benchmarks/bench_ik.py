"""Cost of inverse kinematics by pose and arm angle, against Pinocchio's damped least squares.

Run: ``.venv/bin/python benchmarks/bench_ik.py`` (writes ``benchmarks/results/ik.json``).
The same poses (tool0 of q drawn uniformly within the joint limits, fixed seed) go through
``ik`` (every solution within the limits; one configuration; every solution without limits) and
through the CLIK loop of Pinocchio's "inverse-kinematics" example (one solution per random start,
no arm-angle control, iterated to the exactness ``ik`` promises). Each ``ik`` time is the best of
``REPEAT`` calls on its pose; each CLIK run is timed once (its start is random, the same for both
dampings). The variants are interleaved pose by pose, so a change of machine load hits them alike.
The published figures are for context only: they were not measured here.
"""

from __future__ import annotations

import hashlib
import json
import math
import platform
import time
from collections import Counter
from pathlib import Path

import numpy as np
import pinocchio as pin

import yumi_pin
from yumi_pin.kinematics import arm_model

RESULTS = Path(__file__).parent / "results" / "ik.json"
N_POSES, N_MAP, REPEAT = 200, 5, 3
SAME_Q = 1e-6  # rad, joint by joint modulo 2 pi: "the generating q is among the solutions"
EXACT = 1e-10  # |log6 error| at which CLIK stops: the exactness ik promises (IK_EXACT_TOL)
DT, IT_MAX, DAMPS = 0.1, 1000, (1e-12, 1e-6)  # DAMPS: the example's, and a safer one
PUBLISHED = {
    "elias_wen_matlab_yumi_ik": "published, not measured here: Elias & Wen's MATLAB yumi-ik, a 1000 x 1000 "
    "grid search followed by Nelder-Mead, ~1e-3 mm accuracy",
    "ik_geo_yumi_q3_fixed": "published, not measured here: IK-Geo's compiled YuMi solver with q3 fixed, "
    "~6.6 ms per pose",
}


def stats_ms(seconds: list[float]) -> dict:
    ms = np.array(seconds) * 1e3
    if not len(ms):
        return {"median_ms": None, "p90_ms": None, "mean_ms": None}
    return {
        "median_ms": float(np.median(ms)),
        "p90_ms": float(np.percentile(ms, 90)),
        "mean_ms": float(ms.mean()),
    }


def same_q(a: np.ndarray, b: np.ndarray) -> bool:
    return bool(np.all(np.abs(np.remainder(a - b + math.pi, 2 * math.pi) - math.pi) < SAME_Q))


def timed(fn, repeat: int = REPEAT):
    best, out = float("inf"), None
    for _ in range(repeat):
        start = time.perf_counter()
        out = fn()
        best = min(best, time.perf_counter() - start)
    return best, out


IK_VARIANTS = {  # name: (ik keyword arguments, keep only the generating q's configuration)
    "ik(pose, psi): all solutions within limits": ({}, False),
    "ik(pose, psi, config=config_label(q)): one configuration": ({}, True),
    "ik(pose, psi, within_limits=False): all solutions": ({"within_limits": False}, False),
}


def bench_ik(qs: np.ndarray, poses: list, psis: list) -> list[dict]:
    """The variants interleaved pose by pose, so that a change of machine load hits them alike."""
    times, counts, misses = ({name: [] for name in IK_VARIANTS} for _ in range(3))
    for q, pose, psi in zip(qs, poses, psis, strict=True):
        for name, (kwargs, one_config) in IK_VARIANTS.items():
            extra = {**kwargs, "config": yumi_pin.config_label(q)} if one_config else kwargs
            seconds, sols = timed(lambda pose=pose, psi=psi, extra=extra: yumi_pin.ik(pose, psi, **extra))
            times[name].append(seconds)
            counts[name].append(len(sols))
            if not any(same_q(s.q, q) for s in sols):
                misses[name].append({"q_deg": np.degrees(q).round(6).tolist(), "solutions": len(sols)})
    rows = []
    for name in IK_VARIANTS:
        hist = Counter(counts[name])
        rows.append(
            {
                "function": name,
                "poses": len(qs),
                **stats_ms(times[name]),
                "mean_solutions": float(np.mean(counts[name])),
                "solution_count_histogram": {str(k): hist[k] for k in sorted(hist)},
                "generating_q_found": 1.0 - len(misses[name]) / len(qs),
                "misses": misses[name],
            }
        )
    return rows


def clik(model, data, tool: int, target: pin.SE3, q: np.ndarray, damp: float) -> tuple[bool, int, np.ndarray]:
    """The CLIK loop of Pinocchio's inverse-kinematics example, on the tool0 frame."""
    for i in range(IT_MAX + 1):
        pin.framesForwardKinematics(model, data, q)
        iMd = data.oMf[tool].actInv(target)
        err = pin.log6(iMd).vector
        if np.linalg.norm(err) < EXACT:
            return True, i, q
        if i == IT_MAX:
            break
        J = pin.computeFrameJacobian(model, data, q, tool, pin.ReferenceFrame.LOCAL)
        J = -pin.Jlog6(iMd.inverse()) @ J
        v = -J.T @ np.linalg.solve(J @ J.T + damp * np.eye(6), err)
        q = pin.integrate(model, q, v * DT)
    return False, IT_MAX, q


def bench_clik(poses: list, starts: np.ndarray) -> list[dict]:
    """Both dampings from the same random start per pose, interleaved."""
    model = arm_model(yumi_pin.YUMI)  # shared and read only: Data of our own
    data = model.createData()
    tool = model.getFrameId(yumi_pin.YUMI.tool_link)
    runs: dict[float, list] = {damp: [] for damp in DAMPS}  # (seconds, success, iterations, within)
    for pose, start_q in zip(poses, starts, strict=True):
        target = pin.SE3(pose[:3, :3].copy(), pose[:3, 3].copy())
        for damp in DAMPS:
            start = time.perf_counter()
            ok, n, q = clik(model, data, tool, target, start_q.copy(), damp)
            seconds = time.perf_counter() - start
            wrapped = np.remainder(q + math.pi, 2 * math.pi) - math.pi  # a representative within limits?
            runs[damp].append((seconds, ok, n, ok and yumi_pin.within_limits(wrapped)))
    rows = []
    for damp, rs in runs.items():
        ok_t = [r[0] for r in rs if r[1]]
        iters = [r[2] for r in rs if r[1]]
        ok_stats, all_stats = stats_ms(ok_t), stats_ms([r[0] for r in rs])
        rows.append(
            {
                "function": f"pinocchio CLIK (damped least squares), damp={damp:g}",
                "poses": len(poses),
                "dt": DT,
                "damp": damp,
                "stop": f"|log6 error| < {EXACT:g} or {IT_MAX} iterations",
                "success_rate": len(ok_t) / len(rs),
                "success_within_limits_rate": sum(r[3] for r in rs) / len(rs),
                "median_ms_successes": ok_stats["median_ms"],
                "p90_ms_successes": ok_stats["p90_ms"],
                "median_ms_all": all_stats["median_ms"],
                "mean_ms_all": all_stats["mean_ms"],
                "median_iterations_successes": float(np.median(iters)) if iters else None,
                "us_per_iteration": 1e6 * sum(r[0] for r in rs) / max(1, sum(r[2] for r in rs)),
            }
        )
    return rows


def bench_near(n: int) -> dict:
    """Completeness near the coincident-axis lines: one of q2, q4 + 90 deg, q6 within 3 deg of 0."""
    rng = np.random.default_rng(2)
    times, misses = [], []
    for _ in range(n):
        q = rng.uniform(yumi_pin.YUMI.lower, yumi_pin.YUMI.upper)
        j = int(rng.choice([1, 3, 5]))
        q[j] = (-math.pi / 2 if j == 3 else 0.0) + math.radians(rng.uniform(-3.0, 3.0))
        pose, psi = yumi_pin.fk(q), yumi_pin.arm_angle(q)
        seconds, sols = timed(lambda pose=pose, psi=psi: yumi_pin.ik(pose, psi), 1)
        times.append(seconds)
        if not any(same_q(s.q, q) for s in sols):
            misses.append({"q_deg": np.degrees(q).round(6).tolist(), "solutions": len(sols)})
    return {
        "function": "ik near singular: one of q2, q4 + 90 deg, q6 within 3 deg of 0",
        "poses": n,
        **stats_ms(times),
        "generating_q_found": 1.0 - len(misses) / n,
        "misses": misses,
    }


def bench_map(poses: list) -> dict:
    times = [
        timed(lambda pose=pose: yumi_pin.arm_angle_map(pose, singular_distance=False), 1)[0] for pose in poses
    ]
    return {
        "function": "arm_angle_map(pose, singular_distance=False)",
        "poses": len(poses),
        **stats_ms(times),
    }


def solver_digest() -> str:
    """sha256 of the solver's sources (yumi_pin/inverse/*.py), to tie the numbers to the code."""
    digest = hashlib.sha256()
    for path in sorted(Path(yumi_pin.inverse.__file__).parent.glob("*.py")):
        digest.update(path.name.encode() + path.read_bytes())
    return digest.hexdigest()[:16]


def main() -> None:
    digest = solver_digest()  # now, close to the import: the solver may be edited while this runs
    rng = np.random.default_rng(0)
    qs = rng.uniform(yumi_pin.YUMI.lower, yumi_pin.YUMI.upper, size=(N_POSES, 7))
    poses = [yumi_pin.fk(q) for q in qs]
    psis = [yumi_pin.arm_angle(q) for q in qs]
    yumi_pin.ik(poses[0], psis[0])  # first use builds the shared model
    rows = bench_ik(qs, poses, psis)
    starts = np.random.default_rng(1).uniform(yumi_pin.YUMI.lower, yumi_pin.YUMI.upper, size=(N_POSES, 7))
    rows += bench_clik(poses, starts)
    rows.append(bench_map(poses[:N_MAP]))
    rows.append(bench_near(N_POSES))
    targets = {
        "all solutions median < 10 ms": rows[0]["median_ms"] < 10.0,
        "one configuration median < 3 ms": rows[1]["median_ms"] < 3.0,
    }
    for row in rows[:3]:
        print(
            f"{row['function']:<60} median {row['median_ms']:7.2f} ms  p90 {row['p90_ms']:7.2f}  "
            f"mean {row['mean_ms']:7.2f}  solutions {row['mean_solutions']:.2f}  "
            f"q found {100 * row['generating_q_found']:.1f} %"
        )
        for miss in row["misses"]:
            print(f"    MISSED q (deg) = {miss['q_deg']}  ({miss['solutions']} solutions)")
    print(f"    solution counts without limits: {rows[2]['solution_count_histogram']}")
    for row in rows[3:5]:
        print(
            f"{row['function']:<60} success {100 * row['success_rate']:5.1f} %  "
            f"(within limits {100 * row['success_within_limits_rate']:5.1f} %)  "
            f"median {row['median_ms_successes']:7.2f} ms (all {row['median_ms_all']:7.2f})  "
            f"iterations {row['median_iterations_successes']}  ({row['us_per_iteration']:.0f} us each)"
        )
    print(f"{rows[5]['function']:<60} median {rows[5]['median_ms']:7.1f} ms over {N_MAP} poses")
    near = rows[6]
    print(
        f"{near['function']:<60} median {near['median_ms']:7.2f} ms  "
        f"q found {100 * near['generating_q_found']:.1f} %"
    )
    for miss in near["misses"]:
        print(f"    MISSED q (deg) = {miss['q_deg']}  ({miss['solutions']} solutions)")
    for target, met in targets.items():
        print(f"target {target}: {'met' if met else 'NOT met'}")
    RESULTS.parent.mkdir(exist_ok=True)
    meta = {"machine": platform.platform(), "python": platform.python_version(), "pinocchio": pin.__version__}
    meta["solver_sha256"] = digest
    out = {**meta, "seed": 0, "repeat": REPEAT, "targets": targets, "published": PUBLISHED, "results": rows}
    RESULTS.write_text(json.dumps(out, indent=2) + "\n")
    print(f"wrote {RESULTS}")


if __name__ == "__main__":
    main()

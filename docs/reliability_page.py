"""Generate docs/reliability.md's figures: the last long fuzz run (``benchmarks/results/fuzz.json``,
written by ``benchmarks/fuzz.py``) and what the CI suite generates (from the suite's own budget),
plus the bounds the code states (from ``yumi_pin.tolerances`` and ``yumi_pin.validation``).

Run ``.venv/bin/python docs/reliability_page.py`` to rewrite the blocks between the
``<!-- generated: NAME -->`` markers; ``--check`` only compares (a test runs that).
"""

from __future__ import annotations

import json
import math
import sys
from pathlib import Path

sys.path.insert(0, str(Path(__file__).resolve().parent))
import pages  # docs/pages.py, beside this script

from yumi_pin import tolerances, validation
from yumi_pin.cli.viz import MAX_TIMEOUT
from yumi_pin.files import NAME_MAX, PATH_MAX
from yumi_pin.inverse.avoidance import MAX_CLEARANCE
from yumi_pin.kinematics.state import LENGTH_FLOOR
from yumi_pin.singularities.projection import MAX_ITER_CAP

HERE = Path(__file__).resolve().parent
PAGE = HERE / "reliability.md"
RESULTS = HERE.parent / "benchmarks" / "results" / "fuzz.json"
KERNELS = HERE.parent / "benchmarks" / "results" / "kernels.json"
TESTS = HERE.parent / "tests"


def long_run() -> str:
    """The last long run's figures, from its results file."""
    r = json.loads(RESULTS.read_text(encoding="utf-8"))
    groups = r.get("groups", {})
    cli = sum(g.get("cases", 0) for k, g in groups.items() if k.startswith("cli"))
    api = sum(g.get("cases", 0) for k, g in groups.items() if k.startswith("api"))
    sys.path.insert(0, str(TESTS))
    import fuzzing  # tests/fuzzing.py: the suite's budgets
    import test_fuzz_api_all  # tests/test_fuzz_api_all.py: the functions it calls

    ci = fuzzing.ci_total(test_fuzz_api_all.API_FUNCTIONS, test_fuzz_api_all.INVARIANT)
    rows = [
        "| | |",
        "|---|---|",
        f"| every `.ci/run` (profile `ci`, derandomized) | {ci:,} generated cases |",
        f"| command | `python benchmarks/fuzz.py --n {r['n_requested']}` "
        f"(profile `{r['profile']}`, not derandomized) |",
        f"| cases | {r['cases']:,} ({cli:,} command lines, {api:,} API calls) |",
        f"| tracebacks (uncaught exceptions) | {r['tracebacks']} |",
        "| other failures (a wrong exit code, invalid JSON, a -0.0000, a changed result at +360 deg, "
        f"...) | {r['failures']} |",
        f"| wall time | {r['wall_time_s'] / 60:.1f} min |",
        f"| yumi-pin, Python | {r['yumi_pin']}, {r['python']} |",
    ]
    return "\n".join(rows)


def bounds() -> str:
    """The bounds the code states, with their values."""
    t = tolerances
    rows = [
        "| input or loop | bound | where |",
        "|---|---|---|",
        f"| a joint value | at most {validation.MAX_JOINT:g} rad "
        f"({math.degrees(validation.MAX_JOINT):.3g} deg) in size | `validation.MAX_JOINT` |",
        f"| a classification tolerance | at most {t.MAX_TOL:.6g} rad "
        f"({math.degrees(t.MAX_TOL):g} deg) | `tolerances.MAX_TOL` |",
        f"| `escape`'s clearance | at most {MAX_CLEARANCE:.6g} rad ({math.degrees(MAX_CLEARANCE):g} deg) "
        "| `inverse.avoidance.MAX_CLEARANCE` |",
        f"| a characteristic length | at least {LENGTH_FLOOR:g} m | `kinematics.state.LENGTH_FLOOR` |",
        f"| `move_arm_angle`'s `max_step`, `tol`, steps | at least {t.MOVE_MAX_STEP_FLOOR:g} rad, "
        f"at least {t.MOVE_TOL_FLOOR:g}, at most {t.MOVE_MAX_STEPS:,} | `tolerances.MOVE_*` |",
        f"| a nearest-pose projection's `max_iter` | 1 to {MAX_ITER_CAP:,} "
        "| `singularities.projection.MAX_ITER_CAP` |",
        f"| a file or folder name, a whole path | {NAME_MAX} bytes, {PATH_MAX:,} bytes "
        "| `files.NAME_MAX`, `files.PATH_MAX` |",
        f"| `show --timeout` | at most {MAX_TIMEOUT:g} s (about a year) | `cli.viz.MAX_TIMEOUT` |",
    ]
    return "\n".join(rows)


def kernels() -> str:
    """The nearest singular poses of the same starts under two BLAS kernels, from their results file."""
    r = json.loads(KERNELS.read_text(encoding="utf-8"))
    rows = [
        "| arm | starts | converged (default, Prescott) | on one kernel only | both, apart > 1e-9 rad "
        "| both, apart > 1e-6 rad | both, distances apart > 1e-8 rad |",
        "|---|---:|---|---:|---:|---:|---:|",
    ]
    for name, a in r["arms"].items():
        c = a["converged"]
        rows.append(
            f"| {name} | {a['starts']} | {c['default']}, {c['Prescott']} "
            f"| {a['converged_on_one_kernel_only']} "
            f"| {a['both_converged_apart_over_1e-9_rad']} | {a['both_converged_apart_over_1e-6_rad']} "
            f"| {a['both_converged_distances_apart_over_1e-8_rad']} |"
        )
    return "\n".join(rows)


BLOCKS = {"fuzz-long-run": long_run, "bounds": bounds, "kernels": kernels}


def outputs() -> dict[Path, str]:
    """The page as the code and the last long run make it now."""
    return {PAGE: pages.render(PAGE, BLOCKS)}


def stale() -> list[str]:
    """Files that differ from what the code generates now."""
    return pages.stale(outputs())


if __name__ == "__main__":
    raise SystemExit(pages.main(None, outputs, __doc__.splitlines()[0], Path(__file__).name))

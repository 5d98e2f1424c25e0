"""Generate the number blocks of ``docs/batch.md`` and the README's "many poses" figures.

The speed and false-positive figures come from ``benchmarks/results/batch.json`` (written by
``benchmarks/bench_batch.py``); the check-path example runs the command line on
``docs/data/path-a2b.csv``, a path this script writes through the seed's A2b pose. Run
``.venv/bin/python docs/batch_page.py`` to rewrite the blocks (and the path file and the figure);
``--check`` only compares the text (a test runs that).
"""

from __future__ import annotations

import json
import sys
import tempfile
from contextlib import redirect_stdout
from io import StringIO
from pathlib import Path

import numpy as np

sys.path.insert(0, str(Path(__file__).resolve().parent))
import pages  # docs/pages.py, beside this script

import yumi_pin
from yumi_pin.cli import main as cli
from yumi_pin.seed import paper_example

HERE = Path(__file__).resolve().parent
PAGE = HERE / "batch.md"
README = HERE.parent / "README.md"
RESULTS = HERE.parent / "benchmarks" / "results" / "batch.json"
COMMANDS = HERE.parent / "benchmarks" / "results" / "commands.json"
PATH_FILE = HERE / "data" / "path-a2b.csv"
FIGURE = HERE / "images" / "check-path.png"


def path_text() -> str:
    """A 4 s path of 101 samples through the exactly singular pose nearest the seed's A2b example
    (degrees), moving every joint."""
    x = np.degrees(np.array(yumi_pin.classify(paper_example("A2b").q).nearest))
    step = np.array([5, 10, -8, 6, -5, 7, 3], dtype=float)
    s = np.linspace(0, 1, 101)
    q = (x + step) - 2 * step * s[:, None]
    rows = [f"{4 * si:.2f}," + ",".join(f"{v:.6f}" for v in row) for si, row in zip(s, q, strict=True)]
    return "t,q1,q2,q3,q4,q5,q6,q7\n" + "\n".join(rows) + "\n"


def _results() -> dict:
    return json.loads(RESULTS.read_text(encoding="utf-8"))


def _m(x: float) -> str:
    return f"{x / 1e6:.2f} M"


def met(ok: bool) -> str:
    """A target's verdict in a table."""
    return "met" if ok else "**missed**"


def false_positives() -> str:
    fp = _results()["false_positives"]
    by = fp["by_tolerance"]
    return (
        f"On {fp['poses']:,} poses drawn uniformly within the joint limits, screening at 0.3 deg flags "
        f"{fp['flagged']:,} ({100 * fp['flagged'] / fp['poses']:.2f}%); `classify` calls "
        f"{fp['singular_by_classify']} of them singular, so the false-positive rate is "
        f"{100 * fp['false_positive_rate']:.2f}% of all poses (the target: at most "
        f"{100 * fp['target_false_positive_rate']:.0f}%). The flagged share at other tolerances: "
        + ", ".join(f"{100 * v:.2g}% at {k} deg" for k, v in by.items())
        + ". `classify_batch` runs the full analysis on every flagged pose, so false positives cost "
        "time, never a wrong answer."
    )


def speed() -> str:
    r = _results()
    s, c, big, p = r["screen"], r["classify_batch_flagged"], r["ten_million"], r["check_path"]

    rows = [
        "| what | measured | target | |",
        "|---|---|---|---|",
        f"| bare loop: Pinocchio Jacobian + SVD per pose | {s['bare_loop_poses_per_s'] / 1e3:.0f} k poses/s "
        "| | |",
        f"| `screen`, numba (2 threads; the second test in numpy) | {_m(s['poses_per_s_numba'])} poses/s "
        f"({s['ratio_to_bare_loop']:.0f} x the bare loop) | {_m(s['target_poses_per_s'])} poses/s "
        f"| {met(s['poses_per_s_numba'] >= s['target_poses_per_s'])} |",
        f"| `screen(..., refine=False)`, the first test alone | "
        f"{_m(s['poses_per_s_numba_first_test_only'])} poses/s (about 5% flagged) | | |",
        f"| `screen`, numpy | {_m(s['poses_per_s_numpy'])} poses/s, {s['numpy_ratio_to_bare_loop']:.1f} x "
        f"(the same decisions: {'yes' if s['numba_and_numpy_decide_alike'] else 'NO'}) | | |",
        f"| `classify_batch` on flagged poses ({c['poses']}: the seed's examples, variants, unlisted) | "
        f"{c['poses_per_s']:,.0f} poses/s ({c['speed_up']:.0f} x `classify` pose by pose, "
        f"{c['reference_poses_per_s']:.0f}/s) | 2,000 poses/s | {met(c['met'])} |",
        f"| 10 M poses screened in chunks of {big['chunk']:,} | {big['seconds']:.1f} s, peak "
        f"{big['peak_rss_mb']:.0f} MB resident, {big['rss_after_imports_mb']:.0f} MB of it the imports "
        f"| < 500 MB | {met(big['met'])} |",
        f"| `check_path`, {p['samples']} samples through A2b | {p['samples_per_s']:.0f} samples/s | | |",
    ]
    return (
        "\n".join(rows) + f"\n\n(`benchmarks/bench_batch.py`, one run on {r['machine'].split('-with')[0]}.)"
    )


def commands() -> str:
    """The commands as users run them, in a fresh process, cold and warm (``bench_commands.py``)."""
    r = json.loads(COMMANDS.read_text(encoding="utf-8"))
    f, p = r["classify_file"], r["check_path_200_s"]

    rows = [
        "| command (a fresh process) | cold: numba compiles | warm: the disk cache | target | |",
        "|---|---|---|---|---|",
        f"| `yumi-pin classify --file` of {f['poses']:,} uniform poses, CSV out | {f['cold_s']:.1f} s "
        f"({f['cold_poses_per_s'] / 1e3:.0f} k poses/s) | {f['warm_s']:.1f} s "
        f"({f['warm_poses_per_s'] / 1e3:.0f} k poses/s, {f['warm_ratio_to_bare_loop']:.2f} x the bare "
        f"loop) | {f['target_ratio']} x | "
        f"{met(f['met'])} |",
        f"| `yumi-pin classify` of one pose | | {r['classify_one_pose_s']['warm']:.2f} s | | |",
        f"| `yumi-pin check-path` of 200 samples | | {p['auto']:.2f} s "
        f"(`--engine numpy`: {p['numpy']:.2f} s) | | |",
    ]
    s, g = r["screen"], r["flagged"]
    return (
        "\n".join(rows) + f"\n\nThe bare loop (Pinocchio Jacobian + SVD per pose, in-process) ran "
        f"{r['bare_loop_poses_per_s'] / 1e3:.0f} k poses/s in the same run. A second process loaded the "
        f"compiled kernel from numba's disk cache: {'yes' if f['second_process_loads_the_cache'] else 'NO'}. "
        f"In-process, warm: `screen` {_m(s['poses_per_s'])} poses/s on {s['poses'] / 1e6:.0f} M poses "
        f"({_m(s['poses_per_s_first_test_only'])} with `refine=False`; target "
        f"{_m(s['target_poses_per_s'])}: {met(s['met_rate'])}), "
        f"{100 * s['false_positive_rate']:.2f}% false positives (target at most 1%: "
        f"{met(s['met_false_positives'])}); `classify_batch` on {g['poses']} flagged poses "
        f"{g['poses_per_s']:,.0f} poses/s (target 2,000: {met(g['met'])}). "
        f"(`benchmarks/bench_commands.py`, one run on {r['machine'].split('-with')[0]}, {r['cores']} cores.)"
    )


def check_path_example() -> str:
    """``yumi-pin check-path docs/data/path-a2b.csv`` and its exit status, run on a temporary copy of
    the path (so that checking the docs writes nothing)."""
    rel = PATH_FILE.relative_to(HERE.parent)
    out = StringIO()
    with tempfile.TemporaryDirectory() as tmp:
        copy = Path(tmp) / PATH_FILE.name
        copy.write_text(path_text(), encoding="utf-8")
        with redirect_stdout(out):
            code = cli(["check-path", str(copy), "--quiet"])
    text = out.getvalue().rstrip().replace(str(copy), str(rel))
    return f"```text\n$ yumi-pin check-path {rel}\n{text}\n$ echo $?\n{code}\n```"


BLOCKS = {
    "batch-false-positives": false_positives,
    "batch-speed": speed,
    "batch-commands": commands,
    "check-path": check_path_example,
}


def outputs() -> dict[Path, str]:
    """The page and the README as the code and the results file make them now."""
    return {
        PAGE: pages.render(PAGE, BLOCKS),
        README: pages.render(README, {"batch-speed": speed, "check-path": check_path_example}),
        PATH_FILE: path_text(),
    }


def stale() -> list[str]:
    return pages.stale(outputs())


if __name__ == "__main__":
    PATH_FILE.parent.mkdir(exist_ok=True)
    code = pages.main(None, outputs, __doc__.splitlines()[0], Path(__file__).name)
    if "--check" not in sys.argv:
        cli(["check-path", str(PATH_FILE), "--quiet", "--plot", str(FIGURE)])
    raise SystemExit(code)

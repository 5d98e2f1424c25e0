"""The long fuzz run: the command line's and the API's fuzz tests with about N cases in all.

Run: ``.venv/bin/python benchmarks/fuzz.py --n 20000`` (default 20,000). It runs
tests/test_fuzz_cli.py and tests/test_fuzz_api_all.py under pytest with the "long" profile of
tests/fuzzing.py (not derandomized; each test's CI budget scaled so that the total is about N:
``YUMI_PIN_FUZZ=long``, ``YUMI_PIN_FUZZ_N=N``), recording each problem and carrying on
(``YUMI_PIN_FUZZ_COLLECT=1``), and writes the summary to ``benchmarks/results/fuzz.json``: cases,
uncaught exceptions (tracebacks), failures and the distinct problems (deduplicated by cause, each
with its shortest case), per command and per function, the stderr and warning forms seen, the
slowest case of each, the tests that failed and the wall time. It prints the summary; the exit
code is 0 when no problem was found, 1 otherwise, 2 for a bad ``--n``.
"""

from __future__ import annotations

import argparse
import json
import os
import platform
import subprocess
import sys
import tempfile
import time
import xml.etree.ElementTree as ET
from pathlib import Path

REPO = Path(__file__).resolve().parents[1]
RESULTS = Path(__file__).parent / "results" / "fuzz.json"
TESTS = ["tests/test_fuzz_cli.py", "tests/test_fuzz_api_all.py"]
#: A sanity bound: 10 million cases take days.
MAX_N = 10_000_000


def cases(text: str) -> int:
    """``--n``: a whole number of cases from 1 to :data:`MAX_N`."""
    try:
        value = int(text.strip())
    except ValueError:
        raise argparse.ArgumentTypeError(f"{text!r} is not a whole number") from None
    if not 1 <= value <= MAX_N:
        raise argparse.ArgumentTypeError(f"{text!r}: give a whole number of cases from 1 to {MAX_N:,}")
    return value


def _junit(path: Path) -> dict:
    """Counts and the names of the failed tests, from pytest's JUnit XML."""
    if not path.is_file():
        return {}
    root = ET.parse(path).getroot()
    suite = root if root.tag == "testsuite" else root.find("testsuite")
    failed = [
        f"{case.get('classname')}::{case.get('name')}"
        for case in suite.iter("testcase")
        if case.find("failure") is not None or case.find("error") is not None
    ]
    return {
        "tests": int(suite.get("tests", 0)),
        "failed": int(suite.get("failures", 0)) + int(suite.get("errors", 0)),
        "skipped": int(suite.get("skipped", 0)),
        "failed_tests": failed,
    }


def main(argv: list[str] | None = None) -> int:
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("--n", type=cases, default=20_000, metavar="N", help="cases in all (default 20,000)")
    parser.add_argument(
        "--output", type=Path, default=RESULTS, metavar="PATH", help=f"summary file (default {RESULTS})"
    )
    try:
        args = parser.parse_args(argv)
    except SystemExit as exc:
        return int(exc.code or 0)
    with tempfile.TemporaryDirectory(prefix="yumi-fuzz-run-") as tmp:
        report, junit = Path(tmp) / "report.json", Path(tmp) / "junit.xml"
        env = {
            **os.environ,
            "YUMI_PIN_FUZZ": "long",
            "YUMI_PIN_FUZZ_N": str(args.n),
            "YUMI_PIN_FUZZ_COLLECT": "1",
            "YUMI_PIN_FUZZ_REPORT": str(report),
        }
        command = [
            sys.executable,
            "-m",
            "pytest",
            *TESTS,
            "-q",
            "-p",
            "no:cacheprovider",
            f"--junitxml={junit}",
        ]
        start = time.perf_counter()
        done = subprocess.run(command, cwd=REPO, env=env, stdout=sys.stderr, check=False)
        wall = time.perf_counter() - start
        found = json.loads(report.read_text(encoding="utf-8")) if report.is_file() else {}
        tests = _junit(junit)
    import yumi_pin

    summary = {
        "machine": platform.platform(),
        "python": platform.python_version(),
        "yumi_pin": yumi_pin.__version__,
        "n_requested": args.n,
        "profile": "long",
        "cases": found.get("cases", 0),
        "tracebacks": found.get("tracebacks", 0),
        "failures": found.get("failures", 0),
        "distinct_problems": found.get("distinct_problems", 0),
        "wall_time_s": round(wall, 1),
        "pytest_exit_code": done.returncode,
        **tests,
        "groups": found.get("groups", {}),
        "problems": found.get("problems", []),
        "forms": found.get("forms", {}),
    }
    args.output.parent.mkdir(parents=True, exist_ok=True)
    args.output.write_text(json.dumps(summary, indent=2, default=str) + "\n", encoding="utf-8")
    print(json.dumps(summary, indent=1, default=str))
    print(f"wrote {args.output}", file=sys.stderr)
    ok = done.returncode == 0 and not summary["failures"] and bool(found)
    return 0 if ok else 1


if __name__ == "__main__":
    sys.exit(main())

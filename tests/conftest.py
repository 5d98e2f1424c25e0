"""Shared fixtures: random poses, the RobotStudio figures and the published IK solutions (docs/sources.md)."""

from __future__ import annotations

import csv
import os
from pathlib import Path

import numpy as np
import pytest

from yumi_pin import YUMI

DATA = Path(__file__).parent / "data"
#: The seed's rank-4 combinations (3.4), degrees: A1a+A1b, A1b+A4a, A1b+A3a.
RANK4_DEG = [
    (30, 0, 30, -90, 30, 0, 30),
    (30, 0, 110.57, -107.81, 69.27, 0, 30),
    (30, 0, 99.09, 34.29, -80.53, 0, 30),
]
REPO = Path(__file__).resolve().parents[1]


@pytest.fixture
def rng() -> np.random.Generator:
    return np.random.default_rng(20261213)


@pytest.fixture
def random_poses(rng: np.random.Generator):
    """``random_poses(n)``: n poses (radians) uniform within the joint limits, or in [-pi, pi]
    for every joint with ``full_circle=True``."""

    def draw(n: int, full_circle: bool = False) -> np.ndarray:
        if full_circle:
            return rng.uniform(-np.pi, np.pi, size=(n, 7))
        return rng.uniform(YUMI.lower, YUMI.upper, size=(n, 7))

    return draw


@pytest.fixture(scope="session")
def robotstudio() -> list[dict[str, float]]:
    """RobotStudio's figures (degrees, millimetres; docs/sources.md)."""
    with open(DATA / "robotstudio_figures.csv", encoding="utf-8") as fh:
        lines = [line for line in fh if not line.startswith("#")]
    return [{k: float(v) for k, v in row.items()} for row in csv.DictReader(lines)]


@pytest.fixture(scope="session")
def ik_solutions() -> list[tuple[np.ndarray, bool]]:
    """Ten published IK solutions of one pose and arm angle (docs/sources.md): (q in rad, within limits)."""
    with open(DATA / "ik_solutions.csv", encoding="utf-8") as fh:
        rows = list(csv.DictReader(line for line in fh if not line.startswith("#")))
    return [(np.radians([float(r[f"q{i}"]) for i in range(1, 8)]), r["within_limits"] == "1") for r in rows]


@pytest.fixture(scope="session")
def chromium() -> str:
    """Chromium's path; skips without it, unless YUMI_PIN_REQUIRE_BROWSER is set (CI), then fails.
    Skips too without the viz extra (meshcat), which the browser tests draw with."""
    pytest.importorskip("meshcat", reason="the viz extra: pip install 'yumi-pin[viz]'")
    from yumi_pin.viz import find_chromium

    exe = find_chromium()
    if exe is None:
        if os.environ.get("YUMI_PIN_REQUIRE_BROWSER"):
            pytest.fail("YUMI_PIN_REQUIRE_BROWSER is set but no Chromium is on PATH")
        pytest.skip("no Chromium on PATH (apt-get install chromium); .ci/run installs it")
    return exe


def drawn_pixels(png: Path) -> tuple[int, int]:
    """Pixels of the highlight colour, and pixels unlike the page's background gradient, in the
    right half of a screenshot (the 3-D view, clear of the caption) below meshcat's controls bar."""
    from PIL import Image

    from yumi_pin.viz import COLORS

    img = np.asarray(Image.open(png).convert("RGB")).astype(int)
    view = img[40:, img.shape[1] // 2 :]
    red = COLORS["highlight"]
    target = np.array([(red >> 16) & 255, (red >> 8) & 255, red & 255])
    lit = int(np.sum(np.all(np.abs(view - target) <= 12, axis=-1)))
    row_median = np.median(view, axis=1, keepdims=True)  # the background varies by row only
    other = int(np.sum(np.any(np.abs(view - row_median) > 40, axis=-1)))
    return lit, other


def option_lists(table, junk, max_clauses: int = 4):
    """A hypothesis strategy for command-line tails: up to ``max_clauses`` clauses, each an option of
    ``table`` (``[name, value strategy, ...]``, a value sometimes replaced by ``junk``) or a lone
    ``junk`` word, flattened to one argv list. The CLI fuzz tests share it."""
    from hypothesis import strategies as st

    clause = st.one_of(
        *[st.tuples(*[st.just(o[0]), *[st.one_of(v, junk) for v in o[1:]]]).map(list) for o in table],
        junk.map(lambda v: [v]),
    )
    return st.lists(clause, max_size=max_clauses).map(lambda cs: [t for c in cs for t in c])


def _skipped(config) -> list:
    if not os.environ.get("YUMI_PIN_NO_SKIPS"):
        return []
    reporter = config.pluginmanager.get_plugin("terminalreporter")
    return reporter.stats.get("skipped", []) if reporter is not None else []


def pytest_sessionfinish(session, exitstatus):
    """With YUMI_PIN_NO_SKIPS set (``.ci/run``, where every extra and Chromium are installed), a
    skipped test fails the run: nothing may skip for want of a tool there."""
    if exitstatus == 0 and _skipped(session.config):
        session.exitstatus = pytest.ExitCode.TESTS_FAILED


def pytest_terminal_summary(terminalreporter, exitstatus, config):
    skipped = _skipped(config)
    if skipped:
        names = ", ".join(sorted({r.nodeid for r in skipped})[:5])
        terminalreporter.write_line(
            f"YUMI_PIN_NO_SKIPS is set and {len(skipped)} test(s) skipped: {names}", red=True
        )


def warnings_only(text: str) -> bool:
    """Whether ``text`` (what a command wrote on stderr and exited 0 or 1) holds only warning lines,
    ``yumi-pin CMD: warning: ...`` (a pose outside the joint limits), and no error or traceback."""
    import re

    return all(re.match(r"yumi-pin [\w-]+: warning: \S", line) for line in text.splitlines())


def run_main(argv: list[str], cwd=None) -> tuple[int, str, str]:
    """``yumi_pin.cli.main(argv)`` in this process, in folder ``cwd`` (default: where we are; a
    temporary folder keeps a fuzzed output name out of the checkout): exit code, stdout, stderr.
    The CLI fuzz tests share it."""
    import contextlib
    import io

    from yumi_pin.cli import main

    out, err = io.StringIO(), io.StringIO()
    with (
        contextlib.chdir(cwd if cwd is not None else os.getcwd()),
        contextlib.redirect_stdout(out),
        contextlib.redirect_stderr(err),
    ):
        code = main(argv)
    return code, out.getvalue(), err.getvalue()

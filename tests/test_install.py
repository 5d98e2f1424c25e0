"""The lean install: the base dependencies are what analysis needs, and the main job runs with no
optional tool importable."""

from __future__ import annotations

import subprocess
import sys
from pathlib import Path

import tomllib

REPO = Path(__file__).resolve().parents[1]
OPTIONAL = ("meshcat", "PIL", "yourdfpy", "trimesh", "mujoco", "matplotlib", "numba", "tqdm", "dask")


def test_the_base_install_is_pinocchio_and_numpy():
    project = tomllib.loads((REPO / "pyproject.toml").read_text(encoding="utf-8"))["project"]
    assert sorted(d.split(">")[0] for d in project["dependencies"]) == ["numpy", "pin"]
    extras = project["optional-dependencies"]
    assert {"viz", "mujoco", "yourdfpy", "all", "test"} <= set(extras)
    # [all] is every other extra but test; [test] starts from [all]
    named = extras["all"][0].split("[", 1)[1].rstrip("]").split(",")
    assert sorted(named) == sorted(set(extras) - {"all", "test"})
    assert "yumi-pin[all]" in extras["test"]


def test_the_main_job_runs_with_no_optional_tool():
    """``yumi-pin tables`` where every optional tool is blocked from import (as after a bare
    ``pip install .``): it runs, and loads none of them."""
    code = (
        "import sys\n"
        f"for name in {OPTIONAL!r}: sys.modules[name] = None\n"
        "from yumi_pin.cli import main\n"
        "code = main(['tables'])\n"
        f"loaded = sorted(m for m in sys.modules if m.split('.')[0] in {OPTIONAL!r} and sys.modules[m])\n"
        "print('loaded:', loaded)\n"
        "sys.exit(code)\n"
    )
    run = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, timeout=600)
    assert run.returncode == 0, run.stderr
    assert "all 23 examples agree with the seed" in run.stdout
    assert run.stdout.rstrip().endswith("loaded: []")


def test_install_table_lists_every_extra():
    run = subprocess.run(
        [sys.executable, str(REPO / "docs" / "install_sizes.py"), "--check"], capture_output=True
    )
    assert run.returncode == 0, run.stderr

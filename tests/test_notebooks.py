"""The notebooks in notebooks/: they exist, are committed without outputs, and run headless.

Each notebook is copied to a temporary directory and executed there with nbclient, on the
"python3" kernel of the interpreter running the tests (the venv's, where ipykernel is installed);
a failing cell (an assert in a notebook included) fails the test. The executed copy stays in the
temporary directory: nothing is written back into the repository.
"""

from __future__ import annotations

import os
import shutil
import sys
from pathlib import Path

import nbformat
import pytest
from nbclient import NotebookClient

import yumi_pin

NOTEBOOKS_DIR = Path(__file__).resolve().parents[1] / "notebooks"
REQUIRED = ("fig2_singular_poses.ipynb", "arm_angle.ipynb", "classification.ipynb")
COMMITTED = sorted({*REQUIRED, *(p.name for p in NOTEBOOKS_DIR.glob("*.ipynb"))})


@pytest.fixture
def venv_kernel(monkeypatch: pytest.MonkeyPatch) -> str:
    """The kernel name to use, with this interpreter's Jupyter data directory searched first, so a
    "python3" kernelspec in the user's home cannot point the kernel at another Python."""
    ours = str(Path(sys.prefix) / "share" / "jupyter")
    paths = [ours, *filter(None, [os.environ.get("JUPYTER_PATH")])]
    monkeypatch.setenv("JUPYTER_PATH", os.pathsep.join(paths))
    return "python3"


def _execute(nb: nbformat.NotebookNode, kernel: str) -> nbformat.NotebookNode:
    client = NotebookClient(
        nb, timeout=300, kernel_name=kernel, resources={"metadata": {"path": str(NOTEBOOKS_DIR)}}
    )
    return client.execute()


def test_required_notebooks_exist() -> None:
    missing = [name for name in REQUIRED if not (NOTEBOOKS_DIR / name).is_file()]
    assert not missing, f"missing notebooks in {NOTEBOOKS_DIR}: {missing}"


@pytest.mark.parametrize("name", COMMITTED)
def test_notebook_is_committed_clean(name: str) -> None:
    nb = nbformat.read(NOTEBOOKS_DIR / name, as_version=4)
    nbformat.validate(nb)
    assert nb.metadata.get("kernelspec", {}).get("name") == "python3"
    dirty = [
        k
        for k, cell in enumerate(nb.cells)
        if cell.cell_type == "code" and (cell.outputs or cell.execution_count is not None)
    ]
    assert not dirty, f"{name}: code cells {dirty} have outputs or execution counts; clear them"


def test_kernel_is_this_python(venv_kernel: str) -> None:
    nb = nbformat.v4.new_notebook(
        cells=[nbformat.v4.new_code_cell("import sys, yumi_pin\nprint(sys.prefix)\nprint(yumi_pin.__file__)")]
    )
    out = _execute(nb, venv_kernel).cells[0].outputs
    text = "".join(o.get("text", "") for o in out if o.output_type == "stream").split("\n")
    assert text[0] == sys.prefix
    assert Path(text[1]) == Path(yumi_pin.__file__)


@pytest.mark.parametrize("name", REQUIRED)
def test_notebook_runs(name: str, tmp_path: Path, venv_kernel: str) -> None:
    source = NOTEBOOKS_DIR / name
    before = source.read_bytes()
    listing = sorted(p.name for p in NOTEBOOKS_DIR.iterdir())
    copy = Path(shutil.copy(source, tmp_path / name))
    nb = nbformat.read(copy, as_version=4)
    _execute(nb, venv_kernel)  # raises CellExecutionError at the first failing cell
    outputs = [o for cell in nb.cells if cell.cell_type == "code" for o in cell.outputs]
    errors = [o for o in outputs if o.output_type == "error"]
    assert not errors, f"{name}: {errors[0].ename}: {errors[0].evalue}"
    nbformat.write(nb, tmp_path / f"executed-{name}")  # for inspection; never into the repository
    assert source.read_bytes() == before
    assert sorted(p.name for p in NOTEBOOKS_DIR.iterdir()) == listing

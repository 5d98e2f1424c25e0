"""Count the packages each install of yumi-pin pulls and write the README's table of them.

Each install goes into a fresh virtual environment (Python 3.11, as the quick start) from this
checkout: ``pip install '.[extra]'``; the count is ``pip list`` without pip and setuptools, yumi-pin
itself included. It needs the package index and takes a few minutes.

    .venv/bin/python docs/install_sizes.py           # install, count, rewrite the README block
    .venv/bin/python docs/install_sizes.py --check   # the README's block lists every extra
"""

from __future__ import annotations

import argparse
import json
import re
import subprocess
import sys
import tempfile
from pathlib import Path

import tomllib

REPO = Path(__file__).resolve().parents[1]
README = REPO / "README.md"
BLOCK = re.compile(r"(<!-- generated: installs -->\n)(.*?)(<!-- end: installs -->)", re.DOTALL)
#: What each install is for, in the order the table shows them (the extras of pyproject.toml).
PURPOSE = {
    "": "analysis: every command but the scenes, the MuJoCo model and the plots",
    "viz": "meshcat scenes, `show`, `gallery`",
    "mujoco": "`load_robot('mujoco')`, `yumi-pin mjcf`",
    "yourdfpy": "`load_robot('yourdfpy')`",
    "plot": "the plots of `check-path`, `ik`, `atlas`",
    "fast": "numba kernels for the batch engine",
    "progress": "progress bars",
    "batch": "fast, progress and plot together, for the batch engine",
    "dask": "`--dask`: a Dask cluster",
    "robots": "example-robot-data's arms (docs/other-arms.md)",
    "all": "all of the above",
    "test": "all, and what the tests drive (roboticstoolbox, the notebooks' kernel, hypothesis, ruff)",
}


def extras() -> list[str]:
    """The extras of pyproject.toml, in the order of :data:`PURPOSE` (base install first)."""
    declared = tomllib.loads((REPO / "pyproject.toml").read_text(encoding="utf-8"))["project"][
        "optional-dependencies"
    ]
    missing = sorted(set(declared) - set(PURPOSE))
    if missing:
        raise SystemExit(f"docs/install_sizes.py: say what {', '.join(missing)} is for in PURPOSE")
    return ["", *(e for e in PURPOSE if e in declared)]


def count(extra: str) -> tuple[int, list[str]]:
    """Packages in a fresh environment after installing ``.[extra]``: their number and names."""
    with tempfile.TemporaryDirectory() as tmp:
        env = Path(tmp) / "venv"
        subprocess.run(["python3.11", "-m", "venv", str(env)], check=True)
        target = f"{REPO}[{extra}]" if extra else str(REPO)
        subprocess.run([env / "bin" / "pip", "install", "-q", target], check=True, stderr=subprocess.DEVNULL)
        listed = subprocess.run(
            [env / "bin" / "pip", "list", "--format=json"], check=True, capture_output=True, text=True
        ).stdout
    names = sorted(p["name"].lower() for p in json.loads(listed) if p["name"] not in ("pip", "setuptools"))
    return len(names), names


def table(counts: dict[str, tuple[int, list[str]]]) -> str:
    lines = ["| install | for | packages |", "|---|---|---:|"]
    for extra, (n, _) in counts.items():
        name = "`pip install yumi-pin`" if not extra else f"`pip install 'yumi-pin[{extra}]'`"
        lines.append(f"| {name} | {PURPOSE[extra]} | {n} |")
    return "\n".join(lines) + "\n"


def main() -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--check", action="store_true", help="only check the README lists every extra")
    args = parser.parse_args()
    text = README.read_text(encoding="utf-8")
    match = BLOCK.search(text)
    if match is None:
        raise SystemExit("README.md has no <!-- generated: installs --> block")
    if args.check:
        rows = re.findall(
            r"^\| `pip install '?yumi-pin(?:\[(\w+)\])?'?` \|", match.group(2), flags=re.MULTILINE
        )
        return 0 if rows == extras() else 1
    counts = {}
    for extra in extras():
        counts[extra] = count(extra)
        print(f"{extra or '(base)'}: {counts[extra][0]} packages", file=sys.stderr)
    base = set(counts[""][1])
    heavy = sorted(base & {"meshcat", "yourdfpy", "trimesh", "mujoco", "pillow"})
    if heavy:
        raise SystemExit(f"the base install pulls {', '.join(heavy)}")
    README.write_text(BLOCK.sub(lambda m: m.group(1) + table(counts) + m.group(3), text), encoding="utf-8")
    return 0


if __name__ == "__main__":
    raise SystemExit(main())

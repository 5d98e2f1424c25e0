"""Generated blocks of the docs: the text between ``<!-- generated: NAME -->`` and ``<!-- end: NAME -->``.

Each page script (``arm_angle_page.py``, ``classification_page.py``) says which files it writes and
how; this module rewrites them, or with ``--check`` only reports those that differ from what the
code computes now (a test runs that, so the docs cannot drift from the code).
"""

from __future__ import annotations

import argparse
import json
import re
import sys
from collections.abc import Callable
from contextlib import redirect_stdout
from io import StringIO
from pathlib import Path

__all__ = ["DATA", "command_block", "main", "render", "stale", "stored"]

#: Where the results of the long Monte-Carlo runs the pages quote are kept (:func:`stored`).
DATA = Path(__file__).resolve().parent / "data"
#: Set by :func:`main` when it writes the pages: :func:`stored` then runs again what it keeps.
_REFRESH = {"on": False}


def command_block(*argv: str) -> str:
    """A ```text block: ``$ yumi-pin ARGV`` and what the command prints, run in this process."""
    from yumi_pin.cli import main as cli

    out = StringIO()
    with redirect_stdout(out):
        cli(list(argv))
    return "```text\n$ yumi-pin " + " ".join(argv) + "\n" + out.getvalue().rstrip() + "\n```"


def stored(name: str, compute: Callable[[], object]) -> object:
    """The result of a long Monte-Carlo run (an atlas: hundreds of local solves), kept in
    ``docs/data/NAME.json`` and read from there; computed and written again when the pages are
    written (``python docs/PAGE.py``) or the file is missing.

    Such a run is not reproduced to the digit on another machine: each landing is a local solve, and
    where it wanders (where sheets of the singular set cross) another BLAS kernel ends a few of them
    elsewhere. So the pages quote the kept result, exactly, and a test checks that the code still
    reproduces it within that scatter (tests/test_docs.py)."""
    path = DATA / f"{name}.json"
    if _REFRESH["on"] or not path.is_file():
        result = compute()
        path.write_text(json.dumps(result, indent=1, sort_keys=True) + "\n", encoding="utf-8")
        return result
    return json.loads(path.read_text(encoding="utf-8"))


def render(path: Path, blocks: dict[str, Callable[[], str]]) -> str:
    """The text of ``path`` with every generated block replaced by what its function returns now."""
    text = path.read_text(encoding="utf-8")
    for name, make in blocks.items():
        pattern = re.compile(rf"(<!-- generated: {name} -->\n)(?:.*?\n)?(<!-- end: {name} -->)", re.DOTALL)
        if not pattern.search(text):
            raise SystemExit(f"{path}: no '<!-- generated: {name} -->' ... '<!-- end: {name} -->' block")
        text = pattern.sub(lambda m, make=make: m.group(1) + make() + "\n" + m.group(2), text)
    return text


def stale(outputs: dict[Path, str]) -> list[str]:
    """The files whose content differs from ``outputs`` (path -> expected text)."""
    return [str(p) for p, text in outputs.items() if not p.is_file() or p.read_text(encoding="utf-8") != text]


def main(
    argv: list[str] | None, outputs: Callable[[], dict[Path, str]], description: str, script: str
) -> int:
    """The command line of a page script: write its files, or with ``--check`` report stale ones."""
    parser = argparse.ArgumentParser(description=description)
    parser.add_argument("--check", action="store_true", help="only report files that are out of date")
    args = parser.parse_args(argv)
    _REFRESH["on"] = not args.check
    expected = outputs()
    if args.check:
        old = stale(expected)
        for path in old:
            print(f"out of date: {path} (run python docs/{script})", file=sys.stderr)
        return 1 if old else 0
    for path, text in expected.items():
        path.write_text(text, encoding="utf-8")
        print(f"wrote {path}")
    return 0

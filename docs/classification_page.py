"""Generate the number blocks of ``docs/classification.md`` and the README's main-job output.

Run ``.venv/bin/python docs/classification_page.py`` to rewrite the blocks between the
``<!-- generated: NAME -->`` markers; ``--check`` only compares (a test runs that).
"""

from __future__ import annotations

import sys
from pathlib import Path

sys.path.insert(0, str(Path(__file__).resolve().parent))
import pages  # docs/pages.py, beside this script

from yumi_pin.seed import UNLISTED_SINGULAR_DEG

HERE = Path(__file__).resolve().parent
PAGE = HERE / "classification.md"
README = HERE.parent / "README.md"

#: The unlisted singular poses of ``yumi_pin.seed``, as command-line words.
Q2_ZERO_UNLISTED, FACTS_UNLISTED = (
    tuple(f"{v:.10g}" for v in UNLISTED_SINGULAR_DEG[name]) for name in ("q2_zero", "generic")
)


BLOCKS = {
    "tables": lambda: pages.command_block("tables"),
    "a2b": lambda: pages.command_block("classify", "30", "0", "100.28", "71.62", "10.92", "52.33", "30"),
    "combination": lambda: pages.command_block("classify", "30", "0", "99.09", "34.29", "-80.53", "0", "30"),
    "q2-zero-unlisted": lambda: pages.command_block("classify", *Q2_ZERO_UNLISTED),
    "facts-unlisted": lambda: pages.command_block("classify", *FACTS_UNLISTED),
    "fig4": lambda: pages.command_block("classify", "30", "-89.48", "17.32", "-62.73", "122", "80.72", "30"),
}


def outputs() -> dict[Path, str]:
    """The page and the README as the code makes them now."""
    return {PAGE: pages.render(PAGE, BLOCKS), README: pages.render(README, {"tables": BLOCKS["tables"]})}


def stale() -> list[str]:
    """Files that differ from what the code generates now."""
    return pages.stale(outputs())


if __name__ == "__main__":
    raise SystemExit(pages.main(None, outputs, __doc__.splitlines()[0], Path(__file__).name))

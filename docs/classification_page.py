"""Generate the number blocks of ``docs/classification.md`` and the README's main-job output.

Run ``.venv/bin/python docs/classification_page.py`` to rewrite the blocks between the
``<!-- generated: NAME -->`` markers; ``--check`` only compares (a test runs that).
"""

from __future__ import annotations

import sys
from contextlib import redirect_stdout
from io import StringIO
from pathlib import Path

sys.path.insert(0, str(Path(__file__).resolve().parent))
import pages  # docs/pages.py, beside this script

from yumi_pin.cli import main as cli

HERE = Path(__file__).resolve().parent
PAGE = HERE / "classification.md"
README = HERE.parent / "README.md"

#: A pose with q2 = 0 (L1 = L3) that is exactly singular, within the joint limits, and in none of the
#: seed's cases: found by solving det J_-3 = 0 over q4 with the other joints drawn at random.
Q2_ZERO_UNLISTED = ("30", "0", "41.074771", "-68.834244", "6.606213", "61.802507", "30")
#: yumi-facts.md section 5: exactly singular with q2 and q6 far from zero.
FACTS_UNLISTED = ("17.19", "-21.555996", "38.482919", "-71.083394", "-44.610071", "-32.044004", "28.65")


def _run(*argv: str) -> str:
    out = StringIO()
    with redirect_stdout(out):
        cli(list(argv))
    return "```text\n$ yumi-pin " + " ".join(argv) + "\n" + out.getvalue().rstrip() + "\n```"


BLOCKS = {
    "tables": lambda: _run("tables"),
    "a2b": lambda: _run("classify", "30", "0", "100.28", "71.62", "10.92", "52.33", "30"),
    "combination": lambda: _run("classify", "30", "0", "99.09", "34.29", "-80.53", "0", "30"),
    "q2-zero-unlisted": lambda: _run("classify", *Q2_ZERO_UNLISTED),
    "facts-unlisted": lambda: _run("classify", *FACTS_UNLISTED),
    "fig4": lambda: _run("classify", "30", "-89.48", "17.32", "-62.73", "122", "80.72", "30"),
}


def outputs() -> dict[Path, str]:
    """The page and the README as the code makes them now."""
    return {PAGE: pages.render(PAGE, BLOCKS), README: pages.render(README, {"tables": BLOCKS["tables"]})}


def stale() -> list[str]:
    """Files that differ from what the code generates now."""
    return pages.stale(outputs())


if __name__ == "__main__":
    raise SystemExit(pages.main(None, outputs, __doc__.splitlines()[0], Path(__file__).name))

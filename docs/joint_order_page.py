"""Generate the README's joint-order blocks: the seed's and ABB's numbering side by side (from the
arm's data), and a ``--abb`` command with what it prints.

Run ``.venv/bin/python docs/joint_order_page.py`` to rewrite the blocks between the
``<!-- generated: NAME -->`` markers; ``--check`` only compares (a test runs that).
"""

from __future__ import annotations

import sys
from pathlib import Path

sys.path.insert(0, str(Path(__file__).resolve().parent))
import pages  # docs/pages.py, beside this script

from yumi_pin import YUMI
from yumi_pin.kinematics.joints import abb_axis_names, to_abb_order

HERE = Path(__file__).resolve().parent
README = HERE.parent / "README.md"

#: Elias & Wen's example pose (deg, the seed's order), as in the README's IK example.
POSE_DEG = (-16.6, -8.1, -93.2, 79.1, 175.8, 37.8, 199.8)


def table() -> str:
    """Both numberings, one row per joint in chain order, from ``yumi_pin.YUMI``."""
    names = abb_axis_names(YUMI)
    rows = [
        "| seed joint | ABB axis | RAPID jointtarget field | URDF joint | link it turns |",
        "|---|---|---|---|---|",
    ]
    for j, link in zip(YUMI.joints, YUMI.link_names, strict=True):
        field = names[j.vendor_axis - 1]
        rows.append(f"| q{j.number} | {j.vendor_axis} | `{field}` | `{j.name}` | `{link}` |")
    return "\n".join(rows)


def abb_pose() -> list[str]:
    """:data:`POSE_DEG` in ABB's order, as words for the command line."""
    return [f"{v:g}" for v in to_abb_order(POSE_DEG, arm=YUMI)]  # a permutation: any unit


BLOCKS = {
    "joint-order": table,
    "joint-order-cli": lambda: pages.command_block("fk", "--abb", *abb_pose()),
}


def outputs() -> dict[Path, str]:
    """The README as the code makes it now."""
    return {README: pages.render(README, BLOCKS)}


def stale() -> list[str]:
    """Files that differ from what the code generates now."""
    return pages.stale(outputs())


if __name__ == "__main__":
    raise SystemExit(pages.main(None, outputs, __doc__.splitlines()[0], Path(__file__).name))

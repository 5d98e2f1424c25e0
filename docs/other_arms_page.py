"""Generate ``docs/other-arms.md``: the 7-DOF arms that example-robot-data ships, imported with
``Arm.from_urdf`` and run through ``yumi-pin atlas`` and ``yumi-pin lowest-rank``.

Needs the ``robots`` extra (``example-robot-data-loaders``). Run ``.venv/bin/python
docs/other_arms_page.py`` to rewrite the page; ``--check`` only compares (a test runs that).
"""

from __future__ import annotations

import json
import sys
from contextlib import redirect_stdout
from io import StringIO
from pathlib import Path

sys.path.insert(0, str(Path(__file__).resolve().parent))
import example_robot_data
import pages  # docs/pages.py, beside this script

from yumi_pin import Arm
from yumi_pin.cli import main as cli

HERE = Path(__file__).resolve().parent
PAGE = HERE / "other-arms.md"
ATLAS = ("--samples", "300", "--seed", "0")
#: example-robot-data's name -> (base link, tip link) of the 7-joint chain (None: the default)
CHAINS = {
    "panda": ("panda_link0", "panda_link8"),
    "xarm7": (None, None),
    "baxter": ("base", "left_gripper"),
    "tiago": ("torso_lift_link", "arm_tool_link"),
    "talos": ("torso_2_link", "gripper_left_base_link"),
}


def _options(name: str) -> list[str]:
    """``--urdf``, ``--base``, ``--tip`` of the chain of ``name`` in :data:`CHAINS`."""
    base, tip = CHAINS[name]
    path = example_robot_data.load(name).urdf
    return ["--urdf", path, *(["--base", base] if base else []), *(["--tip", tip] if tip else [])]


#: The atlases the page quotes, by the name they are kept under in docs/data (:func:`pages.stored`).
ATLASES = {f"atlas-{name}": (lambda name=name: run("atlas", *_options(name), *ATLAS)) for name in CHAINS}


def run(*argv: str) -> dict:
    out = StringIO()
    with redirect_stdout(out):
        code = cli([*argv, "--json"])
    if code != 0:
        raise SystemExit(f"yumi-pin {' '.join(argv)} exited {code}")
    return json.loads(out.getvalue())


def _sets(circuits) -> str:
    return " ".join("{" + ",".join(map(str, c)) + "}" for c in circuits)


def table() -> str:
    rows = [
        "| robot (`load(NAME)`) | chain | non-zero offsets a | lowest rank (search) | best objective one "
        "rank lower "
        "| singular landings | ranks of the landings | largest family of landings |",
        "|---|---|---|---|---|---|---|---|",
    ]
    notes = []
    for name, (base, tip) in CHAINS.items():
        opts = _options(name)
        arm = Arm.from_urdf(opts[1], base=base, tip=tip)
        a = pages.stored(f"atlas-{name}", ATLASES[f"atlas-{name}"])
        r = run("lowest-rank", *opts)
        below = {s["k"]: s["best"] for s in r["searches"]}.get(6 - r["rank"] + 1)
        offsets = sum(1 for row in arm.dh if abs(row.a) > 0)
        top = a["unlisted_families"][0]
        ranks = ", ".join(f"{n} at {k}" for k, n in sorted(a["ranks"].items(), reverse=True))
        rows.append(
            f"| {name} | {arm.title.split(' (', 1)[1].split(', from')[0]} | {offsets} of {arm.nq} | "
            f"{r['rank']} "
            f"| {'-' if below is None else f'{below:.3g}'} | {a['singular']} of {a['samples']} | {ranks} "
            f"| {100 * top['fraction']:.0f}%: "
            f"{_sets(top['circuits'][:3])}{' ...' if len(top['circuits']) > 3 else ''} |"
        )
        generic = sum(f["count"] for f in a["unlisted_families"] if len(f["circuits"]) == 7)
        near = (
            f" The search for rank {r['rank'] - 1} came within {below:.1e} of zero without a verified "
            "landing:"
            f" rank {r['rank'] - 1} may well be reachable."
            if below is not None and below < 1e-3
            else ""
        )
        notes.append(
            f"- **{name}**: {100 * generic / a['singular']:.0f}% of the singular landings have all seven "
            "axes "
            f"in one linear complex and no smaller dependent set; the lowest rank found, {r['rank']}, at "
            f"circuits {_sets(r['circuits'])}.{near}"
        )
    return "\n".join(rows) + "\n\n" + "\n".join(notes)


def outputs() -> dict[Path, str]:
    return {PAGE: pages.render(PAGE, {"other-arms": table})}


def stale() -> list[str]:
    return pages.stale(outputs())


if __name__ == "__main__":
    raise SystemExit(pages.main(None, outputs, __doc__.splitlines()[0], Path(__file__).name))

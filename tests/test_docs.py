"""The docs stay in step with the code: the README's quick start and CI, the arm-angle page."""

from __future__ import annotations

import importlib.util
import json
import re
from pathlib import Path
from xml.etree import ElementTree

import numpy as np
import pytest

from yumi_pin import jacobian, kinematic_limitation
from yumi_pin.kinematics import singular_value_ratio
from yumi_pin.redundancy import arm_angle_geometry, augmented_jacobian
from yumi_pin.seed import paper_example

REPO = Path(__file__).resolve().parents[1]


def _quick_start() -> list[str]:
    text = (REPO / "README.md").read_text(encoding="utf-8")
    section = text.split("## Quick start", 1)[1].split("\n## ", 1)[0]
    return re.findall(r"```bash\n(.*?)\n```", section, flags=re.DOTALL)


def test_quick_start_is_two_commands():
    commands = _quick_start()
    assert len(commands) == 2
    assert all("\n" not in c for c in commands)
    assert commands[0].endswith("yumi-pin tables")
    assert "pytest" in commands[1]


def test_ci_runs_the_readme_test_command():
    ci = (REPO / ".ci" / "run").read_text(encoding="utf-8").splitlines()
    assert _quick_start()[1] in ci


def test_arm_angle_page_matches_the_code():
    # the tables and the figure are regenerated from the code and must equal the committed files
    assert _page_module("arm_angle_page").stale() == []


def test_arm_angle_figure_is_well_formed_svg():
    root = ElementTree.parse(REPO / "docs" / "arm-angle.svg").getroot()
    assert root.tag.endswith("svg")
    texts = "".join(el.text or "" for el in root.iter() if el.tag.endswith("text"))
    assert "psi (RobotStudio) = +19.58 deg" in texts and "phi (seed, Eq. 14) = -19.92 deg" in texts


def test_arm_angle_page_prose_numbers_come_from_the_code():
    text = (REPO / "docs" / "arm-angle.md").read_text(encoding="utf-8")
    pose6 = np.radians([104, -31, 1, -18, -55, 117, 69])
    g = arm_angle_geometry(pose6)
    assert f"by {np.degrees(np.arcsin(abs(g.e_sw @ g.h4))):.1f} deg at pose 6" in text
    assert f"`h4 . e0 = {g.h4[2]:.3f}`" in text
    fig4 = paper_example("Fig4").q
    distance = np.degrees(kinematic_limitation(fig4).distance)
    assert f"Fig. 4 pose, which ABB reports as a kinematic limitation, is {distance:.2f} deg" in text
    assert f"(singular-value ratio {singular_value_ratio(fig4):.1e})".replace("e-03", "e-3") in text
    aug = np.radians([0, -31.12, 61.30, -65.33, -132.67, -20.55, 0])
    s_j = np.linalg.svd(jacobian(aug), compute_uv=False)[-1]
    s_a = np.linalg.svd(augmented_jacobian(aug), compute_uv=False)[-1]
    assert (
        f"This model gives\n  {s_j:.2e} and {s_a:.1e}".replace("e-03", "e-3").replace("e-06", "e-6") in text
    )
    assert (
        f"with the linear rows divided by f, is {singular_value_ratio(aug):.1e}".replace("e-03", "e-3")
        in text
    )
    tilts = [arm_angle_geometry(np.radians([v] * 7)) for v in (0, 20, 30, -40, -80)]
    assert max(np.degrees(np.arcsin(abs(t.e_sw @ t.h4))) for t in tilts) <= 0.3


def _page_module(name: str):
    spec = importlib.util.spec_from_file_location(name, REPO / "docs" / f"{name}.py")
    module = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(module)
    return module


def test_classification_page_and_readme_match_the_code():
    assert _page_module("classification_page").stale() == []


def test_batch_page_and_readme_match_the_code_and_the_benchmark():
    assert _page_module("batch_page").stale() == []


def test_joint_order_section_of_the_readme_matches_the_code():
    # the seed/ABB table comes from the arm, the --abb example from running the command
    assert _page_module("joint_order_page").stale() == []


def test_readme_python_example_runs(tmp_path, monkeypatch):
    monkeypatch.chdir(tmp_path)  # the examples write files
    text = (REPO / "README.md").read_text(encoding="utf-8")
    blocks = re.findall(r"```python\n(.*?)\n```", text, flags=re.DOTALL)
    assert blocks
    for block in blocks:
        exec(compile(block, "README.md", "exec"), {})


def test_readme_images_exist_and_are_pngs():
    text = (REPO / "README.md").read_text(encoding="utf-8")
    images = re.findall(r"!\[[^\]]*\]\((docs/images/[^)]+\.png)\)", text)
    assert "docs/images/fig2c.png" in images and "docs/images/atlas-cases-yumi-iiwa.png" in images
    for image in images:
        assert (REPO / image).read_bytes()[:8] == b"\x89PNG\r\n\x1a\n", image


def test_seed_audit_and_readme_comparison_match_the_code():
    # runs every command of docs/seed-audit.md again (atlases, rank searches, escapes): about a minute
    assert _page_module("audit_page").stale() == []


def test_other_arms_page_matches_the_code():
    pytest.importorskip("example_robot_data")  # the robots extra; .ci/run installs it
    assert _page_module("other_arms_page").stale() == []


#: How far a count of an atlas (300 starts) may move when it is run again on another machine. Each
#: landing is a local solve, and a solve that wanders where sheets of the singular set cross ends
#: otherwise under another BLAS kernel: run here under the default kernel and under Prescott, the
#: counts moved by at most 4 of 300 (the iiwa's rank-4 landings, talos's). 3% of the starts is
#: twice that, and still far below the differences the pages draw conclusions from (90% of YuMi's
#: landings in none of the seed's cases; 0% of the iiwa's).
ATLAS_SCATTER = 0.03


@pytest.mark.parametrize("page", ["audit_page", "other_arms_page"])
def test_the_kept_atlases_are_what_the_code_finds(page):
    # the pages quote the atlases kept in docs/data (pages.stored); run again, each count is the same
    # within the scatter of the local solves, and the cases and families that are seen are the same
    if page == "other_arms_page":
        pytest.importorskip("example_robot_data")
    module = _page_module(page)
    for name, compute in module.ATLASES.items():
        kept = json.loads((REPO / "docs" / "data" / f"{name}.json").read_text(encoding="utf-8"))
        fresh = json.loads(json.dumps(compute()))  # string keys, as kept
        assert (fresh["arm"], fresh["samples"], fresh["seed"]) == (kept["arm"], kept["samples"], kept["seed"])
        most = ATLAS_SCATTER * kept["samples"]
        counts = {
            "landed": (kept["landed"], fresh["landed"]),
            "singular": (kept["singular"], fresh["singular"]),
            "unlisted": (kept["unlisted"], fresh["unlisted"]),
        }
        for rank in {*kept["ranks"], *fresh["ranks"]}:
            counts[f"rank {rank}"] = (kept["ranks"].get(rank, 0), fresh["ranks"].get(rank, 0))
        for case in {*kept["cases"], *fresh["cases"]}:
            counts[case] = (kept["cases"][case]["count"], fresh["cases"][case]["count"])
        moved = {k: v for k, v in counts.items() if abs(v[0] - v[1]) > most}
        assert not moved, f"{name}: kept, fresh counts {moved}"
        top = [(f["circuits"], f["rank"]) for f in kept["unlisted_families"][:1]]
        assert top == [(f["circuits"], f["rank"]) for f in fresh["unlisted_families"][:1]], name


def test_reliability_page_matches_the_code_and_the_last_long_run():
    # the bounds from the code's constants, the long run's figures from benchmarks/results/fuzz.json
    assert _page_module("reliability_page").stale() == []

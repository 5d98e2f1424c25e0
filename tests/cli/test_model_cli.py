"""``yumi-pin srdf`` and ``yumi-pin mjcf``: the files, their arms, and bad output paths."""

from __future__ import annotations

import tempfile
import xml.etree.ElementTree as ET

import pytest
from hypothesis import HealthCheck, given, settings
from hypothesis import strategies as st

from conftest import option_lists, run_main
from yumi_pin import IIWA, YUMI
from yumi_pin.cli import main
from yumi_pin.kinematics.model import srdf_path, urdf_path
from yumi_pin.kinematics.srdf import srdf_string


def run(capsys, *argv: str) -> tuple[int, str, str]:
    code = main(list(argv))
    out, err = capsys.readouterr()
    return code, out, err


@pytest.mark.parametrize("arm", [YUMI, IIWA], ids=lambda a: a.name)
def test_srdf_prints_and_writes_the_committed_file(capsys, tmp_path, arm):
    code, out, _ = run(capsys, "srdf", "--arm", arm.name)
    assert code == 0 and out == srdf_path(arm).read_text(encoding="utf-8")
    code, _, err = run(capsys, "srdf", "--arm", arm.name, "-o", str(tmp_path / "new" / "arm.srdf"))
    assert code == 0 and err.startswith("wrote ")
    assert (tmp_path / "new" / "arm.srdf").read_text(encoding="utf-8") == srdf_string(arm)


def test_srdf_of_a_urdf_chain(capsys):
    code, out, _ = run(capsys, "srdf", "--urdf", str(urdf_path(IIWA)))
    root = ET.fromstring(out)
    assert code == 0 and root.find("group_state") is None  # an imported chain has no reference posture
    assert root.findall("disable_collisions")


def test_mjcf_is_mujocos_model(capsys, tmp_path):
    mujoco = pytest.importorskip("mujoco")
    code, _, _ = run(capsys, "mjcf", "-o", str(tmp_path / "yumi.xml"))
    assert code == 0
    model = mujoco.MjModel.from_xml_path(str(tmp_path / "yumi.xml"))
    assert model.njnt == 7 and model.nkey == 1 and model.nexclude > 0
    assert {"tool0", "wcp"} <= {model.body(i).name for i in range(model.nbody)}
    code, out, _ = run(capsys, "mjcf", "--arm", "iiwa")
    assert code == 0 and out.startswith('<mujoco model="lbr_iiwa14_r820">')


@pytest.mark.parametrize("command", ["urdf", "srdf", "mjcf"])
@pytest.mark.parametrize(
    "where, message",
    [
        ("", "the output path is empty"),
        ("  ", "the output path is empty"),
        ("{tmp}", "it is a folder"),
        ("{file}/x.xml", "is a file, not a folder"),
        ("{tmp}/a\x00b", "cannot write"),
    ],
)
def test_bad_output_paths_are_named(capsys, tmp_path, command, where, message):
    (tmp_path / "f").write_text("x")
    target = where.format(tmp=tmp_path, file=tmp_path / "f")
    code, out, err = run(capsys, command, "-o", target)
    assert code == 2 and out == "" and message in err and err.count("\n") == 1


FUZZ = settings(
    max_examples=40,
    deadline=None,
    suppress_health_check=[HealthCheck.too_slow, HealthCheck.function_scoped_fixture],
)
junk = st.one_of(st.sampled_from(["", "-", "--", "\x00", "yumi,", "/", "-o"]), st.text(max_size=4))
OPTIONS = [
    ["--arm", st.sampled_from(["yumi", "iiwa", "kuka", ""])],
    ["--urdf", st.sampled_from([str(urdf_path(IIWA)), "missing.urdf", ""])],
    ["--tip", st.sampled_from(["tool0", "link_2", "nope"])],
    ["-o", st.sampled_from(["-", "", "/", "/dev/null/x"])],
]


@FUZZ
@given(command=st.sampled_from(["srdf", "mjcf"]), rest=option_lists(OPTIONS, junk))
def test_fuzz_srdf_and_mjcf(command, rest):
    with tempfile.TemporaryDirectory() as here:  # a junk -o lands here, not in the checkout
        code, out, text = run_main([command, *rest], here)
    assert code in (0, 2) and "Traceback" not in text, (rest, code, text)
    if code == 2:
        assert text.count("\n") == 1 and ": error: " in text, (rest, text)
    else:
        assert out.startswith(("<?xml", "<mujoco")) or text.startswith("wrote "), rest

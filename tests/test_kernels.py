"""The same answers on another machine: what the commands print does not hang on the last bit.

numpy's OpenBLAS picks its kernel by CPU, so the same wheel rounds differently on another machine.
``OPENBLAS_CORETYPE=Prescott`` forces another kernel on this one; each command here runs in a fresh
process under the machine's own kernel and under that one, and must print the same text. (The
whole suite also runs under Prescott in .ci/run.)
"""

from __future__ import annotations

import os
import subprocess
import sys

import numpy as np
import pytest

from yumi_pin import classify
from yumi_pin.kinematics import singular_value_ratio
from yumi_pin.seed import paper_examples, tables

#: Commands whose printed figures are all well above rounding, and one of each kind of pose: the
#: main job, an exactly singular pose, a rank-4 combination, an unlisted singular pose, a regular one
#: (ABB's kinematic limitation), the iiwa from a pose where its solve crosses two sheets of its
#: singular set (q4 = 0 and q6 = 0; it landed 40 deg away under one kernel and nowhere under the
#: other), the lowest-rank search, IK from a robtarget (its residuals are rounding), an escape.
COMMANDS = [
    ["tables"],
    ["classify", "30", "0", "30", "-90", "30", "0", "30"],
    ["classify", "30", "0", "99.09", "34.29", "-80.53", "0", "30"],
    ["classify", "30", "0", "100.28", "71.62", "10.92", "52.33", "30"],
    ["classify", "30", "-89.48", "17.32", "-62.73", "122", "80.72", "30"],
    ["classify", "--arm", "iiwa", "10", "-20", "30", "40", "50", "60", "70"],
    ["lowest-rank"],
    [
        "ik",
        "--robtarget",
        "[[-49.149448,-158.462179,269.592553],[0.34137,0.819901,0.392957,-0.238355],[-1,1,2,4],"
        "[8.149789,9E+09,9E+09,9E+09,9E+09,9E+09]]",
        "--rapid",
    ],
    ["escape", "30", "0", "100.28", "71.62", "10.92", "52.33", "30", "--no-jump"],
]
KERNELS = (None, "Prescott")


def _printed(argv: list[str], kernel: str | None) -> str:
    env = {k: v for k, v in os.environ.items() if k not in ("OPENBLAS_CORETYPE", "OPENBLAS_L2_SIZE")}
    if kernel is not None:
        env["OPENBLAS_CORETYPE"] = kernel
    done = subprocess.run(
        [sys.executable, "-m", "yumi_pin", *argv], capture_output=True, text=True, env=env, timeout=300
    )
    assert done.returncode == 0, done.stderr
    return done.stdout


@pytest.mark.parametrize("argv", COMMANDS, ids=lambda a: " ".join(a)[:48])
def test_another_blas_kernel_prints_the_same(argv):
    first, second = (_printed(argv, kernel) for kernel in KERNELS)
    assert first == second


def test_an_exactly_singular_example_has_ratio_zero():
    # A1a, A1b, B1a, B1b are exact as printed (two axes coincide): their ratio is rounding, 1e-17 or so
    # with digits that change with the kernel, and is reported as 0.0; the other examples are 1e-7 or
    # more and keep their value
    exact = {"A1a", "A1b", "B1a", "B1b"}
    for ex in paper_examples():
        ratio = singular_value_ratio(ex.q)
        assert (ratio == 0.0) == (ex.case in exact), ex.case
    rows = {r.case: r for r in tables()}
    assert rows["A1a"].sv_ratio == 0.0 and rows["A1c"].sv_ratio == pytest.approx(9.9e-5, rel=0.01)
    assert np.isfinite([r.sv_ratio for r in rows.values()]).all()


def test_a_reported_pose_has_no_rounding_for_a_zero():
    # the pose classified of the {A1a, A1b} combination has q2 = q6 = 0 exactly; the solve gives
    # q2 as -2.7e-17 deg or so, other digits on another kernel, and it is reported as 0.0
    c = classify(np.radians([30, 0, 30, -90, 30, 0, 30]))
    assert c.nearest[1] == 0.0 and c.nearest[5] == 0.0 and c.distance == 0.0
    assert not any(v == 0 and np.signbit(v) for v in c.nearest)  # no negative zero either

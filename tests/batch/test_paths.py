"""check_path on a path through a known singular pose of the seed and on one that avoids them."""

import math

import numpy as np
import pytest

import yumi_pin as y
from yumi_pin.batch import check_path
from yumi_pin.seed import paper_example

STEP = np.radians([5, 10, -8, 6, -5, 7, 3])


@pytest.fixture(scope="module")
def a2b() -> np.ndarray:
    return np.array(y.classify(paper_example("A2b").q).nearest)  # exactly singular, case A2b


def test_a_path_through_a2b_meets_it(a2b):
    s = np.linspace(0.0, 1.0, 81)
    q = (a2b + STEP) + (-2 * STEP) * s[:, None]  # sample 40 is the singular pose itself
    report = check_path(q, t=4 * s)
    assert report.meets_singularity and report.timed
    (seg,) = report.singular_segments
    assert seg.start <= 40 <= seg.stop and seg.closest == 40
    assert seg.distance < 1e-12 and "A2b" in seg.cases and seg.rank == 5
    # the segment is exactly the samples within the tolerance, pose by pose
    for i in range(seg.start - 2, seg.stop + 3):
        assert report.classification.singular[i] == y.classify(q[i]).singular
    # A2b is on ABB's third boundary (det J_-3 changes sign through it): configuration changes there
    assert any(c.start in (39, 40) for c in report.config_changes)
    i = 10
    expected = y.algorithmic_singularities(q[i]).measures
    for name, values in report.algorithmic.items():
        assert values[i] == pytest.approx(expected[name], nan_ok=True)
    assert report.config[i].tolist() == list(y.config_label(q[i]))
    assert report.arm_angle[i] == pytest.approx(y.arm_angle(q[i]))
    assert report.margins[i].tolist() == pytest.approx(np.minimum(q[i] - y.YUMI.lower, y.YUMI.upper - q[i]))
    d = report.to_dict()
    assert d["meets_singularity"] and d["singular_segments"][0]["t_closest"] == pytest.approx(2.0)
    assert len(d["sample_by_sample"]) == 81


def test_a_path_that_avoids_singular_poses():
    a = np.radians([10, -60, 40, -70, 40, 50, 0])
    b = np.radians([40, -40, 70, -50, 70, 70, 20])
    q = a + (b - a) * np.linspace(0, 1, 60)[:, None]
    report = check_path(q)
    assert not report.meets_singularity and not report.timed
    assert not any(y.classify(row).singular for row in q[::6])
    assert report.to_dict(samples=False)["singular_segments"] == []
    assert not report.arm_angle_jumps


def test_arm_angle_jumps_and_uncertified_steps(a2b):
    q = np.array([a2b + STEP, a2b - STEP, a2b + STEP])  # coarse: far beyond the clearance of its ends
    report = check_path(q, jump=math.radians(1.0))
    assert report.arm_angle_jumps and report.arm_angle_jumps[0].start == 0
    assert report.uncertified == ((0, 1), (1, 2))


@pytest.mark.parametrize(
    ("t", "message"),
    [
        ([0.0, 2.0, 1.0], r"t must not decrease: sample 2 \(1.0 s\) comes before sample 1"),
        ([0.0, math.nan, 1.0], "t must be finite"),
        ([0.0, 1.0], r"one time per sample \(3\)"),
    ],
)
def test_bad_times_are_refused(t, message):
    with pytest.raises(ValueError, match=message):
        check_path(np.zeros((3, 7)), t)
    with pytest.raises(ValueError, match="jump must be a non-negative number"):
        check_path(np.zeros((3, 7)), jump=-1)

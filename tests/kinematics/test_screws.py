"""Joint axes, the seed's closed-form screws (Eqs. 7-13) and the singular-value measure."""

from __future__ import annotations

import numpy as np
import pytest

from yumi_pin import YUMI, jacobian, joint_axes
from yumi_pin.kinematics import seed_screws, singular_value_ratio, singular_values
from yumi_pin.seed import paper_examples


def test_seed_screws_equal_pinocchio_at_1000_poses(random_poses):
    for q in random_poses(1000, full_circle=True):
        np.testing.assert_allclose(
            seed_screws(q), jacobian(q, "seed_F4", angular_first=True), rtol=0, atol=1e-12
        )


def test_seed_frame_f4_is_the_dh_frame_on_axis_4(random_poses):
    # Eq. (10) says S4 = [0 0 1 0 0 0]: the frame's z is axis 4, which is z3 in Table 1's indexing.
    assert dict(YUMI.frame_aliases)["seed_F4"] == 3  # the alias is the DH frame F3
    q = random_poses(1)[0]
    np.testing.assert_allclose(seed_screws(q)[:, 3], [0, 0, 1, 0, 0, 0], atol=1e-15)
    np.testing.assert_allclose(
        jacobian(q, "F3", angular_first=True), jacobian(q, "seed_F4", angular_first=True), atol=0
    )
    assert not np.allclose(seed_screws(q), jacobian(q, "F4", angular_first=True), atol=1e-3)


def test_joint_axes_are_the_jacobian_columns(random_poses):
    for q in random_poses(50, full_circle=True):
        axes = joint_axes(q)
        assert len(axes) == 7
        plucker = np.array([line.plucker for line in axes]).T
        np.testing.assert_allclose(plucker, jacobian(q, angular_first=True), rtol=0, atol=1e-12)
        in_f4 = np.array([line.plucker for line in joint_axes(q, "seed_F4")]).T
        np.testing.assert_allclose(in_f4, seed_screws(q), rtol=0, atol=1e-12)


def test_joint_axes_geometry(random_poses):
    q = random_poses(1)[0]
    dh = YUMI.dh_frames(q)
    for i, line in enumerate(joint_axes(q)):
        assert np.linalg.norm(line.direction) == pytest.approx(1.0)
        np.testing.assert_allclose(line.direction, dh[i][:3, 2], atol=1e-14)
        # the origin of F_{i-1} lies on axis i: its distance to the line is zero
        rel = dh[i][:3, 3] - line.point
        assert np.linalg.norm(np.cross(rel, line.direction)) < 1e-14
        np.testing.assert_allclose(line.moment, np.cross(line.point, line.direction))
    # L1 passes through the shoulder point S at height d on the base z axis
    s = joint_axes(q)[0].point
    np.testing.assert_allclose(s[:2], 0, atol=1e-15)
    assert s[2] == pytest.approx(dh[1][2, 3])


def test_singular_values_separate_examples_fig4_and_generic_poses(random_poses):
    examples = {ex.case: singular_value_ratio(ex.q) for ex in paper_examples()}
    fig4 = examples.pop("Fig4")
    generic = np.array([singular_value_ratio(q) for q in random_poses(200)])
    # docs/sources.md: examples ~1e-4 or less, Fig. 4 ~4e-3, a generic pose ~5e-2
    assert max(examples.values()) < 2e-4
    assert 2e-3 < fig4 < 8e-3
    assert np.median(generic) > 3e-2
    s = singular_values(paper_examples()[0].q)
    assert s.shape == (6,) and np.all(np.diff(s) <= 0)


def test_singular_value_ratio_does_not_depend_on_q1(random_poses):
    # q1 turns the whole arm about the base z axis, and the screws are about the base origin
    q = random_poses(1)[0]
    turned = q.copy()
    turned[0] += 1.0
    assert singular_value_ratio(turned) == pytest.approx(singular_value_ratio(q), rel=1e-10)


def test_generic_ratio_statistics_quoted_in_the_readme(random_poses):
    # README: median about 0.046, 5th to 95th percentile about 0.005 to 0.14 (2,000 poses)
    ratios = np.array([singular_value_ratio(q) for q in random_poses(2000)])
    p5, median, p95 = np.percentile(ratios, [5, 50, 95])
    assert 0.042 < median < 0.050
    assert 0.004 < p5 < 0.007
    assert 0.12 < p95 < 0.15

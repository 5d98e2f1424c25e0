"""The local nearest-point solver shared by classification and the configuration boundary."""

from __future__ import annotations

import numpy as np
import pytest

from yumi_pin.singularities import project
from yumi_pin.tolerances import MAX_STEP


def sphere(radius: float):
    def equations(x, _):
        return np.array([x @ x - radius**2]), 2 * x[None, :]

    return equations


def test_nearest_point_of_a_sphere(rng):
    for _ in range(20):
        q = rng.normal(size=7)
        sol = project(q, sphere(1.5))
        assert sol.converged and sol.residual < 1e-12
        np.testing.assert_allclose(sol.q, 1.5 * q / np.linalg.norm(q), atol=1e-8)
        assert sol.distance == pytest.approx(abs(np.linalg.norm(q) - 1.5), abs=1e-8)


def test_auxiliary_unknowns_move_freely():
    # the line x = t * d through the origin, with t unknown: the nearest point to q is (q . d) d
    d = np.ones(7) / np.sqrt(7)

    def on_line(x, u):
        f = x - u[0] * d
        return f, np.hstack([np.eye(7), -d[:, None]])

    q = np.arange(7.0)
    sol = project(q, on_line, [0.0])
    assert sol.converged
    np.testing.assert_allclose(sol.q, (q @ d) * d, atol=1e-9)
    assert sol.extra[0] == pytest.approx(q @ d, abs=1e-9)


def test_steps_are_capped_and_failure_is_reported():
    far = np.full(7, 10.0)
    sol = project(far, sphere(1.0), max_iter=3)
    assert not sol.converged and sol.iterations == 3
    assert np.linalg.norm(sol.q - far) <= 3 * MAX_STEP + 1e-12
    with pytest.raises(ValueError, match="7 joint values"):
        project([1.0, 2.0], sphere(1.0))


def test_stiff_auxiliary_unknowns_let_the_pose_do_the_work():
    # x = u * d: with u stiff the first steps move x towards the line, not u along it
    d = np.ones(7) / np.sqrt(7)

    def on_line(x, u):
        return x - u[0] * d, np.hstack([np.eye(7), -d[:, None]])

    q = np.arange(7.0)
    free = project(q, on_line, [0.0], max_iter=1)
    stiff = project(q, on_line, [0.0], max_iter=1, extra_weight=10.0)
    assert abs(stiff.extra[0]) < abs(free.extra[0])
    done = project(q, on_line, stiff.extra, start=stiff.q)
    assert done.converged and done.distance == pytest.approx(np.linalg.norm(q - (q @ d) * d), abs=1e-9)


def test_a_solve_that_creeps_on_the_set_is_accepted_on_its_residual():
    # |x|^4 = 0 has a quadruple root: Newton shrinks x by only a quarter a step, so its steps stay
    # above the step tolerance long after its residual is below 1e-9. The start is on an axis, so the
    # solve stays on it exactly (from (0.01, ..., 0.01) the motion across the diagonal is unstable,
    # and the rounding of one machine decided whether the residual was below 1e-9 after 30 steps)
    def double_root(x, _):
        return np.array([(x @ x) ** 2]), 4 * (x @ x) * x[None, :]

    q = np.zeros(7)
    q[0] = 0.01
    strict = project(q, double_root, max_iter=30)
    assert not strict.converged
    accepted = project(q, double_root, max_iter=30, stall_f_tol=1e-9)
    assert accepted.converged and accepted.stalled and accepted.residual < 1e-9

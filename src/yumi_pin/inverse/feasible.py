"""Why a pose has no inverse-kinematics solution at an arm angle, and the nearest arm angle that has one.

:func:`nearest_feasible` walks the arm angle out from the one asked for, both ways in steps of
:data:`MAP_STEP`, to the first with a solution, and places its edge by bisection (:func:`edge`, which
the arm-angle map uses for its intervals too). Angles in radians.
"""

from __future__ import annotations

import math

from yumi_pin.inverse.inputs import Prepared, Problem
from yumi_pin.inverse.search import wrap
from yumi_pin.inverse.solver import solve

__all__ = ["EDGE_BISECTIONS", "MAP_STEP", "edge", "nearest_feasible"]

#: The default sweep step of the arm angle (rad), and bisection steps that place an interval's ends.
MAP_STEP = math.radians(2.0)
EDGE_BISECTIONS = 14


def edge(p: Problem, prep: Prepared, config, inside: float, outside: float) -> float:
    """Bisect between a feasible and an infeasible arm angle of ``config`` (None: any): the last
    feasible one."""
    for _ in range(EDGE_BISECTIONS):
        mid = inside + 0.5 * (outside - inside)
        found = solve(p, prep, float(wrap(mid)))
        if any(config is None or tuple(s.config) == tuple(config) for s in found):
            inside = mid
        else:
            outside = mid
    return inside


def nearest_feasible(p: Problem, prep: Prepared) -> tuple[str, float | None]:
    """Why :func:`yumi_pin.ik` found nothing, and the nearest arm angle with a solution (or None)."""
    where = (" with configuration " + str(p.config) if p.config else "") + (
        " within the joint limits" if p.within_limits else ""
    )
    s, g, far = prep.structure, prep.grid, prep.far
    if g is None:
        return (
            f"the pose is out of reach: its wrist centre point is {far * 1e3:.4g} mm from the shoulder, "
            f"the arm reaches {s.reach * 1e3:.1f} mm at most"
        ), None
    limits = " within the joint limits" if p.within_limits else ""
    if not g.valid.any():
        return f"the pose is out of reach{limits}: no joint values put tool0 there", None
    # walk out from the arm angle asked for, both ways, to the first one with a solution
    n = math.ceil(math.pi / MAP_STEP)
    for k in range(1, n + 1):
        edges = []
        for sign in (1.0, -1.0):  # both sides at this distance: the nearer edge wins
            psi = p.psi + sign * k * MAP_STEP
            if solve(p, prep, float(wrap(psi))):
                edges.append(edge(p, prep, p.config, psi, psi - sign * MAP_STEP))
        if edges:
            nearest = float(wrap(min(edges, key=lambda e: abs(e - p.psi))))
            return (
                f"no solution{where} at arm angle {round(math.degrees(p.psi), 4) + 0.0:.4f} deg; the "
                f"nearest arm angle with one is {round(math.degrees(nearest), 4) + 0.0:.4f} deg",
                nearest,
            )
    if p.config is None:
        return f"the pose is out of reach{limits}: it has no solution at any arm angle", None
    return f"the pose has no solution{where} at any arm angle", None

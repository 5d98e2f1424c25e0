"""Pairs of an arm's links for collision checking: all of them, and those never worth checking.

The disabled pairs are computed the way MoveIt's setup assistant computes them: links next to each
other on the chain, or with only links without collision shapes between them (``Adjacent``), pairs
that collide at the reference posture (``Default``), in every sampled pose (``Always``) or in none
(``Never``) of a large sample of poses drawn uniformly within the joint limits. What is left are
the pairs that collide at some poses and not at others: the ones worth checking. For the shipped
arms the result is committed as an SRDF beside the URDF (``urdf/<arm>.srdf``,
:mod:`yumi_pin.kinematics.srdf`), which :mod:`yumi_pin.kinematics.collision` reads.
"""

from __future__ import annotations

import itertools
from dataclasses import dataclass

import numpy as np
import pinocchio as pin

from yumi_pin.arms import Arm, resolve, urdf_string
from yumi_pin.kinematics.model import arm_model
from yumi_pin.validation import whole

__all__ = [
    "MAX_SAMPLES",
    "SAMPLES",
    "DisabledPair",
    "add_pairs",
    "colliding",
    "disabled_pairs",
    "geometry_of",
    "link_pairs",
]

#: Poses sampled within the limits to find the pairs that never (or always) collide: MoveIt's
#: setup assistant's default.
SAMPLES: int = 10_000
#: The most poses :func:`disabled_pairs` samples: 10 million take about 20 minutes.
MAX_SAMPLES = 10_000_000


@dataclass(frozen=True)
class DisabledPair:
    """A pair of links the SRDF leaves unchecked and why: ``Adjacent``, ``Default``, ``Always`` or
    ``Never`` (MoveIt's reasons)."""

    link1: str
    link2: str
    reason: str


def geometry_of(arm: Arm, model: pin.Model) -> pin.GeometryModel:
    """A new GeometryModel of the arm's collision shapes (its generated URDF) for ``model``."""
    return pin.buildGeomFromUrdfString(model, urdf_string(arm), pin.GeometryType.COLLISION)


def _link(model: pin.Model, geometry: pin.GeometryModel, index: int) -> str:
    return model.frames[geometry.geometryObjects[index].parentFrame].name


def link_pairs(arm: Arm | None = None) -> tuple[tuple[str, str], ...]:
    """Every pair of links that carry collision shapes, in chain order (base first)."""
    arm = resolve(arm)
    model = arm_model(arm)
    geometry = geometry_of(arm, model)
    order = {name: i for i, name in enumerate((arm.base_link, *arm.link_names))}
    links = sorted({_link(model, geometry, k) for k in range(geometry.ngeoms)}, key=order.__getitem__)
    return tuple(itertools.combinations(links, 2))


def add_pairs(model: pin.Model, geometry: pin.GeometryModel, pairs: set[frozenset[str]]) -> None:
    """A collision pair in ``geometry`` for every two shapes whose links form one of ``pairs``."""
    for a, b in itertools.combinations(range(geometry.ngeoms), 2):
        if frozenset((_link(model, geometry, a), _link(model, geometry, b))) in pairs:
            geometry.addCollisionPair(pin.CollisionPair(a, b))


def colliding(model, data, geometry, geometry_data, q) -> set[frozenset[str]]:
    """The pairs of links in collision at q (rad), over ``geometry``'s collision pairs."""
    pin.computeCollisions(model, data, geometry, geometry_data, q, False)
    out = set()
    for k, result in enumerate(geometry_data.collisionResults):
        if result.isCollision():
            pair = geometry.collisionPairs[k]
            out.add(frozenset((_link(model, geometry, pair.first), _link(model, geometry, pair.second))))
    return out


def disabled_pairs(arm: Arm | None = None, samples: int = SAMPLES, seed: int = 0) -> tuple[DisabledPair, ...]:
    """The pairs of links not worth checking, computed as MoveIt's setup assistant does (see the
    module docstring): ``samples`` poses drawn uniformly within the limits from ``seed``. Takes
    about a second per 10,000 samples; deterministic for a given ``seed``. Chain order, base first.
    """
    arm = resolve(arm)
    samples = whole(samples, "samples", 1, MAX_SAMPLES)
    seed = whole(seed, "seed", 0, 2**63 - 1)
    model = arm_model(arm)
    data = model.createData()
    geometry = geometry_of(arm, model)
    pairs = link_pairs(arm)
    # as MoveIt: links are adjacent when only links without collision shapes lie between them
    shaped = [name for name in (arm.base_link, *arm.link_names) if any(name in p for p in pairs)]
    adjacent = {frozenset(p) for p in itertools.pairwise(shaped)}
    reasons: dict[frozenset[str], str] = {frozenset(p): "Adjacent" for p in pairs if frozenset(p) in adjacent}
    add_pairs(model, geometry, {frozenset(p) for p in pairs} - set(reasons))
    geometry_data = geometry.createData()
    if arm.reference_posture is not None:
        for p in colliding(model, data, geometry, geometry_data, np.array(arm.reference_posture)):
            reasons[p] = "Default"
    counts = dict.fromkeys((frozenset(p) for p in pairs if frozenset(p) not in reasons), 0)
    rng = np.random.default_rng(seed)
    lower, upper = arm.lower, arm.upper
    for _ in range(samples):
        for p in colliding(model, data, geometry, geometry_data, rng.uniform(lower, upper)):
            if p in counts:
                counts[p] += 1
    for p, n in counts.items():
        if n == 0:
            reasons[p] = "Never"
        elif n == samples:
            reasons[p] = "Always"
    return tuple(DisabledPair(*p, reasons[frozenset(p)]) for p in pairs if frozenset(p) in reasons)

"""Self-collision of an arm with Pinocchio's collision API (coal): its primitive collision shapes
(the generated URDF's ``<collision>`` elements, :mod:`yumi_pin.arms.urdf`) and the pairs of links
that are never checked, the SRDF's ``disable_collisions``.

The disabled pairs are computed the way MoveIt's setup assistant computes them: links next to each
other on the chain, or with only links without collision shapes between them (``Adjacent``), pairs
that collide at the reference posture (``Default``), in every sampled pose (``Always``) or in none
(``Never``) of a large sample of poses drawn uniformly within the joint limits. What is left are
the pairs that collide at some poses and not at others: the ones worth checking. For the shipped
arms the result is committed as an SRDF beside the URDF
(``urdf/<arm>.srdf``, :mod:`yumi_pin.kinematics.srdf`) and read from there.

Who owns what: :func:`collision_model` returns a new GeometryModel for the caller; the one
:func:`self_collision` uses is built once per arm (under a lock) and never changed, and each call
pairs it with a GeometryData of its own, so any number of threads may call it.
"""

from __future__ import annotations

import itertools
from dataclasses import dataclass

import numpy as np
import pinocchio as pin

from yumi_pin.arms import Arm, resolve, urdf_string
from yumi_pin.kinematics.model import arm_model, memo
from yumi_pin.kinematics.stacked import is_stack, joint_stack
from yumi_pin.validation import joint_vector, whole

__all__ = [
    "SAMPLES",
    "DisabledPair",
    "checked_pairs",
    "collision_model",
    "disabled_pairs",
    "link_pairs",
    "self_collision",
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


def _geometry(arm: Arm, model: pin.Model) -> pin.GeometryModel:
    return pin.buildGeomFromUrdfString(model, urdf_string(arm), pin.GeometryType.COLLISION)


def _link(model: pin.Model, geometry: pin.GeometryModel, index: int) -> str:
    return model.frames[geometry.geometryObjects[index].parentFrame].name


def link_pairs(arm: Arm | None = None) -> tuple[tuple[str, str], ...]:
    """Every pair of links that carry collision shapes, in chain order (base first)."""
    arm = resolve(arm)
    model = arm_model(arm)
    geometry = _geometry(arm, model)
    order = {name: i for i, name in enumerate((arm.base_link, *arm.link_names))}
    links = sorted({_link(model, geometry, k) for k in range(geometry.ngeoms)}, key=order.__getitem__)
    return tuple(itertools.combinations(links, 2))


def checked_pairs(arm: Arm | None = None) -> tuple[tuple[str, str], ...]:
    """The pairs of links :func:`self_collision` checks: :func:`link_pairs` but the SRDF's disabled
    ones, in chain order."""
    arm = resolve(arm)
    from yumi_pin.kinematics.srdf import read_disabled_pairs  # srdf imports this module

    off = {frozenset((d.link1, d.link2)) for d in read_disabled_pairs(arm)}
    return tuple(p for p in link_pairs(arm) if frozenset(p) not in off)


def _add_pairs(model: pin.Model, geometry: pin.GeometryModel, pairs: set[frozenset[str]]) -> None:
    for a, b in itertools.combinations(range(geometry.ngeoms), 2):
        if frozenset((_link(model, geometry, a), _link(model, geometry, b))) in pairs:
            geometry.addCollisionPair(pin.CollisionPair(a, b))


def _colliding(model, data, geometry, geometry_data, q) -> set[frozenset[str]]:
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
    geometry = _geometry(arm, model)
    pairs = link_pairs(arm)
    # as MoveIt: links are adjacent when only links without collision shapes lie between them
    shaped = [name for name in (arm.base_link, *arm.link_names) if any(name in p for p in pairs)]
    adjacent = {frozenset(p) for p in itertools.pairwise(shaped)}
    reasons: dict[frozenset[str], str] = {frozenset(p): "Adjacent" for p in pairs if frozenset(p) in adjacent}
    _add_pairs(model, geometry, {frozenset(p) for p in pairs} - set(reasons))
    geometry_data = geometry.createData()
    if arm.reference_posture is not None:
        for p in _colliding(model, data, geometry, geometry_data, np.array(arm.reference_posture)):
            reasons[p] = "Default"
    counts = dict.fromkeys((frozenset(p) for p in pairs if frozenset(p) not in reasons), 0)
    rng = np.random.default_rng(seed)
    lower, upper = arm.lower, arm.upper
    for _ in range(samples):
        for p in _colliding(model, data, geometry, geometry_data, rng.uniform(lower, upper)):
            if p in counts:
                counts[p] += 1
    for p, n in counts.items():
        if n == 0:
            reasons[p] = "Never"
        elif n == samples:
            reasons[p] = "Always"
    return tuple(DisabledPair(*p, reasons[frozenset(p)]) for p in pairs if frozenset(p) in reasons)


def collision_model(
    arm: Arm | None = None, disabled: tuple[DisabledPair, ...] | None = None
) -> pin.GeometryModel:
    """A new GeometryModel of ``arm``'s collision shapes, for :func:`arm_model`'s model (or any model
    built from the same URDF), with a collision pair for every two shapes on links that are not in
    ``disabled`` (default: the arm's committed SRDF, else :func:`disabled_pairs` computed)."""
    arm = resolve(arm)
    if disabled is None:
        from yumi_pin.kinematics.srdf import read_disabled_pairs  # srdf imports this module

        disabled = read_disabled_pairs(arm)
    model = arm_model(arm)
    geometry = _geometry(arm, model)
    off = {frozenset((d.link1, d.link2)) for d in disabled}
    _add_pairs(model, geometry, {frozenset(p) for p in link_pairs(arm)} - off)
    return geometry


def _shared(arm: Arm) -> pin.GeometryModel:
    return memo(arm, "_collision_model", collision_model)


Pairs = tuple[tuple[str, str], ...]


def self_collision(q: np.typing.ArrayLike, arm: Arm | None = None) -> Pairs | list[Pairs]:
    """The pairs of links whose collision shapes overlap at ``q`` (rad, chain order), among the
    pairs the SRDF checks: a tuple of ``(link, link)`` names, each pair and the tuple in chain order
    (base first), empty when none does. For an (N, n) stack of poses, a list of N such tuples.

    ``q`` is taken as given, within the limits or not. The shapes are primitives (cylinders on the
    links' bars, cut back at the joints: :mod:`yumi_pin.arms.urdf`), so a pair found is a warning
    that the real links come close, not a measurement of the real arm.
    """
    arm = resolve(arm)
    poses = joint_stack(q, arm) if is_stack(q) else joint_vector(q, arm.nq)[None, :]
    model, geometry = arm_model(arm), _shared(arm)
    data, geometry_data = model.createData(), geometry.createData()
    order = {name: i for i, name in enumerate((arm.base_link, *arm.link_names))}
    out = []
    for pose in poses:
        found = (
            tuple(sorted(p, key=order.__getitem__))
            for p in _colliding(model, data, geometry, geometry_data, pose)
        )
        out.append(tuple(sorted(found, key=lambda p: (order[p[0]], order[p[1]]))))
    return out if is_stack(q) else out[0]

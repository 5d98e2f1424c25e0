"""Self-collision of an arm with Pinocchio's collision API (coal): its primitive collision shapes
(the generated URDF's ``<collision>`` elements, :mod:`yumi_pin.arms.urdf`) and the pairs of links
that are never checked, the SRDF's ``disable_collisions`` (:mod:`yumi_pin.kinematics.link_pairs`
computes them; for the shipped arms they are read from the committed SRDF,
:func:`yumi_pin.kinematics.srdf.read_disabled_pairs`).

Who owns what: :func:`collision_model` returns a new GeometryModel for the caller; the one
:func:`self_collision` uses is built once per arm (under a lock) and never changed, and each call
pairs it with a GeometryData of its own, so any number of threads may call it.
"""

from __future__ import annotations

import numpy as np
import pinocchio as pin

from yumi_pin.arms import Arm, resolve
from yumi_pin.kinematics.link_pairs import DisabledPair, add_pairs, colliding, geometry_of, link_pairs
from yumi_pin.kinematics.model import arm_model, memo
from yumi_pin.kinematics.srdf import read_disabled_pairs
from yumi_pin.kinematics.stacked import is_stack, joint_stack
from yumi_pin.validation import joint_vector

__all__ = ["checked_pairs", "collision_model", "self_collision"]


def checked_pairs(arm: Arm | None = None) -> tuple[tuple[str, str], ...]:
    """The pairs of links :func:`self_collision` checks: :func:`link_pairs` but the SRDF's disabled
    ones, in chain order."""
    arm = resolve(arm)
    off = {frozenset((d.link1, d.link2)) for d in read_disabled_pairs(arm)}
    return tuple(p for p in link_pairs(arm) if frozenset(p) not in off)


def collision_model(
    arm: Arm | None = None, disabled: tuple[DisabledPair, ...] | None = None
) -> pin.GeometryModel:
    """A new GeometryModel of ``arm``'s collision shapes, for :func:`arm_model`'s model (or any model
    built from the same URDF), with a collision pair for every two shapes on links that are not in
    ``disabled`` (default: the arm's committed SRDF, else :func:`disabled_pairs` computed)."""
    arm = resolve(arm)
    if disabled is None:
        disabled = read_disabled_pairs(arm)
    model = arm_model(arm)
    geometry = geometry_of(arm, model)
    off = {frozenset((d.link1, d.link2)) for d in disabled}
    add_pairs(model, geometry, {frozenset(p) for p in link_pairs(arm)} - off)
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
            for p in colliding(model, data, geometry, geometry_data, pose)
        )
        out.append(tuple(sorted(found, key=lambda p: (order[p[0]], order[p[1]]))))
    return out if is_stack(q) else out[0]

"""The atlas of an arm's singular set: random starts projected onto it and classified
(:func:`atlas`), and 2-D joint-space slices coloured by the distance to it (:func:`joint_slice`)."""

from __future__ import annotations

from yumi_pin.atlas.sampling import Atlas, CaseCount, Family, atlas, landings, starts
from yumi_pin.atlas.slices import UNLISTED, JointSlice, default_slices, joint_slice

__all__ = [
    "UNLISTED",
    "Atlas",
    "CaseCount",
    "Family",
    "JointSlice",
    "atlas",
    "default_slices",
    "joint_slice",
    "landings",
    "starts",
]

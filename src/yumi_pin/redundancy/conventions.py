"""The arm angle's conventions and reference directions, by name: what the per-pose and the stacked
arm angle (:mod:`yumi_pin.redundancy.arm_angles`, :mod:`yumi_pin.redundancy.stacked`) both read."""

from __future__ import annotations

import numpy as np
from numpy.typing import ArrayLike

from yumi_pin.errors import InputError
from yumi_pin.validation import direction
from yumi_pin.vocabulary import Convention, Reference

__all__ = ["CONVENTIONS", "REFERENCES", "convention_of", "is_axis1", "reference_direction"]

#: The two conventions.
CONVENTIONS: tuple[Convention, ...] = tuple(Convention)

#: Named reference directions (base-frame unit vectors; the world frame is the base frame, and
#: joint axis 1 is the base z).
REFERENCES: dict[Reference, tuple[float, float, float]] = {
    Reference.Z: (0.0, 0.0, 1.0),
    Reference.Y: (0.0, 1.0, 0.0),
    Reference.AXIS1: (0.0, 0.0, 1.0),
}


def reference_direction(reference: str | ArrayLike) -> np.ndarray:
    """The unit reference direction ``e_r`` (base frame): ``"z"``, ``"y"``, ``"axis1"`` or a 3-vector."""
    if isinstance(reference, str):
        try:
            return np.array(REFERENCES[Reference(reference)])
        except ValueError:
            raise InputError(
                f"unknown reference {reference!r}; use one of z, y, axis1 or a 3-vector"
            ) from None
    return direction(reference, "a reference direction")


def convention_of(convention: str) -> Convention:
    """``convention`` as a :class:`Convention`; ``ValueError`` naming it otherwise."""
    try:
        return Convention(convention)
    except ValueError:
        raise InputError(f"unknown arm-angle convention {convention!r}; use 'abb' or 'seed'") from None


def is_axis1(reference: str | ArrayLike) -> bool:
    """Whether ``reference`` names joint axis 1 (the seed's own reference for Eq. 15)."""
    return isinstance(reference, str) and reference == Reference.AXIS1

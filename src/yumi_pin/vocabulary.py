"""The package's vocabulary as enums: line relations, arm-angle conventions and reference
directions, algorithmic singularities.

Each member *is* its string (``str`` subclass, equal to and hashed like its value), so the API
still accepts plain strings (``arm_angle(q, "seed")``), results compare equal to them
(``relation.kind == "coincident"``) and serialise to them in JSON. ``text`` is the wording the
seed (or RobotStudio) uses, for display.
"""

from __future__ import annotations

from enum import Enum

from yumi_pin.errors import InputError

__all__ = ["AlgorithmicName", "Convention", "Reference", "RelationKind", "Vocabulary"]


class Vocabulary(str, Enum):
    """Base of the enums: a member is its value, as a string."""

    def __str__(self) -> str:
        return self.value

    def __format__(self, spec: str) -> str:
        return format(self.value, spec)

    __hash__ = str.__hash__

    @classmethod
    def parse(cls, value: object, what: str) -> Vocabulary:
        """The member equal to ``value`` (a member or its string); ``ValueError`` naming ``what``."""
        try:
            return cls(value)
        except ValueError:
            choices = ", ".join(repr(m.value) for m in cls)
            raise InputError(f"unknown {what} {value!r}; use one of {choices}") from None

    @property
    def text(self) -> str:
        """Display text (the seed's words, or RobotStudio's)."""
        return _TEXT.get(self, self.value)


class RelationKind(Vocabulary):
    """How a set of dependent lines lies (Grassmann line geometry; the seed, Section 3)."""

    COINCIDENT = "coincident"
    PARALLEL = "parallel and coplanar"
    CONCURRENT = "concurrent and coplanar"
    COPLANAR = "coplanar"
    PENCILS = "two planar pencils with a common line"
    REGULUS = "belong to a regulus"
    CONGRUENCE = "concurrent with two skew lines"
    BUNDLE_PLANE = "through one point or in one plane through it"  # a degenerate congruence (the iiwa)
    COMPLEX = "belong to a linear complex"
    DEPENDENT = "dependent"  # none of the above was recognised (numerically degenerate)


class Convention(Vocabulary):
    """The arm-angle conventions: RobotStudio's and the seed's Eqs. (14)-(15)."""

    ABB = "abb"
    SEED = "seed"


class Reference(Vocabulary):
    """Named arm-angle reference directions (a 3-vector is accepted too)."""

    Z = "z"
    Y = "y"
    AXIS1 = "axis1"


class AlgorithmicName(Vocabulary):
    """The algorithmic singularities :func:`yumi_pin.algorithmic_singularities` reports, in its order."""

    SHOULDER = "shoulder"
    WRIST = "wrist"
    AUGMENTATION = "augmentation"
    REPRESENTATION = "representation"


_TEXT = {
    Convention.ABB: "RobotStudio's (ABB)",
    Convention.SEED: "the seed's Eq. (14)",
    Reference.Z: "world z",
    Reference.Y: "world y",
    Reference.AXIS1: "joint axis 1",
    AlgorithmicName.SHOULDER: "shoulder algorithmic singularity (the shoulder joint at 0: two axes coincide)",
    AlgorithmicName.WRIST: "wrist algorithmic singularity (the wrist joint at 0: two axes coincide)",
    AlgorithmicName.AUGMENTATION: "augmentation singularity ([J; d psi/dq] singular with J of full rank)",
    AlgorithmicName.REPRESENTATION: "representation singularity (the arm angle is undefined)",
}

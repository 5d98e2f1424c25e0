"""The seed's example poses (Tables 2 and 3, category C, Fig. 4), shipped as package data.

The joint values are those printed in the seed, in degrees to 0.01 deg, so a listed singular pose
is only close to an exactly singular one. ``q`` gives them in radians. They are poses of YuMi
(:data:`yumi_pin.YUMI`).
"""

from __future__ import annotations

import csv
from dataclasses import dataclass
from functools import lru_cache
from importlib import resources

import numpy as np

from yumi_pin.arms import YUMI
from yumi_pin.errors import InputError

__all__ = ["UNLISTED_SINGULAR_DEG", "PaperExample", "paper_example", "paper_examples"]

#: Exactly singular poses within the joint limits that are in none of the seed's cases (degrees,
#: seed order): ``"generic"`` has q2 and q6 far from zero and only six-screw circuits (found by
#: minimising the smallest singular value of J from random starts; docs/sources.md);
#: ``"q2_zero"`` has L1 = L3 but no second circuit of the seed's category A (found by solving
#: det J_-3 = 0 over q4 with the other joints drawn at random).
UNLISTED_SINGULAR_DEG: dict[str, tuple[float, ...]] = {
    "generic": (17.19, -21.555996, 38.482919, -71.083394, -44.610071, -32.044004, 28.65),
    "q2_zero": (30.0, 0.0, 41.074771, -68.834244, 6.606213, 61.802507, 30.0),
}

_RESOURCE = "paper_examples.csv"


@dataclass(frozen=True)
class PaperExample:
    """One example pose of the seed.

    ``case`` is the seed's label (``"A1a"`` .. ``"B4c"``, ``"C"``, or ``"Fig4"``), ``category``
    ``"A"``, ``"B"``, ``"C"`` or ``"none"``, ``rank`` the rank of J the seed states, ``q_deg`` the
    printed joint values (degrees, seed order) and ``condition`` the seed's second condition.
    """

    case: str
    category: str
    rank: int
    q_deg: tuple[float, ...]
    condition: str

    @property
    def q(self) -> np.ndarray:
        """Joint values in radians."""
        return np.radians(self.q_deg)

    @property
    def singular(self) -> bool:
        """Whether the seed lists this pose as a kinematic singularity (rank < 6)."""
        return self.rank < 6


@lru_cache(maxsize=1)
def paper_examples() -> tuple[PaperExample, ...]:
    """All example poses, in the order of the seed's tables."""
    text = resources.files(__package__).joinpath("data", _RESOURCE).read_text(encoding="utf-8")
    rows = []
    for line, row in enumerate(csv.DictReader(text.splitlines()), start=2):
        try:
            q_deg = tuple(float(row[f"q{i}_deg"]) for i in range(1, YUMI.nq + 1))
            rows.append(
                PaperExample(
                    case=row["case"],
                    category=row["category"],
                    rank=int(row["rank"]),
                    q_deg=q_deg,
                    condition=row["second_condition"],
                )
            )
        except (KeyError, TypeError, ValueError) as exc:
            raise InputError(f"{_RESOURCE}, line {line}: malformed row ({exc})") from None
    return tuple(rows)


def paper_example(case: str) -> PaperExample:
    """The example of ``case`` (e.g. ``"A2a"``, ``"C"``, ``"Fig4"``); case-insensitive."""
    if not isinstance(case, str):
        raise InputError(f"case must be a case label such as 'A2a' (a str), got {case!r:.60}")
    for example in paper_examples():
        if example.case.lower() == case.lower():
            return example
    known = ", ".join(e.case for e in paper_examples())
    raise InputError(f"no example pose for case {case!r}; the seed's cases are: {known}")

"""Reproduction of the seed's example tables (Tables 2-3, category C, Fig. 4): the main job."""

from __future__ import annotations

from dataclasses import asdict, dataclass

from yumi_pin.examples import paper_examples
from yumi_pin.screws import singular_value_ratio

__all__ = ["TableRow", "tables"]


@dataclass(frozen=True)
class TableRow:
    """One example pose with what the seed says of it and what the model computes.

    ``sv_ratio`` is the smallest over the largest singular value of J (screws about the base
    origin, linear rows divided by the forearm length f): ~0 at a singularity.
    """

    case: str
    category: str
    seed_rank: int
    condition: str
    q_deg: tuple[float, ...]
    sv_ratio: float

    def to_dict(self) -> dict:
        return asdict(self)


def tables() -> list[TableRow]:
    """One :class:`TableRow` per example pose of the seed, in the seed's order."""
    return [
        TableRow(
            case=ex.case,
            category=ex.category,
            seed_rank=ex.rank,
            condition=ex.condition,
            q_deg=ex.q_deg,
            sv_ratio=singular_value_ratio(ex.q),
        )
        for ex in paper_examples()
    ]

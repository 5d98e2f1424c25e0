"""An arm's catalogue of singularity cases, as data: each case is a set of circuits.

A *circuit* is a minimal linearly dependent set of joint screws (1-based joint numbers). A case
holds at a pose when all of its circuits are circuits there (the seed, Section 3: category A needs
{1, 3}, category B {5, 7}, and each case of Tables 2-3 adds one more). Two cases with the same
circuits are *twins* (the seed's A1b and B1b): the catalogue names one of them the primary, the
other says ``twin`` of it; both are reported, the analysis searches the primary only.

A catalogue is read from a CSV table with the columns ``case, category, circuits, kinds, twin,
source``: ``circuits`` and ``kinds`` list one entry per circuit separated by ``;`` (joint numbers
separated by spaces; kinds in the words of :class:`yumi_pin.vocabulary.RelationKind`).
"""

from __future__ import annotations

import csv
from collections.abc import Iterable, Iterator
from dataclasses import dataclass

from yumi_pin.errors import InputError, UnknownNameError
from yumi_pin.vocabulary import RelationKind

__all__ = ["Case", "CaseCatalogue"]

_COLUMNS = ("case", "category", "circuits", "kinds", "twin", "source")


@dataclass(frozen=True)
class Case:
    """One singularity case of an arm's catalogue.

    ``name`` (e.g. ``"A2a"``), ``category`` (``"A"``), ``circuits`` (tuple of sorted joint-number
    tuples), ``kinds`` (the line relation of each circuit, :class:`RelationKind`), ``twin`` (the
    primary case with the same circuits, or None) and ``source`` (where the case is defined, e.g.
    ``"Table 2"``).
    """

    name: str
    category: str
    circuits: tuple[tuple[int, ...], ...]
    kinds: tuple[RelationKind, ...]
    twin: str | None = None
    source: str = ""

    def holds(self, found: Iterable[tuple[int, ...]]) -> bool:
        """True when every circuit of the case is among ``found`` (1-based joint tuples)."""
        have = {tuple(sorted(c)) for c in found}
        return all(c in have for c in self.circuits)


@dataclass(frozen=True)
class CaseCatalogue:
    """The cases of an arm, in order (a tuple of :class:`Case`), with lookups."""

    cases: tuple[Case, ...]

    def __post_init__(self) -> None:
        names = [c.name for c in self.cases]
        if len(set(names)) != len(names):
            raise InputError("a catalogue names each case once")
        for c in self.cases:
            if c.twin is not None and (
                c.twin not in names or set(self.get(c.twin).circuits) != set(c.circuits)
            ):
                raise InputError(f"case {c.name}: its twin {c.twin!r} must be a case with the same circuits")

    def __iter__(self) -> Iterator[Case]:
        return iter(self.cases)

    def __len__(self) -> int:
        return len(self.cases)

    def __contains__(self, name: object) -> bool:
        return any(c.name == name for c in self.cases)

    def get(self, name: str) -> Case:
        """The case called ``name``; ``KeyError`` if there is none."""
        for c in self.cases:
            if c.name == name:
                return c
        raise UnknownNameError(name)

    @property
    def names(self) -> tuple[str, ...]:
        return tuple(c.name for c in self.cases)

    @property
    def primaries(self) -> tuple[Case, ...]:
        """The cases that are nobody's twin: the ones a search needs to try."""
        return tuple(c for c in self.cases if c.twin is None)

    def twins_of(self, name: str) -> tuple[str, ...]:
        """The cases that are twins of ``name``."""
        return tuple(c.name for c in self.cases if c.twin == name)

    def cases_of(self, found: Iterable[tuple[int, ...]]) -> tuple[str, ...]:
        """The names of the cases whose circuits are all among ``found``, in catalogue order."""
        found = list(found)
        return tuple(c.name for c in self.cases if c.holds(found))

    def as_dict(self) -> dict[str, tuple[tuple[int, ...], ...]]:
        """``{name: circuits}``."""
        return {c.name: c.circuits for c in self.cases}

    @classmethod
    def from_csv(cls, text: str, source: str = "catalogue") -> CaseCatalogue:
        """Parse the CSV ``text`` (see the module docstring); errors name ``source`` and the line."""
        lines = [(n, line) for n, line in enumerate(text.splitlines(), start=1) if line.strip()]
        lines = [(n, line) for n, line in lines if not line.lstrip().startswith("#")]
        if not lines or tuple(h.strip() for h in next(csv.reader([lines[0][1]]))) != _COLUMNS:
            raise InputError(f"{source}: the header must be {', '.join(_COLUMNS)}")
        cases = []
        for n, line in lines[1:]:
            cells = next(csv.reader([line]))
            try:
                if len(cells) != len(_COLUMNS):
                    raise InputError(f"{len(cells)} values, the header has {len(_COLUMNS)}")
                row = dict(zip(_COLUMNS, (c.strip() for c in cells), strict=True))
                circuits = tuple(
                    tuple(sorted(int(j) for j in part.split())) for part in row["circuits"].split(";")
                )
                kinds = tuple(RelationKind.parse(k.strip(), "relation kind") for k in row["kinds"].split(";"))
                if len(kinds) != len(circuits) or any(len(c) < 2 for c in circuits):
                    raise InputError("one kind per circuit, each of two joints or more")
                cases.append(
                    Case(row["case"], row["category"], circuits, kinds, row["twin"] or None, row["source"])
                )
            except ValueError as exc:
                raise InputError(f"{source}, line {n}: {exc}") from None
        return cls(tuple(cases))

"""Case catalogues as data: YuMi's table of the seed's cases, and what a malformed table is told."""

from __future__ import annotations

import pytest

from yumi_pin import YUMI
from yumi_pin.arms import Case, CaseCatalogue
from yumi_pin.vocabulary import RelationKind

HEADER = "case,category,circuits,kinds,twin,source\n"


def test_yumi_catalogue_is_the_seeds_tables():
    cat = YUMI.cases
    assert cat.names[:10] == ("A1a", "A1b", "A1c", "A2a", "A2b", "A3a", "A3b", "A3c", "A4a", "A4b")
    assert cat.names[-1] == "C" and len(cat) == 22
    assert all(c.circuits[0] == (1, 3) for c in cat if c.category == "A")
    assert all(c.circuits[0] == (5, 7) for c in cat if c.category == "B")
    assert cat.get("C").circuits == ((2, 4, 6), (1, 3, 5, 7))
    assert cat.get("C").kinds == (RelationKind.PARALLEL, RelationKind.COPLANAR)
    assert cat.get("A3b").kinds[1] == "belong to a regulus" and cat.get("A3b").source == "Table 2"
    assert [c.name for c in cat.primaries] == [n for n in cat.names if n != "B1b"]
    assert cat.twins_of("A1b") == ("B1b",)
    assert cat.cases_of([(1, 3), (5, 7)]) == ("A1b", "B1b")
    assert cat.cases_of([(1, 3), (2, 5, 7), (4, 6)]) == ("A2b",)
    assert cat.cases_of([(1, 3)]) == ()


@pytest.mark.parametrize(
    ("text", "message"),
    [
        ("a,b\n", "the header must be case, category, circuits, kinds, twin, source"),
        (HEADER + "X,A,1 3; 3 5,coincident,,T\n", "line 2: one kind per circuit"),
        (HEADER + "# a comment\nX,A,1 3,coincident\n", "line 3: 4 values, the header has 6"),
        (HEADER + "X,A,1 x,coincident,,T\n", "line 2: invalid literal"),
        (HEADER + "X,A,1 3,touching,,T\n", "line 2: unknown relation kind 'touching'"),
        (HEADER + "X,A,1,coincident,,T\n", "each of two joints or more"),
    ],
)
def test_malformed_tables_name_the_line(text, message):
    with pytest.raises(ValueError, match=message):
        CaseCatalogue.from_csv(text, source="t.csv")


def test_twins_must_share_circuits():
    one = Case("A", "A", ((1, 3),), (RelationKind.COINCIDENT,))
    other = Case("B", "B", ((5, 7),), (RelationKind.COINCIDENT,), twin="A")
    with pytest.raises(ValueError, match="its twin 'A' must be a case with the same circuits"):
        CaseCatalogue((one, other))
    with pytest.raises(ValueError, match="names each case once"):
        CaseCatalogue((one, one))

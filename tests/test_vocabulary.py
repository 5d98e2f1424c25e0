"""The vocabulary enums: strings at the API edge, the seed's words for display, JSON-ready."""

from __future__ import annotations

import json

import numpy as np
import pytest

import yumi_pin
import yumi_pin.seed
from yumi_pin import Convention
from yumi_pin.vocabulary import AlgorithmicName, Reference, RelationKind


def test_members_are_their_strings():
    assert Convention.ABB == "abb" and f"{Convention.SEED}" == "seed" and str(Reference.AXIS1) == "axis1"
    assert {RelationKind.REGULUS: 1}["belong to a regulus"] == 1
    assert (
        json.dumps([AlgorithmicName.WRIST, {RelationKind.COMPLEX: 1}])
        == '["wrist", {"belong to a linear complex": 1}]'
    )
    assert Convention.ABB.text == "RobotStudio's (ABB)" and "regulus" in RelationKind.REGULUS.text
    with pytest.raises(ValueError, match="unknown convention 'kuka'; use one of 'abb', 'seed'"):
        Convention.parse("kuka", "convention")


def test_the_api_takes_strings_or_members():
    q = np.radians([10.0, 20, 30, 40, 50, 60, 70])
    assert yumi_pin.arm_angle(q, Convention.SEED, Reference.Y) == yumi_pin.arm_angle(q, "seed", "y")
    found = yumi_pin.algorithmic_singularities(np.zeros(7))
    assert found.names == (AlgorithmicName.SHOULDER, AlgorithmicName.WRIST) and "wrist" in found
    c = yumi_pin.classify(yumi_pin.seed.paper_example("A2b").q)
    assert c.relations[1].kind is RelationKind.CONCURRENT and c.relations[1].kind == "concurrent and coplanar"
    assert json.loads(json.dumps(c.to_dict()))["relations"][1]["kind"] == "concurrent and coplanar"

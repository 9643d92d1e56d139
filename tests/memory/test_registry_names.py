"""Parameters of type ``name``: they take a new word, not a thing, in lookup and in the Subtree."""

from __future__ import annotations

from lingua_bt.domains.base import primitive
from lingua_bt.memory.method import NAME_TYPE
from lingua_bt.memory.registry import MethodRegistry
from lingua_bt.world.kb import TypeHierarchy

TYPES = TypeHierarchy({"spot": "thing", "place": "thing"})


def registry() -> MethodRegistry:
    return MethodRegistry(
        [primitive("is", "x: spot, name: name"), primitive("is", "x: spot, y: place")]
    )


def test_a_name_argument_matches_only_a_name_parameter() -> None:
    reg = registry()
    named = reg.lookup("is", ["spot", NAME_TYPE], TYPES)
    assert named is not None and named.signature == "is(x: spot, name: name)"
    thing = reg.lookup("is", ["spot", "place"], TYPES)
    assert thing is not None and thing.signature == "is(x: spot, y: place)"
    assert reg.lookup("is", [NAME_TYPE, NAME_TYPE], TYPES) is None


def test_name_slots_are_per_label_and_arity() -> None:
    reg = registry()
    assert reg.name_slots("is", 2) == {1}
    assert reg.name_slots("is", 1) == set() and reg.name_slots("drive_to", 1) == set()

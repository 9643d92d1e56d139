"""The knowledge base's version and indices: every way a world changes is seen, nothing else is.

Whatever is cached on the version (conditions, expansions, the planner's ground actions) is only as
good as this: each mutation path the domains use must move it, and the indices must agree with a
scan of the world after any sequence of changes.
"""

from __future__ import annotations

import copy
import pickle
from collections.abc import Callable

import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

from lingua_bt.world.grounding import named, noun_matches
from lingua_bt.world.kb import KnowledgeBase, Thing, TypeHierarchy


def world() -> KnowledgeBase:
    kb = KnowledgeBase(TypeHierarchy({"object": "thing", "block": "object", "bin": "thing"}))
    kb.add(Thing("block_1", "block", {"color": "red", "open": False}, (0.0, 0.0, 0.0)))
    kb.add(Thing("block_2", "block", {"color": "blue"}, (1.0, 0.0, 0.0)))
    kb.add(Thing("bin", "bin", position=(2.0, 0.0, 0.0)))
    kb.events.declare("appearing")
    return kb


def _assign_attributes(t: Thing) -> None:
    t.attributes = {"color": "green"}


def _inplace_or(t: Thing) -> None:
    t.attributes |= {"open": True}


# Every way a domain changes a thing, and whether it is a change of the world's shape (which
# things there are, and their ids, types and names).
CHANGES: dict[str, tuple[Callable[[Thing], object], bool]] = {
    "move": (lambda t: setattr(t, "position", (0.5, 0.5, 0.0)), False),
    "set an attribute": (lambda t: t.attributes.__setitem__("color", "green"), False),
    "add an attribute": (lambda t: t.attributes.__setitem__("wet", True), False),
    "update": (lambda t: t.attributes.update(open=True, color="red"), False),
    "|=": (_inplace_or, False),
    "count up": (
        lambda t: t.attributes.__setitem__("rings", t.attributes.get("rings", 0) + 1),
        False,
    ),
    "setdefault": (lambda t: t.attributes.setdefault("rings", 0), False),
    "pop": (lambda t: t.attributes.pop("color"), False),
    "del": (lambda t: t.attributes.__delitem__("color"), False),
    "popitem": (lambda t: t.attributes.popitem(), False),
    "clear": (lambda t: t.attributes.clear(), False),
    "replace the attributes": (_assign_attributes, False),
    "rename": (lambda t: setattr(t, "names", ("cube",)), True),
    "retype": (lambda t: setattr(t, "type", "bin"), True),
}


@pytest.mark.parametrize("change", list(CHANGES))
def test_every_change_of_a_thing_moves_the_version(change: str) -> None:
    kb = world()
    do, reshapes = CHANGES[change]
    version, shape = kb.version, kb.shape_version
    do(kb["block_1"])
    assert kb.version > version
    assert (kb.shape_version > shape) == reshapes


def test_setting_what_is_already_there_changes_nothing() -> None:
    kb = world()
    version = kb.version
    block = kb["block_1"]
    block.position = (0.0, 0.0, 0.0)
    block.attributes["color"] = "red"
    block.attributes.update(color="red")
    block.attributes.setdefault("color", "blue")
    block.attributes.pop("missing", None)
    block.attributes = {"color": "red", "open": False}
    kb.assert_fact("on", "block_1", "bin")
    v = kb.version
    kb.assert_fact("on", "block_1", "bin")
    kb.retract_fact("under", "block_1", "bin")
    kb.types.add("block", "object")
    assert version < v == kb.version  # only the one new fact counted


def test_a_flag_is_not_a_number_that_equals_it() -> None:
    kb = world()
    kb["block_1"].attributes["lit"] = 1
    version = kb.version
    kb["block_1"].attributes["lit"] = True  # now "lit" describes it
    assert kb.version > version and "block_1" in kb.having("lit")


@pytest.mark.parametrize(
    "change",
    [
        lambda kb: kb.add(Thing("block_3", "block")),
        lambda kb: kb.remove("block_2"),
        lambda kb: kb.assert_fact("locked", "bin"),
        lambda kb: kb.types.add("ball", "object"),
        lambda kb: kb.register_relation("near", lambda kb, a, b: False, pure=True),
        lambda kb: kb.events.record("appearing", "block_1"),
        lambda kb: kb.events.declare("ringing"),
        lambda kb: kb.touch(),
    ],
    ids=["add", "remove", "fact", "type", "relation", "event", "declare", "touch"],
)
def test_every_change_of_the_world_moves_the_version(
    change: Callable[[KnowledgeBase], object],
) -> None:
    kb = world()
    version = kb.version
    change(kb)
    assert kb.version > version


def test_a_thing_taken_away_no_longer_counts() -> None:
    kb = world()
    block = kb["block_2"]
    kb.remove("block_2")
    version = kb.version
    block.position = (9.0, 9.0, 9.0)
    block.attributes["color"] = "red"
    assert kb.version == version and kb.having("red") == {"block_1"}


def test_a_copy_watches_its_own_things() -> None:
    kb = world()
    twin = copy.deepcopy(kb)
    version, twin_version = kb.version, twin.version
    twin["block_1"].attributes["color"] = "green"
    twin["block_1"].position = (3.0, 3.0, 3.0)
    assert twin.version > twin_version and kb.version == version
    assert twin.having("green") == {"block_1"} and kb["block_1"].attributes["color"] == "red"
    twin.events.record("appearing", "block_1")
    assert kb.version == version and kb.events.cursor == 0
    loose = pickle.loads(pickle.dumps(kb["block_2"]))  # a copy of a thing belongs to no world
    loose.attributes["color"] = "red"
    assert kb.version == version and loose.attributes == {"color": "red"}


def test_type_ancestors_are_kept_until_the_tree_changes() -> None:
    types = TypeHierarchy({"object": "thing", "block": "object"})
    assert types.ancestors("block") == ["block", "object", "thing"]
    assert types.chain("block") is types.chain("block")  # worked out once
    types.add("object", "toy")
    types.add("toy", "thing")
    assert types.ancestors("block") == ["block", "object", "toy", "thing"]
    assert types.is_a("block", "toy") and not types.is_a("toy", "block")
    assert types.ancestors("unheard-of") == ["unheard-of", "thing"]
    assert "unheard-of" not in types._chains  # asking about any word does not grow the cache


def test_volatile_relations_are_counted_when_asked() -> None:
    kb = world()
    clock = [0.0]
    kb.register_relation("ringing", lambda kb, a, b: clock[0] < 3.0)  # reads the clock
    kb.register_relation("heavy", lambda kb, a, b: kb[a].type == "block", pure=True)
    reads = kb.volatile_reads
    assert kb.holds("heavy", "block_1") and kb.volatile_reads == reads
    assert kb.holds("ringing", "bin") and kb.volatile_reads == reads + 1
    assert kb.is_volatile("ringing") and not kb.is_volatile("heavy")


# --- the indices agree with a scan of the world, after any sequence of changes -------------------
ACTIONS = st.lists(
    st.tuples(
        st.sampled_from(["attr", "flag", "drop", "add", "remove", "retype", "rename", "fact"]),
        st.integers(0, 5),
        st.sampled_from(["red", "blue", "green", "open", "block", "bin", "cube"]),
    ),
    max_size=30,
)


def apply(kb: KnowledgeBase, action: str, n: int, word: str) -> None:
    thing = kb.get(f"t{n}")
    if action == "add":
        kb.add(Thing(f"t{n}", "block", {"color": word}))
    elif thing is None:
        return
    elif action == "attr":
        thing.attributes["color"] = word
    elif action == "flag":
        thing.attributes[word] = True
    elif action == "drop":
        thing.attributes.pop(word, None)
    elif action == "remove":
        kb.remove(thing.id)
    elif action == "retype":
        thing.type = "bin" if thing.type == "block" else "block"
    elif action == "rename":
        thing.names = (word,)
    elif action == "fact":
        kb.assert_fact(word, thing.id)


@settings(max_examples=150, deadline=None)
@given(ACTIONS)
def test_indices_agree_with_a_scan(actions: list[tuple[str, int, str]]) -> None:
    kb = KnowledgeBase(TypeHierarchy({"object": "thing", "block": "object", "bin": "thing"}))
    for n in range(3):
        kb.add(Thing(f"t{n}", "block", {"color": "red"}))
    words = ["red", "blue", "green", "open", "block", "bin", "cube", "object", "thing"]
    for action in actions:
        apply(kb, *action)
        everything = list(kb._things.values())
        for word in words:
            assert kb.having(word) == {
                t.id
                for t in everything
                if any(v == word or (v is True and k == word) for k, v in t.attributes.items())
            }
            assert kb.things(word) == [t for t in everything if kb.types.is_a(t.type, word)]
            assert list(named(word, kb)) == [
                t for t in everything if noun_matches(word, t, kb.types)
            ]

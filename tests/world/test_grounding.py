"""Grounding descriptions in the knowledge base, with cardinality."""

from __future__ import annotations

import pytest

from lingua_bt.frames import Anaphora, Cardinality, ObjectFrame, Relation, SetFrame
from lingua_bt.world.grounding import checkable, distinguishing, ground, names_a_kind, unchecked
from lingua_bt.world.kb import KnowledgeBase, Thing, TypeHierarchy


@pytest.fixture
def kb() -> KnowledgeBase:
    kb = KnowledgeBase(
        TypeHierarchy({"object": "thing", "block": "object", "ball": "object", "table": "thing"})
    )
    kb.add(Thing("table", "table"))
    kb.add(Thing("block_1", "block", {"color": "red"}))
    kb.add(Thing("block_2", "block", {"color": "blue"}))
    kb.add(Thing("ball_1", "ball", {"color": "red"}))
    kb.assert_fact("on", "block_1", "table")
    return kb


def obj(
    noun: str,
    *adjectives: str,
    det: str | None = "the",
    card: Cardinality | None = None,
    relations: tuple[Relation, ...] = (),
) -> ObjectFrame:
    return ObjectFrame(noun, adjectives, det, card or Cardinality(), relations)


def test_unique_description_is_ok(kb: KnowledgeBase) -> None:
    g = ground(obj("block", "red"), kb)
    assert g.status == "ok" and g.chosen == ("block_1",)


def test_definite_singular_with_two_matches_is_ambiguous(kb: KnowledgeBase) -> None:
    g = ground(obj("block"), kb)
    assert g.status == "ambiguous"
    assert set(g.candidates) == {"block_1", "block_2"}
    assert distinguishing(kb, g.candidates) == ["red", "blue"]


def test_indefinite_picks_any_one(kb: KnowledgeBase) -> None:
    g = ground(obj("block", det="a"), kb)
    assert g.status == "ok" and len(g.chosen) == 1


def test_all_takes_every_match_and_supertypes_find_subtypes(kb: KnowledgeBase) -> None:
    g = ground(obj("object", det="all", card=Cardinality("all", None)), kb)
    assert g.status == "ok" and set(g.chosen) == {"block_1", "block_2", "ball_1"}


def test_both_needs_exactly_two(kb: KnowledgeBase) -> None:
    both = Cardinality("exact", 2)
    assert ground(obj("block", det="both", card=both), kb).status == "ok"
    assert ground(obj("ball", det="both", card=both), kb).status == "too_few"


def test_nothing_matches(kb: KnowledgeBase) -> None:
    assert ground(obj("block", "green"), kb).status == "none"
    assert ground(obj("cup"), kb).status == "none"


def test_relation_narrows(kb: KnowledgeBase) -> None:
    g = ground(obj("block", relations=(Relation("on", obj("table")),)), kb)
    assert g.chosen == ("block_1",)


def test_negated_adjective(kb: KnowledgeBase) -> None:
    frame = ObjectFrame("block", negated_adjectives=("red",), determiner="the")
    assert ground(frame, kb).chosen == ("block_2",)


def test_pronoun_follows_its_antecedent_or_reports_it_is_unresolved(kb: KnowledgeBase) -> None:
    assert ground(Anaphora("it", obj("ball")), kb).chosen == ("ball_1",)
    g = ground(Anaphora("it"), kb)
    assert g.status == "none" and g.unresolved == "it"


def test_set_of_descriptions(kb: KnowledgeBase) -> None:
    g = ground(SetFrame((obj("ball"), obj("block", "blue"))), kb)
    assert g.status == "ok" and g.chosen == ("ball_1", "block_2")


def test_possessives_ground_through_of_facts() -> None:
    """ "your gripper" is ``of`` the Agent (the robot); "the pot's lid" is ``of`` the pot."""
    from lingua_bt.frames import Agent

    kb = KnowledgeBase(
        TypeHierarchy({"gripper": "thing", "robot": "thing", "pot": "thing", "lid": "thing"})
    )
    kb.add(Thing("robot", "robot"))
    kb.add(Thing("gripper_1", "gripper"))
    kb.add(Thing("gripper_2", "gripper"))  # someone else's
    kb.add(Thing("pot", "pot"))
    kb.add(Thing("lid_1", "lid"))
    kb.add(Thing("lid_2", "lid"))
    kb.assert_fact("of", "gripper_1", "robot")
    kb.assert_fact("of", "lid_2", "pot")
    assert ground(obj("gripper"), kb).status == "ambiguous"
    assert ground(obj("gripper", relations=(Relation("of", Agent()),)), kb).chosen == ("gripper_1",)
    assert ground(obj("lid", relations=(Relation("of", obj("pot")),)), kb).chosen == ("lid_2",)
    assert ground(obj("pot", relations=(Relation("of", Agent()),)), kb).status == "none"


def test_a_definite_description_refers_to_what_is_in_view() -> None:
    kb = KnowledgeBase(TypeHierarchy({"block": "thing"}))
    for n in range(1, 5):
        kb.add(Thing(f"block_{n}", "block"))
    kb.assert_fact("visible", "block_1")
    kb.assert_fact("visible", "block_2")
    both = ground(obj("block", det="both", card=Cardinality("exact", 2)), kb)
    assert both.status == "ok" and both.chosen == ("block_1", "block_2")
    the = ground(obj("block"), kb)  # two in view, one wanted: still ambiguous
    assert the.status == "ambiguous" and len(the.candidates) == 2


def test_names_a_kind_knows_types_present_or_not_things_and_their_names(kb: KnowledgeBase) -> None:
    kb.add(Thing("shelf", "thing", names=("ledge",)))
    kb.types.add("cone", "object")  # a kind with nothing of it here
    for noun in ("block", "cone", "object", "shelf", "ledge", "thing"):
        assert names_a_kind(obj(noun), kb), noun
    for noun in ("nap", "chore", "errand"):
        assert not names_a_kind(obj(noun), kb), noun


def test_words_the_world_cannot_check_are_the_ones_dropped(kb: KnowledgeBase) -> None:
    # "red" is a colour some thing has, "heavy" nothing here has or computes; "rubber" names
    # nothing here, so "the rubber ball" is a ball; "block ball" keeps "block", which names things
    assert checkable(kb, "red") and checkable(kb, "blue") and not checkable(kb, "heavy")
    loose, dropped = unchecked(obj("ball", "heavy", "red"), kb)
    assert (loose.noun, loose.adjectives, dropped) == ("ball", ("red",), ("heavy",))
    loose, dropped = unchecked(obj("rubber ball"), kb)
    assert (loose.noun, dropped) == ("ball", ("rubber",))
    assert ground(loose, kb).chosen == ("ball_1",)
    assert unchecked(obj("block ball"), kb)[1] == ()
    assert unchecked(obj("block", "blue"), kb)[1] == ()  # checkable, even where false

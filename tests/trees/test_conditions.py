"""Evaluating condition frames against the world (pure: a knowledge base in, an outcome out)."""

from __future__ import annotations

from lingua_bt import frames as f
from lingua_bt.trees.conditions import evaluate
from lingua_bt.world.kb import KnowledgeBase, Thing, TypeHierarchy


def world() -> KnowledgeBase:
    kb = KnowledgeBase(TypeHierarchy({"cup": "thing", "floor": "thing"}))
    kb.add(Thing("cup_1", "cup", {"color": "red", "full": True}))
    kb.add(Thing("floor", "floor"))
    kb.assert_fact("on", "cup_1", "floor")
    return kb


CUP = f.ObjectFrame("cup", determiner="the")
RED = f.Assertion(CUP, {"adjective": "red"})
ON_FLOOR = f.Assertion(CUP, {"preposition": "on", "object": f.ObjectFrame("floor")})
BLUE = f.Assertion(CUP, {"adjective": "blue"})


def test_adjective_flag_and_relation() -> None:
    kb = world()
    assert evaluate(RED, kb).holds and evaluate(ON_FLOOR, kb).holds
    assert evaluate(f.Assertion(CUP, {"adjective": "full"}), kb).holds
    assert not evaluate(BLUE, kb).holds
    assert evaluate(f.Assertion(CUP, {"adjective": "blue"}, negated=True), kb).holds


def test_conjoined_and_alternative_conditions() -> None:
    kb = world()
    assert evaluate(f.Sequence((RED, ON_FLOOR)), kb).holds
    assert not evaluate(f.Sequence((RED, BLUE)), kb).holds
    assert evaluate(f.Selector((BLUE, RED)), kb).holds
    outcome = evaluate(f.Sequence((RED, ON_FLOOR)), kb)
    assert outcome.referents == ("cup_1",)


def test_unresolved_pronoun_says_so() -> None:
    outcome = evaluate(f.Assertion(f.Anaphora("it"), {"adjective": "red"}), world())
    assert not outcome.holds and "'it'" in outcome.why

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


def blocks() -> KnowledgeBase:
    """Two red blocks on the table, one blue in the bin."""
    kb = KnowledgeBase(TypeHierarchy({"block": "thing", "place": "thing", "bin": "place"}))
    kb.add(Thing("table", "place"))
    kb.add(Thing("bin", "bin"))
    for n, (colour, where) in enumerate([("red", "table"), ("red", "table"), ("blue", "bin")], 1):
        kb.add(Thing(f"block_{n}", "block", {"color": colour}))
        kb.assert_fact("on" if where == "table" else "in", f"block_{n}", where)
    return kb


def block(determiner: str | None, *adjectives: str, kind: str = "exact", n: int | None = 1):  # type: ignore[no-untyped-def]
    return f.ObjectFrame("block", adjectives, determiner, f.Cardinality(kind, n))


def on_table(subject: f.Frame, negated: bool = False) -> f.Assertion:
    return f.Assertion(subject, {"preposition": "on", "object": f.ObjectFrame("table")}, negated)


def test_quantifiers_of_the_subject() -> None:
    kb = blocks()
    assert evaluate(on_table(block("a")), kb).holds
    assert not evaluate(on_table(block("no", n=0)), kb).holds  # "no block is on the table"
    assert evaluate(on_table(block("no", "green", n=0)), kb).holds  # no green one is
    assert not evaluate(on_table(block("all", kind="all", n=None)), kb).holds  # one is in the bin
    assert evaluate(on_table(block("all", "red", kind="all", n=None)), kb).holds
    assert evaluate(on_table(block(None, kind="all", n=None)), kb).holds  # "there are blocks"
    assert evaluate(on_table(block(None, kind="count", n=2)), kb).holds  # "two blocks"
    assert not evaluate(on_table(block(None, kind="count", n=3)), kb).holds
    assert evaluate(on_table(block("any", kind="any", n=None), negated=True), kb).holds is False
    # "all the green blocks are on the table": there are none, so nothing is off it
    assert evaluate(on_table(block("all", "green", kind="all", n=None)), kb).holds


def test_existence_and_emptiness() -> None:
    kb = blocks()
    exists = f.Assertion(block("no", "green", n=0), {"adjective": "existing"})
    assert evaluate(exists, kb).holds  # "there are no green blocks"
    table, bin_ = f.ObjectFrame("table", determiner="the"), f.ObjectFrame("bin", determiner="the")
    assert not evaluate(f.Assertion(table, {"adjective": "empty"}), kb).holds
    kb.retract_fact("in", "block_3", "bin")
    assert evaluate(f.Assertion(bin_, {"adjective": "empty"}), kb).holds


def test_events_count_after_the_watchers_cursor() -> None:
    kb = blocks()
    kb.events.declare("appearing")
    appears = f.Assertion(block("a"), {"adjective": "appearing"})
    seen = kb.events.cursor
    assert not evaluate(appears, kb, seen).holds
    kb.events.record("appearing", "block_2")
    outcome = evaluate(appears, kb, seen)
    assert outcome.holds and outcome.referents == ("block_2",)
    # seen already ("appearing" is no state of this world: read as the event, though unflagged)
    assert not evaluate(appears, kb, kb.events.cursor).holds


def test_a_word_that_is_both_reads_as_the_state_unless_phrased_as_the_event() -> None:
    kb = blocks()
    kb.events.declare("rolling")
    kb.assert_fact("rolling", "block_1")  # a state too
    rolling = f.Assertion(block("a"), {"adjective": "rolling"})
    assert evaluate(rolling, kb, kb.events.cursor).holds  # the state holds now
    rolls = f.Assertion(block("a"), {"adjective": "rolling"}, event=True)
    assert not evaluate(rolls, kb, kb.events.cursor).holds  # no roll since


def test_a_verb_condition_with_no_event_behind_it_is_untestable() -> None:
    outcome = evaluate(f.Task("finish", "finish", None, (f.ObjectFrame("cake"),)), blocks())
    assert not outcome.holds and not outcome.testable

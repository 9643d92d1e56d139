"""The knowledge base lists a predicate's facts: stored ones, or a computed relation's listing."""

from __future__ import annotations

from lingua_bt.world.kb import KnowledgeBase, Thing


def test_facts_of_lists_stored_facts_and_listable_relations_only() -> None:
    kb = KnowledgeBase()
    for name in ("a", "b", "c"):
        kb.add(Thing(name, "room"))
    kb.assert_fact("adjacent", "a", "b")
    kb.assert_fact("locked", "c")
    kb.register_relation("near", lambda kb, x, y: y is not None and {x, y} == {"a", "c"})
    kb.register_relation(
        "lit",
        lambda kb, x, y: y is None and x != "b",
        listing=lambda kb: [("lit", "a"), ("lit", "c")],
    )
    assert kb.facts_of("adjacent") == [("adjacent", "a", "b")]
    assert kb.facts_of("nothing") == []
    assert kb.facts_of("near") is None  # computed, not listable: ask holds()
    assert kb.facts_of("lit") == [("lit", "a"), ("lit", "c")]

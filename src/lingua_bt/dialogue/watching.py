"""Triggers that could never fire: an event the world cannot notice is said, never waited for.

"every time a red block shows up, ..." reads "shows up" as an event of a block. The world
notices only the events its domain declared (the tabletop: a block appearing) and tests only its
own predicates and attributes; a condition on any other happening would wait forever in silence.
The robot says instead what it cannot tell, and what it does notice happening.
"""

from __future__ import annotations

from lingua_bt import frames as f
from lingua_bt import messages
from lingua_bt.world.grounding import has_property
from lingua_bt.world.kb import KnowledgeBase


def unwatchable(frame: f.Frame, kb: KnowledgeBase) -> str | None:
    """Why a condition of ``frame`` can never come true here (None when each one can)."""
    for node in f.walk(frame):
        if not isinstance(node, f.Assertion) or not node.event:
            continue
        word = node.property.get("adjective")
        if not isinstance(word, str) or word in kb.events.declared or kb.has_predicate(word):
            continue
        if any(has_property(kb, thing, word) for thing in kb.things()):
            continue  # an attribute some thing has
        particle = node.property.get("particle")
        happening = " ".join(w for w in (word, particle) if isinstance(w, str) and w)
        subject = node.subject.text if isinstance(node.subject, f.ObjectFrame) else "it"
        return messages.cannot_watch(subject or "it", happening, list(kb.events.declared.values()))
    return None

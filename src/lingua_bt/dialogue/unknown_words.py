"""A word of a condition that the robot does not know: said, never tested as always false.

"If the block is glorbish, put it in the box": the parser reads any word after "is" as a
property, since a person may tell the robot a new one ("the red block is glorbish"). A property
that is no English word of the lexicon, that no thing has and that the world knows no fact of
can never be tested, so the robot says it does not know the word instead of doing nothing
("Nothing needed doing.").
"""

from __future__ import annotations

from lingua_bt import frames as f
from lingua_bt.language.lexicon.wordnet import Lexicon
from lingua_bt.world.kb import KnowledgeBase


def unknown_condition_word(frame: f.Frame, lexicon: Lexicon, kb: KnowledgeBase) -> str | None:
    """The first property word of a condition in ``frame`` that nothing gives a meaning."""
    for node in f.walk(frame):
        if not isinstance(node, f.Assertion) or node.told:
            continue
        word = node.property.get("adjective")
        if not isinstance(word, str) or not word:
            continue
        if any(lexicon.is_word(w) for w in word.split()):
            continue
        if kb.has_predicate(word) or kb.having(word):
            continue  # told ("the red block is glorbish") or a thing's attribute value
        return word
    return None

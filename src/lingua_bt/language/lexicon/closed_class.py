"""Closed-class words: the hand-written part of the vocabulary, indexed for the tagger.

``closed_class()`` loads ``data/closed_class.yaml`` once and indexes its entries (single words
and phrases: "next to", "as soon as") by their first word, each with the grammar terminal it
stands for. Open-class words (nouns, verbs, adjectives, adverbs) come from ``wordnet.py``.
"""

from __future__ import annotations

from dataclasses import dataclass
from functools import lru_cache
from importlib.resources import files
from typing import Any

import yaml

BREAK_WORDS = {",", "and", "then", "or", ";", "."}
# "'s" after these is "is", not a genitive.
BE_AFTER = {"it", "that", "there", "what", "here", "where", "who", "he", "she", "this", "which"}

# Control words that are also ordinary words and keep their lexicon readings.
ALSO_OPEN = {
    "keep",
    "begin",
    "start",
    "continue",
    "time",
    "once",
    "after",
    "forget",
    "there",
    "done",
    "finished",
    "stop",
    "try",
    "cancel",
    "right",
    "correct",
    "sure",
    "ok",
    "okay",
    "back",
    "away",
    "aside",
    "together",
    "apart",
    "one",
    "left",
    "while",
    "wrong",
    "set",
    "can",
    "have",
    "has",
    "does",
    "do",
    "using",
    "rest",
    "more",
    "other",
    "few",
    "half",
    "first",
    "next",
    "last",
    "lastly",
}


@dataclass(frozen=True)
class ClosedClass:
    """The closed-class data, indexed by first word: entry -> [(terminal, value, form, info)]."""

    entries: dict[tuple[str, ...], list[tuple[str | None, str, str, Any]]]
    by_first: dict[str, list[tuple[str, ...]]]
    data: dict[str, Any]

    def words(self, section: str) -> set[str]:
        value = self.data.get(section) or ()
        return set(value)


@lru_cache(maxsize=1)
def closed_class() -> ClosedClass:
    """Load ``closed_class.yaml`` once."""
    text = files("lingua_bt.language.data").joinpath("closed_class.yaml").read_text("utf-8")
    data = yaml.load(text, Loader=getattr(yaml, "CSafeLoader", yaml.SafeLoader))
    entries: dict[tuple[str, ...], list[tuple[str | None, str, str, Any]]] = {}

    def add(phrase: str, term: str | None, value: str, form: str, info: Any = None) -> None:
        key = tuple(str(phrase).split())
        entries.setdefault(key, []).append((term, value, form, info))

    for word, card in data["determiners"].items():
        add(word, "DET", word, "determiner", tuple(card))
    for word, det in data["pronoun_nouns"].items():
        add(word, "PN", word, "pronoun_noun", det)
    for word in data["pronouns"]:
        add(
            word,
            "PRON",
            {"they": "them", "themselves": "them", "itself": "it"}.get(word, word),
            "pronoun",
        )
    for word, kind in data["possessives"].items():
        add(word, "POSS", word, "possessive", kind)
    for word in data["you"]:
        add(word, "YOU", "you", "you")
    for word in data["speaker"]:
        add(word, "ME", "me", "speaker")
    for word, canon in data["prepositions"].items():
        add(word, "OF" if word == "of" else "PREP", canon, "preposition")
    for word in data["particles"]:
        add(word, "PART", word, "particle")
    for word, kind in data["conjunctions"].items():
        term = "AND" if kind == "and" else "OR"
        add(word, term, kind, "conjunction")
        add(word, "NP" + term, kind, "conjunction")
    for word in data["then_words"]:
        add(word, "THEN", "then", "then")
    for word, n in data["numbers"].items():
        add(word, "NUM", str(n), "number", n)
    for word, n in data["frequencies"].items():
        add(word, "FREQ", str(n), "frequency", n)
    for word, term in data["control"].items():
        add(word, term, str(word), "control")
        if term == "COMMA":
            add(word, "NPCOMMA", ",", "control")
    for word in data["clause_separators"]:
        add(word, "COMMA", ",", "control")
    for word in data["fillers"]:
        add(word, None, str(word), "filler")
    for word, seconds in data["time_units"].items():
        add(word, "TIMEUNIT", str(word), "time_unit", seconds)
    for word, kind in data["dialogue"].items():
        add(word, "DIALOG", kind, "dialogue")
    by_first: dict[str, list[tuple[str, ...]]] = {}
    for key in entries:
        by_first.setdefault(key[0], []).append(key)
    for keys in by_first.values():
        keys.sort(key=len, reverse=True)
    return ClosedClass(entries, by_first, data)

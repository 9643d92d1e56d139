"""Closed-class words: the hand-written part of the vocabulary, indexed for the tagger.

The words themselves are configuration (``config.Words``, from ``data/closed_class.yaml``);
``ClosedClass.index`` turns them into tagger entries, single words and phrases ("next to", "as
soon as") indexed by their first word, each with the grammar terminal it stands for. Open-class
words (nouns, verbs, adjectives, adverbs) come from ``wordnet.py``.
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import Any

from lingua_bt.language.config import Words

Entry = tuple[str | None, str, str, Any]  # (terminal or None to skip, value, form, info)
_PRONOUN_LEMMAS = {"they": "them", "themselves": "them", "itself": "it"}


@dataclass(frozen=True)
class ClosedClass:
    """The closed-class words and their entries: phrase -> [(terminal, value, form, info)]."""

    words: Words
    entries: dict[tuple[str, ...], list[Entry]]
    by_first: dict[str, list[tuple[str, ...]]]  # first word -> phrases, longest first

    @classmethod
    def index(cls, words: Words) -> ClosedClass:
        """Index every section of ``words`` (in file order, which orders equal readings)."""
        entries: dict[tuple[str, ...], list[Entry]] = {}

        def add(phrase: str, term: str | None, value: str, form: str, info: Any = None) -> None:
            key = tuple(str(phrase).split())
            entries.setdefault(key, []).append((term, value, form, info))

        for word, card in words.determiners.items():
            add(word, "DET", word, "determiner", tuple(card))
        for word, det in words.pronoun_nouns.items():
            add(word, "PN", word, "pronoun_noun", det)
        for word in words.pronouns:
            add(word, "PRON", _PRONOUN_LEMMAS.get(word, word), "pronoun")
        for word, kind in words.possessives.items():
            add(word, "POSS", word, "possessive", kind)
        for word in words.you:
            add(word, "YOU", "you", "you")
        for word in words.speaker:
            add(word, "ME", "me", "speaker")
        for word, canon in words.prepositions.items():
            add(word, "OF" if word == "of" else "PREP", canon, "preposition")
        for word in words.particles:
            add(word, "PART", word, "particle")
        for word, conj in words.conjunctions.items():
            term = "AND" if conj == "and" else "OR"
            add(word, term, conj, "conjunction")
            add(word, "NP" + term, conj, "conjunction")
        for word in words.then_words:
            add(word, "THEN", "then", "then")
        for word, n in words.numbers.items():
            add(word, "NUM", str(n), "number", n)
        for word, n in words.frequencies.items():
            add(word, "FREQ", str(n), "frequency", n)
        for word, term in words.control.items():
            add(word, term, str(word), "control")
            if term == "COMMA":
                add(word, "NPCOMMA", ",", "control")
        for word in words.clause_separators:
            add(word, "COMMA", ",", "control")
        for word in words.fillers:
            add(word, None, str(word), "filler")
        for word, seconds in words.time_units.items():
            add(word, "TIMEUNIT", str(word), "time_unit", seconds)
        for word, reply in words.dialogue.items():
            add(word, "DIALOG", reply, "dialogue")
        for verb in words.cancel_verbs:  # "stop", "quit whatever you are doing"
            add(verb, "DIALOG", "cancel", "dialogue")
            add(verb, "CEASE", verb, "control")  # "stop patrolling": cancel what does that
            for activity in words.current_activity:
                add(f"{verb} {activity}", "DIALOG", "cancel", "dialogue")
        for word in words.permissions:
            add(word, "PERMIT", "may", "permission")
        for word, change in words.corrections.items():
            add(word, "AMEND" if change == "replace" else "UNDO", change, "correction")
        for word, what in words.forget_last.items():
            add(word, "FORGETLAST", what, "forget")
        for phrase, times in _redo_phrases(words).items():
            add(phrase, "REDO", str(times), "redo", times)

        by_first: dict[str, list[tuple[str, ...]]] = {}
        for key in entries:
            by_first.setdefault(key[0], []).append(key)
        for keys in by_first.values():
            keys.sort(key=len, reverse=True)
        return cls(words, entries, by_first)

    def is_preposition(self, phrase: tuple[str, ...]) -> bool:
        """Whether a phrase has a preposition entry ("in", "next to")."""
        return any(entry[0] == "PREP" for entry in self.entries.get(phrase, ()))


def _redo_phrases(words: Words) -> dict[str, int]:
    """ "again", "do it again", "do that twice more", "repeat that": each head of a repeat with
    each count, the counts alone, and the phrases that need no count; the number of more runs."""
    phrases = dict(words.redo_counts)
    for head in words.redo_heads:
        phrases.update({f"{head} {count}": n for count, n in words.redo_counts.items()})
    phrases.update({phrase: 1 for phrase in words.redo_alone})
    return phrases

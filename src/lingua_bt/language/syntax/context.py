"""Word-level tests of a token's neighbours, for the tagger's contextual costs.

``Neighbours`` answers small questions about the words around a position ("is the next word
likely a verb?", "does a duration follow?") so the tagger can adjust a reading's cost from its
context without committing to anything. It reads the lexicon and the closed-class words it is
given, nothing global.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

from lingua_bt.language.lexicon.closed_class import ClosedClass
from lingua_bt.language.lexicon.wordnet import Lexicon


def is_number(word: str) -> bool:
    return word[:1].isdigit() and all(c.isdigit() or c in "./" for c in word)


def is_fraction(word: str) -> bool:
    """ "2/3", "3/4": a part of a whole, said as a degree ("fill it 2/3 full")."""
    return is_number(word) and word.count("/") == 1 and 0 < number_value(word) < 1


def is_decade(word: str) -> bool:
    """ "80s", "1990s": a decade, said of things as an adjective is ("80s rock songs")."""
    digits = word.removesuffix("s").removesuffix("'")
    return word.endswith("s") and len(digits) in (2, 4) and digits.isdigit() and digits[-1] == "0"


def number_value(word: str) -> float:
    try:
        if "/" in word:
            a, b = word.split("/", 1)
            return float(a) / float(b)
        return float(word)
    except (ValueError, ZeroDivisionError):
        return math.nan


@dataclass(frozen=True)
class Neighbours:
    """Tests of the words around a lattice position (see the module docstring)."""

    lexicon: Lexicon
    closed: ClosedClass
    verb_margin: float  # a base-form verb within this weight of a word's top reading is likely

    def likely_verb(self, word: str) -> bool:
        """Whether a word's likeliest open-class reading (near the top) is a base-form verb."""
        if not word:
            return False
        readings = self.lexicon.readings(word)
        if not readings:
            return False
        top = readings[0].weight
        return any(r.form in ("VB", "VBP") and r.weight >= top - self.verb_margin for r in readings)

    def verb_before(self, words: list[str], i: int, window: int = 5) -> str | None:
        """The lemma of the nearest word before ``i`` (within ``window``) that can be a base
        verb, looking no further back than a clause break."""
        for j in range(i - 1, max(-1, i - 1 - window), -1):
            for r in self.lexicon.readings(words[j]):
                if r.pos == "verb" and r.form in ("VB", "VBP", "VBG"):
                    return r.lemma
            if words[j] in (",", "and", "then", "or"):
                return None
        return None

    def clause_verb_before(self, words: list[str], i: int) -> bool:
        """Whether the word before ``i`` starts a clause and is likeliest a base-form verb."""
        if i == 0 or (i >= 2 and words[i - 2] not in self.closed.words.break_words):
            return False
        return self.likely_verb(words[i - 1])

    def duration_ahead(self, words: list[str], j: int) -> bool:
        """True when "for" starts a duration: "for 30 minutes", "for an hour", "for half a
        minute"."""
        units = self.closed.words.time_units
        k = self.duration_bound(words, j)
        return any(w in units for w in words[j + k : j + k + 4])

    def awaits_event(self, words: list[str], i: int) -> bool:
        """Whether "for" at ``i`` introduces an awaited event: "wait (a few minutes) for X to V".

        The "for" follows "wait" at once or after a duration ("wait a minute for it to cool"),
        and a "to" follows its subject within a few words ("wait for the bus" stays an ordinary
        object).
        """
        if "to" not in words[i + 2 : i + 6]:
            return False
        waits = self.closed.words.await_verbs
        if i and words[i - 1] in waits:
            return True
        if not i or words[i - 1] not in self.closed.words.time_units:
            return False
        return any(words[j] in waits and j + 1 < i for j in range(max(0, i - 5), i - 1))

    def duration_bound(self, words: list[str], j: int) -> int:
        """The length of a bound ("no more than", "at most") at ``j`` before a duration, else 0."""
        units = self.closed.words.time_units
        for bound in self.closed.words.duration_bounds:
            parts = bound.split()
            if words[j : j + len(parts)] == parts and any(
                w in units for w in words[j + len(parts) : j + len(parts) + 4]
            ):
                return len(parts)
        return 0

    def reduced_relative(self, word: str, nxt: str, before: set[str | None]) -> bool:
        """Whether ``word`` may be a past participle heading a reduced relative clause.

        "the bowl filled with chips": after a possible noun (``before`` holds the previous
        position's terminals), a word with a VBN reading, followed by a preposition."""
        if not before & {"NOUN", "PN", "PLURAL_S"}:
            return False
        if not any(r.form == "VBN" for r in self.lexicon.readings(word)):
            return False
        return any(self.closed.is_preposition(key) for key in self.closed.by_first.get(nxt, ()))

    def final_verb_after_pp(self, words: list[str], i: int) -> bool:
        """Whether the "and" at ``i`` joins a clause-final verb to a clause ending in a PP.

        "add the water to the cup and microwave", "place it in the oven and heat": a bare word
        that can be a verb, last in its clause, after a prepositional phrase is rather a new
        task whose object is unsaid than one more destination ("to the cup and microwave");
        after a direct object ("throw away the beer and coke") the list reading stays likelier.
        """
        breaks = self.closed.words.break_words
        nxt = i + 1
        if nxt >= len(words) or not any(r.pos == "verb" for r in self.lexicon.readings(words[nxt])):
            return False
        if nxt + 1 < len(words) and words[nxt + 1] not in breaks:
            return False
        preps = self.closed.words.prepositions
        for j in range(i - 1, -1, -1):
            if words[j] in breaks:
                return False
            if words[j] in preps and j > 0:
                return True
        return False

    def manner_after_object(self, words: list[str], i: int, before: set[str | None]) -> bool:
        """Whether ``words[i]``, a property (a colour, a temperature, a state), stands after an
        object at the end of its clause ("serve it cold", "paint the fence white"): it says how
        the thing is served or ends up, not a second thing."""
        if words[i] not in self.closed.words.property_adjectives:
            return False
        if not before & {"NOUN", "PRON", "PN", "PLURAL_S"}:
            return False
        after = words[i + 1] if i + 1 < len(words) else ""
        if after in self.closed.words.determiners or after in self.closed.words.possessives:
            return False  # "... cup open the freezer": a verb with its object
        return not after or after in self.closed.words.break_words or after in self.closed.by_first

    def object_gap_ahead(self, words: list[str], j: int) -> bool:
        """Whether a new object of an unsaid verb, with a place of its own, starts at ``j``.

        "... and the blue one in the box" (a determiner), "... and egg on plate" (a noun that
        is not likely a verb): a preposition follows within a few words, before any break; "...
        and the lounge twice" is one more object of the same task, "... and place it on the
        table" a task of its own."""
        if j >= len(words):
            return False
        word = words[j]
        determiner = word in self.closed.words.determiners or word in self.closed.words.possessives
        nouns = any(r.pos == "noun" for r in self.lexicon.readings(word))
        if not determiner and not (nouns and not self.likely_verb(word)):
            return False
        reach = 5 if determiner else 2  # a bare noun: its place right after it ("egg on plate")
        for k in range(j + 1, min(len(words), j + reach)):
            if words[k] in self.closed.words.break_words:
                return False
            keys = self.closed.by_first.get(words[k], ())
            if any(self.closed.is_preposition(key) for key in keys):
                # "... and the lounge for a minute": a duration, not a place of its own
                return not self.duration_ahead(words, k + 1)
        return False

    def distance_before_place(self, words: list[str], i: int) -> bool:
        """Whether a number at ``i`` starts a distance ("4 feet") just before a place phrase.

        "place the couch 4 feet in front of the tv": the distance refines the place, which the
        notation keeps alone, so the tagger may skip number and unit together.
        """
        if i + 2 >= len(words) or words[i + 1] not in self.closed.words.length_units:
            return False
        after = words[i + 2]
        # a preposition, or "closer"/"further"
        return after in self.closed.by_first or after.endswith("er")

    def place_preposition_at(self, words: list[str], j: int) -> bool:
        """Whether a preposition of place (not "to" itself) starts at ``words[j]``."""
        return any(
            tuple(words[j : j + len(key)]) == key and key != ("to",)
            for key in self.closed.by_first.get(words[j] if j < len(words) else "", ())
            if self.closed.is_preposition(key)
        )

    def vocative(self, words: list[str]) -> bool:
        """Whether the utterance opens with a name and a comma before a verb ("dave , take it").

        Only a word that cannot itself be the verb (unknown, or noun only) is a candidate, so
        "stir , then pour" keeps its first task.
        """
        if len(words) < 3 or words[1] != "," or not self.likely_verb(words[2]):
            return False
        if words[0] in self.closed.by_first:
            return False
        return all(r.pos == "noun" for r in self.lexicon.readings(words[0]))

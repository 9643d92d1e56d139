"""Tagging: every token gets the grammar categories it may have, each with a cost.

The result is a lattice: ``alternatives[i]`` lists the ways to read the words starting at token
``i``. An alternative names a grammar terminal (or ``None``: skip the words, for fillers), how many
tokens it covers (multi-word entries: "next to", "as soon as", WordNet compounds "ice cream"), the
normalised value the semantics needs (lemma, canonical preposition, number, cardinality) and a cost
(lower = likelier). The parser's search walks the lattice best-first, so tagging never commits to a
reading; it only orders them.

Sources, in this order: hand-written closed-class words (``lexicon/closed_class.py`` over
``data/closed_class.yaml``), then the WordNet lexicon's open-class readings, then a noun fallback
for unknown words (costly: a name like "xbox" is only accepted where the grammar wants a noun).
Costs come from the lexicon's weights plus contextual preferences that need only the neighbouring
words: a verb is likely at the start of a clause, a noun after a determiner, "and" before a verb
joins tasks rather than nouns, "of" after a clause-initial verb is that verb's preposition, "by"
before an -ing verb starts a means clause, a serial "go" before a verb may be skipped.
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import Any

from lingua_bt.language.lexicon.closed_class import (
    ALSO_OPEN,
    BE_AFTER,
    BREAK_WORDS,
    ClosedClass,
    closed_class,
)
from lingua_bt.language.lexicon.compounds import compound_over_rare_verb, noun_compound
from lingua_bt.language.lexicon.wordnet import Lexicon
from lingua_bt.language.syntax.context import (
    awaits_event,
    clause_verb_before,
    distance_before_place,
    duration_ahead,
    duration_bound,
    final_verb_after_pp,
    is_number,
    likely_verb,
    number_value,
    place_preposition_at,
    reduced_relative,
    verb_before,
    vocative,
)
from lingua_bt.language.syntax.tokens import Token

UNKNOWN_NOUN_COST = 2.5
FALLBACK_NOUN_COST = 3.5
MIN_ADJ_WEIGHT = 1.0  # log(1 + tagged): tagged at least about twice
_FORM_TERMS = {
    "NN": "NOUN",
    "NNS": "NOUN",
    "NNP": "NOUN",
    "VB": "VERB",
    "VBP": "VERB",
    "VBZ": "VERBZ",
    "VBD": "VERBD",
    "VBN": "VERBD",
    "VBG": "VING",
    "JJ": "ADJ",
    "JJR": "ADJ",
    "JJS": "ADJ",
    "RB": "ADV",
    "RBR": "ADV",
    "RBS": "ADV",
}
_CLAUSE_BREAK = {
    "COMMA",
    "AND",
    "THEN",
    "OR",
    "ELSE",
    "TOV",
    "STOP",
    "IF",
    "WHEN",
    "UNTIL",
    "WHILE",
}

_SERIAL_VERBS = {"go", "come"}
# Prepositions that also stand alone as adverbs of place ("the ice cream inside").
_LOCATIVE_ADVERBS = {
    "inside",
    "outside",
    "underneath",
    "beneath",
    "below",
    "above",
    "behind",
    "near",
}
STRANDED_COST = 2.0
VOCATIVE_COST = 0.5
NUMBER_NOUN_COST = 0.5
DET_ADJ_COST = 0.8
# Prepositions/particles that can also be adjectives ("the off button", "the tv is off").
_ADJ_ONLY = {"on", "off", "out", "down", "up", "inside", "outside", "over"}


@dataclass(frozen=True)
class Alt:
    """One reading of the words at a lattice position."""

    term: str | None  # grammar terminal; None = skip these words
    length: int
    value: str  # lemma or canonical closed-class value
    form: str  # Penn tag, or the closed-class section it came from
    cost: float
    info: Any = None  # cardinality (kind, n), number value, seconds per time unit...
    unknown: bool = False


def tag(tokens: list[Token], lexicon: Lexicon) -> list[list[Alt]]:
    """The lattice of alternatives per token position (see the module docstring)."""
    cc = closed_class()
    words = [t.text for t in tokens]
    n = len(words)
    lattice: list[list[Alt]] = [[] for _ in range(n)]
    for i, word in enumerate(words):
        alts = lattice[i]
        prev = words[i - 1] if i else ""
        nxt = words[i + 1] if i + 1 < n else ""
        closed_here = False
        for key in cc.by_first.get(word, ()):
            if tuple(words[i : i + len(key)]) != key:
                continue
            closed_here = closed_here or len(key) == 1
            bonus = -0.3 * (len(key) - 1)
            for term, value, form, info in cc.entries[key]:
                alts.extend(_closed_alts(term, value, form, info, key, i, words, lexicon, bonus))
        if word == "'s":
            if prev in BE_AFTER:
                alts.append(Alt("BE", 1, "is", "control", 0.0))
            else:
                alts.append(Alt("GEN", 1, "'s", "genitive", 0.0))
                alts.append(Alt("PLURAL_S", 1, "s", "plural", 0.8))
                alts.append(Alt("BE", 1, "is", "control", 1.5))
        elif is_number(word):
            number = number_value(word)
            term = (
                "TNUM"
                if nxt in ("times", "time")
                else "DNUM"
                if nxt in cc.data["time_units"]
                else "NUM"
            )
            alts.append(Alt(term, 1, word, "number", 0.0, number))
            if distance_before_place(words, i):
                alts.append(Alt(None, 2, word, "distance", 0.0))
            if prev in cc.data["prepositions"] and (not nxt or nxt in BREAK_WORDS):
                # "turn the volume up to 50", "set the oven to 350": a number alone after a
                # preposition is a value, the whole noun phrase
                alts.append(Alt("NOUN", 1, word, "CD", NUMBER_NOUN_COST, number))
        bound = duration_bound(words, i)
        if bound:
            alts.append(Alt(None, bound, word, "bound", 0.0))  # "for no more than 3 minutes"
        if closed_here and word in _ADJ_ONLY:
            alts.extend(
                a for a in _open_alts(word, i, words, lexicon, penalty=1.5) if a.term == "ADJ"
            )
        elif (not closed_here or word in ALSO_OPEN) and not is_number(word):
            alts.extend(_open_alts(word, i, words, lexicon, penalty=1.0 if closed_here else 0.0))
            alts.extend(_compound_alts(i, words, lexicon))
        if closed_here and (not nxt or nxt in BREAK_WORDS) and word in _LOCATIVE_ADVERBS:
            # "grab the ice cream inside": a preposition with no object says where, already known
            alts.append(Alt(None, 1, word, "stranded", STRANDED_COST))
        if word in _SERIAL_VERBS and nxt not in cc.by_first and likely_verb(nxt, lexicon):
            # "go get the cup": the serial "go" with no destination is not a task of its own
            alts.append(Alt(None, 1, word, "serial", 0.3))
        if i == 0 and vocative(words, lexicon):
            # "dave , take the cup": a name set off before an imperative addresses the robot
            alts.append(Alt(None, 2, word, "vocative", VOCATIVE_COST))
        if i == 0 and word == "there":
            # "there is coffee in the pot ; take that": a scene set before the instruction
            alts.append(Alt("EXIST", 1, "there", "control", 0.0))
        if i and reduced_relative(word, nxt, {a.term for a in lattice[i - 1]}, lexicon, cc):
            # "the bowl filled with chips", "everything related to the xbox": a past participle
            # after a noun and before its preposition describes the noun
            alts.append(Alt("VPART", 1, word, "VBN", 0.6))
        if not alts and word[0].isalnum():
            alts.append(Alt("NOUN", 1, word, "NN", UNKNOWN_NOUN_COST, unknown=True))
        _contextual(alts, i, words, lattice, lexicon)
        if _noun_may_follow(nxt, lexicon, cc):
            _prefer_adjective_modifier(alts, lexicon.readings(word))
        lattice[i] = _dedupe(alts)
    return lattice


def _closed_alts(
    term: str | None,
    value: str,
    form: str,
    info: Any,
    key: tuple[str, ...],
    i: int,
    words: list[str],
    lexicon: Lexicon,
    bonus: float,
) -> list[Alt]:
    """Alternatives of one closed-class entry, adjusted by its neighbours."""
    length = len(key)
    nxt = words[i + length] if i + length < len(words) else ""
    cost = bonus
    if term == "NUM" and nxt in ("times", "time"):
        term = "TNUM"
    elif term == "NUM" and nxt in closed_class().data["time_units"]:
        term = "DNUM"
    if term == "DIALOG":
        # alone, "stop"/"try"/"done" are dialogue words; inside a longer utterance ordinary words
        cost += 1.0 if sum(1 for w in words if w[0].isalnum()) > length else -1.0
    if term in ("AND", "NPAND", "OR", "NPOR", "COMMA", "NPCOMMA"):
        final_verb = key == ("and",) and final_verb_after_pp(words, i, lexicon)
        # "and ginger ale": a compound noun outweighs a barely attested verb reading
        compound_next = compound_over_rare_verb(i + length, words, lexicon)
        verb_next = (likely_verb(nxt, lexicon) and not compound_next) or final_verb
        wants_task = term in ("AND", "OR", "COMMA")
        cost += 0.0 if wants_task == verb_next else (1.2 if final_verb else 0.6)
        if key[0] in ("and", "or") and i >= 2 and words[i - 2] == ",":
            # "X , Y and Z": the last item of a list of nouns
            cost += 0.8 if wants_task else -0.3
    if term == "REL":
        cost += 0.5
    if term == "PN" and key == ("that",):
        cost += 0.2
    if term == "PART" or (term == "PREP" and key[0] in closed_class().words("particles")):
        verb = verb_before(words, i, lexicon)
        phrasal = verb is not None and lexicon.phrasal(verb, key[0])
        if term == "PART":
            cost += 0.0 if phrasal else (1.0 if verb is not None else 3.0)
            if not phrasal and verb is not None and _bare_verb_before(words, i, verb, lexicon):
                # "toggle off the burner": WordNet lacks the phrasal verb, but a verb that takes
                # no destination, followed at once by the particle, is likelier phrasal
                cost -= 0.6
        elif phrasal and words[i - 1 : i] and verb_before(words, i, lexicon, 1):
            cost += 0.3
    out = [Alt(term, length, value, form, cost, info)]
    if term == "NUM" and length == 1 and distance_before_place(words, i):
        out.append(Alt(None, 2, value, "distance", 0.0))  # "two feet in front of"
    if key == ("to",) and likely_verb(nxt, lexicon):
        # "to" before a verb may start a purpose clause: "use the scoop to add ice cream"
        out.append(Alt("TOV", 1, "to", "control", 0.8))
    if key == ("to",) and term == "PREP" and place_preposition_at(words, i + 1):
        # "move the couch to in front of the tv": the goal "to" before a place is redundant
        out.append(Alt(None, 1, "to", "redundant", 0.3))
    if key == ("of",) and clause_verb_before(words, i, lexicon):
        # "dispose of the cans and bottles": "of" after a clause-initial verb is that verb's
        # preposition, taking a whole list, not a noun's "of" ("a bag of chips")
        out.append(Alt("PREP", 1, "of", "preposition", 0.3))
    if key == ("by",) and any(r.form == "VBG" for r in lexicon.readings(nxt)):
        # "open it by pulling the handle": a means clause, done first
        out.append(Alt("BY", 1, "by", "control", 0.0))
    if key == ("before",) and any(r.form == "VBG" for r in lexicon.readings(nxt)):
        # "wait a minute before serving it": the -ing clause is the next step
        out.append(Alt("BEFORE", 1, "before", "control", 0.0))
    if key == ("and",) and term == "AND":
        out.append(Alt("CAND", 1, "and", "conjunction", 0.5))
    if (
        key in (("after",), ("in",), ("within",))
        and term in ("WHEN", "PREP")
        and duration_ahead(words, i + 1)
    ):
        out.append(Alt("DELAY", 1, key[0], "control", -0.5))
    if key == ("for",) and awaits_event(words, i):
        # "wait for the water to boil": the object is the subject of an awaited event
        out.append(Alt("AWAIT", 1, "for", "control", -0.5))
        return out
    if key == ("for",):
        ahead = duration_ahead(words, i + 1)
        if term == "FOR":
            out = [Alt("FOR", 1, "for", "control", 0.0 if ahead else 3.0)]
        elif term == "PREP" and ahead:
            out = [Alt("PREP", 1, "for", "preposition", 2.0)]
    return out


def _open_alts(word: str, i: int, words: list[str], lexicon: Lexicon, penalty: float) -> list[Alt]:
    """Alternatives from the lexicon's open-class readings."""
    readings = lexicon.readings(word)
    out: list[Alt] = []
    _CACHE.setdefault(word, tuple(_plain_alts(readings)))
    if readings:
        top = max(r.weight for r in readings)
        for r in readings:
            term = _FORM_TERMS.get(r.form)
            if term is None:
                continue
            cost = min(2.0, 0.4 * (top - r.weight)) + penalty
            if term == "ADV":
                out.append(Alt(None, 1, r.lemma, r.form, cost + 0.3))
            out.append(Alt(term, 1, r.lemma, r.form, cost))
        if not any(a.term == "NOUN" for a in out):
            out.append(Alt("NOUN", 1, word, "NN", FALLBACK_NOUN_COST))
    return out


def _plain_alts(readings: tuple[Any, ...]) -> list[Alt]:
    """Context-free alternatives of a word's readings (to judge a neighbour's likely category)."""
    if not readings:
        return []
    top = max(r.weight for r in readings)
    return [
        Alt(_FORM_TERMS.get(r.form), 1, r.lemma, r.form, min(2.0, 0.4 * (top - r.weight)))
        for r in readings
    ]


def _compound_alts(i: int, words: list[str], lexicon: Lexicon) -> list[Alt]:
    """WordNet noun compounds spelled out over several tokens ("living room", "garbage can")."""
    found = noun_compound(i, words, lexicon)
    if found is None:
        return []
    length, lemma, form = found
    return [Alt("NOUN", length, lemma, form, -0.2)]


def _contextual(
    alts: list[Alt], i: int, words: list[str], lattice: list[list[Alt]], lexicon: Lexicon
) -> None:
    """Prefer verbs at the start of a clause and nouns after a determiner."""
    if not alts:
        return
    starts_clause = (
        i == 0
        or any(a.term in _CLAUSE_BREAK for a in lattice[i - 1])
        or any(a.term is None for a in lattice[i - 1])
    )
    after_det = i > 0 and any(a.term in ("DET", "POSS", "NUM") for a in lattice[i - 1])
    # "the back left burner": a chain of modifiers (the next word an adjective too)
    modifier_next = i + 1 < len(words) and any(
        r.pos == "adj" for r in lexicon.readings(words[i + 1])
    )
    for k, a in enumerate(alts):
        if starts_clause and a.term == "VERB":
            alts[k] = Alt(a.term, a.length, a.value, a.form, min(a.cost, 1.0) - 0.2, a.info)
        elif (
            a.term == "NOUN"
            and a.length == 1
            and i > 0
            and not starts_clause
            and not after_det
            and _verb_first(a.value, words[i], lattice[i - 1])
        ):
            # "... the table turn off the tv": a likely verb after a noun starts a new clause
            alts[k] = Alt(a.term, a.length, a.value, a.form, a.cost + 1.5, a.info, a.unknown)
        elif starts_clause and a.term == "NOUN" and i == 0:
            alts[k] = Alt(a.term, a.length, a.value, a.form, a.cost + 1.0, a.info, a.unknown)
        elif a.term == "NOUN" and any(b.term == "ADJ" and b.cost <= a.cost for b in alts):
            # "instant ramen": an adjective reading at least as likely as the noun one wins
            alts[k] = Alt(a.term, a.length, a.value, a.form, a.cost + 0.3, a.info, a.unknown)
        elif after_det and a.term in ("VERB", "VERBZ"):
            alts[k] = Alt(a.term, a.length, a.value, a.form, a.cost + 1.5, a.info)
        elif after_det and a.term == "ADJ" and a.cost > DET_ADJ_COST and modifier_next:
            # "the back left burner": between a determiner and another modifier a word is a
            # modifier before it is a particle or a rarer noun ("the back"); "the center table"
            # stays a compound
            alts[k] = Alt(a.term, a.length, a.value, a.form, DET_ADJ_COST, a.info)


def _bare_verb_before(words: list[str], i: int, verb: str, lexicon: Lexicon) -> bool:
    """Whether the word before ``i`` is ``verb`` itself, a verb without destinations."""
    return (
        i > 0
        and verb not in closed_class().data["pp_verbs"]
        and any(r.lemma == verb and r.pos == "verb" for r in lexicon.readings(words[i - 1]))
    )


def _noun_may_follow(word: str, lexicon: Lexicon, cc: ClosedClass) -> bool:
    """Whether ``word`` can head a noun phrase: a noun reading, or unknown (a name)."""
    if not word or not word[0].isalnum() or is_number(word):
        return False
    readings = lexicon.readings(word)
    if readings:
        return any(r.pos == "noun" for r in readings)
    return word not in cc.by_first


def _prefer_adjective_modifier(alts: list[Alt], readings: tuple[Any, ...]) -> None:
    """Before a possible noun, a word with an adjective reading modifies it as an adjective.

    "instant ramen", "front right burner": WordNet's noun senses ("an instant", "the front")
    are likelier in general, but before another noun the attributive adjective is the usual
    reading; a real noun-noun compound in WordNet ("coffee table") is a multi-word entry and
    unaffected.  Only an adjective attested in WordNet's concordance counts (``MIN_ADJ_WEIGHT``):
    "vanilla syrup" stays a compound.
    """
    if not any(r.pos == "adj" and r.weight >= MIN_ADJ_WEIGHT for r in readings):
        return
    for k, a in enumerate(alts):
        if a.term == "NOUN" and a.length == 1:
            alts[k] = Alt(a.term, a.length, a.value, a.form, a.cost + 1.0, a.info, a.unknown)


def _verb_first(lemma: str, word: str, before: list[Alt]) -> bool:
    """Whether ``word`` after a possible noun is rather a verb than a compound's second noun."""
    if not any(a.term == "NOUN" for a in before):
        return False
    return any(a.term == "VERB" and a.cost <= 1.2 for a in _CACHE.get(word, ()))


_CACHE: dict[str, tuple[Alt, ...]] = {}


def _dedupe(alts: list[Alt]) -> list[Alt]:
    best: dict[tuple[str | None, int, str, str], Alt] = {}
    for a in alts:
        key = (a.term, a.length, a.value, a.form if a.term in ("NOUN", "DET", "PREP") else "")
        if key not in best or a.cost < best[key].cost:
            best[key] = a
    return sorted(best.values(), key=lambda a: a.cost)

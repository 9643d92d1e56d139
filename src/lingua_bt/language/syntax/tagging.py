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
Costs (``config.Costs``, every one named in ``data/costs.yaml``) come from the lexicon's weights
plus contextual preferences that need only the neighbouring
words: a verb is likely at the start of a clause, a noun after a determiner, "and" before a verb
joins tasks rather than nouns, "of" after a clause-initial verb is that verb's preposition, "by"
before an -ing verb starts a means clause, a serial "go" before a verb may be skipped.
"""

from __future__ import annotations

from dataclasses import dataclass, replace
from functools import lru_cache
from typing import Any

from lingua_bt.language.config import Costs
from lingua_bt.language.lexicon.closed_class import ClosedClass
from lingua_bt.language.lexicon.compounds import compound_over_rare_verb, noun_compound
from lingua_bt.language.lexicon.wordnet import Lexicon, Reading
from lingua_bt.language.syntax.context import (
    Neighbours,
    is_decade,
    is_fraction,
    is_number,
    number_value,
)
from lingua_bt.language.syntax.tokens import Token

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
# Terminals after which a clause starts.
_CLAUSE_BREAK = frozenset(
    {"COMMA", "AND", "THEN", "OR", "ELSE", "TOV", "STOP", "IF", "WHEN", "UNTIL", "WHILE"}
)


@lru_cache(maxsize=8)
def _names_by_first(names: frozenset[str]) -> dict[str, list[tuple[str, ...]]]:
    """The world's nouns of several words, by their first word (one index per set of names)."""
    out: dict[str, list[tuple[str, ...]]] = {}
    for name in names:
        parts = tuple(name.split())
        if len(parts) > 1:
            out.setdefault(parts[0], []).append(parts)
    return out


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

    def costing(self, cost: float) -> Alt:
        """The same reading at another cost."""
        return Alt(self.term, self.length, self.value, self.form, cost, self.info, self.unknown)


class Tagger:
    """Tags utterances with one lexicon, closed class and set of costs."""

    def __init__(self, lexicon: Lexicon, closed: ClosedClass, costs: Costs) -> None:
        self.lexicon = lexicon
        self.closed = closed
        self.words = closed.words
        self.costs = costs
        self.near = Neighbours(lexicon, closed, costs.likely_verb_margin)
        # first words that make a WordNet compound a literal description (lexicon/compounds.py)
        self.literal_words = self.words.property_adjectives | self.words.amount_words

    def tag(self, tokens: list[Token], names: frozenset[str] = frozenset()) -> list[list[Alt]]:
        """The lattice of alternatives per token position (see the module docstring). ``names``
        are nouns of several words the world knows ("milk drink", "window table"): a compound
        noun like WordNet's, wherever they are spelled out."""
        cc, c, near = self.closed, self.costs, self.near
        words = [t.text for t in tokens]
        n = len(words)
        lattice: list[list[Alt]] = [[] for _ in range(n)]
        known = self._names(words, names) if names else {}
        for i, word in enumerate(words):
            alts = lattice[i]
            prev = words[i - 1] if i else ""
            nxt = words[i + 1] if i + 1 < n else ""
            closed_here = False
            place_phrase = False  # "next to", "on top of": a phrase of place starts here
            for key in cc.by_first.get(word, ()):
                if tuple(words[i : i + len(key)]) != key:
                    continue
                if self._redo_elsewhere(key, i, words):
                    continue  # "again" alone repeats; in a task it is its adverb
                closed_here = closed_here or len(key) == 1
                place_phrase = place_phrase or (len(key) > 1 and cc.is_preposition(key))
                bonus = -c.multiword_bonus * (len(key) - 1)
                for term, value, form, info in cc.entries[key]:
                    if term == "THEN" and place_phrase:
                        # "... and the knife next to the glass": "next" is not "then" here
                        bonus += c.then_in_place_phrase
                    alts.extend(self._closed_alts(term, value, form, info, key, i, words, bonus))
            if word == "'s":
                if prev in self.words.be_after:
                    alts.append(Alt("BE", 1, "is", "control", 0.0))
                else:
                    alts.append(Alt("GEN", 1, "'s", "genitive", 0.0))
                    alts.append(Alt("PLURAL_S", 1, "s", "plural", c.genitive_plural))
                    alts.append(Alt("BE", 1, "is", "control", c.genitive_is))
            elif is_number(word):
                number = number_value(word)
                term = (
                    "TNUM"
                    if nxt in ("times", "time")
                    else "DNUM"
                    if nxt in self.words.time_units
                    else "NUM"
                )
                alts.append(Alt(term, 1, word, "number", 0.0, number))
                if is_fraction(word) and any(r.pos == "adj" for r in self.lexicon.readings(nxt)):
                    # "fill the jug 3/4 full": a degree of the state, kept as the task's adverb
                    alts.append(Alt(None, 1, word, "RB", c.adverb_skipped))
                if near.distance_before_place(words, i):
                    alts.append(Alt(None, 2, word, "distance", 0.0))
                if prev in self.words.prepositions and (not nxt or nxt in self.words.break_words):
                    # "turn the volume up to 50", "set the oven to 350": a number alone after a
                    # preposition is a value, the whole noun phrase
                    alts.append(Alt("NOUN", 1, word, "CD", c.number_noun, number))
            elif is_decade(word):  # "80s music": which music, as an adjective says
                alts.append(Alt("ADJ", 1, word, "JJ", 0.0))
            bound = near.duration_bound(words, i)
            if bound:
                alts.append(Alt(None, bound, word, "bound", 0.0))  # "for no more than 3 minutes"
            if closed_here and word in self.words.adjective_particles:
                alts.extend(
                    a
                    for a in self._open_alts(word, penalty=c.closed_word_adjective)
                    if a.term == "ADJ"
                )
            elif (not closed_here or self._also_open(word)) and not is_number(word):
                penalty = c.closed_word_open_reading if closed_here else 0.0
                alts.extend(self._open_alts(word, penalty=penalty))
                alts.extend(self._compound_alts(i, words))
                alts.extend(known.get(i, ()))
            if (
                closed_here
                and (not nxt or nxt in self.words.break_words)
                and word in self.words.locative_adverbs
            ):
                # "grab the ice cream inside": a preposition with no object says where, known
                alts.append(Alt(None, 1, word, "stranded", c.stranded_preposition))
            if word in self.words.serial_verbs and nxt not in cc.by_first and near.likely_verb(nxt):
                # "go get the cup": the serial "go" with no destination is not a task of its own
                alts.append(Alt(None, 1, word, "serial", c.serial_verb))
            if i == 0 and near.vocative(words):
                # "dave , take the cup": a name set off before an imperative addresses the robot
                alts.append(Alt(None, 2, word, "vocative", c.vocative))
            if i == 0 and word == "there":
                # "there is coffee in the pot ; take that": a scene set before the instruction
                alts.append(Alt("EXIST", 1, "there", "control", 0.0))
            if i and near.reduced_relative(word, nxt, {a.term for a in lattice[i - 1]}):
                # "the bowl filled with chips", "everything related to the xbox": a past
                # participle after a noun and before its preposition describes the noun; one
                # spelled as its imperative ("put", "set") rather starts the next task of a
                # run-on ("grab the lid put it on the pot")
                base = any(r.form == "VB" for r in self.lexicon.readings(word))
                cost = c.reduced_relative + c.base_form_participle * base
                alts.append(Alt("VPART", 1, word, "VBN", cost))
            perfect = [r for r in self.lexicon.readings(word) if r.form == "VBN"]
            if prev in self.words.perfect_auxiliaries and perfect:
                # "once the soup has cooled": a participle after "has" is a perfect, never a
                # noun ("the washing machine has finished")
                alts.append(Alt("VPERF", 1, perfect[0].lemma, "VBN", 0.0))
            if word in self.words.auxiliaries:  # "has", "does" are never nouns ("ha", "doe")
                alts[:] = [a for a in alts if a.term != "NOUN"]
            if i and near.manner_after_object(words, i, {a.term for a in lattice[i - 1]}):
                # "serve it cold", "paint the fence white": how the thing is served or ends up,
                # not a second thing; kept as the task's adverb
                alts.append(Alt(None, 1, word, "manner", c.manner_adjective))
            if not alts and word[0].isalnum():
                alts.append(Alt("NOUN", 1, word, "NN", c.unknown_noun, unknown=True))
                if self._opens_clause(words, i) and self._object_follows(nxt):
                    # "frobnicate the block": a verb the robot does not know yet; it asks how
                    alts.append(Alt("VERB", 1, word, "VB", c.unknown_verb, unknown=True))
            self._contextual(alts, i, words, lattice)
            if self._noun_may_follow(nxt):
                self._prefer_adjective_modifier(alts, self.lexicon.readings(word))
            lattice[i] = _dedupe(alts)
        return lattice

    def _redo_elsewhere(self, key: tuple[str, ...], i: int, words: list[str]) -> bool:
        """A phrase that only repeats the last instruction ("once more"), not the whole
        utterance but for punctuation and fillers."""
        if any(entry[0] != "REDO" for entry in self.closed.entries[key]):
            return False
        rest = words[:i] + words[i + len(key) :]
        return not all(not w[0].isalnum() or w in self.words.fillers for w in rest)

    def _closed_alts(
        self,
        term: str | None,
        value: str,
        form: str,
        info: Any,
        key: tuple[str, ...],
        i: int,
        words: list[str],
        bonus: float,
    ) -> list[Alt]:
        """Alternatives of one closed-class entry, adjusted by its neighbours."""
        c, near, lexicon = self.costs, self.near, self.lexicon
        length = len(key)
        nxt = words[i + length] if i + length < len(words) else ""
        cost = bonus
        if term == "NUM" and nxt in ("times", "time"):
            term = "TNUM"
        elif term == "NUM" and nxt in self.words.time_units:
            term = "DNUM"
        if term == "DIALOG":
            # alone, "stop"/"try"/"done" are dialogue words; inside a longer utterance ordinary
            longer = sum(1 for w in words if w[0].isalnum()) > length
            cost += c.dialogue_word_in_sentence if longer else -c.dialogue_word_alone
        if term in ("AND", "NPAND", "OR", "NPOR", "COMMA", "NPCOMMA"):
            final_verb = key == ("and",) and near.final_verb_after_pp(words, i)
            # "and ginger ale": a compound noun outweighs a barely attested verb reading
            compound_next = compound_over_rare_verb(
                i + length,
                words,
                lexicon,
                c.rare_verb_weight,
                c.lexicalised_senses,
                self.literal_words,
            )
            verb_next = (near.likely_verb(nxt) and not compound_next) or final_verb
            wants_task = term in ("AND", "OR", "COMMA")
            mismatch = c.conjunction_final_verb if final_verb else c.conjunction_mismatch
            cost += 0.0 if wants_task == verb_next else mismatch
            if key[0] in ("and", "or") and i >= 2 and words[i - 2] == ",":
                # "X , Y and Z": the last item of a list of nouns
                cost += c.list_end_task if wants_task else -c.list_end_noun_bonus
        if term == "REL":
            cost += c.relative_pronoun
        if term == "PN" and key == ("that",):
            cost += c.that_pronoun
        if term == "PART" or (term == "PREP" and key[0] in self.words.particles):
            verb = near.verb_before(words, i)
            phrasal = verb is not None and lexicon.phrasal(verb, key[0])
            if term == "PART":
                cost += (
                    0.0
                    if phrasal
                    else (c.particle_not_phrasal if verb is not None else c.particle_without_verb)
                )
                if not phrasal and verb is not None and self._bare_verb_before(words, i, verb):
                    # "toggle off the burner": WordNet lacks the phrasal verb, but a verb that
                    # takes no destination, followed at once by the particle, is likelier phrasal
                    cost -= c.particle_after_bare_verb
            elif phrasal and words[i - 1 : i] and near.verb_before(words, i, 1):
                cost += c.preposition_of_phrasal
        out = [Alt(term, length, value, form, cost, info)]
        if term == "NUM" and length == 1 and near.distance_before_place(words, i):
            out.append(Alt(None, 2, value, "distance", 0.0))  # "two feet in front of"
        if key == ("to",) and (near.likely_verb(nxt) or self._verb_with_object(words, i + 1)):
            # "to" before a verb may start a purpose clause: "use the scoop to add ice cream",
            # "go out to water the roses" (a noun-first word before a determiner is a verb)
            out.append(Alt("TOV", 1, "to", "control", c.purpose_to))
        if key == ("to",) and term == "PREP" and near.place_preposition_at(words, i + 1):
            # "push the sofa to in front of the tv": the goal "to" before a place is redundant
            out.append(Alt(None, 1, "to", "redundant", c.redundant_to))
        if key == ("of",) and near.clause_verb_before(words, i):
            # "dispose of the cans and bottles": "of" after a clause-initial verb is that verb's
            # preposition, taking a whole list, not a noun's "of" ("a bag of chips")
            out.append(Alt("PREP", 1, "of", "preposition", c.verb_preposition_of))
        if key == ("by",) and any(r.form == "VBG" for r in lexicon.readings(nxt)):
            # "open it by pulling the handle": a means clause, done first ("by" as a
            # preposition of a gerund noun is the rarer reading: "make tea by boiling water")
            out = [replace(a, cost=a.cost + c.by_gerund_preposition) for a in out]
            out.append(Alt("BY", 1, "by", "control", 0.0))
        if key == ("before",) and any(r.form == "VBG" for r in lexicon.readings(nxt)):
            # "wait a minute before serving it": the -ing clause is the next step
            out.append(Alt("BEFORE", 1, "before", "control", 0.0))
        if key == ("and",) and term == "AND":
            out.append(Alt("CAND", 1, "and", "conjunction", c.condition_and))
            if near.object_gap_ahead(words, i + 1):
                # "... and the blue one in the box": a new object for the verb before, unsaid
                out.append(Alt("GAPAND", 1, "and", "conjunction", c.conjunction_mismatch))
        if (
            key in (("after",), ("in",), ("within",))
            and term in ("WHEN", "PREP")
            and near.duration_ahead(words, i + 1)
        ):
            out.append(Alt("DELAY", 1, key[0], "control", -c.delay_bonus))
        if key == ("for",) and near.awaits_event(words, i):
            # "wait for the water to boil": the object is the subject of an awaited event
            out.append(Alt("AWAIT", 1, "for", "control", -c.await_bonus))
            return out
        if key == ("for",):
            ahead = near.duration_ahead(words, i + 1)
            if term == "FOR":
                out = [Alt("FOR", 1, "for", "control", 0.0 if ahead else c.for_without_duration)]
            elif term == "PREP" and ahead:
                out = [Alt("PREP", 1, "for", "preposition", c.for_duration_preposition)]
        return out

    def _verb_with_object(self, words: list[str], i: int) -> bool:
        """Whether ``words[i]`` can be a base verb and a determiner or possessive follows it."""
        after = words[i + 1] if i + 1 < len(words) else ""
        return (after in self.words.determiners or after in self.words.possessives) and any(
            r.form in ("VB", "VBP")
            for r in self.lexicon.readings(words[i] if i < len(words) else "")
        )

    def _opens_clause(self, words: list[str], i: int) -> bool:
        """Whether position ``i`` starts a clause: first, or after a filler, comma or "then"."""
        before = words[i - 1] if i else ""
        return (
            not i
            or before in (",", "and")
            or before in self.words.fillers
            or (before in self.words.then_words)
        )

    def _object_follows(self, word: str) -> bool:
        """Whether ``word`` opens an object: a determiner, possessive or pronoun."""
        w = self.words
        return word in w.determiners or word in w.possessives or word in w.pronouns

    def _also_open(self, word: str) -> bool:
        """A closed-class word that is also an ordinary word (a cancel verb: "stop the fan")."""
        return word in self.words.also_open or word in self.words.cancel_verbs

    def _open_alts(self, word: str, penalty: float) -> list[Alt]:
        """Alternatives from the lexicon's open-class readings."""
        readings = self.lexicon.readings(word)
        out: list[Alt] = []
        if readings:
            for r, cost in zip(readings, self._reading_costs(readings), strict=True):
                term = _FORM_TERMS.get(r.form)
                if term is None:
                    continue
                cost += penalty
                if term == "ADV" and readings[0].pos == "noun":
                    cost += self.costs.noun_first_adverb  # "the kitchen counter": a noun
                elif term == "ADV":
                    # an adverb the grammar has no place for ("fill it halfway"), kept as the
                    # task's adverb
                    out.append(Alt(None, 1, r.lemma, r.form, cost + self.costs.adverb_skipped))
                out.append(Alt(term, 1, r.lemma, r.form, cost))
            if not any(a.term == "NOUN" for a in out):
                out.append(Alt("NOUN", 1, word, "NN", self.costs.fallback_noun))
        return out

    def _reading_costs(self, readings: tuple[Reading, ...]) -> list[float]:
        """Each reading's cost from how far its weight is below the likeliest reading's."""
        c = self.costs
        top = max(r.weight for r in readings)
        return [
            min(c.reading_cost_cap, c.reading_weight_scale * (top - r.weight)) for r in readings
        ]

    def _names(self, words: list[str], names: frozenset[str]) -> dict[int, list[Alt]]:
        """Where the world's nouns of several words start, as noun readings of their span (the
        last word may be plural: "two milk drinks")."""
        out: dict[int, list[Alt]] = {}
        by_first = _names_by_first(names)
        for i, word in enumerate(words):
            for parts in by_first.get(word, ()):
                k = len(parts)
                span = words[i : i + k]
                if len(span) < k or span[:-1] != list(parts[:-1]):
                    continue
                last = span[-1]
                if last != parts[-1] and self.lexicon.singular(last) != parts[-1]:
                    continue
                form = "NN" if last == parts[-1] else "NNS"
                bonus = -self.costs.compound_noun_bonus
                out.setdefault(i, []).append(Alt("NOUN", k, " ".join(parts), form, bonus))
        return out

    def _compound_alts(self, i: int, words: list[str]) -> list[Alt]:
        """WordNet noun compounds spelled out over several tokens ("living room", "garbage can")."""
        found = noun_compound(
            i, words, self.lexicon, self.costs.lexicalised_senses, self.literal_words
        )
        if found is None:
            return []
        length, lemma, form = found
        return [Alt("NOUN", length, lemma, form, -self.costs.compound_noun_bonus)]

    def _contextual(
        self, alts: list[Alt], i: int, words: list[str], lattice: list[list[Alt]]
    ) -> None:
        """Prefer verbs at the start of a clause and nouns after a determiner."""
        if not alts:
            return
        c = self.costs
        starts_clause = (
            i == 0
            or any(a.term in _CLAUSE_BREAK for a in lattice[i - 1])
            or any(a.term is None for a in lattice[i - 1])
        )
        after_det = i > 0 and any(a.term in ("DET", "POSS", "NUM") for a in lattice[i - 1])
        # "the back left burner": a chain of modifiers (the next word an adjective too)
        modifier_next = i + 1 < len(words) and any(
            r.pos == "adj" for r in self.lexicon.readings(words[i + 1])
        )
        for k, a in enumerate(alts):
            if starts_clause and a.term == "VERB":
                alts[k] = a.costing(min(a.cost, c.clause_verb_cap) - c.clause_verb_bonus)
            elif (
                a.term == "NOUN"
                and a.length == 1
                and i > 0
                and not starts_clause
                and not after_det
                and self._verb_first(words[i], lattice[i - 1])
            ):
                # "... the table turn off the tv": a likely verb after a noun starts a new clause
                alts[k] = a.costing(a.cost + c.verb_after_noun)
            elif starts_clause and a.term == "NOUN" and i == 0:
                alts[k] = a.costing(a.cost + c.clause_initial_noun)
            elif a.term == "NOUN" and any(b.term == "ADJ" and b.cost <= a.cost for b in alts):
                # "instant ramen": an adjective reading at least as likely as the noun one wins
                alts[k] = a.costing(a.cost + c.noun_beside_adjective)
            elif after_det and a.term in ("VERB", "VERBZ"):
                alts[k] = a.costing(a.cost + c.verb_after_determiner)
            elif (
                after_det and a.term == "ADJ" and a.cost > c.determiner_adjective and modifier_next
            ):
                # "the back left burner": between a determiner and another modifier a word is a
                # modifier before it is a particle or a rarer noun ("the back"); "the center
                # table" stays a compound
                alts[k] = a.costing(c.determiner_adjective)

    def _bare_verb_before(self, words: list[str], i: int, verb: str) -> bool:
        """Whether the word before ``i`` is ``verb`` itself, a verb without destinations."""
        return (
            i > 0
            and verb not in self.words.pp_verbs
            and any(
                r.lemma == verb and r.pos == "verb" for r in self.lexicon.readings(words[i - 1])
            )
        )

    def _noun_may_follow(self, word: str) -> bool:
        """Whether ``word`` can head a noun phrase: a noun reading, or unknown (a name)."""
        if not word or not word[0].isalnum() or is_number(word):
            return False
        readings = self.lexicon.readings(word)
        if readings:
            return any(r.pos == "noun" for r in readings)
        return word not in self.closed.by_first

    def _prefer_adjective_modifier(self, alts: list[Alt], readings: tuple[Reading, ...]) -> None:
        """Before a possible noun, a word with an adjective reading modifies it as an adjective.

        "instant ramen", "front right burner": WordNet's noun senses ("an instant", "the front")
        are likelier in general, but before another noun the attributive adjective is the usual
        reading; a real noun-noun compound in WordNet ("coffee table") is a multi-word entry and
        unaffected.  Only an adjective attested in WordNet's concordance counts
        (``costs.min_adjective_weight``): "vanilla syrup" stays a compound.
        """
        c = self.costs
        if not any(r.pos == "adj" and r.weight >= c.min_adjective_weight for r in readings):
            return
        for k, a in enumerate(alts):
            if a.term == "NOUN" and a.length == 1:
                alts[k] = a.costing(a.cost + c.noun_before_noun)

    def _verb_first(self, word: str, before: list[Alt]) -> bool:
        """Whether ``word`` after a possible noun is rather a verb than a compound's second noun:
        its plain (context-free) verb reading is likely enough."""
        if not any(a.term == "NOUN" for a in before):
            return False
        readings = self.lexicon.readings(word)
        if not readings:
            return False
        return any(
            _FORM_TERMS.get(r.form) == "VERB" and cost <= self.costs.likely_verb_cost
            for r, cost in zip(readings, self._reading_costs(readings), strict=True)
        )


def _dedupe(alts: list[Alt]) -> list[Alt]:
    best: dict[tuple[str | None, int, str, str], Alt] = {}
    for a in alts:
        key = (a.term, a.length, a.value, a.form if a.term in ("NOUN", "DET", "PREP") else "")
        if key not in best or a.cost < best[key].cost:
            best[key] = a
    return sorted(best.values(), key=lambda a: a.cost)

"""Naming the café's objects as people say them, and finding what a description means.

Every object of the spec has names made of words: its spec name split at capitals and digits
("WindowTable5" is the *window table* numbered 5, "ADMilk" the *ad milk*, "Sandwiches" a
*sandwich*), plus the extra names of ``data/aliases.yaml``. A thing whose words another thing shares
with a number ("Bar" beside "Bar2") answers to number 1 as well.

A description (an object frame: noun, adjectives, number, "by the window") matches a name when

* its noun is the name's last word or the whole name, or shares a WordNet sense with it, or is a
  kind of it within ``WORDNET_DEPTH`` steps ("latte" -> "coffee"), among the senses of things one
  can serve or handle (``language.lexicon.senses.LEXFILES``);
* each of its other words (adjectives, the rest of a compound noun) is a word of the name, or a
  word no name of the café uses: such a word only describes ("a hot milk", "a fresh pot of
  coffee"), it cannot pick anything out; the noun of a "by"/"near" phrase may name too ("the
  table by the window" is a window table);
* its number, if it has one, is the name's.

How far down WordNet a kind may be depends on the thing. A *makable* (coffee, water, dessert) is
made to order, in whichever kind the customer names: a latte is a coffee two steps down. Anything
else is stocked as it is, and only a kind one step down is that item (cola is a soft drink,
cheesecake a cake, a bun bread); one two steps down is a product of its own the café does not
stock (a croissant is a roll, a kind of bread; a doughnut is a kind of cake): the café says it has
none rather than serve something else. A place, a piece of furniture or an appliance is one fixed
thing, named by its own words or a word sharing a sense with them, never by a kind of it (a sofa
is a kind of seat, not the café's chairs).

Among the names that match, the best is the one said in its own words, then the one with the
fewest steps through WordNet ("bar" is the Bar, although WordNet also calls a cake a bar), then the
fewest words left unsaid ("table 5" is the window table 5, the only table 5; "the bar" is Bar,
not Bar2). Every thing tied at the best score is returned: a plural or "all" takes them all, "a"
any of them, "the" asks which.
"""

from __future__ import annotations

import re
from collections.abc import Callable, Iterable
from dataclasses import dataclass
from functools import lru_cache

from lingua_bt.frames import ObjectFrame
from lingua_bt.language.lexicon.senses import LEXFILES, NounSenses
from lingua_bt.language.lexicon.wordnet import Lexicon

WORDNET_DEPTH = 2  # for makables; stocked items take kinds one step down (``STOCKED_DEPTH``)
STOCKED_DEPTH = 1
NEAR_PREPOSITIONS = ("by", "near", "beside", "next_to", "close_to")
_CAMEL = re.compile(r"[A-Z]+(?=[A-Z][a-z])|[A-Z]?[a-z]+|[A-Z]+|\d+")


@dataclass(frozen=True)
class Name:
    """One way of naming a thing: words (lower case, the last one singular) and a number."""

    thing: str
    words: tuple[str, ...]
    label: str | None = None
    plural: bool = False  # the spec names the thing in the plural ("Mugs" beside "Mug")

    @property
    def head(self) -> str:
        return self.words[-1]

    @property
    def phrase(self) -> str:
        return " ".join(self.words)


@dataclass(frozen=True)
class Described:
    """What a description says: its noun, the other words that must name, the words of a
    "by the window" that may name, and a number."""

    noun: str
    head: str
    modifiers: tuple[str, ...]
    label: str | None
    nearby: tuple[str, ...] = ()
    plural: bool = False


def split_name(spec_name: str) -> tuple[list[str], str | None]:
    """ "WindowTable5" -> (["window", "table"], "5"); "ADMilk" -> (["ad", "milk"], None)."""
    parts = _CAMEL.findall(spec_name)
    label = parts.pop() if parts and parts[-1].isdigit() else None
    return [p.lower() for p in parts], label


class CafeNames:
    """The names of a café's things, and the matching of descriptions against them."""

    def __init__(
        self,
        things: Iterable[str],
        aliases: dict[str, list[str]],
        lexicon: Lexicon,
        senses: NounSenses,
        made_to_order: Iterable[str] = (),
        items: Iterable[str] | None = None,
    ) -> None:
        self.lexicon, self.senses = lexicon, senses
        self.made_to_order = frozenset(made_to_order)
        self.items = None if items is None else frozenset(items)
        self.names: dict[str, list[Name]] = {}
        for thing in things:
            words, label = split_name(thing)
            singular = self._singular(words)
            own = [Name(thing, singular, label, bool(words) and singular[-1] != words[-1])]
            extra = [Name(thing, self._singular(a.split()), label) for a in aliases.get(thing, [])]
            self.names[thing] = own + extra
        self._number_the_first()
        self.vocabulary = {w for names in self.names.values() for n in names for w in n.words}
        # each WordNet sense of a name's phrase -> the phrases that have it, so a spoken noun is
        # looked up by walking its own senses' hypernyms once (``kinds_of``)
        self._by_sense: dict[int, set[str]] = {}
        for names in self.names.values():
            for n in names:
                for sense in senses.synsets(n.phrase, LEXFILES.values()):
                    self._by_sense.setdefault(sense, set()).add(n.phrase)
        self.kinds_of = lru_cache(maxsize=1024)(self._kinds_of)
        self.scores = lru_cache(maxsize=1024)(self._scores)

    def _singular(self, words: list[str]) -> tuple[str, ...]:
        return (*words[:-1], self.singular(words[-1])) if words else ()

    def singular(self, word: str) -> str:
        """The lexicon's singular, or WordNet's noun without the plural ending ("crisps", whose
        only reading in the lexicon is the verb)."""
        one = self.lexicon.singular(word)
        if one == word and word.endswith("s") and word not in self.senses:
            for cut in (word[:-1], word[:-2]):
                if cut in self.senses:
                    return cut
        return one

    def _number_the_first(self) -> None:
        """ "Bar" beside "Bar2": the unnumbered one is number 1 too."""
        numbered = {n.words for names in self.names.values() for n in names if n.label}
        for thing, names in self.names.items():
            first = [
                Name(thing, n.words, "1") for n in names if not n.label and n.words in numbered
            ]
            names.extend(first)

    def _servable(self, lemma: str, text: str) -> str:
        """The singular of a noun, or the word as given or said when only that is a thing one
        serves or handles: "a cola", "two colas" are no plural of "colon"."""
        one = self.singular(lemma)
        words = [w.lower() for w in text.split()]
        said = next((w for w in words if w == lemma or self.singular(w) == one), lemma)
        for word in (one, lemma, said):
            if self.senses.synsets(word, LEXFILES.values()):
                return word
        return one

    def spoken(self, thing: str) -> str:
        """How the robot says a thing, in the spec's words: "window table 5", "chairs"."""
        words, label = split_name(thing)
        return " ".join([*words, label] if label else words)

    def spoken_names(self, thing: str) -> tuple[str, ...]:
        """Every name of a thing, as nouns the generic grounding can match ("table 2" too)."""
        out = []
        for n in self.names[thing]:
            out.append(n.phrase)
            if n.label:
                out.append(f"{n.phrase} {n.label}")
        return tuple(dict.fromkeys(out))

    # --- matching -------------------------------------------------------------------------
    def describe(self, frame: ObjectFrame) -> Described:
        noun_words = frame.noun.split()
        noun_words[-1] = self._servable(noun_words[-1], frame.text)
        near = [
            w
            for r in frame.relations
            if r.preposition in NEAR_PREPOSITIONS and isinstance(r.object, ObjectFrame)
            for w in r.object.noun.split()
        ]
        modifiers = tuple(w for w in (*frame.adjectives, *noun_words[:-1]) if w != "'s")
        label = getattr(frame, "label", None)
        card = frame.cardinality
        plural = card.kind == "all" or (card.n or 1) > 1
        return Described(
            " ".join(noun_words), noun_words[-1], modifiers, label, tuple(near), plural
        )

    def match(
        self, frame: ObjectFrame, accepts: Callable[[str], bool] = lambda _: True
    ) -> tuple[str, ...]:
        """The things a description names best (ties kept, in the spec's order)."""
        scored = {t: s for t, s in self.scores(self.describe(frame)) if accepts(t)}
        if not scored:
            return ()
        best = min(scored.values())
        return tuple(t for t, s in scored.items() if s == best)

    def _scores(self, described: Described) -> tuple[tuple[str, tuple[int, int, int, int]], ...]:
        """Each thing a description fits, with its best score (see ``_score``). Words that are a
        thing's own name name it, never another thing through WordNet ("wipe the counter": the
        bar counter, which is no furniture, not a table)."""
        scored: dict[str, tuple[int, int, int, int]] = {}
        for thing, names in self.names.items():
            for name in names:
                score = self._score(described, name)
                if score is not None and (thing not in scored or score < scored[thing]):
                    scored[thing] = score
        if any(s[0] == 0 for s in scored.values()):
            scored = {t: s for t, s in scored.items() if s[0] == 0}
        return tuple(scored.items())

    def _score(self, d: Described, name: Name) -> tuple[int, int, int, int] | None:
        """(WordNet steps, name words left unsaid, "by the ..." words the name lacks, whether
        the name's number differs from the description's: "the mugs" are Mugs, "a mug" is a
        Mug), or None when the name does not fit the description."""
        if d.label is not None and name.label != d.label:
            return None
        words = set(name.words)
        if d.noun == name.phrase:
            steps, said = 0, set(name.words)
        elif d.head == name.head:
            steps, said = 0, {name.head}
        else:
            found = self.kinds_of(d.noun).get(name.phrase)
            if found is None and d.noun != d.head:
                found = self.kinds_of(d.head).get(name.phrase)
            if found is None or found > self._depth(name.thing):
                return None
            steps, said = 1 + found, set(name.words)  # a word of its own beats a WordNet sense
        for modifier in d.modifiers:
            if modifier in words:
                said.add(modifier)
            elif modifier in self.vocabulary:
                return None  # a word that names something else: "the quiet table" is not Table1
        said |= words & set(d.nearby)  # "the table by the window": a window table, if there is one
        unsaid = len(words - said) + (1 if name.label and d.label is None else 0)
        own_plural = self.names[name.thing][0].plural
        return steps, unsaid, len(set(d.nearby) - words), int(own_plural != d.plural)

    def _depth(self, thing: str) -> int:
        """How many WordNet steps down a kind of the thing may be and still name it."""
        if thing in self.made_to_order:
            return WORDNET_DEPTH
        return STOCKED_DEPTH if self.items is None or thing in self.items else 0

    def _kinds_of(self, spoken: str) -> dict[str, int]:
        """The name phrases a spoken noun shares a sense with (0) or is a kind of (steps up)."""
        found: dict[str, int] = {}
        for sense in self.senses.synsets(spoken, LEXFILES.values()):
            for ancestor, steps in self.senses.ancestors(sense, WORDNET_DEPTH).items():
                for phrase in self._by_sense.get(ancestor, ()):
                    if phrase not in found or steps < found[phrase]:
                        found[phrase] = steps
        return found

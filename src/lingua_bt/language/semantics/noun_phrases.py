"""Semantics of noun phrases: the grammar rules ``obj``, ``np``, ``core``, ``det``, ``head``...

Mixed into ``Semantics`` like ``ConditionRules``. A noun phrase becomes an ``NP`` draft with its
span, head lemma (compound nouns joined), adjectives, determiner and cardinality, possessor, and
its prepositional phrases and relative clauses still unattached (``interpretation/builder.py``
and ``interpretation/attachment.py`` decide where each PP belongs). Several noun phrases joined
by "and"/"or" become an ``NPList``. A pronoun-like noun ("this", "all", "both") standing alone is
an object whose determiner says how many are meant.
"""

from __future__ import annotations

from itertools import pairwise
from typing import Any

from lark import Token

from lingua_bt.language.lexicon.wordnet import Lexicon
from lingua_bt.language.semantics.drafts import NP, PP, NPList, Pred
from lingua_bt.language.semantics.rules import Rules, end_of, start_of


class NounPhraseRules(Rules):
    """Transformer methods for noun phrases."""

    # ---- noun phrases --------------------------------------------------------------------------

    def obj(self, c: list[Any]) -> NP | NPList:
        items = [x for x in c if isinstance(x, NP)]
        if len(items) == 1:
            return items[0]
        conns = [x for x in c if isinstance(x, str)]
        connective = "or" if "or" in conns else "and"
        for a, b in reversed(list(pairwise(items))):
            self._share_head(a, b)
        start, end = items[0].start, items[-1].end
        return NPList(items, connective, start, end, self.text(start, end))

    def _share_head(self, a: NP, b: NP) -> None:
        """Coordinated modifiers share a head: "red and blue blocks" are red and blue blocks.

        ``a`` is a bare word right before the connective, ``b`` a phrase with a modifier before its
        head. ``a`` is a modifier of the same kind as ``b``'s when it is mostly an adjective ("red"
        before "blue blocks"), or can be an adjective at all before a noun modifier ("vanilla"
        before "chocolate syrup"). A plain noun stays a thing of its own: "salt and black pepper",
        "coffee and chocolate syrup", "bread and peanut butter" (one compound noun: no modifier).
        """
        if (
            a.kind != "object"
            or b.kind != "object"
            or len(a.nouns) != 1
            or a.adjectives
            or a.pps
            or a.rels
            or a.possessor is not None
            or a.plural
            or b.det is not None  # "stereo or other music source": b is a whole noun phrase
            or b.start - a.end > 2
        ):
            return
        lexicon = self.lexicon
        word = self.words[a.start + (1 if a.det else 0)]
        head = b.lemma.split()  # a compound noun ("chocolate syrup") has its modifier inside
        modifier = b.adjectives[0] if b.adjectives else head[0] if len(head) > 1 else None
        if modifier is None or not _can_modify(
            word, lexicon, mostly=_adjectival(modifier, lexicon)
        ):
            return
        if b.adjectives:
            a.adjectives = [word]
            a.nouns, a.lemma = list(b.nouns), b.lemma
        else:
            a.lemma = " ".join([a.lemma, *head[1:]])
            a.nouns = [a.lemma]
        a.plural = b.plural
        if a.det is None:
            a.card = b.card

    def npconj(self, c: list[Token]) -> str:
        return "or" if any(t.type == "NPOR" for t in c) else "and"

    def np(self, c: list[Any]) -> NP:
        np: NP = c[0]
        np.core_end = np.end
        for x in c[1:]:
            if isinstance(x, PP):
                np.pps.append(x)
                np.end = max(np.end, x.end)
            elif isinstance(x, tuple):  # relative clause
                negated, pred = x
                np.rels.append((negated, pred))
                np.end = max(np.end, pred.end)
        np.text = self.text(np.start, np.end)
        return np

    def core(self, c: list[Any]) -> NP:
        det = c[0] if isinstance(c[0], dict) else None
        mods = [x for x in c if isinstance(x, Token)]
        head: NP = c[-1]
        while mods and self._gerund_noun(mods[-1], head):
            # "serving area", "cutting board": a gerund right before the head is a noun
            # modifier (a compound), not a participle describing the thing
            g = mods.pop()
            head.nouns.insert(0, self.words[start_of(g)])
            head.lemma = f"{self.words[start_of(g)]} {head.lemma}"
            head.start = start_of(g)
        if head.kind == "pn" and not det and not mods:
            return self._pron_noun(head)
        if head.kind == "pn":
            head.kind = "object"
        if det:
            head.det, head.card, head.number = det["det"], det["card"], det["number"]
        negated = [t for t in mods if t.type == "ADJ" and self._negative_prefix(t)]
        head.rels += [(True, Pred("adjective", self._adjective(t))) for t in negated]
        described = det["adjectives"] if det else []  # "the other one"
        head.adjectives = (
            described + [self._adjective(t) for t in mods if t not in negated] + head.adjectives
        )
        head.start = min(
            [
                head.start,
                *(start_of(t) for t in mods),
                *(start_of(t) - 1 for t in negated),
                det["start"] if det else head.start,
            ]
        )
        head.text = self.text(head.start, head.end)
        return head

    def _negative_prefix(self, tok: Token) -> bool:
        """Is the adjective right after a negative prefix the tagger left out ("non red")?"""
        pos = start_of(tok)
        return pos > 0 and self.words[pos - 1] in self.closed.words.negative_prefixes

    def _gerund_noun(self, tok: Token, head: NP) -> bool:
        lattice = self.lattice
        pos = start_of(tok)
        return (
            tok.type == "VING"
            and head.kind == "object"
            and end_of(tok) == head.start
            and pos < len(lattice)
            and any(
                a.term == "NOUN" and a.form == "NN" and a.length == 1 and not a.unknown
                for a in lattice[pos]
            )
        )

    def _adjective(self, tok: Token) -> str:
        if tok.type == "ADJ":
            return str(self.alt(tok).value)
        return self.words[start_of(tok)]

    def genitive(self, c: list[Any]) -> NP:
        owner: NP = c[0]
        head: NP = c[-1]
        head.adjectives = [self._adjective(t) for t in c[2:-1] if isinstance(t, Token)]
        head.possessor = owner
        head.start = owner.start
        head.det = owner.det if owner.det in ("the", "a", "an", "this", "that") else head.det
        head.text = self.text(head.start, head.end)
        return head

    def possessive(self, c: list[Any]) -> NP:
        tok: Token = c[0]
        head: NP = c[-1]
        head.adjectives = [self._adjective(t) for t in c[1:-1] if isinstance(t, Token)]
        kind = self.alt(tok).info
        word = tok.value
        if kind == "agent":
            head.possessor = NP("you", start_of(tok), end_of(tok), word="you")
        elif kind == "speaker":
            head.possessor = NP("me", start_of(tok), end_of(tok), word="me")
        else:
            head.possessor = NP("pronoun", start_of(tok), end_of(tok), word=word)
        head.det = word
        head.start = start_of(tok)
        head.text = self.text(head.start, head.end)
        return head

    def pronoun(self, c: list[Token]) -> NP:
        t = c[0]
        return NP("pronoun", start_of(t), end_of(t), word=t.value, text=self.words[start_of(t)])

    def you(self, c: list[Token]) -> NP:
        return NP("you", start_of(c[0]), end_of(c[0]), word="you", text="you")

    def me(self, c: list[Token]) -> NP:
        return NP("me", start_of(c[0]), end_of(c[0]), word="me", text=self.words[start_of(c[0])])

    def _pron_noun(self, head: NP) -> NP:
        word = head.lemma
        if word in ("that", "it"):
            return NP("pronoun", head.start, head.end, word=word, text=word)
        det = head.det
        np = NP(
            "object",
            head.start,
            head.end,
            nouns=[word],
            lemma=word,
            text=word,
            det=word
            if word in ("this", "these", "those", "all", "both", "some", "any", "none")
            else None,
        )
        np.card = self._pronoun_cardinality(det)
        np.det = np.det if np.det is not None else None
        return np

    def _pronoun_cardinality(self, det: str | None) -> tuple[str, int | None] | None:
        """How many a pronoun noun means ("both": two), from its determiner; "one" is one."""
        if det == "one":
            return ("exact", 1)
        return self.closed.words.determiners.get(str(det))

    def det(self, c: list[Token]) -> dict[str, Any]:
        dets = [t for t in c if t.type in ("DET", "PN")]
        nums = [t for t in c if t.type == "NUM"]
        # "the other chair", "all other items": the determiner phrase is the frame's determiner;
        # an article after another determiner adds nothing ("all the cups" is "all")
        said = [str(t.value) for t in dets[:1]] + [
            str(t.value) for t in dets[1:] if t.value not in self.closed.words.articles
        ]
        det = " ".join(said) if said else None
        number = _int(self.alt(nums[0]).info) if nums else None
        card = tuple(self.alt(dets[0]).info) if dets and self.alt(dets[0]).info else None
        if number is not None and (not said or said[0] in ("the", "these", "those", "all")):
            card = ("count" if det is None else "exact", number)
        # a second determiner that describes ("the other one") is kept as an adjective
        describing = self.closed.words.adjective_determiners
        adjectives = [str(t.value) for t in dets[1:] if t.value in describing]
        return {
            "det": det,
            "card": card,
            "number": number,
            "start": start_of(c[0]),
            "adjectives": adjectives,
        }

    def head(self, c: list[Token]) -> NP:
        nouns = [t for t in c if t.type == "NOUN"]
        plural = any(t.type == "PLURAL_S" for t in c) or self.alt(nouns[-1]).form == "NNS"
        surface = [
            self.words[start_of(t)] if self.alt(t).length == 1 else self.alt(t).value
            for t in nouns[:-1]
        ]
        lemma = " ".join([*surface, str(self.alt(nouns[-1]).value)])
        start, end = start_of(nouns[0]), max(end_of(t) for t in c)
        unknown = any(self.alt(t).unknown for t in nouns)
        numbers = [_int(self.alt(t).info) for t in c if t.type == "NUM"]  # "table 4"
        return NP(
            "object",
            start,
            end,
            nouns=[str(self.alt(t).value) for t in nouns],
            lemma=lemma,
            plural=plural,
            text=self.text(start, end),
            unknown=unknown,
            label=str(numbers[0]) if numbers and numbers[0] is not None else None,
        )

    def head_pn(self, c: list[Token]) -> NP:
        t = c[0]
        return NP(
            "pn",
            start_of(t),
            end_of(t),
            nouns=[t.value],
            lemma=t.value,
            text=t.value,
            plural=t.value.endswith("s"),
            det=self.alt(t).info,
        )

    def rel_be(self, c: list[Any]) -> tuple[bool, Pred]:
        pred: Pred = c[-1]
        return (self._negated(c), pred)

    def rel_verb(self, c: list[Any]) -> tuple[bool, Pred]:
        return (False, Pred("verb", self.alt(c[1]).value, args=c[2], end=c[2].end or end_of(c[1])))

    def rel_part(self, c: list[Any]) -> tuple[bool, Pred]:
        """'the bowl filled with chips': a reduced passive relative describes the noun.

        Kept as a relation named by the participle and its preposition ("filled_with",
        "related_to"); the notation writes only the noun. Only one noun phrase follows, so a
        list after it ("and bag of chips") stays a list of the verb's objects."""
        obj: NP = c[2]
        name = f"{self.words[start_of(c[0])]}_{self.alt(c[1]).value}"
        return (False, Pred("preposition", name, obj=obj, end=obj.end))

    def rel_ing(self, c: list[Any]) -> tuple[bool, Pred]:
        """'the couch facing the tv': a present participle after a noun describes it, as the
        relative clause 'that faces the tv' would."""
        return (False, Pred("verb", self.alt(c[0]).value, args=c[1], end=c[1].end or end_of(c[0])))

    def rel_do_not(self, c: list[Any]) -> tuple[bool, Pred]:
        return (True, Pred("verb", self.alt(c[3]).value, args=c[4], end=c[4].end or end_of(c[3])))


def _int(value: Any) -> int | None:
    try:
        n = int(float(value))
    except (TypeError, ValueError):
        return None
    return n if n >= 0 else None


def _weights(word: str, lexicon: Lexicon) -> dict[str, float]:
    """The strongest reading's weight per part of speech."""
    out: dict[str, float] = {}
    for r in lexicon.readings(word):
        out[r.pos] = max(out.get(r.pos, 0.0), r.weight)
    return out


def _adjectival(word: str, lexicon: Lexicon) -> bool:
    """Whether ``word`` is mostly an adjective ("red"), not a noun ("chocolate", "salt")."""
    w = _weights(word, lexicon)
    return "adj" in w and w["adj"] >= w.get("noun", 0.0)


def _can_modify(word: str, lexicon: Lexicon, mostly: bool) -> bool:
    """Whether a bare ``word`` can be a modifier like one that is ``mostly`` an adjective or not."""
    return _adjectival(word, lexicon) if mostly else "adj" in _weights(word, lexicon)

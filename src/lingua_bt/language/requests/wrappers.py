"""Unwrapping one sentence of a request: the instruction inside the politeness.

Each rule is a class of phrasing from ``data/requests.yaml``, applied to the tokens of one
sentence before it is parsed; what it leaves is an instruction the grammar reads:

==========================================  ==================================================
said                                        read as
==========================================  ==================================================
"Hi, could you please bring me X?"          "bring me X"            (opener, request prefix)
"I'd be grateful if you could wipe it"      "wipe it"
"Would you mind closing the curtain?"       "close the curtain"     (gerund prefix)
"I'd like a coffee at table 4"              "bring me a coffee at table 4"   (a wish)
"I'd like the curtains closed"              "make sure the curtains is closed" (a wished state)
"I'd like it delivered to table 2"          "deliver it to table 2"  (a wished participle)
"Keep the curtains closed"                  "make sure the curtains is closed" (a state kept)
"Avoid going near the bar"                  "do not go near the bar"  (avoid + -ing)
"Try not to hang around the bar"            "do not hang around the bar"
"Either A or B", "A, or perhaps B"          "A or B"
"I'm sitting at table 3"                    "I am at table 3"
"..., thanks", "..., if you can"            (closers dropped)
==========================================  ==================================================

The clause rules (request prefixes, negations, "avoid") apply at the start of the sentence and
after each clause break ("..., but try not to ..."); openers and wishes only at its start. Nothing
here knows a world: "bring me" is what a wish for a thing means to any robot.
"""

from __future__ import annotations

from collections.abc import Sequence
from dataclasses import dataclass, field

from lingua_bt.language.config import LanguageConfig
from lingua_bt.language.lexicon.closed_class import ClosedClass
from lingua_bt.language.lexicon.wordnet import Lexicon
from lingua_bt.language.requests.phrases import Phrases, made, words_of
from lingua_bt.language.syntax.tokens import Token


@dataclass
class Unwrapped:
    """One sentence after unwrapping, and what was found around the instruction."""

    tokens: list[Token]
    courtesy: str | None = None  # "thanks" / "greeting" when the sentence is only that
    request: bool = False  # a request form was used: a "?" at its end asks for nothing
    wish: bool = False  # a marker that a bare noun phrase is wanted ("A coffee, please")
    changed: bool = False


@dataclass
class Unwrapper:
    """The rules of the module docstring, over one configuration and lexicon."""

    lexicon: Lexicon
    closed: ClosedClass
    config: LanguageConfig
    _lists: dict[str, Phrases] = field(default_factory=dict)

    def __post_init__(self) -> None:
        r = self.config.requests
        for name in (
            "courtesies", "openers", "closers", "request_prefixes", "gerund_prefixes",
            "wish_prefixes", "negating_prefixes", "avoid_gerund", "hedges_after_or",
            "wish_markers", "intensifiers",
        ):  # fmt: skip
            self._lists[name] = Phrases.of(getattr(r, name))
        self.thanks = {w for p in r.courtesies if "thank" in p for w in words_of(p)}
        self.wish_request = words_of(r.wish_request)
        self.state_request = words_of(r.state_request)
        self.negation = words_of(r.negation)
        self.ends, self.breaks, self.leads = r.sentence_ends, r.clause_breaks, r.leads

    # --- the sentence ------------------------------------------------------------------------
    def unwrap(self, tokens: list[Token]) -> Unwrapped:
        words = [t.text for t in tokens]
        content = [w for w in words if w not in self.ends and w != ","]
        if content and self._lists["courtesies"].covers(content):
            kind = "thanks" if self.thanks & set(content) else "greeting"
            return Unwrapped([], courtesy=kind, changed=True)
        out = Unwrapped(list(tokens))
        out.wish = any(self._lists["wish_markers"].at(words, i) for i in range(len(words)))
        self._strip_openers(out)
        self._strip_closers(out)
        self._wish(out)
        self._clauses(out)
        self._choices(out)
        self._degrees(out)
        if out.request and out.tokens and out.tokens[-1].text == "?":
            out.tokens.pop()
        if not [t for t in out.tokens if t.text not in self.ends and t.text != ","]:
            return Unwrapped([], courtesy="greeting", changed=True)
        return out

    def _strip_openers(self, out: Unwrapped) -> None:
        openers = self._lists["openers"]
        while True:
            words = [t.text for t in out.tokens]
            start = self._lead(words)
            n = openers.at(words, start)
            if n == 0 or start + n >= len(words):
                return
            del out.tokens[start : start + n]
            if out.tokens[start : start + 1] and out.tokens[start].text == ",":
                del out.tokens[start]
            out.changed = True

    def _strip_closers(self, out: Unwrapped) -> None:
        closers = self._lists["closers"]
        while True:
            words = [t.text for t in out.tokens]
            end = len(words)
            while end and words[end - 1] in self.ends:
                end -= 1
            n = closers.ending_at(words, end)
            if n == 0 or end - n <= 0:
                return
            start = end - n
            if start and words[start - 1] == ",":
                start -= 1
            del out.tokens[start:end]
            out.changed = True

    def _lead(self, words: list[str]) -> int:
        """Where a sentence starts after its leading connectives ("And, ...")."""
        i = 0
        while i < len(words) and words[i] in self.leads:
            i += 1
        return i

    def _clause_end(self, words: list[str], i: int) -> int:
        while i < len(words) and words[i] not in self.breaks and words[i] not in self.ends:
            i += 1
        return i

    # --- clause starts -------------------------------------------------------------------------
    def _clauses(self, out: Unwrapped) -> None:
        i = 0
        while i < len(out.tokens):
            words = [t.text for t in out.tokens]
            at_start = i == 0 or words[i - 1] in self.breaks
            if at_start and self._clause_rule(out, i):
                out.changed = True
                continue  # look again at the same place: "please try not to ..."
            i += 1

    def _clause_rule(self, out: Unwrapped, i: int) -> bool:
        """Apply the first clause rule that matches at ``i``; True if it changed the tokens."""
        words = [t.text for t in out.tokens]
        lists = self._lists
        lengths = {
            name: lists[name].at(words, i)
            for name in ("request_prefixes", "gerund_prefixes", "negating_prefixes", "avoid_gerund")
        }
        name, n = max(lengths.items(), key=lambda kv: kv[1])
        if n == 0 or i + n >= len(words):
            return self._state_kept(out, i) or self._location(out, i)
        anchor = out.tokens[i]
        rest = out.tokens[i + n :]
        if name == "request_prefixes":
            out.tokens[i:] = rest
            out.request = True
            return True
        if name in ("gerund_prefixes", "avoid_gerund"):
            base = self._base_of_gerund(rest[0].text)
            if base is None:
                return False  # "avoid the bar": a verb of its own
            verb = made(base, rest[0])
            negation = [made(w, anchor) for w in self.negation] if name == "avoid_gerund" else []
            out.tokens[i:] = [*negation, verb, *rest[1:]]
            out.request = True
            return True
        out.tokens[i:] = [*(made(w, anchor) for w in self.negation), *rest]  # negating
        return True

    def _base_of_gerund(self, word: str) -> str | None:
        for reading in self.lexicon.readings(word):
            if reading.pos == "verb" and reading.form == "VBG":
                return reading.lemma
        return None

    def _state_kept(self, out: Unwrapped, i: int) -> bool:
        """ "keep the curtains closed" -> "make sure the curtains is closed"."""
        words = [t.text for t in out.tokens]
        if words[i] not in self.config.requests.state_verbs:
            return False
        end = self._clause_end(words, i + 1)
        if end - (i + 1) < 2 or not self._is_state(words[end - 1]):
            return False
        if not self._np_start(words[i + 1]) or not self._np_end(words[end - 2]):
            return False
        out.tokens[i:end] = self._ensure(out.tokens[i + 1 : end - 1], out.tokens[end - 1])
        return True

    def _location(self, out: Unwrapped, i: int) -> bool:
        """ "I'm sitting at table 3" -> "I am at table 3"."""
        words = [t.text for t in out.tokens]
        if words[i : i + 2] not in (["i", "am"], ["we", "are"]) or len(words) < i + 4:
            return False
        if words[i + 2] not in self.config.requests.location_verbs:
            return False
        if words[i + 3] not in self.config.words.prepositions:
            return False
        del out.tokens[i + 2]
        return True

    # --- wishes -----------------------------------------------------------------------------
    def _wish(self, out: Unwrapped) -> None:
        words = [t.text for t in out.tokens]
        start = self._lead(words)
        n = self._lists["wish_prefixes"].at(words, start)
        longer = max(
            self._lists[name].at(words, start)
            for name in ("request_prefixes", "gerund_prefixes", "negating_prefixes")
        )
        if n == 0 or longer >= n or start + n >= len(words):
            return
        anchor = out.tokens[start]
        rest = out.tokens[start + n :]
        if rest[0].text == "to" and len(rest) > 2:  # "I'd like to order a coffee"
            rest = rest[2:]
        end = len(rest)
        while end and rest[end - 1].text in self.ends:
            end -= 1
        body, marks = rest[:end], rest[end:]
        out.tokens[start:] = [*self._wanted(body, anchor), *marks]
        out.request = out.changed = True

    def _wanted(self, body: list[Token], anchor: Token) -> list[Token]:
        """What a wish asks: each conjunct a state, a participle's action, or a thing."""
        parts = _split_and(body)
        states = [self._as_state(p) for p in parts]
        if len(parts) > 1 and not any(states):
            states = [None]
            parts = [body]
        out: list[Token] = []
        for k, (part, state) in enumerate(zip(parts, states, strict=True)):
            if k:
                out.append(made("and", part[0]))
            if state is not None:
                out.extend(state)
                continue
            action = self._as_participle(part)
            out.extend(
                action
                if action is not None
                else [*(made(w, anchor) for w in self.wish_request), *part]
            )
        return out

    def _as_state(self, part: list[Token]) -> list[Token] | None:
        words = [t.text for t in part]
        if len(words) < 2 or not self._is_state(words[-1]) or not self._np_start(words[0]):
            return None
        if not self._np_end(words[-2]):  # "an orange": the word is the thing, no state of it
            return None
        return self._ensure(part[:-1], part[-1])

    def _np_end(self, word: str) -> bool:
        """Whether a noun phrase can end with this word (a noun or a pronoun, not "a")."""
        w = self.config.words
        if word in w.pronouns or word in w.pronoun_nouns:
            return True
        if word in w.determiners or word in w.possessives:
            return False
        return any(r.pos == "noun" for r in self.lexicon.readings(word))

    def _as_participle(self, part: list[Token]) -> list[Token] | None:
        """ "the lunch box delivered to the merch zone" -> "deliver the lunch box to ..."."""
        for k in range(1, len(part)):
            word = part[k].text
            readings = self.lexicon.readings(word)
            if any(r.pos == "verb" and r.form == "VBN" for r in readings) and not any(
                r.pos == "noun" for r in readings
            ):
                lemma = next(r.lemma for r in readings if r.pos == "verb" and r.form == "VBN")
                if k + 1 < len(part) and part[k + 1].text in self.config.words.prepositions:
                    return [made(lemma, part[k]), *part[:k], *part[k + 1 :]]
        return None

    def _ensure(self, subject: Sequence[Token], state: Token) -> list[Token]:
        return [
            *(made(w, subject[0]) for w in self.state_request),
            *subject,
            made("is", state),
            state,
        ]

    def _is_state(self, word: str) -> bool:
        if word[:1].isdigit() or word in self.config.words.numbers:
            return False  # "table 9": a number names, it is no state
        if word in self.config.words.adjective_particles or word in ("open", "closed", "ready"):
            return True
        return any(r.pos == "adj" or r.form in ("VBN", "VBG") for r in self.lexicon.readings(word))

    def _np_start(self, word: str) -> bool:
        w = self.config.words
        if word in w.determiners or word in w.possessives or word in w.pronouns:
            return True
        return any(r.pos == "noun" for r in self.lexicon.readings(word))

    def _degrees(self, out: Unwrapped) -> None:
        """ "it's so hot in here" -> "it is hot in here": after a copula, before a state."""
        intensifiers = self._lists["intensifiers"]
        k = 1
        while k < len(out.tokens):
            words = [t.text for t in out.tokens]
            n = intensifiers.at(words, k) if words[k - 1] in self.config.requests.copulas else 0
            if n and k + n < len(words) and self._is_state(words[k + n]):
                del out.tokens[k : k + n]
                out.changed = True
            k += 1
        self._ambient(out)

    def _ambient(self, out: Unwrapped) -> None:
        """ "it is freezing in here" -> "it is freezing": the weather's "it" and a state."""
        words = [t.text for t in out.tokens]
        r = self.config.requests
        for k in range(len(words) - 2):
            at_start = k == 0 or words[k - 1] in self.breaks
            if not at_start or words[k] not in r.ambient_subjects or words[k + 1] not in r.copulas:
                continue
            if not self._is_state(words[k + 2]) or words[k + 2] in self.config.words.prepositions:
                continue  # "it is on the table" says where it is
            end = self._clause_end(words, k + 3)
            if end > k + 3:
                del out.tokens[k + 3 : end]
                out.changed = True
            return

    # --- choices ------------------------------------------------------------------------------
    def _choices(self, out: Unwrapped) -> None:
        words = [t.text for t in out.tokens]
        openers = set(self.config.requests.choice_openers)
        for k in range(len(words) - 1, -1, -1):
            if words[k] in openers and "or" in words[k + 1 :]:
                del out.tokens[k]
                out.changed = True
        hedges = self._lists["hedges_after_or"]
        k = 0
        while k < len(out.tokens):
            if out.tokens[k].text == "or":
                n = hedges.at([t.text for t in out.tokens], k + 1)
                if n:
                    del out.tokens[k + 1 : k + 1 + n]
                    if k + 1 < len(out.tokens) and out.tokens[k + 1].text == ",":
                        del out.tokens[k + 1]
                    out.changed = True
            k += 1


def _split_and(body: list[Token]) -> list[list[Token]]:
    parts: list[list[Token]] = [[]]
    for t in body:
        if t.text == "and" and parts[-1]:
            parts.append([])
        elif t.text != "," or not parts[-1]:
            parts[-1].append(t)
    return [p for p in parts if p]

"""What the rules of ``wrappers`` and ``wishes`` share: the phrase lists, the sentence's
tokens, and small tests of a word ("can it end a noun phrase?", "is it a state?")."""

from __future__ import annotations

import dataclasses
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

    @property
    def words(self) -> list[str]:
        return [t.text for t in self.tokens]


@dataclass
class Rules:
    """The lists and word tests of one configuration and lexicon."""

    lexicon: Lexicon
    closed: ClosedClass
    config: LanguageConfig
    lists: dict[str, Phrases] = field(default_factory=dict)

    def __post_init__(self) -> None:
        r = self.config.requests
        for f in dataclasses.fields(r):  # every list of phrases, matched longest first
            name, value = f.name, getattr(r, f.name)
            if isinstance(value, tuple) and all(isinstance(v, str) for v in value):
                self.lists[name] = Phrases.of(value)
        self.thanks = {w for p in r.courtesies if "thank" in p for w in words_of(p)}
        self.wish_request = words_of(r.wish_request)
        self.state_request = words_of(r.state_request)
        self.negation = words_of(r.negation)
        self.ends, self.breaks, self.leads = r.sentence_ends, r.clause_breaks, r.leads

    def lead(self, words: list[str]) -> int:
        """Where a sentence starts after its leading connectives ("And, ...")."""
        i = 0
        while i < len(words) and words[i] in self.leads:
            i += 1
        return i

    def clause_end(self, words: list[str], i: int) -> int:
        while i < len(words) and words[i] not in self.breaks and words[i] not in self.ends:
            i += 1
        return i

    def precaution_at(self, words: list[str], i: int) -> int:
        """The length of a precaution's connective at ``i`` ("in case")."""
        return self.lists["precautions"].at(words, i)

    def base_of_gerund(self, word: str) -> str | None:
        for reading in self.lexicon.readings(word):
            if reading.pos == "verb" and reading.form == "VBG":
                return reading.lemma
        return None

    def is_state(self, word: str) -> bool:
        if word[:1].isdigit() or word in self.config.words.numbers:
            return False  # "table 9": a number names, it is no state
        if word in self.config.words.adjective_particles or word in ("open", "closed", "ready"):
            return True
        return any(r.pos == "adj" or r.form in ("VBN", "VBG") for r in self.lexicon.readings(word))

    def np_start(self, word: str) -> bool:
        w = self.config.words
        if word in w.determiners or word in w.possessives or word in w.pronouns:
            return True
        return any(r.pos == "noun" for r in self.lexicon.readings(word))

    def np_end(self, word: str) -> bool:
        """Whether a noun phrase can end with this word (a noun or a pronoun, not "a")."""
        w = self.config.words
        if word in w.pronouns or word in w.pronoun_nouns:
            return True
        if word in w.determiners or word in w.possessives:
            return False
        return any(r.pos == "noun" for r in self.lexicon.readings(word))

    def ensure(self, subject: Sequence[Token], state: Token) -> list[Token]:
        return [
            *(made(w, subject[0]) for w in self.state_request),
            *subject,
            made("is", state),
            state,
        ]

    def verb_start(self, word: str) -> bool:
        """Whether a clause starting with this word is an instruction (a base-form verb)."""
        return any(r.pos == "verb" and r.form == "VB" for r in self.lexicon.readings(word))

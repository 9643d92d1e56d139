"""What every semantic rule reads: the utterance's lattice and words, the lexicon, the closed class.

``Rules`` is the base of the Transformer (``transformer.Semantics``) and of the rule mixins for
noun phrases and conditions, so each mixin can use ``alt``, ``text`` and ``verb_task`` without
pretending to define them. Tokens carry their lattice position in ``start_pos``, their end in
``line`` and the index of the chosen alternative in ``column`` (see syntax/search.py);
``start_of``/``end_of`` read them.
"""

from __future__ import annotations

from typing import Any

from lark import Token

from lingua_bt.language.lexicon.closed_class import ClosedClass
from lingua_bt.language.lexicon.wordnet import Lexicon
from lingua_bt.language.semantics.drafts import TaskD
from lingua_bt.language.syntax.tagging import Alt


def start_of(tok: Token) -> int:
    """The lattice position of a token."""
    return int(tok.start_pos or 0)


def end_of(tok: Token) -> int:
    """The lattice position after a token (kept in ``line``)."""
    return int(tok.line or 0)


class Rules:
    """The utterance being read and the vocabulary it is read with."""

    def __init__(
        self, lattice: list[list[Alt]], words: list[str], lexicon: Lexicon, closed: ClosedClass
    ) -> None:
        super().__init__()
        self.lattice = lattice
        self.words = words
        self.lexicon = lexicon  # word readings for decisions the lattice leaves open
        self.closed = closed

    def alt(self, tok: Token) -> Alt:
        """The tagger's reading behind a token."""
        return self.lattice[start_of(tok)][tok.column]  # type: ignore[index]

    def text(self, start: int, end: int) -> str:
        return " ".join(self.words[start:end])

    def _negated(self, c: list[Any]) -> bool:
        return any(isinstance(t, Token) and t.type == "NOT" for t in c)

    def verb_task(self, verb_tok: Token, args: TaskD) -> TaskD:
        """The task of a verb token and its arguments, with its span and text."""
        args.verb = self.alt(verb_tok).value
        args.start = start_of(verb_tok)
        args.end = max(args.end, end_of(verb_tok))
        args.text = self.text(args.start, args.end)
        return args

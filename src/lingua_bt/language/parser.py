"""The language stage's public entry point: text -> ParseResult (a frame or a typed error).

Pipeline: tokens.tokenize (normalise, spans, length bound) -> requests (a turn of several
sentences cut into sentences, each unwrapped of its politeness; see ``language/requests``) ->
per sentence: tagging.tag (a lattice of categories
per
word from the closed-class data and the WordNet lexicon) -> search.LatticeParser (bounded best-first
search over the lattice with lark's LALR table; up to a few complete parses) -> semantics.Semantics
(lark Transformer: parse tree -> drafts) -> build.Builder (PP attachment, anaphora, ellipsis ->
frames).

Choosing among readings: each complete parse is built with its default attachments and scored as
``-tag cost + attachment score``; with a ParseContext.scorer, the scorer's opinion of the whole
frame is
added (weighted to dominate) and the attachments of each clause are improved one clause at a time
(coordinate ascent), so the scorer is called a bounded number of times.

``Parser.parse`` never raises: user problems become LinguaError results (UnknownWord, Unparseable,
InputTooLong); an unexpected exception becomes an Unparseable result carrying the exception in
``error.details["internal"]`` so tests can still see it.
"""

from __future__ import annotations

import contextlib
import time
from dataclasses import dataclass, replace
from functools import lru_cache
from typing import Any, Protocol

from lingua_bt import frames as F
from lingua_bt.errors import LinguaError, UnknownWord, Unparseable
from lingua_bt.language.config import LanguageConfig, default_config
from lingua_bt.language.interpretation.builder import Builder
from lingua_bt.language.interpretation.coverage import MODIFIER_FORMS, Coverage, Use, coverage
from lingua_bt.language.interpretation.questions import inverted
from lingua_bt.language.lexicon.closed_class import ClosedClass
from lingua_bt.language.lexicon.wordnet import Lexicon, default_lexicon
from lingua_bt.language.requests.reader import TurnReader
from lingua_bt.language.requests.wrappers import Unwrapper
from lingua_bt.language.semantics.drafts import NP, NPList
from lingua_bt.language.semantics.transformer import Semantics
from lingua_bt.language.syntax.prepare import prepare
from lingua_bt.language.syntax.search import LatticeParser, grammar
from lingua_bt.language.syntax.tagging import Alt, Tagger
from lingua_bt.language.syntax.tokens import Token, tokenize

_DIALOGUE = (F.Affirmative, F.Negative, F.Terminal, F.Cancel)


@dataclass(frozen=True)
class ParseResult:
    """The outcome of parsing one utterance: a frame, or an error for the person."""

    utterance: str
    frame: F.Frame | None
    error: LinguaError | None
    parse_ms: float

    @property
    def ok(self) -> bool:
        return self.frame is not None and self.error is None

    def to_dict(self) -> dict[str, Any]:
        return {
            "utterance": self.utterance,
            "ok": self.ok,
            "frame": self.frame.to_dict() if self.frame is not None else None,
            "parse_ms": round(self.parse_ms, 3),
            "error": self.error.to_dict() if self.error is not None else None,
        }


class AttachmentScorer(Protocol):
    """Scores a candidate reading of a whole utterance: higher is better.

    The dialogue layer supplies one that knows method signatures and what grounds in the current
    world; the parser knows neither."""

    def __call__(self, frame: F.Frame) -> float: ...


@dataclass
class ParseContext:
    topic: F.Frame | None = (
        None  # what "it"/"them" refer to when nothing earlier in the utterance does
    )
    scorer: AttachmentScorer | None = None
    # nouns of several words the world knows ("milk drink"): read as one noun where spelled out
    names: frozenset[str] = frozenset()


class Parser:
    """Parses English instructions into frames (see the module docstring)."""

    def __init__(
        self, lexicon: Lexicon | None = None, config: LanguageConfig | None = None
    ) -> None:
        self.lexicon = lexicon or default_lexicon()
        self.config = config or default_config()
        self.closed = ClosedClass.index(self.config.words)
        self._tagger = Tagger(self.lexicon, self.closed, self.config.costs)
        self._search = LatticeParser(grammar(), self.config.costs, self.config.limits)
        self._turns = TurnReader(Unwrapper(self.lexicon, self.closed, self.config))

    def parse(self, text: str, context: ParseContext | None = None) -> ParseResult:
        """Parse one utterance; never raises."""
        t0 = time.perf_counter()
        context = context or ParseContext()
        try:
            frame = self._turn(text if isinstance(text, str) else str(text), context)
            error: LinguaError | None = None
        except LinguaError as e:
            frame, error = None, e
        except Exception as e:
            frame = None
            error = Unparseable(
                "Sorry, something went wrong while I read that.", None, internal=repr(e)
            )
        return ParseResult(text, frame, error, (time.perf_counter() - t0) * 1000.0)

    def _turn(self, text: str, context: ParseContext) -> F.Frame:
        """A whole turn: its sentences unwrapped and parsed in order, the topic carried from one
        to the next (``language/requests``). One plain sentence is parsed as it stands."""
        tokens = prepare(tokenize(text), self.lexicon, self.closed)
        if not any(t.text[0].isalnum() for t in tokens):
            raise Unparseable("I did not hear any words.", None)

        def parse_one(sentence: str, topic: F.Frame | None) -> F.Frame:
            return self._parse(sentence, replace(context, topic=topic))

        return self._turns.read(text, tokens, context.topic, parse_one)

    def account(self, text: str, context: ParseContext | None = None) -> Coverage | None:
        """How each word is accounted for in the reading ``parse`` chooses: the frame part that
        holds it or why it needs none (``interpretation/coverage.py``); None when no reading
        was chosen (an error, a question to the robot)."""
        found: list[Coverage] = []
        with contextlib.suppress(LinguaError):  # refused: it says why, no reading was chosen
            self._parse(text, context or ParseContext(), accounts=found)
        return found[-1] if found else None

    def _declarative(self, text: str, context: ParseContext) -> F.Frame | None:
        """The un-inverted reading of a question: parsed as a statement, never inverted again
        (a candidate that starts with a copula too, "is is ...", would otherwise recurse)."""
        try:
            return self._parse(text, context, questions=False)
        except Exception:
            return None

    def _parse(
        self,
        text: str,
        context: ParseContext,
        questions: bool = True,
        accounts: list[Coverage] | None = None,
    ) -> F.Frame:
        tokens = prepare(tokenize(text), self.lexicon, self.closed)
        if not any(t.text[0].isalnum() for t in tokens):
            raise Unparseable("I did not hear any words.", None)
        words = [t.text for t in tokens]
        question = (
            inverted(
                words,
                lambda t: self._declarative(t, context),
                self.config.words,
                self.config.limits.question_words,
            )
            if questions
            else None
        )
        if question is not None:
            return question
        lattice = self._tagger.tag(tokens, context.names)
        outcome = self._search.search(lattice)
        if not outcome.parses:
            return self._fallback(text, tokens, lattice, outcome.furthest)
        costs = self.config.costs
        built: list[tuple[float, Any, F.Frame, Builder]] = []
        for parse in outcome.parses:
            draft = self._semantics(lattice, words).transform(parse.tree)
            builder = self._builder(
                words,
                context,
                _loose(parse.skipped, lattice, words, self.config.words.negative_prefixes),
            )
            frame = builder.build(draft)
            score = -parse.cost - costs.ellipsis_penalty * _ellipses(frame) - builder.penalty
            if isinstance(draft, (NP, NPList)):
                score -= costs.fragment_penalty
            built.append((score, parse, frame, builder))
        # dropped words only lower a score: without a scorer, a reading already below the best
        # one so far cannot win, and its coverage need not be worked out
        covered: dict[int, Coverage] = {}
        kept: list[tuple[int, tuple[float, Any, F.Frame, Builder]]] = []
        top: float | None = None
        for k in sorted(range(len(built)), key=lambda k: -built[k][0]):
            score, parse, frame, builder = built[k]
            if context.scorer is None and top is not None and score < top:
                break
            cov = coverage(
                frame, parse.tree, parse.skipped, lattice, words, self.lexicon, self.config.words
            )
            covered[id(parse.tree)] = cov
            score -= costs.dropped_word * len(cov.dropped)
            kept.append((k, (score, parse.tree, frame, builder)))
            top = score if top is None else max(top, score)
        readings = [r for _, r in sorted(kept, key=lambda x: x[0])]  # first of equals wins
        if context.scorer is not None:
            readings = _scored(readings, context.scorer, costs.scorer_weight)
        best = max(readings, key=lambda r: r[0])
        if accounts is not None:
            accounts.append(covered[id(best[1])])
        if isinstance(best[2], _DIALOGUE) and not (
            isinstance(best[2], F.Cancel) and best[2].task is not None
        ):
            return best[2]
        _check_dropped(covered[id(best[1])], tokens)
        _check_prohibitions(best[2])
        if isinstance(best[3].root, (NP, NPList)):
            _check_fragment(best[3].root, tokens)
        if context.scorer is not None:
            return self._improve(best, lattice, words, context)
        return best[2]

    def _improve(
        self,
        best: tuple[float, Any, F.Frame, Builder],
        lattice: list[list[Alt]],
        words: list[str],
        context: ParseContext,
    ) -> F.Frame:
        """Coordinate ascent over each clause's attachment candidates, judged by the scorer."""
        assert context.scorer is not None
        weight = self.config.costs.scorer_weight
        _, tree, frame, builder = best
        choices: dict[int, int] = {}
        current = context.scorer(frame) * weight + _default(builder, choices)
        calls = 0
        for clause, options in sorted(builder.options.items()):
            for k in range(1, len(options)):
                if calls >= self.config.limits.max_scorer_calls:
                    return frame
                trial = {**choices, clause: k}
                b = self._builder(words, context, builder.loose, trial)
                f = b.build(self._semantics(lattice, words).transform(tree))
                calls += 1
                s = context.scorer(f) * weight + _default(b, trial)
                if s > current:
                    current, frame, choices = s, f, trial
        return frame

    def _semantics(self, lattice: list[list[Alt]], words: list[str]) -> Semantics:
        return Semantics(lattice, words, self.lexicon, self.closed)

    def _builder(
        self,
        words: list[str],
        context: ParseContext,
        loose: dict[int, str],
        choices: dict[int, int] | None = None,
    ) -> Builder:
        return Builder(
            self.lexicon,
            self.closed,
            self.config,
            words,
            context.topic,
            choices=choices or {},
            loose=loose,
        )

    def _fallback(
        self, text: str, tokens: list[Token], lattice: list[list[Alt]], furthest: int
    ) -> F.Frame:
        """No parse: a question we cannot analyse, an unknown word, or a syntax error."""
        words = [t.text for t in tokens]
        if (words and words[-1] == "?") or words[0] in self.config.words.question_words:
            return F.Question("other", None, " ".join(words))
        for i, alts in enumerate(lattice):
            if i <= furthest + 1 and alts and all(a.unknown for a in alts):
                tok = tokens[i]
                raise UnknownWord(
                    f"Sorry, I don't know the word '{tok.text}'.",
                    (tok.start, tok.end),
                    word=tok.text,
                )
        pos = min(furthest, len(tokens) - 1)
        tok = tokens[pos]
        if furthest >= len(tokens):
            raise Unparseable(
                "Sorry, I could not understand how that sentence ends.",
                (tokens[-1].start, tokens[-1].end),
            )
        raise Unparseable(
            f"Sorry, I could not understand that from '{tok.text}' (character {tok.start + 1}) on.",
            (tok.start, tok.end),
        )


def _loose(
    skipped: tuple[tuple[int, int], ...],
    lattice: list[list[Alt]],
    words: list[str],
    prefixes: frozenset[str],
) -> dict[int, str]:
    """The skipped words that modify a task (``coverage.MODIFIER_FORMS``): an adverb the grammar
    has no place for ("fill it halfway with water"), a distance ("4 feet in front of"), a
    stranded preposition ("grab the sorbet inside"), by position; the builder gives each to the
    clause it stands in, as one of the task's adverbs. A negative prefix ("non red") is its
    adjective's, not the task's."""
    out: dict[int, str] = {}
    for pos, k in skipped:
        alt = lattice[pos][k]
        if alt.form in MODIFIER_FORMS and words[pos] not in prefixes:
            out[pos] = " ".join(words[pos : pos + alt.length])
    return out


def _scored(
    readings: list[tuple[float, Any, F.Frame, Builder]], scorer: AttachmentScorer, weight: float
) -> list[tuple[float, Any, F.Frame, Builder]]:
    """Add the world scorer's opinion to each reading.

    A dialogue word ("stop", "yes", "done") is not a task, so the scorer (which knows method
    signatures and groundings) has no opinion on it; a task reading of the same word ("stop" is
    also a known primitive) must not outscore it just because the scorer likes tasks. A dialogue
    reading therefore gets the best scorer term of the competing readings."""
    terms = [0.0 if isinstance(r[2], _DIALOGUE) else scorer(r[2]) for r in readings]
    top = max(terms)
    return [
        (r[0] + weight * (top if isinstance(r[2], _DIALOGUE) else t), *r[1:])
        for r, t in zip(readings, terms, strict=True)
    ]


def _default(builder: Builder, choices: dict[int, int]) -> float:
    return sum(
        opts[min(choices.get(k, 0), len(opts) - 1)].score for k, opts in builder.options.items()
    )


def _ellipses(frame: F.Frame) -> int:
    return sum(1 for f in F.walk(frame) if isinstance(f, F.Anaphora) and f.word == "")


def _check_dropped(cov: Coverage, tokens: list[Token]) -> None:
    """A reading that leaves words out would do something else than asked: refuse it, naming
    the words (docs/notation.md, "Every word counts")."""
    dropped = cov.dropped
    if not dropped:
        return
    phrases: list[list[Use]] = []
    for use in dropped:
        if phrases and phrases[-1][-1].end == use.start:
            phrases[-1].append(use)
        else:
            phrases.append([use])
    quoted = " and ".join(f"'{' '.join(u.word for u in p)}'" for p in phrases[:3])
    start, end = tokens[dropped[0].start].start, tokens[dropped[0].end - 1].end
    raise Unparseable(
        f"Sorry, I understood the rest, but not what {quoted} should change.",
        (start, end),
        dropped=[u.word for u in dropped],
    )


_UNPROHIBITABLE = (
    F.Repeat,
    F.Sequence,
    F.Selector,
    F.If,
    F.When,
    F.While,
    F.Until,
    F.ForDuration,
    F.Not,
)


def _check_prohibitions(frame: F.Frame) -> None:
    """A prohibition is of tasks (semantics pushes "do not" inside what says when or how long).
    What is left, "do not knock twice", "don't wash it and then dry it", has no one meaning
    (not at all? at most once? not in that order?): refuse it rather than guess."""
    for node in F.walk(frame):
        if isinstance(node, F.Not) and isinstance(node.child, _UNPROHIBITABLE):
            raise Unparseable(
                "Sorry, I can only be told not to do a thing, not how often or in which order "
                "not to do it: say what I should do instead.",
                None,
            )


def _check_fragment(draft: NP | NPList, tokens: list[Token]) -> None:
    """A bare unknown word is not an answer we understood: report the word."""
    items = draft.items if isinstance(draft, NPList) else [draft]
    for np in items:
        if np.unknown and np.det is None and not np.adjectives:
            tok = tokens[np.start]
            raise UnknownWord(
                f"Sorry, I don't know the word '{tok.text}'.", (tok.start, tok.end), word=tok.text
            )


@lru_cache(maxsize=1)
def default_parser() -> Parser:
    return Parser()


def parse(text: str, context: ParseContext | None = None) -> ParseResult:
    """Parse with the cached default Parser."""
    return default_parser().parse(text, context)

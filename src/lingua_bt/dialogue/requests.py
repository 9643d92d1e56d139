"""Requests as goals: what ``lingua goal`` prints and what a goal-taking robot (the café) runs.

``GoalReader.read`` parses a request (as ``lingua parse`` does: the words alone), derives its
goal through the registry's methods (``goals.derive``) and returns a ``GoalResult``: the goal in
the spec's syntax, or an error for the person (a clarifying question is one: an offer about a
state the person mentioned, or "which table do you mean?"). The session uses the same reader, so
what ``lingua goal`` prints is what ``lingua run`` achieves.
"""

from __future__ import annotations

import copy
import re
import time
from dataclasses import dataclass, field, replace
from typing import Any, Protocol

import py_trees

from lingua_bt import frames as f
from lingua_bt import messages
from lingua_bt.domains.base import Domain
from lingua_bt.errors import LinguaError, UnknownWord
from lingua_bt.goals.derive import (
    AmbiguousGoal,
    Deriver,
    GoalContext,
    GoalError,
    Offer,
    UnknownRequest,
    Vocabulary,
)
from lingua_bt.goals.formula import Formula
from lingua_bt.language.parser import ParseContext, Parser, ParseResult
from lingua_bt.memory.registry import MethodRegistry
from lingua_bt.trees.achieve import Achieve
from lingua_bt.trees.compiler import is_program


class Clarify(LinguaError):
    """Nothing was asked but something was said the robot could act on: it asks first."""

    kind = "Clarify"


class Courteous(LinguaError):
    """Only thanks or a greeting: no goal, and the robot answers in kind."""

    kind = "Courtesy"


@dataclass(frozen=True)
class GoalResult:
    """The goal of one request, or why there is none."""

    text: str
    goal: Formula | None
    error: LinguaError | None = None
    offers: tuple[Offer, ...] = ()
    said: tuple[str, ...] = ()
    frame: f.Frame | None = None
    parse_ms: float = 0.0
    goal_ms: float = 0.0

    @property
    def ok(self) -> bool:
        return self.goal is not None and self.error is None

    @property
    def asks(self) -> bool:
        """Whether the answer is a question for the person (an offer, a "which one?", what else
        it can do)."""
        return self.error is not None and self.error.message.rstrip().endswith("?")

    @property
    def courteous(self) -> bool:
        """Whether the turn was only thanks or a greeting, answered in kind."""
        return isinstance(self.error, Courteous)

    def to_dict(self) -> dict[str, Any]:
        """One line of ``lingua goal --jsonl``."""
        out: dict[str, Any] = {"text": self.text, "ok": self.ok}
        if self.ok:
            out["goal"] = str(self.goal)
        else:
            assert self.error is not None
            out["error"] = self.error.to_dict()
        out["ms"] = round(self.parse_ms + self.goal_ms, 3)
        return out


@dataclass
class GoalReader:
    """Reads requests into goals for one domain (its vocabulary, methods and world)."""

    domain: Domain
    methods: MethodRegistry
    parser: Parser = field(default_factory=Parser)

    @property
    def vocabulary(self) -> Vocabulary:
        vocabulary = self.domain.goal_vocabulary()
        if vocabulary is None:
            raise LinguaError(f"The {self.domain.name} robot takes instructions, not goals.")
        return vocabulary

    def read(
        self, text: str, context: GoalContext | None = None, topic: f.Frame | None = None
    ) -> GoalResult:
        """The goal of one request (``context`` carries what earlier turns established)."""
        names = self.domain.nouns()
        parsed = self.parser.parse(text, ParseContext(topic=topic, names=names))
        return self.derive(parsed, context)

    def derive(self, parsed: ParseResult, context: GoalContext | None = None) -> GoalResult:
        if parsed.frame is None:
            assert parsed.error is not None
            error = asking(parsed.error, messages.say_again())
            return GoalResult(parsed.utterance, None, error, parse_ms=parsed.parse_ms)
        result = self.derive_frame(parsed.frame, context, parsed.utterance)
        return replace(result, parse_ms=parsed.parse_ms)

    def derive_frame(
        self,
        frame: f.Frame,
        context: GoalContext | None = None,
        text: str = "",
        in_world: bool = False,
        chosen: tuple[str, ...] = (),
    ) -> GoalResult:
        """The goal of an understood request (``in_world``: a condition is tested in the world
        now, as the robot that acts does, rather than written into the goal)."""
        t0 = time.perf_counter()
        error: LinguaError | None = None
        goal: Formula | None = None
        offers: tuple[Offer, ...] = ()
        said: tuple[str, ...] = ()
        deriver = Deriver(
            self.methods,
            self.domain.kb,
            self.vocabulary,
            context or GoalContext(),
            in_world,
            chosen,
        )
        try:
            request = deriver.request(frame)
            goal, offers, said = request.goal, request.offers, request.said
            if goal is None:
                error = _no_goal(frame, offers, said)
        except UnknownRequest as err:
            word = self._unknown_word(frame, text)
            error = (
                asking(word, messages.say_again())
                if word
                else asking(err, messages.anything_else())
            )
        except GoalError as err:
            error = asking(err, messages.anything_else())
        ms = (time.perf_counter() - t0) * 1000.0
        return GoalResult(text or str(frame), goal, error, offers, said, frame, 0.0, ms)

    def conditions(self, text: str) -> list[Formula]:
        """The conditions of the world a request tests before it acts ("if the AC is on")."""
        parsed = self.parser.parse(text, ParseContext(names=self.domain.nouns()))
        if parsed.frame is None:
            return []
        return Deriver(self.methods, self.domain.kb, self.vocabulary).tested(parsed.frame)

    def pick(self, answer: f.Frame, among: tuple[str, ...]) -> tuple[str, ...]:
        """The things of ``among`` an answer to "which one?" names."""
        deriver = Deriver(self.methods, self.domain.kb, self.vocabulary)
        try:
            return deriver.pick(answer, among)
        except GoalError:
            return ()

    def _unknown_word(self, frame: f.Frame, text: str) -> UnknownWord | None:
        """A verb no method has that is no word of the lexicon either ("zorble the tray"): the
        parser reads it as a task to be taught, but a robot that takes goals learns no lessons
        of words it has never met, so it says which word it does not know."""
        for task in f.walk(frame):
            if isinstance(task, f.Task) and not self.parser.lexicon.readings(task.verb):
                found = re.search(rf"\b{re.escape(task.verb)}\b", text, re.IGNORECASE)
                span = (found.start(), found.end()) if found else None
                word = found.group(0) if found else task.verb
                return UnknownWord(f"Sorry, I don't know the word '{word}'.", span, word=word)
        return None


def _no_goal(frame: f.Frame, offers: tuple[Offer, ...], said: tuple[str, ...]) -> LinguaError:
    if offers:
        return Clarify(offers[0].question)
    if isinstance(frame, f.Courtesy):
        return Courteous(messages.welcome() if frame.kind == "thanks" else messages.greeting())
    if said:
        return asking(GoalError(said[0]), messages.anything_else())
    if not is_program(frame):
        return asking(
            GoalError("I understood that, but it does not ask me for anything."),
            messages.anything_else(),
        )
    return asking(
        GoalError("I understood that, but it asks for nothing I can bring about."),
        messages.anything_else(),
    )


def _of_things(frame: f.Frame) -> bool:
    """Whether every task of a frame is said of things: "play some jazz", a task named by its
    words with no thing of the café ("play_jazz()"), is answered as ``lingua goal`` answers it
    ("I don't know how to play some jazz."), not taken as a lesson."""
    return all(t.args for t in f.walk(frame) if isinstance(t, f.Task))


def asking(error: LinguaError, question: str) -> LinguaError:
    """The error, ending in ``question`` unless it is one already: a request that names no goal
    is answered with a question, never dropped. The error keeps its class (an unknown verb can
    still be taught)."""
    if error.message.rstrip().endswith("?"):
        return error
    out = copy.copy(error)
    out.message = f"{error.message} {question}"
    out.args = (out.message,)
    return out


def is_unknown_request(error: LinguaError | None) -> bool:
    """A request whose verb no method of the robot's has: a lesson can teach it."""
    return isinstance(error, UnknownRequest)


class Desk(Protocol):
    """What the request desk needs of the session: to speak and to start jobs."""

    def say(self, text: str) -> None: ...

    def push(self, job: py_trees.behaviour.Behaviour) -> None: ...

    def can_learn(self, frame: f.Frame) -> bool: ...


@dataclass(frozen=True)
class _Question:
    """A "which one?" the desk asked: the request, the answers so far and the things left."""

    request: f.Frame
    chosen: tuple[str, ...]
    candidates: tuple[str, ...]
    words: str


class RequestDesk:
    """The session's handling of requests in a domain that takes goals: each understood request
    becomes an ``Achieve`` job for its goal; a question (an offer, "which one?") is asked, and an
    offer the person accepts is taken on as the request it names. What earlier turns established
    (where the speaker sits) is kept for the later ones."""

    def __init__(self, session: Desk, reader: GoalReader) -> None:
        self.session, self.reader = session, reader
        self.context = GoalContext()
        self.offer: Offer | None = None
        self.question: _Question | None = None  # "Which table do you mean?", asked last turn

    def respond(self, frame: f.Frame) -> bool:
        """Handle a frame; False when it is not a request here (the session goes on with it)."""
        if self.question is not None:
            question, self.question = self.question, None
            if isinstance(frame, f.ObjectFrame | f.Anaphora):  # "table 2", "that one"
                return self._answer(question, frame)
        if self.offer is not None:
            offer, self.offer = self.offer, None
            if isinstance(frame, f.Affirmative):
                parsed = self.reader.parser.parse(offer.words)
                return parsed.frame is not None and self.respond(parsed.frame)
            if isinstance(frame, f.Negative):
                self.session.say(messages.offer_declined())
                return True
        if not is_program(frame):
            return False
        return self._request(frame)

    def _answer(self, question: _Question, answer: f.Frame) -> bool:
        picked = self.reader.pick(answer, question.candidates)
        if len(picked) != 1:  # none of them, or still several: the question stands
            self.question = question
            self.session.say(question.words)
            return True
        return self._request(question.request, (*question.chosen, *picked))

    def _request(self, frame: f.Frame, chosen: tuple[str, ...] = ()) -> bool:
        result = self.reader.derive_frame(frame, self.context, in_world=True, chosen=chosen)
        if isinstance(result.error, AmbiguousGoal) and result.error.candidates:
            words = result.error.message
            self.question = _Question(frame, chosen, result.error.candidates, words)
        if is_unknown_request(result.error) and _of_things(frame) and self.session.can_learn(frame):
            return False  # a verb it has no method for, said of things it knows: a lesson
        for sentence in result.said:
            self.session.say(sentence)
        if result.goal is None:
            assert result.error is not None
            if result.offers:
                self.offer = result.offers[0]
            if not result.said:
                self.session.say(result.error.message)
            elif not result.said[-1].rstrip().endswith("?"):
                self.session.say(messages.anything_else())
            return True
        self.session.push(Achieve(result.goal))
        return True

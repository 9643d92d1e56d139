"""Drafts: the mutable, span-carrying intermediate meaning between the parse tree and frames.

The Transformer (``transformer.py``) builds them bottom-up; ``interpretation/builder.py`` reads
them in sentence order to attach prepositional phrases and resolve pronouns, then emits frozen
frames. Spans are token indices
``[start, end)`` into the utterance.
"""

from __future__ import annotations

from dataclasses import dataclass, field
from typing import Any


@dataclass
class NP:
    """A noun phrase: an object description, a pronoun, "you" or "me"."""

    kind: str  # object | pronoun | you | me
    start: int
    end: int
    word: str = ""  # pronoun word
    nouns: list[str] = field(default_factory=list)
    lemma: str = ""  # the noun of the frame (compound nouns joined with spaces)
    adjectives: list[str] = field(default_factory=list)
    det: str | None = None
    card: tuple[str, int | None] | None = None
    number: int | None = None
    plural: bool = False
    pps: list[PP] = field(default_factory=list)
    rels: list[tuple[bool, Pred]] = field(default_factory=list)
    possessor: NP | None = None
    text: str = ""
    unknown: bool = False
    amount: str | None = None
    label: str | None = None  # a number after the noun that names it: "table 4"
    core_end: int = -1  # end of the phrase without its prepositional phrases


@dataclass
class NPList:
    """Several noun phrases given together: "the bottle, can and chips"."""

    items: list[NP]
    connective: str
    start: int
    end: int
    text: str = ""


@dataclass
class PP:
    """A prepositional phrase, not yet attached to a verb or a noun."""

    prep: str
    np: NP | NPList
    start: int
    end: int
    goal: bool = False  # said as a goal of motion ("into", "onto", "to"), not only a place


@dataclass
class TaskD:
    """An imperative clause: verb, particles, objects, prepositional phrases."""

    verb: str
    particles: list[str] = field(default_factory=list)
    objs: list[NP | NPList] = field(default_factory=list)
    pps: list[PP] = field(default_factory=list)
    using: NP | NPList | None = None
    negated: bool = False
    adverbs: list[str] = field(default_factory=list)
    start: int = 0
    end: int = 0
    text: str = ""
    gap: bool = False  # a verbless clause of phrases, the task before it repeated (gapping)
    bare_gap: bool = False  # ... of an object alone, with no phrase of its own


@dataclass
class Pred:
    """What a condition says of its subject."""

    kind: str  # adjective | preposition | verb
    value: str
    obj: NP | NPList | None = None
    args: TaskD | None = None
    measure: str | None = None
    end: int = 0
    participle: str = ""  # "the tv is turned off": how the device got into its state


@dataclass
class Cond:
    """A condition: "the cup is full", "the water boils", "you see a block"."""

    kind: str  # be | verb | task | there
    subject: NP | NPList | None
    pred: Pred
    negated: bool = False
    task: TaskD | None = None
    told: bool = False
    also: list[Cond] = field(
        default_factory=list
    )  # "... and on the floor": more of the same subject


@dataclass
class Seq:
    """Items joined by connectives: conns[i] joins items[i] and items[i+1] (seq|or|else|tov)."""

    items: list[Any]
    conns: list[str]
    # "A after B-ing": items stay in sentence order (pronouns resolve in it), B runs first
    last_first: bool = False


@dataclass
class Control:
    """A control construct around a body: if, when, whenever, until, while, repeat, for, not."""

    kind: str
    cond: Cond | None
    body: Any
    times: int | None = None
    seconds: float | None = None
    post: bool = False  # the condition came after the body ("A until C")


@dataclass
class Dialogue:
    kind: str  # affirmative | negative | terminal | cancel
    body: Any = None  # cancel: the task to stop doing ("stop patrolling"), else everything


@dataclass
class CorrectionD:
    """A correction of the lesson being taught: replace (with ``body``), drop or restart."""

    kind: str
    body: Seq | None = None
    says_no: bool = False


@dataclass
class ForgetD:
    """ "forget that" / "forget the last lesson" / "forget that rule"."""

    what: str


@dataclass
class RedoD:
    """ "do it again", "do that twice more": the last instruction, ``times`` more times."""

    times: int


@dataclass
class QuestionD:
    kind: str  # how | what_doing | forget
    body: Seq | None
    text: str


@dataclass
class SceneD:
    """ "there is X": objects introduced before an instruction, for its pronouns; no task."""

    obj: NP | NPList


@dataclass
class StatementD:
    name: str
    subject: NP | NPList
    obj: NP | NPList

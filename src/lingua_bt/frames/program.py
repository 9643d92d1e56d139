"""Frames for what to do: actions, conditions, control structures and dialogue words.

The dialogue frames have no type of their own in the JSON contract (``frames.schema.json``), so
they serialise as the contract type closest in meaning, marked by a ``"dialogue"`` key that
``frame_from_dict`` reads back to rebuild the internal class: ``Cancel`` is the task ``stop``;
``Question`` a statement ``ask_how`` (its task as the one argument), ``ask_yes_no`` (its condition
as the one argument), ``ask_what_doing`` or ``ask`` (the text kept in ``"text"``); ``Forget`` the
statement ``forget`` with its task as argument (none, and ``"what"``, for "forget that");
``Correction`` the statement ``correct`` (``"kind"``, and the new step as argument); ``Permit``
the statement ``permit`` with the task it allows again; ``Redo`` the statement ``redo``
(``"times"``); ``Courtesy`` ("thank you", "hello") the statement ``thank`` or ``greet`` with no
arguments.
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import ClassVar

from lingua_bt.frames.things import Frame, Json


@dataclass(frozen=True)
class Task(Frame):
    """One action to do, matched to a method by ``name`` and argument types."""

    type: ClassVar[str] = "task"
    name: str
    verb: str
    particle: str | None = None
    args: tuple[Frame, ...] = ()
    negated: bool = False
    text: str = ""
    adverbs: tuple[str, ...] = ()

    def __str__(self) -> str:
        return self.text or " ".join([self.name, *map(str, self.args)])


@dataclass(frozen=True)
class Statement(Frame):
    """A fact told to the robot ("this is the kitchen"); compiled like a task."""

    type: ClassVar[str] = "statement"
    name: str
    args: tuple[Frame, ...] = ()
    text: str = ""


@dataclass(frozen=True)
class Assertion(Frame):
    """A condition on the world: "it is red", "the block is on the table"."""

    type: ClassVar[str] = "assertion"
    subject: Frame
    property: Json  # {"adjective": "red"} or {"preposition": "on", "object": Frame}
    negated: bool = False
    told: bool = False  # said as a fact ("the block is red") rather than tested
    event: bool = False  # phrased as a change ("the bell rings"), not a state ("is ringing")

    def to_dict(self) -> Json:
        prop = dict(self.property)
        if isinstance(prop.get("object"), Frame):
            prop["object"] = prop["object"].to_dict()
        out = {
            "type": self.type,
            "subject": self.subject.to_dict(),
            "property": prop,
            "negated": self.negated,
            "told": self.told,
        }
        if self.event:  # written only when set, so state conditions read as they always have
            out["event"] = True
        return out

    def __hash__(self) -> int:
        return hash(
            (
                self.subject,
                tuple(sorted((k, str(v)) for k, v in self.property.items())),
                self.negated,
                self.event,
            )
        )


@dataclass(frozen=True)
class Not(Frame):
    """Negation of a condition or a task ("do not touch ...")."""

    type: ClassVar[str] = "not"
    child: Frame


@dataclass(frozen=True)
class Sequence(Frame):
    type: ClassVar[str] = "sequence"
    children: tuple[Frame, ...]


@dataclass(frozen=True)
class Selector(Frame):
    type: ClassVar[str] = "selector"
    children: tuple[Frame, ...]


@dataclass(frozen=True)
class If(Frame):
    type: ClassVar[str] = "if"
    condition: Frame
    then: Frame
    else_: Frame | None = None


@dataclass(frozen=True)
class When(Frame):
    """A trigger: one-shot (when/once) or persistent (whenever/every time)."""

    type: ClassVar[str] = "when"
    condition: Frame
    body: Frame
    persistent: bool = False


@dataclass(frozen=True)
class While(Frame):
    type: ClassVar[str] = "while"
    condition: Frame
    body: Frame


@dataclass(frozen=True)
class Until(Frame):
    type: ClassVar[str] = "until"
    condition: Frame
    body: Frame


@dataclass(frozen=True)
class Repeat(Frame):
    type: ClassVar[str] = "repeat"
    times: int | None
    body: Frame


@dataclass(frozen=True)
class ForDuration(Frame):
    type: ClassVar[str] = "for_duration"
    seconds: float
    body: Frame


@dataclass(frozen=True)
class Affirmative(Frame):
    type: ClassVar[str] = "affirmative"


@dataclass(frozen=True)
class Negative(Frame):
    type: ClassVar[str] = "negative"


@dataclass(frozen=True)
class Terminal(Frame):
    """ "try", "done", "that's it": end of a lesson."""

    type: ClassVar[str] = "terminal"


QUESTION_NAMES = {"how": "ask_how", "what_doing": "ask_what_doing", "yesno": "ask_yes_no"}


@dataclass(frozen=True)
class Question(Frame):
    """A question to the robot: "how do you put the block away?", "what are you doing?"."""

    type: ClassVar[str] = "question"
    kind: str  # how | what_doing | yesno | other
    task: Frame | None = None
    text: str = ""

    def to_dict(self) -> Json:
        name = QUESTION_NAMES.get(self.kind, "ask")
        args = [self.task.to_dict()] if self.task is not None else []
        return {
            "type": "statement",
            "name": name,
            "args": args,
            "text": self.text,
            "dialogue": "question",
        }


FORGET_WHAT = ("how", "that", "lesson", "rule")


@dataclass(frozen=True)
class Forget(Frame):
    """ "forget how to put the block away" (``what="how"``, with the task), or forget what was
    taught last: "forget that" (``that``: the last lesson, place or rule), "forget the last
    lesson" (``lesson``), "forget that rule" (``rule``: the last prohibition)."""

    type: ClassVar[str] = "forget"
    task: Frame | None = None
    what: str = "how"

    def __post_init__(self) -> None:
        if self.what not in FORGET_WHAT or (self.task is None) == (self.what == "how"):
            raise ValueError(f"Forget needs a task exactly when what is 'how' (got {self.what!r})")

    def to_dict(self) -> Json:
        out: Json = {
            "type": "statement",
            "name": "forget",
            "args": [self.task.to_dict()] if self.task is not None else [],
            "dialogue": "forget",
        }
        if self.what != "how":
            out["what"] = self.what
        return out


CORRECTION_KINDS = ("replace", "drop", "restart")


@dataclass(frozen=True)
class Correction(Frame):
    """A correction of the lesson being taught: "no, move to the bin" / "that's wrong, ..."
    (``replace`` the last step by ``step``), "undo that" / "scratch that" (``drop`` it), "start
    again" (``restart``: forget every step so far). ``says_no`` marks a correction that begins
    with "no", which also answers a yes/no question ("Did I finish the task?" "No, move home")."""

    type: ClassVar[str] = "correction"
    kind: str
    step: Frame | None = None
    says_no: bool = False

    def __post_init__(self) -> None:
        if self.kind not in CORRECTION_KINDS or (self.step is None) == (self.kind == "replace"):
            raise ValueError(f"a {self.kind!r} correction takes a step exactly when replacing")

    def to_dict(self) -> Json:
        return {
            "type": "statement",
            "name": "correct",
            "args": [self.step.to_dict()] if self.step is not None else [],
            "kind": self.kind,
            "says_no": self.says_no,
            "dialogue": "correction",
        }


@dataclass(frozen=True)
class Permit(Frame):
    """ "you can touch the red block now": lift the prohibition of ``task``."""

    type: ClassVar[str] = "permit"
    task: Frame

    def to_dict(self) -> Json:
        return {
            "type": "statement",
            "name": "permit",
            "args": [self.task.to_dict()],
            "dialogue": "permit",
        }


COURTESY_NAMES = {"thanks": "thank", "greeting": "greet"}


@dataclass(frozen=True)
class Courtesy(Frame):
    """ "Thank you!", "Hello there.": said to be polite, asking for nothing."""

    type: ClassVar[str] = "courtesy"
    kind: str = "thanks"  # thanks | greeting
    text: str = ""

    def to_dict(self) -> Json:
        name = COURTESY_NAMES.get(self.kind, "thank")
        return {
            "type": "statement",
            "name": name,
            "args": [],
            "text": self.text,
            "dialogue": "courtesy",
        }


@dataclass(frozen=True)
class Redo(Frame):
    """ "do it again", "once more", "repeat that", "do it twice more": run the last instruction
    the person gave ``times`` more times (in a lesson: the last step; ``dialogue.session``)."""

    type: ClassVar[str] = "redo"
    times: int = 1

    def __post_init__(self) -> None:
        if self.times < 1:
            raise ValueError(f"a redo runs at least once (got {self.times})")

    def to_dict(self) -> Json:
        return {
            "type": "statement",
            "name": "redo",
            "args": [],
            "times": self.times,
            "dialogue": "redo",
        }


@dataclass(frozen=True)
class Cancel(Frame):
    """ "stop", "never mind": cancel what is running or being asked; "stop patrolling", "quit
    putting blocks in the bin": cancel only what does ``task``."""

    type: ClassVar[str] = "cancel"
    task: Frame | None = None

    def to_dict(self) -> Json:
        return {
            "type": "task",
            "name": "stop",
            "verb": "stop",
            "particle": None,
            "args": [self.task.to_dict()] if self.task is not None else [],
            "negated": False,
            "dialogue": "cancel",
        }

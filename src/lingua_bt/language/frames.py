"""Semantic frames: the plain-data meaning of an utterance.

Frames are what the parser produces and what the compiler, the dialogue and the method store consume
(the JSON contract is ``shared/docs/frames.md``). Every frame is a frozen dataclass with a ``type``
tag, ``to_dict`` and a matching ``frame_from_dict``; tuples stand for lists so frames hash and
compare by value. The base class and the frames for things (objects, pronouns, sets, and the
internal ``param``/``ref``) are in ``frame_objects.py`` and re-exported here; this module holds the
actions, conditions, control structures and dialogue frames, and the JSON decoding and traversal.

Three dialogue frames have no type of their own in the JSON contract (``frames.schema.json``), so
they serialise as the contract type closest in meaning, marked by a ``"dialogue"`` key that
``frame_from_dict`` reads back to rebuild the internal class: ``Cancel`` is the task ``stop``;
``Question`` a statement ``ask_how`` (its task as the one argument), ``ask_yes_no`` (its condition
as the one argument), ``ask_what_doing`` or ``ask`` (the text kept in ``"text"``); ``Forget`` the
statement ``forget`` with its task as argument.
"""

from __future__ import annotations

from dataclasses import dataclass, fields, replace
from typing import Any, ClassVar

# The base and the frames for things live in frame_objects.py; re-exported as ``frames.X``.
from lingua_bt.language.frame_objects import Agent as Agent
from lingua_bt.language.frame_objects import Anaphora as Anaphora
from lingua_bt.language.frame_objects import Cardinality as Cardinality
from lingua_bt.language.frame_objects import Frame as Frame
from lingua_bt.language.frame_objects import Json as Json
from lingua_bt.language.frame_objects import ObjectFrame as ObjectFrame
from lingua_bt.language.frame_objects import Param as Param
from lingua_bt.language.frame_objects import Ref as Ref
from lingua_bt.language.frame_objects import Relation as Relation
from lingua_bt.language.frame_objects import SetFrame as SetFrame
from lingua_bt.language.frame_objects import Speaker as Speaker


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

    def to_dict(self) -> Json:
        prop = dict(self.property)
        if isinstance(prop.get("object"), Frame):
            prop["object"] = prop["object"].to_dict()
        return {
            "type": self.type,
            "subject": self.subject.to_dict(),
            "property": prop,
            "negated": self.negated,
            "told": self.told,
        }

    def __hash__(self) -> int:
        return hash(
            (
                self.subject,
                tuple(sorted((k, str(v)) for k, v in self.property.items())),
                self.negated,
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


@dataclass(frozen=True)
class Forget(Frame):
    """ "forget how to put the block away"."""

    type: ClassVar[str] = "forget"
    task: Frame

    def to_dict(self) -> Json:
        return {
            "type": "statement",
            "name": "forget",
            "args": [self.task.to_dict()],
            "dialogue": "forget",
        }


@dataclass(frozen=True)
class Cancel(Frame):
    """ "stop", "never mind": cancel what is running or being asked."""

    type: ClassVar[str] = "cancel"

    def to_dict(self) -> Json:
        return {
            "type": "task",
            "name": "stop",
            "verb": "stop",
            "particle": None,
            "args": [],
            "negated": False,
            "dialogue": "cancel",
        }


FrameLike = Frame | None

FRAME_TYPES: dict[str, type[Frame]] = {
    cls.type: cls
    for cls in (
        ObjectFrame,
        Anaphora,
        Agent,
        Speaker,
        SetFrame,
        Param,
        Ref,
        Task,
        Statement,
        Assertion,
        Not,
        Sequence,
        Selector,
        If,
        When,
        While,
        Until,
        Repeat,
        ForDuration,
        Affirmative,
        Negative,
        Terminal,
        Question,
        Forget,
        Cancel,
    )
}


def frame_from_dict(d: Json) -> Frame:
    """Rebuild a frame from its ``to_dict`` form (used by the method store and tests)."""
    dialogue = d.get("dialogue")
    if dialogue is not None:
        return _dialogue_from_dict(dialogue, d)
    cls = FRAME_TYPES[d["type"]]
    kwargs: dict[str, Any] = {}
    for f in fields(cls):  # type: ignore[arg-type]
        key = f.name.rstrip("_")
        if key not in d:
            continue
        kwargs[f.name] = _decode(f.name, d[key])
    return cls(**kwargs)


def _dialogue_from_dict(marker: str, d: Json) -> Frame:
    """The internal dialogue frame behind a contract-typed dict (see the module docstring)."""
    args = [frame_from_dict(a) for a in d.get("args", ())]
    if marker == "cancel":
        return Cancel()
    if marker == "forget":
        return Forget(args[0])
    if marker == "question":
        kinds = {name: kind for kind, name in QUESTION_NAMES.items()}
        kind = kinds.get(d.get("name", ""), "other")
        return Question(kind, args[0] if args else None, d.get("text", ""))
    raise ValueError(f"unknown dialogue frame marker {marker!r}")


def _decode(name: str, value: Any) -> Any:
    if name == "cardinality":
        return Cardinality.from_dict(value)
    if name == "relations":
        return tuple(Relation(r["preposition"], frame_from_dict(r["object"])) for r in value)
    if name == "property":
        prop = dict(value)
        if isinstance(prop.get("object"), dict):
            prop["object"] = frame_from_dict(prop["object"])
        return prop
    if isinstance(value, dict) and "type" in value:
        return frame_from_dict(value)
    if isinstance(value, list):
        return tuple(_decode(name, v) for v in value)
    return value


def walk(frame: Frame):  # type: ignore[no-untyped-def]
    """Yield a frame and every frame inside it, depth first."""
    yield frame
    for f in fields(frame):  # type: ignore[arg-type]
        value = getattr(frame, f.name)
        for item in value if isinstance(value, tuple) else (value,):
            if isinstance(item, Frame):
                yield from walk(item)
            elif isinstance(item, Relation):
                yield from walk(item.object)
        if isinstance(value, dict) and isinstance(value.get("object"), Frame):
            yield from walk(value["object"])


def map_frames(frame: Frame, fn) -> Frame:  # type: ignore[no-untyped-def]
    """Rebuild a frame bottom-up, replacing each sub-frame ``x`` by ``fn(x)``."""
    changes: dict[str, Any] = {}
    for f in fields(frame):  # type: ignore[arg-type]
        value = getattr(frame, f.name)
        new = _map_value(value, fn)
        if new is not value:
            changes[f.name] = new
    rebuilt = replace(frame, **changes) if changes else frame  # type: ignore[type-var]
    return fn(rebuilt)


def _map_value(value: Any, fn) -> Any:  # type: ignore[no-untyped-def]
    if isinstance(value, Frame):
        return map_frames(value, fn)
    if isinstance(value, Relation):
        obj = map_frames(value.object, fn)
        return value if obj is value.object else Relation(value.preposition, obj)
    if isinstance(value, tuple):
        items = tuple(_map_value(v, fn) for v in value)
        return value if all(a is b for a, b in zip(items, value, strict=True)) else items
    if isinstance(value, dict) and isinstance(value.get("object"), Frame):
        obj = map_frames(value["object"], fn)
        return value if obj is value["object"] else {**value, "object": obj}
    return value

"""Frames for things, and the base of every frame: objects, pronouns, the robot, the person, sets.

This module holds ``Frame`` with its generic ``to_dict`` and the frames that stand for things an
action is about. ``Param`` and ``Ref`` are internal: a method parameter inside
a stored method body, and an argument already grounded to object ids.
"""

from __future__ import annotations

from dataclasses import dataclass, field, fields
from typing import Any, ClassVar

Json = dict[str, Any]


@dataclass(frozen=True)
class Cardinality:
    """How many referents a description asks for: exactly n, any one, all, or a count."""

    kind: str = "exact"  # exact | any | all | count
    n: int | None = 1

    def to_dict(self) -> Json:
        return {"kind": self.kind, "n": self.n}

    @staticmethod
    def from_dict(d: Json) -> Cardinality:
        return Cardinality(d.get("kind", "exact"), d.get("n"))


class Frame:
    """Base of all frames; ``type`` names the frame in JSON."""

    type: ClassVar[str] = "frame"

    def to_dict(self) -> Json:
        out: Json = {"type": self.type}
        for f in fields(self):  # type: ignore[arg-type]
            out[f.name.rstrip("_")] = _encode(getattr(self, f.name))
        return out


def _encode(value: Any) -> Any:
    match value:
        case Frame() | Cardinality() | Relation():
            return value.to_dict()
        case tuple():
            return [_encode(v) for v in value]
        case dict():
            return {k: _encode(v) for k, v in value.items()}
    return value


@dataclass(frozen=True)
class Relation:
    """A prepositional modifier of an object: "on the table"."""

    preposition: str
    object: Frame

    def to_dict(self) -> Json:
        return {"preposition": self.preposition, "object": self.object.to_dict()}


@dataclass(frozen=True)
class ObjectFrame(Frame):
    """A description to ground in the world: "the two red blocks on the table"."""

    type: ClassVar[str] = "object"
    noun: str
    adjectives: tuple[str, ...] = ()
    determiner: str | None = None
    cardinality: Cardinality = field(default_factory=Cardinality)
    relations: tuple[Relation, ...] = ()
    negated_adjectives: tuple[str, ...] = ()
    text: str = ""
    amount: str | None = None  # "1 cup of water" keeps "1 cup" here
    label: str | None = None  # the number that names it: "table 4", "bar no. 2" (4, 2)

    def to_dict(self) -> Json:
        out = super().to_dict()
        if self.label is None:
            del out["label"]  # most things have no number: the field appears only when said
        return out

    def __str__(self) -> str:
        return self.text or self.noun


@dataclass(frozen=True)
class Anaphora(Frame):
    """A pronoun ("it", "them"), resolved against the dialogue topic when possible."""

    type: ClassVar[str] = "anaphora"
    word: str
    resolved: Frame | None = None

    def __str__(self) -> str:
        return str(self.resolved) if self.resolved is not None else self.word


@dataclass(frozen=True)
class Agent(Frame):
    """ "you": the robot."""

    type: ClassVar[str] = "agent"

    def __str__(self) -> str:
        return "you"


@dataclass(frozen=True)
class Speaker(Frame):
    """ "me" / "us": the person."""

    type: ClassVar[str] = "speaker"

    def __str__(self) -> str:
        return "me"


@dataclass(frozen=True)
class SetFrame(Frame):
    """Several objects given to one verb: "the bottle, can and chips"."""

    type: ClassVar[str] = "set"
    items: tuple[Frame, ...]
    connective: str = "and"

    def __str__(self) -> str:
        return f" {self.connective} ".join(str(i) for i in self.items)


@dataclass(frozen=True)
class Param(Frame):
    """A parameter of a stored method body (internal)."""

    type: ClassVar[str] = "param"
    name: str
    noun: str = ""

    def __str__(self) -> str:
        return self.noun or self.name


@dataclass(frozen=True)
class Ref(Frame):
    """An argument already grounded to object ids (internal)."""

    type: ClassVar[str] = "ref"
    ids: tuple[str, ...]
    noun: str = ""

    def __str__(self) -> str:
        return self.noun or ",".join(self.ids)

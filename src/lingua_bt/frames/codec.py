"""Decoding frames from JSON, and walking and rebuilding frame trees."""

from __future__ import annotations

from dataclasses import fields, replace
from typing import Any

from lingua_bt.frames.program import (
    COURTESY_NAMES,
    QUESTION_NAMES,
    Affirmative,
    Assertion,
    Cancel,
    Correction,
    Courtesy,
    ForDuration,
    Forget,
    If,
    Negative,
    Not,
    Permit,
    Question,
    Redo,
    Repeat,
    Selector,
    Sequence,
    Statement,
    Task,
    Terminal,
    Until,
    When,
    While,
)
from lingua_bt.frames.things import (
    Agent,
    Anaphora,
    Cardinality,
    Frame,
    Json,
    ObjectFrame,
    Param,
    Ref,
    Relation,
    SetFrame,
    Speaker,
)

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
        Courtesy,
        Correction,
        Permit,
        Redo,
    )
}


def frame_from_dict(d: Json) -> Frame:
    """Rebuild a frame from its ``to_dict`` form (used by the method store and tests)."""
    dialogue = d.get("dialogue")
    if dialogue is not None:
        return _dialogue_from_dict(dialogue, d)
    cls = FRAME_TYPES.get(d.get("type", ""))
    if cls is None:
        raise ValueError(f"unknown frame type {d.get('type')!r}")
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
    match marker:
        case "cancel":
            return Cancel(args[0] if args else None)
        case "forget":
            return Forget(args[0] if args else None, d.get("what", "how"))
        case "courtesy":
            kinds = {name: kind for kind, name in COURTESY_NAMES.items()}
            return Courtesy(kinds.get(d.get("name", ""), "thanks"), d.get("text", ""))
        case "correction":
            return Correction(
                d.get("kind", "replace"), args[0] if args else None, bool(d.get("says_no", False))
            )
        case "permit":
            return Permit(args[0])
        case "redo":
            return Redo(int(d.get("times", 1)))
        case "question":
            kinds = {name: kind for kind, name in QUESTION_NAMES.items()}
            kind = kinds.get(d.get("name", ""), "other")
            return Question(kind, args[0] if args else None, d.get("text", ""))
    raise ValueError(f"unknown dialogue frame marker {marker!r}")


def _decode(name: str, value: Any) -> Any:
    match name, value:
        case "cardinality", _:
            return Cardinality.from_dict(value)
        case "relations", _:
            return tuple(Relation(r["preposition"], frame_from_dict(r["object"])) for r in value)
        case "property", {"object": dict() as obj}:
            return {**value, "object": frame_from_dict(obj)}
        case "property", _:
            return dict(value)
        case _, {"type": _}:
            return frame_from_dict(value)
        case _, list():
            return tuple(_decode(name, v) for v in value)
    return value


def walk(frame: Frame):  # type: ignore[no-untyped-def]
    """Yield a frame and every frame inside it, depth first."""
    yield frame
    for f in fields(frame):  # type: ignore[arg-type]
        value = getattr(frame, f.name)
        for item in value if isinstance(value, tuple) else (value,):
            match item:
                case Frame():
                    yield from walk(item)
                case Relation(object=obj):
                    yield from walk(obj)
                case {"object": Frame() as obj}:  # an assertion's property
                    yield from walk(obj)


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


def redone(frame: Frame, times: int = 1) -> Frame:
    """The frame asked for again ("do it again", "do that twice more"): each of its tasks said
    with "again", so it is done although its effects hold, ``times`` times."""

    def again(x: Frame) -> Frame:
        if isinstance(x, Task) and "again" not in x.adverbs:
            return replace(x, adverbs=(*x.adverbs, "again"))
        return x

    frame = map_frames(frame, again)
    return frame if times == 1 else Repeat(times, frame)


def _map_value(value: Any, fn) -> Any:  # type: ignore[no-untyped-def]
    match value:
        case Frame():
            return map_frames(value, fn)
        case Relation(preposition=preposition, object=old):
            obj = map_frames(old, fn)
            return value if obj is old else Relation(preposition, obj)
        case tuple():
            items = tuple(_map_value(v, fn) for v in value)
            return value if all(a is b for a, b in zip(items, value, strict=True)) else items
        case {"object": Frame() as old}:  # an assertion's property
            obj = map_frames(old, fn)
            return value if obj is old else {**value, "object": obj}
    return value

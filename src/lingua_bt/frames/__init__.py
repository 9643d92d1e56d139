"""Semantic frames: the plain-data meaning of an utterance.

Frames are what the parser produces and what the compiler, the dialogue, the planner and the
method store consume (the JSON contract is ``shared/docs/frames.md``). Every frame is a frozen
dataclass with a ``type`` tag, ``to_dict`` and a matching ``frame_from_dict``; tuples stand for
lists so frames hash and compare by value. ``things`` holds the base class and the frames for
things (objects, pronouns, sets, and the internal ``param``/``ref``), ``program`` the actions,
conditions, control structures and dialogue frames, ``codec`` the JSON decoding and traversal,
``words`` the one walk that puts frames into words (in a style each sayer gives).
Everything is re-exported here: ``from lingua_bt import frames as f`` then ``f.Task``.

The frames sit below every stage (language builds them, everything else reads them), so this
package imports nothing of the project but itself.
"""

from lingua_bt.frames.codec import (
    FRAME_TYPES,
    FrameLike,
    frame_from_dict,
    map_frames,
    redone,
    walk,
)
from lingua_bt.frames.program import (
    CORRECTION_KINDS,
    FORGET_WHAT,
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

__all__ = [
    "CORRECTION_KINDS",
    "FORGET_WHAT",
    "FRAME_TYPES",
    "QUESTION_NAMES",
    "Affirmative",
    "Agent",
    "Anaphora",
    "Assertion",
    "Cancel",
    "Cardinality",
    "Correction",
    "Courtesy",
    "ForDuration",
    "Forget",
    "Frame",
    "FrameLike",
    "If",
    "Json",
    "Negative",
    "Not",
    "ObjectFrame",
    "Param",
    "Permit",
    "Question",
    "Redo",
    "Ref",
    "Relation",
    "Repeat",
    "Selector",
    "Sequence",
    "SetFrame",
    "Speaker",
    "Statement",
    "Task",
    "Terminal",
    "Until",
    "When",
    "While",
    "frame_from_dict",
    "map_frames",
    "redone",
    "walk",
]

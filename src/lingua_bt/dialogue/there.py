"""'there': the place mentioned last, as the place of a task that needs one.

"This is the porch. Drive there", "if you are not in the kitchen, drive there", "unless the red
block is in the box, put it there": the parser keeps "there" as the task's adverb ("drive",
adverb "there"), since which place it is depends on what was said before, in the same
utterance or an earlier one. A task said with "there" that its words alone do not name a method
for ("drive" with no place) takes that place as its last argument, with the preposition it was
mentioned with when the robot knows the task so ("put it there": ``put_in``, after "in the
box"), or else the one task that extends it by a place ("drive there": ``drive_to``). A task
that is known as said keeps "there" as its adverb ("wait there": where the robot is).
"""

from __future__ import annotations

from dataclasses import dataclass, replace

from lingua_bt import frames as f
from lingua_bt.memory.registry import MethodRegistry

THERE = "there"


@dataclass(frozen=True)
class Place:
    """A place mentioned, with the preposition it was mentioned with (None: named, "this is
    the porch")."""

    frame: f.Frame
    preposition: str | None = None


@dataclass
class Resolved:
    frame: f.Frame
    last: Place | None  # the place mentioned last in the utterance, for the next one
    unplaced: str = ""  # the words of a task whose "there" names no place yet


def resolve(frame: f.Frame, before: Place | None, methods: MethodRegistry) -> Resolved:
    """``frame`` with each task's "there" made its place (``before``: the last place of the
    earlier utterances)."""
    state = Resolved(frame, before)

    def visit(node: f.Frame) -> f.Frame:
        if isinstance(node, f.Task) and THERE in node.adverbs:
            node = _placed(node, state, methods)
        mentioned = _mention(node)
        if mentioned is not None:
            state.last = mentioned
        return node

    state.frame = f.map_frames(frame, visit)
    return state


def _placed(task: f.Task, state: Resolved, methods: MethodRegistry) -> f.Task:
    arity = len(task.args)
    if methods.resolve(task.name, arity) is not None:
        return task  # "wait there": the task as said, "there" where the robot is
    if state.last is None:
        said = task.text or task.name.replace("_", " ")
        state.unplaced = state.unplaced or f"{said} {THERE}"
        return task
    place = state.last
    names = [f"{task.name}_{place.preposition}"] if place.preposition else []
    names.append(task.name)
    for name in names:
        label = methods.resolve(name, arity + 1)
        if label is not None:
            adverbs = tuple(a for a in task.adverbs if a != THERE)
            return replace(task, name=label, args=(*task.args, place.frame), adverbs=adverbs)
    return task


def _mention(node: f.Frame) -> Place | None:
    """The place a frame mentions: "in the kitchen" of a condition, "to the garage" of a task,
    "the porch" that "this is the porch" names."""
    match node:
        case f.Assertion(property={"preposition": str(prep), "object": f.Frame() as place}):
            return Place(place, prep)
        case f.Statement(name="is", args=(f.ObjectFrame(noun="this" | "here"), place)):
            return Place(place)
        case f.Task(name=name, verb=verb, particle=particle, args=(*_, place)) if (
            "_" in name and name != f"{verb}_{particle}" and isinstance(place, f.ObjectFrame)
        ):
            return Place(place, name.rsplit("_", 1)[1])
    return None

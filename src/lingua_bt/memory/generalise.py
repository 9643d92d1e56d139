"""Generalisation: from one taught example to a re-usable method.

A lesson is a task as the person said it ("put the block in the bin"), the objects its arguments
grounded to when the lesson began, and the steps the person gave. ``generalise`` turns it into a
``Method`` whose parameters are the task's arguments:

* a step object becomes a parameter when it *is* an argument: a pronoun resolved to it (or, in a
  lesson, an unresolved "it", whose topic is the first argument), the same description ("the
  block" for "the red block", never "the blue block"), or a description that grounds to exactly the
  same, non-empty set of objects. Two descriptions that both fail to ground are therefore never
  taken for one another (the original system compared empty groundings and confused them);
* every other object stays a constant description, grounded afresh each time ("the bin");
* a parameter's type is the grounded object's type, except for a named fixture (the bin, whose id
  is its type's name: the only one of its kind) whose type says nothing more than "that one", so it
  generalises to its parent type: "put the block in the bin" gives
  ``put_in(x: block, y: container)``.

What the method needs and achieves (its preconditions and effects) comes from the declared models
of its steps, in ``memory.models``. Everything here is pure: it reads the knowledge base, never
writes.
"""

from __future__ import annotations

from collections.abc import Sequence
from dataclasses import replace

from lingua_bt import frames as f
from lingua_bt.memory.method import Method, Parameter
from lingua_bt.world.grounding import ground
from lingua_bt.world.kb import KnowledgeBase

PARAM_NAMES = ("x", "y", "z", "w")


def param_name(index: int) -> str:
    return PARAM_NAMES[index] if index < len(PARAM_NAMES) else f"p{index + 1}"


def parameter_type(kb: KnowledgeBase, thing_id: str) -> str:
    """The type a parameter bound to ``thing_id`` during the lesson should accept."""
    thing = kb.get(thing_id)
    if thing is None:
        return "thing"
    chain = kb.types.ancestors(thing.type)
    if thing.id == thing.type and len(chain) > 2:  # a named fixture: generalise to its kind
        return chain[1]
    return thing.type


def generalise(
    task: f.Task,
    arg_ids: Sequence[tuple[str, ...]],
    steps: Sequence[f.Frame],
    kb: KnowledgeBase,
    label: str | None = None,
    words: str = "",
) -> Method:
    """The method taught by ``steps`` for ``task`` (argument i grounded to ``arg_ids[i]``);
    ``words`` are how the person said the task (by default its text, or its label)."""
    params = parameters(task, arg_ids, kb)
    body_steps = lift_steps(task, arg_ids, steps, kb)
    body = body_steps[0] if len(body_steps) == 1 else f.Sequence(tuple(body_steps))
    words = words or task.text or task.name.replace("_", " ")
    return Method(
        label or task.name,
        params,
        body=body,
        learned=True,
        words=words,
        doc=f"Learned from the person: {words}.",
    )


def parameters(
    task: f.Task, arg_ids: Sequence[tuple[str, ...]], kb: KnowledgeBase
) -> tuple[Parameter, ...]:
    """One parameter per argument of the taught task, typed by what it grounded to."""
    return tuple(
        Parameter(param_name(i), parameter_type(kb, ids[0]) if ids else "thing")
        for i, ids in enumerate(arg_ids)
    )


def lift_steps(
    task: f.Task, arg_ids: Sequence[tuple[str, ...]], steps: Sequence[f.Frame], kb: KnowledgeBase
) -> list[f.Frame]:
    """Each step with the task's arguments replaced by parameters (see ``lift_step``)."""
    params = parameters(task, arg_ids, kb)
    # a parameter is named by the noun the person used, or by its object's type when the argument
    # was settled by a question ("the blue one" names one block; the method is about blocks)
    nouns = [
        kb[a.ids[0]].type if isinstance(a, f.Ref) and a.ids and a.ids[0] in kb else _noun(a)
        for a in task.args
    ]
    slots = [
        _Slot(a, tuple(ids), f.Param(p.name, nouns[i]))
        for i, (a, ids, p) in enumerate(zip(task.args, arg_ids, params, strict=True))
    ]
    return [lift_step(s, slots, kb) for s in steps]


class _Slot:
    """One argument of the taught task: its description, what it grounded to, its parameter."""

    def __init__(self, frame: f.Frame, ids: tuple[str, ...], param: f.Param) -> None:
        self.frame, self.ids, self.param = frame, ids, param


def _noun(frame: f.Frame) -> str:
    if isinstance(frame, f.ObjectFrame):
        return frame.noun
    if isinstance(frame, f.Anaphora) and frame.resolved is not None:
        return _noun(frame.resolved)
    if isinstance(frame, (f.Ref, f.Param)):
        return frame.noun
    return ""


def lift_step(step: f.Frame, slots: Sequence[_Slot], kb: KnowledgeBase) -> f.Frame:
    """One step with the task's arguments replaced by parameters (and words regenerated later)."""

    def lift(frame: f.Frame) -> f.Frame:
        if isinstance(frame, f.Anaphora):
            if frame.resolved is None:  # in a lesson "it" is the lesson's topic: the first argument
                return slots[0].param if slots else frame
            return frame.resolved  # already lifted bottom-up: a Param or a constant description
        if isinstance(frame, (f.ObjectFrame, f.Ref)):
            slot = _matching_slot(frame, slots, kb)
            return slot.param if slot is not None else frame
        if isinstance(frame, f.Task) and any(isinstance(a, f.Param) for a in frame.args):
            # The person's words name the example ("put it in the bin"); when bound to other
            # objects the robot must describe what it actually does, so the words are regenerated.
            return replace(frame, text="")
        return frame

    return f.map_frames(step, lift)


def _matching_slot(frame: f.Frame, slots: Sequence[_Slot], kb: KnowledgeBase) -> _Slot | None:
    for slot in slots:
        if frame == slot.frame or _same_description(frame, slot.frame):
            return slot
    if isinstance(frame, f.Ref):
        return next((s for s in slots if s.ids and set(frame.ids) == set(s.ids)), None)
    if not isinstance(frame, f.ObjectFrame) or any(
        r for r in frame.relations if _mentions_param(r.object)
    ):
        return None
    found = ground(frame, kb)
    if not found.ok or not found.chosen:  # nothing to compare: never confuse two failures
        return None
    return next((s for s in slots if s.ids and set(found.chosen) == set(s.ids)), None)


def _mentions_param(frame: f.Frame) -> bool:
    return any(isinstance(x, f.Param) for x in f.walk(frame))


def _same_description(a: f.Frame, b: f.Frame) -> bool:
    """ "the block" refers back to "the red block": same noun, no adjective the argument lacks."""
    if isinstance(b, f.Anaphora) and b.resolved is not None:
        b = b.resolved
    if not (isinstance(a, f.ObjectFrame) and isinstance(b, f.ObjectFrame)):
        return False
    if a.noun != b.noun or a.determiner in ("a", "an", "another", "every", "all"):
        return False
    return set(a.adjectives) <= set(b.adjectives) and (
        not a.relations or a.relations == b.relations
    )

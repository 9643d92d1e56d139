"""How frames are written in tree notation and in the robot's sentences."""

from __future__ import annotations

from lingua_bt import frames as f
from lingua_bt.frames import (
    Agent,
    Anaphora,
    Frame,
    ObjectFrame,
    Param,
    Ref,
    SetFrame,
    Speaker,
    Task,
)


def arg_text(frame: Frame) -> str:
    """An argument in the compact notation: its noun, a pronoun's antecedent, "you", "me"."""
    if isinstance(frame, ObjectFrame):
        return frame.noun
    if isinstance(frame, Anaphora):
        return arg_text(frame.resolved) if frame.resolved is not None else (frame.word or "it")
    if isinstance(frame, Agent):
        return "you"
    if isinstance(frame, Speaker):
        return "me"
    if isinstance(frame, (Param, Ref)):
        return frame.noun or (frame.name if isinstance(frame, Param) else ",".join(frame.ids))
    if isinstance(frame, SetFrame):
        return f" {frame.connective} ".join(arg_text(i) for i in frame.items)
    return str(frame)


def phrase(frame: Frame) -> str:
    """An argument as a person would say it: "the red block", "it"."""
    if isinstance(frame, ObjectFrame):
        return frame.text or f"the {frame.noun}"
    if isinstance(frame, Anaphora):
        return frame.word or "it"
    if isinstance(frame, Agent):
        return "yourself"
    if isinstance(frame, Speaker):
        return "me"
    if isinstance(frame, (Param, Ref)):
        return f"the {frame.noun}" if frame.noun else "it"
    if isinstance(frame, SetFrame):
        return f" {frame.connective} ".join(phrase(i) for i in frame.items)
    return str(frame)


def task_words(task: Task) -> str:
    """The words of a task, for questions: "put the block away", "pick up the block"."""
    if task.text:
        return task.text
    parts = task.name.split("_")
    verb, rest = parts[0], parts[1:]
    args = [phrase(a) for a in task.args]
    if task.particle and rest and rest[0] == task.particle:
        rest = rest[1:]
        words = [verb, *args[:1], task.particle]
    else:
        words = [verb, *args[:1]]
    if rest and len(args) > 1:
        words += [" ".join(rest), *args[1:]]
    elif rest and len(args) == 1:  # "drive_to(bell)": drive to the bell; "pick_up(x)": pick up x
        words = [verb, " ".join(rest), args[0]]
    else:
        words += args[1:]
    return " ".join(w for w in words if w)


def step_words(frame: Frame) -> str:
    """A lesson step as the person would give it, for quoting it back: "move to the bin",
    "if it is red put it in the bin", "drive to the kitchen and the lounge repeatedly"."""
    if isinstance(frame, Task):
        return ("do not " if frame.negated else "") + task_words(frame)
    if isinstance(frame, f.Statement):
        return frame.text or " ".join(
            [phrase(frame.args[0]), frame.name, *map(phrase, frame.args[1:])]
        )
    if isinstance(frame, f.Sequence):
        return " and ".join(step_words(c) for c in frame.children)
    if isinstance(frame, f.Selector):
        return " or ".join(step_words(c) for c in frame.children)
    if isinstance(frame, f.Not):
        return "do not " + step_words(frame.child)
    if isinstance(frame, f.If):
        out = f"if {condition_words(frame.condition)} {step_words(frame.then)}"
        return out + (f", otherwise {step_words(frame.else_)}" if frame.else_ else "")
    if isinstance(frame, f.When):
        word = "whenever" if frame.persistent else "when"
        return f"{word} {condition_words(frame.condition)} {step_words(frame.body)}"
    if isinstance(frame, (f.While, f.Until)):
        word = "while" if isinstance(frame, f.While) else "until"
        return f"{step_words(frame.body)} {word} {condition_words(frame.condition)}"
    if isinstance(frame, f.Repeat):
        times = "repeatedly" if frame.times is None else f"{frame.times} times"
        return f"{step_words(frame.body)} {times}"
    if isinstance(frame, f.ForDuration):
        return f"{step_words(frame.body)} for {frame.seconds:g} seconds"
    if isinstance(frame, f.Assertion):
        return condition_words(frame)
    return str(frame)


def condition_words(frame: Frame) -> str:
    """A condition in words: "it is red", "you see a block", "the gripper is not open"."""
    if isinstance(frame, f.Not):
        return f"not {condition_words(frame.child)}"
    if isinstance(frame, f.Assertion):
        be = "is not" if frame.negated else "is"
        prop = frame.property
        if "adjective" in prop:
            return f"{phrase(frame.subject)} {be} {prop['adjective']}"
        return f"{phrase(frame.subject)} {be} {prop['preposition']} {phrase(prop['object'])}"
    if isinstance(frame, Task):
        return f"you {task_words(frame)}"
    if isinstance(frame, (f.Sequence, f.Selector)):
        word = " and " if isinstance(frame, f.Sequence) else " or "
        return word.join(condition_words(c) for c in frame.children)
    return str(frame)

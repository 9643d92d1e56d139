"""How frames are written in tree notation and in the robot's sentences."""

from __future__ import annotations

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
from lingua_bt.language.lexicon.inflect import gerund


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
    """The words of a task, for questions: "put the block away", "pick up the block" (a task said
    as a gerund, "keep ringing the bell", is "ring the bell")."""
    if task.text:
        first, _, after = task.text.partition(" ")
        if first != task.verb and first == gerund(task.verb):
            return f"{task.verb} {after}".strip()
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

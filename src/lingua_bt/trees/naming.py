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
    particle = [rest.pop(0)] if task.particle and rest and rest[0] == task.particle else []
    args = [phrase(a) for a in task.args]
    if not args:  # "open_gripper()": open gripper
        words = [verb, *particle, *rest]
    elif len(args) == 1 and rest:  # "drive_to(bell)": drive to the bell
        words = [verb, *particle, " ".join(rest), args[0]]
    else:  # "pick_up(x)": pick the block up; "put_in(x, y)": put the block in the box
        words = [verb, args[0], *particle, " ".join(rest), *args[1:]]
    return " ".join(w for w in words if w)


def step_words(frame: Frame) -> str:
    """A lesson step as the person would give it, for quoting it back: "move to the bin",
    "if it is red put it in the bin", "drive to the kitchen and the lounge repeatedly"."""
    match frame:
        case Task(negated=True):
            return "do not " + task_words(frame)
        case Task():
            return task_words(frame)
        case f.Statement(text=text, name=name, args=args):
            return text or " ".join([phrase(args[0]), name, *map(phrase, args[1:])])
        case f.Sequence(children=children):
            return " and ".join(step_words(c) for c in children)
        case f.Selector(children=children):
            return " or ".join(step_words(c) for c in children)
        case f.Not(child=child):
            return "do not " + step_words(child)
        case f.If(condition=condition, then=then, else_=else_):
            out = f"if {condition_words(condition)} {step_words(then)}"
            return out + (f", otherwise {step_words(else_)}" if else_ is not None else "")
        case f.When(condition=condition, body=body, persistent=persistent):
            word = "whenever" if persistent else "when"
            return f"{word} {condition_words(condition)} {step_words(body)}"
        case f.While(condition=condition, body=body):
            return f"{step_words(body)} while {condition_words(condition)}"
        case f.Until(condition=condition, body=body):
            return f"{step_words(body)} until {condition_words(condition)}"
        case f.Repeat(times=times, body=body):
            return f"{step_words(body)} {'repeatedly' if times is None else f'{times} times'}"
        case f.ForDuration(seconds=seconds, body=body):
            return f"{step_words(body)} for {seconds:g} seconds"
        case f.Assertion():
            return condition_words(frame)
    return str(frame)


def condition_words(frame: Frame) -> str:
    """A condition in words: "it is red", "you see a block", "the gripper is not open"."""
    match frame:
        case f.Not(child=child):
            return f"not {condition_words(child)}"
        case f.Assertion(subject=subject, property={"adjective": adjective}, negated=negated):
            return f"{phrase(subject)} {'is not' if negated else 'is'} {adjective}"
        case f.Assertion(subject=subject, property=prop, negated=negated):
            where = (
                f"{prop.get('preposition', '')} {phrase(prop['object'])}"
                if "object" in prop
                else ""
            )
            return f"{phrase(subject)} {'is not' if negated else 'is'} {where}".rstrip()
        case Task():
            return f"you {task_words(frame)}"
        case f.Sequence(children=children):
            return " and ".join(condition_words(c) for c in children)
        case f.Selector(children=children):
            return " or ".join(condition_words(c) for c in children)
    return str(frame)

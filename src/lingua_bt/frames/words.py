"""Frames put into words: the one walk over the frame types, in a style given by its vocabulary.

The person's words (``trees.naming``), the robot's (``dialogue.explain``) and the notation of a
frame that is no program (``pipeline``) differ only in a ``Words``: a form for each kind of frame
in each role (step, condition, thing), a ``str.format`` template over the fields the walk gives
it, or several tried in turn (the first whose fields are all not None); a kind with no form is
said by ``other``; ``"and"``/``"or"`` hold the words joining a sequence's or a selector's parts.
"""

from __future__ import annotations

import string
from collections.abc import Callable, Collection, Iterable, Mapping
from dataclasses import dataclass
from functools import partial
from types import MappingProxyType
from typing import Any

from lingua_bt.frames import program as p
from lingua_bt.frames import things as t

Form = str | tuple[str, ...]
Forms = Mapping[str, Form | None]  # None: no form (as if left out)


@dataclass(frozen=True, eq=False)
class Words:
    """A style of saying frames: its forms by role and kind, and its hooks."""

    steps: Forms
    conditions: Forms
    things: Forms
    task: Form = "{words}"  # fields: words (from the name), said (its text), named (a named task's)
    other: str = "{text}"  # fields: text (the frame's str), kind (its class name)
    be: Callable[[str], str] = lambda subject: "is"  # "is" / "are" for a subject as said
    gerund: Callable[[str], str] | None = None  # a task said as a gerund is said as a command
    senses: Collection[str] | None = None  # the verbs a task may have as a condition (None: any)
    program: Callable[[t.Frame], str | None] | None = None  # a step's own rendering, tried first
    params: Mapping[str, str] | None = None  # the types of the parameters of the method said
    agent_subject: str | None = None  # the robot as a condition's subject ("until I am ...")

    def __post_init__(self) -> None:
        for name in ("steps", "conditions", "things"):  # read-only: styles are shared constants
            object.__setattr__(self, name, MappingProxyType(dict(getattr(self, name))))

    def step(self, frame: t.Frame) -> str:
        """A frame as something to do (a dialogue frame: as something said)."""
        _check(frame)
        if self.program is not None and (shown := self.program(frame)) is not None:
            return shown
        say = partial(self._say, self.steps)
        match frame:
            case p.Task(negated=negated):
                return say("negated_task" if negated else "task", frame, task=self.verb(frame))
            case p.Statement(name=name, args=args, text=text):
                told = " ".join([*map(self.thing, args[:1]), name, *map(self.thing, args[1:])])
                task = self.verb(p.Task(name, "be", None, args, text=text))
                return say(
                    "statement", frame, text=text or None, told=told if args else None, task=task
                )
            case p.Sequence(children=parts) | p.Selector(children=parts):
                joint = "and" if isinstance(frame, p.Sequence) else "or"
                return self._join(self.steps, joint, frame, map(self.step, parts))
            case p.Not(child=p.Task() as task):
                return say("not_task", frame, task=self.verb(task), step=self.step(task))
            case p.Not(child=child):
                return say("not", frame, step=self.step(child))
            case p.Assertion():
                return say("assertion", frame, condition=self.condition(frame))
            case t.ObjectFrame() | t.SetFrame() | t.Anaphora() | t.Agent() | t.Speaker():
                return say("thing", frame, thing=self.thing(frame))
        # control and dialogue frames: their fields as they are (None: absent), the frames among
        # them said as steps, a condition as a condition
        said = {name: self._part(name, v) for name, v in vars(frame).items() if v is not None}
        return say("whenever" if getattr(frame, "persistent", False) else frame.type, frame, **said)

    def condition(self, frame: t.Frame) -> str:
        """A frame as a condition: "it is red", "you see a block"."""
        _check(frame)
        match frame:
            case p.Not(child=child):
                return self._say(self.conditions, "not", frame, condition=self.condition(child))
            case p.Assertion(subject=subject, property=prop, negated=negated):
                own = self.agent_subject if isinstance(subject, t.Agent) else None
                said = own or self.thing(subject)
                be = self.be(said) + (" not" if negated else "")
                if "adjective" in prop:
                    return f"{said} {be} {prop['adjective']}"
                obj = prop.get("object")
                where = f"{prop.get('preposition', '')} {self.thing(obj)}" if obj else ""
                return f"{said} {be} {where}".rstrip()
            case p.Task(verb=verb) if self.senses is None or verb in self.senses:
                return self._say(self.conditions, "task", frame, task=self.verb(frame))
            case p.Sequence(children=parts) | p.Selector(children=parts):
                joint = "and" if isinstance(frame, p.Sequence) else "or"
                return self._join(self.conditions, joint, frame, map(self.condition, parts))
        return self._other(frame)

    def thing(self, frame: t.Frame) -> str:
        """A frame as a thing an action is about: "the red block", "it", "yourself"."""
        _check(frame)
        say = partial(self._say, self.things)
        params = self.params or {}
        match frame:
            case t.ObjectFrame(noun=noun, text=text, determiner=determiner):
                yours = noun if determiner == "your" else None
                return say("object", frame, noun=noun, text=text or None, yours=yours)
            case t.Anaphora(word=word, resolved=resolved):
                antecedent = self.thing(resolved) if resolved is not None else None
                return say("anaphora", frame, word=word or None, resolved=antecedent)
            case t.Param(name=name, noun=noun):
                kind = params.get(name, noun).replace("_", " ")
                sole = "it" if len(params) == 1 else None
                return say("param", frame, name=name, noun=noun or None, kind=kind, sole=sole)
            case t.Ref(ids=ids, noun=noun):
                return say("ref", frame, ids=",".join(ids), noun=noun or None, kind=noun)
            case t.SetFrame(items=items, connective=connective):
                return f" {connective} ".join(map(self.thing, items))
            case t.Agent() | t.Speaker():
                return say(frame.type, frame)
        return str(frame)

    def verb(self, task: p.Task) -> str:
        """A task's words without its subject: "pick the block up", "move to the bin"."""
        said = task.text or None
        if said and self.gerund is not None:  # "(keep) ringing the bell": ring the bell
            first, _, after = said.partition(" ")
            if first != task.verb and first == self.gerund(task.verb):
                said = f"{task.verb} {after}".strip()
        verb, *rest = task.name.split("_")
        particle = [rest.pop(0)] if task.particle and rest and rest[0] == task.particle else []
        args = [self.thing(a) for a in task.args]
        if not args:  # "open_gripper()": open gripper
            words = [verb, *particle, *rest]
        elif len(args) == 1 and rest:  # "drive_to(bell)": drive to the bell
            words = [verb, *particle, " ".join(rest), args[0]]
        else:  # "pick_up(x)": pick the block up; "put_in(x, y)": put the block in the box
            words = [verb, args[0], *particle, " ".join(rest), *args[1:]]
        named = not args and task.name != "_".join(filter(None, [task.verb, task.particle]))
        phrase = " ".join(w for w in words if w)
        return (
            _fill(self.task, {"words": phrase, "said": said, "named": said if named else None})
            or ""
        )

    def _part(self, name: str, value: Any) -> Any:
        if not isinstance(value, t.Frame):
            return value
        return self.condition(value) if name == "condition" else self.step(value)

    def _say(self, forms: Forms, kind: str, frame: t.Frame, /, **fields_: Any) -> str:
        form = forms.get(kind)
        said = _fill(form, fields_) if form is not None else None
        return said if said is not None else self._other(frame)

    def _join(self, forms: Forms, kind: str, frame: t.Frame, parts: Iterable[str]) -> str:
        """The parts joined by the style's words for ``kind``; said only if it has them."""
        words = forms.get(kind)
        return words.join(parts) if isinstance(words, str) else self._other(frame)

    def _other(self, frame: t.Frame) -> str:
        return self.other.format(text=str(frame), kind=type(frame).__name__)


def _fill(form: Form, fields_: Mapping[str, Any]) -> str | None:
    """The first template of ``form`` whose fields are all present, filled in (None: none is)."""
    for template in (form,) if isinstance(form, str) else form:
        wanted = {name for _, name, _, _ in string.Formatter().parse(template) if name}
        if all(fields_.get(name) is not None for name in wanted):
            return template.format(**fields_)
    return None


def _check(frame: object) -> None:
    if not isinstance(frame, t.Frame):
        raise TypeError(f"not a frame: {frame!r}")

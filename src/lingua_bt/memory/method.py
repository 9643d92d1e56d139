"""Methods: what the robot knows how to do.

A method is described once (label, typed parameters, preconditions, effects, body, doc) and that one
description serves the compiler (expanding a Subtree), the planner (preconditions and effects), the
method store (files) and the viewer. A *primitive* method is carried out by a domain action; a
*composite* method's body is a frame whose ``param`` frames stand for its parameters.

Conditions are ground-able atoms ``(predicate, term, term?)`` where a term starting with ``?``
names a parameter (``("at", "robot", "?place")``) and any other term is a constant object id.
A method's ``effects`` hold after it whatever happens; its ``conditional_effects`` happen only when
their ``when`` conditions hold in the state it starts in (one per branch of "if it is red put it
in the bin, if it is blue put it in the box"), possibly for every binding of typed variables of
their own (``forall``: opening the gripper drops *whatever* block it holds into the container it
is over), as PDDL's ``(forall (?b - block) (when ... ...))``.
"""

from __future__ import annotations

import re
from collections.abc import Callable
from dataclasses import dataclass
from typing import Any

from lingua_bt.frames import (
    Frame,
    ObjectFrame,
    Param,
    Sequence,
    Task,
    frame_from_dict,
    walk,
)

FORMAT = 1

# A parameter of this type takes a *new name* ("this is the kitchen"), not a thing in the world:
# the Subtree passes the noun through ungrounded and the type lookup lets it match.
NAME_TYPE = "name"


@dataclass(frozen=True)
class Parameter:
    name: str
    type: str = "thing"

    @property
    def is_name(self) -> bool:
        return self.type == NAME_TYPE

    def __str__(self) -> str:
        return f"{self.name}: {self.type}"


@dataclass(frozen=True)
class Condition:
    """A (possibly negated) atom over parameters and constants."""

    predicate: str
    terms: tuple[str, ...]
    negated: bool = False

    def __str__(self) -> str:
        atom = f"{self.predicate}({', '.join(self.terms)})"
        return f"not {atom}" if self.negated else atom

    def bind(self, binding: dict[str, str]) -> Condition:
        """Replace ``?param`` terms by the object ids they are bound to."""
        terms = tuple(binding.get(t[1:], t) if t.startswith("?") else t for t in self.terms)
        return Condition(self.predicate, terms, self.negated)

    def to_dict(self) -> Any:
        atom = [self.predicate, *self.terms]
        return {"not": atom} if self.negated else atom

    @staticmethod
    def from_dict(value: Any) -> Condition:
        if isinstance(value, dict):
            return Condition(value["not"][0], tuple(value["not"][1:]), True)
        return Condition(value[0], tuple(value[1:]))

    @staticmethod
    def parse(text: str) -> Condition:
        """``"at(robot, ?place)"`` or ``"not holding(gripper, ?x)"`` to a condition."""
        text = text.strip()
        negated = text.startswith("not ")
        if negated:
            text = text[4:].strip()
        name, _, rest = text.partition("(")
        terms = tuple(t.strip() for t in rest.rstrip(")").split(",") if t.strip())
        return Condition(name.strip(), terms, negated)

    @staticmethod
    def parse_all(text: str) -> tuple[Condition, ...]:
        """``"holding(?g, ?b), not open(?g)"`` to its conditions, in order."""
        return tuple(Condition.parse(m.group(0)) for m in _ATOM.finditer(text))


_ATOM = re.compile(r"(not\s+)?[\w-]+\([^()]*\)")


@dataclass(frozen=True)
class ConditionalEffect:
    """Effects that happen when every ``when`` condition holds in the state the method starts in,
    for every binding of the ``forall`` variables (terms ``?v`` that are not parameters)."""

    when: tuple[Condition, ...]
    effects: tuple[Condition, ...]
    forall: tuple[Parameter, ...] = ()

    def __str__(self) -> str:
        head = f"for every {', '.join(map(str, self.forall))}: " if self.forall else ""
        when = f"when {', '.join(map(str, self.when))}: " if self.when else ""
        return head + when + ", ".join(map(str, self.effects))

    def bind(self, binding: dict[str, str]) -> ConditionalEffect:
        """Bind the method's parameters (the ``forall`` variables stay free)."""
        free = {p.name for p in self.forall}
        params = {k: v for k, v in binding.items() if k not in free}
        return ConditionalEffect(
            tuple(c.bind(params) for c in self.when),
            tuple(c.bind(params) for c in self.effects),
            self.forall,
        )

    def to_dict(self) -> dict[str, Any]:
        out: dict[str, Any] = {
            "when": [c.to_dict() for c in self.when],
            "effects": [c.to_dict() for c in self.effects],
        }
        if self.forall:
            out["forall"] = [{"name": p.name, "type": p.type} for p in self.forall]
        return out

    @staticmethod
    def from_dict(d: dict[str, Any]) -> ConditionalEffect:
        return ConditionalEffect(
            tuple(Condition.from_dict(c) for c in d.get("when", [])),
            tuple(Condition.from_dict(c) for c in d.get("effects", [])),
            tuple(Parameter(p["name"], p.get("type", "thing")) for p in d.get("forall", [])),
        )


@dataclass(frozen=True)
class Method:
    """One way of doing a task; several methods may share a label (overloads by type)."""

    label: str
    params: tuple[Parameter, ...] = ()
    preconditions: tuple[Condition, ...] = ()
    effects: tuple[Condition, ...] = ()
    body: Frame | None = None
    primitive: str | None = None  # the domain action that carries it out
    doc: str = ""
    learned: bool = False
    words: str = ""  # how the person first said it: "put the block away"
    conditional_effects: tuple[ConditionalEffect, ...] = ()

    def __post_init__(self) -> None:
        if (self.body is None) == (self.primitive is None):
            raise ValueError(f"method {self.label!r} needs exactly one of body and primitive")

    @property
    def signature(self) -> str:
        return f"{self.label}({', '.join(map(str, self.params))})"

    def __str__(self) -> str:
        return self.signature

    def effects_now(
        self, binding: dict[str, str], holds: Callable[[Condition], bool]
    ) -> list[Condition]:
        """The effects that tell this call is done, with ``binding``, in the world ``holds``
        tests: the unconditional ones and those of each conditional effect whose conditions hold
        now (a red block is put away when it is in the bin). Effects for every binding of free
        variables are not included: they describe what happens to other things."""
        out = [c.bind(binding) for c in self.effects]
        for clause in self.conditional_effects:
            bound = clause.bind(binding)
            if not clause.forall and all(holds(c) for c in bound.when):
                out += [c for c in bound.effects if c not in out]
        return out

    def step_parameters(self) -> list[list[str]]:
        """For each top-level step of the body, the parameters it uses."""
        if self.body is None:
            return []
        steps = getattr(self.body, "children", None) or (self.body,)
        return [sorted({f.name for f in walk(s) if isinstance(f, Param)}) for s in steps]

    def to_dict(self) -> dict[str, Any]:
        out: dict[str, Any] = {
            "label": self.label,
            "params": [{"name": p.name, "type": p.type} for p in self.params],
            "preconditions": [c.to_dict() for c in self.preconditions],
            "effects": [c.to_dict() for c in self.effects],
            "doc": self.doc,
            "learned": self.learned,
        }
        if self.words:
            out["words"] = self.words
        if self.conditional_effects:
            out["conditional_effects"] = [c.to_dict() for c in self.conditional_effects]
        if self.primitive is not None:
            out["primitive"] = self.primitive
        if self.body is not None:
            out["body"] = self.body.to_dict()
            out["step_parameters"] = self.step_parameters()
        return out

    @staticmethod
    def from_dict(d: dict[str, Any]) -> Method:
        params = tuple(Parameter(p["name"], p.get("type", "thing")) for p in d.get("params", []))
        body = frame_from_dict(d["body"]) if d.get("body") is not None else None
        if body is None and d.get("steps"):
            body = steps_body(d["steps"], {p.name: p.type for p in params})
        return Method(
            label=d["label"],
            params=params,
            preconditions=tuple(Condition.from_dict(c) for c in d.get("preconditions", [])),
            effects=tuple(Condition.from_dict(c) for c in d.get("effects", [])),
            body=body,
            primitive=d.get("primitive"),
            doc=d.get("doc", ""),
            learned=bool(d.get("learned", False)),
            words=d.get("words", ""),
            conditional_effects=tuple(
                ConditionalEffect.from_dict(c) for c in d.get("conditional_effects", [])
            ),
        )


def steps_body(steps: list[str], param_types: dict[str, str]) -> Frame:
    """A body from hand-written steps like ``["open(gripper)", "move_to(?x)"]``: each step calls a
    method label with ``?param`` arguments or constant nouns (grounded afresh each time)."""
    tasks = []
    for step in steps:
        label, _, rest = step.strip().partition("(")
        args: list[Frame] = []
        for term in (t.strip() for t in rest.rstrip(")").split(",") if t.strip()):
            if term.startswith("?"):
                args.append(Param(term[1:], param_types.get(term[1:], "thing")))
            else:
                args.append(ObjectFrame(term, determiner="the", text=f"the {term}"))
        label = label.strip()
        verb = label.partition("_")[0]
        tasks.append(Task(label, verb, None, tuple(args)))
    return tasks[0] if len(tasks) == 1 else Sequence(tuple(tasks))

"""What lingua's custom BT.CPP nodes carry in their instance names, written and read back.

behaviortreepy's Python leaves cannot declare ports (BT.CPP rejects any port attribute on them),
so each custom node carries its own data in its ``name``, in the compact notation of
``docs/notation.md`` with whole descriptions instead of bare nouns, e.g.::

    <Check name='Assert("{x}", "on", "the table")'/>
    <Effects name="in({x}, {y}); not open(gripper)"/>
    <WaitFor name='Subtree("see", "a block on the table") -> {it}'/>

An argument is ``{p}`` for the blackboard entry ``p`` (a method parameter or a trigger's referent,
BT.CPP's own pointer syntax) or a description read by the language parser ("the red block", "it",
"you"). Strings are JSON-quoted. ``format_*`` and ``parse_*`` are inverses: parsing what was
written gives frames that are written the same way again.
"""

from __future__ import annotations

import json
import re
from dataclasses import dataclass
from functools import lru_cache

from lingua_bt import frames as f
from lingua_bt.memory.method import Condition

POINTER = re.compile(r"^\{([A-Za-z_][A-Za-z0-9_.]*)\}$")
_TOKEN = re.compile(r'\s*(?:(?P<name>[A-Za-z_]\w*)|(?P<string>"(?:[^"\\]|\\.)*")|(?P<punct>[(),]))')


# attributes BT.CPP keeps for itself, and the port of a call that repeats its work (``model.REDO``):
# a parameter called so gets a trailing "_" as a port
RESERVED = {"name", "ID", "redo"}


def port_of(param: str) -> str:
    """The port (and blackboard entry) of a method parameter: ``name`` is ``name_``."""
    return param + "_" if param.rstrip("_") in RESERVED else param


def param_of(port: str) -> str:
    return port[:-1] if port.endswith("_") and port[:-1].rstrip("_") in RESERVED else port


class NotationError(ValueError):
    """A node name that is not in the notation (the importer adds the line)."""


# --- arguments -------------------------------------------------------------------------------
def format_arg(frame: f.Frame) -> str:
    """An argument as a port value or inside a name: ``{x}``, ``the red block``, ``block_1``."""
    if isinstance(frame, f.Param):
        return "{" + port_of(frame.name) + "}"
    if isinstance(frame, f.Ref):
        return ", ".join(frame.ids)
    if isinstance(frame, f.ObjectFrame):
        return frame.text or f"the {frame.noun}"
    if isinstance(frame, f.Anaphora):
        return format_arg(frame.resolved) if frame.resolved is not None else frame.word or "it"
    if isinstance(frame, f.Agent):
        return "you"
    if isinstance(frame, f.Speaker):
        return "me"
    if isinstance(frame, f.SetFrame):
        return f" {frame.connective} ".join(format_arg(i) for i in frame.items)
    raise NotationError(f"a {frame.type} frame is not an argument")


def pointer(text: str) -> str | None:
    """The blackboard key of ``{key}``, else None."""
    match = POINTER.match(text.strip())
    return match.group(1) if match else None


@lru_cache(maxsize=512)
def parse_description(text: str) -> f.Frame:
    """A description as the parser reads it alone; what it cannot read stays a bare noun."""
    from lingua_bt.language.parser import parse

    words = text.strip()
    result = parse(words) if words else None
    frame = result.frame if result is not None else None
    if isinstance(frame, (f.ObjectFrame, f.Anaphora, f.Agent, f.Speaker)):
        return frame
    return f.ObjectFrame(words, text=words)


def parse_arg(text: str) -> f.Frame:
    """The frame of an argument: ``{x}`` is the parameter x, anything else a description."""
    key = pointer(text)
    if key is not None:
        return f.Param(param_of(key))
    return parse_description(text)


# --- conditions ------------------------------------------------------------------------------
def format_condition(frame: f.Frame) -> str:
    """A condition frame: ``Assert("{x}", "red")``, ``Inverter(Subtree("see", "a block"))``."""
    if isinstance(frame, f.Not):
        return f"Inverter({format_condition(frame.child)})"
    if isinstance(frame, (f.Sequence, f.Selector)):
        kind = "Sequence" if isinstance(frame, f.Sequence) else "Selector"
        return f"{kind}(" + ", ".join(format_condition(c) for c in frame.children) + ")"
    if isinstance(frame, f.Assertion):
        prop = frame.property
        parts = [format_arg(frame.subject)]
        if "adjective" in prop:
            parts.append(str(prop["adjective"]))
        else:
            parts += [str(prop["preposition"]), format_arg(prop["object"])]
        inner = "Assert(" + ", ".join(map(_quote, parts)) + ")"
        return f"Inverter({inner})" if frame.negated else inner
    if isinstance(frame, f.Task):
        inner = format_task(frame)
        return f"Inverter({inner})" if frame.negated else inner
    raise NotationError(f"a {frame.type} frame is not a condition")


def format_task(task: f.Task) -> str:
    return "Subtree(" + ", ".join(_quote(p) for p in (task.name, *map(format_arg, task.args))) + ")"


def parse_condition(text: str, told: bool = False) -> f.Frame:
    """The condition frame written by ``format_condition``."""
    call = _Reader(text).whole()
    return _condition(call, told)


def parse_task(text: str) -> f.Task:
    call = _Reader(text).whole()
    if call.head != "Subtree" or not call.args or not all(isinstance(a, str) for a in call.args):
        raise NotationError('expected Subtree("task", "argument", ...)')
    label, *args = (str(a) for a in call.args)
    return f.Task(label, label.partition("_")[0], None, tuple(parse_arg(a) for a in args))


def _condition(call: _Call, told: bool) -> f.Frame:
    if call.head == "Inverter":
        inner = _condition(_only_call(call), told)
        if isinstance(inner, (f.Assertion, f.Task)):
            return _negated(inner)
        return f.Not(inner)
    if call.head in ("Sequence", "Selector"):
        parts = tuple(_condition(_as_call(a), told) for a in call.args)
        if len(parts) < 2:
            raise NotationError(f"{call.head}(...) needs two conditions or more")
        return f.Sequence(parts) if call.head == "Sequence" else f.Selector(parts)
    strings = [a for a in call.args if isinstance(a, str)]
    if len(strings) != len(call.args):
        raise NotationError(f"{call.head}(...) takes quoted words only")
    if call.head == "Assert" and len(strings) == 2:
        return f.Assertion(parse_arg(strings[0]), {"adjective": strings[1]}, told=told)
    if call.head == "Assert" and len(strings) == 3:
        prop = {"preposition": strings[1], "object": parse_arg(strings[2])}
        return f.Assertion(parse_arg(strings[0]), prop, told=told)
    if call.head == "Subtree" and strings:
        return f.Task(
            strings[0], strings[0].partition("_")[0], None, tuple(map(parse_arg, strings[1:]))
        )
    raise NotationError(
        f"{call.head}(...) is not a condition: use Assert(subject, adjective), "
        "Assert(subject, preposition, object), Subtree(sensing verb, object), Inverter(...), "
        "Sequence(...) or Selector(...)"
    )


def _negated(frame: f.Assertion | f.Task) -> f.Frame:
    from dataclasses import replace

    return replace(frame, negated=not frame.negated)


def _only_call(call: _Call) -> _Call:
    if len(call.args) != 1:
        raise NotationError(f"{call.head}(...) takes exactly one condition")
    return _as_call(call.args[0])


def _as_call(arg: str | _Call) -> _Call:
    if isinstance(arg, str):
        raise NotationError(f"expected a condition, found the words {arg!r}")
    return arg


def _quote(text: str) -> str:
    return json.dumps(text, ensure_ascii=False)


@dataclass(frozen=True)
class _Call:
    head: str
    args: tuple[str | _Call, ...]


class _Reader:
    """A reader for ``Head("word", Head(...), ...)``."""

    def __init__(self, text: str) -> None:
        self.text = text
        self.tokens: list[tuple[str, str]] = []
        pos = 0
        while pos < len(text.rstrip()):
            match = _TOKEN.match(text, pos)
            if match is None:
                raise NotationError(f"I can't read {text[pos:].strip()[:20]!r}")
            kind = match.lastgroup or ""
            self.tokens.append((kind, match.group(kind)))
            pos = match.end()
        self.at = 0

    def whole(self) -> _Call:
        call = self.call()
        if self.at != len(self.tokens):
            raise NotationError(f"unexpected {self.tokens[self.at][1]!r} after the end")
        return call

    def peek(self) -> tuple[str, str]:
        return self.tokens[self.at] if self.at < len(self.tokens) else ("", "")

    def next(self) -> tuple[str, str]:
        if self.at >= len(self.tokens):
            raise NotationError("the text ends too early")
        self.at += 1
        return self.tokens[self.at - 1]

    def call(self) -> _Call:
        kind, head = self.next()
        if kind != "name":
            raise NotationError(f"expected a name like Assert, found {head!r}")
        if self.peek() != ("punct", "("):
            raise NotationError(f'expected \'(\' after {head}, as in Assert("{{x}}", "red")')
        self.at += 1
        args: list[str | _Call] = []
        if self.peek() == ("punct", ")"):
            self.at += 1
            return _Call(head, ())
        while True:
            kind, value = self.peek()
            if kind == "string":
                self.at += 1
                args.append(json.loads(value))
            else:
                args.append(self.call())
            kind, value = self.next()
            if (kind, value) == ("punct", ")"):
                return _Call(head, tuple(args))
            if (kind, value) != ("punct", ","):
                raise NotationError(f"expected ',' or ')' in {head}(...), found {value!r}")


# --- atoms of methods (effects, preconditions) -----------------------------------------------
def format_atoms(atoms: tuple[Condition, ...] | list[Condition]) -> str:
    """``in({x}, {y}); not open(gripper)``: a method's ``?x`` is the blackboard entry ``{x}``."""
    return "; ".join(_atom(a) for a in atoms)


def _atom(atom: Condition) -> str:
    terms = ", ".join("{" + port_of(t[1:]) + "}" if t.startswith("?") else t for t in atom.terms)
    text = f"{atom.predicate}({terms})"
    return f"not {text}" if atom.negated else text


_ATOM = re.compile(r"^(not\s+)?([A-Za-z_]\w*)\(([^()]*)\)$")
_TERM = re.compile(r"^(\{[A-Za-z_]\w*\}|[A-Za-z0-9_][\w.-]*)$")


def parse_atoms(text: str) -> tuple[Condition, ...]:
    atoms = []
    for part in (p.strip() for p in text.split(";")):
        match = _ATOM.match(part)
        if match is None:
            raise NotationError(f"{part!r} is not an atom like in({{x}}, bin) or not open(gripper)")
        terms = [t.strip() for t in match.group(3).split(",") if t.strip()]
        for term in terms:
            if not _TERM.match(term):
                raise NotationError(f"{term!r} in {part!r} is not a term like {{x}} or gripper")
        lifted = tuple("?" + param_of(t[1:-1]) if t.startswith("{") else t for t in terms)
        atoms.append(Condition(match.group(2), lifted, bool(match.group(1))))
    return tuple(atoms)


# --- triggers --------------------------------------------------------------------------------
def format_wait(condition: f.Frame, key: str) -> str:
    return f"{format_condition(condition)} -> {{{key}}}"


def parse_wait(text: str) -> tuple[f.Frame, str]:
    condition, arrow, target = text.rpartition("->")
    key = pointer(target)
    if not arrow or key is None:
        raise NotationError("expected a condition, then -> {key} (where the referent goes)")
    return parse_condition(condition.strip()), key


def parse_seconds(text: str) -> float:
    try:
        seconds = float(text)
    except ValueError:
        raise NotationError(f"{text!r} is not a number of seconds") from None
    if not seconds >= 0 or seconds == float("inf"):
        raise NotationError(f"{text!r} is not a number of seconds")
    return seconds

"""What every simulated robot (domain) provides.

A domain owns a knowledge base and a simulated clock, declares its primitives once (as methods with
typed parameters, preconditions and effects, carried out by its ``Action`` classes), advances its
physics a fixed step per tick, and understands ``@`` directives of dialogue scripts.
"""

from __future__ import annotations

import shlex
from collections.abc import Callable, Sequence
from typing import Any

import py_trees

from lingua_bt.errors import UsageError
from lingua_bt.execution.clock import Clock, SimClock
from lingua_bt.memory.method import Condition, Method, Parameter
from lingua_bt.trees.actions import Action
from lingua_bt.world.kb import KnowledgeBase, TypeHierarchy

Directive = Callable[[list[str], dict[str, str]], str | None]


def primitive(
    label: str, params: str = "", pre: Sequence[str] = (), eff: Sequence[str] = (), doc: str = ""
) -> Method:
    """Declare a primitive, e.g.
    ``primitive("move_to", "target: thing", eff=["at(gripper, ?target)"])``."""
    parameters = []
    for part in (p.strip() for p in params.split(",") if p.strip()):
        name, _, type_ = part.partition(":")
        parameters.append(Parameter(name.strip(), type_.strip() or "thing"))
    return Method(
        label,
        tuple(parameters),
        tuple(Condition.parse(c) for c in pre),
        tuple(Condition.parse(c) for c in eff),
        primitive=label,
        doc=doc,
    )


class Domain:
    """Base of the simulated robots."""

    name = "domain"
    tick_seconds = 0.1  # simulated time per tick
    description = ""
    plan_axes = (0, 1)  # which coordinates of a position the map is drawn in (x, y)

    def __init__(self, clock: Clock | None = None) -> None:
        # Simulated time by default (a tick is ``tick_seconds``); any Clock, e.g. RealClock for a
        # robot in the world, can be injected: actions only ever read time from it.
        self.clock: Clock = clock if clock is not None else SimClock()
        self.kb = KnowledgeBase(TypeHierarchy(self.type_parents()))
        self.directives: dict[str, Directive] = {"advance": self._advance}
        self.build()

    # --- to implement -------------------------------------------------------------------
    def type_parents(self) -> dict[str, str]:
        return {}

    def build(self) -> None:
        """Create the initial world."""

    def primitives(self) -> list[Method]:
        return []

    def action_classes(self) -> dict[str, type[Action]]:
        return {}

    def regions(self) -> dict[str, tuple[tuple[float, float], tuple[float, float], float]]:
        """Named areas, ``name: ((cx, cy), (half_x, half_y), height)``, for pictures."""
        return {}

    def bounds(self) -> tuple[tuple[float, float], tuple[float, float]] | None:
        """The extent of the map, ``((x0, y0), (x1, y1))``, when the world has one."""
        return None

    def physics(self, dt: float) -> None:
        """Advance anything that moves by itself."""

    # --- provided -----------------------------------------------------------------------
    def action(self, primitive: str, args: Sequence[str]) -> py_trees.behaviour.Behaviour:
        cls = self.action_classes().get(primitive)
        if cls is None:
            raise KeyError(f"domain {self.name!r} has no primitive {primitive!r}")
        return cls(args)

    def step(self) -> None:
        """One tick of simulated time."""
        self.clock.advance(self.tick_seconds)
        self.physics(self.tick_seconds)

    def directive(self, line: str) -> str | None:
        """Run one ``@name arg key=value`` line; returns a note for the transcript, if any."""
        try:
            words = shlex.split(line.lstrip("@"))
        except ValueError as err:
            raise UsageError(f"Bad directive {line!r}: {err}") from None
        if not words:
            raise UsageError("Empty directive.")
        name, rest = words[0], words[1:]
        handler = self.directives.get(name)
        if handler is None:
            known = ", ".join("@" + d for d in sorted(self.directives))
            raise UsageError(
                f"Unknown directive @{name} for the {self.name} domain (known: {known})."
            )
        positional = [w for w in rest if "=" not in w]
        options = dict(w.split("=", 1) for w in rest if "=" in w)
        return handler(positional, options)

    def state(self) -> dict[str, Any]:
        """The ``--state-json`` document."""
        return {**self.kb.snapshot(), "time_s": round(self.clock.now(), 3)}

    def _advance(self, args: list[str], options: dict[str, str]) -> str | None:
        """``@advance 60s``: let simulated time pass (things that move by themselves move)."""
        if not args:
            raise UsageError("@advance needs a duration, e.g. @advance 60s")
        if not isinstance(self.clock, SimClock):
            raise UsageError("@advance only works in simulated time.")
        seconds = parse_duration(args[0])
        steps = int(seconds / self.tick_seconds)
        for _ in range(steps):
            self.step()
        return None


def parse_duration(text: str) -> float:
    units = {"ms": 0.001, "s": 1.0, "m": 60.0, "min": 60.0, "h": 3600.0}
    for suffix in sorted(units, key=len, reverse=True):
        if text.endswith(suffix):
            try:
                return float(text[: -len(suffix)]) * units[suffix]
            except ValueError:
                break
    try:
        return float(text)
    except ValueError:
        raise UsageError(f"Bad duration {text!r} (try 60s, 5min, 1h).") from None

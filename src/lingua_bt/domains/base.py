"""What every simulated robot (domain) provides.

A domain owns a knowledge base and a simulated clock, declares its primitives once (as methods with
typed parameters, preconditions and effects, carried out by its ``Action`` classes), advances its
physics a fixed step per tick, and understands ``@`` directives of dialogue scripts.
"""

from __future__ import annotations

import math
from collections.abc import Callable, Mapping, Sequence
from typing import Any

import py_trees

from lingua_bt.domains.directives import (
    Converter,
    DirectiveSpec,
    Handler,
    check_options,
    parse_duration,
    split,
)
from lingua_bt.errors import UsageError
from lingua_bt.execution.clock import Clock, SimClock
from lingua_bt.goals.derive import Vocabulary
from lingua_bt.memory.method import Condition, Method, Parameter
from lingua_bt.trees.actions import Action
from lingua_bt.world.kb import KnowledgeBase, TypeHierarchy

Directive = Callable[[list[str], dict[str, Any]], str | None]

# ``@advance`` moves time in at most this many steps, so any duration costs bounded work: past it,
# each step covers more simulated time (the tree is not ticked while time jumps, and physics only
# settles what moves by itself).
MAX_ADVANCE_STEPS = 10_000
MAX_ADVANCE_SECONDS = 366 * 24 * 3600.0  # a year at a time: longer is surely a typo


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
        # name -> DirectiveSpec; a plain handler put here takes no options
        self.directives: dict[str, DirectiveSpec | Directive] = {}
        self.add_directive("advance", self._advance, "@advance DURATION, e.g. @advance 60s")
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

    def nouns(self) -> frozenset[str]:
        """Nouns of several words this world's things are called ("milk drink"): the parser
        reads them as one noun where they are spelled out."""
        return frozenset()

    def goal_vocabulary(self) -> Vocabulary | None:
        """How requests become goals in this domain (``goals.derive``); None: this robot takes
        instructions, not goals."""
        return None

    # --- provided -----------------------------------------------------------------------
    def action(self, primitive: str, args: Sequence[str]) -> py_trees.behaviour.Behaviour:
        cls = self.action_classes().get(primitive)
        if cls is None:
            raise KeyError(f"domain {self.name!r} has no primitive {primitive!r}")
        return cls(args)

    def step(self, dt: float | None = None) -> None:
        """One tick of simulated time (``tick_seconds`` unless told)."""
        dt = self.tick_seconds if dt is None else dt
        self.clock.advance(dt)
        self.physics(dt)

    def add_directive(
        self,
        name: str,
        handler: Handler,
        usage: str,
        options: Mapping[str, Converter] | None = None,
    ) -> None:
        """Declare a directive: its handler gets the positional words and the checked options."""
        self.directives[name] = DirectiveSpec(handler, usage, dict(options or {}))

    def directive(self, line: str) -> str | None:
        """Run one ``@name arg key=value`` line; returns a note for the transcript, if any.

        Raises ``UsageError`` (naming the valid directives or options) for anything it refuses."""
        name, positional, pairs = split(line.strip())
        spec = self.directives.get(name)
        if spec is None:
            known = ", ".join("@" + d for d in sorted(self.directives))
            raise UsageError(
                f"Unknown directive @{name} for the {self.name} domain (known: {known})."
            )
        if not isinstance(spec, DirectiveSpec):
            spec = DirectiveSpec(spec, f"@{name}")
        return spec.handler(positional, check_options(name, spec, pairs))

    def state(self) -> dict[str, Any]:
        """The ``--state-json`` document."""
        return {**self.kb.snapshot(), "time_s": round(self.clock.now(), 3)}

    def _advance(self, args: list[str], options: dict[str, Any]) -> str | None:
        """``@advance 60s``: let simulated time pass (things that move by themselves move).

        Bounded work whatever the duration: at most ``MAX_ADVANCE_STEPS`` physics steps."""
        if len(args) != 1:
            raise UsageError("Usage: @advance DURATION, e.g. @advance 60s")
        if not isinstance(self.clock, SimClock):
            raise UsageError("@advance only works in simulated time.")
        seconds = parse_duration(args[0])
        if seconds > MAX_ADVANCE_SECONDS:
            raise UsageError(
                f"@advance {args[0]} is too long: at most {MAX_ADVANCE_SECONDS / 86400:.0f} "
                "days at a time."
            )
        steps = math.ceil(seconds / self.tick_seconds - 1e-9)
        if steps <= 0:
            return None
        count = min(steps, MAX_ADVANCE_STEPS)
        for _ in range(count):
            self.step(seconds / count)
        return None

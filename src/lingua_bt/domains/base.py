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
from py_trees.common import Status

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
from lingua_bt.memory.method import Condition, ConditionalEffect, Method, Parameter
from lingua_bt.planning.search import Searcher
from lingua_bt.trees.actions import Action
from lingua_bt.world.kb import KnowledgeBase, Thing, TypeHierarchy

Directive = Callable[[list[str], dict[str, Any]], str | None]

# ``@advance`` moves time in at most this many steps, so any duration costs bounded work: past it,
# each step covers more simulated time (the tree is not ticked while time jumps, and physics only
# settles what moves by itself).
MAX_ADVANCE_STEPS = 10_000
MAX_ADVANCE_SECONDS = 366 * 24 * 3600.0  # a year at a time: longer is surely a typo

# Words that pick a thing by where it is: (what is compared, 1 for the smallest first: the
# leftmost, the nearest; -1 for the largest first).
POSITIONS = {
    "left": ("side", 1),
    "leftmost": ("side", 1),
    "right": ("side", -1),
    "rightmost": ("side", -1),
    "middle": ("middle", 1),
    "near": ("distance", 1),
    "nearest": ("distance", 1),
    "close": ("distance", 1),
    "closest": ("distance", 1),
    "far": ("distance", -1),
    "farthest": ("distance", -1),
    "furthest": ("distance", -1),
}


def primitive(
    label: str,
    params: str = "",
    pre: Sequence[str] = (),
    eff: Sequence[str] = (),
    doc: str = "",
    when: Sequence[ConditionalEffect] = (),
) -> Method:
    """Declare a primitive, e.g.
    ``primitive("move_to", "target: thing", eff=["at(gripper, ?target)"])``; ``when`` lists its
    conditional effects (see ``when``)."""
    return Method(
        label,
        parameters(params),
        tuple(Condition.parse(c) for c in pre),
        tuple(Condition.parse(c) for c in eff),
        primitive=label,
        doc=doc,
        conditional_effects=tuple(when),
    )


WAIT_SECONDS = 1.0  # one "wait": a moment; "wait for 2 minutes" / "wait until ..." repeat it


def wait_primitive() -> Method:
    """The primitive every moving robot shares: do nothing for a moment."""
    return primitive("wait", doc=f"Do nothing for {WAIT_SECONDS:g} s (repeated by 'for'/'until').")


class Wait(Action):
    """``wait``: RUNNING until ``WAIT_SECONDS`` of the clock have passed, then SUCCESS."""

    primitive = "wait"
    rerunnable = True

    def start(self) -> None:
        self.began = self.rt.clock.now()

    def step(self) -> Status:
        done = self.rt.clock.now() - self.began >= WAIT_SECONDS
        return Status.SUCCESS if done else Status.RUNNING


SHARED_ACTIONS: dict[str, type[Action]] = {"wait": Wait}


def parameters(text: str) -> tuple[Parameter, ...]:
    """``"g: gripper, b: block"`` to typed parameters."""
    out = []
    for part in (p.strip() for p in text.split(",") if p.strip()):
        name, _, type_ = part.partition(":")
        out.append(Parameter(name.strip(), type_.strip() or "thing"))
    return tuple(out)


def when(conditions: str, effects: str, forall: str = "") -> ConditionalEffect:
    """A conditional effect of a primitive, e.g. opening the gripper drops what it holds into the
    container below: ``when("holding(?g, ?b), at(?g, ?c)", "in(?b, ?c)", "b: block,
    c: container")`` (``forall`` types the variables that are not parameters)."""
    return ConditionalEffect(
        Condition.parse_all(conditions), Condition.parse_all(effects), parameters(forall)
    )


class Domain:
    """Base of the simulated robots."""

    name = "domain"
    tick_seconds = 0.1  # simulated time per tick
    description = ""
    plan_axes = (0, 1)  # which coordinates of a position the map is drawn in (x, y)
    # Where the person believes things are may not be where they are (the household's homes are
    # not laid out as the people who spoke saw them): a thing said to be somewhere it is not is
    # then looked for anywhere, and the robot says so (``Session``). Elsewhere "the block on the
    # table", with none there, is a thing the robot cannot see.
    places_may_be_stale = False
    # The world's files may not record what people see (the household's homes have no colours
    # or sizes): a word the world cannot check is dropped from a description that matches
    # nothing, and the robot says so (``dialogue.loosening``); ``kind_words`` are always kept.
    ignores_uncheckable_words = False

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

    def planner(self) -> Searcher | None:
        """What repairs unmet preconditions here (the session installs it); None: the built-in
        ``planning.Planner``. A domain whose problems can outgrow it offers another here."""
        return None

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

    def kind_words(self) -> frozenset[str]:
        """Words this domain tells its kinds apart by ("left" of the fridge's left door): never
        dropped as a word it cannot check (``ignores_uncheckable_words``), so "the right door"
        is never the left one, and "the instant ramen" never the plain ramen."""
        return frozenset()

    def goal_vocabulary(self) -> Vocabulary | None:
        """How requests become goals in this domain (``goals.derive``); None: this robot takes
        instructions, not goals."""
        return None

    def viewpoint(self) -> str | None:
        """The thing distances are measured from ("the nearest block"), if any."""
        return None

    def facing(self) -> tuple[float, float] | None:
        """The direction the robot looks in on the map, when "left" and "right" mean something."""
        return None

    def taught(self) -> list[Thing]:
        """Things the person added to this world (named places), to keep beside the methods."""
        return []

    def restore(self, things: Sequence[Thing]) -> None:
        """Bring back things the person taught in an earlier session."""

    # --- provided -----------------------------------------------------------------------
    def action(self, primitive: str, args: Sequence[str]) -> py_trees.behaviour.Behaviour:
        cls = self.action_classes().get(primitive) or SHARED_ACTIONS.get(primitive)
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

    def stand_in(self, thing: str) -> str | None:
        """What acts for ``thing`` where no method takes it, if anything does (the household: a
        content, "add the ramen to the water", stands for what holds it). None: nothing."""
        return None

    def arrange(self, word: str, ids: Sequence[str]) -> list[str] | None:
        """``ids`` in the order ``word`` picks them ("left": the leftmost first), or None when the
        word says nothing about position in this world (no viewpoint, or not a position word)."""
        how = POSITIONS.get(word)
        if how is None or any(i not in self.kb for i in ids):
            return None
        kind, sign = how
        viewer, facing = self.viewpoint(), self.facing()
        if kind == "distance" and viewer is not None:
            vx, vy, vz = self.kb[viewer].position
            return sorted(ids, key=lambda i: sign * math.dist((vx, vy, vz), self.kb[i].position))
        if kind in ("side", "middle") and facing is not None:
            fx, fy = facing  # to the right of the facing direction is (fy, -fx)

            def rightwards(i: str) -> float:
                x, y, _ = self.kb[i].position
                return x * fy - y * fx

            ordered = sorted(ids, key=lambda i: sign * rightwards(i))
            if kind == "middle":
                if len(ordered) % 2 == 0:
                    return None  # no middle one
                ordered.insert(0, ordered.pop(len(ordered) // 2))
            return ordered
        return None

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

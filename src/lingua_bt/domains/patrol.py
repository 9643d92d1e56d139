"""The mobile robot (the paper's Adept Guiabot): driving between places the person has named.

World (metres): a flat 10 × 10 m map, the robot's pose, and named places. "this is the kitchen" is
the primitive ``is(x: spot, name: name)``: "kitchen" fills a ``name`` parameter, so it is passed on
as a new id rather than grounded (there is no kitchen yet). It stores the robot's current position
under the name, as a new ``place``, and answers "OK, this is the kitchen."; moving a known place or
renaming one is asked first (``NamePlace``). Named places are what the person taught this world:
``taught()`` lists them to be kept beside the methods, ``restore()`` brings them back. "this" /
"here" is a ``spot`` thing that always stands where the robot is, so it grounds like any other
noun. ``drive_to(place)`` is a timed motion at a fixed speed (several ticks, cancellable: the robot
stops where it is). Relations come from geometry: ``at(robot, x)`` holds within ``AT_RADIUS`` of x,
``reachable(x)`` for anything inside the map.

Events: ``reaching(robot, place)`` each time the robot comes within ``AT_RADIUS`` of a named
place (driving past it counts: "patrol until you reach the hallway"), ``leaving(robot, place)``
when it moves away from one.

Directives: ``@place robot X Y`` (the robot was pushed there by hand; also ``@place <thing> X Y``),
``@advance 60s``. One tick is one simulated second, so "patrol for 30 minutes" takes 1800 ticks.
"""

from __future__ import annotations

import math
from collections.abc import Callable, Sequence
from typing import Any

from py_trees.common import Status

from lingua_bt import messages
from lingua_bt.domains.base import Domain, primitive, wait_primitive
from lingua_bt.domains.directives import coordinate
from lingua_bt.errors import UsageError
from lingua_bt.memory.method import Method
from lingua_bt.trees.actions import Action
from lingua_bt.trees.disambiguate import YesNo
from lingua_bt.world.kb import KnowledgeBase, Thing

SPEED = 0.5  # m/s
AT_RADIUS = 0.25  # m
MAP_SIZE = 10.0  # the map is [0, MAP_SIZE] in x and y


def distance(kb: KnowledgeBase, a: str, b: str) -> float:
    (ax, ay, _), (bx, by, _) = kb[a].position, kb[b].position
    return math.hypot(ax - bx, ay - by)


def in_map(x: float, y: float) -> bool:
    return 0.0 <= x <= MAP_SIZE and 0.0 <= y <= MAP_SIZE


class Patrol(Domain):
    name = "patrol"
    tick_seconds = 1.0
    description = "a mobile robot on a 10 × 10 m map that drives between places you name"

    def type_parents(self) -> dict[str, str]:
        return {"robot": "thing", "location": "thing", "place": "location", "spot": "thing"}

    def bounds(self) -> tuple[tuple[float, float], tuple[float, float]]:
        return (0.0, 0.0), (MAP_SIZE, MAP_SIZE)

    def build(self) -> None:
        kb = self.kb
        kb.add(Thing("robot", "robot", {"moving": False}, (1.0, 1.0, 0.0)))
        kb.add(Thing("here", "spot", position=(1.0, 1.0, 0.0), names=("this", "here")))
        kb.register_relation("at", _at, pure=True)  # both read only the knowledge base
        kb.register_relation(
            "reachable",
            lambda kb, a, b: (
                b is None
                and a in kb
                and kb.types.is_a(kb[a].type, "location")
                and in_map(*kb[a].position[:2])
            ),
            pure=True,
        )
        kb.events.declare("reaching", "the robot arrives at a place")
        kb.events.declare("leaving", "the robot moves away from a place")
        self._near: set[str] = set()  # the places the robot was at after the last step
        self._known: set[str] = set()  # the places that existed then
        self._last_position: tuple[float, float] | None = None
        self.add_directive("place", self._place, "@place <thing> X Y, e.g. @place robot 2 4.8")

    def primitives(self) -> list[Method]:
        return [
            primitive(
                "is",
                "x: spot, name: name",
                doc="Name the robot's current position: 'this is the kitchen'.",
            ),
            primitive(
                "drive_to",
                "target: location",
                pre=self.drive_preconditions(),
                eff=["at(robot, ?target)"],
                doc="Drive to a place at a fixed speed.",
            ),
            primitive("stop", doc="Stop moving."),
            wait_primitive(),
        ]

    def drive_preconditions(self) -> list[str]:
        return ["reachable(?target)"]

    def action_classes(self) -> dict[str, type[Action]]:
        return {"is": NamePlace, "drive_to": DriveTo, "stop": Stop}

    def physics(self, dt: float) -> None:
        self.kb["here"].position = self.kb["robot"].position  # "this" is wherever the robot is
        self._record_moves()

    def _record_moves(self) -> None:
        """Log arriving at and leaving places along the stretch driven since the last step, so
        a place passed within one step still counts (a place named where the robot stands is
        not an arrival: the robot was already there)."""
        kb = self.kb
        here = kb["robot"].position[:2]
        start = self._last_position or here
        now = self.clock.now()
        places = kb.things("location")
        near = set()
        for place in places:
            passed = _segment_distance(place.position[:2], start, here) <= AT_RADIUS
            at_end = kb.holds("at", "robot", place.id)
            if at_end:
                near.add(place.id)
            if place.id not in self._known:
                continue
            if (passed or at_end) and place.id not in self._near:
                kb.events.record("reaching", "robot", place.id, time_s=now)
            if (place.id in self._near or passed) and not at_end:
                kb.events.record("leaving", "robot", place.id, time_s=now)
        self._near, self._known = near, {p.id for p in places}
        self._last_position = here

    def viewpoint(self) -> str:
        return "robot"  # "the nearest place"; the map has no left or right

    def taught(self) -> list[Thing]:
        return list(self.kb.things("place"))

    def restore(self, things: Sequence[Thing]) -> None:
        for thing in things:
            if thing.type == "place" and thing.id not in self.kb:
                self.kb.add(thing)

    def _place(self, args: list[str], options: dict[str, Any]) -> str | None:
        """``@place robot 2 4.8``: something was moved there by hand."""
        if len(args) != 3:
            raise UsageError("Usage: @place <thing> X Y, e.g. @place robot 2 4.8")
        thing_id, xs, ys = args
        if thing_id not in self.kb:
            known = ", ".join(t.id for t in self.kb.things() if t.id != "here")
            raise UsageError(f"@place: there is no {thing_id!r} (known: {known}).")
        try:
            x, y = coordinate(xs), coordinate(ys)
        except ValueError as err:
            raise UsageError(
                f"@place: bad position {xs} {ys}: {err} (try @place robot 2 4.8)."
            ) from None
        self.kb[thing_id].position = (x, y, 0.0)
        self._last_position = None  # carried there: it did not drive past anything
        self.physics(0.0)
        return None


def _segment_distance(
    point: tuple[float, ...], a: tuple[float, ...], b: tuple[float, ...]
) -> float:
    """How close the straight stretch from ``a`` to ``b`` comes to ``point`` (2-D)."""
    (px, py), (ax, ay), (bx, by) = point[:2], a[:2], b[:2]
    dx, dy = bx - ax, by - ay
    length2 = dx * dx + dy * dy
    t = 0.0 if length2 == 0 else max(0.0, min(1.0, ((px - ax) * dx + (py - ay) * dy) / length2))
    return math.hypot(px - (ax + t * dx), py - (ay + t * dy))


def _at(kb: KnowledgeBase, a: str, b: str | None) -> bool:
    return (
        a == "robot"
        and b is not None
        and b in kb
        and b != "here"
        and kb.types.is_a(kb[b].type, "location")
        and distance(kb, a, b) <= AT_RADIUS
    )


class NamePlace(Action):
    """``is(this, kitchen)``: the robot's position becomes the place of that name, and it says so
    ("OK, this is the kitchen."). A name that is already a place elsewhere, or a spot that already
    has another name, is changed only once the person agrees (``Runtime.hooks["ask"]``: "I know
    the kitchen already, somewhere else. Shall I move it here?"); without a dialogue to ask, the
    place is moved. What is named is reported to ``Runtime.hooks["remember"]`` to be kept."""

    primitive = "is"
    rerunnable = True  # ``start`` sets up each run (so for the others below)

    def start(self) -> None:
        self.asked: YesNo | None = None
        self.change: Callable[[], str] | None = None
        self.unchanged = ""  # what to say when the person says no

    def step(self) -> Status:
        kb, name = self.rt.kb, self.args[-1]
        if self.asked is not None:
            if self.asked.answer is None:
                return Status.RUNNING  # waiting for yes or no
            self.rt.say(self.change() if self.asked.answer and self.change else self.unchanged)
            return Status.SUCCESS
        existing = kb.get(name)
        if existing is not None and not kb.types.is_a(existing.type, "place"):
            return self.fail(f"The {existing.describe()} is not a place I can move.")
        here = kb["robot"].position
        other = next((t for t in self.places() if t.id != name and _near(t.position, here)), None)
        if existing is not None and not _near(existing.position, here):
            kept = messages.place_kept(_spoken(name))
            return self.confirm(messages.move_place(_spoken(name)), self.move, kept)
        if existing is None and other is not None:
            old = other.id
            question = messages.rename_place(_spoken(old), _spoken(name))
            return self.confirm(question, lambda: self.rename(old), messages.place_kept(old))
        if existing is None:
            self.add(name, here)
        self.rt.say(messages.named_place(_spoken(name)))
        return Status.SUCCESS

    def confirm(self, question: str, change: Callable[[], str], unchanged: str) -> Status:
        ask = self.rt.hooks.get("ask")
        if ask is None:
            self.rt.say(change())
            return Status.SUCCESS
        self.change, self.unchanged, self.asked = change, unchanged, ask(question)
        return Status.RUNNING

    def places(self) -> list[Thing]:
        return self.rt.kb.things("place")

    def add(self, name: str, position: tuple[float, float, float]) -> None:
        spoken = _spoken(name)  # "living room" is the place living_room
        names = (spoken,) if spoken != name else ()
        self.rt.kb.add(Thing(name, "place", position=position, names=names))
        self.remember(name)

    def move(self) -> str:
        name = self.args[-1]
        self.rt.kb[name].position = self.rt.kb["robot"].position
        self.remember(name)
        return messages.place_moved(_spoken(name))

    def rename(self, old: str) -> str:
        name = self.args[-1]
        position = self.rt.kb[old].position
        self.rt.kb.remove(old)
        self.add(name, position)
        self.remember(old)
        return messages.named_place(_spoken(name))

    def remember(self, name: str) -> None:
        hook = self.rt.hooks.get("remember")
        if hook is not None:
            hook("place", name)

    def cancel(self) -> None:
        if self.asked is not None and self.asked.answer is None:
            self.asked.cancel()


def _spoken(name: str) -> str:
    return name.replace("_", " ")


def _near(a: tuple[float, float, float], b: tuple[float, float, float]) -> bool:
    return math.hypot(a[0] - b[0], a[1] - b[1]) <= AT_RADIUS


class DriveTo(Action):
    """Drive straight to a location at ``SPEED``; RUNNING until within reach."""

    primitive = "drive_to"
    rerunnable = True

    def __init__(self, args: Sequence[str] = (), name: str | None = None) -> None:
        super().__init__(args, name)
        self.last = 0.0

    @property
    def robot(self) -> Thing:
        return self.rt.kb["robot"]

    def start(self) -> None:
        self.last = self.rt.clock.now()
        self.robot.attributes["moving"] = True

    def blocked(self) -> str:
        """Why the robot cannot move now ("" when it can); the bell robot checks its brakes."""
        return ""

    def step(self) -> Status:
        kb, target = self.rt.kb, self.args[-1]
        if target not in kb:
            return self.stopped(self.fail(f"I don't know where the {target} is any more."))
        why = self.blocked()
        if why:
            return self.stopped(self.fail(why))
        now = self.rt.clock.now()
        budget, self.last = SPEED * (now - self.last), now
        (x, y, z), (tx, ty, _) = self.robot.position, kb[target].position
        if not in_map(tx, ty):
            return self.stopped(self.fail(f"The {kb[target].describe()} is off my map."))
        gap = math.hypot(tx - x, ty - y)
        if gap <= budget or gap < 1e-9:
            self.robot.position = (tx, ty, z)
            return self.stopped(Status.SUCCESS)
        f = budget / gap
        self.robot.position = (x + (tx - x) * f, y + (ty - y) * f, z)
        kb["here"].position = self.robot.position
        return Status.RUNNING

    def stopped(self, status: Status) -> Status:
        self.robot.attributes["moving"] = False
        self.rt.kb["here"].position = self.robot.position
        return status

    def cancel(self) -> None:
        self.robot.attributes["moving"] = False


class Stop(Action):
    primitive = "stop"
    rerunnable = True

    def step(self) -> Status:
        self.rt.kb["robot"].attributes["moving"] = False
        return Status.SUCCESS

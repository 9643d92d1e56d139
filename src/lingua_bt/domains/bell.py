"""The turtlebot of the paper's Stage simulation: brakes, a bell, and preconditions to repair.

The patrol robot's map and driving, plus brakes (locked at the start) and a bell at a known
position. ``drive_to`` requires ``not locked(brakes)``; ``unlock(brakes)`` and ``lock(brakes)`` are
slow actuators (``BRAKE_SECONDS`` of simulated time); ``ring(bell)`` needs ``at(robot, bell)``.
Told only "ring the bell", the robot must plan ``unlock(brakes)`` then ``drive_to(bell)`` itself.

States and events of the bell ("the bell rings" is an event, "is ringing" / "has rung" states):
each ring is a ``ringing(bell)`` event and a ``hearing(robot, bell)`` event ("when you hear the
bell"); the state ``ringing(bell)`` holds for ``RINGING_SECONDS`` after a ring, ``rung(bell)`` from
the first ring on (the state JSON shows ``["rung", "bell"]``; the attribute ``rings`` counts them).

Directives: ``@place robot|bell X Y`` (a bell off the map, e.g. ``@place bell 30 30``, cannot be
reached), ``@unlock brakes`` / ``@lock brakes`` (set by hand, at once), ``@jam brakes`` (the brakes
will not unlock any more), ``@advance 60s``.
"""

from __future__ import annotations

from typing import Any

from py_trees.common import Status

from lingua_bt.domains.base import primitive
from lingua_bt.domains.patrol import DriveTo, Patrol
from lingua_bt.errors import UsageError
from lingua_bt.memory.method import Method
from lingua_bt.trees.actions import Action
from lingua_bt.world.kb import KnowledgeBase, Thing

BRAKE_SECONDS = 3.0
RINGING_SECONDS = 3.0  # how long "the bell is ringing" stays true after a ring
BELL_POSITION = (6.0, 5.0, 0.0)


class Bell(Patrol):
    name = "bell"
    tick_seconds = 0.5
    description = "a small robot with brakes (locked) that can drive to a bell and ring it"

    def type_parents(self) -> dict[str, str]:
        return {
            **super().type_parents(),
            "brakes": "thing",
            "fixture": "location",
            "bell": "fixture",
        }

    def build(self) -> None:
        super().build()
        kb = self.kb
        kb.add(Thing("brakes", "brakes", {"locked": True, "jammed": False}))
        kb.assert_fact("of", "brakes", "robot")  # "your brakes"
        kb.add(Thing("bell", "bell", {"rings": 0, "rang_at": None}, BELL_POSITION))
        kb.register_relation(
            "locked",
            lambda kb, a, b: b is None and a in kb and kb[a].attributes.get("locked") is True,
            pure=True,
        )
        kb.register_relation(
            "rung",
            lambda kb, a, b: b is None and a in kb and kb[a].attributes.get("rings", 0) > 0,
            pure=True,
        )
        kb.register_relation("ringing", self._ringing)  # reads the clock: volatile
        kb.events.declare("ringing", "the bell rings")
        kb.events.declare("hearing", "the robot hears the bell")
        for name in ("lock", "unlock", "jam"):
            self.add_directive(name, self._brakes_directive(name), f"@{name} brakes")

    def primitives(self) -> list[Method]:
        return [
            *super().primitives(),
            primitive(
                "unlock",
                "b: brakes",
                eff=["not locked(?b)"],
                doc="Release the brakes (takes a few seconds).",
            ),
            primitive(
                "lock",
                "b: brakes",
                eff=["locked(?b)"],
                doc="Apply the brakes (takes a few seconds).",
            ),
            primitive(
                "ring",
                "b: bell",
                pre=["at(robot, ?b)"],
                eff=["rung(?b)"],
                doc="Ring the bell (the robot must be at it).",
            ),
        ]

    def drive_preconditions(self) -> list[str]:
        return [*super().drive_preconditions(), "not locked(brakes)"]

    def action_classes(self) -> dict[str, type[Action]]:
        return {
            **super().action_classes(),
            "drive_to": BrakedDrive,
            "unlock": Unlock,
            "lock": Lock,
            "ring": Ring,
        }

    def _ringing(self, kb: KnowledgeBase, a: str, b: str | None) -> bool:
        rang_at = kb[a].attributes.get("rang_at") if b is None else None
        return rang_at is not None and self.clock.now() - rang_at <= RINGING_SECONDS + 1e-9

    def _brakes_directive(self, name: str):  # type: ignore[no-untyped-def]
        def handler(args: list[str], options: dict[str, Any]) -> str | None:
            if args != ["brakes"]:
                raise UsageError(f"Usage: @{name} brakes")
            brakes = self.kb["brakes"].attributes
            if name == "jam":
                brakes["jammed"] = True
                return "(the brakes are jammed)"
            brakes["locked"] = name == "lock"
            return f"(the brakes are {name}ed by hand)"

        return handler


class BrakedDrive(DriveTo):
    """Driving, which the brakes prevent."""

    def blocked(self) -> str:
        return "my brakes are locked" if self.rt.kb.holds("locked", "brakes") else ""


class _Brakes(Action):
    """A slow actuator: RUNNING for ``BRAKE_SECONDS`` of simulated time, then done (or stuck)."""

    locks = True
    rerunnable = True  # ``start`` sets up each run

    def start(self) -> None:
        self.until = self.rt.clock.now() + BRAKE_SECONDS

    def step(self) -> Status:
        if self.rt.clock.now() < self.until - 1e-9:
            return Status.RUNNING
        brakes = self.rt.kb[self.args[0]].attributes
        if brakes.get("jammed"):
            return self.fail(f"the brakes won't {self.primitive}")
        brakes["locked"] = self.locks
        return Status.SUCCESS


class Unlock(_Brakes):
    primitive = "unlock"
    locks = False


class Lock(_Brakes):
    primitive = "lock"
    locks = True


class Ring(Action):
    primitive = "ring"
    rerunnable = True

    def step(self) -> Status:
        kb = self.rt.kb
        if not kb.holds("at", "robot", self.args[0]):
            return self.fail(f"I can't reach the {kb[self.args[0]].describe()} from here")
        bell, now = kb[self.args[0]], self.rt.clock.now()
        bell.attributes["rings"] += 1
        bell.attributes["rang_at"] = now
        kb.events.record("ringing", bell.id, time_s=now)
        kb.events.record("hearing", "robot", bell.id, time_s=now)
        return Status.SUCCESS

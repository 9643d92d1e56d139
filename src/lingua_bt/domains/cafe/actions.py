"""The café robot's primitives: multi-tick, cancellable, reading time only from the clock.

Each action checks what it needs when it finishes (the world may have changed while it worked)
and fails with a sentence when it cannot; ``cancel`` leaves the world as it was, except driving,
which stops where the robot is.
"""

from __future__ import annotations

import math
from collections.abc import Sequence

from py_trees.common import Status

from lingua_bt.trees.actions import Action
from lingua_bt.world.kb import Fact, KnowledgeBase, Position, Thing

SPEED = 1.0  # m/s
NEAR = 1.0  # m: RobotNear_X holds within this distance of X
ROBOT = "robot"


def stored(kb: KnowledgeBase, predicate: str) -> list[Fact]:
    """The facts of one of the café's stored predicates (On, Holding...) that hold now."""
    return sorted(kb.facts_of(predicate) or [])


def distance(kb: KnowledgeBase, a: str, b: str) -> float:
    (ax, ay, _), (bx, by, _) = kb[a].position, kb[b].position
    return math.hypot(ax - bx, ay - by)


def near(kb: KnowledgeBase, thing: str) -> bool:
    """RobotNear: within ``NEAR`` of a thing; the floor is wherever the robot is."""
    if thing not in kb or thing == ROBOT:
        return False
    return kb[thing].attributes.get("everywhere") is True or distance(kb, ROBOT, thing) <= NEAR


class CafeAction(Action):
    """A primitive of the café: its arguments are spec names (object ids)."""

    def name_of(self, thing: str) -> str:
        t = self.rt.kb.get(thing)
        return t.describe() if t is not None else thing


class DriveTo(CafeAction):
    """Drive straight to a thing at ``SPEED``: RUNNING until there; cancelled, it stops."""

    primitive = "drive_to"

    def __init__(self, args: Sequence[str] = (), name: str | None = None) -> None:
        super().__init__(args, name)
        self.last = 0.0

    @property
    def robot(self) -> Thing:
        return self.rt.kb[ROBOT]

    def start(self) -> None:
        self.last = self.rt.clock.now()
        self.robot.attributes["moving"] = True

    def step(self) -> Status:
        kb, target = self.rt.kb, self.args[0]
        if target not in kb:
            return self.stopped(self.fail(f"I don't know where the {target} is."))
        if kb[target].attributes.get("everywhere") is True:  # the floor: already there
            return self.stopped(Status.SUCCESS)
        now = self.rt.clock.now()
        budget, self.last = SPEED * (now - self.last), now
        (x, y, z), (tx, ty, _) = self.robot.position, kb[target].position
        gap = math.hypot(tx - x, ty - y)
        if gap <= budget or gap < 1e-9:
            self.robot.position = (tx, ty, z)
            return self.stopped(Status.SUCCESS)
        f = budget / gap
        self.robot.position = (x + (tx - x) * f, y + (ty - y) * f, z)
        return Status.RUNNING

    def stopped(self, status: Status) -> Status:
        self.robot.attributes["moving"] = False
        return status

    def cancel(self) -> None:
        self.robot.attributes["moving"] = False


class Timed(CafeAction):
    """Work that takes ``seconds`` of simulated time, then ``finish`` checks and changes the
    world. Cancelled before then, nothing changes."""

    seconds = 1.0

    def start(self) -> None:
        self.until = self.rt.clock.now() + self.seconds

    def step(self) -> Status:
        if self.rt.clock.now() < self.until - 1e-9:
            return Status.RUNNING
        return self.finish()

    def finish(self) -> Status:
        return Status.SUCCESS

    def out_of_reach(self, thing: str) -> Status | None:
        if near(self.rt.kb, thing):
            return None
        return self.fail(f"I can't reach the {self.name_of(thing)} from here.")


class PickUp(Timed):
    primitive = "pick_up"
    seconds = 1.0

    def finish(self) -> Status:
        kb, item = self.rt.kb, self.args[0]
        if not kb.holds("Exists", item):
            return self.fail(f"There is no {self.name_of(item)} yet.")
        if kb.holds("Holding", item):
            return Status.SUCCESS
        problem = self.out_of_reach(item)
        if problem is not None:
            return problem
        for fact in [f for f in stored(kb, "On") if f[1] == item]:
            kb.retract_fact(*fact)
        kb.assert_fact("Holding", item)
        kb[item].position = kb[ROBOT].position
        return Status.SUCCESS


class PutOn(Timed):
    primitive = "put_on"
    seconds = 1.0

    def finish(self) -> Status:
        kb, (item, place) = self.rt.kb, self.args[:2]
        if not kb.holds("Holding", item):
            return self.fail(f"I'm not holding the {self.name_of(item)}.")
        problem = self.out_of_reach(place)
        if problem is not None:
            return problem
        kb.retract_fact("Holding", item)
        set_on(kb, item, place)
        return Status.SUCCESS


def set_on(kb: KnowledgeBase, item: str, place: str) -> None:
    """Put an item on a place: the fact, and a free spot of the place for the picture."""
    for fact in [f for f in stored(kb, "On") if f[1] == item]:
        kb.retract_fact(*fact)
    kb.assert_fact("On", item, place)
    kb[item].position = slot(kb, place, sum(1 for f in stored(kb, "On") if f[2] == place) - 1)


def slot(kb: KnowledgeBase, place: str, index: int) -> Position:
    """The ``index``-th spot of a place: a ring of spots within half a metre of its centre."""
    x, y, z = kb[place].position
    angle = index * 2.399963  # the golden angle: spots spread evenly however many there are
    radius = 0.15 + 0.35 * ((index % 7) / 6)
    return (round(x + radius * math.cos(angle), 3), round(y + radius * math.sin(angle), 3), z)


class Make(Timed):
    primitive = "make"
    seconds = 4.0

    def finish(self) -> Status:
        kb, item = self.rt.kb, self.args[0]
        station = kb[item].attributes.get("made_at")
        if station is None:
            return self.fail(f"I don't know how to make {self.name_of(item)}.")
        problem = self.out_of_reach(station)
        if problem is not None:
            return problem
        kb.assert_fact("Exists", item)
        if not kb.holds("Holding", item):
            set_on(kb, item, station)
        return Status.SUCCESS


class SetFact(Timed):
    """Switching, the curtain, the temperature: a fact set (or cleared) after a while."""

    predicate = ""
    value = True

    def finish(self) -> Status:
        fact = (self.predicate, self.args[0])
        if self.value:
            self.rt.kb.assert_fact(*fact)
        else:
            self.rt.kb.retract_fact(*fact)
        return Status.SUCCESS


class TurnOn(SetFact):
    primitive, predicate, value, seconds = "turn_on", "Active", True, 0.5


class TurnOff(SetFact):
    primitive, predicate, value, seconds = "turn_off", "Active", False, 0.5


class TurnDown(SetFact):
    primitive, predicate, value, seconds = "turn_down", "Low", True, 1.0


class TurnUp(SetFact):
    primitive, predicate, value, seconds = "turn_up", "Low", False, 1.0


class Close(SetFact):
    primitive, predicate, value, seconds = "close", "Closed", True, 2.0


class Open(SetFact):
    primitive, predicate, value, seconds = "open", "Closed", False, 2.0


class Clean(SetFact):
    primitive, predicate, value, seconds = "clean", "IsClean", True, 4.0

    def finish(self) -> Status:
        problem = self.out_of_reach(self.args[0])
        return problem if problem is not None else super().finish()


class Stop(CafeAction):
    primitive = "stop"

    def step(self) -> Status:
        self.rt.kb[ROBOT].attributes["moving"] = False
        return Status.SUCCESS


ACTIONS: dict[str, type[Action]] = {
    cls.primitive: cls
    for cls in (
        DriveTo,
        PickUp,
        PutOn,
        Make,
        TurnOn,
        TurnOff,
        TurnDown,
        TurnUp,
        Close,
        Open,
        Clean,
        Stop,
    )
}

"""The tabletop arm (the paper's Franka Panda): sorting coloured blocks.

World (metres): a table (also called "home") centred at the origin, a bin and a box beside it, a
gripper above the table, and blocks spawned on the table by ``@spawn block color=red on=table``.
Motion is simulated at a fixed speed, so a move takes several ticks; relations come from geometry:
``on(x, table)`` and ``in(x, bin|box)`` are region tests (the arm looks along +x, so the bin is on
its left, +y, and the box on its right; "the nearest block" is nearest the gripper), ``visible(x)``
holds for a block on the table while the arm stands still, ``holding(gripper, x)`` and
``empty(gripper)`` follow the grasp (a held block moves with the gripper at once, so "at the block"
stays true while it is carried).
Every relation reads only the knowledge base, so all are registered ``pure``.

Events: ``appearing(block)`` when a block is spawned ("every time a block appears ...").
"""

from __future__ import annotations

import math
from collections.abc import Sequence
from typing import Any

from py_trees.common import Status

from lingua_bt import messages
from lingua_bt.domains.base import Domain, primitive, wait_primitive, when
from lingua_bt.domains.directives import choice, point, word
from lingua_bt.errors import UsageError
from lingua_bt.memory.method import Method
from lingua_bt.trees.actions import Action
from lingua_bt.world.kb import KnowledgeBase, Position, Thing

SPEED = 0.5  # m/s
GRASP_TICKS = 3
HOVER = 0.3  # height of the gripper above a target
REGIONS = {  # centre (x, y), half-size (x, y), surface height
    "table": ((0.0, 0.0), (0.5, 0.4), 0.0),
    "bin": ((0.9, 0.35), (0.15, 0.15), -0.2),
    "box": ((0.9, -0.35), (0.15, 0.15), -0.1),
}


class Tabletop(Domain):
    name = "tabletop"
    description = "a robot arm at a table with a bin and a box, sorting coloured blocks"

    def type_parents(self) -> dict[str, str]:
        return {
            "object": "thing",
            "block": "object",
            "place": "thing",
            "container": "place",
            "surface": "place",
            "bin": "container",
            "box": "container",
            "table": "surface",
            "gripper": "thing",
            "robot": "thing",
        }

    def build(self) -> None:
        kb = self.kb
        kb.add(Thing("table", "table", position=(0.0, 0.0, 0.0), names=("home",)))
        kb.add(Thing("bin", "bin", position=(0.9, 0.35, -0.2)))
        kb.add(Thing("box", "box", position=(0.9, -0.35, -0.1)))
        kb.add(
            Thing(
                "gripper",
                "gripper",
                {"open": True, "holding": None, "moving": False},
                (0.0, 0.0, HOVER),
            )
        )
        kb.add(Thing("robot", "robot"))
        kb.assert_fact("of", "gripper", "robot")  # "your gripper": the robot's own part
        kb.register_relation("on", _on, pure=True)
        kb.register_relation("in", _in, pure=True)
        kb.register_relation("holding", _holding, pure=True)
        kb.register_relation("empty", _empty, pure=True)
        kb.events.declare("appearing", "a block appears on the table")
        kb.register_relation(
            "open", lambda kb, a, b: b is None and kb[a].attributes.get("open") is True, pure=True
        )
        kb.register_relation(
            "at",
            lambda kb, a, b: (
                b is not None
                and a == "gripper"
                and _distance(kb[a].position, target_position(kb, b)) < 1e-6
            ),
            pure=True,
        )
        kb.register_relation(
            "visible",
            lambda kb, a, b: (
                b is None
                and kb[a].type == "block"
                and not kb["gripper"].attributes["moving"]
                and _on(kb, a, "table")
            ),
            pure=True,
        )
        self.add_directive(
            "spawn",
            self._spawn,
            "@spawn block [color=<colour>] [on=table|bin|box] [at=x,y]",
            {"color": word, "on": choice(*REGIONS), "at": point},
        )

    def primitives(self) -> list[Method]:
        return [
            primitive(
                "open",
                "g: gripper",
                eff=["open(?g)", "empty(?g)"],
                doc="Open the gripper, releasing what it holds.",
                when=[
                    when("", "not holding(?g, ?b)", "b: block"),
                    when("holding(?g, ?b), at(?g, ?c)", "in(?b, ?c)", "b: block, c: container"),
                    when("holding(?g, ?b), at(?g, ?s)", "on(?b, ?s)", "b: block, s: surface"),
                ],
            ),
            primitive(
                "close",
                "g: gripper",
                eff=["not open(?g)"],
                doc="Close the gripper, grasping what is under it.",
                when=[when("at(?g, ?b), empty(?g)", "holding(?g, ?b), not empty(?g)", "b: block")],
            ),
            primitive(
                "move_to",
                "target: thing",
                eff=["at(gripper, ?target)"],
                doc="Move the gripper above a thing or place.",
            ),
            primitive("see", "x: thing", doc="Succeed while a matching thing is visible."),
            wait_primitive(),
            primitive("stop", doc="Stop moving."),
        ]

    def action_classes(self) -> dict[str, type[Action]]:
        return {
            "open": OpenGripper,
            "close": CloseGripper,
            "move_to": MoveTo,
            "see": See,
            "stop": Stop,
        }

    def regions(self) -> dict[str, tuple[tuple[float, float], tuple[float, float], float]]:
        return dict(REGIONS)

    def viewpoint(self) -> str:
        return "gripper"

    def facing(self) -> tuple[float, float]:
        return (1.0, 0.0)  # the arm looks along +x, towards the bin and the box: left is +y

    def physics(self, dt: float) -> None:
        carry(self.kb)

    # --- directives ---------------------------------------------------------------------
    def _spawn(self, args: list[str], options: dict[str, Any]) -> str | None:
        """``@spawn block color=red on=table [at=x,y]``: a new block appears."""
        if args != ["block"]:
            raise UsageError("Usage: @spawn block [color=<colour>] [on=table|bin|box] [at=x,y]")
        where = options.get("on", "table")
        x, y = options["at"] if "at" in options else self._free_spot(where)
        attributes = {"color": options["color"]} if "color" in options else {}
        surface = REGIONS[where][2]
        block_id = self.kb.new_id("block")
        self.kb.add(Thing(block_id, "block", attributes, (x, y, surface)))
        self.kb.events.record("appearing", block_id, time_s=self.clock.now())
        return f"(a {options.get('color', '')} block appears on the {where})".replace("  ", " ")

    def _free_spot(self, where: str) -> tuple[float, float]:
        (cx, cy), (hx, hy), _ = REGIONS[where]
        taken = [t.position for t in self.kb.things("block")]
        for i in range(64):
            x = cx - hx + 0.1 + (i % 4) * 0.2
            y = cy - hy + 0.1 + (i // 4) * 0.15
            if _clear(x, y, taken):
                return round(x, 3), round(y, 3)
        return cx, cy


def carry(kb: KnowledgeBase) -> None:
    """A held block hangs below the gripper, wherever the gripper is."""
    held = kb["gripper"].attributes["holding"]
    if held is not None and held in kb:
        gx, gy, gz = kb["gripper"].position
        kb[held].position = (gx, gy, gz - 0.05)


def _distance(a: Position, b: Position) -> float:
    return math.dist(a, b)


def _in_region(kb: KnowledgeBase, thing: str, region: str) -> bool:
    if region not in REGIONS or thing not in kb or thing == region:
        return False
    (cx, cy), (hx, hy), surface = REGIONS[region]
    x, y, z = kb[thing].position
    return abs(x - cx) <= hx and abs(y - cy) <= hy and abs(z - surface) < 0.02


def _on(kb: KnowledgeBase, a: str, b: str | None) -> bool:
    return b == "table" and kb[a].type == "block" and _in_region(kb, a, "table")


def _in(kb: KnowledgeBase, a: str, b: str | None) -> bool:
    return b in ("bin", "box") and kb[a].type == "block" and _in_region(kb, a, b)


def _empty(kb: KnowledgeBase, a: str, b: str | None) -> bool:
    return b is None and a == "gripper" and kb["gripper"].attributes["holding"] is None


def _holding(kb: KnowledgeBase, a: str, b: str | None) -> bool:
    return a == "gripper" and b is not None and kb["gripper"].attributes["holding"] == b


def target_position(kb: KnowledgeBase, thing_id: str) -> Position:
    """Where the gripper goes to reach a thing: above it (the table's "home" is its centre)."""
    x, y, z = kb[thing_id].position
    if thing_id == "table":
        return (0.0, 0.0, HOVER)
    if kb[thing_id].type == "block":
        return (x, y, z + 0.05)
    return (x, y, HOVER)


class TabletopAction(Action):
    rerunnable = True  # ``start`` sets up each run

    @property
    def gripper(self) -> Thing:
        return self.rt.kb["gripper"]


class MoveTo(TabletopAction):
    """Move at a fixed speed; RUNNING until there, cancellable (the arm stops where it is)."""

    primitive = "move_to"

    def __init__(self, args: Sequence[str] = (), name: str | None = None) -> None:
        super().__init__(args, name)
        self.target: Position = (0.0, 0.0, 0.0)
        self.what = ""
        self.last = 0.0

    def start(self) -> None:
        target = self.rt.kb.get(self.args[-1])
        self.what = target.describe() if target is not None else self.args[-1]
        self.target = target_position(self.rt.kb, self.args[-1]) if target else self.target
        self.last = self.rt.clock.now()
        self.gripper.attributes["moving"] = True

    def step(self) -> Status:
        if self.args[-1] not in self.rt.kb:  # taken away while the arm was on its way
            self.gripper.attributes["moving"] = False
            return self.fail(messages.gone(self.what))
        now = self.rt.clock.now()
        budget, self.last = SPEED * (now - self.last), now
        pos = self.gripper.position
        gap = _distance(pos, self.target)
        if gap <= budget or gap < 1e-9:
            self.gripper.position = self.target
            self.gripper.attributes["moving"] = False
            carry(self.rt.kb)
            return Status.SUCCESS
        f = budget / gap
        x, y, z = (p + (t - p) * f for p, t in zip(pos, self.target, strict=True))
        self.gripper.position = (x, y, z)
        carry(self.rt.kb)
        return Status.RUNNING

    def cancel(self) -> None:
        self.gripper.attributes["moving"] = False


class _Timed(TabletopAction):
    ticks = GRASP_TICKS

    def start(self) -> None:
        self.left = self.ticks

    def step(self) -> Status:
        self.left -= 1
        if self.left > 0:
            return Status.RUNNING
        return self.finish()

    def finish(self) -> Status:
        return Status.SUCCESS


class OpenGripper(_Timed):
    primitive = "open"

    def finish(self) -> Status:
        gripper = self.gripper
        held = gripper.attributes["holding"]
        if held is not None and held in self.rt.kb:
            x, y, _ = gripper.position
            self.rt.kb[held].position = _landing(self.rt.kb, held, x, y)
        gripper.attributes.update(open=True, holding=None)
        return Status.SUCCESS


class CloseGripper(_Timed):
    primitive = "close"

    def finish(self) -> Status:
        gripper = self.gripper
        if gripper.attributes["holding"] is None:
            reach = {
                b.id: _distance(target_position(self.rt.kb, b.id), gripper.position)
                for b in self.rt.kb.things("block")
            }
            under = sorted((d, b) for b, d in reach.items() if d < 0.03)
            gripper.attributes["holding"] = under[0][1] if under else None
        gripper.attributes["open"] = False
        return Status.SUCCESS


class See(TabletopAction):
    primitive = "see"

    def step(self) -> Status:
        if self.rt.kb.holds("visible", self.args[0]):
            return Status.SUCCESS
        return self.fail(f"I can't see the {self.rt.kb[self.args[0]].describe()}.")


class Stop(TabletopAction):
    primitive = "stop"

    def step(self) -> Status:
        return Status.SUCCESS


def _clear(x: float, y: float, taken: Sequence[Position]) -> bool:
    """No block stands within a block's width of (x, y) (heights ignored: blocks do not stack)."""
    return all(_distance((x, y, 0), (p[0], p[1], 0)) > 0.08 for p in taken)


def _landing(kb: KnowledgeBase, held: str, x: float, y: float) -> Position:
    """Where a released block comes to rest: below the gripper, or, when another block is already
    there, at the nearest clear spot of the same container (blocks slide off each other and settle
    side by side). Without this, every block dropped into the bin shares one point and the grasp
    cannot tell them apart, so "take the green one out" could lift the red one."""
    taken = [b.position for b in kb.things("block") if b.id != held]
    surface = _surface_below(x, y)
    if _clear(x, y, taken):
        return (x, y, surface)
    for (cx, cy), (hx, hy), level in REGIONS.values():
        if level == surface and abs(x - cx) <= hx and abs(y - cy) <= hy:
            steps = [i * 0.03 for i in range(-10, 11)]
            spots = [
                (cx + dx, cy + dy)
                for dx in steps
                for dy in steps
                if abs(dx) <= hx - 0.02 and abs(dy) <= hy - 0.02
            ]
            free = [s for s in spots if _clear(s[0], s[1], taken)]
            if free:
                sx, sy = min(free, key=lambda s: _distance((x, y, 0), (s[0], s[1], 0)))
                return (round(sx, 3), round(sy, 3), surface)
    return (x, y, surface)  # a full container: the block rests where it fell


def _surface_below(x: float, y: float) -> float:
    for (cx, cy), (hx, hy), surface in (REGIONS["bin"], REGIONS["box"], REGIONS["table"]):
        if abs(x - cx) <= hx and abs(y - cy) <= hy:
            return surface
    return -0.8  # the floor

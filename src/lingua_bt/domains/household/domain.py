"""The ``household`` domain: one VEIL-500 home, as a robot the dialogue can talk to.

Everything comes from the data: the knowledge base has one thing per object of the environment
(id = its name lower-cased, type and category from its name and affordances, the nouns it answers
to from WordNet, ``kind`` the modifier of a compound class, "instant" ramen, "long" cup, or the
class itself), one thing per
content the states name (``water``, ``coffee``...: what "fill the pot with water" is about) and
the robot. Its relations are computed from the World (``relations``), its primitives are the
skills (``skills``). The positions are the environment's (x, y, z) with y up, so the map is drawn
on the ground plane x–z (``plan_axes``).
"""

from __future__ import annotations

from collections.abc import Sequence
from functools import lru_cache
from importlib.resources import files
from pathlib import Path
from typing import Any

import py_trees

from lingua_bt.domains.base import Domain
from lingua_bt.domains.household.actions import SkillAction
from lingua_bt.domains.household.fast_downward import HybridPlanner
from lingua_bt.domains.household.loader import DEFAULT_ENV, load_world
from lingua_bt.domains.household.relations import (
    FLAG_RELATIONS,
    OPPOSITES,
    ROOM,
    STATIC,
    SYNONYMS,
    Relations,
)
from lingua_bt.domains.household.rules import ROBOT
from lingua_bt.domains.household.skills import Skill, held_to_fill_of, skills
from lingua_bt.domains.household.states import state_names
from lingua_bt.domains.household.vocabulary import vocabulary
from lingua_bt.domains.household.world import REACH_NEARNESS, World, WorldObject
from lingua_bt.execution.clock import Clock
from lingua_bt.language.lexicon.wordnet import default_lexicon
from lingua_bt.memory.method import Method
from lingua_bt.memory.store import read_file
from lingua_bt.world.grounding import noun_matches
from lingua_bt.world.kb import Thing

# The categories of things, by what they afford: a *vessel* is portable and holds contents or
# things (mugs, the kettle, bowls, bags, cans); a *fixture* stays where it is (tables, the sink,
# the stove's burners, the fridge); a *part* has no place of its own (buttons, knobs). Method
# parameters are typed with them, so grounding only binds what can take part.
CATEGORIES = {
    "person": "thing",
    "room": "thing",
    "object": "thing",
    "portable": "object",
    "vessel": "portable",
    "carryable": "portable",
    "fixture": "object",
    "part": "object",
    "content": "thing",
    "robot": "thing",
}

RELATIONS = (
    "with",
    "holding",
    "near",
    "on",
    "in",
    "filled_with",
    "of",
    "closed",
    "empty",
    "held_to_fill",
    "may_contain",
)


class Household(Domain):
    name = "household"
    tick_seconds = 0.5
    plan_axes = (0, 2)  # x and z: y is up in these scenes
    places_may_be_stale = True  # the corpus's homes are not laid out as the speakers saw them
    ignores_uncheckable_words = True  # ... and their files give no colours, sizes or makes

    def __init__(
        self,
        env: str | None = None,
        data: Path | None = None,
        clock: Clock | None = None,
        nearness: str = REACH_NEARNESS,
    ) -> None:
        self.env = env or DEFAULT_ENV
        self.world: World = load_world(env, data, nearness)
        self.description = (
            f"a household robot in {self.world.scene.name} (VEIL-500): "
            "it fetches, puts, pours, fills, heats and switches things"
        )
        self.relations = Relations(self.world, content_ids(self.world))
        self._skills: dict[tuple[str, int, tuple[str, ...]], Skill] = {}
        self.failures: list[str] = []  # every primitive that failed, with why (newest last)
        self._named: dict[str, list[str]] = {}
        self._synced: tuple[int, tuple[float, ...]] | None = None  # the World sync() last saw
        super().__init__(clock)

    def kind_words(self) -> frozenset[str]:
        own = {w for o in self.world.objects.values() for w in o.words}
        return vocabulary().kind_words() | {w.lower() for w in own}

    # --- the knowledge base ---------------------------------------------------------------------
    def type_parents(self) -> dict[str, str]:
        """Each class under its category (``CATEGORIES``), read off its affordances."""
        parents = dict(CATEGORIES)
        for o in self.world.objects.values():
            parents.setdefault(o.type, category(o, self.relations))
        return parents

    def build(self) -> None:
        kb, w, words = self.kb, self.world, vocabulary()
        for o in w.objects.values():
            # "the instant one", "the long one": what tells it from others of the same noun
            kind = " ".join(o.words[:-1]) if len(o.words) > 1 and "of" not in o.words else o.type
            attributes: dict[str, Any] = {"kind": kind}
            kb.add(Thing(o.id, o.type, attributes, w.place_of(o.id), words.class_names(o.words)))
        for cid, state in self.relations.contents.items():
            own = state_names().content_type(state)
            names = words.content_names(own) if cid == own else ()
            kind = cid.replace("_", " ")
            kb.types.add(kind, "content")
            kb.add(Thing(cid, kind, {}, w.robot_position, names))
        kb.add(Thing(ROBOT, "robot", {"holding": []}, w.robot_position, ("you", "yourself")))
        # the person talking (standing where the robot starts) and the home itself
        kb.add(Thing("person", "person", {}, w.robot_position, ("me", "us")))
        room = "kitchen" if self.world.scene.name.lower().startswith("kitchen") else "living room"
        kb.add(Thing(ROOM, "room", {}, w.robot_position, (room, "home", "house")))
        for predicate in (*RELATIONS, *FLAG_RELATIONS, *STATIC, *SYNONYMS, *OPPOSITES):
            kb.register_relation(predicate, self._relation(predicate))

    def _relation(self, predicate: str):  # type: ignore[no-untyped-def]
        relations = self.relations
        if predicate == "held_to_fill":
            bags = held_to_fill_of(self.world)
            return lambda kb, a, b: b is None and a in bags
        return lambda kb, a, b: relations.holds(predicate, a, b)

    def sync(self) -> None:
        """Positions and the robot's hands in the knowledge base follow the World (when it has
        changed since the last time)."""
        w = self.world
        seen = (w.version, w.robot_position)
        if seen == self._synced:
            return
        self._synced = seen
        for o in w.objects.values():
            self.kb[o.id].position = w.place_of(o.id)
        robot = self.kb[ROBOT]
        robot.position = w.robot_position
        robot.attributes["holding"] = sorted(f[2] for f in w.facts if f[0] == "Grasping")

    def named(self, noun: str) -> list[str]:
        """The objects (not contents) a noun names, as grounding matches it (cached: the
        objects of a home and their names never change)."""
        if noun not in self._named:
            self._named[noun] = [
                t.id
                for t in self.kb.things()
                if t.id in self.world.objects and noun_matches(noun, t, self.kb.types)
            ]
        return self._named[noun]

    def stand_in(self, thing: str) -> str | None:
        """A content stands for what holds it ("pour the coffee over the ice cream", "add the
        ramen to the water"): the one the robot holds, else one within reach, else the first."""
        if thing not in self.relations.contents:
            return None
        holders = self.relations.holders(thing)
        held = [h for h in holders if self.kb.holds("holding", "robot", h)]
        near = [h for h in holders if self.kb.holds("near", "robot", h)]
        return next(iter(held + near + holders), None)

    def describe(self, oid: str) -> str:
        thing = self.kb.get(oid)
        return thing.describe() if thing is not None else oid

    # --- primitives and methods -----------------------------------------------------------------
    def skill_list(self) -> list[Skill]:
        found = skills(self.world, self.relations)
        self._skills = {
            (s.method.label, len(s.method.params), tuple(p.type for p in s.method.params)): s
            for s in found
        }
        return found

    def planner(self) -> HybridPlanner:
        """The built-in search, and Fast Downward for the few problems too big for it (when
        ``up-fast-downward`` is installed)."""
        return HybridPlanner()

    def primitives(self) -> list[Method]:
        """The skills, then the shipped household methods (``methods/*.yaml``)."""
        return [*(s.method for s in self.skill_list()), *library()]

    def action(self, primitive: str, args: Sequence[str]) -> py_trees.behaviour.Behaviour:
        if not self._skills:
            self.skill_list()
        types = tuple(self.kb[a].type if a in self.kb else "thing" for a in args)
        method = self._method(primitive, types)
        if method is None:
            raise KeyError(f"domain household has no primitive {primitive!r} for {types}")
        return SkillAction(self, method, args)

    def _method(self, label: str, types: tuple[str, ...]) -> Skill | None:
        best: tuple[int, Skill] | None = None
        for (name, arity, params), skill in self._skills.items():
            if name != label or arity != len(types):
                continue
            score = 0
            for param, actual in zip(params, types, strict=True):
                chain = self.kb.types.ancestors(actual)
                if param not in chain:
                    break
                score -= chain.index(param)
            else:
                if best is None or score > best[0]:
                    best = (score, skill)
        return best[1] if best else None

    def physics(self, dt: float) -> None:
        self.sync()

    # --- pictures and the state document -----------------------------------------------------
    def regions(self) -> dict[str, tuple[tuple[float, float], tuple[float, float], float]]:
        """Furniture and appliances (things others stand on or in), as squares on the floor."""
        out = {}
        a, b = self.plan_axes
        for o in self.world.objects.values():
            if o.position is None or not self.relations.static("support", o.id):
                continue
            if "IsGraspable" in o.affordances:
                continue
            out[o.id] = ((o.position[a], o.position[b]), (9.0, 9.0), o.position[1])
        return out

    def bounds(self) -> tuple[tuple[float, float], tuple[float, float]] | None:
        a, b = self.plan_axes
        placed = [p for p in self.world.positions.values()]
        if not placed:
            return None
        xs, ys = [p[a] for p in placed], [p[b] for p in placed]
        return (min(xs) - 10, min(ys) - 10), (max(xs) + 10, max(ys) + 10)

    def state(self) -> dict[str, Any]:
        self.sync()
        objects = []
        for thing in self.kb.things():
            d = thing.to_dict()
            o = self.world.objects.get(thing.id)
            if o is not None:
                d["name"] = o.name
                d["attributes"]["states"] = self.relations.states_of(thing.id)
            if thing.id != ROBOT and (o is None or o.position is None):
                d["attributes"]["placed"] = False  # a content, a knob, the room: not drawn
            objects.append(d)
        relations = sorted({tuple(f) for f in self.relations.facts()})
        return {
            "objects": objects,
            "relations": [list(f) for f in relations],
            "time_s": round(self.clock.now(), 3),
            "environment": self.world.scene.name,
        }


def category(o: WorldObject, relations: Relations) -> str:
    if o.position is None:
        return "part"
    if "IsGraspable" not in o.affordances:
        return "fixture"
    if relations.static("support", o.id) or "IsPourable" in o.affordances:
        return "vessel"
    return "carryable"


def content_ids(world: World) -> dict[str, str]:
    """One knowledge-base thing per content: ``water`` for Water, unless an object of the home
    answers to the same noun (there is a can of coke): then ``coke_content``, which no noun
    names, so "the coke" stays the can."""
    words = vocabulary()
    taken = {n for o in world.objects.values() for n in words.class_names(o.words)}
    out = {}
    for state in state_names().contents:
        cid = state_names().content_type(state)
        own = cid.replace("_", " ")
        clash = taken & {own, default_lexicon().singular(own)}
        out[f"{cid}_content" if clash else cid] = state
    return out


@lru_cache(maxsize=1)
def library() -> tuple[Method, ...]:
    """The shipped household methods, in the method-file format the robot learns into."""
    folder = files("lingua_bt.domains.household").joinpath("methods")
    out: list[Method] = []
    for entry in sorted(folder.iterdir(), key=lambda p: p.name):
        if entry.name.endswith(".yaml"):
            out.extend(read_file(Path(str(entry))))
    return tuple(out)

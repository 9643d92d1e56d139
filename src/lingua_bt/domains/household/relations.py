"""What the robot's knowledge base says about the simulated home: relations over the World.

The rules speak PDDL (``(state Fridge LeftDoorIsOpen)``, ``(Grasping Robot Mug_1)``); people and
methods speak of ``open(fridge_left_door)``, ``holding(robot, mug_1)``. ``Relations`` answers
every relation the knowledge base registers, from the World, so nothing is ever out of date:

==================  ==================================================================
relation            holds when
==================  ==================================================================
holding(robot, x)   ``(Grasping Robot x)``
near(robot, x)      the robot is near x (``World.near_robot``); ``near(x, y)``: ``(Near x y)``
with(x, c)          x holds c ("the mug with coffee")
on(x, y), in(x, y)  ``(On x y)``/``(In x y)``, also of a part of y (a pot on a burner is on
                    the stove); a part is on its owner (the burners on the stove);
                    ``in(water, kettle)`` when the kettle holds water, ``in(water, sink)`` for
                    what supplies it; "in" a support the rules only put things on (the sink) is on
                    it; every object is in the room (``room``, named by the kind of home)
filled_with(x, c)   ``(state x C)`` for a content C (``states.yaml``)
hot, on, open, …    a flag of ``states.yaml`` of x, of its part, or of the owner about x
                    (the fridge is open when one of its doors is; a burner is on when the
                    stove's ``StoveFireN`` is); "boiling", "heated"... are ``SYNONYMS``; of a
                    content, a flag of what holds it ("the water is boiling": the kettle with
                    the water is hot)
closed(x)           x can be opened and is not open
off(x)              x can be switched and is not on (``OPPOSITES``)
empty(x)            x can hold things (or be filled) and holds nothing and is not full:
                    "full" and "empty" never both hold (``states.settle_fullness``)
of(x, y)            x is named after y: a part or belonging (``Tv_1PowerButton`` of ``Tv_1``);
                    for a content, y holds it (a vessel's contents, "the pot of water")
graspable(x) …      the static guards: ``graspable``, ``support`` (things can be put on or
                    in it), ``openable``, ``switchable``, ``squeezeable``, ``place`` (it has
                    a place to move to), ``content``
==================  ==================================================================
"""

from __future__ import annotations

from collections.abc import Iterator
from dataclasses import dataclass

from lingua_bt.domains.household.rules import ROBOT
from lingua_bt.domains.household.states import state_names
from lingua_bt.domains.household.world import GRASPABLE, PLACEABLE_IN, PLACEABLE_ON, World

Fact = tuple[str, ...]
FLAG_RELATIONS = tuple(sorted({f.relation for f in state_names().flags.values()}))
ROOM = "room"  # the home itself, which holds every object of it
# What people call the flags: "when the water is boiling" asks whether it is hot.
SYNONYMS = {
    "boiling": "hot",
    "boiled": "hot",
    "heated": "hot",
    "warm": "hot",
    "cooked": "hot",
    "done": "hot",
    "switched_on": "on",
    "running": "on",
    "lit": "on",
}
# Flags said by their opposite: "the tv is off" is a tv that can be switched and is not on.
OPPOSITES = {"off": ("on", "switchable"), "switched_off": ("on", "switchable")}
STATIC = (
    "graspable",
    "support",
    "surface",
    "container",
    "available",
    "openable",
    "switchable",
    "squeezeable",
    "scoopable",
    "place",
    "content",
)


@dataclass
class Relations:
    world: World
    contents: dict[str, str]  # content id -> PDDL state name ("water" -> "Water")

    def __post_init__(self) -> None:
        self.content_of = {state: cid for cid, state in self.contents.items()}
        w = self.world
        names = state_names()
        self._holders = {
            o.id
            for o in w.objects.values()
            if {PLACEABLE_ON, PLACEABLE_IN} & o.affordances
            or any(names.canonical(s) in names.contents for s in w.catalog_states(o.id))
        }
        self._toggles = toggle_rules(w)
        self._openable = {
            subject for rule, (subject, _, relation) in self._toggles.items() if relation == "open"
        }
        self._switchable = {
            subject for rule, (subject, _, relation) in self._toggles.items() if relation == "on"
        }
        self._flags: tuple[int, dict[str, set[str]]] | None = None
        self._family: dict[str, set[str]] = {}
        self._vessels = {  # what can hold contents: a class whose states name some
            o.id
            for o in w.objects.values()
            if GRASPABLE in o.affordances
            and any(names.canonical(s) in names.contents for s in w.catalog_states(o.id))
        }
        # what can be full or empty: vessels, what is poured from (a can of coke), what holds
        # a content or is written Filled at the start
        self._fillable = self._vessels | {
            o.id for o in w.objects.values() if "IsPourable" in o.affordances
        }
        self._fillable |= {
            f[1]
            for f in w.facts
            if f[0] == "state" and (f[2] in names.contents or f[2] == names.filled)
        }
        # contents some object holds now or some rule puts somewhere (the tap's water)
        self._available = {f[2] for f in w.facts if f[0] == "state" and f[2] in names.contents}
        for rule in w.rules.values():
            for e in rule.effects:
                lit = e.literal
                if lit.predicate == "state" and not lit.negated and not e.conditions[:0]:
                    state = names.canonical(lit.terms[1])
                    if state in names.contents and not any(
                        c.predicate == "state" and c.terms[1] == lit.terms[1] for c in e.conditions
                    ):
                        self._available.add(state)
        self._may_contain: dict[str, set[str]] = {}  # content state -> what can hold it
        for o in w.objects.values():
            for state in w.catalog_states(o.id):
                self._may_contain.setdefault(names.canonical(state), set()).add(o.id)
            for f in w.facts:
                if f[0] == "state" and f[1] == o.id:
                    self._may_contain.setdefault(f[2], set()).add(o.id)

    # --- the structure of the home ------------------------------------------------------------
    def owner(self, x: str) -> str | None:
        o = self.world.objects.get(x)
        return o.owner if o is not None else None

    def family(self, x: str) -> set[str]:
        """x, its parts (not its belongings: a remote is not part of the tv) and, for a part,
        its owner."""
        cached = self._family.get(x)
        if cached is not None:
            return cached
        w = self.world
        out = {x, *(p for p in w.parts(x) if self.is_part(p))}
        if self.is_part(x):
            out.add(self.owner(x) or x)
        self._family[x] = out
        return out

    def is_part(self, x: str) -> bool:
        o = self.world.objects.get(x)
        return o is not None and o.owner is not None and GRASPABLE not in o.affordances

    # --- flags ----------------------------------------------------------------------------------
    def flags(self) -> dict[str, set[str]]:
        """relation -> the things it is true of now (computed once per change of the world)."""
        w = self.world
        if self._flags is not None and self._flags[0] == w.version:
            return self._flags[1]
        names = state_names()
        out: dict[str, set[str]] = {r: set() for r in FLAG_RELATIONS}
        for f in w.facts:
            spec = names.flags.get(f[2]) if f[0] == "state" and len(f) == 3 else None
            if spec is None:
                continue
            subject: str | None = f[1]
            if spec.part is not None:
                subject = w.resolve(w.objects[f[1]].name + spec.part) if f[1] in w.objects else None
            if subject is None:
                continue
            out[spec.relation].add(subject)
            if self.is_part(subject):  # the fridge is open when a door is
                out[spec.relation].add(self.owner(subject) or subject)
        self._flags = (w.version, out)
        return out

    def flag(self, x: str, relation: str) -> bool:
        return x in self.flags().get(relation, ())

    # --- the relations --------------------------------------------------------------------------
    def holds(self, predicate: str, a: str, b: str | None) -> bool:
        w = self.world
        if predicate == "holding":
            return a == ROBOT and b is not None and ("Grasping", ROBOT, b) in w.facts
        if predicate == "near" and b is not None:
            if a == ROBOT or b == ROBOT:
                return (b if a == ROBOT else a) in w.near_robot()
            return ("Near", a, b) in w.facts or ("Near", b, a) in w.facts
        if predicate == "with" and b is not None:  # "the mug with coffee", "the pot with water"
            return self.holds("filled_with", a, b) or ("In", b, a) in w.facts
        if predicate in ("on", "in") and b is not None:
            if b == ROOM:
                return a in w.objects
            if a in self.contents and predicate == "in":  # held by a vessel, or supplied by a tap
                return ("state", b, self.contents[a]) in w.facts or b in self.sources(a)
            if predicate == "on" and self.is_part(a) and self.owner(a) == b:
                return True  # the burners on the stove, the button on the microwave
            relations = [predicate.capitalize()]
            if predicate == "in" and self.only_on(b):
                relations.append("On")  # things are "in" the sink: the rules say On
            return any(
                (rel, a, p) in w.facts
                for rel in relations
                for p in self.family(b)
                if p == b or self.is_part(p)
            )
        if predicate == "filled_with" and b is not None:
            return b in self.contents and ("state", a, self.contents[b]) in w.facts
        if predicate == "of" and b is not None:  # a part, a belonging, a content of b
            if a in self.contents:
                return ("state", b, self.contents[a]) in w.facts
            if b in self.contents:  # "the pot of water"
                return ("state", a, self.contents[b]) in w.facts
            return self.owner(a) == b
        if predicate == "may_contain" and b is not None:
            return b in self.contents and a in self._may_contain.get(self.contents[b], ())
        if b is not None:
            return False
        predicate = SYNONYMS.get(predicate, predicate)
        if predicate in OPPOSITES:
            flag, guard = OPPOSITES[predicate]
            return self.static(guard, a) and not self.holds(flag, a, None)
        if predicate in FLAG_RELATIONS and a in self.contents:  # "the water is boiling"
            return any(self.flag(h, predicate) for h in self.holders(a))
        if predicate in FLAG_RELATIONS:
            return self.flag(a, predicate)
        if predicate == "closed":
            return a in self._openable_things() and not self.flag(a, "open")
        if predicate == "empty":
            holder = a in self._holders or a in self._fillable
            return holder and not self._holds_anything(a) and not self.flag(a, "full")
        return self.static(predicate, a)

    def static(self, predicate: str, a: str) -> bool:
        w = self.world
        o = w.objects.get(a)
        if predicate == "content":
            return a in self.contents
        if predicate == "available":  # a content some object holds, or a rule makes
            return a in self.contents and self.contents[a] in self._available
        if o is None:
            return False
        if predicate == "scoopable":
            return "IsScoopable" in o.affordances
        if predicate == "graspable":
            return GRASPABLE in o.affordances
        if predicate == "support":  # things can be put on or in it (or on its burners)
            return a in self._holders or any(
                p in self._holders for p in self.world.parts(a) if self.is_part(p)
            )
        if predicate == "surface":  # things can be put on it: furniture, burners, dishes
            return (
                PLACEABLE_ON in o.affordances
                or self._dish(o)
                or any(
                    PLACEABLE_ON in self.world.objects[p].affordances for p in self.world.parts(a)
                )
            )
        if predicate == "container":  # things can be put in it: appliances, bins, vessels, sinks
            return PLACEABLE_IN in o.affordances or a in self._vessels or self.only_on(a)
        if predicate == "available":  # a content some object holds, or a rule makes
            return a in self.contents and self.contents[a] in self._available
        if predicate == "openable":
            return a in self._openable_things()
        if predicate == "switchable":  # it, or one of its parts, is switched by a rule
            own = {a, *(p for p in self.world.parts(a) if self.is_part(p))}
            return bool(own & self._switchable)
        if predicate == "squeezeable":
            return "IsSqueezeable" in o.affordances
        if predicate == "place":  # somewhere to go to (knobs and buttons are where their owner is)
            return o.position is not None
        return False

    def holders(self, content: str) -> list[str]:
        """The objects that hold a content now (the kettle, for the water in it)."""
        state = self.contents.get(content)
        return sorted(f[1] for f in self.world.facts if f[0] == "state" and f[2] == state)

    def sources(self, content: str) -> set[str]:
        """What supplies a content (the sink and its tap give water; so does the fridge's
        dispenser): the objects whose switch rule fills things with it."""
        state = self.contents.get(content)
        if state is None:
            return set()
        out: set[str] = set()
        for name, rule in self.world.rules.items():
            if any(
                e.literal.predicate == "state"
                and e.literal.terms[1] == state
                and not e.literal.negated
                for e in rule.effects
            ) and name.startswith(("turn_", "press_")):
                subject = self._toggles.get(name, (None,))[0]
                if subject is not None:
                    out |= {subject, self.owner(subject) or subject}
        return out

    def only_on(self, a: str) -> bool:
        """A support the rules only put things *on* (the sink), where people say "in"."""
        o = self.world.objects.get(a)
        return o is not None and PLACEABLE_ON in o.affordances and PLACEABLE_IN not in o.affordances

    def _dish(self, o: object) -> bool:
        """A plate or a bowl: holds contents, is not poured from."""
        return getattr(o, "id", "") in self._vessels and "IsPourable" not in getattr(
            o, "affordances", ()
        )

    def _openable_things(self) -> set[str]:
        out = set()
        for s in self._openable:
            out |= self.family(s) if not self.is_part(s) else {s, self.owner(s) or s}
        return out

    def _holds_anything(self, a: str) -> bool:
        w = self.world
        if any(f[0] == "state" and f[1] == a and f[2] in self.content_of for f in w.facts):
            return True
        return any(f[0] == "In" and f[2] == a for f in w.facts)

    # --- every fact, for the state document and the viewer -------------------------------------
    def facts(self) -> Iterator[Fact]:
        w = self.world
        for f in sorted(w.facts):
            if f[0] == "Grasping":
                yield ("holding", ROBOT, f[2])
            elif f[0] in ("On", "In", "Near"):
                yield (f[0].lower(), f[1], f[2])
            elif f[0] == "state" and f[2] in self.content_of:
                yield ("filled_with", f[1], self.content_of[f[2]])
        for oid in sorted(w.near_robot()):
            yield ("near", ROBOT, oid)
        for oid in w.objects:
            for relation in FLAG_RELATIONS:
                if self.flag(oid, relation):
                    yield (relation, oid)
            if self.owner(oid) is not None:
                yield ("of", oid, self.owner(oid) or "")

    def states_of(self, oid: str) -> list[str]:
        """The flags and contents true of one object, for its label."""
        out = [r for r in FLAG_RELATIONS if self.flag(oid, r)]
        w = self.world
        out += [
            f"filled with {self.content_of[f[2]]}"
            for f in sorted(w.facts)
            if f[0] == "state" and f[1] == oid and f[2] in self.content_of
        ]
        return out


def toggle_rules(world: World) -> dict[str, tuple[str, str, str]]:
    """Rules that switch a flag (``press_Tv_1PowerButton``: tv_1's IsOn), as
    rule -> (the object the flag is about, PDDL state, relation). Read off the rules: an
    unconditional or conditional effect setting ``(state O F)`` for a flag F of ``states.yaml``."""
    names = state_names()
    out: dict[str, tuple[str, str, str]] = {}
    for name, rule in world.rules.items():
        if not name.startswith(("press_", "turn_", "open_", "close_")):
            continue
        for e in rule.effects:
            lit = e.literal
            if lit.predicate != "state" or lit.terms[0].startswith("?"):
                continue
            state = names.canonical(lit.terms[1])
            spec = names.flags.get(state)
            owner = world.resolve(lit.terms[0])
            if spec is None or owner is None:
                continue
            subject = owner
            if spec.part is not None:
                part = world.resolve(world.objects[owner].name + spec.part)
                subject = part or owner
            out[name] = (subject, state, spec.relation)
            break
    return out

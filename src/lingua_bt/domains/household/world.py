"""The simulated home: objects, the facts of the PDDL rules, and the robot's controller.

``World`` holds the state as the rules see it — ground atoms ``(state Mug_1 Water)``,
``(On Mug_1 Counter_1)``, ``(Grasping Robot Mug_1)``, ``(IsGraspable Mug_1)`` with object ids
lower-cased and state names the PDDL's — and runs the controller instructions of
``ControllerInstructions.xml`` (``moveto Kettle``, ``keep Kettle On StoveFire_1``, ``press
Tv_1PowerButton``...) by the rule the corpus's naming convention picks: ``base_Object`` when the
domain has one for that object (``turn_StoveKnob_1``, ``keep_On_Sink``), else the generic action.
A rule runs only when its precondition holds; its effects are computed from the state before it
(conditions of ``when``, every binding of ``forall``), then deletions, then additions, as in PDDL.
An instruction refused although running it would change nothing (grasping what the robot holds,
closing what is closed, putting a thing where it already is) is done already: it succeeds and
changes nothing (``Outcome.already``), as in the corpus's own simulator, where an instruction whose
precondition fails leaves the home as it was.

Initial state, built from the environment file as the corpus's own loader did, but on the ground
plane: y is the vertical axis of these scenes, so distances are taken in x–z (in x–y a kettle on
the counter would stand "on" a burner). Every graspable object is ``On`` (or ``In``, for a
container) the nearest object that affords ``IsPlaceableOn``/``IsPlaceableIn`` within
``SUPPORT_RADIUS``. States come from the file, else from the class defaults of ``Objects.xml``.

Nearness is what ``moveto`` makes true (``Near Robot X``), and extends, as it does in a room, to
what is on or in X, to what X stands on, to the parts of X and to X's owner (the fridge's doors
are near when the fridge is) and to whatever the robot holds: a precondition ``(Near Robot ?o)``
reads this. With the robot's nearness (``reach``, the default) the robot is also near anything
within ``REACH`` of where it stands, and moving away leaves the old place (the rules' fix
``moveto-leaves``). The corpus's own simulator (``visited``) kept the PDDL's ``moveto``, which
never ends the robot's nearness to a place it moved to (grasping a thing ends it for that thing):
its human demonstrations were recorded so, and the benchmark replays them both ways. Distances
drive time: moving takes ``distance / SPEED`` seconds.
"""

from __future__ import annotations

import math
from collections.abc import Iterable, Iterator
from dataclasses import dataclass, field
from functools import lru_cache

from lingua_bt.domains.household.naming import ObjectName, analyse_names, object_id
from lingua_bt.domains.household.rules import ROBOT, Effect, Literal, Rule
from lingua_bt.domains.household.scene import ClassInfo, Position, Scene
from lingua_bt.domains.household.states import settle_fullness, state_names

SUPPORT_RADIUS = 25.0  # scene units (about centimetres)
REACH = SUPPORT_RADIUS  # what the robot can reach from where it stands: as near as "on" is
SPEED = 60.0  # scene units per second
REACH_NEARNESS, VISITED_NEARNESS = "reach", "visited"
PLACEABLE_ON, PLACEABLE_IN, GRASPABLE = "IsPlaceableOn", "IsPlaceableIn", "IsGraspable"

Fact = tuple[str, ...]


@dataclass
class WorldObject:
    id: str
    name: str  # as the environment writes it
    words: tuple[str, ...]  # its class in words
    owner: str | None  # the object it is a part of
    position: Position | None  # its own, if it has one
    affordances: frozenset[str] = frozenset()

    @property
    def type(self) -> str:
        return " ".join(self.words)


@dataclass(frozen=True)
class Outcome:
    """What running one controller instruction did."""

    ok: bool
    rule: str = ""
    why: str = ""  # when not ok: the reason, in words
    unmet: tuple[Literal, ...] = ()  # the precondition literals that were false
    binding: dict[str, str] = field(default_factory=dict)  # the rule's parameters
    added: tuple[Fact, ...] = ()
    deleted: tuple[Fact, ...] = ()
    already: bool = False  # refused, but nothing would have changed: done already


def _key(name: str) -> str:
    return name.lower().replace("_", "").replace("-", "")


def affordances_of(words: tuple[str, ...], catalog: dict[str, ClassInfo]) -> ClassInfo:
    """A class's entry of ``Objects.xml``; a class it does not list (``TvTable``) has what every
    listed class with the same head noun has (``CoffeeTable``, ``SnackTable``: placeable-on)."""
    key = "_".join(words)
    if key in catalog:
        return catalog[key]
    kin = [info for name, info in catalog.items() if name.split("_")[-1] == words[-1]]
    if not kin:
        return ClassInfo()
    shared = set.intersection(*(set(k.affordances) for k in kin))
    return ClassInfo({}, shared)


@dataclass
class World:
    scene: Scene
    catalog: dict[str, ClassInfo]
    rules: dict[str, Rule]
    objects: dict[str, WorldObject] = field(default_factory=dict)
    facts: set[Fact] = field(default_factory=set)
    robot_position: Position = (0.0, 0.0, 0.0)
    positions: dict[str, Position] = field(default_factory=dict)  # where things are now
    version: int = 0  # counts changes, so what is derived from the facts can be cached
    nearness: str = REACH_NEARNESS  # or VISITED_NEARNESS: the corpus simulator's (docstring)

    def __post_init__(self) -> None:
        names = analyse_names(o.name for o in self.scene.objects)
        for item in self.scene.objects:
            n: ObjectName = names[object_id(item.name)]
            info = affordances_of(n.words, self.catalog)
            self.objects[n.id] = WorldObject(
                n.id, item.name, n.words, n.owner, item.position, frozenset(info.affordances)
            )
            if item.position is not None:
                self.positions[n.id] = item.position
            for affordance in info.affordances:
                self.facts.add((affordance, n.id))
            self.facts |= initial_states(n.words, info, item.states, n.id)
        self.facts |= initial_relations(self)
        placed = list(self.positions.values())
        if placed:  # the robot starts at the centre of the objects, near nothing
            self.robot_position = tuple(  # type: ignore[assignment]
                sum(p[i] for p in placed) / len(placed) for i in range(3)
            )
        self._by_key = {_key(name): rule for name, rule in self.rules.items()}
        self._keep_targets = {
            name: _target(rule) for name, rule in self.rules.items() if name.startswith("keep_")
        }

    def snapshot(self) -> tuple[frozenset[Fact], dict[str, Position], Position]:
        return frozenset(self.facts), dict(self.positions), self.robot_position

    def restore(self, saved: tuple[frozenset[Fact], dict[str, Position], Position]) -> None:
        """Back to a snapshot (the benchmark replays many sequences in one home)."""
        facts, positions, robot = saved
        self.facts, self.positions, self.robot_position = set(facts), dict(positions), robot
        self.version += 1

    def catalog_states(self, oid: str) -> list[str]:
        """The state names ``Objects.xml`` gives the object's class (contents it can hold...)."""
        o = self.objects[oid]
        return list(affordances_of(o.words, self.catalog).states)

    # --- names ------------------------------------------------------------------------------
    def resolve(self, name: str) -> str | None:
        """The id of an object named ``name`` (any casing), ``robot``, or None."""
        oid = object_id(name)
        if oid == ROBOT or oid in self.objects:
            return oid
        return None

    def parts(self, oid: str) -> list[str]:
        return [o.id for o in self.objects.values() if o.owner == oid]

    # --- positions -----------------------------------------------------------------------------
    def place_of(self, oid: str) -> Position:
        """Where a thing is now: its own place, its holder's (the robot), or its owner's."""
        if oid == ROBOT or ("Grasping", ROBOT, oid) in self.facts:
            return self.robot_position
        if oid in self.positions:
            return self.positions[oid]
        owner = self.objects[oid].owner if oid in self.objects else None
        return self.place_of(owner) if owner else self.robot_position

    def distance(self, a: Position, b: Position) -> float:
        return math.hypot(a[0] - b[0], a[2] - b[2])

    # --- truth -----------------------------------------------------------------------------
    def near_robot(self) -> set[str]:
        """Everything the robot is near now (see the module docstring)."""
        key = (self.version, self.robot_position)  # the robot moves on its way, version or not
        cached = getattr(self, "_near", None)
        if cached is not None and cached[0] == key:
            return cached[1]
        near = self._near_in(self.facts)
        self._near = (key, near)
        return near

    def _near_in(self, facts: set[Fact]) -> set[str]:
        near = {f[2] for f in facts if f[0] == "Near" and f[1] == ROBOT}
        if self.nearness == REACH_NEARNESS:
            here = self.robot_position
            near |= {o for o, p in self.positions.items() if self.distance(here, p) <= REACH}
        places = set(near)
        for f in facts:
            if f[0] in ("On", "In"):
                if f[2] in places:
                    near.add(f[1])  # what stands on (or in) the place
                if f[1] in places:
                    near.add(f[2])  # what the place stands on
        near |= {f[2] for f in facts if f[0] == "Grasping" and f[1] == ROBOT}
        for oid in list(near):
            near.update(self.parts(oid))
            owner = self.objects[oid].owner if oid in self.objects else None
            if owner is not None:
                near.add(owner)
                near.update(self.parts(owner))
        return near

    def holds(self, fact: Fact, near: set[str] | None = None) -> bool:
        if fact[0] == "Near" and fact[1] == ROBOT:
            return fact[2] in (near if near is not None else self.near_robot())
        if fact[0] == "=":
            return fact[1] == fact[2]
        return fact in self.facts

    def ground(self, lit: Literal, binding: dict[str, str]) -> Fact:
        template = _compiled(lit)
        return tuple(binding[v] if is_var else v for is_var, v in template)

    def unmet(self, rule: Rule, args: Iterable[str]) -> list[Literal]:
        binding = dict(zip(rule.parameters, args, strict=True))
        near = self.near_robot()
        return [
            lit
            for lit in rule.precondition
            if self.holds(self.ground(lit, binding), near) == lit.negated
        ]

    def apply(self, rule: Rule, args: Iterable[str]) -> tuple[set[Fact], set[Fact]]:
        """The effects of a rule whose precondition holds: (added, deleted), already applied."""
        adds, deletes = self.effects(rule, args)
        before = set(self.facts)
        self.facts -= deletes
        self.facts |= adds
        touched = {f[1] for f in adds | deletes if f[0] == "state"}
        settle_fullness(self.facts, touched, emptied=True)
        self.version += 1
        return (adds - deletes) | (self.facts - before), (deletes - adds) | (before - self.facts)

    def changes_nothing(self, rule: Rule, args: Iterable[str]) -> bool:
        """Would running the rule leave every fact as it is (grasping what is held, closing
        what is closed, putting a thing where it already is)?"""
        adds, deletes = self.effects(rule, args)
        after = (self.facts - deletes) | adds
        if after == self.facts:
            return True

        def observed(facts: set[Fact]) -> set[Fact]:  # (Near Robot x) is read through nearness
            return {f for f in facts if f[0] != "Near" or f[1] != ROBOT}

        return observed(after) == observed(self.facts) and self._near_in(after) == self.near_robot()

    def effects(self, rule: Rule, args: Iterable[str]) -> tuple[set[Fact], set[Fact]]:
        """What the rule would add and delete now (conditions read in the present state). A
        ``forall`` is bound only where it can matter (``_candidates``): the same effects as
        binding every object, much faster."""
        binding = dict(zip(rule.parameters, args, strict=True))
        near = self.near_robot()
        adds: set[Fact] = set()
        deletes: set[Fact] = set()
        for effect in rule.effects:
            for extra in self._candidates(effect, binding):
                full = {**binding, **extra}
                if all(
                    self.holds(self.ground(c, full), near) != c.negated for c in effect.conditions
                ):
                    atom = self.ground(effect.literal, full)
                    (deletes if effect.literal.negated else adds).add(atom)
        return adds, deletes

    def _candidates(self, effect: Effect, binding: dict[str, str]) -> Iterator[dict[str, str]]:
        """Bindings of a ``forall``'s variables worth testing: when a condition is a positive
        fact about the variable, only the facts that match it; else every object."""
        if not effect.variables:
            yield {}
            return
        patterns = [
            c
            for c in effect.conditions
            if not c.negated
            and c.predicate != "="
            and (c.predicate, *c.terms[:1]) != ("Near", "Robot")
        ]  # (Near Robot x) is derived, not stored: no use as a pattern
        if effect.literal.negated:  # deleting: only the facts there are can go
            patterns.append(effect.literal.negate())
        for c in patterns:
            template = _compiled(c)
            free = [v for is_var, v in template if is_var and v in effect.variables]
            if len(free) != 1 or len(set(effect.variables)) != 1:
                continue
            for fact in self.facts:
                if fact[0] != c.predicate or len(fact) != len(template):
                    continue
                extra: dict[str, str] = {}
                for (is_var, v), value in zip(template, fact, strict=True):
                    if not is_var:
                        if v != value:
                            break
                    elif v in effect.variables:
                        extra[v] = value
                    elif binding.get(v) != value:
                        break
                else:
                    yield extra
            return
        yield from _bindings(effect.variables, [ROBOT, *self.objects])

    # --- the controller ----------------------------------------------------------------------
    def rule_for(self, verb: str, args: list[str]) -> tuple[Rule, list[str]] | str:
        """The rule that carries out ``verb args`` (ids) and its arguments, or why there is none."""
        verb = verb.lower()
        by_key = self._by_key
        if verb in ("moveto", "grasp", "release", "insert", "scoop", "squeeze") or (
            verb == "pour" and len(args) == 1
        ):
            return by_key[_key(verb)], args
        if verb == "pour":
            return by_key[_key("pour-into")], args
        if verb == "keep" and len(args) == 3:
            return self._keep_rule(args[0], args[1], args[2])
        if verb in ("press", "turn", "open", "close") and len(args) == 1:
            name = _key(verb + self.objects[args[0]].name) if args[0] in self.objects else ""
            if name in by_key:
                return by_key[name], []
            return f"nothing happens when I {verb} the {args[0]}"
        if verb in ("add", "place") and len(args) == 2:
            name = _key(verb + self.objects[args[0]].name) if args[0] in self.objects else ""
            if name in by_key:
                return by_key[name], [args[1]]
            return f"I can't {verb} the {args[0]}"
        return f"I don't know the instruction {verb} with {len(args)} arguments"

    def _keep_rule(self, x: str, relation: str, z: str) -> tuple[Rule, list[str]] | str:
        rel = relation.capitalize()
        if rel not in ("In", "On", "Near"):
            return f"I can't keep something {relation} something"
        special = [
            self.rules[name]
            for name, target in self._keep_targets.items()
            if name.lower().startswith(f"keep_{rel.lower()}_") and target == z
        ]
        for rule in special:  # the fridge has two (one per door): the one that can run now
            if not self.unmet(rule, [x]):
                return rule, [x]
        if special:
            return special[0], [x]
        return self.rules[f"keep-{rel.lower()}"], [x, z]

    def run(self, verb: str, names: list[str]) -> Outcome:
        """Run one controller instruction with object names (any casing) or relation words."""
        args: list[str] = []
        for i, name in enumerate(names):
            if verb.lower() == "keep" and i == 1:
                args.append(name)
                continue
            oid = self.resolve(name)
            if oid is None:
                return Outcome(False, why=f"there is no {name} here")
            args.append(oid)
        if verb.lower() == "wait":
            return Outcome(True, "wait")
        found = self.rule_for(verb, args)
        if isinstance(found, str):
            return Outcome(False, why=found)
        rule, rule_args = found
        unmet = self.unmet(rule, rule_args)
        if unmet and self.changes_nothing(rule, rule_args):
            return Outcome(True, rule.name, already=True)  # it is as the instruction would leave it
        if unmet:
            binding = dict(zip(rule.parameters, rule_args, strict=True))
            return Outcome(False, rule.name, "", tuple(unmet), binding=binding)
        before = self.place_of(rule_args[0]) if rule.name == "moveto" else None
        added, deleted = self.apply(rule, rule_args)
        self._move_things(rule, rule_args, added, before)
        binding = dict(zip(rule.parameters, rule_args, strict=True))
        return Outcome(
            True,
            rule.name,
            binding=binding,
            added=tuple(sorted(added)),
            deleted=tuple(sorted(deleted)),
        )

    def _move_things(
        self, rule: Rule, args: list[str], added: set[Fact], before: Position | None
    ) -> None:
        """Positions follow the relations: the robot goes to where it moved, a thing put on or
        in another goes there, a released thing stays where the robot dropped it."""
        if rule.name == "moveto" and before is not None:
            self.robot_position = before
            self.version += 1
        for f in added:
            if f[0] in ("On", "In", "Near") and f[1] in self.objects and f[2] != ROBOT:
                x, y, z = self.place_of(f[2])
                self.positions[f[1]] = (x, y + 1.0, z)
        if rule.name == "release":
            self.positions[args[0]] = self.robot_position
        for f in added:
            if f[0] == "Grasping":
                self.positions.pop(f[2], None)

    def travel_seconds(self, target: str) -> float:
        return self.distance(self.robot_position, self.place_of(target)) / SPEED


@lru_cache(maxsize=4096)
def _compiled(lit: Literal) -> tuple[tuple[bool, str], ...]:
    """A literal's terms, ready to bind: (is a variable, name or constant id / state name)."""
    out = [(False, lit.predicate)]
    for i, t in enumerate(lit.terms):
        if t.startswith("?"):
            out.append((True, t))
        elif lit.predicate == "state" and i == 1:
            out.append((False, state_names().canonical(t)))  # a state name, not an object
        else:
            out.append((False, object_id(t)))
    return tuple(out)


def _target(rule: Rule) -> str | None:
    """The object a specialised keep puts things on or in (``keep_On_Sink``: sink)."""
    for e in rule.effects:
        lit = e.literal
        if lit.predicate in ("In", "On") and not lit.negated and not lit.terms[1].startswith("?"):
            return object_id(lit.terms[1])
    return None


def _bindings(variables: tuple[str, ...], universe: list[str]) -> Iterator[dict[str, str]]:
    if not variables:
        yield {}
        return
    head, rest = variables[0], variables[1:]
    for value in universe:
        for more in _bindings(rest, universe):
            yield {head: value, **more}


def initial_states(
    words: tuple[str, ...], info: ClassInfo, written: dict[str, str], oid: str
) -> set[Fact]:
    """The ``state`` facts of one object: class defaults, then the file's values."""
    names = state_names()
    values: dict[str, bool] = {}
    for source in (info.states, written):
        for raw, value in source.items():
            if raw in names.ignored:
                continue
            state = names.canonical(raw)
            if state == names.filled and "".join(words).lower() in {
                c.lower() for c in names.contents
            }:
                state = next(c for c in names.contents if c.lower() == "".join(words).lower())
            values[state] = names.truthy(state, value)
    facts: set[Fact] = {("state", oid, s) for s, true in values.items() if true}
    settle_fullness(facts, {oid}, emptied=False)  # a bowl of chips written Filled=False is full
    return facts


def initial_relations(world: World) -> set[Fact]:
    """Each graspable object on (or in) the nearest support within ``SUPPORT_RADIUS`` (x–z)."""
    supports = [
        o
        for o in world.objects.values()
        if o.position is not None and ({PLACEABLE_ON, PLACEABLE_IN} & o.affordances)
    ]
    out: set[Fact] = set()
    for o in world.objects.values():
        if o.position is None or GRASPABLE not in o.affordances:
            continue
        best = None
        for s in supports:
            if s.id == o.id or s.position is None:
                continue
            d = world.distance(o.position, s.position)
            if d <= SUPPORT_RADIUS and (best is None or d < best[0]):
                best = (d, s)
        if best is not None:
            relation = "In" if PLACEABLE_IN in best[1].affordances else "On"
            out.add((relation, o.id, best[1].id))
    return out

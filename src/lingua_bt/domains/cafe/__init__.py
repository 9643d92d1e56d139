"""The café robot (RoboWaiter): customers' requests become goals, and the robot serves them.

The whole café is built from its description, ``domain_spec.txt`` (``spec.py`` reads it at load
time; no object of it is written here): the spec's objects are the knowledge base's things, with
the spec's names as ids, and its condition predicates are the knowledge base's predicates, so a
goal atom such as ``On_Coffee_Table2`` is the fact ``On(Coffee, Table2)``.

Layout (metres, deterministic). The places stand on a grid in the spec's order, ``COLUMNS`` to a
row from the top wall down, ``SPACING`` apart, each drawn as a ``PLACE_SIZE`` rectangle. The
appliances, the curtain and the temperature control hang on the wall above the first row; the
floor is everywhere (the robot is always near it); the chairs stand amid the tables (the places
whose name ends in "table"). Items start on the bar counters (the places whose name's last word
is "bar"), dealt round in the spec's order; a *makable* does not exist until it is made, at the
place whose name contains its own (coffee at the CoffeeStation, water at the WaterStation), else
at the first place. The robot starts at the first place (the bar); the customer stands at the
entrance. Lights, AC and temperature start off/high, the curtain open, the furniture not clean.

Primitives (each achieves one of the spec's predicates; parameters are typed by the spec's lists):
``drive_to(t)`` → ``RobotNear(t)`` (and no longer near anything else), ``pick_up(x)`` (near x, x
exists) → ``Holding(x)``, ``put_on(x, p)`` (holding x, near p) → ``On(x, p)``, ``make(m)`` (near
where m is made) → ``Exists(m)``, ``turn_on`` / ``turn_off(a)`` → ``Active(a)`` / not,
``turn_down`` / ``turn_up(c)`` → ``Low(c)`` / not, ``close`` / ``open(c)`` → ``Closed(c)`` / not,
``clean(f)`` (near f) → ``IsClean(f)``; and the composite ``deliver(x, p)`` → ``On(x, p)``, which
picks x up and puts it on p, its preconditions repaired by planning. All are multi-tick and
cancellable (``actions.py``).

Directives: ``@place robot <Thing>`` or ``@place robot X Y`` (pushed there by hand),
``@state <atom>`` / ``@state ~<atom>`` (make a spec atom true or false by hand: ``@state
Active_AC``, ``@state On_Chips_Table1``), ``@advance 60s``.
"""

from __future__ import annotations

import math
from functools import cached_property
from pathlib import Path
from typing import Any

import yaml

from lingua_bt.domains.base import Domain, primitive
from lingua_bt.domains.cafe import spec as cafe_spec
from lingua_bt.domains.cafe.actions import ACTIONS, ROBOT, near, set_on, slot, stored
from lingua_bt.domains.cafe.names import CafeNames, split_name
from lingua_bt.domains.cafe.vocabulary import CafeVocabulary
from lingua_bt.errors import UsageError
from lingua_bt.goals.formula import FormulaError, parse_atom
from lingua_bt.language.lexicon.senses import default_senses
from lingua_bt.language.lexicon.wordnet import default_lexicon
from lingua_bt.memory.method import Condition, Method, Parameter, steps_body
from lingua_bt.trees.actions import Action
from lingua_bt.world.kb import Thing

COLUMNS = 5
SPACING = 3.0
PLACE_SIZE = (1.8, 1.4)
CUSTOMER = "customer"
WALL_KINDS = ("appliance", "furnishing", "control")  # hung on the wall above the first row
# The words of the picture for states a thing is in (the viewer shows them by its name).
STATE_LABELS = {"Active": "on", "Closed": "closed", "Low": "low", "IsClean": "clean"}
DATA = Path(__file__).resolve().parent / "data"
# The kinds of the spec that are kinds of thing here (the knowledge base's types); the other
# kinds an object may also be (makable, furniture) are facts, tested as static preconditions.
TYPE_KINDS = {
    "items": "item",
    "place": "place",
    "appliance": "appliance",
    "furnishing": "furnishing",
    "control": "control",
    "furniture": "furniture",
}
# Which predicate each primitive achieves, with its argument's spec kind, and what it needs.
ACHIEVES = {
    "drive_to": ("RobotNear", False),
    "pick_up": ("Holding", False),
    "make": ("Exists", False),
    "turn_on": ("Active", False),
    "turn_off": ("Active", True),
    "turn_down": ("Low", False),
    "turn_up": ("Low", True),
    "close": ("Closed", False),
    "open": ("Closed", True),
    "clean": ("IsClean", False),
}
NEEDS = {
    "pick_up": ["RobotNear(?x)", "Exists(?x)"],
    "make": ["RobotNear(?x)"],
    "clean": ["RobotNear(?x)"],
}
SIDE_EFFECTS = {"drive_to": ["not RobotNear(*)"], "pick_up": ["not On(?x, *)"]}


class Cafe(Domain):
    name = "cafe"
    tick_seconds = 0.5

    def __init__(self, clock: Any = None, spec_path: Path | None = None) -> None:
        self.spec = cafe_spec.load(spec_path)
        super().__init__(clock)

    @property
    def description(self) -> str:  # type: ignore[override]
        objects = self.spec.objects
        return (
            f"a café robot serving {len(objects.get('items', ()))} kinds of item at "
            f"{len(objects.get('place', ()))} places"
        )

    # --- the world ------------------------------------------------------------------------
    @cached_property
    def names(self) -> CafeNames:
        aliases = yaml.safe_load((DATA / "aliases.yaml").read_text(encoding="utf-8"))["aliases"]
        made = self.spec.objects.get("makable", ())
        items = self.spec.objects.get("items", ())
        return CafeNames(self.objects(), aliases, default_lexicon(), default_senses(), made, items)

    def objects(self) -> list[str]:
        """Every object of the spec, once, in the spec's order."""
        kinds = [k for k in self.spec.objects if k in TYPE_KINDS]
        return list(dict.fromkeys(o for k in kinds for o in self.spec.objects[k]))

    def kind(self, thing: str) -> str:
        """The knowledge-base kind of an object: the first of its spec lists that is a type."""
        for k in self.spec.kinds(thing):
            if k in TYPE_KINDS:
                return TYPE_KINDS[k]
        return "thing"

    def type_parents(self) -> dict[str, str]:
        return {"robot": "thing", "person": "thing", **{k: "thing" for k in TYPE_KINDS.values()}}

    def build(self) -> None:
        kb = self.kb
        self.places = list(self.spec.objects.get("place", ()))
        positions = self._layout()
        for thing in self.objects():
            label = self.names.names[thing][0].label
            kb.add(
                Thing(
                    thing,
                    self._type(thing, self.kind(thing)),
                    {"label": label} if label else {},
                    positions[thing],
                    self.names.spoken_names(thing),
                )
            )
            for k in self.spec.kinds(thing):
                if self._param(k)[1]:
                    kb.assert_fact(k, thing)  # the kinds that are not types: makable(Coffee)
        first = positions[self.places[0]] if self.places else (0.0, 0.0, 0.0)
        door = next((p for p in self.places if "entrance" in split_name(p)[0]), None)
        kb.add(Thing(ROBOT, "robot", {"moving": False}, first))
        kb.add(Thing(CUSTOMER, "person", {}, positions[door] if door else first))
        self._stock()
        kb.register_relation("RobotNear", lambda kb, a, b: b is None and near(kb, a))
        self.directives["place"] = self._place
        self.directives["state"] = self._state

    def _layout(self) -> dict[str, tuple[float, float, float]]:
        """Where every object stands (see the module docstring); items are placed by
        ``_stock``."""
        out: dict[str, tuple[float, float, float]] = {}
        rows = math.ceil(len(self.places) / COLUMNS)
        for index, place in enumerate(self.places):  # the first row along the top wall
            row, col = divmod(index, COLUMNS)
            out[place] = (SPACING * (col + 0.5), SPACING * (rows - row - 0.5), 0.0)
        wall = SPACING * rows + 0.6
        fixtures = [o for o in self.objects() if self.kind(o) in WALL_KINDS]
        for k, thing in enumerate(fixtures):
            out.setdefault(thing, (1.0 + 1.6 * k, wall, 0.0))
        tables = [out[p] for p in self.places if split_name(p)[0][-1:] == ["table"]]
        middle = (SPACING * COLUMNS / 2, SPACING * rows / 2, 0.0)
        amid_tables = middle
        if tables:
            x, y = (sum(t[i] for t in tables) / len(tables) for i in (0, 1))
            amid_tables = (x, y + 0.9, 0.0)
        for thing in self.spec.objects.get("furniture", ()):
            out.setdefault(thing, middle if "floor" in split_name(thing)[0] else amid_tables)
        for thing in self.objects():
            out.setdefault(thing, (0.0, 0.0, 0.0))
        return out

    def _type(self, thing: str, kind: str) -> str:
        """Its own type, named as the robot says it ("table 2", "soft drink"), under its kind;
        a place's or appliance's type is also under its last word ("window table 5" is a
        table, "tube light" a light), an item's is not ("paper cup starbucks")."""
        spoken = self.names.spoken(thing)
        words, label = split_name(thing)
        parent = kind
        if kind != "item" and (len(words) > 1 or label):
            parent = self.names.names[thing][0].head
            if parent not in self.kb.types:
                self.kb.types.add(parent, kind)
        if spoken != parent:
            self.kb.types.add(spoken, parent)
        return spoken

    def _stock(self) -> None:
        """Items on the bar counters; makables made where their name says, not yet existing."""
        kb, places = self.kb, self.places
        counters = [p for p in places if split_name(p)[0][-1:] == ["bar"]] or places[:1]
        makables = set(self.spec.objects.get("makable", ()))
        dealt = 0
        for item in self.spec.objects.get("items", ()):
            if item in makables:
                words = set(split_name(item)[0])
                station = next(
                    (p for p in places if words <= set(split_name(p)[0])),
                    places[0] if places else None,
                )
                kb[item].attributes["made_at"] = station
                if station is not None:
                    kb[item].position = slot(kb, station, 0)
                continue
            kb.assert_fact("Exists", item)
            if counters:
                set_on(kb, item, counters[dealt % len(counters)])
                dealt += 1
        for f in self.spec.objects.get("furniture", ()):
            if "floor" in split_name(f)[0]:
                kb[f].attributes["everywhere"] = True

    # --- primitives -------------------------------------------------------------------------
    def primitives(self) -> list[Method]:
        methods = []
        for label, (predicate, negated) in ACHIEVES.items():
            kinds = self.spec.predicates.get(predicate)
            if not kinds:
                continue
            param, static = self._param(kinds[0])
            pre = [*static, *NEEDS.get(label, [])]
            eff = [f"{'not ' if negated else ''}{predicate}(?x)", *SIDE_EFFECTS.get(label, [])]
            methods.append(primitive(label, f"x: {param}", pre=pre, eff=eff, doc=_DOCS[label]))
        on = self.spec.predicates.get("On")
        if on and len(on) == 2:
            (item, _), (place, _) = self._param(on[0]), self._param(on[1])
            methods.append(
                primitive(
                    "put_on",
                    f"x: {item}, p: {place}",
                    pre=["Holding(?x)", "RobotNear(?p)"],
                    eff=["On(?x, ?p)", "not Holding(?x)"],
                    doc="Put what the robot holds on a place (the robot must be at it).",
                )
            )
            methods.append(
                Method(
                    "deliver",
                    (Parameter("x", item), Parameter("p", place)),
                    effects=(Condition.parse("On(?x, ?p)"),),
                    body=steps_body(["pick_up(?x)", "put_on(?x, ?p)"], {"x": item, "p": place}),
                    doc="Bring an item to a place: pick it up, take it there, put it down.",
                )
            )
        methods.append(primitive("stop", doc="Stop moving."))
        return methods

    def _param(self, kind: str) -> tuple[str, list[str]]:
        """A parameter's type for a spec kind, and the static precondition when the kind is not a
        type (``makable(?x)``; ``furniture`` is one, but Table1 is a place first)."""
        if kind in TYPE_KINDS and kind != "furniture":
            return TYPE_KINDS[kind], []
        if kind in self.spec.unions:
            return "thing", []
        return "thing", [f"{kind}(?x)"]

    def action_classes(self) -> dict[str, type[Action]]:
        return dict(ACTIONS)

    # --- pictures -----------------------------------------------------------------------------
    def regions(self) -> dict[str, tuple[tuple[float, float], tuple[float, float], float]]:
        hx, hy = PLACE_SIZE[0] / 2, PLACE_SIZE[1] / 2
        return {p: (self.kb[p].position[:2], (hx, hy), 0.0) for p in self.places}

    def bounds(self) -> tuple[tuple[float, float], tuple[float, float]]:
        rows = math.ceil(len(self.places) / COLUMNS)
        return (0.0, 0.0), (SPACING * COLUMNS, SPACING * rows + 1.2)

    def physics(self, dt: float) -> None:
        """Carried items go where the robot goes; the picture's labels follow the facts (what
        the robot holds, which appliance is on, what is clean)."""
        kb = self.kb
        robot = kb[ROBOT]
        held = [f[1] for f in stored(kb, "Holding")]
        for item in held:
            kb[item].position = robot.position
        robot.attributes["holding"] = held
        for thing in self.stateful:
            kb[thing].attributes["states"] = [
                w for p, w in STATE_LABELS.items() if kb.holds(p, thing)
            ]

    @cached_property
    def stateful(self) -> list[str]:
        """The objects a state of ``STATE_LABELS`` can be said of (the spec's lists for them)."""
        kinds = [self.spec.predicates[p][0] for p in STATE_LABELS if p in self.spec.predicates]
        return list(dict.fromkeys(o for k in kinds for o in self.spec.objects.get(k, ())))

    # --- directives ---------------------------------------------------------------------------
    def _place(self, args: list[str], options: dict[str, str]) -> str | None:
        """``@place robot Table2`` or ``@place robot 4.5 1.5``."""
        if not args or args[0] != ROBOT or len(args) not in (2, 3):
            raise UsageError("Usage: @place robot <place or thing> (or @place robot X Y)")
        if len(args) == 2:
            if args[1] not in self.kb:
                raise UsageError(f"@place: there is no {args[1]!r} in the café.")
            x, y, _ = self.kb[args[1]].position
        else:
            try:
                x, y = float(args[1]), float(args[2])
            except ValueError:
                raise UsageError(f"@place: bad position {args[1]} {args[2]}.") from None
        self.kb[ROBOT].position = (x, y, 0.0)
        self.physics(0.0)
        return None

    def _state(self, args: list[str], options: dict[str, str]) -> str | None:
        """``@state Active_AC`` / ``@state ~Closed_Curtain``: set spec atoms by hand."""
        if not args:
            raise UsageError("Usage: @state <atom> [~<atom> ...], e.g. @state Active_AC")
        for word in args:
            negated = word.startswith("~")
            try:
                atom = parse_atom(word.lstrip("~"))
            except FormulaError as err:
                raise UsageError(f"@state: {err.message}") from None
            self.set_atom(atom.predicate, atom.terms, not negated)
        return None

    def set_atom(self, predicate: str, terms: tuple[str, ...], value: bool) -> None:
        kb = self.kb
        kinds = self.spec.predicates.get(predicate)
        if (
            kinds is None
            or len(kinds) != len(terms)
            or any(t not in self.spec.objects.get(k, ()) for t, k in zip(terms, kinds, strict=True))
        ):
            raise UsageError(f"@state: {'_'.join((predicate, *terms))} is not an atom of the café.")
        if predicate == "RobotNear":
            if value:
                self.kb[ROBOT].position = kb[terms[0]].position
            elif near(kb, terms[0]):
                raise UsageError("@state: say where the robot is instead (@place robot ...).")
        elif predicate == "On":
            if value:
                kb.retract_fact("Holding", terms[0])
                set_on(kb, terms[0], terms[1])
            else:
                kb.retract_fact("On", *terms)
        elif value:
            if predicate == "Holding":
                for fact in [f for f in stored(kb, "On") if f[1] == terms[0]]:
                    kb.retract_fact(*fact)
            kb.assert_fact(predicate, *terms)
        else:
            kb.retract_fact(predicate, *terms)
        self.physics(0.0)

    # --- goals ----------------------------------------------------------------------------------
    @cached_property
    def vocabulary(self) -> CafeVocabulary:
        return CafeVocabulary(self)

    def nouns(self) -> frozenset[str]:
        return self._nouns

    @cached_property
    def _nouns(self) -> frozenset[str]:
        phrases = (n.phrase for names in self.names.names.values() for n in names)
        return frozenset(p for p in phrases if " " in p)

    def goal_vocabulary(self) -> CafeVocabulary:
        """How requests become goals here (``goals.derive``): the café's words for its methods,
        states and places."""
        return self.vocabulary


_DOCS = {
    "drive_to": "Drive to a place or a thing.",
    "pick_up": "Pick up an item (the robot must be near it, and it must exist).",
    "make": "Make a makable item where it is made (the robot must be there).",
    "turn_on": "Switch an appliance on.",
    "turn_off": "Switch an appliance off.",
    "turn_down": "Turn the temperature down.",
    "turn_up": "Turn the temperature up.",
    "close": "Close the curtain.",
    "open": "Open the curtain.",
    "clean": "Clean a piece of furniture or the floor (the robot must be near it).",
}

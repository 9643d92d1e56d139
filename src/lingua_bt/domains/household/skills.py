"""The household robot's primitives: the controller's instructions, lifted, typed and guarded.

Each skill is a primitive method (typed parameters, preconditions, effects: what the planner and
the Subtree read) and a recipe: the controller instructions that carry it out in the World, found
when it starts. The declared conditions are a STRIPS summary of the PDDL rules (checked against
them in ``tests/domains/household/test_skills.py``); the World runs the rules themselves, with
their conditional and universal effects.

*Static guards* (``graspable``, ``support``, ``place``, ``switchable``, ``openable``: relations no
action changes) keep grounding small: the planner binds a parameter only to objects that pass
them (about 1,200 ground actions in a kitchen instead of about 150,000).

Picking a thing up walks to it first, and putting a thing on, in or next to another carries it
there: ``grasp`` and ``keep_on`` need no nearness, so a plan may fetch and open in any order and
a repair is one plan, not a plan inside a plan. What is done *at* a place (switching, opening,
pressing, turning) needs the robot near it, and the planner inserts the ``go_to``.

Some skills say what a rule's conditional effects do, so the planner can use them:
``heat_on(x, burner)`` (lighting a burner heats what is on it), ``heat_in(x, microwave)``,
``fill_at(x, sink)`` (the tap fills what stands in the sink), ``fill_at(x, fridge)`` (the
dispenser fills what the robot holds) switch the burner, microwave, tap or dispenser on;
``pour(x, y, c)`` pours the content c on.
"""

from __future__ import annotations

from collections.abc import Callable, Sequence
from dataclasses import dataclass

from lingua_bt.domains.base import primitive
from lingua_bt.domains.household.relations import Relations, toggle_rules
from lingua_bt.domains.household.rules import ROBOT
from lingua_bt.domains.household.world import World
from lingua_bt.memory.method import Method

Instruction = tuple[str, tuple[str, ...]]  # ("keep", ("Kettle", "On", "Sink"))
Recipe = Callable[[World, Relations, Sequence[str]], "list[Instruction] | str"]


@dataclass(frozen=True)
class Skill:
    method: Method
    recipe: Recipe

    @property
    def key(self) -> tuple[str, int]:
        return (self.method.label, len(self.method.params))


def held_to_fill_of(world: World) -> set[str]:
    """Containers whose own keep rule wants the container held, not near (the garbage bag)."""
    out = set()
    for name, rule in world.rules.items():
        if name.startswith("keep_"):
            oid = world.resolve(name.split("_", 2)[-1])
            if oid and any(
                lit.predicate == "Grasping" and lit.terms[-1].lower() == oid
                for lit in rule.precondition
            ):
                out.add(oid)
    return out


def _name(world: World, oid: str) -> str:
    return world.objects[oid].name if oid in world.objects else oid


def _simple(verb: str) -> Recipe:
    def recipe(world: World, rel: Relations, args: Sequence[str]) -> list[Instruction]:
        return [(verb, tuple(_name(world, a) for a in args))]

    return recipe


def _last(verb: str) -> Recipe:
    """A planning variant: the instruction takes only the first argument (or the last)."""

    def recipe(world: World, rel: Relations, args: Sequence[str]) -> list[Instruction]:
        return [(verb, (_name(world, args[-1] if verb == "moveto" else args[0]),))]

    return recipe


def _keep(how: str) -> Recipe:
    def recipe(world: World, rel: Relations, args: Sequence[str]) -> list[Instruction] | str:
        relation = how
        x, y = args[0], args[1]
        target = y
        if relation == "In" and rel.only_on(y):
            relation = "On"  # "in the sink": the rules put things on it
        if relation == "On" and not world.objects[y].affordances & {"IsPlaceableOn"}:
            # "on the stove": on one of its parts things can be put on; a lit burner first (a
            # pot put on a stove that is on is put on the fire), then a free one
            spots = [p for p in world.parts(y) if "IsPlaceableOn" in world.objects[p].affordances]
            free = {p for p in spots if not any(f[0] == "On" and f[2] == p for f in world.facts)}
            if spots:
                target = min(spots, key=lambda p: (not rel.flag(p, "on"), p not in free))
        keep = ("keep", (_name(world, x), relation, _name(world, target)))
        if target in world.near_robot() or (relation == "In" and y in held_to_fill_of(world)):
            return [keep]
        return [("moveto", (_name(world, target),)), keep]  # carry it there

    return recipe


def _fetch(world: World, rel: Relations, args: Sequence[str]) -> list[Instruction]:
    """Picking up walks to the thing first when it is out of reach."""
    grasp = ("grasp", (_name(world, args[0]),))
    if args[0] in world.near_robot():
        return [grasp]
    return [("moveto", (_name(world, args[0]),)), grasp]


def _fetch_holder(world: World, rel: Relations, args: Sequence[str]) -> list[Instruction] | str:
    """Picking up a content ("the coffee") picks up what holds it: one already held, else one
    within reach, else any that can be picked up."""
    holders = [h for h in rel.holders(args[0]) if ("IsGraspable", h) in world.facts]
    if not holders:
        return f"nothing I can pick up holds the {args[0].replace('_', ' ')}"
    held = [h for h in holders if ("Grasping", ROBOT, h) in world.facts]
    near = [h for h in holders if h in world.near_robot()]
    return _fetch(world, rel, [(held or near or holders)[0]])


def _switch(relation: str, wanted: bool) -> Recipe:
    """turn_on / turn_off / open / close: the rules that switch the flag of the thing (or of its
    parts, or of its owner), for each one not yet as wanted; the burners of a stove with
    something on them (else the first); of several ways (tv or remote), the one that can run."""

    def recipe(world: World, rel: Relations, args: Sequence[str]) -> list[Instruction] | str:
        x = args[0]
        family = rel.family(x)
        toggles = [
            (name, subject)
            for name, (subject, _, r) in sorted(toggle_rules(world).items())
            if r == relation and subject in family and _verb(name) in _verbs(relation, wanted)
        ]
        if not toggles:
            return f"I can't {_words(relation, wanted)} the {world.objects[x].words[-1]}"
        pending = [(n, s) for n, s in toggles if rel.flag(s, relation) != wanted]
        if not pending:
            return []
        by_subject: dict[str, list[str]] = {}
        for name, subject in pending:
            by_subject.setdefault(subject, []).append(name)
        subjects = list(by_subject)
        if len(subjects) > 1 and relation == "on":
            loaded = [s for s in subjects if any(f[0] == "On" and f[2] == s for f in world.facts)]
            subjects = loaded or subjects[:1]
        elif len(subjects) > 1:
            subjects = subjects[:1]
        out: list[Instruction] = []
        for subject in subjects:
            names = by_subject[subject]
            runnable = [n for n in names if not world.unmet(world.rules[n], [])]
            chosen = (runnable or names)[0]
            verb, _, target = chosen.partition("_")
            out.append((verb, (target,)))
        return out

    return recipe


def _verb(rule: str) -> str:
    return rule.partition("_")[0]


def _verbs(relation: str, wanted: bool) -> tuple[str, ...]:
    if relation == "open":
        return ("open",) if wanted else ("close",)
    return ("press", "turn")


def _words(relation: str, wanted: bool) -> str:
    return {("on", True): "turn on", ("on", False): "turn off", ("open", True): "open"}.get(
        (relation, wanted), "close"
    )


def _wait(world: World, rel: Relations, args: Sequence[str]) -> list[Instruction]:
    return [("wait", ())]


def _nothing(world: World, rel: Relations, args: Sequence[str]) -> list[Instruction]:
    return []


def skills(world: World, rel: Relations) -> list[Skill]:
    """Every primitive of this home (content ids as the knowledge base names them)."""
    water = rel.content_of.get("Water", "water")
    out = [
        Skill(
            primitive(
                "go_to",
                "o: object",
                pre=["place(?o)"],
                eff=["near(robot, ?o)"],
                doc="Go to a thing.",
            ),
            _simple("moveto"),
        ),
        Skill(
            primitive(
                "grasp",
                "o: portable",
                pre=["graspable(?o)", "not holding(robot, ?o)"],
                eff=["holding(robot, ?o)"],
                doc="Go to a thing and pick it up (the robot can hold several).",
            ),
            _fetch,
        ),
        Skill(
            primitive(
                "grasp",
                "o: content",
                doc="Pick up what holds a content (the mug with the coffee).",
            ),
            _fetch_holder,
        ),
        Skill(
            primitive(
                "release",
                "o: portable",
                pre=["holding(robot, ?o)"],
                doc="Let go of a thing where the robot is.",
            ),
            _simple("release"),
        ),
    ]
    on_pre = ["graspable(?x)", "surface(?y)", "holding(robot, ?x)"]
    in_pre = ["graspable(?x)", "container(?y)", "holding(robot, ?x)"]
    in_pre += ["not held_to_fill(?y)", "not closed(?y)"]
    out += [
        Skill(
            primitive(
                "keep_on",
                "x: portable, y: object",
                pre=on_pre,
                eff=["on(?x, ?y)", "not holding(robot, ?x)"],
                doc="Put a held thing on another (on a free burner of the stove).",
            ),
            _keep("On"),
        ),
        Skill(
            primitive(
                "keep_in",
                "x: portable, y: object",
                pre=in_pre,
                eff=["in(?x, ?y)", "not holding(robot, ?x)"],
                doc="Put a held thing into another (its door must be open).",
            ),
            _keep("In"),
        ),
        Skill(
            primitive(
                "keep_in",
                "x: portable, y: garbage bag",
                pre=["graspable(?x)", "holding(robot, ?x)", "holding(robot, ?y)"],
                eff=["in(?x, ?y)", "not holding(robot, ?x)"],
                doc="Put a held thing into a held garbage bag.",
            ),
            _keep("In"),
        ),
        Skill(
            primitive(
                "keep_near",
                "x: portable, y: object",
                pre=["graspable(?x)", "place(?y)", "holding(robot, ?x)"],
                doc="Put a held thing down next to another.",
            ),
            _keep("Near"),
        ),
    ]
    for relation, on, off, noun in (
        ("on", "turn_on", "turn_off", "on"),
        ("open", "open", "close", "open"),
    ):
        guard = "switchable" if relation == "on" else "openable"
        out += [
            Skill(
                primitive(
                    on,
                    "x: object",
                    pre=[f"{guard}(?x)", "near(robot, ?x)"],
                    eff=[f"{noun}(?x)"] + (["not closed(?x)"] if relation == "open" else []),
                    doc=f"{_words(relation, True).capitalize()} a thing (its switch, door or lid).",
                ),
                _switch(relation, True),
            ),
            Skill(
                primitive(
                    off,
                    "x: object",
                    pre=[f"{guard}(?x)", "near(robot, ?x)"],
                    eff=[f"not {noun}(?x)"] + (["closed(?x)"] if relation == "open" else []),
                    doc=f"{_words(relation, False).capitalize()} a thing.",
                ),
                _switch(relation, False),
            ),
        ]
    out.append(
        Skill(
            primitive(
                "open",
                "x: bag of chips",
                pre=["holding(robot, ?x)"],
                eff=["open(?x)"],
                doc="Open a bag the robot holds.",
            ),
            _switch("open", True),
        )
    )
    # planning variants of turn_on: what switching on does to the things it acts on
    for label, target, kind, where, effect in (
        ("heat_on", "portable", "stove fire", "on(?x, ?s)", "hot(?x)"),
        ("heat_in", "portable", "microwave", "in(?x, ?s)", "hot(?x)"),
        ("fill_at", "vessel", "sink", "on(?x, ?s)", f"filled_with(?x, {water})"),
        ("fill_at", "vessel", "fridge", "holding(robot, ?x)", f"filled_with(?x, {water})"),
    ):
        out.append(
            Skill(
                primitive(
                    label,
                    f"x: {target}, s: {kind}",
                    pre=["switchable(?s)", "graspable(?x)", "near(robot, ?s)", where, "not on(?s)"],
                    eff=["on(?s)", effect],
                    doc=f"Switch the {kind} on for a thing ({effect}).",
                ),
                _switch_last("on"),
            )
        )
    out += [
        Skill(
            primitive("press", "x: thing", pre=["near(robot, ?x)"], doc="Press a button."),
            _simple("press"),
        ),
        Skill(
            primitive("turn", "x: thing", pre=["near(robot, ?x)"], doc="Turn a knob."),
            _simple("turn"),
        ),
        Skill(
            primitive("pour", "x: portable", pre=["holding(robot, ?x)"], doc="Pour a thing out."),
            _simple("pour"),
        ),
        Skill(
            primitive(
                "pour",
                "x: portable, y: portable",
                pre=["holding(robot, ?x)", "holding(robot, ?y)"],
                doc="Pour what one held thing contains into another.",
            ),
            _simple("pour"),
        ),
        Skill(
            primitive(
                "pour",
                "x: vessel, y: vessel, c: content",
                pre=[
                    "graspable(?x)",
                    "graspable(?y)",
                    "container(?x)",
                    "container(?y)",
                    "available(?c)",
                    "may_contain(?x, ?c)",
                    "may_contain(?y, ?c)",
                    "holding(robot, ?x)",
                    "holding(robot, ?y)",
                    "filled_with(?x, ?c)",
                ],
                eff=["filled_with(?y, ?c)"],
                doc="Pour a content from one held thing into another.",
            ),
            _first_two("pour"),
        ),
        Skill(
            primitive(
                "scoop",
                "x: portable, y: portable",
                pre=[
                    "scoopable(?x)",
                    "graspable(?y)",
                    "holding(robot, ?x)",
                    "holding(robot, ?y)",
                    "scoops_left(?y)",
                ],
                eff=["scoops_left(?x)"],
                doc="Scoop from one held thing with another (a spoon from the ice cream).",
            ),
            _simple("scoop"),
        ),
        Skill(
            primitive(
                "squeeze",
                "x: portable, y: portable",
                pre=["squeezeable(?x)", "holding(robot, ?x)", "holding(robot, ?y)"],
                doc="Squeeze a held bottle into another held thing.",
            ),
            _simple("squeeze"),
        ),
        Skill(
            primitive(
                "insert",
                "x: cd, y: portable",
                pre=["graspable(?y)", "has_cd(?x)", "holding(robot, ?x)", "holding(robot, ?y)"],
                eff=["in(?x, ?y)", "has_cd(?y)", "not holding(robot, ?x)"],
                doc="Insert a held disc into another held thing (the xbox).",
            ),
            _simple("insert"),
        ),
        Skill(primitive("wait", doc="Wait a moment."), _wait),
        Skill(
            primitive(
                "ready", doc="Do nothing: the body of methods whose preconditions are the goal."
            ),
            _nothing,
        ),
    ]
    out += specialised(world, rel)
    return out


def _switch_last(relation: str) -> Recipe:
    inner = _switch(relation, True)

    def recipe(world: World, rel: Relations, args: Sequence[str]) -> list[Instruction] | str:
        return inner(world, rel, args[-1:])

    return recipe


def _first_two(verb: str) -> Recipe:
    def recipe(world: World, rel: Relations, args: Sequence[str]) -> list[Instruction]:
        return [(verb, tuple(_name(world, a) for a in args[:2]))]

    return recipe


def specialised(world: World, rel: Relations) -> list[Skill]:
    """``add``/``place`` for the objects the rules name (``add_Ramen_1``, ``place_Fork_1``): one
    overload per object class, its conditions translated from the rule."""
    out = []
    for name, rule in sorted(world.rules.items()):
        verb, _, target = name.partition("_")
        if verb not in ("add", "place") or len(rule.parameters) != 1:
            continue
        oid = world.resolve(target)
        if oid is None:
            continue
        kind = world.objects[oid].type
        binding = {rule.parameters[0]: "?x", target.lower(): "?a"}
        pre = ["graspable(?x)"]
        pre += [c for c in (translate(lit, binding, rel) for lit in rule.precondition) if c]
        eff = [
            c
            for c in (translate(e.literal, binding, rel) for e in rule.effects if not e.conditions)
            if c
        ]
        out.append(
            Skill(
                primitive(
                    verb, f"a: {kind}, x: portable", pre=pre, eff=eff, doc=f"The rule {name}."
                ),
                _simple(verb),
            )
        )
    return out


def translate(lit: object, binding: dict[str, str], rel: Relations) -> str | None:
    """A rule literal as a method condition: ``(Grasping Robot ?x)`` is ``holding(robot, ?x)``,
    ``(state ?x Ramen)`` is ``filled_with(?x, ramen)``, ``(state Spoon_1 ScoopsLeft)`` is
    ``scoops_left(spoon_1)``; None for what has no such form."""
    from lingua_bt.domains.household.rules import Literal
    from lingua_bt.domains.household.states import state_names

    assert isinstance(lit, Literal)
    terms = [binding.get(t.lower() if not t.startswith("?") else t, t) for t in lit.terms]
    terms = [t if t.startswith("?") else t.lower() for t in terms]
    neg = "not " if lit.negated else ""
    names = state_names()
    if lit.predicate == "Grasping":
        return f"{neg}holding({ROBOT}, {terms[1]})"
    if lit.predicate in ("In", "On", "Near"):
        return f"{neg}{lit.predicate.lower()}({terms[0]}, {terms[1]})"
    if lit.predicate == "state":
        state = names.canonical(lit.terms[1])
        if state in names.contents:
            return f"{neg}filled_with({terms[0]}, {rel.content_of.get(state, state.lower())})"
        spec = names.flags.get(state)
        return f"{neg}{spec.relation}({terms[0]})" if spec and spec.part is None else None
    return None

"""The simulator's rules: the repaired PDDL actions, compiled for execution, with their fixes.

``load_rules(path)`` repairs the file's text (``pddl_repair``), reads it with unified-planning's
PDDL reader (its answer kept on disk by ``rules_cache``), and compiles every action into a
``Rule``: parameters, a precondition (a conjunction of literals) and flat effects, each ``(forall
variables, conditions, literal)`` — the conditional and universal effects of the PDDL, every
condition read in the state before the action. Then the semantic defects found by simulating the
corpus's own demonstrations are fixed (``FIXES``, each
tested in ``tests/domains/household/test_rules.py``):

* ``pour-into`` writes ``(state Ramen ?y)``/``(state Egg ?y)``: arguments reversed;
* ``press_MicrowaveButton`` heats ``(In Microwave ?o)`` while every ``keep`` asserts
  ``(In ?x Microwave)``, so nothing ever heated: the test is turned round;
* ``squeeze``'s vanilla branch tests and sets the *target* (a no-op): it tests the bottle;
* the stove actions name ``StoveFire1..4`` where every environment says ``StoveFire_1..4``;
* ``keep_In_FridgeLeft``/``Right`` put things in objects no environment has: in the ``Fridge``;
* ``moveto`` clears ``Near(?o, other)`` (the *target* is no longer near anything) instead of the
  robot's own nearness, so the robot ended up near every place it visited: it clears
  ``Near(Robot, other)`` for everything it is not holding (the corpus's own simulator ran the rule
  as written, and its human demonstrations rely on it: ``load_rules(..., skip=("moveto-leaves",))``
  gives that simulator, ``World.nearness`` "visited");
* ``pour``/``pour-into`` move eleven contents but not chips or garbage (``Chips``/``Garbage`` from
  ``HasChips``/``HasGarbage``): every content of ``states.yaml`` is poured.
"""

from __future__ import annotations

import tempfile
from collections.abc import Callable, Iterable
from dataclasses import dataclass, replace
from pathlib import Path
from typing import Any

from lingua_bt.domains.household import rules_cache
from lingua_bt.domains.household.pddl_repair import read_domain, repaired_text
from lingua_bt.domains.household.states import state_names
from lingua_bt.errors import UsageError

ROBOT = "robot"


@dataclass(frozen=True)
class Literal:
    """``(Near Robot ?o)``, ``(not (Grasping Robot ?o))`` or ``(= ?o ?other)``; terms are
    variables (``?o``), object names (``Microwave``) or state names (``Water``)."""

    predicate: str
    terms: tuple[str, ...]
    negated: bool = False

    def __str__(self) -> str:
        atom = f"({self.predicate} {' '.join(self.terms)})"
        return f"(not {atom})" if self.negated else atom

    def negate(self) -> Literal:
        return replace(self, negated=not self.negated)

    def to_dict(self) -> list[Any]:
        return [self.predicate, list(self.terms), self.negated]

    @staticmethod
    def from_dict(d: list[Any]) -> Literal:
        predicate, terms, negated = d
        return Literal(str(predicate), tuple(str(t) for t in terms), bool(negated))


@dataclass(frozen=True)
class Effect:
    variables: tuple[str, ...]
    conditions: tuple[Literal, ...]
    literal: Literal

    def to_dict(self) -> dict[str, Any]:
        return {
            "variables": list(self.variables),
            "conditions": [c.to_dict() for c in self.conditions],
            "literal": self.literal.to_dict(),
        }

    @staticmethod
    def from_dict(d: dict[str, Any]) -> Effect:
        return Effect(
            tuple(str(v) for v in d["variables"]),
            tuple(Literal.from_dict(c) for c in d["conditions"]),
            Literal.from_dict(d["literal"]),
        )


@dataclass(frozen=True)
class Rule:
    name: str
    parameters: tuple[str, ...]
    precondition: tuple[Literal, ...]
    effects: tuple[Effect, ...]
    fixed: tuple[str, ...] = ()  # the names of the fixes applied to it

    def __str__(self) -> str:
        return f"{self.name}({', '.join(self.parameters)})"

    def to_dict(self) -> dict[str, Any]:
        """The rule as read (the names of fixes are not kept: fixes are applied on loading)."""
        return {
            "name": self.name,
            "parameters": list(self.parameters),
            "precondition": [lit.to_dict() for lit in self.precondition],
            "effects": [e.to_dict() for e in self.effects],
        }

    @staticmethod
    def from_dict(d: dict[str, Any]) -> Rule:
        return Rule(
            str(d["name"]),
            tuple(str(p) for p in d["parameters"]),
            tuple(Literal.from_dict(lit) for lit in d["precondition"]),
            tuple(Effect.from_dict(e) for e in d["effects"]),
        )


# --- from unified-planning's model ----------------------------------------------------------------
def _term(node: Any) -> str:
    if node.is_parameter_exp():
        return f"?{node.parameter().name}"
    if node.is_variable_exp():
        return f"?{node.variable().name}"
    if node.is_object_exp():
        return str(node.object().name)
    raise UsageError(f"domainKnowledge.pddl: a term I can't read: {node}")


def _literals(node: Any, names: dict[str, str]) -> list[Literal]:
    """A condition as literals; predicate names as the file writes them (``names``: the reader
    lower-cases them)."""
    if node.is_true():
        return []
    if node.is_and():
        return [lit for arg in node.args for lit in _literals(arg, names)]
    if node.is_not():
        return [lit.negate() for lit in _literals(node.arg(0), names)]
    if node.is_equals():
        return [Literal("=", (_term(node.arg(0)), _term(node.arg(1))))]
    if node.is_fluent_exp():
        name = names.get(str(node.fluent().name), str(node.fluent().name))
        terms = tuple(_term(a) for a in node.args)
        if name == "state" and len(terms) == 2 and not terms[1].startswith("?"):
            terms = (terms[0], state_names().canonical(terms[1]))  # Water, not water
        return [Literal(name, terms)]
    raise UsageError(f"domainKnowledge.pddl: a condition I can't read: {node}")


def _effect(effect: Any, names: dict[str, str]) -> Effect:
    (literal,) = _literals(effect.fluent, names)
    if effect.value.is_false():
        literal = literal.negate()
    variables = tuple(sorted(f"?{v.name}" for v in getattr(effect, "forall", ()) or ()))
    return Effect(variables, tuple(_literals(effect.condition, names)), literal)


def read_rules(text: str) -> dict[str, Rule]:
    """The repaired rules as unified-planning's PDDL reader reads them, before the fixes. The
    reader takes seconds, so its answer is kept on disk (``rules_cache``), keyed by the repaired
    text it was given: a change to the file or to the repairs reads it afresh."""
    repaired, _ = repaired_text(text)
    cached = rules_cache.load(repaired)
    if cached is not None:
        try:
            return {r.name: r for r in (Rule.from_dict(d) for d in cached)}
        except (AttributeError, KeyError, TypeError, ValueError):
            pass  # not what this version writes: read the file again
    rules = parse_rules(repaired)
    rules_cache.save(repaired, [r.to_dict() for r in rules.values()])
    return rules


def parse_rules(repaired: str) -> dict[str, Rule]:
    """Read repaired PDDL text with unified-planning's reader and compile its actions."""
    from unified_planning.io import PDDLReader  # a large library: only when a home is loaded

    predicates, raw = read_domain(repaired)
    names = {str(p[0]).lower(): str(p[0]) for p in predicates if isinstance(p, list) and p}
    written = {a.name.lower(): a.name for a in raw}
    with tempfile.TemporaryDirectory() as tmp:
        path = Path(tmp) / "domain.pddl"
        path.write_text(repaired, encoding="utf-8")
        try:
            model = PDDLReader().parse_problem(str(path))
        except Exception as err:  # the reader raises several kinds; all mean "bad file"
            first = str(err).strip().splitlines()[:1]
            raise UsageError(f"domainKnowledge.pddl can't be read: {first}") from None
    rules = {}
    for action in model.actions:
        name = written.get(str(action.name), str(action.name))
        rules[name] = Rule(
            name,
            tuple(f"?{p.name}" for p in action.parameters),
            tuple(lit for pre in action.preconditions for lit in _literals(pre, names)),
            tuple(_effect(e, names) for e in action.effects),
        )
    return rules


def fixed(rules: dict[str, Rule], skip: Iterable[str] = ()) -> dict[str, Rule]:
    """The rules with the semantic fixes applied (but those named in ``skip``)."""
    out = dict(rules)
    for fix in FIXES:
        if fix.name in skip:
            continue
        for key, rule in list(out.items()):
            changed = fix.apply(rule)
            if changed != rule:
                out[key] = replace(changed, fixed=(*rule.fixed, fix.name))
    return out


def compile_rules(text: str, skip: Iterable[str] = ()) -> dict[str, Rule]:
    """Repair, read with unified-planning's PDDL reader (or its cached answer), and fix."""
    return fixed(read_rules(text), skip)


def load_rules(path: Path, skip: Iterable[str] = ()) -> dict[str, Rule]:
    try:
        text = path.read_text(encoding="utf-8", errors="replace")
    except OSError as err:
        raise UsageError(f"can't read {path}: {err.strerror or err}") from None
    return compile_rules(text, skip)


# --- the semantic fixes --------------------------------------------------------------------------
@dataclass(frozen=True)
class Fix:
    name: str
    doc: str
    apply: Callable[[Rule], Rule]


def _map_literals(rule: Rule, fn: Callable[[Literal], Literal]) -> Rule:
    return replace(
        rule,
        precondition=tuple(fn(lit) for lit in rule.precondition),
        effects=tuple(
            Effect(e.variables, tuple(fn(c) for c in e.conditions), fn(e.literal))
            for e in rule.effects
        ),
    )


def _is_state_name(term: str) -> bool:
    names = state_names()
    return not term.startswith("?") and (
        names.canonical(term) in names.contents or names.canonical(term) in names.flags
    )


def _reversed_state(rule: Rule) -> Rule:
    def fix(lit: Literal) -> Literal:
        if lit.predicate == "state" and _is_state_name(lit.terms[0]) and lit.terms[1][:1] == "?":
            return replace(lit, terms=(lit.terms[1], state_names().canonical(lit.terms[0])))
        return lit

    return _map_literals(rule, fix)


def _microwave_contents(rule: Rule) -> Rule:
    if rule.name != "press_MicrowaveButton":
        return rule

    def fix(lit: Literal) -> Literal:
        if (
            lit.predicate == "In"
            and lit.terms[0].lower() == "microwave"
            and lit.terms[1][:1] == "?"
        ):
            return replace(lit, terms=(lit.terms[1], lit.terms[0]))
        return lit

    return _map_literals(rule, fix)


def _squeeze_vanilla(rule: Rule) -> Rule:
    if rule.name != "squeeze":
        return rule
    source, target = rule.parameters[0], rule.parameters[1]
    effects = []
    for e in rule.effects:
        conditions = tuple(
            replace(c, terms=(source, *c.terms[1:]))
            if c.predicate == "state" and c.terms[0] == target and c == e.literal
            else c
            for c in e.conditions
        )
        effects.append(Effect(e.variables, conditions, e.literal))
    return replace(rule, effects=tuple(effects))


def _renamed(old_to_new: dict[str, str]) -> Callable[[Rule], Rule]:
    def apply(rule: Rule) -> Rule:
        lower = {k.lower(): v for k, v in old_to_new.items()}  # the reader lower-cases names

        def fix(lit: Literal) -> Literal:
            if lit.predicate == "state":  # a state name (Stove's StoveFire1) is not an object
                first = lower.get(lit.terms[0].lower(), lit.terms[0])
                return replace(lit, terms=(first, *lit.terms[1:]))
            return replace(lit, terms=tuple(lower.get(t.lower(), t) for t in lit.terms))

        return _map_literals(rule, fix)

    return apply


def _moveto_leaves(rule: Rule) -> Rule:
    if rule.name != "moveto":
        return rule
    target = rule.parameters[0]
    effects = []
    for e in rule.effects:
        lit = e.literal
        if lit.predicate == "Near" and lit.negated and lit.terms[0] == target:
            lit = replace(lit, terms=(ROBOT.capitalize(), lit.terms[1]))
        effects.append(Effect(e.variables, e.conditions, lit))
    return replace(rule, effects=tuple(effects))


def _pour_everything(rule: Rule) -> Rule:
    if rule.name not in ("pour", "pour-into"):
        return rule
    mentioned = {e.literal.terms[1] for e in rule.effects if e.literal.predicate == "state"} | {
        c.terms[1] for e in rule.effects for c in e.conditions if c.predicate == "state"
    }
    missing = [c for c in state_names().contents if c not in mentioned]
    extra: list[Effect] = []
    if rule.name == "pour":
        x = rule.parameters[0]
        extra = [Effect((), (), Literal("state", (x, c), True)) for c in missing]
    else:
        x, y = rule.parameters[:2]
        extra = [Effect((), (Literal("state", (x, c)),), Literal("state", (y, c))) for c in missing]
    return replace(rule, effects=rule.effects + tuple(extra))


FIXES: tuple[Fix, ...] = (
    Fix("reversed-state", "pour-into's (state Ramen ?y) is (state ?y Ramen)", _reversed_state),
    Fix("microwave-contents", "the microwave heats what is In it", _microwave_contents),
    Fix("squeeze-vanilla", "squeeze passes the bottle's vanilla on", _squeeze_vanilla),
    Fix(
        "stove-fire-names",
        "StoveFire1..4 are the objects StoveFire_1..4",
        _renamed({f"StoveFire{n}": f"StoveFire_{n}" for n in range(1, 5)}),
    ),
    Fix(
        "fridge-compartments",
        "FridgeLeft/FridgeRight are the Fridge",
        _renamed({"FridgeLeft": "Fridge", "FridgeRight": "Fridge"}),
    ),
    Fix("moveto-leaves", "moving away ends the robot's nearness to the old place", _moveto_leaves),
    Fix("pour-everything", "pouring moves every content, chips and garbage too", _pour_everything),
)


def rule_names(rules: Iterable[Rule]) -> list[str]:
    return sorted(r.name for r in rules)

"""The simulator's rules: the repaired PDDL actions, compiled for execution, with their fixes.

``load_rules(path)`` repairs the file's text (``pddl_repair``), parses it with the ``pddl``
library, and compiles every action into a ``Rule``: parameters, a precondition (a conjunction of
literals) and flat effects, each ``(forall variables, conditions, literal)`` — the conditional and
universal effects of the PDDL, every condition read in the state before the action. Then the
semantic defects found by simulating the corpus's own demonstrations are fixed (``FIXES``, each
tested in ``tests/domains/household/test_rules.py``):

* ``pour-into`` writes ``(state Ramen ?y)``/``(state Egg ?y)``: arguments reversed;
* ``press_MicrowaveButton`` heats ``(In Microwave ?o)`` while every ``keep`` asserts
  ``(In ?x Microwave)``, so nothing ever heated: the test is turned round;
* ``squeeze``'s vanilla branch tests and sets the *target* (a no-op): it tests the bottle;
* the stove actions name ``StoveFire1..4`` where every environment says ``StoveFire_1..4``;
* ``keep_In_FridgeLeft``/``Right`` put things in objects no environment has: in the ``Fridge``;
* ``moveto`` clears ``Near(?o, other)`` (the *target* is no longer near anything) instead of the
  robot's own nearness, so the robot ended up near every place it visited: it clears
  ``Near(Robot, other)`` for everything it is not holding;
* ``pour``/``pour-into`` move eleven contents but not chips or garbage (``Chips``/``Garbage`` from
  ``HasChips``/``HasGarbage``): every content of ``states.yaml`` is poured.
"""

from __future__ import annotations

import tempfile
from collections.abc import Callable, Iterable
from dataclasses import dataclass, replace
from pathlib import Path

from pddl.logic.base import And, Not
from pddl.logic.effects import Forall, When
from pddl.logic.predicates import EqualTo, Predicate

from lingua_bt.domains.household.pddl_repair import repaired_text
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


@dataclass(frozen=True)
class Effect:
    variables: tuple[str, ...]
    conditions: tuple[Literal, ...]
    literal: Literal


@dataclass(frozen=True)
class Rule:
    name: str
    parameters: tuple[str, ...]
    precondition: tuple[Literal, ...]
    effects: tuple[Effect, ...]
    fixed: tuple[str, ...] = ()  # the names of the fixes applied to it

    def __str__(self) -> str:
        return f"{self.name}({', '.join(self.parameters)})"


# --- from the pddl library's formulas -------------------------------------------------------------
def _term(t: object) -> str:
    name = str(getattr(t, "name", t))
    return f"?{name}" if type(t).__name__ == "Variable" else name


def _literals(formula: object) -> list[Literal]:
    if isinstance(formula, And):
        return [lit for op in formula.operands for lit in _literals(op)]
    if isinstance(formula, Not):
        return [lit.negate() for lit in _literals(formula.argument)]
    if isinstance(formula, EqualTo):
        return [Literal("=", (_term(formula.left), _term(formula.right)))]
    if isinstance(formula, Predicate):
        return [Literal(str(formula.name), tuple(_term(t) for t in formula.terms))]
    raise UsageError(f"domainKnowledge.pddl: a condition I can't read: {formula}")


def _effects(formula: object, variables: tuple[str, ...] = ()) -> list[Effect]:
    if isinstance(formula, And):
        return [e for op in formula.operands for e in _effects(op, variables)]
    if isinstance(formula, Forall):
        bound = tuple(sorted(f"?{v.name}" for v in formula.variables))
        return _effects(formula.effect, (*variables, *bound))
    if isinstance(formula, When):
        conditions = tuple(_literals(formula.condition))
        return [
            Effect(e.variables, conditions + e.conditions, e.literal)
            for e in _effects(formula.effect, variables)
        ]
    return [Effect(variables, (), lit) for lit in _literals(formula)]


def compile_rules(text: str) -> dict[str, Rule]:
    """Repair, parse with ``pddl`` and compile; the fixes are applied after."""
    from pddl import parse_domain  # builds its grammar: only when a home is loaded

    repaired, _ = repaired_text(text)
    with tempfile.TemporaryDirectory() as tmp:
        path = Path(tmp) / "domain.pddl"
        path.write_text(repaired, encoding="utf-8")
        try:
            domain = parse_domain(path)
        except Exception as err:  # the library raises several kinds; all mean "bad file"
            first = str(err).strip().splitlines()[:1]
            raise UsageError(f"domainKnowledge.pddl can't be parsed: {first}") from None
    rules = {}
    for action in domain.actions:
        name = str(action.name)
        rules[name] = Rule(
            name,
            tuple(f"?{p.name}" for p in action.parameters),
            tuple(_literals(action.precondition)) if action.precondition is not None else (),
            tuple(_effects(action.effect)) if action.effect is not None else (),
        )
    for fix in FIXES:
        for name, rule in list(rules.items()):
            fixed = fix.apply(rule)
            if fixed != rule:
                rules[name] = replace(fixed, fixed=(*rule.fixed, fix.name))
    return rules


def load_rules(path: Path) -> dict[str, Rule]:
    try:
        text = path.read_text(encoding="utf-8", errors="replace")
    except OSError as err:
        raise UsageError(f"can't read {path}: {err.strerror or err}") from None
    return compile_rules(text)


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
            return replace(lit, terms=(lit.terms[1], lit.terms[0]))
        return lit

    return _map_literals(rule, fix)


def _microwave_contents(rule: Rule) -> Rule:
    if rule.name != "press_MicrowaveButton":
        return rule

    def fix(lit: Literal) -> Literal:
        if lit.predicate == "In" and lit.terms[0] == "Microwave" and lit.terms[1][:1] == "?":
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
        def fix(lit: Literal) -> Literal:
            if lit.predicate == "state":  # a state name (Stove's StoveFire1) is not an object
                return replace(
                    lit, terms=(old_to_new.get(lit.terms[0], lit.terms[0]), *lit.terms[1:])
                )
            return replace(lit, terms=tuple(old_to_new.get(t, t) for t in lit.terms))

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

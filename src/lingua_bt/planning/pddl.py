"""PDDL for what the robot knows: its methods as a typed domain, a world and a goal as a problem.

``PddlWriter(methods, kb)`` writes the methods that have effects (primitives and learned methods
alike) as a typed PDDL domain, and ``problem(goal)`` the knowledge base's objects and facts with a
goal, so any planner that reads PDDL (Fast Downward, pyperplan, VAL) sees the same problem as ours.

* Types are the knowledge base's ``TypeHierarchy``; its root ``thing`` is PDDL's ``object``.
* Terms of conditions that are not parameters (``robot`` in ``at(robot, ?t)``) are constants.
* Negative preconditions and goals are written natively (``:negative-preconditions``), or, for
  STRIPS-only planners such as pyperplan, compiled away (``negation="complement"``): a twin
  predicate ``not-p`` that every effect on ``p`` keeps up to date, true initially of every tuple
  of the right types where ``p`` is false (the standard compilation).
* Effects are a list of ``EffectClause``s, each with a condition (empty: unconditional) and
  variables of its own (``forall``): a method's conditional effects (a learned method's per-branch
  effects, a primitive's "opening drops what it holds into the container below") are written
  with ``(when ...)`` and ``(forall ...)`` under ``:conditional-effects``. For STRIPS-only
  planners (``effects="split"``) an action with ``when`` clauses becomes one action per way its
  conditions can turn out (all of a clause's conditions hold, or the first that fails fails),
  each with those tests as preconditions and the effects that follow: exact, as the conditions
  are read in the state the action starts in. A clause over ``forall`` variables cannot be
  split without grounding and is left out (``dropped`` names the actions it was in).
* Names: PDDL names are case-insensitive letters, digits, ``-`` and ``_``, starting with a letter.
  ``Names`` maps our ids, types and predicates to valid, distinct PDDL names and back (a type
  named ``object``, PDDL's root, becomes ``object_``), so a plan read back names our objects.
  PDDL gives a predicate one arity and an action one signature, where we allow several: a
  predicate used with two arities (the household's ``on(x)``, switched on, and ``on(x, y)``) is
  one predicate per arity (``on_1``, ``on_2``), and overloads of a label (``keep_in`` for any
  container and for a garbage bag) are one action each, named with their parameter types
  (``action_of`` reads a plan's action name back).
* The initial state lists the facts of the predicates the domain and goal mention, from
  ``kb.facts_of`` (stored facts, or a computed relation's own listing; a computed relation that
  cannot list its facts is tested on every tuple of the argument types).

The writer is hand-made: PDDL is a small text format, and the ``pddl`` package's object model
would pin an older ``lark`` than the parser uses.
"""

from __future__ import annotations

import itertools
import re
from collections import Counter
from collections.abc import Iterable, Sequence
from dataclasses import dataclass, replace

from lingua_bt.memory.method import Condition, Method, Parameter
from lingua_bt.world.kb import Fact, KnowledgeBase, TypeHierarchy

Key = tuple[str, int]  # a predicate and its arity

RESERVED = {
    "object", "either", "and", "or", "not", "imply", "when", "forall", "exists", "define",
    "domain", "problem", "action", "parameters", "precondition", "effect", "types", "constants",
    "predicates", "objects", "init", "goal", "requirements",
}  # fmt: skip


@dataclass(frozen=True)
class EffectClause:
    """Effects that happen when ``when`` holds in the state the action starts in (empty: always)."""

    effects: tuple[Condition, ...]
    when: tuple[Condition, ...] = ()
    forall: tuple[Parameter, ...] = ()  # variables of the clause's own, not the action's


@dataclass(frozen=True)
class ActionSchema:
    """One PDDL action: typed parameters, a conjunction of literals, effect clauses."""

    name: str
    params: tuple[Parameter, ...]
    preconditions: tuple[Condition, ...]
    clauses: tuple[EffectClause, ...]

    @staticmethod
    def of(method: Method) -> ActionSchema:
        """A method's action: its effects, and a clause per conditional effect."""
        clauses = [EffectClause(method.effects)] if method.effects else []
        clauses += [EffectClause(c.effects, c.when, c.forall) for c in method.conditional_effects]
        return ActionSchema(method.label, method.params, method.preconditions, tuple(clauses))

    def conditions(self) -> Iterable[Condition]:
        yield from self.preconditions
        for clause in self.clauses:
            yield from clause.when
            yield from clause.effects

    def scopes(self) -> Iterable[tuple[dict[str, str], Sequence[Condition]]]:
        """Each group of conditions with the types of the variables it may use."""
        params = {p.name: p.type for p in self.params}
        yield params, self.preconditions
        for clause in self.clauses:
            yield (
                {**params, **{v.name: v.type for v in clause.forall}},
                (
                    *clause.when,
                    *clause.effects,
                ),
            )

    def split(self, limit: int = 64) -> list[ActionSchema]:
        """The STRIPS actions this one is (see the module's docstring); ``clauses`` over
        ``forall`` variables are left out. More than ``limit`` of them is a ``ValueError``."""
        always = [
            c
            for clause in self.clauses
            if not clause.when and not clause.forall
            for c in clause.effects
        ]
        ways = [_outcomes(clause) for clause in self.clauses if clause.when and not clause.forall]
        if len(list(itertools.islice(itertools.product(*ways), limit + 1))) > limit:
            raise ValueError(f"{self.name} has more than {limit} ways its effects can turn out")
        out = []
        for combination in itertools.product(*ways):
            tests = [*self.preconditions, *(c for tested, _ in combination for c in tested)]
            effects = [*always, *(c for _, happen in combination for c in happen)]
            if effects and not _contradictory(tests):
                pre, happen = tuple(dict.fromkeys(tests)), tuple(dict.fromkeys(effects))
                out.append(ActionSchema(self.name, self.params, pre, (EffectClause(happen),)))
        return out


def _outcomes(clause: EffectClause) -> list[tuple[tuple[Condition, ...], tuple[Condition, ...]]]:
    """The ways a clause's conditions can turn out, as (tests, effects): all hold, or the first
    that fails (the ones before it holding)."""
    ways = [(clause.when, clause.effects)]
    for i, c in enumerate(clause.when):
        ways.append(((*clause.when[:i], replace(c, negated=not c.negated)), ()))
    return ways


def _contradictory(tests: Sequence[Condition]) -> bool:
    seen = {(c.predicate, c.terms, c.negated) for c in tests}
    return any((p, terms, not negated) in seen for p, terms, negated in seen)


class Names:
    """Our names ↔ valid, distinct PDDL names (one namespace: PDDL keeps few apart safely)."""

    def __init__(self, fixed: dict[str, str] | None = None) -> None:
        self._to: dict[str, str] = dict(fixed or {})
        self._back: dict[str, str] = {v: k for k, v in self._to.items()}

    def __call__(self, ours: str) -> str:
        found = self._to.get(ours)
        if found is not None:
            return found
        base = re.sub(r"[^a-z0-9_-]", "_", ours.lower()) or "x"
        if not base[0].isalpha():
            base = "x" + base
        if base in RESERVED:
            base += "_"
        name, n = base, 1
        while name in self._back:
            n += 1
            name = f"{base}-{n}"
        self._to[ours], self._back[name] = name, ours
        return name

    def ours(self, name: str) -> str:
        """The id, type or predicate a PDDL name stands for (planners print names lower-case)."""
        return self._back[name.lower()]


class PddlWriter:
    """Writes a domain for ``methods`` over the types of ``kb``, and problems in ``kb``'s world."""

    def __init__(
        self,
        methods: Iterable[Method | ActionSchema],
        kb: KnowledgeBase,
        name: str = "lingua",
        negation: str = "native",
        effects: str = "when",
    ) -> None:
        if negation not in ("native", "complement"):
            raise ValueError(f"negation must be 'native' or 'complement', not {negation!r}")
        if effects not in ("when", "split"):
            raise ValueError(f"effects must be 'when' or 'split', not {effects!r}")
        self.kb, self.name, self.negation = kb, name, negation
        self.schemas = [
            m if isinstance(m, ActionSchema) else ActionSchema.of(m)
            for m in methods
            if isinstance(m, ActionSchema) or m.effects or m.conditional_effects
        ]
        self.names = Names({TypeHierarchy.ROOT: "object"})  # our root is PDDL's root
        uses = Counter(s.name for s in self.schemas)
        keys = [
            ".".join([s.name, *(p.type for p in s.params)]) if uses[s.name] > 1 else s.name
            for s in self.schemas
        ]
        # the actions written: (name key, the schema it stands for, what is written)
        self._actions: list[tuple[str, ActionSchema, ActionSchema]] = []
        for key, schema in zip(keys, self.schemas, strict=True):
            written = schema.split() if effects == "split" else [schema]
            for n, variant in enumerate(written, 1):
                self._actions.append((f"{key}.{n}" if len(written) > 1 else key, schema, variant))
        self.dropped = sorted(  # actions whose forall clauses STRIPS could not keep
            {
                s.name
                for s in self.schemas
                if effects == "split" and any(c.forall for c in s.clauses)
            }
        )
        self._arities: dict[str, set[int]] = {}
        for c in (c for schema in self._written() for c in schema.conditions()):
            self._arities.setdefault(c.predicate, set()).add(len(c.terms))

    def _written(self) -> list[ActionSchema]:
        return [written for _, _, written in self._actions]

    def action_of(self, name: str) -> ActionSchema:
        """The schema a plan's action name stands for (planners print names lower-case)."""
        ours = self.names.ours(name)
        return next(schema for key, schema, _ in self._actions if key == ours)

    # --- what the domain mentions ---------------------------------------------------------
    def _constants(self) -> list[str]:
        found = {
            t
            for s in self._written()
            for c in s.conditions()
            for t in c.terms
            if not t.startswith("?")
        }
        return sorted(found)

    def _type_of(self, term: str, params: dict[str, str]) -> str:
        if term.startswith("?"):
            return params.get(term[1:], "thing")
        thing = self.kb.get(term)
        return thing.type if thing is not None else "thing"

    def _common(self, a: str, b: str) -> str:
        ancestors = self.kb.types.ancestors(a)
        return next(t for t in self.kb.types.ancestors(b) if t in ancestors)

    def signatures(self, goal: Sequence[Condition] = ()) -> dict[Key, list[str]]:
        """Each predicate's argument types, per arity: the nearest common type of everything it is
        used with in the methods and the goal."""
        found: dict[Key, list[str]] = {}

        def use(c: Condition, params: dict[str, str]) -> None:
            types = [self._type_of(t, params) for t in c.terms]
            key = (c.predicate, len(c.terms))
            seen = found.setdefault(key, types)
            found[key] = [self._common(a, b) for a, b in zip(seen, types, strict=True)]

        for s in self._written():
            for scope, conditions in s.scopes():
                for c in conditions:
                    use(c, scope)
        for c in goal:
            use(c, {})
        return found

    def _negated(self, goal: Sequence[Condition]) -> set[Key]:
        tests = [c for s in self._written() for c in s.preconditions]
        tests += [c for s in self._written() for clause in s.clauses for c in clause.when]
        return {(c.predicate, len(c.terms)) for c in (*tests, *goal) if c.negated}

    # --- writing ----------------------------------------------------------------------------
    def _predicate(self, key: Key, twin: bool = False) -> str:
        """The PDDL name of a predicate of one arity (or of its complement twin)."""
        predicate, arity = key
        arities = self._arities.get(predicate, set()) | {arity}
        ours = f"{predicate}_{arity}" if len(arities) > 1 else predicate
        # '-' never occurs in our predicates: the twin has a name of its own
        return self.names(f"not-{ours}" if twin else ours)

    def _atom(self, c: Condition, twin: bool = False) -> str:
        words = [self._predicate((c.predicate, len(c.terms)), twin)]
        words += [f"?{self.names(t[1:])}" if t.startswith("?") else self.names(t) for t in c.terms]
        return f"({' '.join(words)})"

    def _test(self, c: Condition, negated: set[Key]) -> str:
        """A literal that is tested (precondition, goal, effect condition)."""
        if not c.negated:
            return self._atom(c)
        if self.negation == "complement" and (c.predicate, len(c.terms)) in negated:
            return self._atom(c, twin=True)
        return f"(not {self._atom(c)})"

    def _change(self, c: Condition, negated: set[Key]) -> list[str]:
        atom = self._atom(c)
        out = [f"(not {atom})" if c.negated else atom]
        if self.negation == "complement" and (c.predicate, len(c.terms)) in negated:
            twin = self._atom(c, twin=True)
            out.append(twin if c.negated else f"(not {twin})")
        return out

    @staticmethod
    def _and(parts: Sequence[str]) -> str:
        return parts[0] if len(parts) == 1 else f"(and {' '.join(parts)})"

    def requirements(self, goal: Sequence[Condition] = ()) -> list[str]:
        needed = [":strips", ":typing"]
        if self.negation == "native" and self._negated(goal):
            needed.append(":negative-preconditions")
        if any(clause.when or clause.forall for s in self._written() for clause in s.clauses):
            needed.append(":conditional-effects")
        return needed

    def domain(self, goal: Sequence[Condition] = ()) -> str:
        """The domain text. ``goal``: conditions the problem will ask for (their predicates are
        declared too, and their negations compiled when ``negation="complement"``)."""
        negated = self._negated(goal)
        signatures = self.signatures(goal)
        types = self._types(signatures)
        lines = [f"(define (domain {self.names(self.name)})"]
        lines.append(f"  (:requirements {' '.join(self.requirements(goal))})")
        lines.append(f"  (:types {' '.join(types)})")
        constants = self._constants()
        if constants:
            declared = " ".join(
                f"{self.names(c)} - {self.names(self._type_of(c, {}))}" for c in constants
            )
            lines.append(f"  (:constants {declared})")
        preds = []
        for key, args in sorted(signatures.items()):
            typed = " ".join(f"?x{i} - {self.names(t)}" for i, t in enumerate(args))
            twins = [True] if key in negated and self.negation == "complement" else []
            for twin in [False, *twins]:
                preds.append(f"({self._predicate(key, twin)}{' ' + typed if typed else ''})")
        lines.append(f"  (:predicates {' '.join(preds)})")
        for action, _, written in self._actions:
            lines.extend(self._action(written, self.names(action), negated))
        lines.append(")")
        return "\n".join(lines) + "\n"

    def _action(self, s: ActionSchema, name: str, negated: set[Key]) -> list[str]:
        params = " ".join(f"?{self.names(p.name)} - {self.names(p.type)}" for p in s.params)
        out = [f"  (:action {name}", f"   :parameters ({params})"]
        pre = [self._test(c, negated) for c in s.preconditions]
        out.append(f"   :precondition {self._and(pre) if pre else '(and)'}")  # some need one
        effects: list[str] = []
        for clause in s.clauses:
            changes = [e for c in clause.effects for e in self._change(c, negated)]
            if not changes:
                continue
            effect = self._and(changes)
            if clause.when:
                when = self._and([self._test(c, negated) for c in clause.when])
                effect = f"(when {when} {effect})"
            if clause.forall:
                typed = " ".join(
                    f"?{self.names(v.name)} - {self.names(v.type)}" for v in clause.forall
                )
                effect = f"(forall ({typed}) {effect})"
            if clause.when or clause.forall:
                effects.append(effect)
            else:
                effects.extend(changes)
        out.append(f"   :effect {self._and(effects) if effects else '(and)'})")
        return out

    def _types(self, signatures: dict[Key, list[str]]) -> list[str]:
        used = {t.type for t in self.kb.things()}
        used |= {p.type for s in self._written() for p in s.params}
        used |= {v.type for s in self._written() for clause in s.clauses for v in clause.forall}
        used |= {t for args in signatures.values() for t in args}
        declared: dict[str, str] = {}
        for t in sorted(used):
            chain = self.kb.types.ancestors(t)
            for child, parent in itertools.pairwise(chain):
                declared.setdefault(child, parent)
        return [f"{self.names(c)} - {self.names(p)}" for c, p in sorted(declared.items())]

    def problem(self, goal: Sequence[Condition], name: str = "repair") -> str:
        """The problem of making ``goal`` true in the world the knowledge base describes now."""
        negated = self._negated(goal)
        signatures = self.signatures(goal)
        constants = set(self._constants())
        objects = [t for t in self.kb.things() if t.id not in constants]
        init = sorted(self.initial_facts(signatures))
        lines = [f"(define (problem {self.names(name)}) (:domain {self.names(self.name)})"]
        listed = " ".join(f"{self.names(t.id)} - {self.names(t.type)}" for t in objects)
        lines.append(f"  (:objects {listed})")
        atoms = [self._atom(_condition(f)) for f in init]
        if self.negation == "complement":
            absent = self._complement(init, negated, signatures)
            atoms += [self._atom(_condition(f), twin=True) for f in absent]
        lines.append(f"  (:init {' '.join(atoms)})")
        lines.append(f"  (:goal {self._and([self._test(c, negated) for c in goal] or ['(and)'])})")
        lines.append(")")
        return "\n".join(lines) + "\n"

    def _typed(self, type_: str) -> list[str]:
        return [t.id for t in self.kb.things(type_)]

    def initial_facts(self, signatures: dict[Key, list[str]]) -> set[Fact]:
        """The true facts of the mentioned predicates, over objects of their argument types."""
        facts: set[Fact] = set()
        for (predicate, _), args in signatures.items():
            listed = self.kb.facts_of(predicate)
            if listed is not None and len(args) == 1:  # a property: an attribute holds it too
                listed += [
                    (predicate, x) for x in self._typed(args[0]) if self.kb.holds(predicate, x)
                ]
            if listed is None:  # computed and not listable: test each tuple of the right types
                tuples = itertools.product(*(self._typed(t) for t in args))
                if len(args) in (1, 2):
                    listed = [
                        (predicate, *ids)
                        for ids in tuples
                        if self.kb.holds(predicate, ids[0], ids[1] if len(ids) == 2 else None)
                    ]
                else:
                    listed = []
            ok = [set(self._typed(t)) for t in args]
            facts.update(
                f
                for f in listed
                if len(f) == len(args) + 1 and all(x in s for x, s in zip(f[1:], ok, strict=True))
            )
        return facts

    def _complement(
        self, init: Sequence[Fact], negated: set[Key], signatures: dict[Key, list[str]]
    ) -> list[Fact]:
        true = set(init)
        out: list[Fact] = []
        for key in sorted(negated):
            args = signatures.get(key, [])
            for ids in itertools.product(*(self._typed(t) for t in args)):
                if (key[0], *ids) not in true:
                    out.append((key[0], *ids))
        return out


def _condition(fact: Fact) -> Condition:
    return Condition(fact[0], tuple(fact[1:]))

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
* Effects are a list of ``EffectClause``s, each with a condition (empty: unconditional). Methods
  have unconditional effects today; a method with per-branch effects becomes several clauses and
  is written with ``(when ...)`` and ``:conditional-effects`` with no change to the writer.
* Names: PDDL names are case-insensitive letters, digits, ``-`` and ``_``, starting with a letter.
  ``Names`` maps our ids, types and predicates to valid, distinct PDDL names and back (a type
  named ``object``, PDDL's root, becomes ``object_``), so a plan read back names our objects.
* The initial state lists the facts of the predicates the domain and goal mention, from
  ``kb.facts_of`` (stored facts, or a computed relation's own listing; a computed relation that
  cannot list its facts is tested on every tuple of the argument types).

The writer is hand-made: PDDL is a small text format, and the ``pddl`` package's object model
would pin an older ``lark`` than the parser uses.
"""

from __future__ import annotations

import itertools
import re
from collections.abc import Iterable, Sequence
from dataclasses import dataclass

from lingua_bt.memory.method import Condition, Method, Parameter
from lingua_bt.world.kb import Fact, KnowledgeBase, TypeHierarchy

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


@dataclass(frozen=True)
class ActionSchema:
    """One PDDL action: typed parameters, a conjunction of literals, effect clauses."""

    name: str
    params: tuple[Parameter, ...]
    preconditions: tuple[Condition, ...]
    clauses: tuple[EffectClause, ...]

    @staticmethod
    def of(method: Method) -> ActionSchema:
        """A method's action: its effects, and a ``when`` clause per conditional effect (those
        over ``forall`` variables of their own are left out: the writer has no ``forall``)."""
        clauses = [EffectClause(method.effects)] if method.effects else []
        clauses += [
            EffectClause(c.effects, c.when) for c in method.conditional_effects if not c.forall
        ]
        return ActionSchema(method.label, method.params, method.preconditions, tuple(clauses))

    def conditions(self) -> Iterable[Condition]:
        yield from self.preconditions
        for clause in self.clauses:
            yield from clause.when
            yield from clause.effects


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
    ) -> None:
        if negation not in ("native", "complement"):
            raise ValueError(f"negation must be 'native' or 'complement', not {negation!r}")
        self.kb, self.name, self.negation = kb, name, negation
        self.schemas = [
            m if isinstance(m, ActionSchema) else ActionSchema.of(m)
            for m in methods
            if isinstance(m, ActionSchema)
            or m.effects
            or any(not c.forall for c in m.conditional_effects)
        ]
        self.names = Names({TypeHierarchy.ROOT: "object"})  # our root is PDDL's root

    # --- what the domain mentions ---------------------------------------------------------
    def _constants(self) -> list[str]:
        found = {
            t
            for s in self.schemas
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

    def signatures(self, goal: Sequence[Condition] = ()) -> dict[str, list[str]]:
        """Each predicate's argument types: the nearest common type of everything it is used with
        in the methods and the goal."""
        found: dict[str, list[str]] = {}

        def use(c: Condition, params: dict[str, str]) -> None:
            types = [self._type_of(t, params) for t in c.terms]
            seen = found.setdefault(c.predicate, types)
            if len(seen) != len(types):
                raise ValueError(f"predicate {c.predicate!r} is used with different arities")
            found[c.predicate] = [self._common(a, b) for a, b in zip(seen, types, strict=True)]

        for s in self.schemas:
            params = {p.name: p.type for p in s.params}
            for c in s.conditions():
                use(c, params)
        for c in goal:
            use(c, {})
        return found

    def _negated(self, goal: Sequence[Condition]) -> set[str]:
        tests = [c for s in self.schemas for c in s.preconditions]
        tests += [c for s in self.schemas for clause in s.clauses for c in clause.when]
        return {c.predicate for c in (*tests, *goal) if c.negated}

    # --- writing ----------------------------------------------------------------------------
    def _atom(self, predicate: str, terms: Sequence[str]) -> str:
        words = [self.names(predicate)]
        words += [f"?{self.names(t[1:])}" if t.startswith("?") else self.names(t) for t in terms]
        return f"({' '.join(words)})"

    def _test(self, c: Condition, negated: set[str]) -> str:
        """A literal that is tested (precondition, goal, effect condition)."""
        if not c.negated:
            return self._atom(c.predicate, c.terms)
        if self.negation == "complement" and c.predicate in negated:
            return self._atom(self._twin(c.predicate), c.terms)
        return f"(not {self._atom(c.predicate, c.terms)})"

    def _twin(self, predicate: str) -> str:
        return f"not-{predicate}"  # '-' never occurs in our predicates: a name of its own

    def _change(self, c: Condition, negated: set[str]) -> list[str]:
        atom = self._atom(c.predicate, c.terms)
        out = [f"(not {atom})" if c.negated else atom]
        if self.negation == "complement" and c.predicate in negated:
            twin = self._atom(self._twin(c.predicate), c.terms)
            out.append(twin if c.negated else f"(not {twin})")
        return out

    @staticmethod
    def _and(parts: Sequence[str]) -> str:
        return parts[0] if len(parts) == 1 else f"(and {' '.join(parts)})"

    def requirements(self, goal: Sequence[Condition] = ()) -> list[str]:
        needed = [":strips", ":typing"]
        if self.negation == "native" and self._negated(goal):
            needed.append(":negative-preconditions")
        if any(clause.when for s in self.schemas for clause in s.clauses):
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
        for predicate, args in sorted(signatures.items()):
            for name in [predicate] + ([self._twin(predicate)] if predicate in negated else []):
                if name != predicate and self.negation != "complement":
                    continue
                typed = " ".join(f"?x{i} - {self.names(t)}" for i, t in enumerate(args))
                preds.append(f"({self.names(name)}{' ' + typed if typed else ''})")
        lines.append(f"  (:predicates {' '.join(preds)})")
        for s in self.schemas:
            lines.extend(self._action(s, negated))
        lines.append(")")
        return "\n".join(lines) + "\n"

    def _action(self, s: ActionSchema, negated: set[str]) -> list[str]:
        params = " ".join(f"?{self.names(p.name)} - {self.names(p.type)}" for p in s.params)
        out = [f"  (:action {self.names(s.name)}", f"   :parameters ({params})"]
        pre = [self._test(c, negated) for c in s.preconditions]
        out.append(f"   :precondition {self._and(pre) if pre else '(and)'}")  # some need one
        effects: list[str] = []
        for clause in s.clauses:
            changes = [e for c in clause.effects for e in self._change(c, negated)]
            if not changes:
                continue
            if clause.when:
                when = self._and([self._test(c, negated) for c in clause.when])
                effects.append(f"(when {when} {self._and(changes)})")
            else:
                effects.extend(changes)
        out.append(f"   :effect {self._and(effects) if effects else '(and)'})")
        return out

    def _types(self, signatures: dict[str, list[str]]) -> list[str]:
        used = {t.type for t in self.kb.things()}
        used |= {p.type for s in self.schemas for p in s.params}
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
        atoms = [self._atom(f[0], f[1:]) for f in init]
        if self.negation == "complement":
            absent = self._complement(init, negated, signatures)
            atoms += [self._atom(self._twin(f[0]), f[1:]) for f in absent]
        lines.append(f"  (:init {' '.join(atoms)})")
        lines.append(f"  (:goal {self._and([self._test(c, negated) for c in goal] or ['(and)'])})")
        lines.append(")")
        return "\n".join(lines) + "\n"

    def _typed(self, type_: str) -> list[str]:
        return [t.id for t in self.kb.things(type_)]

    def initial_facts(self, signatures: dict[str, list[str]]) -> set[Fact]:
        """The true facts of the mentioned predicates, over objects of their argument types."""
        facts: set[Fact] = set()
        for predicate, args in signatures.items():
            listed = self.kb.facts_of(predicate)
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
        self, init: Sequence[Fact], negated: set[str], signatures: dict[str, list[str]]
    ) -> list[Fact]:
        true = set(init)
        out: list[Fact] = []
        for predicate in sorted(negated):
            args = signatures.get(predicate, [])
            for ids in itertools.product(*(self._typed(t) for t in args)):
                if (predicate, *ids) not in true:
                    out.append((predicate, *ids))
        return out

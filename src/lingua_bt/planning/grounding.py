"""Grounding driven by the goal: only the actions that could matter, bounded, a few at a time.

``instantiate`` (in ``problem``) binds every method over every typed combination of objects and
then keeps what is relevant; over 601 blocks a two-block method is 361,201 actions before anything
is dropped. ``Grounder`` builds the same relevant actions directly, working back from the goal as
relevance does:

1. *Schemas* (``schemas``): each method with effects, its conditions compiled to templates over
   parameter positions; preconditions split into *fluent* (some method changes the predicate) and
   *static* (none does); effects on predicates that nothing tests (no precondition, not the goal)
   are dropped, as they can never matter, and schemas that are then identical to an earlier one
   (same types, conditions and effects) are dropped too: the earlier method does the same.
2. *Backwards from the goal*: a needed literal (a goal literal, or a fluent precondition of an
   action already built) is matched against the effects that achieve it (adding a fact needed
   true, deleting one needed false), which binds some parameters; the others are bound from the
   static preconditions' facts where one connects them to a bound parameter (``adjacent(?a, ?b)``
   with ``?b`` bound: the rooms listed next to it, never every room tested) or else over the
   objects of the parameter's type. Every static precondition is decided as soon as its
   parameters are bound, from the predicate's listed facts (``kb.facts_of``) or, for a computed
   relation that cannot list them, by asking ``kb.holds`` once per atom.
3. *Bounded and resumable*: ``run()`` is a generator that yields every ``CHUNK`` candidates
   tried or ``STEPS`` actions built, so a caller can spread the work over ticks; at most
   ``max_actions`` actions are built (``capped`` says the bound was hit), so memory stays
   bounded whatever the world's size.

Conditional effects are achievers too: a needed literal matched against a clause's effect binds
the method's parameters (and the clause's ``forall`` variables), and the clause's conditions are
then needed as well; every action is built with all its ground clauses (``problem.clauses``).

The result (``actions``) is sorted in method order, then by the objects' order in the knowledge
base, so ties between equally short plans fall the same way as with ``instantiate``.
"""

from __future__ import annotations

from collections import deque
from collections.abc import Generator, Iterable, Iterator, Sequence
from dataclasses import dataclass
from typing import Any

from lingua_bt.memory.method import WILDCARD, Condition, ConditionalEffect, Method
from lingua_bt.planning.problem import (
    Atoms,
    Clause,
    Goal,
    GroundAction,
    Holds,
    Step,
    all_effects,
    atoms_of,
    clauses,
    drain,
    fact_set,
    kb_holds,
)
from lingua_bt.world.kb import Fact, KnowledgeBase

CHUNK = 256  # candidates tried (or facts indexed) between yields
STEPS = 16  # achievers matched or actions built between yields

Term = int | str  # a parameter's position, or a constant object id
Template = tuple[str, tuple[Term, ...], bool]  # predicate, terms, negated


@dataclass(frozen=True)
class Schema:
    """A method compiled for grounding (see the module docstring, step 1)."""

    order: int  # the method's position among the methods given
    label: str
    types: tuple[str, ...]
    fluent: tuple[Template, ...]
    static: tuple[Template, ...]
    effects: tuple[Template, ...]
    # conditional effects: each with its effects as templates over the parameters and then its
    # ``forall`` variables (positions after the parameters); empty for most methods
    conditional: tuple[ConditionalEffect, ...] = ()
    clause_effects: tuple[tuple[Template, ...], ...] = ()
    names: tuple[str, ...] = ()  # the parameters' names (what conditional effects refer to)

    @property
    def shape(self) -> tuple[object, ...]:
        return (self.types, self.fluent, self.static, self.effects, self.conditional)


def _template(c: Condition, index: dict[str, int]) -> Template | None:
    terms: list[Term] = []
    for t in c.terms:
        if t.startswith("?"):
            if t[1:] not in index:
                return None  # names a parameter the method does not have: cannot be grounded
            terms.append(index[t[1:]])
        else:
            terms.append(t)
    return (c.predicate, tuple(terms), c.negated)


def schemas(
    methods: Iterable[Method], goal: Sequence[Condition] | Goal = (), keep_static: bool = False
) -> list[Schema]:
    """The methods that can help reach a goal over these predicates, compiled and deduplicated.
    ``keep_static``: every precondition is kept in the ground actions (to explain, not plan)."""
    return drain(schemas_sliced(methods, goal, keep_static))


def schemas_sliced(
    methods: Iterable[Method], goal: Sequence[Condition] | Goal = (), keep_static: bool = False
) -> Generator[None, None, list[Schema]]:
    """``schemas``, pausing every ``CHUNK`` methods."""
    useful = [m for m in methods if m.effects or m.conditional_effects]
    fluent = {c.predicate for m in useful for c in all_effects(m)}
    if keep_static:
        fluent |= {c.predicate for m in useful for c in m.preconditions}
    goal_predicates = (
        {f[0] for f in goal.atoms()} if isinstance(goal, Goal) else {c.predicate for c in goal}
    )
    tested = {c.predicate for m in useful for c in m.preconditions} | goal_predicates
    tested |= {c.predicate for m in useful for x in m.conditional_effects for c in x.when}
    out: list[Schema] = []
    seen: set[tuple[object, ...]] = set()
    yield
    for order, m in enumerate(useful):
        if order % CHUNK == CHUNK - 1:
            yield
        index = {p.name: i for i, p in enumerate(m.params)}
        pre = [_template(c, index) for c in m.preconditions]
        eff = [_template(c, index) for c in m.effects if c.predicate in tested]
        if any(t is None for t in (*pre, *eff)):
            continue
        conditional = tuple(x for x in m.conditional_effects if _groundable(x, index))
        schema = Schema(
            order,
            m.label,
            tuple(p.type for p in m.params),
            tuple(t for t in pre if t is not None and t[0] in fluent),
            tuple(t for t in pre if t is not None and t[0] not in fluent),
            tuple(t for t in eff if t is not None),
            conditional,
            tuple(_clause_templates(x, index) for x in conditional),
            tuple(p.name for p in m.params),
        )
        if (schema.effects or schema.conditional) and schema.shape not in seen:
            seen.add(schema.shape)
            out.append(schema)
    return out


def _clause_index(clause: ConditionalEffect, index: dict[str, int]) -> dict[str, int]:
    """Positions of a clause's terms: the method's parameters, then its ``forall`` variables."""
    return {**index, **{v.name: len(index) + k for k, v in enumerate(clause.forall)}}


def _groundable(clause: ConditionalEffect, index: dict[str, int]) -> bool:
    positions = _clause_index(clause, index)
    return all(_template(c, positions) is not None for c in (*clause.when, *clause.effects))


def _clause_templates(clause: ConditionalEffect, index: dict[str, int]) -> tuple[Template, ...]:
    positions = _clause_index(clause, index)
    return tuple(t for c in clause.effects if (t := _template(c, positions)) is not None)


def _ground(template: Template, binding: Sequence[Any]) -> Fact:
    predicate, terms, _ = template
    return (predicate, *[binding[t] if isinstance(t, int) else t for t in terms])


class Grounder:
    """The relevant ground actions for ``goal`` (see the module docstring)."""

    def __init__(
        self,
        schemas: Sequence[Schema],
        kb: KnowledgeBase,
        goal: Goal,
        max_actions: int = 100_000,
        holds: Holds | None = None,
    ) -> None:
        self.schemas, self.kb, self.goal, self.max_actions = schemas, kb, goal, max_actions
        self.ask = holds or kb_holds(kb)
        self.built: dict[tuple[int, tuple[str, ...]], GroundAction] = {}
        self.tested: dict[Fact, bool] = {}  # static atoms asked of kb.holds, and their truth
        self.listed: dict[str, frozenset[Fact] | None] = {}  # static predicates' facts
        self.tried = 0  # candidate objects tried: the work done
        self.capped = False
        self.done = False
        self._typed: dict[str, list[str]] = {}
        self._typed_set: dict[str, set[str]] = {}
        self._lookup: dict[tuple[str, int], dict[tuple[str, ...], list[str]]] = {}
        # (schema, effect, clause: its index among the schema's conditional effects, or -1)
        self._achievers: dict[tuple[str, bool], list[tuple[Schema, Template, int]]] = {}
        self._rank: list[int] = []  # sort keys, in the order built (``_rank_of``)
        self._base: int | None = None
        self._span = 1
        self._position: dict[str, dict[str, int]] = {}
        self._parts: dict[int, tuple[list[Template], ...]] = {}  # templates by kind, per schema
        self._everything: list[str] | None = None  # every object, for effects over all of them
        self._sets: dict[frozenset[Fact], frozenset[Fact]] = {}  # see ``_shared``
        self._over_all: dict[tuple[object, ...], list[Fact]] = {}  # see ``_ground_all``
        self._sorted: tuple[GroundAction, ...] | None = None  # see ``actions``
        self._atoms: Atoms | None = None  # see ``atoms``
        for s in schemas:
            for e in s.effects:
                self._achievers.setdefault((e[0], not e[2]), []).append((s, e, -1))
            for k, effects in enumerate(s.clause_effects):
                for e in effects:
                    self._achievers.setdefault((e[0], not e[2]), []).append((s, e, k))

    # --- the knowledge base, asked as little as possible -------------------------------------
    def typed(self, type_: str) -> list[str]:
        found = self._typed.get(type_)
        if found is None:
            found = self._typed[type_] = [t.id for t in self.kb.things(type_)]
            self._typed_set[type_] = set(found)
        return found

    def _is_a(self, thing: str, type_: str) -> bool:
        self.typed(type_)
        return thing in self._typed_set[type_]

    def _facts(self, predicate: str) -> frozenset[Fact] | None:
        if predicate not in self.listed:
            listed = self.kb.facts_of(predicate)
            self.listed[predicate] = None if listed is None else frozenset(listed)
        return self.listed[predicate]

    def _static(self, f: Fact) -> bool:
        listed = self._facts(f[0])
        if listed is not None:
            return f in listed
        value = self.tested.get(f)
        if value is None:
            value = self.tested[f] = self.ask(f)
        return value

    def _index(self, predicate: str, position: int) -> dict[tuple[str, ...], list[str]]:
        """The listed facts of a static predicate by their other terms, for one position."""
        found = self._lookup.get((predicate, position))
        if found is None:
            found = drain(self._indexing(predicate, position))
        return found

    def _indexing(
        self, predicate: str, position: int
    ) -> Generator[None, None, dict[tuple[str, ...], list[str]]]:
        found: dict[tuple[str, ...], list[str]] = {}
        # in the set's order: the actions are sorted once built (``actions``)
        for k, f in enumerate(self._facts(predicate) or ()):
            terms = f[1:]
            if position < len(terms):
                rest = terms[:position] + terms[position + 1 :]
                found.setdefault(rest, []).append(terms[position])
            if k % CHUNK == CHUNK - 1:
                yield
        self._lookup[(predicate, position)] = found
        return found

    def _prepare(self) -> Iterator[None]:
        """Read what the binding will need, in slices: the objects of each type, the static
        predicates' facts and their indices."""
        for s in self.schemas:
            for type_ in s.types:
                if type_ not in self._typed:
                    self.typed(type_)
                    yield
            for predicate, terms, negated in s.static:
                if negated or predicate in self.listed:
                    continue
                yield
                if self._facts(predicate) is None:
                    continue
                yield  # listing the facts may have been a long step
                for position, term in enumerate(terms):
                    if isinstance(term, int) and (predicate, position) not in self._lookup:
                        yield from self._indexing(predicate, position)

    # --- binding -----------------------------------------------------------------------------
    def _options(self, s: Schema, binding: list[str | None], i: int) -> list[str]:
        """Candidates for parameter ``i``: from a static precondition's facts when one links it
        to bound terms only (the fewest such), else every object of its type."""
        best = self.typed(s.types[i])
        for predicate, terms, negated in s.static:
            if negated or i not in terms or self._facts(predicate) is None:
                continue
            if any(isinstance(t, int) and t != i and binding[t] is None for t in terms):
                continue
            if terms.count(i) > 1:
                continue
            position = terms.index(i)
            rest = tuple(
                str(binding[t]) if isinstance(t, int) else t
                for k, t in enumerate(terms)
                if k != position
            )
            found = self._index(predicate, position).get(rest, [])
            if len(found) < len(best):
                best = found
        return best

    def _checks(self, s: Schema, binding: list[str | None], i: int | None) -> bool:
        """The static preconditions that mention ``i`` (None: any) and are now fully bound."""
        for t in s.static:
            terms = t[1]
            if i is not None and i not in terms:
                continue
            if any(isinstance(x, int) and binding[x] is None for x in terms):
                continue
            if self._static(_ground(t, binding)) == t[2]:
                return False
        return True

    def _bindings(self, s: Schema, binding: list[str | None]) -> Iterator[tuple[str, ...] | None]:
        """Complete bindings (tuples), with ``None`` now and then to let the caller pause."""
        free = [i for i, v in enumerate(binding) if v is None]
        if not free:
            yield tuple(binding)  # type: ignore[arg-type]
            return
        options = {i: self._options(s, binding, i) for i in free}
        i = min(free, key=lambda k: (len(options[k]), k))
        for candidate in options[i]:
            self.tried += 1
            if self.tried % CHUNK == 0:
                yield None
            if not self._is_a(candidate, s.types[i]):
                continue
            binding[i] = candidate
            if self._checks(s, binding, i):
                yield from self._bindings(s, binding)
        binding[i] = None

    def _unify(
        self, s: Schema, effect: Template, f: Fact, clause: int = -1
    ) -> list[str | None] | None:
        """The binding an effect needs to make ``f``: the parameters, then (for a conditional
        effect) the clause's ``forall`` variables."""
        terms = effect[1]
        if len(terms) != len(f) - 1:
            return None
        free = s.conditional[clause].forall if clause >= 0 else ()
        types = [*s.types, *(v.type for v in free)]
        binding: list[str | None] = [None] * len(types)
        for t, value in zip(terms, f[1:], strict=True):
            if isinstance(t, str):
                if t not in (value, WILDCARD):  # an effect over every object matches any
                    return None
            elif binding[t] is None:
                if not self._is_a(value, types[t]):
                    return None
                binding[t] = value
            elif binding[t] != value:
                return None
        params = binding[: len(s.types)]
        if not self._checks(s, params, None):
            return None
        return binding

    # --- the search backwards from the goal ------------------------------------------------
    def run(self) -> Iterator[None]:
        """Build the relevant actions, yielding now and then; sets ``done`` (and ``capped``)."""
        needed: deque[tuple[Fact, bool]] = deque()
        seen: set[tuple[Fact, bool]] = set()

        def need(f: Fact, want: bool) -> None:
            if (f, want) not in seen:
                seen.add((f, want))
                needed.append((f, want))

        for f in sorted(self.goal.true):
            need(f, True)
        for f in sorted(self.goal.false):
            need(f, False)
        yield from self._prepare()
        steps = 0  # achievers matched and actions built: the costly steps
        while needed:
            f, want = needed.popleft()
            for s, effect, clause in self._achievers.get((f[0], want), ()):
                steps += 1
                if steps % STEPS == 0:
                    yield
                binding = self._unify(s, effect, f, clause)
                if binding is None:
                    continue
                fixed = self._forall(s, clause, binding)
                for ids in self._bindings(s, binding[: len(s.types)]):
                    if ids is None:
                        yield
                        continue
                    steps += 1
                    if steps % STEPS == 0:
                        yield
                    if clause >= 0:  # what the clause that makes ``f`` depends on
                        for c in self._clause(s, clause, ids, fixed):
                            for p in sorted(c.pre):
                                need(p, True)
                            for p in sorted(c.pre_not):
                                need(p, False)
                    if (s.order, ids) in self.built:
                        continue
                    if len(self.built) >= self.max_actions:
                        self.capped = self.done = True
                        return
                    action = self._build(s, ids)
                    self.built[(s.order, ids)] = action
                    self._rank.append(self._rank_of(s, ids))
                    for p in sorted(action.pre):
                        need(p, True)
                    for p in sorted(action.pre_not):
                        need(p, False)
        self.done = True

    def _build(self, s: Schema, ids: tuple[str, ...]) -> GroundAction:
        parts = self._parts.get(s.order)
        if parts is None:
            parts = self._parts[s.order] = (
                [t for t in s.fluent if not t[2]],
                [t for t in s.fluent if t[2]],
                [t for t in s.effects if not t[2]],
                [t for t in s.effects if t[2]],
            )
        pre, pre_not, add, delete = (
            self._shared(fact_set(f for t in ts for f in self._ground_all(t, ids))) for ts in parts
        )
        binding = dict(zip(s.names, ids, strict=True))
        ground = tuple(clauses(s.conditional, binding, self.typed)) if s.conditional else ()
        return GroundAction(Step(s.label, ids), pre, pre_not, add, delete, ground)

    def _shared(self, facts: frozenset[Fact]) -> frozenset[Fact]:
        """One object per distinct fact set (``drive(a, b)`` for every ``b`` needs and deletes
        the same ``at(robot, a)``): fewer objects for the garbage collector to walk."""
        return self._sets.setdefault(facts, facts)

    def _forall(self, s: Schema, clause: int, binding: list[str | None]) -> dict[str, str]:
        """The ``forall`` variables of a clause that unifying its effect bound."""
        if clause < 0:
            return {}
        free = s.conditional[clause].forall
        n = len(s.types)
        return {v.name: str(binding[n + k]) for k, v in enumerate(free) if binding[n + k]}

    def _clause(
        self, s: Schema, clause: int, ids: tuple[str, ...], fixed: dict[str, str]
    ) -> list[Clause]:
        """The ground instances of one conditional effect for these arguments."""
        one = (s.conditional[clause],)
        return list(clauses(one, dict(zip(s.names, ids, strict=True)), self.typed, forall=fixed))

    def _ground_all(self, template: Template, ids: Sequence[str]) -> list[Fact]:
        """A template's facts: one, or one per object for an effect over every object
        (``not RobotNear(*)``, as PDDL's ``forall``)."""
        if WILDCARD not in template[1]:
            return [_ground(template, ids)]
        key = (template, tuple(ids[t] for t in template[1] if isinstance(t, int)))
        found = self._over_all.get(key)  # the same for every action binding the same terms
        if found is None:
            if self._everything is None:
                self._everything = [t.id for t in self.kb.things()]
            found = self._over_all[key] = [
                _ground(
                    (
                        template[0],
                        tuple(x if t == WILDCARD else t for t in template[1]),
                        template[2],
                    ),
                    ids,
                )
                for x in self._everything
            ]
        return found

    def achieving(self, f: Fact, want: bool) -> list[GroundAction]:
        """The actions whose effects make ``f`` true (``want``) or false, at most
        ``max_actions``, without following their preconditions."""
        out: list[GroundAction] = []
        for s, effect, clause in self._achievers.get((f[0], want), ()):
            binding = self._unify(s, effect, f, clause)
            if binding is None:
                continue
            for ids in self._bindings(s, binding[: len(s.types)]):
                if ids is not None:
                    out.append(self._build(s, ids))
                    if len(out) >= self.max_actions:
                        return out
        return out

    def _rank_of(self, s: Schema, ids: tuple[str, ...]) -> int:
        """Method order, then each object's place among the objects of its parameter's type,
        as one integer (digits in base: the number of objects), so sorting thousands of actions
        compares integers, not tuples."""
        if self._base is None:
            self._base = len(self.kb.things()) + 2
            self._span = self._base ** max((len(x.types) for x in self.schemas), default=0)
        rank = 0
        for value, type_ in zip(ids, s.types, strict=True):
            table = self._position.get(type_)
            if table is None:
                table = self._position[type_] = {x: k for k, x in enumerate(self.typed(type_))}
            rank = rank * self._base + table.get(value, -1) + 1
        return s.order * self._span + rank

    @property
    def actions(self) -> tuple[GroundAction, ...]:
        """The actions built so far, in method order, then the objects' order (kept once the
        grounding is done: a cached grounding is asked again on every repair it serves)."""
        if self._sorted is not None:
            return self._sorted
        built = list(self.built.values())
        out = tuple(built[k] for k in sorted(range(len(built)), key=self._rank.__getitem__))
        if self.done:
            self._sorted = out
        return out

    def atoms(self) -> Generator[None, None, Atoms]:
        """``problem.atoms_of(self.actions)``, in slices; kept once the grounding is done."""
        if self._atoms is not None:
            return self._atoms
        atoms = yield from atoms_of(self.actions)
        if self.done:
            self._atoms = atoms
        return atoms

    def still_valid(self, kb: KnowledgeBase) -> bool:
        """Whether grounding again in ``kb`` would read the same static facts (so build the same
        actions, given the same schemas, goal and objects)."""
        holds = kb_holds(kb)
        for predicate, facts in self.listed.items():
            now = kb.facts_of(predicate)
            if (now is None or facts is None) and now is not facts:
                return False
            if now is not None and facts is not None and set(now) != facts:
                return False
        return all(holds(f) == value for f, value in self.tested.items())


def achievers(
    methods: Iterable[Method], kb: KnowledgeBase, f: Fact, want: bool, limit: int = 1000
) -> list[GroundAction]:
    """The ground actions that would make ``f`` true (``want``) or false, with all their
    preconditions, static ones included (they say why none of them can run): at most ``limit``."""
    goal = [Condition(f[0], f[1:], not want)]
    return Grounder(schemas(methods, goal, keep_static=True), kb, Goal(), limit).achieving(f, want)

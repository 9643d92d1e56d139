"""Planning problems: ground actions from methods, the initial state from the knowledge base.

A *fact* is a ground atom ``(predicate, term, term?)``; a *state* is the frozenset of facts that are
true (closed world: an absent fact is false, which is what a negative precondition such as
``not locked(brakes)`` tests). Every method of the registry that declares (or has learned) effects
becomes ground actions by binding its parameters to every object whose type is the parameter's type
or a subtype of it (``TypeHierarchy.is_a``), through ``Condition.bind`` — structured substitution,
never string replacement.

Most relations of a domain are computed (``on``/``in`` from geometry, ``at`` from distance), so the
initial state is not a list of stored facts: it is obtained by asking ``kb.holds`` about exactly the
atoms the ground actions and the goal mention. ``Problem.build`` then simplifies, as classical
planners do, without changing which plans exist or how short the shortest is:

* *static atoms* (no action adds or deletes them) are decided once: an action whose static
  precondition is false can never run and is dropped, and static atoms leave the state;
* *relevance*: working back from the goal, only actions that achieve a needed literal (add a fact
  needed true, delete one needed false) can be part of a shortest plan; the others are dropped, and
  effects on atoms nothing tests are forgotten, so irrelevant changes never multiply states;
* *duplicates*: an action with the same conditions and effects as an earlier one is dropped;
* *reachability*: actions that can never run from the initial state, even with deletes ignored,
  are dropped.

A method's conditional effects become ``Clause``s of its ground actions, decided in the state the
action starts in (PDDL's ``when``; ``forall`` variables are bound to every object of their type);
a clause whose static condition is false is dropped, one whose condition is all static is always
applied.

``instantiate`` is the exhaustive grounding (every typed combination); the planner itself uses
``grounding.Grounder``, which builds only the relevant actions, and ``instantiate`` stays as the
reference the tests compare it with. ``Problem.building`` is ``build`` in slices.
"""

from __future__ import annotations

import itertools
from collections.abc import Callable, Generator, Iterable, Iterator, Sequence
from collections.abc import Set as AbstractSet
from dataclasses import dataclass, field, replace
from typing import TypeVar

from lingua_bt.memory.method import WILDCARD, Condition, ConditionalEffect, Method
from lingua_bt.world.kb import Fact, KnowledgeBase

State = frozenset[Fact]
CHUNK = 256  # atoms evaluated between pauses of a sliced build

# Ground problems hold tens of thousands of fact sets that outlive many collections, and every
# full pass of Python's cyclic collector walks each one: so the empty set is one shared object,
# and simplifying keeps an action's own sets (and the action) where nothing is dropped.
EMPTY: frozenset[Fact] = frozenset()


def fact_set(facts: Iterable[Fact]) -> frozenset[Fact]:
    """``frozenset(facts)``, the shared ``EMPTY`` when there are none."""
    out = frozenset(facts)
    return out if out else EMPTY


def _within(facts: frozenset[Fact], keep: AbstractSet[Fact]) -> frozenset[Fact]:
    """The facts that are in ``keep``: the same set when all are."""
    if not facts:
        return EMPTY
    if facts <= keep:
        return facts
    return facts & keep or EMPTY


@dataclass(frozen=True)
class Step:
    """One call of a plan: a method label and the ids of the objects it is called with."""

    label: str
    args: tuple[str, ...] = ()

    def __str__(self) -> str:
        return f"{self.label}({', '.join(self.args)})"

    def to_dict(self) -> dict[str, object]:
        return {"label": self.label, "args": list(self.args)}


@dataclass(frozen=True)
class Clause:
    """A ground conditional effect: ``add``/``delete`` happen when ``pre`` holds and ``pre_not``
    does not, in the state the action starts in."""

    pre: frozenset[Fact] = frozenset()
    pre_not: frozenset[Fact] = frozenset()
    add: frozenset[Fact] = frozenset()
    delete: frozenset[Fact] = frozenset()

    def fires(self, state: State) -> bool:
        return self.pre <= state and self.pre_not.isdisjoint(state)

    def atoms(self) -> set[Fact]:
        return set(self.pre | self.pre_not | self.add | self.delete)


@dataclass(frozen=True)
class GroundAction:
    """A method with every parameter bound: STRIPS with negative preconditions and effects, and
    conditional effects (``clauses``)."""

    step: Step
    pre: frozenset[Fact] = frozenset()
    pre_not: frozenset[Fact] = frozenset()
    add: frozenset[Fact] = frozenset()
    delete: frozenset[Fact] = frozenset()
    clauses: tuple[Clause, ...] = ()

    def applicable(self, state: State) -> bool:
        return self.pre <= state and self.pre_not.isdisjoint(state)

    def apply(self, state: State) -> State:
        # Deletes first, then adds (as in PDDL): deleting and adding one fact leaves it true.
        if not self.clauses:
            return (state - self.delete) | self.add
        fired = [c for c in self.clauses if c.fires(state)]  # decided before anything changes
        delete = self.delete.union(*(c.delete for c in fired))
        return (state - delete) | self.add.union(*(c.add for c in fired))

    def changes(self) -> tuple[frozenset[Fact], frozenset[Fact]]:
        """Every fact it may add and may delete (its clauses' too)."""
        if not self.clauses:
            return self.add, self.delete
        return (
            self.add.union(*(c.add for c in self.clauses)),
            self.delete.union(*(c.delete for c in self.clauses)),
        )

    def atoms(self) -> set[Fact]:
        return set(self.pre | self.pre_not | self.add | self.delete).union(
            *(c.atoms() for c in self.clauses)
        )

    def __str__(self) -> str:
        return str(self.step)


def fact(condition: Condition) -> Fact:
    return (condition.predicate, *condition.terms)


Template = tuple[str, tuple[tuple[bool, str], ...], bool]  # predicate, (is_param, term)s, negated


def _template(c: Condition) -> Template:
    return (
        c.predicate,
        tuple((t.startswith("?"), t[1:] if t.startswith("?") else t) for t in c.terms),
        c.negated,
    )


def _ground(template: Template, binding: dict[str, str]) -> Fact:
    predicate, terms, _ = template
    return (predicate, *(binding[v] if is_param else v for is_param, v in terms))


def ground_method(
    method: Method,
    objects: Sequence[Sequence[str]],
    static: Sequence[Condition] = (),
    holds: Holds | None = None,
    shared: dict[tuple[object, ...], list[str]] | None = None,
    objects_of: Callable[[str], Sequence[str]] | None = None,
) -> Iterable[GroundAction]:
    """The ground actions of one method, for each combination of candidate objects per parameter.

    ``static`` preconditions (predicates no action changes) are tested with ``holds`` as soon as
    the parameters they mention are bound, so combinations that could never run are cut while
    binding instead of being built and dropped later (``drive(a, b)`` only over adjacent rooms).
    Conditions are compiled once to templates, so binding is a tuple lookup per term, and the
    candidates that pass a parameter's checks are kept in ``shared`` (keyed by the candidate list,
    which ``instantiate`` shares per type, the checks with parameters numbered by position, and the
    objects bound before), so overloads and distractors with the same static preconditions test
    each fact once. ``objects_of(type)`` lists the objects the ``forall`` variables of conditional
    effects range over (without it, those effects are left out).
    """
    index = {p.name: i for i, p in enumerate(method.params)}
    conditions = (*method.preconditions, *method.effects)
    if any(t.startswith("?") and t[1:] not in index for c in conditions for t in c.terms):
        return  # a condition names a parameter the method does not have: cannot be grounded
    checks: list[list[Template]] = [[] for _ in method.params]
    for c in static if holds is not None else ():
        used = [index[t[1:]] for t in c.terms if t.startswith("?")]
        if not used:
            if holds is not None and holds(fact(c)) == c.negated:
                return  # a constant static precondition is false: the method can never run
            continue
        checks[max(used)].append(_template(c))
    cache = shared if shared is not None else {}
    keys: list[tuple[int, tuple[object, ...], tuple[int, ...]]] = []
    for i in range(len(method.params)):
        used = sorted({index[v] for t in checks[i] for is_param, v in t[1] if is_param} - {i})
        numbered = tuple(
            (t[0], tuple((p, str(index[v]) if p else v) for p, v in t[1]), t[2]) for t in checks[i]
        )
        keys.append((id(objects[i]), numbered, tuple(used)))
    pre = [_template(c) for c in method.preconditions]
    eff = [_template(c) for c in method.effects]
    names = [p.name for p in method.params]
    binding: dict[str, str] = {}

    def bindings(i: int) -> Iterator[tuple[str, ...]]:
        if i == len(names):
            yield tuple(binding[n] for n in names)
            return
        candidates, numbered, used = keys[i]
        key = (candidates, numbered, tuple(binding[names[u]] for u in used))
        passing = cache.get(key)
        if passing is None:
            passing = []
            for candidate in objects[i]:
                binding[names[i]] = candidate
                if holds is None or all(holds(_ground(t, binding)) != t[2] for t in checks[i]):
                    passing.append(candidate)
            cache[key] = passing
        for candidate in passing:
            binding[names[i]] = candidate
            yield from bindings(i + 1)

    for ids in bindings(0):
        binding.update(zip(names, ids, strict=True))
        yield GroundAction(
            Step(method.label, ids),
            pre=fact_set(_ground(t, binding) for t in pre if not t[2]),
            pre_not=fact_set(_ground(t, binding) for t in pre if t[2]),
            add=fact_set(_ground(t, binding) for t in eff if not t[2]),
            delete=fact_set(_ground(t, binding) for t in eff if t[2]),
            clauses=tuple(clauses(method.conditional_effects, binding, objects_of)),
        )


def clauses(
    effects: Sequence[ConditionalEffect],
    binding: dict[str, str],
    objects_of: Callable[[str], Sequence[str]] | None,
    forall: dict[str, str] | None = None,
) -> Iterator[Clause]:
    """The ground clauses of a method's conditional effects for one binding of its parameters,
    their ``forall`` variables bound to every object of their type (or as ``forall`` fixes
    some)."""
    for effect in effects:
        if effect.forall and objects_of is None and not forall:
            continue
        choices = [
            [forall[v.name]] if forall and v.name in forall else (objects_of or _none)(v.type)
            for v in effect.forall
        ]
        when = [_template(c) for c in effect.when]
        then = [_template(c) for c in effect.effects]
        for combo in itertools.product(*choices):
            full = {**binding, **{v.name: o for v, o in zip(effect.forall, combo, strict=True)}}
            if any(is_param and v not in full for t in when + then for is_param, v in t[1]):
                continue  # names a variable it does not declare: cannot be grounded
            yield Clause(
                fact_set(_ground(t, full) for t in when if not t[2]),
                fact_set(_ground(t, full) for t in when if t[2]),
                fact_set(_ground(t, full) for t in then if not t[2]),
                fact_set(_ground(t, full) for t in then if t[2]),
            )


def _none(type_: str) -> Sequence[str]:
    return ()


def instantiate(
    methods: Iterable[Method], kb: KnowledgeBase, prune_static: bool = True
) -> list[GroundAction]:
    """Every method with effects, bound over the objects of matching types in ``kb``.

    A precondition whose predicate no method's effects mention is *static*: its truth cannot change
    during a plan, so it is decided while binding (see ``ground_method``). ``Problem.build`` would
    drop the same actions afterwards, so the plans (and the shortest one) are unchanged. Explaining
    why there is no plan needs the actions that can never run too (``prune_static=False``).
    """
    useful = [
        m for m in methods if m.effects or m.conditional_effects
    ]  # the others achieve nothing
    fluent = {c.predicate for m in useful for c in all_effects(m)}
    ask = kb_holds(kb)
    known: dict[Fact, bool] = {}  # methods often share static preconditions (adjacent(a, b))
    shared: dict[tuple[object, ...], list[str]] = {}
    by_type: dict[str, list[str]] = {}  # one list per type: the key of ``shared``

    def holds(f: Fact) -> bool:
        value = known.get(f)
        if value is None:
            value = known[f] = ask(f)
        return value

    def objects_of(type_: str) -> list[str]:
        return by_type.get(type_) or by_type.setdefault(type_, [t.id for t in kb.things(type_)])

    everything = [t.id for t in kb.things()]
    actions: list[GroundAction] = []
    for method in (expand_wildcards(m, everything) for m in useful):
        objects = [objects_of(p.type) for p in method.params]
        static = [c for c in method.preconditions if prune_static and c.predicate not in fluent]
        actions.extend(ground_method(method, objects, static, holds, shared, objects_of))
    return actions


def expand_wildcards(method: Method, ids: Sequence[str]) -> Method:
    """A method whose effects over every object (``not RobotNear(*)``) are written out, one
    effect per object, as PDDL's ``forall`` effects are: deleting all, then adding one, leaves the
    one (``GroundAction.apply`` deletes first)."""
    if not any(c.wildcard for c in method.effects):
        return method
    effects: list[Condition] = []
    for c in method.effects:
        if not c.wildcard:
            effects.append(c)
            continue
        for thing in ids:
            effects.append(
                Condition(
                    c.predicate, tuple(thing if t == WILDCARD else t for t in c.terms), c.negated
                )
            )
    return replace(method, effects=tuple(effects))


def all_effects(method: Method) -> list[Condition]:
    """Every effect a method may have: its own and its conditional effects'."""
    return [*method.effects, *(e for c in method.conditional_effects for e in c.effects)]


@dataclass(frozen=True)
class Goal:
    """A conjunction of ground literals to make true."""

    true: frozenset[Fact] = frozenset()
    false: frozenset[Fact] = frozenset()

    @staticmethod
    def of(conditions: Iterable[Condition]) -> Goal:
        conds = list(conditions)
        return Goal(
            frozenset(fact(c) for c in conds if not c.negated),
            frozenset(fact(c) for c in conds if c.negated),
        )

    def satisfied(self, state: State) -> bool:
        return self.true <= state and self.false.isdisjoint(state)

    def atoms(self) -> set[Fact]:
        return set(self.true | self.false)

    def __str__(self) -> str:
        parts = [_atom(f) for f in sorted(self.true)] + [
            f"not {_atom(f)}" for f in sorted(self.false)
        ]
        return ", ".join(parts)


def _atom(f: Fact) -> str:
    return f"{f[0]}({', '.join(f[1:])})"


Holds = Callable[[Fact], bool]


def kb_holds(kb: KnowledgeBase) -> Holds:
    """Ask the knowledge base about one atom (stored or computed); unknown objects are false."""

    def holds(f: Fact) -> bool:
        if len(f) not in (2, 3) or any(term not in kb for term in f[1:]):
            return False
        return kb.holds(f[0], f[1], f[2] if len(f) == 3 else None)

    return holds


@dataclass(frozen=True)
class Problem:
    """A simplified planning problem: fluent initial state, goal, and the actions that matter."""

    initial: State
    goal: Goal
    actions: tuple[GroundAction, ...]
    ground_actions: int = 0  # before simplification, for reports
    unreachable: tuple[Fact, ...] = ()  # goal literals no action can ever achieve
    digest: int | None = field(default=None, compare=False)  # ``key``'s hash, if computed

    @staticmethod
    def build(actions: Sequence[GroundAction], holds: Holds, goal: Goal) -> Problem:
        """Evaluate the mentioned atoms with ``holds`` and simplify (see the module docstring)."""
        return drain(Problem.building(actions, holds, goal))

    @staticmethod
    def building(
        actions: Sequence[GroundAction],
        holds: Holds,
        goal: Goal,
        atoms: Atoms | None = None,
    ) -> Generator[None, None, Problem]:
        """``build`` in small steps: yields every ``CHUNK`` atoms or actions, returns the
        problem. ``atoms``: the actions' ``atoms_of``, if known (a grounding keeps them)."""
        if atoms is None:
            atoms = yield from atoms_of(actions)
        mentioned, changed = atoms[0] | goal.atoms(), atoms[1]
        truth: dict[Fact, bool] = {}
        for k, f in enumerate(mentioned):
            truth[f] = holds(f)
            if k % CHUNK == CHUNK - 1:
                yield

        def possible(a: GroundAction) -> bool:
            return all(f in changed or truth[f] for f in a.pre) and all(
                f in changed or not truth[f] for f in a.pre_not
            )

        live = []
        for k, a in enumerate(actions):
            if possible(a):
                live.append(a)
            if k % CHUNK == CHUNK - 1:
                yield
        relevant, needed_true, needed_false = yield from _relevant(live, goal)
        tested = (needed_true | needed_false) & changed  # static atoms are decided already
        simplified: dict[tuple[object, ...], GroundAction] = {}
        achievable_true: set[Fact] = set()
        achievable_false: set[Fact] = set()
        for k, a in enumerate(relevant):
            add, delete = a.changes()
            achievable_true |= add
            achievable_false |= delete
            b = _simplified(a, truth, changed, tested)
            # an action identical to an earlier one (other label, same conditions and effects)
            # adds nothing to any plan: the earlier one is kept
            simplified.setdefault((b.pre, b.pre_not, b.add, b.delete, *b.clauses), b)
            if k % CHUNK == CHUNK - 1:
                yield
        initial = frozenset(f for f in tested if truth[f])
        unreachable = tuple(
            sorted(
                {f for f in goal.true if not truth[f] and f not in achievable_true}
                | {f for f in goal.false if truth[f] and f not in achievable_false}
            )
        )
        fluent_goal = Goal(goal.true & changed, goal.false & changed)
        reachable = tuple((yield from _reachable(list(simplified.values()), initial)))
        problem = Problem(initial, fluent_goal, reachable, len(actions), unreachable)
        digest = yield from problem.hashing()
        return replace(problem, digest=digest)

    def hashing(self) -> Generator[None, None, int]:
        """The cache key's hash, a few actions at a time (hashing thousands of actions at once
        is a long step)."""
        digest = hash((self.initial, self.goal, self.unreachable))
        for k, a in enumerate(self.actions):
            digest = hash((digest, a))
            if k % CHUNK == CHUNK - 1:
                yield
        return digest

    @property
    def key(self) -> ProblemKey:
        """Cache key: the goal, the relevant initial state and the actions that matter."""
        parts = (self.initial, self.goal, self.actions, self.unreachable)
        digest = drain(self.hashing()) if self.digest is None else self.digest
        return ProblemKey(parts, digest)


class ProblemKey:
    """A problem's parts with their hash computed once (a dictionary hashes its key on every
    lookup and insertion; a tuple would hash every action each time)."""

    __slots__ = ("digest", "parts")

    def __init__(self, parts: tuple[object, ...], digest: int) -> None:
        self.parts, self.digest = parts, digest

    def __hash__(self) -> int:
        return self.digest

    def __eq__(self, other: object) -> bool:
        return (
            isinstance(other, ProblemKey)
            and self.digest == other.digest
            and self.parts == other.parts
        )


T = TypeVar("T")


def drain(steps: Generator[None, None, T]) -> T:
    """Run a sliced computation to its end and return its result."""
    while True:
        try:
            next(steps)
        except StopIteration as stop:
            return stop.value  # type: ignore[no-any-return]


Atoms = tuple[frozenset[Fact], frozenset[Fact]]


def atoms_of(actions: Sequence[GroundAction]) -> Generator[None, None, Atoms]:
    """Every atom the actions mention, and every atom they may change, in slices."""
    mentioned: set[Fact] = set()
    changed: set[Fact] = set()
    # a grounding shares equal fact sets between actions: each is merged once (by identity; the
    # actions keep them alive meanwhile)
    in_mentioned: set[int] = set()
    in_changed: set[int] = set()
    for k, a in enumerate(actions):
        if a.clauses:
            mentioned |= a.atoms()
            add, delete = a.changes()
            changed |= add | delete
        else:
            for facts in (a.pre, a.pre_not, a.add, a.delete):
                if id(facts) not in in_mentioned:
                    in_mentioned.add(id(facts))
                    mentioned |= facts
            for facts in (a.add, a.delete):
                if id(facts) not in in_changed:
                    in_changed.add(id(facts))
                    changed |= facts
        if k % CHUNK == CHUNK - 1:
            yield
    return frozenset(mentioned), frozenset(changed)


def _simplified(
    a: GroundAction, truth: dict[Fact, bool], changed: AbstractSet[Fact], tested: AbstractSet[Fact]
) -> GroundAction:
    """The action with only the atoms that matter; its clauses with their static conditions
    decided (a clause that can never fire is dropped; one that always fires, when nothing it
    tests can change, becomes part of the action's own effects)."""
    clauses = []
    add, delete = _within(a.add, tested), _within(a.delete, tested)
    for c in a.clauses:
        if any(f not in changed and not truth[f] for f in c.pre) or any(
            f not in changed and truth[f] for f in c.pre_not
        ):
            continue
        kept = Clause(
            _within(c.pre, changed),
            _within(c.pre_not, changed),
            _within(c.add, tested),
            _within(c.delete, tested),
        )
        if not (kept.add or kept.delete):
            continue
        if not (kept.pre or kept.pre_not):
            add, delete = add | kept.add, delete | kept.delete
        else:
            clauses.append(kept)
    pre, pre_not = _within(a.pre, tested), _within(a.pre_not, tested)
    if (pre, pre_not, add, delete) == (a.pre, a.pre_not, a.add, a.delete) and tuple(
        clauses
    ) == a.clauses:
        return a  # nothing dropped: the same action, not a copy
    return GroundAction(a.step, pre, pre_not, add, delete, tuple(clauses))


def _relevant(
    actions: Sequence[GroundAction], goal: Goal
) -> Generator[None, None, tuple[list[GroundAction], set[Fact], set[Fact]]]:
    """Actions that can contribute to the goal, found backwards from it: an action is relevant
    when it adds a needed fact or deletes one needed false (itself, or by a conditional effect,
    whose conditions are then needed too); its preconditions are then needed."""
    adders: dict[Fact, list[int]] = {}
    deleters: dict[Fact, list[int]] = {}
    touching: dict[Fact, list[Clause]] = {}  # the clauses that change a fact, either way
    for index, a in enumerate(actions):
        for f in a.add:
            adders.setdefault(f, []).append(index)
        for f in a.delete:
            deleters.setdefault(f, []).append(index)
        for c in a.clauses:
            for f in c.add:
                adders.setdefault(f, []).append(index)
            for f in c.add | c.delete:
                touching.setdefault(f, []).append(c)
            for f in c.delete:
                deleters.setdefault(f, []).append(index)
        if index % CHUNK == CHUNK - 1:
            yield
    need_true, need_false = set(goal.true), set(goal.false)
    queue = [(f, True) for f in goal.true] + [(f, False) for f in goal.false]
    chosen: set[int] = set()
    used: set[Clause] = set()  # clauses whose conditions are needed

    def needs(pre: frozenset[Fact], pre_not: frozenset[Fact]) -> None:
        for p in pre - need_true:
            need_true.add(p)
            queue.append((p, True))
        for p in pre_not - need_false:
            need_false.add(p)
            queue.append((p, False))

    while queue:
        f, want = queue.pop()
        # a clause that changes a needed fact (to help or to undo it) is modelled, so what
        # decides whether it fires is needed too
        for clause in touching.get(f, ()):
            if clause not in used:
                used.add(clause)
                needs(clause.pre, clause.pre_not)
        for index in (adders if want else deleters).get(f, ()):
            if index in chosen:
                continue
            chosen.add(index)
            if len(chosen) % CHUNK == 0:
                yield
            a = actions[index]
            needs(a.pre, a.pre_not)
    return [actions[i] for i in sorted(chosen)], need_true, need_false


def _reachable(
    actions: Sequence[GroundAction], initial: State
) -> Generator[None, None, list[GroundAction]]:
    """The actions that can ever run from ``initial`` (relaxed reachability: deletes ignored, a
    fact that is false initially or that some reachable action deletes can be needed false)."""
    reached: set[tuple[Fact, bool]] = set()
    waiting: dict[tuple[Fact, bool], list[int]] = {}
    missing = []
    for index, a in enumerate(actions):
        literals = {(f, True) for f in a.pre} | {(f, False) for f in a.pre_not}
        unmet = [lit for lit in literals if (lit[0] in initial) != lit[1]]
        for lit in unmet:
            waiting.setdefault(lit, []).append(index)
        missing.append(len(unmet))
        if index % CHUNK == CHUNK - 1:
            yield
    ready = [i for i, n in enumerate(missing) if n == 0]
    runs: set[int] = set()
    while ready:
        index = ready.pop()
        runs.add(index)
        if len(runs) % CHUNK == 0:
            yield
        add, delete = actions[index].changes()  # relaxed: a clause may fire
        for lit in [(f, True) for f in add] + [(f, False) for f in delete]:
            if lit in reached or (lit[0] in initial) == lit[1]:
                continue
            reached.add(lit)
            for other in waiting.get(lit, ()):
                missing[other] -= 1
                if missing[other] == 0:
                    ready.append(other)
    return [a for i, a in enumerate(actions) if i in runs]


def problem_for(methods: Iterable[Method], kb: KnowledgeBase, goal: Sequence[Condition]) -> Problem:
    """The planning problem of making ``goal`` true in the world ``kb`` describes."""
    return Problem.build(instantiate(methods, kb), kb_holds(kb), Goal.of(goal))


def blockers(
    actions: Sequence[GroundAction],
    holds: Holds,
    goal_fact: Fact,
    want: bool = True,
    fluent: set[str] | None = None,
) -> list[tuple[Fact, bool]]:
    """Why a goal literal is out of reach: the preconditions of its achievers that are false and
    that no action can change, each as ``(fact, truth it needs)``; empty if nothing achieves it.
    "No action can change" is judged by the predicate when ``fluent`` (the predicates some
    method changes) is given, else by the atoms the given actions change."""
    changed = set().union(*(a.add | a.delete for a in actions))

    def static(f: Fact) -> bool:
        return f[0] not in fluent if fluent is not None else f not in changed

    found: dict[tuple[Fact, bool], None] = {}
    for a in actions:
        if goal_fact not in (a.add if want else a.delete):
            continue
        for f in sorted(a.pre):
            if static(f) and not holds(f):
                found[(f, True)] = None
        for f in sorted(a.pre_not):
            if static(f) and holds(f):
                found[(f, False)] = None
    return list(found)

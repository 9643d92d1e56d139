"""What a learned method needs and achieves, from the declared models of its steps.

A lesson's steps call methods whose preconditions and effects are declared (a primitive's by its
domain, a learned method's when it was learned). Walking the body bound to the lesson's objects,
step by step, tells what each step needs and what it changes:

* **Preconditions by regression.** A method needs what its steps need and no earlier step
  provides: each precondition of a step on the method's unconditional path that no earlier step
  has changed must hold when the method starts. So does what an effect the person confirmed
  ("Did I finish?" "yes") depends on: opening the gripper over the bin puts the block in the bin
  *when the gripper holds it*, so a ``put_in`` taught as "move to the bin, open your gripper"
  needs ``holding(gripper, ?x)``, while a ``pick_up`` taught on the table needs nothing about the
  table (no step needs it, though the demonstration happened to use it up).
* A called method that declares no effects (a hand-written library method, say) is read through:
  its own steps, bound to the call's objects, are walked in its place.
* **Effects by progression.** What the steps change is tracked as *guarded literals*: "if G held
  at the start, atom A has value v now". A step under "if it is red" adds its effects guarded by
  ``red(x)``; a later step that changes the same atom overrides it. At the end, literals with no
  guard are the method's effects, guarded ones its conditional effects (one per branch, with the
  branch's condition), which the planner can use and a Subtree reads to tell a call is done.
  Effects must agree with what the demonstration showed (a model that predicts otherwise is not
  trusted there). A change the demonstration showed that no model explains is *not* an effect:
  "the block is no longer visible" happens whenever the arm moves, and a Subtree whose effects
  hold skips its work, so only what the steps are declared to achieve counts.

What cannot be modelled is said so, not guessed: a condition that is not a literal (a sensing
test, an "or"), a loop that may run any number of times, a step with no method make the atoms
they may touch *unknown*, which no effect or precondition claims. Everything here is pure: it
reads the registry and the knowledge base and returns conditions lifted to ``?params``.
"""

from __future__ import annotations

from collections.abc import Iterable, Iterator, Sequence
from dataclasses import dataclass, field
from itertools import product

from lingua_bt import frames as f
from lingua_bt.memory.method import NAME_TYPE, Condition, ConditionalEffect, Method
from lingua_bt.memory.registry import MethodRegistry
from lingua_bt.world.grounding import PREPOSITIONS, ground
from lingua_bt.world.kb import Fact, KnowledgeBase

Literal = tuple[Fact, bool]  # an atom and the truth value it has
MAX_DEPTH = 6  # called methods entered, at most, to read their steps
Guard = frozenset[Literal]


@dataclass(frozen=True)
class Entry:
    """From now on (until overridden), ``atom`` has ``value`` if ``branch`` (the lesson's own
    conditions) and ``model`` (what a step's conditional effect depends on) held at the start."""

    atom: Fact
    value: bool
    branch: Guard = frozenset()
    model: Guard = frozenset()

    @property
    def guard(self) -> Guard:
        return self.branch | self.model


@dataclass
class Knowledge:
    """What the steps so far did, relative to the state the method starts in."""

    exclusive: dict[str, str]  # adjective -> attribute it is a value of ("red" -> "color")
    entries: list[Entry] = field(default_factory=list)
    unknown: set[Fact] = field(default_factory=set)
    havoc: bool = False  # a step with no model ran: nothing after it is known
    branched: bool = False  # some step ran under a condition of the lesson

    def value(self, atom: Fact, path: Guard) -> bool | str | None:
        """The atom's value now, on the path ``path``: True/False, None when it depends on what
        is not known, ``"start"`` when no step touched it (its value is the start state's)."""
        return self.deciding(atom, path)[1]

    def deciding(self, atom: Fact, path: Guard) -> tuple[int | None, bool | str | None]:
        """Which entry decides the atom's value on ``path`` (the latest that certainly applies,
        when no later one that might apply says otherwise), and the value."""
        if self.havoc or atom in self.unknown:
            return None, None
        maybe: set[bool] = set()  # values of later changes that may or may not have happened
        for index in range(len(self.entries) - 1, -1, -1):
            entry = self.entries[index]
            if entry.atom != atom:
                continue
            if entry.guard <= path:
                return (index, entry.value) if maybe <= {entry.value} else (None, None)
            if self.consistent(entry.guard | path):
                maybe.add(entry.value)
        return (None, None) if maybe else (None, "start")

    def consistent(self, literals: Iterable[Literal]) -> bool:
        """No atom both true and false, no attribute with two values ("red" and "blue")."""
        seen: dict[Fact, bool] = {}
        values: dict[tuple[str, str], str] = {}
        for atom, value in literals:
            if seen.setdefault(atom, value) != value:
                return False
            key = self.exclusive.get(atom[0])
            exclusive = value and key is not None and len(atom) == 2
            if exclusive and values.setdefault((key, atom[1]), atom[0]) != atom[0]:  # type: ignore[arg-type]
                return False
        return True

    def add(self, atom: Fact, value: bool, branch: Guard, model: Guard = frozenset()) -> None:
        self.entries.append(Entry(atom, value, branch, model))

    def forget(self, atoms: Iterable[Fact]) -> None:
        self.unknown |= set(atoms)

    def atoms(self) -> set[Fact]:
        return {e.atom for e in self.entries} | self.unknown


@dataclass(frozen=True)
class Model:
    """A learned method's preconditions, effects and conditional effects, lifted."""

    preconditions: tuple[Condition, ...] = ()
    effects: tuple[Condition, ...] = ()
    conditional_effects: tuple[ConditionalEffect, ...] = ()


def learned_model(
    method: Method,
    binding: dict[str, str],
    bound_body: f.Frame,
    registry: MethodRegistry,
    kb: KnowledgeBase,
    after: Iterable[Fact],
) -> Model:
    """The model of a method taught with ``binding`` (parameter -> object of the lesson):
    ``bound_body`` is its body bound to those objects, ``after`` the facts at the end of the
    demonstration."""
    walker = _Walker(registry, kb, allowed=_allowed(binding, bound_body, kb))
    walker.walk(bound_body, frozenset())
    known = walker.known
    ids_to_params = {thing: "?" + name for name, thing in binding.items()}
    new = set(after)

    def lift(atom: Fact, value: bool) -> Condition:
        return Condition(atom[0], tuple(ids_to_params.get(t, t) for t in atom[1:]), not value)

    def allowed(atom: Fact) -> bool:
        return all(t in walker.allowed for t in atom[1:])

    def about_method(atom: Fact) -> bool:
        """An effect is about the method's arguments (or, with none, about what it names)."""
        return allowed(atom) and (not binding or any(t in ids_to_params for t in atom[1:]))

    needed: list[Condition] = [lift(a, v) for a, v in walker.needed]
    effects: list[Condition] = []
    clauses: dict[Guard, list[Condition]] = {}
    for entry in _final(known):
        if not about_method(entry.atom):
            continue
        if not entry.branch:
            if (entry.atom in new) != entry.value:
                continue  # the demonstration showed otherwise: the model is not trusted here
            if not all(allowed(a) for a, _ in entry.model):
                continue
            needed += [lift(a, v) for a, v in sorted(entry.model)]
            effects.append(lift(entry.atom, entry.value))
        elif all(allowed(a) for a, _ in entry.guard):
            clauses.setdefault(entry.guard, []).append(lift(entry.atom, entry.value))
    conditional = tuple(
        ConditionalEffect(tuple(lift(a, v) for a, v in sorted(guard)), tuple(eff))
        for guard, eff in clauses.items()
    )
    return Model(_unique(needed), _unique(effects), conditional)


def _final(known: Knowledge) -> list[Entry]:
    """The entries still in force at the end, in step order: each entry that still decides its
    atom's value on its own guard's path (no later step changed it, not even possibly)."""
    return [
        entry
        for index, entry in enumerate(known.entries)
        if known.deciding(entry.atom, entry.guard)[0] == index
    ]


def _unique(conditions: Iterable[Condition]) -> tuple[Condition, ...]:
    return tuple(dict.fromkeys(conditions))


def _allowed(binding: dict[str, str], body: f.Frame, kb: KnowledgeBase) -> set[str]:
    """The things a learned model may talk about: the lesson's objects, the constants its body
    names, and fixtures (things that are the only one of their kind: the gripper, the bin)."""
    out = set(binding.values())
    for frame in f.walk(body):
        if isinstance(frame, (f.ObjectFrame, f.Ref)):
            found = ground(frame, kb)
            if found.ok:
                out |= set(found.chosen)
    out |= {t.id for t in kb.things() if t.id == t.type}
    return out


class _Walker:
    """Walks a bound body step by step, tracking ``Knowledge`` and what the steps need."""

    def __init__(self, registry: MethodRegistry, kb: KnowledgeBase, allowed: set[str]) -> None:
        self.registry, self.kb, self.allowed = registry, kb, allowed
        self.known = Knowledge(_attribute_values(kb))
        self.needed: list[Literal] = []
        self.depth = 0  # methods entered to read their steps (see ``apply``)

    def walk(self, frame: f.Frame, path: Guard) -> None:
        if self.known.havoc:
            return
        match frame:
            case f.Sequence(children=children):
                for child in children:
                    self.walk(child, path)
            case f.Task() | f.Statement():
                self.call(frame, path)
            case f.If():
                self.branch(frame, path)
            case f.Repeat(times=int(times), body=body) if times > 0:
                for _ in range(min(times, 2)):  # a second round shows what a repeat undoes
                    self.walk(body, path)
            case f.When(persistent=False, body=body):
                self.walk(body, path)  # a one-shot trigger runs its body once
            case f.Assertion(told=True):
                for atom, value in condition_literals(frame, self.kb) or ():
                    self.known.add(atom, value, path)
            case f.Selector() | f.Repeat() | f.ForDuration() | f.While() | f.Until() | f.When():
                self.known.branched = True  # any branch, or any number of rounds, may run
                self.known.forget(self.touched(frame))
            case _:
                pass  # prohibitions ("do not ...") and goal checks change nothing

    def branch(self, frame: f.If, path: Guard) -> None:
        self.known.branched = True
        literals = condition_literals(frame.condition, self.kb)
        if literals is None:
            self.known.forget(self.touched(frame))
            return
        then = path | frozenset(literals)
        if self.known.consistent(then):
            self.walk(frame.then, then)
        if frame.else_ is not None:
            if len(literals) != 1:  # "not (a and b)" is no single literal
                self.known.forget(self.touched(frame.else_))
                return
            ((atom, value),) = literals
            otherwise = path | {(atom, not value)}
            if self.known.consistent(otherwise):
                self.walk(frame.else_, otherwise)

    def touched(self, frame: f.Frame) -> set[Fact]:
        """The atoms a frame may change, however it runs."""
        inner = _Walker(self.registry, self.kb, self.allowed)
        inner.depth = self.depth + 1  # methods entered inside count towards the bound
        for task in (x for x in f.walk(frame) if isinstance(x, (f.Task, f.Statement))):
            inner.call(task, frozenset(), needs=False)
        if inner.known.havoc:
            self.known.havoc = True
        return inner.known.atoms()

    def call(self, frame: f.Task | f.Statement, path: Guard, needs: bool = True) -> None:
        if isinstance(frame, f.Task) and frame.negated:
            return
        names = self.registry.name_slots(frame.name, len(frame.args))
        per_arg: list[list[str]] = []
        for index, arg in enumerate(frame.args):
            if index in names and isinstance(arg, f.ObjectFrame):
                per_arg.append([arg.noun.replace(" ", "_")])  # a new name, not a thing
                continue
            found = ground(arg, self.kb) if not isinstance(arg, f.Param) else None
            if found is None or not found.ok or not found.chosen:
                self.known.havoc = True  # a step on nothing known: what follows is not known
                return
            per_arg.append(list(found.chosen))
        for ids in product(*per_arg):  # a set argument makes one call per item
            types = [NAME_TYPE if i in names else self.kb[t].type for i, t in enumerate(ids)]
            method = lookup(self.registry, frame.name, types, self.kb)
            if method is None:
                self.known.havoc = True  # a step with no model: what follows is not known
                return
            self.apply(method, list(ids), path, needs)

    def apply(self, method: Method, ids: list[str], path: Guard, needs: bool) -> None:
        binding = {p.name: i for p, i in zip(method.params, ids, strict=True)}
        known = self.known
        if needs and not path:
            for pre in (c.bind(binding) for c in method.preconditions):
                atom = _fact(pre)
                if (
                    known.value(atom, path) == "start"
                    and (atom, not pre.negated) not in self.needed
                ):
                    self.needed.append((atom, not pre.negated))
        if method.body is not None and not method.effects and not method.conditional_effects:
            self.enter(method, binding, path, needs)  # declares no effects: its steps tell
            return
        changes: list[Entry] = [
            Entry(_fact(c), not c.negated, path) for c in (e.bind(binding) for e in method.effects)
        ]
        for clause in method.conditional_effects:
            changes += self.clause_changes(clause.bind(binding), path, method.primitive is None)
        # every change is decided in the state before the step, then applied together
        for entry in changes:
            if entry.atom not in known.unknown:
                known.add(entry.atom, entry.value, entry.branch, entry.model)

    def enter(self, method: Method, binding: dict[str, str], path: Guard, needs: bool) -> None:
        """Walk the steps of a called method that declares no effects (a hand-written library
        method, say), bound to the call's objects, as if they were steps of the lesson."""
        if self.depth >= MAX_DEPTH:
            self.known.havoc = True  # too deep (or recursive) to follow
            return
        assert method.body is not None
        kb = self.kb

        def bound(frame: f.Frame) -> f.Frame:
            if isinstance(frame, f.Param) and frame.name in binding:
                thing = binding[frame.name]
                return f.Ref((thing,), kb[thing].describe() if thing in kb else frame.noun)
            return frame

        self.depth += 1
        self.allowed |= set(binding.values())
        if needs:
            self.walk(f.map_frames(method.body, bound), path)
        else:
            self.known.forget(self.touched(f.map_frames(method.body, bound)))
        self.depth -= 1

    def clause_changes(self, clause: ConditionalEffect, path: Guard, learned: bool) -> list[Entry]:
        """The changes of one conditional effect of a step, for each binding of its variables:
        a condition known to hold is dropped, one known false cancels it, one no step touched is
        kept as a guard (a learned method's conditions as branch conditions, a primitive's as
        what its effect depends on), and one that may or may not hold makes its effects unknown."""
        out: list[Entry] = []
        for binding in self._forall_bindings(clause):
            when = [c.bind(binding) for c in clause.when]
            effects = [c.bind(binding) for c in clause.effects]
            guard: set[Literal] = set()
            fires: bool | None = True
            for condition in when:
                atom, wanted = _fact(condition), not condition.negated
                value = self.known.value(atom, path)
                if value == "start":
                    guard.add((atom, wanted))
                elif value is None:
                    fires = None
                elif value != wanted:
                    fires = False
                    break
            if fires is False or not self.known.consistent(guard | path):
                continue
            if fires is None:
                self.known.forget(_fact(e) for e in effects)
                continue
            branch, model = (path | guard, frozenset()) if learned else (path, frozenset(guard))
            out += [Entry(_fact(e), not e.negated, frozenset(branch), model) for e in effects]
        return out

    def _forall_bindings(self, clause: ConditionalEffect) -> Iterator[dict[str, str]]:
        """Bindings of a clause's free variables over the things the model may talk about."""
        choices = [
            sorted(
                t
                for t in self.allowed
                if t in self.kb and self.kb.types.is_a(self.kb[t].type, v.type)
            )
            for v in clause.forall
        ]
        for combo in product(*choices):
            yield {v.name: t for v, t in zip(clause.forall, combo, strict=True)}


def condition_literals(frame: f.Frame, kb: KnowledgeBase) -> list[Literal] | None:
    """A lesson's condition as literals over grounded things ("it is red": ``red(block_1)``), or
    None when it is not a conjunction of literals (a sensing test, an "or", an unclear thing)."""
    if isinstance(frame, f.Not):
        inner = condition_literals(frame.child, kb)
        if inner is None or len(inner) != 1:
            return None
        ((inner_atom, value),) = inner
        return [(inner_atom, not value)]
    if isinstance(frame, f.Sequence):
        parts = [condition_literals(c, kb) for c in frame.children]
        return None if any(p is None for p in parts) else [x for p in parts for x in p or ()]
    if not isinstance(frame, f.Assertion):
        return None
    subject = ground(frame.subject, kb)
    if not subject.ok or len(subject.chosen) != 1:
        return None
    prop = frame.property
    if "adjective" in prop:
        atom: Fact = (str(prop["adjective"]), subject.chosen[0])
    else:
        other = ground(prop["object"], kb)
        if not other.ok or len(other.chosen) != 1:
            return None
        predicate = PREPOSITIONS.get(str(prop["preposition"]), str(prop["preposition"]))
        atom = (predicate, subject.chosen[0], other.chosen[0])
    return [(atom, not frame.negated)]


def lookup(
    registry: MethodRegistry, label: str, types: Sequence[str], kb: KnowledgeBase
) -> Method | None:
    """The method a call of ``label`` with arguments of these types runs, as a Subtree finds it
    (its own label, or the one label that extends it with a preposition: "move home" is
    ``move_to``)."""
    found = registry.lookup(label, types, kb.types)
    if found is not None:
        return found
    extended = [
        lb
        for lb in registry.labels()
        if lb.startswith(label + "_") and lb.count("_") == label.count("_") + 1
    ]
    return registry.lookup(extended[0], types, kb.types) if len(extended) == 1 else None


def _fact(condition: Condition) -> Fact:
    return (condition.predicate, *condition.terms)


def _attribute_values(kb: KnowledgeBase) -> dict[str, str]:
    """Which attribute each word names a value of ("red" is a color): one thing has one value
    per attribute, so "red" and "blue" exclude each other."""
    out: dict[str, str] = {}
    for thing in kb.things():
        for key, value in thing.attributes.items():
            if isinstance(value, str):
                out.setdefault(value, key)
    return out

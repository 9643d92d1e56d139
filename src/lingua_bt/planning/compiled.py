"""A problem compiled for fast search: states as bit sets, and the h_max heuristic.

Each fluent fact gets a bit, so a state is one Python ``int``: testing an action is two ``&``s,
applying it one ``&`` and one ``|``, and states hash as fast as integers.

``h_max`` (Bonet and Geffner's max heuristic) estimates the steps from a state to the goal by
exploring the *relaxed* problem, where nothing is ever deleted, layer by layer: a literal's cost
is the layer where it first appears, an action fires once all its preconditions have appeared,
and the estimate is the layer where the last goal literal appears. Ignoring deletes can only make
the goal nearer, so the estimate never exceeds the true distance (admissible) and A* with it still
finds shortest plans; no layer reaching the goal proves the state is a dead end. Negative
preconditions are literals of their own ("``f`` is false"), present at the start when ``f`` is
false and made by the actions that delete ``f``. The exploration is a generator that yields every
``CHUNK`` steps, so one estimate over a large problem can be spread over ticks too.

Conditional effects (``Clause``) are masks too, tested on the state before the action; in the
relaxed problem each is an action of its own, needing the action's preconditions and its own.
"""

from __future__ import annotations

from collections.abc import Generator, Iterator

from lingua_bt.planning.problem import GroundAction, Problem, State, drain
from lingua_bt.world.kb import Fact

CHUNK = 4096  # relaxed steps between pauses
PAUSE_EVERY = 512  # actions compiled between pauses


def bits(mask: int) -> Iterator[int]:
    """The positions of the set bits of ``mask``, lowest first."""
    while mask:
        low = mask & -mask
        yield low.bit_length() - 1
        mask ^= low


class Compiled:
    """The problem's facts as bits, its actions as masks, and the relaxed problem for h_max.
    Build it with ``Compiled.building(problem)`` (sliced) or ``Compiled.of(problem)``."""

    facts: list[Fact]
    actions: list[GroundAction]
    pre: list[int]  # masks, per action
    pre_not: list[int]
    add: list[int]
    keep: list[int]  # everything but the deleted facts
    initial: int
    goal_true: int
    goal_false: int
    always: list[int]  # actions with no positive precondition
    by_bit: dict[int, list[int]]
    clauses: dict[int, list[tuple[int, int, int, int]]]  # per action: pre, pre_not, add, delete

    @staticmethod
    def of(problem: Problem) -> Compiled:
        return drain(Compiled.building(problem))

    @staticmethod
    def building(problem: Problem) -> Generator[None, None, Compiled]:
        c = Compiled()
        atoms = set(problem.initial) | problem.goal.atoms()
        for k, a in enumerate(problem.actions):
            atoms |= a.atoms() if a.clauses else a.pre | a.pre_not | a.add | a.delete
            if k % PAUSE_EVERY == PAUSE_EVERY - 1:
                yield
        c.facts = sorted(atoms)
        index = {f: i for i, f in enumerate(c.facts)}
        c.actions = list(problem.actions)
        yield

        def mask(facts: frozenset[Fact]) -> int:
            out = 0
            for f in facts:
                out |= 1 << index[f]
            return out

        c.pre, c.pre_not, c.add, c.keep = [], [], [], []
        c.clauses = {}
        for k, a in enumerate(c.actions):
            c.pre.append(mask(a.pre))
            c.pre_not.append(mask(a.pre_not))
            c.add.append(mask(a.add))
            c.keep.append(~mask(a.delete))
            if a.clauses:
                c.clauses[k] = [
                    (mask(x.pre), mask(x.pre_not), mask(x.add), mask(x.delete)) for x in a.clauses
                ]
            if k % PAUSE_EVERY == PAUSE_EVERY - 1:
                yield
        c.initial = mask(problem.initial)
        c.goal_true, c.goal_false = mask(problem.goal.true), mask(problem.goal.false)
        # successors: actions by their lowest positive precondition (states are small)
        c.always, c.by_bit = [], {}
        for k, p in enumerate(c.pre):
            if p:
                c.by_bit.setdefault((p & -p).bit_length() - 1, []).append(k)
            else:
                c.always.append(k)
            if k % PAUSE_EVERY == PAUSE_EVERY - 1:
                yield
        yield from c._relax(problem, index)
        return c

    def _relax(self, problem: Problem, index: dict[Fact, int]) -> Iterator[None]:
        """Relaxed literals: fact i true is i; fact i false is n + j, for the facts tested false.
        An action with one precondition is *unary*: what it makes is listed under that literal
        (``unary``), so the exploration needs no counter for it (most actions are unary)."""
        n = len(self.facts)
        false = {index[f] for f in problem.goal.false}
        for k, a in enumerate(self.actions):
            false.update(index[f] for f in a.pre_not)
            for x in a.clauses:
                false.update(index[f] for f in x.pre_not)
            if k % PAUSE_EVERY == PAUSE_EVERY - 1:
                yield
        tested_false = sorted(false)
        negative = {i: n + j for j, i in enumerate(tested_false)}
        self.negative = list(negative.items())
        self.literals = n + len(negative)
        self.needs: list[list[int]] = [[] for _ in range(self.literals)]  # literal → actions
        unary: list[set[int]] = [set() for _ in range(self.literals)]
        self.makes: list[list[int]] = []
        self.count: list[int] = []
        self.free: list[int] = []  # actions with no preconditions
        for k, a in enumerate(self.actions):
            pre = [index[f] for f in a.pre] + [negative[index[f]] for f in a.pre_not]
            made = [index[f] for f in a.add]
            made += [negative[index[f]] for f in a.delete if index[f] in negative]
            self.makes.append(made)
            self.count.append(len(pre))
            if not pre:
                self.free.append(k)
            elif len(pre) == 1:
                unary[pre[0]].update(made)
            else:
                for lit in pre:
                    self.needs[lit].append(k)
            if k % PAUSE_EVERY == PAUSE_EVERY - 1:
                yield
        # each conditional effect is a relaxed action of its own: the action's preconditions
        # and the clause's, making what the clause adds (and the "false" of what it deletes)
        for k, a in enumerate(self.actions):
            if k % PAUSE_EVERY == PAUSE_EVERY - 1:
                yield
            for x in a.clauses:
                pre = [index[f] for f in a.pre | x.pre]
                pre += [negative[index[f]] for f in a.pre_not | x.pre_not]
                made = [index[f] for f in x.add]
                made += [negative[index[f]] for f in x.delete if index[f] in negative]
                relaxed = len(self.makes)
                self.makes.append(made)
                self.count.append(len(pre))
                if not pre:
                    self.free.append(relaxed)
                elif len(pre) == 1:
                    unary[pre[0]].update(made)
                else:
                    for lit in pre:
                        self.needs[lit].append(relaxed)
        self.unary = [sorted(u) for u in unary]
        self.goal = [index[f] for f in problem.goal.true]
        self.goal += [negative[index[f]] for f in problem.goal.false]

    # --- search ----------------------------------------------------------------------------
    def successors(self, state: int) -> Iterator[tuple[int, int]]:
        """``(action index, next state)`` for each action applicable in ``state``."""
        pre, pre_not, add, keep = self.pre, self.pre_not, self.add, self.keep
        candidates = list(self.always)
        for bit in bits(state):
            candidates.extend(self.by_bit.get(bit, ()))
        for k in sorted(candidates):
            if state & pre[k] == pre[k] and not state & pre_not[k]:
                clauses = self.clauses.get(k)
                if clauses is None:
                    yield k, (state & keep[k]) | add[k]
                    continue
                gone, made = 0, add[k]  # the clauses that fire, on the state before
                for c_pre, c_not, c_add, c_del in clauses:
                    if state & c_pre == c_pre and not state & c_not:
                        gone, made = gone | c_del, made | c_add
                yield k, (state & keep[k] & ~gone) | made

    def satisfied(self, state: int) -> bool:
        return state & self.goal_true == self.goal_true and not state & self.goal_false

    def state(self, state: int) -> State:
        return frozenset(self.facts[i] for i in bits(state))

    def h_max(self, state: int) -> Generator[None, None, int | None]:
        """The h_max estimate of ``state`` (None: a dead end); yields every ``CHUNK`` steps."""
        reached = bytearray(self.literals)
        frontier = list(bits(state))
        for i, lit in self.negative:
            if not state >> i & 1:
                frontier.append(lit)
        for lit in frontier:
            reached[lit] = 1
        left = sum(1 for g in self.goal if not reached[g])
        if not left:
            return 0
        goal = bytearray(self.literals)
        for g in self.goal:
            goal[g] = 1
        count, needs, makes, unary = self.count[:], self.needs, self.makes, self.unary
        fire = list(self.free)
        layer = steps = 0
        while frontier or fire:
            layer += 1
            made: list[int] = []
            for lit in frontier:
                for q in unary[lit]:
                    if not reached[q]:
                        reached[q] = 1
                        made.append(q)
                waiting = needs[lit]
                for k in waiting:
                    count[k] -= 1
                    if not count[k]:
                        fire.append(k)
                steps += len(waiting) + len(unary[lit])
            for k in fire:
                for q in makes[k]:
                    if not reached[q]:
                        reached[q] = 1
                        made.append(q)
            for q in made:
                if goal[q]:
                    left -= 1
            if not left:
                return layer
            frontier, fire = made, []
            if steps >= CHUNK:
                steps = 0
                yield
        return None

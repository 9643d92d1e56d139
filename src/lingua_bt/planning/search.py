"""Shortest-plan search: A* with h_max, resumable in slices, bounded, cached.

``Search`` is A* over the states of a ``Problem`` (compiled to bit sets, ``compiled``), ordered by
steps so far plus the admissible h_max estimate, ties broken towards the goal (lower estimate) and
then in action order, and stopped when a goal state is taken from the queue: the plan is a
shortest one. Estimates are computed lazily: a new state is queued with its parent's estimate
minus one, a lower bound since h_max is consistent, and estimated exactly only when it is taken
out (then queued again if its exact estimate is higher), so the many successors that are never
taken out cost no estimate. Dead ends (no relaxed plan) are dropped, and so are states whose
estimate shows no plan within ``max_depth`` steps can pass through them.

``Job`` does the whole repair for methods, a knowledge base and a goal: grounding backwards from
the goal (``grounding.Grounder``), building and simplifying the problem, then the search. Every
stage is a generator that pauses often, and ``advance(budget)`` runs them for at most ``budget``
seconds and returns ``None`` while unfinished, so a behaviour-tree leaf can plan a little on
every tick and never stall the tick loop. Bounds (plan length, time across all slices, states
kept, ground actions built) are configurable, and the result reports why it stopped: ``found``,
``unsolvable`` (nothing reaches the goal), ``depth_limit``, ``time_limit``, ``state_limit`` or
``action_limit`` (the world has more possible actions than may be built).

``Planner`` keeps two caches, least-recently-used and bounded (in entries, and in the ground
actions they hold: at most ``max_actions`` beyond the newest entry): finished answers keyed on the
problem (goal, relevant initial state and relevant actions), so the same repair in the same
situation is answered without searching, and groundings keyed on the methods, goal and objects
and checked against the static facts they read, so a repair in a world where only fluents
changed (the robot moved) skips grounding. Only bound-independent answers (a shortest plan, a
proof that none exists) are cached.

Time is read from an injected ``timer``: by default the planning thread's CPU time, so slices and
the time limit count the planner's own work, and a machine busy with other programs makes neither
the robot give up sooner nor a small repair spill into a second tick. It bounds how long the work
runs; it never changes which plan is found.
"""

from __future__ import annotations

import heapq
import time
from collections import OrderedDict
from collections.abc import Callable, Generator, Iterable, Sequence
from dataclasses import dataclass, field, replace
from typing import Protocol

from lingua_bt.memory.method import Condition, Method
from lingua_bt.planning.compiled import Compiled
from lingua_bt.planning.grounding import Grounder, schemas_sliced
from lingua_bt.planning.problem import Goal, Problem, ProblemKey, Step, kb_holds
from lingua_bt.world.kb import Fact, KnowledgeBase

Timer = Callable[[], float]
Work = Generator[None, None, "PlanResult"]


@dataclass(frozen=True)
class Bounds:
    max_depth: int = 10  # longest plan looked for
    time_limit: float = 2.0  # seconds of work in all (across slices)
    max_states: int = 500_000  # states kept in memory
    max_actions: int = 100_000  # ground actions built

    def to_dict(self) -> dict[str, float]:
        return {
            "max_depth": self.max_depth,
            "time_limit": self.time_limit,
            "max_states": self.max_states,
            "max_actions": self.max_actions,
        }


@dataclass(frozen=True)
class PlanResult:
    """What a search found, and what it cost."""

    status: str  # found | unsolvable | depth_limit | time_limit | state_limit | action_limit
    steps: tuple[Step, ...] = ()
    expanded: int = 0
    generated: int = 0
    seconds: float = 0.0
    bounds: Bounds = field(default_factory=Bounds)
    ground_actions: int = 0
    relevant_actions: int = 0
    unreachable: tuple[Fact, ...] = ()
    cached: bool = False
    longest_slice: float = 0.0  # seconds: the most one call of ``advance`` worked

    @property
    def found(self) -> bool:
        return self.status == "found"

    def __str__(self) -> str:
        head = " ; ".join(map(str, self.steps)) if self.found else self.status
        return (
            f"{head} [{self.expanded} expanded, {self.seconds * 1000:.2f} ms"
            f"{', cached' if self.cached else ''}]"
        )

    def to_dict(self) -> dict[str, object]:
        return {
            "status": self.status,
            "steps": [s.to_dict() for s in self.steps],
            "expanded": self.expanded,
            "generated": self.generated,
            "seconds": self.seconds,
            "bounds": self.bounds.to_dict(),
            "ground_actions": self.ground_actions,
            "relevant_actions": self.relevant_actions,
            "unreachable": [list(f) for f in self.unreachable],
            "cached": self.cached,
            "longest_slice": self.longest_slice,
        }


class Sliced:
    """Runs a generator of work in time slices, within a total time limit."""

    def __init__(self, bounds: Bounds, timer: Timer) -> None:
        self.bounds, self.timer = bounds, timer
        self.result: PlanResult | None = None
        self.seconds = self.longest_slice = 0.0
        self._work: Work | None = None

    @property
    def done(self) -> bool:
        return self.result is not None

    def work(self) -> Work:
        raise NotImplementedError

    def stopped(self, status: str) -> PlanResult:
        """The result when the work is cut short by a bound."""
        raise NotImplementedError

    def advance(self, budget: float | None = None) -> PlanResult | None:
        """Work for at most ``budget`` seconds (None: until finished); the result once done."""
        if self.result is not None:
            return self.result
        if self._work is None:
            self._work = self.work()
        began = self.timer()
        result: PlanResult | None = None
        while result is None:
            try:
                next(self._work)
            except StopIteration as stop:
                result = stop.value
                break
            now = self.timer()
            if self.seconds + (now - began) >= self.bounds.time_limit:
                result = self._stop("time_limit", now - began)
                break
            if budget is not None and now - began >= budget:
                self._account(now - began)
                return None
        if result is not None and self.result is None:
            self._account(self.timer() - began)
            self._finish(replace(result, seconds=self.seconds, longest_slice=self.longest_slice))
        return self.result

    def _account(self, spent: float) -> None:
        self.seconds += spent
        self.longest_slice = max(self.longest_slice, spent)

    def _stop(self, status: str, spent: float) -> PlanResult:
        self._account(spent)
        result = self.stopped(status)
        self._finish(replace(result, seconds=self.seconds, longest_slice=self.longest_slice))
        return result

    def _finish(self, result: PlanResult) -> None:
        self.result = result
        self._work = None


class Search(Sliced):
    """One A* search over a built problem, run in slices with ``advance``."""

    def __init__(
        self,
        problem: Problem,
        bounds: Bounds = Bounds(),
        timer: Timer = time.thread_time,
        on_done: Callable[[PlanResult], None] | None = None,
    ) -> None:
        super().__init__(bounds, timer)
        self.problem, self.on_done = problem, on_done
        self.expanded = self.generated = 0
        if problem.unreachable:
            self._finish(self._result("unsolvable"))

    def work(self) -> Work:
        return self.search()

    def stopped(self, status: str) -> PlanResult:
        return self._result(status)

    def _finish(self, result: PlanResult) -> None:
        super()._finish(result)
        if self.on_done is not None:
            self.on_done(result)

    def _result(self, status: str, steps: Sequence[Step] = ()) -> PlanResult:
        p = self.problem
        return PlanResult(
            status,
            tuple(steps),
            self.expanded,
            self.generated,
            self.seconds,
            self.bounds,
            p.ground_actions,
            len(p.actions),
            p.unreachable,
        )

    def search(self) -> Work:
        """A* (see the module docstring), pausing after each state it looks at."""
        c = yield from Compiled.building(self.problem)
        start, max_depth = c.initial, self.bounds.max_depth
        if c.satisfied(start):
            return self._result("found")
        h = yield from c.h_max(start)
        if h is None:
            return self._result("unsolvable")
        if h > max_depth:
            return self._result("depth_limit")
        best = {start: 0}
        known = {start: h}  # exact estimates, computed when a state is first taken out
        parents: dict[int, tuple[int, int]] = {}
        closed: set[int] = set()
        queue = [(h, h, 0, 0, start)]  # f, estimate, order, g, state
        cut_off = False
        order = 0
        while queue:
            _, estimate, _, g, state = heapq.heappop(queue)
            if state in closed or best[state] != g:
                continue  # expanded already, or queued again since with fewer steps
            exact = known.get(state)
            if exact is None:
                exact = yield from c.h_max(state)
                if exact is None:
                    closed.add(state)  # a dead end: never worth another look
                    continue
                known[state] = exact
                if g + exact > max_depth:
                    cut_off = True
                    continue
                if exact > estimate:  # not the best after all: back in the queue, exactly
                    order += 1
                    heapq.heappush(queue, (g + exact, exact, order, g, state))
                    continue
            if c.satisfied(state):
                return self._result("found", self._plan(c, parents, state))
            closed.add(state)
            self.expanded += 1
            step = g + 1
            # a child's estimate is at least this state's minus one (h_max is consistent):
            # queued with that bound, it is estimated exactly only if it is taken out
            bound = max(exact - 1, 0)
            for k, child in c.successors(state):
                if child in closed or best.get(child, step + 1) <= step:
                    continue
                guess = known.get(child, bound)
                if step + guess > max_depth:
                    cut_off = True
                    continue
                if len(best) >= self.bounds.max_states:
                    return self._result("state_limit")
                self.generated += 1
                best[child], parents[child] = step, (state, k)
                order += 1
                heapq.heappush(queue, (step + guess, guess, order, step, child))
            yield
        return self._result("depth_limit" if cut_off else "unsolvable")

    @staticmethod
    def _plan(c: Compiled, parents: dict[int, tuple[int, int]], state: int) -> list[Step]:
        steps: list[Step] = []
        while state in parents:
            state, k = parents[state]
            steps.append(c.actions[k].step)
        return steps[::-1]


class Searcher(Protocol):
    """What answers a built problem: a ``Planner``, or anything standing in its place (a planner
    that hands big problems to another engine, a probe that watches the searches)."""

    def search(self, problem: Problem) -> Search: ...


class Job(Sliced):
    """A whole repair in slices: ground from the goal, build the problem, search (the module
    docstring has the stages). ``stage`` says which is under way, for progress messages.
    ``planner`` answers the built problem; when it is a ``Planner``, its bounds, timer and
    grounding cache are used too (else the default bounds, and no grounding cache)."""

    def __init__(
        self,
        planner: Searcher,
        methods: Iterable[Method],
        kb: KnowledgeBase,
        goal: Sequence[Condition] | Goal,
    ) -> None:
        own = planner if isinstance(planner, Planner) else None
        super().__init__(
            own.bounds if own else getattr(planner, "bounds", Bounds()),
            own.timer if own else time.thread_time,
        )
        self.planner, self.cache, self.kb = planner, own, kb
        self.goal = goal if isinstance(goal, Goal) else Goal.of(goal)
        self.methods = methods
        self.stage = "grounding"
        self.grounder: Grounder | None = None
        self.search: Search | None = None
        self.problem: Problem | None = None

    @property
    def expanded(self) -> int:
        return self.search.expanded if self.search is not None else 0

    def work(self) -> Work:
        holds = kb_holds(self.kb)
        if all(holds(f) for f in self.goal.true) and not any(holds(f) for f in self.goal.false):
            return PlanResult("found", bounds=self.bounds)  # nothing to do
        compiled = yield from schemas_sliced(self.methods, self.goal)
        if self.cache is not None:
            grounder = self.cache.grounding(compiled, self.kb, self.goal)
        else:
            grounder = Grounder(compiled, self.kb, self.goal, self.bounds.max_actions)
        self.grounder = grounder
        yield
        if not grounder.done:
            yield from grounder.run()
            if self.cache is not None:
                yield
                self.cache.remember_grounding(compiled, self.kb, self.goal, grounder)
        if grounder.capped:
            return self.stopped("action_limit")
        self.stage = "building"
        yield
        actions = grounder.actions
        yield
        atoms = yield from grounder.atoms()
        self.problem = yield from Problem.building(actions, holds, self.goal, atoms)
        self.stage = "searching"
        self.search = self.planner.search(self.problem)
        while (result := self.search.advance(0.0)) is None:  # one step of it at a time
            yield
        return result

    def stopped(self, status: str) -> PlanResult:
        if self.search is not None:
            return self.search.stopped(status)
        built = len(self.grounder.built) if self.grounder is not None else 0
        return PlanResult(status, bounds=self.bounds, ground_actions=built)


GroundingKey = tuple[object, ...]


class Planner:
    """Searches with fixed bounds and remembers finished answers and groundings (least recently
    used first out)."""

    def __init__(
        self, bounds: Bounds = Bounds(), cache_size: int = 256, timer: Timer = time.thread_time
    ) -> None:
        self.bounds, self.timer, self.cache_size = bounds, timer, cache_size
        self._cache: OrderedDict[ProblemKey, PlanResult] = OrderedDict()
        self._groundings: OrderedDict[GroundingKey, Grounder] = OrderedDict()
        self.hits = self.misses = 0
        self.grounding_hits = 0

    def search(self, problem: Problem) -> Search:
        """A search for ``problem``, already finished when the answer is cached."""
        key = problem.key
        cached = self._cache.get(key)
        search = Search(
            problem,
            self.bounds,
            self.timer,
            on_done=None if cached else lambda r: self._remember(key, r),
        )
        if cached is not None:
            self.hits += 1
            self._cache.move_to_end(key)
            search.result = replace(cached, cached=True, seconds=0.0, expanded=0, generated=0)
        else:
            self.misses += 1
        return search

    def job(
        self, methods: Iterable[Method], kb: KnowledgeBase, goal: Sequence[Condition] | Goal
    ) -> Job:
        """The repair of making ``goal`` true in ``kb`` with ``methods``, to run in slices."""
        return Job(self, methods, kb, goal)

    def plan(self, problem: Problem) -> PlanResult:
        """Search to the end (within the bounds)."""
        result = self.search(problem).advance()
        assert result is not None
        return result

    def solve(
        self, methods: Iterable[Method], kb: KnowledgeBase, goal: Sequence[Condition] | Goal
    ) -> PlanResult:
        """Ground, build and search to the end (within the bounds)."""
        result = self.job(methods, kb, goal).advance()
        assert result is not None
        return result

    # --- caches ------------------------------------------------------------------------------
    def _remember(self, key: ProblemKey, result: PlanResult) -> None:
        if result.status not in ("found", "unsolvable"):
            return  # depends on the bounds or the machine's speed
        self._cache[key] = result
        # a key holds its problem's actions: keep the entries, and the actions they hold, bounded
        while len(self._cache) > 1 and (
            len(self._cache) > self.cache_size
            or sum(r.relevant_actions for r in self._cache.values()) > self.bounds.max_actions
        ):
            self._cache.popitem(last=False)

    @staticmethod
    def _grounding_key(schemas: Sequence[object], kb: KnowledgeBase, goal: Goal) -> GroundingKey:
        return (tuple(schemas), goal, tuple((t.id, t.type) for t in kb.things()))

    def grounding(self, schemas: Sequence[object], kb: KnowledgeBase, goal: Goal) -> Grounder:
        """A finished grounding from the cache if the static facts it read are unchanged, else
        a fresh one to run."""
        key = self._grounding_key(schemas, kb, goal)
        cached = self._groundings.get(key)
        if cached is not None and cached.still_valid(kb):
            self._groundings.move_to_end(key)
            self.grounding_hits += 1
            return cached
        return Grounder(schemas, kb, goal, self.bounds.max_actions)  # type: ignore[arg-type]

    def remember_grounding(
        self, schemas: Sequence[object], kb: KnowledgeBase, goal: Goal, grounder: Grounder
    ) -> None:
        if grounder.capped:
            return  # a bound was hit: not an answer worth keeping
        self._groundings[self._grounding_key(schemas, kb, goal)] = grounder
        while len(self._groundings) > 1 and (
            len(self._groundings) > max(1, self.cache_size // 16)
            or sum(len(g.built) for g in self._groundings.values()) > self.bounds.max_actions
        ):
            self._groundings.popitem(last=False)

    def clear(self) -> None:
        self._cache.clear()
        self._groundings.clear()

"""Shortest-plan search: breadth-first over states, resumable in slices, bounded, cached.

``Search`` is a breadth-first search with visited-state pruning, so the first plan it finds is a
shortest one. It is *resumable*: ``advance(budget)`` works for at most ``budget`` seconds and
returns ``None`` while unfinished, so a behaviour-tree leaf can search a little on every tick and
never stall the tick loop. Bounds (plan length, search time, states) are configurable and the
result reports them, with why the search stopped: ``found``, ``unsolvable`` (the whole reachable
space was seen), ``depth_limit``, ``time_limit`` or ``state_limit``.

``Planner`` keeps a cache of finished answers keyed on the problem (goal, relevant initial state and
relevant actions): the same repair in the same situation is answered without searching. Only
bound-independent answers (a shortest plan, a proof that none exists) are cached.

Time is read from an injected ``timer`` (wall time by default): it bounds how long the search
runs, it never changes which plan is found.
"""

from __future__ import annotations

import time
from collections import OrderedDict, deque
from collections.abc import Callable
from dataclasses import dataclass, field, replace

from lingua_bt.planning.problem import GroundAction, Problem, State, Step
from lingua_bt.world.kb import Fact

Timer = Callable[[], float]
CHECK_EVERY = 32  # expansions between looks at the timer


@dataclass(frozen=True)
class Bounds:
    max_depth: int = 10  # longest plan looked for
    time_limit: float = 2.0  # seconds of searching in all (across slices)
    max_states: int = 500_000  # states kept in memory

    def to_dict(self) -> dict[str, float]:
        return {
            "max_depth": self.max_depth,
            "time_limit": self.time_limit,
            "max_states": self.max_states,
        }


@dataclass(frozen=True)
class PlanResult:
    """What a search found, and what it cost."""

    status: str  # found | unsolvable | depth_limit | time_limit | state_limit
    steps: tuple[Step, ...] = ()
    expanded: int = 0
    generated: int = 0
    seconds: float = 0.0
    bounds: Bounds = field(default_factory=Bounds)
    ground_actions: int = 0
    relevant_actions: int = 0
    unreachable: tuple[Fact, ...] = ()
    cached: bool = False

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
        }


class Search:
    """One breadth-first search, run in slices with ``advance``."""

    def __init__(
        self,
        problem: Problem,
        bounds: Bounds = Bounds(),
        timer: Timer = time.perf_counter,
        on_done: Callable[[PlanResult], None] | None = None,
    ) -> None:
        self.problem, self.bounds, self.timer, self.on_done = problem, bounds, timer, on_done
        self.result: PlanResult | None = None
        self.expanded = self.generated = 0
        self.seconds = 0.0
        start = problem.initial
        self.parents: dict[State, tuple[State, GroundAction] | None] = {start: None}
        self.queue: deque[tuple[State, int]] = deque([(start, 0)])
        self.cut_off = False  # a state was left unexpanded at the depth bound
        self.always, self.by_fact = _index(problem.actions)
        if problem.unreachable:
            self._finish("unsolvable")
        elif problem.goal.satisfied(start):
            self._finish("found", start)

    @property
    def done(self) -> bool:
        return self.result is not None

    def advance(self, budget: float | None = None) -> PlanResult | None:
        """Search for at most ``budget`` seconds (None: until finished); the result once done."""
        if self.result is not None:
            return self.result
        began = self.timer()
        goal, max_depth = self.problem.goal, self.bounds.max_depth
        work = 0  # states taken from the queue in this slice
        while self.queue:
            if work % CHECK_EVERY == 0:
                now = self.timer()
                if self.seconds + (now - began) >= self.bounds.time_limit:
                    self.seconds += now - began
                    return self._finish("time_limit")
                if work and budget is not None and now - began >= budget:
                    self.seconds += now - began
                    return None
            work += 1
            state, depth = self.queue.popleft()
            if depth >= max_depth:
                self.cut_off = True
                continue
            self.expanded += 1
            for action in self._candidates(state):
                if not action.applicable(state):
                    continue
                child = action.apply(state)
                if child in self.parents:
                    continue
                self.generated += 1
                self.parents[child] = (state, action)
                if goal.satisfied(child):
                    self.seconds += self.timer() - began
                    return self._finish("found", child)
                if len(self.parents) >= self.bounds.max_states:
                    self.seconds += self.timer() - began
                    return self._finish("state_limit")
                self.queue.append((child, depth + 1))
        self.seconds += self.timer() - began
        return self._finish("depth_limit" if self.cut_off else "unsolvable")

    def _candidates(self, state: State) -> list[GroundAction]:
        found = list(self.always)
        for f in state:
            found.extend(self.by_fact.get(f, ()))
        return found

    def _finish(self, status: str, goal_state: State | None = None) -> PlanResult:
        steps: list[Step] = []
        node = goal_state
        while node is not None and self.parents.get(node) is not None:
            parent, action = self.parents[node]  # type: ignore[misc]
            steps.append(action.step)
            node = parent
        p = self.problem
        self.result = PlanResult(
            status,
            tuple(reversed(steps)),
            self.expanded,
            self.generated,
            self.seconds,
            self.bounds,
            p.ground_actions,
            len(p.actions),
            p.unreachable,
        )
        self.queue.clear()
        if self.on_done is not None:
            self.on_done(self.result)
        return self.result


def _index(
    actions: tuple[GroundAction, ...],
) -> tuple[list[GroundAction], dict[Fact, list[GroundAction]]]:
    """Actions by one of their positive preconditions, so a state only looks at actions that
    might apply (states are small; action lists are long). Actions needing nothing are always."""
    always: list[GroundAction] = []
    by_fact: dict[Fact, list[GroundAction]] = {}
    for action in actions:
        if action.pre:
            by_fact.setdefault(min(action.pre), []).append(action)
        else:
            always.append(action)
    return always, by_fact


class Planner:
    """Searches with fixed bounds and remembers finished answers (least recently used first out)."""

    def __init__(
        self, bounds: Bounds = Bounds(), cache_size: int = 256, timer: Timer = time.perf_counter
    ) -> None:
        self.bounds, self.timer, self.cache_size = bounds, timer, cache_size
        self._cache: OrderedDict[tuple[object, ...], PlanResult] = OrderedDict()
        self.hits = self.misses = 0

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

    def plan(self, problem: Problem) -> PlanResult:
        """Search to the end (within the bounds)."""
        result = self.search(problem).advance()
        assert result is not None
        return result

    def _remember(self, key: tuple[object, ...], result: PlanResult) -> None:
        if result.status not in ("found", "unsolvable"):
            return  # depends on the bounds or the machine's speed
        self._cache[key] = result
        while len(self._cache) > self.cache_size:
            self._cache.popitem(last=False)

    def clear(self) -> None:
        self._cache.clear()

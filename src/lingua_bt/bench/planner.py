"""``lingua bench planner``: our planner beside Fast Downward and pyperplan, as problems grow.

Synthetic problems are built from real ``Method`` declarations and a real ``KnowledgeBase``, so the
whole path is measured (grounding over typed objects, the initial state through ``kb.holds``,
simplification, search), run in slices of ``trees.resolution.SLICE_SECONDS`` as the Planner node
runs it:

* ``chain``: N locks in a row; unlocking lock i needs lock i-1 open (a static ``after`` relation
  orders them) and k distractor methods can relock any lock (relevant: they make ``locked`` true,
  which unlocking needs), so the search really has to tell moves apart. Plan length N.
* ``grid``: a W × H grid of rooms; ``drive(a, b)`` between adjacent rooms, from one corner to the
  other. Plan length W + H - 2; k distractor methods ``wander_j(a, b)`` also move between adjacent
  rooms but leave a mark behind, so each adds a full set of ground actions.

The same problems are written as PDDL (``planning.pddl``) and solved by Fast Downward (the
``fast-downward.py`` of the ``up-fast-downward`` package, a whole process timed as a user runs
it, with the optimal ``astar(lmcut())``) and by pyperplan (parse, ground and A* with h_max, in a
child process so it can be stopped, timed inside it). Every problem is run ``repeat`` times,
the planners interleaved, and medians are reported; all three must agree on the (shortest) plan
length. ``planner_report`` prints the tables and writes the CSV and the growth chart.
"""

from __future__ import annotations

import gc
import statistics
import time
from collections.abc import Callable, Iterator
from dataclasses import dataclass, field

from lingua_bt.bench import other_planners
from lingua_bt.domains.base import primitive
from lingua_bt.memory.method import Condition, Method
from lingua_bt.planning.pddl import PddlWriter
from lingua_bt.planning.search import Bounds, Planner, PlanResult
from lingua_bt.trees.resolution import SLICE_SECONDS
from lingua_bt.world.kb import KnowledgeBase, Thing, TypeHierarchy

BOUNDS = Bounds(max_depth=200, time_limit=600.0, max_states=2_000_000, max_actions=1_000_000)


@dataclass(frozen=True)
class Case:
    family: str
    size: str
    methods: list[Method]
    kb: KnowledgeBase
    goal: list[Condition]

    @property
    def k(self) -> int:
        return int(self.size.rpartition("k=")[2])


@dataclass
class Row:
    """One problem: our figures and the other planners' (None: not run, or out of time)."""

    family: str
    size: str
    methods: int
    plan_length: int
    ground_actions: int
    relevant_actions: int
    expanded: int
    ms: float
    longest_tick_ms: float  # the most one slice (one tick of the Planner node) took
    longest_tick_cpu_ms: float  # the same in this thread's CPU time (what slicing bounds)
    longest_tick_gc_ms: float = 0.0  # the most CPU time the garbage collector took in one tick
    full_collections: int = 0  # full passes of the collector that fell in planning ticks
    fd_ms: float | None = None
    fd_plan: int | None = None
    fd_expanded: int | None = None
    pyperplan_ms: float | None = None
    pyperplan_plan: int | None = None
    pyperplan_expanded: int | None = None
    times: dict[str, list[float]] = field(default_factory=dict, repr=False)
    timeouts: list[str] = field(default_factory=list)  # planners that ran out of time

    @property
    def fd_ratio(self) -> float | None:
        return None if self.fd_ms is None else self.fd_ms / self.ms

    @property
    def pyperplan_ratio(self) -> float | None:
        return None if self.pyperplan_ms is None else self.pyperplan_ms / self.ms

    @property
    def plans_agree(self) -> bool | None:
        """All planners that ran found plans of our length (None: no other planner ran)."""
        others = [p for p in (self.fd_plan, self.pyperplan_plan) if p is not None]
        return None if not others else all(p == self.plan_length for p in others)


def chain_case(n: int, k: int) -> Case:
    kb = KnowledgeBase(TypeHierarchy({"lock": "thing"}))
    for i in range(n + 1):
        kb.add(Thing(f"l{i}", "lock"))
        if i:
            kb.assert_fact("locked", f"l{i}")
            kb.assert_fact("after", f"l{i}", f"l{i - 1}")
    methods = [
        primitive(
            "unlock",
            "l: lock, p: lock",
            pre=["after(?l, ?p)", "locked(?l)", "not locked(?p)"],
            eff=["not locked(?l)"],
        )
    ]
    methods += [
        primitive(
            f"relock_{j}", "l: lock", pre=[f"ready_{j}(?l)"] if j % 2 else [], eff=["locked(?l)"]
        )
        for j in range(k)
    ]
    for j in range(1, k, 2):
        for i in range(n + 1):
            kb.assert_fact(f"ready_{j}", f"l{i}")
    return Case("chain", f"n={n} k={k}", methods, kb, [Condition.parse(f"not locked(l{n})")])


def grid_case(w: int, h: int, k: int) -> Case:
    kb = KnowledgeBase(TypeHierarchy({"room": "thing"}))
    kb.add(Thing("robot", "robot"))
    for x in range(w):
        for y in range(h):
            kb.add(Thing(f"r{x}_{y}", "room"))
    for x in range(w):
        for y in range(h):
            for dx, dy in ((1, 0), (-1, 0), (0, 1), (0, -1)):
                if 0 <= x + dx < w and 0 <= y + dy < h:
                    kb.assert_fact("adjacent", f"r{x}_{y}", f"r{x + dx}_{y + dy}")
    kb.assert_fact("at", "robot", "r0_0")
    move = ["at(robot, ?a)", "adjacent(?a, ?b)"]
    methods = [
        primitive("drive", "a: room, b: room", pre=move, eff=["at(robot, ?b)", "not at(robot, ?a)"])
    ]
    methods += [
        primitive(
            f"wander_{j}",
            "a: room, b: room",
            pre=move,
            eff=["at(robot, ?b)", "not at(robot, ?a)", f"marked_{j}(?a)"],
        )
        for j in range(k)
    ]
    return Case(
        "grid", f"{w}x{h} k={k}", methods, kb, [Condition.parse(f"at(robot, r{w - 1}_{h - 1})")]
    )


def cases(quick: bool = False) -> Iterator[Case]:
    """Chains to length 30 with 0 and 19 distractors, chains with up to 800 distractors, grids
    to 40 × 40 with 0 and 6 distractors (quick: a few small ones)."""
    if quick:
        for n in [1, 2, 4]:
            for k in [0, 4]:
                yield chain_case(n, k)
        for w, h in [(2, 1), (2, 2), (3, 3)]:
            for k in [0, 2]:
                yield grid_case(w, h, k)
        return
    for n in [1, 2, 4, 6, 8, 10, 14, 18, 22, 26, 30]:
        for k in [0, 19]:
            yield chain_case(n, k)
    for k in [50, 200, 800]:
        yield chain_case(10, k)
    for w in [2, 3, 5, 10, 15, 20, 30, 40]:
        for k in [0, 6]:
            yield grid_case(w, w, k)


class Collector:
    """Watches the cyclic garbage collector: the CPU time its passes took, and how many full
    (generation 2) passes there were, while ``active``."""

    def __init__(self) -> None:
        self.seconds, self.full, self.active = 0.0, 0, False
        self._began = 0.0

    def __call__(self, phase: str, info: dict[str, int]) -> None:
        if not self.active:
            return
        if phase == "start":
            self._began = time.thread_time()
        else:
            self.seconds += time.thread_time() - self._began
            self.full += info["generation"] == 2

    def __enter__(self) -> Collector:
        gc.callbacks.append(self)
        return self

    def __exit__(self, *exc: object) -> None:
        gc.callbacks.remove(self)


@dataclass
class Ticks:
    """The planning ticks of one run: the longest in wall and in CPU time, and the most of one
    tick's CPU time the garbage collector took, in ms; full collections in planning ticks."""

    wall: float = 0.0
    cpu: float = 0.0
    collector: float = 0.0
    full_collections: int = 0


def ours(case: Case) -> tuple[PlanResult, float, Ticks]:
    """A fresh planner (no caches), run a slice at a time as the Planner node runs it: the
    result, the total wall time in ms and its ticks. Each tick's CPU time is measured around the
    whole slice (the collector's passes in it included), not as the planner's own bookkeeping."""
    job = Planner(BOUNDS).job(case.methods, case.kb, case.goal)
    ticks, began = Ticks(), time.perf_counter()
    with Collector() as collector:
        while True:
            gc_before, full_before = collector.seconds, collector.full
            start, start_cpu = time.perf_counter(), time.thread_time()
            collector.active = True
            result = job.advance(SLICE_SECONDS)
            collector.active = False
            ticks.wall = max(ticks.wall, (time.perf_counter() - start) * 1000)
            ticks.cpu = max(ticks.cpu, (time.thread_time() - start_cpu) * 1000)
            ticks.collector = max(ticks.collector, (collector.seconds - gc_before) * 1000)
            ticks.full_collections += collector.full - full_before
            if result is not None:
                return result, (time.perf_counter() - began) * 1000, ticks


def started(case: Case) -> tuple[PlanResult, float, Ticks]:
    """``ours`` in a process set up as a robot's is once started (``lingua serve``): what was
    loaded before the repair (the modules, the world) is moved out of the collector's
    generations (``gc.freeze``), so a full collection in a planning tick walks what the planning
    made, not everything the process holds; such passes are measured, not avoided. Unfrozen
    after, so the worlds of the problems measured before are freed."""
    gc.collect()
    gc.freeze()
    try:
        return ours(case)
    finally:
        gc.unfreeze()


def to_pddl(case: Case, negation: str = "native") -> tuple[str, str]:
    """The case as a PDDL domain and problem (``complement`` for STRIPS-only planners, which
    get conditional effects split too)."""
    effects = "split" if negation == "complement" else "when"
    writer = PddlWriter(case.methods, case.kb, name="synth", negation=negation, effects=effects)
    return writer.domain(case.goal), writer.problem(case.goal)


def run(
    quick: bool = False,
    repeat: int = 3,
    compare: bool = True,
    timeout: float = 120.0,
    progress: Callable[[int, Row], None] | None = None,
) -> list[Row]:
    """Measure every case ``repeat`` times, the planners interleaved; medians in the rows. A
    planner that runs out of ``timeout`` seconds on a problem is not run on it again.
    ``progress(attempt, row)`` is called after each problem of each round, with the medians so
    far (a long run can be watched, and its partial results kept)."""
    rows: list[Row] = []
    gave_up: set[tuple[str, int]] = set()
    for attempt in range(repeat):
        # built afresh each round, one at a time: the worlds measured before are not kept alive,
        # so they neither fill memory nor lengthen the garbage collector's passes
        for index, case in enumerate(cases(quick)):
            result, ms, ticks = started(case)
            if attempt == 0:
                rows.append(
                    Row(
                        case.family,
                        case.size,
                        len(case.methods),
                        len(result.steps) if result.found else -1,
                        result.ground_actions,
                        result.relevant_actions,
                        result.expanded,
                        ms,
                        ticks.wall,
                        ticks.cpu,
                    )
                )
            row = rows[index]
            row.times.setdefault("ours", []).append(ms)
            row.times.setdefault("tick", []).append(ticks.wall)
            row.times.setdefault("tick_cpu", []).append(ticks.cpu)
            row.times.setdefault("tick_gc", []).append(ticks.collector)
            row.full_collections += ticks.full_collections
            if not compare:
                continue
            for name, solve, negation in (
                ("fd", other_planners.fast_downward, "native"),
                ("pyperplan", other_planners.pyperplan, "complement"),
            ):
                if (name, index) in gave_up:
                    continue
                try:
                    outcome = solve(*to_pddl(case, negation), timeout=timeout)
                except other_planners.TimedOut:
                    row.timeouts.append(name)
                    outcome = None
                if outcome is None:  # out of time, or not installed
                    gave_up.add((name, index))
                    row.times.pop(name, None)
                    continue
                row.times.setdefault(name, []).append(outcome.ms)
                setattr(row, f"{name}_plan", outcome.plan_length)
                setattr(row, f"{name}_expanded", outcome.expanded)
            _medians(row)
            if progress is not None:
                progress(attempt, row)
    for row in rows:
        _medians(row)
    return rows


def _medians(row: Row) -> None:
    row.ms = statistics.median(row.times["ours"])
    row.longest_tick_ms = max(row.times["tick"])
    row.longest_tick_cpu_ms = max(row.times["tick_cpu"])
    row.longest_tick_gc_ms = max(row.times["tick_gc"])
    for name in ("fd", "pyperplan"):
        measured = row.times.get(name)
        setattr(row, f"{name}_ms", statistics.median(measured) if measured else None)

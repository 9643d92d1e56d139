"""``lingua bench planner``: how plan search time grows with plan length and with the methods known.

Synthetic problems are built from real ``Method`` declarations and a real ``KnowledgeBase`` (so the
whole path is measured: instantiation over typed objects, evaluating the initial state through
``kb.holds``, simplification and search):

* ``chain``: N locks in a row; unlocking lock i needs lock i-1 open (a static ``after`` relation
  orders them) and k distractor methods can relock any lock (relevant: they make ``locked`` true,
  which unlocking needs), so the search really has to tell moves apart. Plan length N.
* ``grid``: a W × H grid of rooms; ``drive(a, b)`` between adjacent rooms, from one corner to the
  other. Plan length W + H - 2; k distractor methods ``wander_j(a, b)`` also move between adjacent
  rooms but leave a mark behind, so each adds a full set of ground actions.

For each problem it reports plan length, ground actions (before and after simplification), states
expanded and the time (median of ``repeat`` runs, cache off). If ``pyperplan`` is installed the
same problems, written as PDDL, are solved by its breadth-first search and the ratio is reported.
"""

from __future__ import annotations

import csv
import statistics
import tempfile
import time
from collections.abc import Iterator
from dataclasses import asdict, dataclass
from pathlib import Path

from lingua_bt.domains.base import primitive
from lingua_bt.memory.method import Condition, Method
from lingua_bt.planning.pddl import PddlWriter
from lingua_bt.planning.problem import Problem, instantiate, kb_holds
from lingua_bt.planning.search import Bounds, Search
from lingua_bt.world.kb import KnowledgeBase, Thing, TypeHierarchy


@dataclass(frozen=True)
class Case:
    family: str
    size: str
    methods: list[Method]
    kb: KnowledgeBase
    goal: list[Condition]


@dataclass
class Row:
    family: str
    size: str
    methods: int
    plan_length: int
    ground_actions: int
    relevant_actions: int
    expanded: int
    ms: float
    pyperplan_ms: float | None = None
    pyperplan_plan: int | None = None  # its plan length: must equal ours (both are shortest)

    @property
    def ratio(self) -> float | None:
        return None if self.pyperplan_ms is None else self.pyperplan_ms / self.ms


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
    lengths = [1, 2, 4] if quick else [1, 2, 3, 4, 6, 8, 10]
    for n in lengths:
        for k in [0, 4] if quick else [0, 4, 19]:
            yield chain_case(n, k)
    grids = (
        [(2, 1), (2, 2), (3, 3)]
        if quick
        else [(2, 1), (2, 2), (3, 2), (3, 3), (4, 4), (5, 5), (6, 6)]
    )
    for w, h in grids:
        for k in [0, 2] if quick else [0, 2, 6]:
            yield grid_case(w, h, k)


def solve(case: Case, bounds: Bounds) -> tuple[Problem, object]:
    actions = instantiate(case.methods, case.kb)
    from lingua_bt.planning.problem import Goal

    problem = Problem.build(actions, kb_holds(case.kb), Goal.of(case.goal))
    result = Search(problem, bounds).advance()
    return problem, result


def measure(case: Case, bounds: Bounds, repeat: int) -> Row:
    times, result, problem = [], None, None
    for _ in range(repeat):
        began = time.perf_counter()
        problem, result = solve(case, bounds)
        times.append((time.perf_counter() - began) * 1000)
    assert result is not None and problem is not None
    return Row(
        case.family,
        case.size,
        len(case.methods),
        len(result.steps) if result.found else -1,  # type: ignore[attr-defined]
        problem.ground_actions,
        len(problem.actions),
        result.expanded,  # type: ignore[attr-defined]
        statistics.median(times),
    )


# --- pyperplan, side by side -------------------------------------------------------------------
def to_pddl(case: Case, negation: str = "complement") -> tuple[str, str]:
    """The case as a PDDL domain and problem (pyperplan is plain STRIPS: negations compiled)."""
    writer = PddlWriter(case.methods, case.kb, name="synth", negation=negation)
    return writer.domain(case.goal), writer.problem(case.goal)


def pyperplan_ms(case: Case, repeat: int) -> tuple[float, int] | None:
    """pyperplan's median time (parse, ground, breadth-first search) and its plan length."""
    try:
        from pyperplan.grounding import ground
        from pyperplan.pddl.parser import Parser
        from pyperplan.search import breadth_first_search
    except ImportError:
        return None
    domain, problem = to_pddl(case)
    with tempfile.TemporaryDirectory() as tmp:
        dpath, ppath = Path(tmp) / "domain.pddl", Path(tmp) / "problem.pddl"
        dpath.write_text(domain)
        ppath.write_text(problem)
        times = []
        for _ in range(repeat):
            began = time.perf_counter()
            parser = Parser(str(dpath), str(ppath))
            task = ground(parser.parse_problem(parser.parse_domain()))
            plan = breadth_first_search(task)
            times.append((time.perf_counter() - began) * 1000)
    return statistics.median(times), len(plan) if plan is not None else -1


def run(out_dir: Path, quick: bool = False, repeat: int = 5, compare: bool = True) -> list[Row]:
    import logging

    logging.getLogger().setLevel(logging.WARNING)  # pyperplan logs every search at INFO
    bounds = Bounds(max_depth=12, time_limit=30.0)
    rows = []
    for case in cases(quick):
        row = measure(case, bounds, repeat)
        other = pyperplan_ms(case, max(1, repeat // 2)) if compare else None
        if other is not None:
            row.pyperplan_ms, row.pyperplan_plan = other
        rows.append(row)
    out_dir.mkdir(parents=True, exist_ok=True)
    with (out_dir / "planner.csv").open("w", newline="") as fh:
        writer = csv.DictWriter(fh, fieldnames=[*asdict(rows[0]), "ratio"])
        writer.writeheader()
        for row in rows:
            writer.writerow({**asdict(row), "ratio": row.ratio})
    return rows


def table(rows: list[Row]):  # type: ignore[no-untyped-def]
    from rich.table import Table

    t = Table(title="Planner: plan search (median ms, cache off)")
    for column in (
        "problem",
        "size",
        "methods",
        "plan",
        "ground",
        "relevant",
        "expanded",
        "ms",
        "pyperplan ms",
        "ratio",
    ):
        t.add_column(column, justify="left" if column in ("problem", "size") else "right")
    for r in rows:
        t.add_row(
            r.family,
            r.size,
            str(r.methods),
            str(r.plan_length),
            str(r.ground_actions),
            str(r.relevant_actions),
            str(r.expanded),
            f"{r.ms:.2f}",
            "-" if r.pyperplan_ms is None else f"{r.pyperplan_ms:.1f}",
            "-" if r.ratio is None else f"{r.ratio:.1f}×",
        )
    return t


def targets(rows: list[Row]):  # type: ignore[no-untyped-def]
    """The issue's targets and how time grows, from the measured rows."""
    from rich.table import Table

    t = Table(title="Planner: targets and growth")
    for column in ("measure", "lingua-bt", "target", "met"):
        t.add_column(column)

    def verdict(ok: bool) -> str:
        return "[green]yes[/]" if ok else "[red]no[/]"

    limits = [  # (measure, which problems, the slowest may take ms)
        (
            "paper scale (≤ 20 methods, plan ≤ 4), slowest",
            lambda r: r.methods <= 20 and 0 < r.plan_length <= 4,
            10.0,
        ),
        (
            "plan ≥ 8 over ≥ 200 ground actions, slowest",
            lambda r: r.plan_length >= 8 and r.ground_actions >= 200,
            1000.0,
        ),
    ]
    for measure, selected, limit in limits:
        chosen = [r for r in rows if selected(r)]
        if chosen:
            worst = max(r.ms for r in chosen)
            t.add_row(measure, f"{worst:.2f} ms", f"≤ {limit:g} ms", verdict(worst <= limit))
    for family in sorted({r.family for r in rows}):
        mine = sorted(
            (r for r in rows if r.family == family and r.plan_length > 0),
            key=lambda r: (r.methods, r.plan_length),
        )
        most = max((r.methods for r in mine), default=0)
        by_length = [r for r in mine if r.methods == most]
        if len(by_length) > 1:
            a, b = by_length[0], by_length[-1]
            t.add_row(
                f"{family}: plan length {a.plan_length} → {b.plan_length} ({most} methods)",
                f"{a.ms:.2f} → {b.ms:.2f} ms",
                "",
                "",
            )
        longest = max((r.plan_length for r in mine), default=0)
        by_methods = sorted((r for r in mine if r.plan_length == longest), key=lambda r: r.methods)
        if len(by_methods) > 1:
            a, b = by_methods[0], by_methods[-1]
            t.add_row(
                f"{family}: methods {a.methods} → {b.methods} (plan {longest})",
                f"{a.ms:.2f} → {b.ms:.2f} ms",
                "",
                "",
            )
    return t

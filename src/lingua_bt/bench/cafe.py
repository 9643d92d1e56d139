"""``lingua bench cafe``: café customers' requests to goals, scored three ways.

For every request of a gold set the goal is derived as ``lingua goal`` does (a fresh context per
request) and scored by

* **exact goal**: the derived goal and the gold goal have the same disjunctive normal form, as sets
  of sets of literals, both computed by sympy's ``to_dnf`` (independently of the robot's own
  normal form); a gold item that asks for no goal (``"goal": null``) is right when the robot asks
  a question instead (an offer, "which table?", what else it can do) about words it could parse,
  or, for thanks alone, thanks back; a parse failure asked again ("could you say it another
  way?") is never credited;
* **execution**: the request is said to a fresh café robot, which runs until idle; right when the
  gold goal holds in the world it ends in (for a no-goal item: when the robot asked and did
  nothing). A gold goal that already holds in the café as it starts (the lights are off) holds at
  the end unless the robot undid it, whatever it understood: the table says how many do. A
  conditional request ("if the AC is on, close the curtain") is said in a café where the
  conditions it tests, as the robot reads them, hold: the robot tests a condition and acts only
  when it holds (in a café where it fails it rightly does nothing), and the gold, as the spec's
  demonstrations write it, conjoins the condition (``Active_AC & Closed_Curtain``); a condition
  read wrongly makes a state the gold's condition does not name, and the item fails;
* **latency**: parsing plus deriving, per request (median, 90th percentile of wall-clock time;
  and the median processor time, which a machine shared with other work does not inflate).

The frozen held-out set (``benchmarks/cafe/heldout.jsonl``, written from the spec alone by
someone who did not work on the language) is scored and printed first, aggregates only: its
mismatches go to ``cafe_heldout_mismatches.DO-NOT-READ-WHILE-FIXING.jsonl`` and nothing of it is
printed. Then the development set (``dev.jsonl``, whose mismatches guide the fixes: its figure
measures fit) and the spec's own five demonstrations. Per-request CSVs (not of the held-out set)
and a summary CSV go to the output directory.
"""

from __future__ import annotations

import csv
import json
import statistics
import time
from collections.abc import Sequence
from dataclasses import dataclass
from pathlib import Path

from rich.console import Console
from rich.table import Table

from lingua_bt.dialogue.requests import GoalReader, GoalResult
from lingua_bt.dialogue.session import Session
from lingua_bt.domains.cafe import Cafe
from lingua_bt.domains.cafe import spec as cafe_spec
from lingua_bt.errors import LinguaError, UsageError
from lingua_bt.goals.derive import GoalContext
from lingua_bt.goals.formula import (
    Formula,
    branch_conditions,
    dnf_branches,
    evaluate,
    parse,
)
from lingua_bt.language.parser import Parser, default_parser
from lingua_bt.memory.registry import MethodRegistry
from lingua_bt.messages import welcome

HELDOUT = "heldout.jsonl"
DEV = "dev.jsonl"
HIDDEN = "cafe_heldout_mismatches.DO-NOT-READ-WHILE-FIXING.jsonl"
MAX_TICKS = 6000  # per request: the longest plans take a few hundred ticks
TEXT_KEYS = ("text", "request", "instruction", "sentence")
GOAL_KEYS = ("goal", "gold")


@dataclass(frozen=True)
class Item:
    id: str
    text: str
    goal: str | None  # None: the right answer is a question


@dataclass(frozen=True)
class Outcome:
    item: Item
    result: GoalResult
    exact: bool
    executed: bool | None  # None: not run
    cpu_ms: float = 0.0  # processor time of parsing and deriving: the figure load does not inflate

    @property
    def predicted(self) -> str:
        return str(self.result.goal) if self.result.ok else ""

    @property
    def ms(self) -> float:
        return self.result.parse_ms + self.result.goal_ms


def default_gold_dir() -> Path:
    """``benchmarks/cafe`` of the checkout this package runs from, else of the working
    directory."""
    here = Path(__file__).resolve().parents[3] / "benchmarks" / "cafe"
    return here if here.is_dir() else Path("benchmarks/cafe")


def load_items(path: Path) -> list[Item]:
    """One request per JSON line: its text and its gold goal (null: a question is right).
    Errors name the line, never its words (a held-out file must not be shown)."""
    items = []
    for number, line in enumerate(path.read_text(encoding="utf-8").splitlines(), 1):
        if not line.strip():
            continue
        try:
            row = json.loads(line)
            text = next(row[k] for k in TEXT_KEYS if k in row)
            goal = next((row[k] for k in GOAL_KEYS if k in row), None)
        except (json.JSONDecodeError, StopIteration, TypeError):
            raise UsageError(f"{path.name} line {number}: not a request with a goal.") from None
        items.append(Item(str(row.get("id", f"{path.stem}-{number}")), str(text), goal))
    return items


def spec_items(spec: cafe_spec.CafeSpec) -> list[Item]:
    return [Item(f"spec-{i}", d.instruction, d.goal) for i, d in enumerate(spec.demonstrations, 1)]


# --- scoring -----------------------------------------------------------------------------------
def dnf_literals(goal: str) -> frozenset[frozenset[str]]:
    """A goal's disjunctive normal form by sympy, as sets of literals (``~`` marks negation)."""
    from sympy import And, Not, Or, Symbol
    from sympy.logic.boolalg import BooleanFalse, BooleanTrue, to_dnf

    def sym(f: Formula):  # type: ignore[no-untyped-def]
        from lingua_bt.goals import formula as F

        match f:
            case F.Atom():
                return Symbol(str(f))
            case F.Not(child=child):
                return Not(sym(child))
            case F.And(children=children):
                return And(*(sym(c) for c in children))
            case F.Or(children=children):
                return Or(*(sym(c) for c in children))
        raise TypeError(f)

    expr = to_dnf(sym(parse(goal)), simplify=False)
    if isinstance(expr, BooleanFalse):
        return frozenset()
    if isinstance(expr, BooleanTrue):
        return frozenset({frozenset()})
    branches = expr.args if isinstance(expr, Or) else (expr,)
    out = set()
    for branch in branches:
        literals = branch.args if isinstance(branch, And) else (branch,)
        out.add(frozenset(str(lit).replace(" ", "") for lit in literals))
    return frozenset(out)


def same_goal(predicted: str, gold: str) -> bool:
    return dnf_literals(predicted) == dnf_literals(gold)


def exact(item: Item, result: GoalResult) -> bool:
    if item.goal is None:
        # asked (or, for thanks alone, answered in kind) about words it understood: a request
        # it could not even parse, asked again, is not credited
        return not result.ok and (result.asks or result.courteous) and result.frame is not None
    return result.ok and same_goal(str(result.goal), item.goal)


def execute(item: Item, spec_path: Path, parser: Parser, reader: GoalReader) -> bool:
    """Say the request to a fresh café robot (its conditions made to hold); does the world it
    leaves satisfy the gold goal?"""
    cafe = Cafe(spec_path=spec_path)
    for condition in reader.conditions(item.text):
        branches = dnf_branches(condition)
        for c in branch_conditions(branches[0]) if branches else ():
            cafe.set_atom(c.predicate, c.terms, not c.negated)
    session = Session(cafe, parser=parser)
    session.hear(item.text)
    session.run_until_idle(MAX_TICKS)
    said = session.said_since(1)
    if item.goal is None:
        answered = bool(said) and (said[-1].rstrip().endswith("?") or said[-1] == welcome())
        return answered and not session.root.children
    if not session.root.idle:
        return False
    kb = session.domain.kb
    return evaluate(parse(item.goal), lambda c: kb.holds(c.predicate, *c.terms[:2]))


def score_set(
    items: Sequence[Item], reader: GoalReader, spec_path: Path, run: bool, parser: Parser
) -> list[Outcome]:
    out = []
    for item in items:
        t0 = time.process_time()
        result = reader.read(item.text, GoalContext())
        cpu_ms = (time.process_time() - t0) * 1000.0
        ran = execute(item, spec_path, parser, reader) if run else None
        out.append(Outcome(item, result, exact(item, result), ran, cpu_ms))
    return out


# --- the command -------------------------------------------------------------------------------
@dataclass(frozen=True)
class Figures:
    name: str
    n: int
    exact: int
    executed: int | None
    asked: int  # requests answered with a question
    failed: int  # requests neither understood nor answered with a question
    unparsed: int  # of the asked: words it could not read, asked to say again
    median_ms: float
    p90_ms: float
    cpu_median_ms: float

    def row(self) -> list[str]:
        def pct(k: int | None) -> str:
            return "—" if k is None else f"{k}/{self.n} = {100 * k / max(1, self.n):.1f}%"

        return [
            self.name,
            str(self.n),
            pct(self.exact),
            pct(self.executed),
            str(self.asked),
            str(self.failed),
            str(self.unparsed),
            f"{self.median_ms:.2f} / {self.p90_ms:.2f}",
            f"{self.cpu_median_ms:.2f}",
        ]


def figures(name: str, outcomes: Sequence[Outcome]) -> Figures:
    times = sorted(o.ms for o in outcomes) or [0.0]
    run = [o.executed for o in outcomes if o.executed is not None]
    return Figures(
        name,
        len(outcomes),
        sum(o.exact for o in outcomes),
        sum(run) if run else None,
        sum(1 for o in outcomes if not o.result.ok and o.result.asks),
        sum(1 for o in outcomes if not o.result.ok and not (o.result.asks or o.result.courteous)),
        sum(1 for o in outcomes if o.result.frame is None),
        statistics.median(times),
        times[min(len(times) - 1, int(0.9 * len(times)))],
        statistics.median([o.cpu_ms for o in outcomes] or [0.0]),
    )


def run(
    console: Console,
    data: Path | None,
    gold: Path | None,
    out: Path,
    executing: bool = True,
    parser: Parser | None = None,
) -> int:
    spec = cafe_spec.load(data)
    gold = gold or default_gold_dir()
    parser = parser or default_parser()
    cafe = Cafe(spec_path=spec.path)
    reader = GoalReader(cafe, MethodRegistry(cafe.primitives()), parser)
    reader.read("bring a coffee to table 1")  # warm up: the first request loads the lexicon
    out.mkdir(parents=True, exist_ok=True)
    sets: list[tuple[str, list[Item], bool]] = []
    heldout = gold / HELDOUT
    if heldout.is_file():
        sets.append(("held-out (frozen, never read while fixing)", load_items(heldout), True))
    else:
        console.print(f"(no held-out set at {heldout}: only the development set is scored)")
    if (gold / DEV).is_file():
        sets.append(
            ("development (its mismatches guided the fixes)", load_items(gold / DEV), False)
        )
    sets.append(("the spec's five demonstrations", spec_items(spec), False))
    table = Table(title="lingua bench cafe: requests to goals")
    for column in (
        "set",
        "requests",
        "exact goal (DNF)",
        "execution",
        "asked",
        "failed",
        "not parsed",
        "ms median / p90",
        "CPU ms median",
    ):
        table.add_column(column, justify="left" if column == "set" else "right")
    summary = []
    for name, items, hidden in sets:
        outcomes = score_set(items, reader, spec.path, executing, parser)
        fig = figures(name, outcomes)
        table.add_row(*fig.row())
        summary.append(fig)
        _write(out, outcomes, hidden, name)
    console.print(table)
    console.print(
        "exact goal: same DNF as the gold goal (sympy), or a question where the gold asks for "
        "none (about words it parsed); execution: the gold goal holds when the robot is done; "
        "asked: answered with a question; failed: neither understood nor asked (nor, for thanks "
        "alone, thanked back); not parsed: asked only to say it again. Times are parse + goal "
        "derivation: ms are wall-clock, CPU ms the process's processor time (what a busy "
        "machine does not inflate)."
    )
    _summary(out / "cafe_summary.csv", summary)
    return 0


def _write(out: Path, outcomes: Sequence[Outcome], hidden: bool, name: str) -> None:
    if hidden:
        with (out / HIDDEN).open("w", encoding="utf-8") as fh:
            for o in outcomes:
                if not (o.exact and o.executed is not False):
                    fh.write(json.dumps(_row(o), ensure_ascii=False) + "\n")
        return
    stem = "cafe_dev" if name.startswith("development") else "cafe_spec"
    with (out / f"{stem}.csv").open("w", encoding="utf-8", newline="") as fh:
        writer = csv.DictWriter(
            fh, fieldnames=list(_row(outcomes[0]).keys()) if outcomes else ["id"]
        )
        writer.writeheader()
        for o in outcomes:
            writer.writerow(_row(o))


def _row(o: Outcome) -> dict[str, object]:
    error: LinguaError | None = o.result.error
    return {
        "id": o.item.id,
        "text": o.item.text,
        "gold": o.item.goal if o.item.goal is not None else "(a question)",
        "predicted": o.predicted or (error.message if error else ""),
        "exact": int(o.exact),
        "executed": "" if o.executed is None else int(o.executed),
        "ms": round(o.ms, 3),
        "cpu_ms": round(o.cpu_ms, 3),
    }


def _summary(path: Path, figs: Sequence[Figures]) -> None:
    with path.open("w", encoding="utf-8", newline="") as fh:
        writer = csv.writer(fh)
        writer.writerow(
            [
                "set",
                "requests",
                "exact",
                "executed",
                "asked",
                "failed",
                "not_parsed",
                "median_ms",
                "p90_ms",
                "cpu_median_ms",
            ]
        )
        for f in figs:
            writer.writerow(
                [
                    f.name,
                    f.n,
                    f.exact,
                    "" if f.executed is None else f.executed,
                    f.asked,
                    f.failed,
                    f.unparsed,
                    round(f.median_ms, 3),
                    round(f.p90_ms, 3),
                    round(f.cpu_median_ms, 3),
                ]
            )

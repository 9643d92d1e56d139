"""The planner benchmark's report: the per-problem table, the targets, CSV and the growth chart."""

from __future__ import annotations

import csv
from collections.abc import Callable, Sequence
from dataclasses import asdict
from pathlib import Path

from rich.console import Console
from rich.table import Table

from lingua_bt.bench.planner import Row

TICK_TARGET_MS = 20.0
OTHERS = (("fd", "Fast Downward"), ("pyperplan", "pyperplan"))


def _ms(value: float | None, timed_out: bool = False, timeout: str = "") -> str:
    if timed_out:
        return f"> {timeout}" if timeout else "timeout"
    return "-" if value is None else f"{value:.1f}" if value < 1000 else f"{value:,.0f}"


def _ratio(value: float | None) -> str:
    return "-" if value is None else f"{value:.1f}×"


def _count(value: int | None) -> str:
    return "-" if value is None else str(value)


def table(rows: Sequence[Row]) -> Table:
    t = Table(title="Planner beside Fast Downward (astar(lmcut())) and pyperplan (A*, h_max)")
    columns = (
        "problem", "size", "methods", "plan", "agree", "ground", "expanded (ours/FD/pp)",
        "ours ms", "max tick ms (CPU, GC)", "FD ms", "pyperplan ms", "FD/ours", "pp/ours",
    )  # fmt: skip
    for column in columns:
        t.add_column(column, justify="left" if column in ("problem", "size") else "right")
    for r in rows:
        agree = {None: "-", True: "yes", False: "[red]NO[/]"}[r.plans_agree]
        t.add_row(
            r.family,
            r.size,
            str(r.methods),
            str(r.plan_length),
            agree,
            str(r.ground_actions),
            f"{r.expanded}/{_count(r.fd_expanded)}/{_count(r.pyperplan_expanded)}",
            f"{r.ms:.2f}",
            f"{r.longest_tick_ms:.1f} ({r.longest_tick_cpu_ms:.1f}, {r.longest_tick_gc_ms:.1f})",
            _ms(r.fd_ms, "fd" in r.timeouts),
            _ms(r.pyperplan_ms, "pyperplan" in r.timeouts),
            _ratio(r.fd_ratio),
            _ratio(r.pyperplan_ratio),
        )
    return t


def progress(console: Console, out_dir: Path) -> Callable[[int, Row], None]:
    """A progress callback for ``planner.run``: one line per problem and round (on ``console``),
    and the CSV of the rows so far rewritten after each, so a long run that is stopped keeps
    what it measured."""
    seen: list[Row] = []

    def report(attempt: int, row: Row) -> None:
        if row not in seen:
            seen.append(row)
        others = ", ".join(
            f"{title} {_ms(getattr(row, f'{name}_ms'), name in row.timeouts)}"
            + ("" if name in row.timeouts else " ms")
            for name, title in OTHERS
        )
        console.print(
            f"round {attempt + 1}: {row.family} {row.size}: ours {row.ms:.1f} ms, {others}",
            markup=False,
            highlight=False,
        )
        save_csv(seen, out_dir)

    return report


def faster(r: Row, name: str) -> bool | None:
    """Ours faster than planner ``name`` on this problem (None: it did not run)."""
    if name in r.timeouts:
        return r.plan_length >= 0
    theirs = getattr(r, f"{name}_ms")
    return None if theirs is None else r.ms < theirs


def crossover(rows: Sequence[Row], family: str, name: str) -> str:
    """Where, growing the problems of a family, the other planner first beats ours."""
    mine = [r for r in rows if r.family == family and faster(r, name) is not None]
    lost = [r for r in mine if not faster(r, name)]
    if not mine:
        return "not measured"
    if not lost:
        return f"never: ours faster on all {len(mine)}"
    first = lost[0]
    return f"{name} faster from {first.size} ({len(lost)} of {len(mine)})"


def targets(rows: Sequence[Row]) -> Table:
    """The issue's targets and how time grows, from the measured rows."""
    t = Table(title="Planner: targets and growth")
    for column in ("measure", "lingua-bt", "target", "met"):
        t.add_column(column)

    def verdict(ok: bool) -> str:
        return "[green]yes[/]" if ok else "[red]no[/]"

    limits: list[tuple[str, Callable[[Row], bool], float]] = [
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
    for what, tick in (
        ("planner's CPU time", max(r.longest_tick_cpu_ms for r in rows)),
        ("wall time", max(r.longest_tick_ms for r in rows)),
    ):
        t.add_row(
            f"longest planning tick ({what}, all problems)",
            f"{tick:.1f} ms",
            f"≤ {TICK_TARGET_MS:g} ms",
            verdict(tick <= TICK_TARGET_MS),
        )
    t.add_row(
        "  of which the garbage collector, at most in one tick",
        f"{max(r.longest_tick_gc_ms for r in rows):.1f} ms "
        f"({sum(r.full_collections for r in rows)} full passes in planning ticks)",
        "",
        "",
    )
    checked = [r for r in rows if r.plans_agree is not None]
    if checked:
        agree = sum(1 for r in checked if r.plans_agree)
        t.add_row(
            "shortest plans: other planners' lengths equal ours",
            f"{agree} of {len(checked)}",
            "all",
            verdict(agree == len(checked)),
        )
    both = [r for r in rows if faster(r, "fd") is not None and faster(r, "pyperplan") is not None]
    if both:
        wins = [r for r in both if faster(r, "fd") and faster(r, "pyperplan")]
        t.add_row(
            "faster than Fast Downward and pyperplan (chains ≤ 30, grids ≤ 40×40)",
            f"{len(wins)} of {len(both)}",
            "all",
            verdict(len(wins) == len(both)),
        )
        missed = [f"{r.family} {r.size}" for r in both if r not in wins]
        if missed:
            t.add_row("  problems that miss it", ", ".join(missed), "", "")
    for family in sorted({r.family for r in rows}):
        for name, title in OTHERS:
            found = crossover(rows, family, name)
            if found != "not measured":
                t.add_row(f"{family}: crossover with {title}", found, "", "")
        _growth(t, [r for r in rows if r.family == family and r.plan_length > 0], family)
    return t


def _growth(t: Table, mine: list[Row], family: str) -> None:
    """How our time grows with plan length (most methods) and with methods (longest plan)."""
    mine = sorted(mine, key=lambda r: (r.methods, r.plan_length))
    most = max((r.methods for r in mine if r.plan_length > 1), default=0)
    longest = max((r.plan_length for r in mine), default=0)
    spans = [
        ([r for r in mine if r.methods == most], "plan length {a} → {b} ({n} methods)", most),
        (
            sorted((r for r in mine if r.plan_length == longest), key=lambda r: r.methods),
            "methods {a} → {b} (plan {n})",
            longest,
        ),
    ]
    for i, (chosen, words, n) in enumerate(spans):
        if len(chosen) > 1:
            a, b = chosen[0], chosen[-1]
            ends = (a.plan_length, b.plan_length) if i == 0 else (a.methods, b.methods)
            label = f"{family}: " + words.format(a=ends[0], b=ends[1], n=n)
            t.add_row(label, f"{a.ms:.2f} → {b.ms:.2f} ms", "", "")


def save(rows: Sequence[Row], out_dir: Path) -> list[Path]:
    """``planner.csv`` (one row per problem) and ``planner_growth.png`` (if matplotlib is
    installed)."""
    written = [save_csv(rows, out_dir)]
    chart = save_chart(rows, out_dir / "planner_growth.png")
    if chart is not None:
        written.append(chart)
    return written


def save_csv(rows: Sequence[Row], out_dir: Path) -> Path:
    out_dir.mkdir(parents=True, exist_ok=True)
    path = out_dir / "planner.csv"
    with path.open("w", newline="") as fh:
        fields = [k for k in asdict(rows[0]) if k != "times"]
        writer = csv.DictWriter(fh, fieldnames=[*fields, "fd_ratio", "pyperplan_ratio"])
        writer.writeheader()
        for r in rows:
            record = {k: v for k, v in asdict(r).items() if k != "times"}
            record["timeouts"] = " ".join(r.timeouts)
            writer.writerow(
                {**record, "fd_ratio": r.fd_ratio, "pyperplan_ratio": r.pyperplan_ratio}
            )
    return path


def save_chart(rows: Sequence[Row], path: Path) -> Path | None:
    """Time against plan length, per family, for the most distractors measured at every length:
    ours, Fast Downward and pyperplan (log scale)."""
    try:
        import matplotlib

        matplotlib.use("Agg")
        import matplotlib.pyplot as plt
    except ImportError:
        return None
    families = sorted({r.family for r in rows})
    fig, axes = plt.subplots(1, len(families), figsize=(5 * len(families), 3.8), dpi=120)
    axes = [axes] if len(families) == 1 else list(axes)
    styles = {"ours": ("#2f7ed8", "o"), "fd": ("#e4572e", "s"), "pyperplan": ("#76b041", "^")}
    names = {"ours": "lingua-bt", "fd": "Fast Downward", "pyperplan": "pyperplan"}
    for ax, family in zip(axes, families, strict=True):
        mine = [r for r in rows if r.family == family and r.plan_length > 0]
        counts = {r.size.rpartition("k=")[2] for r in mine}
        lengths = {r.plan_length for r in mine}
        ks = [
            k
            for k in counts
            if {r.plan_length for r in mine if r.size.endswith(f"k={k}")} == lengths
        ]
        k = max(ks, key=int) if ks else max(counts, key=int)
        series = sorted((r for r in mine if r.size.endswith(f"k={k}")), key=lambda r: r.plan_length)
        for key in ("ours", "fd", "pyperplan"):
            points = [
                (r.plan_length, r.ms if key == "ours" else getattr(r, f"{key}_ms")) for r in series
            ]
            points = [(x, y) for x, y in points if y is not None]
            if points:
                colour, marker = styles[key]
                ax.plot(*zip(*points, strict=True), marker=marker, color=colour, label=names[key])
        ax.set_yscale("log")
        ax.set_xlabel("plan length")
        ax.set_ylabel("ms (median)")
        ax.set_title(f"{family} ({k} distractor methods)")
        ax.legend(frameon=False, fontsize=8)
    fig.tight_layout()
    fig.savefig(path)
    plt.close(fig)
    return path

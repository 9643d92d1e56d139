"""The tables, CSV and chart of ``lingua bench trees`` (the measuring is in ``bench.trees``)."""

from __future__ import annotations

import csv
from pathlib import Path

from rich.console import Console
from rich.table import Table

from lingua_bt.bench import trees
from lingua_bt.bench.trees import TARGET_RATIO, TARGET_TRIGGER_US, Row

CSV_NAME = "trees.csv"
CHART_NAME = "trees.png"


def run(console: Console, out: Path, quick: bool = False, repeats: int = 3) -> int:
    """Measure, print the three tables, write the CSV and the chart; the exit code."""
    rows = trees.run(quick=quick, repeats=repeats)
    console.print(shapes_table(rows))
    console.print(triggers_table(rows))
    console.print(targets_table(rows))
    for path in (write_csv(rows, out), save_chart(rows, out)):
        if path is not None:
            console.print(f"written: {path}", markup=False)
    return 0


def _verdict(row: Row) -> str:
    if row.target == "-":
        return "-"
    return "[green]yes[/]" if row.met else "[red]no[/]"


def _table(title: str, columns: tuple[str, ...], cells: list[list[str]]) -> Table:
    """A rich table whose first column and ``target`` are left-aligned, the figures right."""
    t = Table(title=title)
    for n, column in enumerate(columns):
        t.add_column(column, justify="left" if n == 0 or column == "target" else "right")
    for row_cells in cells:
        t.add_row(*row_cells)
    return t


def shapes_table(rows: list[Row]) -> Table:
    columns = ("shape", "size", "compiled µs", "plain µs", "ratio", "target", "met")
    cells = [
        [
            r.case,
            r.size,
            f"{r.ours_us:,.1f}",
            f"{r.plain_us:,.1f}",
            f"{r.ratio:.2f}×",
            r.target,
            _verdict(r),
        ]
        for r in rows
        if r.group == "shape"
    ]
    title = "Trees: µs per tick, compiled vs the same shape in plain py_trees (median)"
    return _table(title, columns, cells)


def triggers_table(rows: list[Row]) -> Table:
    columns = (
        "triggers",
        "objects",
        "tick / T",
        "empty root µs",
        "each beyond it",
        "plain leaf µs",
        "target",
        "met",
    )
    cells = [
        [
            r.case,
            r.size,
            f"{r.ours_us:.2f}",
            f"{r.root_us:.2f}" if r.root_us is not None else "-",
            f"{r.each_us:.2f}",
            f"{r.plain_us:.2f}",
            r.target,
            _verdict(r),
        ]
        for r in rows
        if r.group == "triggers"
    ]
    return _table("Waiting triggers: µs per trigger per tick (median)", columns, cells)


def targets_table(rows: list[Row]) -> Table:
    t = Table(title="Trees: the targets of issue 16")
    for column in ("measure", "worst", "target", "met"):
        t.add_column(column)
    shapes = [r for r in rows if r.group == "shape"]
    idle = [r for r in rows if r.group == "triggers" and r.target != "-"]
    if shapes:
        worst = max(shapes, key=lambda r: r.ratio)
        t.add_row(
            "compiled vs plain py_trees, every shape",
            f"{worst.ratio:.2f}× ({worst.case}, {worst.size})",
            f"≤ {TARGET_RATIO:g}×",
            "[green]yes[/]" if all(r.met for r in shapes) else "[red]no[/]",
        )
    if idle:
        worst = max(idle, key=lambda r: r.each_us)
        t.add_row(
            "an idle waiting trigger, every size (beyond the empty root)",
            f"{worst.each_us:.2f} µs ({worst.case}, {worst.size})",
            f"≤ {TARGET_TRIGGER_US:g} µs",
            "[green]yes[/]" if all(r.met for r in idle) else "[red]no[/]",
        )
    return t


def write_csv(rows: list[Row], out: Path) -> Path:
    out.mkdir(parents=True, exist_ok=True)
    path = out / CSV_NAME
    with path.open("w", newline="", encoding="utf-8") as fh:
        w = csv.writer(fh)
        w.writerow(
            [
                "group",
                "case",
                "size",
                "ours_us",
                "plain_us",
                "ratio",
                "empty_root_us",
                "each_us",
                "target",
                "met",
                "ours_samples",
            ]
        )
        for r in rows:
            samples = " ".join(f"{v:.3f}" for v in r.samples.get("ours", []))
            w.writerow(
                [
                    r.group,
                    r.case,
                    r.size,
                    f"{r.ours_us:.3f}",
                    f"{r.plain_us:.3f}",
                    f"{r.ratio:.3f}",
                    "" if r.root_us is None else f"{r.root_us:.3f}",
                    f"{r.each_us:.3f}" if r.group == "triggers" else "",
                    r.target,
                    "yes" if r.met else "no",
                    samples,
                ]
            )
    return path


def save_chart(rows: list[Row], out: Path) -> Path | None:
    """Two panels: the ratio per shape against the 2× line, and the idle cost per trigger."""
    try:
        import matplotlib

        matplotlib.use("Agg")
        import matplotlib.pyplot as plt
    except ImportError:
        return None
    shapes = [r for r in rows if r.group == "shape"]
    idle = [r for r in rows if r.group == "triggers" and r.target != "-"]
    fig, (left, right) = plt.subplots(1, 2, figsize=(11, 4.2), dpi=110)
    names = [f"{r.case} ({r.size})" for r in shapes]
    left.barh(range(len(shapes)), [r.ratio for r in shapes], color="#2f7ed8")
    left.axvline(TARGET_RATIO, color="#c0392b", linestyle="--", label=f"target {TARGET_RATIO:g}×")
    left.set_yticks(range(len(shapes)), names, fontsize=7)
    left.invert_yaxis()
    left.set_xlabel("compiled / plain py_trees, per tick")
    left.legend(frameon=False, fontsize=8)
    by_count: dict[str, list[Row]] = {}
    for r in idle:
        by_count.setdefault(r.case, []).append(r)
    for case, group in by_count.items():
        xs = [int(r.size.split()[0]) for r in group]
        right.plot(xs, [r.each_us for r in group], marker="o", label=case)
    right.axhline(TARGET_TRIGGER_US, color="#c0392b", linestyle="--", label="target 2 µs")
    right.set_xlabel("objects in the world")
    right.set_ylabel("µs per idle trigger per tick, beyond the root")
    right.set_ylim(bottom=0)
    right.legend(frameon=False, fontsize=8)
    fig.suptitle("lingua bench trees (medians of interleaved repeats)", fontsize=10)
    fig.tight_layout()
    path = out / CHART_NAME
    fig.savefig(path)
    plt.close(fig)
    return path

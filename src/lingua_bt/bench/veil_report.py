"""The VEIL-500 benchmark's outputs: the printed tables, the CSV files and the bar chart.

Everything here reads the summary that ``bench.veil`` measured; nothing measures.
"""

from __future__ import annotations

import csv
import json
from pathlib import Path
from typing import TYPE_CHECKING

from rich.console import Console
from rich.table import Table

from lingua_bt.bench.veil_gold import FRESH, GOLD_SETS, OLDER, TUNING, Score

if TYPE_CHECKING:
    from lingua_bt.bench.veil import Result

OUTCOMES = ("tree", "parse only", "failed")
TARGETS = {
    "fresh": 90.0,
    "tuning": 95.0,
    "not_command": 80.0,
    "tree_valid": 98.5,
    "median_ms": 3.0,
    "p99_ms": 25.0,
    "max_ms": 100.0,
    "cold_s": 0.35,  # issue 16: a fresh `lingua parse` (`lingua bench coldstart` has the rows)
}


def percentile(values: list[float], q: float) -> float:
    """The q-th percentile by nearest rank (q = 100 is the maximum)."""
    if not values:
        return float("nan")
    ordered = sorted(values)
    index = min(len(ordered) - 1, max(0, round(q / 100 * (len(ordered) - 1))))
    return ordered[index]


def _pct(part: int, whole: int) -> str:
    return f"{part} ({100.0 * part / whole:.1f}%)" if whole else "0"


def _ratio(part: int, whole: int) -> str:
    return f"{part}/{whole} = {100.0 * part / whole:.1f}%" if whole else "none"


def gold_table(scores: dict[str, Score]) -> Table:
    """Exact match per gold set, the set that generalises first, with where the errors are."""
    table = Table(
        title="Exact match with hand-annotated gold: every item counts; 'not a command' is "
        "right only if no tree is made or it is read as a statement"
    )
    for column in ("gold set", "exact match", "commands", "not a command"):
        table.add_column(column, justify="left" if column == "gold set" else "right")
    table.add_column("tree generated: right / wrong", justify="right")
    table.add_column("no tree: right / wrong", justify="right")
    for gold_set in GOLD_SETS:
        sc = scores[gold_set.key]
        table.add_row(
            gold_set.label,
            _ratio(sc.right, sc.items),
            _ratio(sc.commands_right, sc.commands),
            _ratio(sc.not_commands_right, sc.not_commands),
            f"{sc.tree_right} / {sc.tree_wrong}",
            f"{sc.no_tree_right} / {sc.no_tree_wrong}",
        )
    return table


def print_tables(console: Console, s: dict) -> None:  # type: ignore[type-arg]
    scores: dict[str, Score] = s["scores"]
    console.print(gold_table(scores))

    n, nv = s["n"], s["n_valid"]
    table = Table(
        title=f"VEIL-500 outcomes ({nv} valid / {n} sentences); 'tree' counts every tree made, "
        "right or wrong: it is not a correctness measure"
    )
    for column in (
        "outcome",
        "lingua-bt, valid",
        "original, valid",
        "lingua-bt, all",
        "original, all",
    ):
        table.add_column(column, justify="right")
    for o in OUTCOMES:
        table.add_row(
            "tree (right or wrong)" if o == "tree" else o,
            _pct(s["ours_valid"][o], nv),
            _pct(s["orig_valid"][o], nv),
            _pct(s["ours_all"][o], n),
            _pct(s["orig_all"][o], n),
        )
    table.add_row("parse rate", "", "", _pct(s["ours_parsed"], n), _pct(s["orig_parsed"], n))
    console.print(table)

    ours, theirs = s["ours_ms"], s["theirs_ms"]
    speed = Table(title="Parse time per sentence (ms; OpenCCG: warm JVM, same sentences)")
    for column in ("", "median", "p90", "p99", "max", "cold start"):
        speed.add_column(column, justify="right")
    speed.add_row(
        "lingua-bt",
        *(f"{percentile(ours, q):.2f}" for q in (50, 90, 99, 100)),
        f"{s['cold_s']:.2f} s",
    )
    speed.add_row(
        "lingua-bt, parse + compile",
        *(f"{percentile(s['total_ms'], q):.2f}" for q in (50, 90, 99, 100)),
        "",
    )
    speed.add_row("OpenCCG", *(f"{percentile(theirs, q):.2f}" for q in (50, 90, 99, 100)), "6.7 s")
    console.print(speed)

    fresh, tuning = scores[FRESH.key], scores[TUNING.key]
    not_right = sum(sc.not_commands_right for sc in scores.values())
    not_all = sum(sc.not_commands for sc in scores.values())
    not_pct = 100.0 * not_right / not_all if not_all else float("nan")
    tv = 100.0 * s["ours_valid"]["tree"] / nv if nv else 0.0
    checks = [
        (
            "fresh held-out exact match",
            _ratio(fresh.right, fresh.items),
            f"≥ {TARGETS['fresh']}%",
            fresh.pct >= TARGETS["fresh"],
        ),
        (
            "tuning gold exact match",
            _ratio(tuning.right, tuning.items),
            f"≥ {TARGETS['tuning']}%",
            tuning.pct >= TARGETS["tuning"],
        ),
        (
            "'not a command' handled right (all gold sets)",
            _ratio(not_right, not_all),
            f"≥ {TARGETS['not_command']}%",
            not_pct >= TARGETS["not_command"],
        ),
        (
            "tree generated, valid (not a correctness measure)",
            f"{tv:.1f}%",
            f"≥ {TARGETS['tree_valid']}%",
            tv >= TARGETS["tree_valid"],
        ),
        ("original's trees kept", f"{len(s['lost'])} lost", "0 lost", not s["lost"]),
        (
            "median",
            f"{percentile(ours, 50):.2f} ms",
            f"≤ {TARGETS['median_ms']} ms",
            percentile(ours, 50) <= TARGETS["median_ms"],
        ),
        (
            "p99",
            f"{percentile(ours, 99):.2f} ms",
            f"≤ {TARGETS['p99_ms']} ms",
            percentile(ours, 99) <= TARGETS["p99_ms"],
        ),
        (
            "max",
            f"{percentile(ours, 100):.2f} ms",
            f"≤ {TARGETS['max_ms']} ms",
            percentile(ours, 100) <= TARGETS["max_ms"],
        ),
        (
            "cold start",
            f"{s['cold_s']:.2f} s",
            f"≤ {TARGETS['cold_s']} s",
            s["cold_s"] <= TARGETS["cold_s"],
        ),
    ]
    targets = Table(title="Targets")
    for column in ("measure", "lingua-bt", "target", "met"):
        targets.add_column(column)
    for name, value, target, met in checks:
        targets.add_row(name, value, target, "[green]yes[/]" if met else "[red]no[/]")
    older = scores[OLDER.key]
    targets.add_row(
        "older held-out exact match (partly tuned)",
        _ratio(older.right, older.items),
        "reported",
        "",
    )
    console.print(targets)


def write_sentences(path: Path, results: list[Result], sets: dict[tuple[int, int], str]) -> None:
    """One row per sentence; ``gold_set`` names the gold set a row is in (``heldout_fresh``: do
    not read those rows while fixing the parser)."""
    with path.open("w", newline="", encoding="utf-8") as fh:
        w = csv.writer(fh)
        w.writerow(
            [
                "sample_id",
                "sentence_id",
                "gold_set",
                "valid",
                "sentence",
                "outcome",
                "original",
                "parse_ms",
                "total_ms",
                "openccg_ms",
                "tree",
                "error",
                "frame",
            ]
        )
        for r in results:
            s = r.sentence
            w.writerow(
                [
                    s.sample_id,
                    s.sentence_id,
                    sets.get((s.sample_id, s.sentence_id), ""),
                    int(s.valid),
                    s.text,
                    r.outcome,
                    s.original,
                    f"{r.ms:.3f}",
                    f"{r.total_ms:.3f}",
                    "" if s.openccg_ms is None else s.openccg_ms,
                    r.tree or "",
                    r.error,
                    json.dumps(r.frame) if r.frame else "",
                ]
            )


def write_summary(path: Path, s: dict) -> None:  # type: ignore[type-arg]
    with path.open("w", newline="", encoding="utf-8") as fh:
        w = csv.writer(fh)
        w.writerow(["measure", "lingua_bt", "original"])
        for scope in ("valid", "all"):
            for o in OUTCOMES:
                w.writerow([f"{o} ({scope})", s[f"ours_{scope}"][o], s[f"orig_{scope}"][o]])
        for q in (50, 90, 99, 100):
            w.writerow(
                [
                    f"ms p{q}",
                    f"{percentile(s['ours_ms'], q):.3f}",
                    f"{percentile(s['theirs_ms'], q):.3f}",
                ]
            )
        w.writerow(["cold start s", f"{s['cold_s']:.3f}", "6.7"])
        for gold_set in GOLD_SETS:
            sc: Score = s["scores"][gold_set.key]
            for measure, value in (
                ("exact match %", f"{sc.pct:.2f}"),
                ("right", sc.right),
                ("items", sc.items),
                ("commands right", sc.commands_right),
                ("commands", sc.commands),
                ("not a command right", sc.not_commands_right),
                ("not a command", sc.not_commands),
                ("tree right", sc.tree_right),
                ("tree wrong", sc.tree_wrong),
                ("no tree right", sc.no_tree_right),
                ("no tree wrong", sc.no_tree_wrong),
            ):
                w.writerow([f"{gold_set.key} {measure}", value, ""])


def save_chart(path: Path, s: dict) -> Path | None:  # type: ignore[type-arg]
    try:
        import matplotlib

        matplotlib.use("Agg")
        import matplotlib.pyplot as plt
    except ImportError:
        return None
    fig, ax = plt.subplots(figsize=(6, 3.6), dpi=120)
    width, xs = 0.38, range(len(OUTCOMES))
    ours = [s["ours_valid"][o] for o in OUTCOMES]
    orig = [s["orig_valid"][o] for o in OUTCOMES]
    ax.bar([x - width / 2 for x in xs], orig, width, label="Lingua (2021)", color="#9aa5b1")
    ax.bar([x + width / 2 for x in xs], ours, width, label="lingua-bt", color="#2f7ed8")
    for x, v in zip(xs, orig, strict=False):
        ax.text(x - width / 2, v, str(v), ha="center", va="bottom", fontsize=8)
    for x, v in zip(xs, ours, strict=False):
        ax.text(x + width / 2, v, str(v), ha="center", va="bottom", fontsize=8)
    ax.set_xticks(list(xs), [o.capitalize() for o in OUTCOMES])
    ax.set_ylabel("instructions")
    ax.set_title(f"VEIL-500: {s['n_valid']} valid instructions")
    ax.legend(frameon=False)
    fig.tight_layout()
    fig.savefig(path)
    plt.close(fig)
    return path

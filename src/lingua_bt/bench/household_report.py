"""The household benchmark's outputs: tables on screen, CSV/JSONL files, a bar chart.

Reads what ``bench.household`` measured; measures nothing. The targets are issue 13's.
"""

from __future__ import annotations

import csv
import json
from collections import Counter
from collections.abc import Sequence
from dataclasses import asdict
from pathlib import Path
from typing import TYPE_CHECKING, Any

from rich.console import Console
from rich.table import Table

from lingua_bt.bench.veil_report import percentile

if TYPE_CHECKING:
    from lingua_bt.bench.household import InteractionResult, ReplayResult, SentenceResult
    from lingua_bt.bench.household_planning import Comparison

TARGETS = {
    "executed_valid": 80.0,
    "reached": 50.0,
    "replay_ok": 90.0,
    "wall_s": 120.0,
    "plan_p99_ms": 200.0,
}


NEARNESS_WORDS = {
    "reach": "the robot's nearness (within reach of where it stands)",
    "visited": "the corpus simulator's nearness (near every place it moved to)",
}


def _pct(part: int, whole: int) -> str:
    return f"{part} ({100.0 * part / whole:.1f}%)" if whole else "0"


def sentences_of(results: list[InteractionResult]) -> list[SentenceResult]:
    return [s for r in results for s in r.sentences]


def summary(
    results: list[InteractionResult], replays: list[ReplayResult], wall: float, jobs: int
) -> dict[str, Any]:
    sentences = sentences_of(results)
    valid = [s for s in sentences if s.valid]
    reasons = Counter(s.reason for s in valid if s.outcome == "failed")
    examples: dict[str, str] = {}
    for s in valid:
        if s.outcome == "failed" and s.reason not in examples:
            examples[s.reason] = f"{s.sentence!r} → {s.detail[:110]}"
    made = [r for r in results if r.reached and not r.reached_at_start]
    by_objective: dict[int, dict[str, Any]] = {}
    for r in results:
        o = by_objective.setdefault(
            r.objective, {"name": r.objective_name, "n": 0, "reached": 0, "at_start": 0}
        )
        o["n"] += 1
        o["reached"] += int(r.reached and not r.reached_at_start)
        o["at_start"] += int(r.reached_at_start)
    plan = [s.plan_ms for s in sentences if s.plan_ms > 0]
    ms = [s.ms for s in sentences]
    verbs: Counter[str] = Counter()
    verbs_known: Counter[str] = Counter()
    labels = labels_known = 0
    for sentence in sentences:
        for label, known in zip(sentence.tasks, sentence.known, strict=True):
            verb = label.split("_")[0]
            verbs[verb] += 1
            labels += 1
            labels_known += int(known)
    library = {
        label.split("_")[0]
        for s in sentences
        for label, k in zip(s.tasks, s.known, strict=True)
        if k
    }
    verbs_known.update({v: n for v, n in verbs.items() if v in library})
    replay_modes = {
        mode: _replays([r for r in replays if r.nearness == mode])
        for mode in dict.fromkeys(r.nearness for r in replays)
    }
    first = next(iter(replay_modes.values()), {"pairs": 0, "ok": 0})
    return {
        "sentences": len(sentences),
        "valid": len(valid),
        "executed_valid": sum(s.outcome == "executed" for s in valid),
        "not_command_valid": sum(s.outcome == "not a command" for s in valid),
        "failed_valid": sum(s.outcome == "failed" for s in valid),
        "executed_all": sum(s.outcome == "executed" for s in sentences),
        "chose_any": sum(bool(s.chose) for s in valid),
        "elsewhere": sum(s.elsewhere and s.outcome == "executed" for s in valid),
        "unchecked": sum(s.unchecked and s.outcome == "executed" for s in valid),
        "reasons": reasons.most_common(),
        "examples": examples,
        "interactions": len(results),
        "reached": len(made),
        "reached_at_start": sum(r.reached_at_start for r in results),
        "reached_any": sum(r.reached for r in results),
        "by_objective": dict(sorted(by_objective.items())),
        "ms_median": percentile(ms, 50),
        "ms_p90": percentile(ms, 90),
        "ms_p99": percentile(ms, 99),
        "plan_sentences": len(plan),
        "plan_median": percentile(plan, 50),
        "plan_p99": percentile(plan, 99),
        "plan_max": percentile(plan, 100),
        "replay_pairs": first["pairs"],
        "replay_sequences": len({r.sequence for r in replays}),
        "replay_ok": first["ok"],
        "replay": replay_modes,
        "verb_tokens": sum(verbs.values()),
        "verb_tokens_covered": sum(verbs_known.values()),
        "label_tokens": labels,
        "label_tokens_covered": labels_known,
        "verbs_missing": [v for v, _ in verbs.most_common() if v not in library][:12],
        "wall_s": wall,
        "jobs": jobs,
    }


def _replays(runs: list[ReplayResult]) -> dict[str, Any]:
    """The figures of the replays made with one nearness."""
    return {
        "pairs": len(runs),
        "ok": sum(r.ok for r in runs),
        "already": sum(r.already for r in runs),
        "failures": Counter(r.why.split(";")[0][:60] for r in runs if not r.ok).most_common(6),
        "goals": dict(sorted(Counter(g for r in runs for g in r.goals).items())),
    }


def show(
    console: Console,
    results: list[InteractionResult],
    replays: list[ReplayResult],
    wall: float,
    jobs: int,
    planners: Sequence[Comparison] = (),
) -> None:
    s = summary(results, replays, wall, jobs)
    nv = s["valid"]
    t = Table(title=f"Household: VEIL-500 sentences carried out ({nv} valid / {s['sentences']})")
    t.add_column("outcome")
    t.add_column("valid sentences", justify="right")
    t.add_row("executed (tree ticked to SUCCESS)", _pct(s["executed_valid"], nv))
    t.add_row("failed", _pct(s["failed_valid"], nv))
    t.add_row("not a command", _pct(s["not_command_valid"], nv))
    t.add_row("'which one?' answered 'any of them'", str(s["chose_any"]))
    t.add_row(
        "executed with a thing not where the sentence said ('There is no ...; I'll use ...')",
        str(s["elsewhere"]),
    )
    t.add_row(
        "executed with a word the home cannot check ('I can't tell which ... is the ...')",
        str(s["unchecked"]),
    )
    t.add_row(
        "verb tokens whose verb has a method / tasks (verb + particles) with a method",
        f"{_pct(s['verb_tokens_covered'], s['verb_tokens'])} / "
        f"{_pct(s['label_tokens_covered'], s['label_tokens'])}",
    )
    t.add_row("most frequent verbs with no method", ", ".join(s["verbs_missing"]))
    console.print(t)
    r = Table(title="Why valid sentences failed, most frequent first")
    for column in ("reason", "sentences", "example"):
        r.add_column(column, justify="left" if column != "sentences" else "right")
    for reason, n in s["reasons"]:
        r.add_row(reason, _pct(n, nv), s["examples"].get(reason, ""))
    console.print(r)
    o = Table(title=f"Objectives reached ({s['interactions']} interactions)")
    for column in ("objective", "interactions", "reached by the robot", "already true at start"):
        o.add_column(column, justify="right" if column != "objective" else "left")
    for number, row in s["by_objective"].items():
        o.add_row(
            f"{number} {row['name']}",
            str(row["n"]),
            _pct(row["reached"], row["n"]),
            str(row["at_start"]),
        )
    o.add_row(
        "all",
        str(s["interactions"]),
        _pct(s["reached"], s["interactions"]),
        str(s["reached_at_start"]),
    )
    console.print(o)
    p = Table(
        title="Human demonstrations replayed (controller sequences × homes with their objects)"
    )
    p.add_column("measure")
    p.add_column("value", justify="right")
    p.add_row("(sequence, home) pairs", f"{s['replay_pairs']} ({s['replay_sequences']} sequences)")
    for mode, row in s["replay"].items():
        p.add_row(
            f"ran with no failed precondition, {NEARNESS_WORDS.get(mode, mode)}",
            _pct(row["ok"], row["pairs"]),
        )
        p.add_row("  steps refused that changed nothing (done already)", str(row["already"]))
        for why, n in row["failures"]:
            p.add_row(f"  failed: {why}", str(n))
        for number, n in row["goals"].items():
            p.add_row(f"  reached objective {number}", str(n))
    console.print(p)
    k = Table(title=f"Time ({jobs} process{'es' if jobs > 1 else ''})")
    k.add_column("measure")
    k.add_column("value", justify="right")
    k.add_column("target", justify="right")
    k.add_row(
        "whole benchmark (interactions, replays, planners compared)",
        f"{wall:.1f} s",
        f"≤ {TARGETS['wall_s']:.0f} s with --jobs 2",
    )
    k.add_row(
        "per sentence median / p90 / p99",
        f"{s['ms_median']:.0f} / {s['ms_p90']:.0f} / {s['ms_p99']:.0f} ms",
        "",
    )
    k.add_row(
        f"planning, {s['plan_sentences']} sentences that planned: median / p99 / max",
        f"{s['plan_median']:.0f} / {s['plan_p99']:.0f} / {s['plan_max']:.0f} ms",
        f"p99 ≤ {TARGETS['plan_p99_ms']:.0f} ms",
    )
    console.print(k)
    if planners:
        c = Table(title="Planners on objective-scale goals (from the home's initial state)")
        for column in ("home", "goal", "methods", "relevant actions", "built-in", "Fast Downward"):
            c.add_column(
                column, justify="left" if column in ("home", "goal", "methods") else "right"
            )
        for row in planners:
            fd = (
                row.fd_status
                if row.fd_status != "found"
                else f"{row.fd_steps} steps, {row.fd_ms:.0f} ms"
            )
            mine = (
                f"{row.builtin_steps} steps, {row.builtin_ms:.0f} ms"
                if row.builtin_status == "found"
                else f"{row.builtin_status}, {row.builtin_ms:.0f} ms"
            )
            c.add_row(row.environment, row.goal, row.methods, str(row.relevant), mine, fd)
        console.print(c)


def write(
    out: Path,
    results: list[InteractionResult],
    replays: list[ReplayResult],
    wall: float,
    jobs: int,
    planners: Sequence[Comparison] = (),
) -> None:
    with (out / "household_sentences.csv").open("w", newline="", encoding="utf-8") as fh:
        w = csv.writer(fh)
        w.writerow(
            [
                "sample_id",
                "sentence_id",
                "sentence",
                "valid",
                "outcome",
                "reason",
                "ms",
                "plan_ms",
                "ticks",
                "chose",
                "elsewhere",
                "unchecked",
                "detail",
            ]
        )
        for s in sentences_of(results):
            w.writerow(
                [
                    s.sample_id,
                    s.sentence_id,
                    s.sentence,
                    int(s.valid),
                    s.outcome,
                    s.reason,
                    f"{s.ms:.1f}",
                    f"{s.plan_ms:.1f}",
                    s.ticks,
                    s.chose,
                    int(s.elsewhere),
                    int(s.unchecked),
                    s.detail,
                ]
            )
    with (out / "household_interactions.jsonl").open("w", encoding="utf-8") as fh:
        for r in results:
            row = {k: v for k, v in asdict(r).items() if k != "sentences"}
            fh.write(json.dumps(row, ensure_ascii=False) + "\n")
    with (out / "household_replay.csv").open("w", newline="", encoding="utf-8") as fh:
        w = csv.writer(fh)
        w.writerow(
            [
                "sequence",
                "environment",
                "steps",
                "ok",
                "failed_step",
                "failed_instruction",
                "why",
                "objectives_reached",
                "nearness",
                "already",
            ]
        )
        for p in replays:
            w.writerow(
                [
                    p.sequence,
                    p.environment,
                    p.steps,
                    int(p.ok),
                    "" if p.failed_step is None else p.failed_step,
                    p.failed_instruction,
                    p.why,
                    " ".join(map(str, p.goals)),
                    p.nearness,
                    p.already,
                ]
            )
    totals = summary(results, replays, wall, jobs)
    with (out / "household_summary.csv").open("w", newline="", encoding="utf-8") as fh:
        w = csv.writer(fh)
        w.writerow(["measure", "value"])
        for key, value in totals.items():
            if not isinstance(value, (dict, list)):
                w.writerow([key, value])
        for reason, n in totals["reasons"]:
            w.writerow([f"reason: {reason}", n])
    save_chart(out / "household_outcomes.png", totals)
    with (out / "household_planners.csv").open("w", newline="", encoding="utf-8") as fh:
        w = csv.writer(fh)
        w.writerow(
            [
                "environment",
                "goal",
                "methods",
                "relevant",
                "builtin_status",
                "builtin_steps",
                "builtin_ms",
                "fd_status",
                "fd_steps",
                "fd_ms",
            ]
        )
        for cmp in planners:
            w.writerow(
                [
                    cmp.environment,
                    cmp.goal,
                    cmp.methods,
                    cmp.relevant,
                    cmp.builtin_status,
                    cmp.builtin_steps,
                    f"{cmp.builtin_ms:.1f}",
                    cmp.fd_status,
                    cmp.fd_steps,
                    f"{cmp.fd_ms:.1f}",
                ]
            )


def save_chart(path: Path, s: dict[str, Any]) -> Path | None:
    try:
        import matplotlib

        matplotlib.use("Agg")
        import matplotlib.pyplot as plt
    except ImportError:
        return None
    fig, (left, right) = plt.subplots(1, 2, figsize=(12, 4.5))
    labels = ["executed", *[r for r, _ in s["reasons"]], "not a command"]
    values = [s["executed_valid"], *[n for _, n in s["reasons"]], s["not_command_valid"]]
    colours = ["#2f6fe4"] + ["#c0504d"] * (len(labels) - 2) + ["#999999"]
    left.barh(labels[::-1], values[::-1], color=colours[::-1])
    left.set_title(f"{s['valid']} valid sentences")
    names = [f"{n} {row['name']}" for n, row in s["by_objective"].items()]
    rates = [
        100.0 * row["reached"] / row["n"] if row["n"] else 0.0 for row in s["by_objective"].values()
    ]
    right.barh(names[::-1], rates[::-1], color="#4a9c5d")
    right.set_xlim(0, 100)
    right.set_title("objective reached by the robot (% of interactions)")
    fig.tight_layout()
    fig.savefig(path)
    plt.close(fig)
    return path

"""``lingua bench veil``: the language stage on the VEIL-500 corpus, side by side with the original.

Every sentence is parsed with an empty dialogue context (as ``lingua parse --jsonl`` does) and
classified like the paper's figure: *tree generated* (a frame that compiles to a tree), *parse only*
(a frame but no tree) or *failed*. The original system's outcome per sentence comes from
``sentences.csv`` and OpenCCG's parse time from ``baselines/openccg_veil.csv``. Correctness is the
exact match of the tree notation against the hand-annotated gold set shipped in ``bench/data``,
and, as an honest measure of generalisation, against a second hand-annotated set that was never
used to tune the parser (reported, when present, beside the first).

Writes ``veil_sentences.csv`` (one row per sentence), ``veil_summary.csv`` and ``veil_outcomes.png``
into the output directory, and prints the tables.
"""

from __future__ import annotations

import csv
import json
import random
import subprocess
import sys
import time
from dataclasses import dataclass
from importlib import resources
from pathlib import Path

from rich.console import Console
from rich.progress import Progress
from rich.table import Table

from lingua_bt.errors import UsageError
from lingua_bt.language.parser import parse
from lingua_bt.pipeline import tree_notation

OUTCOMES = ("tree", "parse only", "failed")
TARGETS = {
    "tree_valid": 97.0,
    "gold": 90.0,
    "median_ms": 3.0,
    "p99_ms": 25.0,
    "max_ms": 100.0,
    "cold_s": 1.0,
}


@dataclass(frozen=True)
class Sentence:
    sample_id: int
    sentence_id: int
    text: str
    valid: bool
    original: str  # outcome of the original Lingua system
    openccg_ms: float | None


@dataclass(frozen=True)
class Result:
    sentence: Sentence
    outcome: str
    ms: float  # parsing alone (what OpenCCG's column measures)
    total_ms: float  # parsing and compiling the tree
    tree: str | None
    frame: dict | None  # type: ignore[type-arg]
    error: str


def default_data_dir() -> Path:
    """``../shared/data/veil500`` from the working directory, else beside the repository."""
    here = Path("../shared/data/veil500")
    if here.is_dir():
        return here
    return Path(__file__).resolve().parents[4] / "shared" / "data" / "veil500"


def load_corpus(data: Path) -> list[Sentence]:
    sentences_csv = data / "sentences.csv"
    if not sentences_csv.is_file():
        raise UsageError(f"No VEIL-500 corpus at {data} (expected sentences.csv); use --data DIR.")
    baseline = {}
    baseline_csv = data.parent.parent / "baselines" / "openccg_veil.csv"
    if baseline_csv.is_file():
        with baseline_csv.open(encoding="utf-8") as fh:
            for row in csv.DictReader(fh):
                key = (int(row["sample_id"]), int(row["sentence_id"]))
                baseline[key] = float(row["parse_ms"])
    out = []
    with sentences_csv.open(encoding="utf-8") as fh:
        for row in csv.DictReader(fh):
            key = (int(row["Sample ID"]), int(row["Sentence ID"]))
            original = (
                "tree" if row["Tree"] == "1" else "parse only" if row["Parsed"] == "1" else "failed"
            )
            out.append(
                Sentence(*key, row["Sentence"], row["Valid"] != "0", original, baseline.get(key))
            )
    return out


GOLD = "veil_gold.jsonl"  # annotated by hand; its mismatches guided the parser's construct fixes
HELD_OUT = "veil_gold_heldout.jsonl"  # annotated by hand and never used for tuning


def load_gold(name: str = GOLD) -> list[dict]:  # type: ignore[type-arg]
    """A gold set shipped in ``bench/data`` (empty if it is not there)."""
    path = resources.files("lingua_bt.bench") / "data" / name
    if not path.is_file():
        return []
    return [json.loads(line) for line in path.read_text(encoding="utf-8").splitlines() if line]


def run_one(sentence: Sentence) -> Result:
    start = time.perf_counter()
    result = parse(sentence.text)
    tree = tree_notation(result)
    total = (time.perf_counter() - start) * 1000
    outcome = "tree" if tree else "parse only" if result.frame is not None else "failed"
    return Result(
        sentence,
        outcome,
        result.parse_ms,
        total,
        tree,
        result.frame.to_dict() if result.frame is not None else None,
        result.error.message if result.error is not None else "",
    )


def cold_start_seconds() -> float:
    """Wall time of a fresh ``lingua parse`` process (import, load, first parse)."""
    start = time.perf_counter()
    subprocess.run(
        [sys.executable, "-m", "lingua_bt.interfaces.cli", "parse", "pick up the block"],
        check=False,
        capture_output=True,
    )
    return time.perf_counter() - start


def percentile(values: list[float], q: float) -> float:
    if not values:
        return float("nan")
    ordered = sorted(values)
    index = min(len(ordered) - 1, max(0, round(q / 100 * (len(ordered) - 1))))
    return ordered[index]


def run(console: Console, data: Path | None, out: Path, limit: int | None, seed: int) -> int:
    corpus = load_corpus(data or default_data_dir())
    if limit:
        corpus = random.Random(seed).sample(corpus, min(limit, len(corpus)))
    parse("warm up the parser")  # cold start is measured separately, in a fresh process
    results: list[Result] = []
    with Progress(console=console, transient=True) as progress:
        job = progress.add_task("VEIL-500", total=len(corpus))
        for sentence in corpus:
            results.append(run_one(sentence))
            progress.advance(job)
    gold = gold_accuracy(load_gold())
    held_out = gold_accuracy(load_gold(HELD_OUT))
    cold = cold_start_seconds()
    out.mkdir(parents=True, exist_ok=True)
    write_sentences(out / "veil_sentences.csv", results)
    summary = summarise(results, gold, cold)
    summary["held_out"] = held_out
    write_summary(out / "veil_summary.csv", summary)
    for name, scored in (
        ("veil_gold_mismatches.jsonl", gold),
        ("veil_heldout_mismatches.jsonl", held_out),
    ):
        with (out / name).open("w", encoding="utf-8") as fh:
            for row in scored["wrong"]:  # type: ignore[attr-defined]
                fh.write(json.dumps(row) + "\n")
    print_tables(console, summary)
    chart = save_chart(out / "veil_outcomes.png", summary)
    console.print(
        f"Wrote {out / 'veil_sentences.csv'}, {out / 'veil_summary.csv'}"
        + (f" and {chart}" if chart else " (no chart: install the 'bench' extra)")
    )
    return 0


def gold_accuracy(gold: list[dict]) -> dict[str, object]:  # type: ignore[type-arg]
    annotated = [g for g in gold if g.get("tree")]
    wrong = []
    for g in annotated:
        got = tree_notation(parse(g["sentence"]))
        if got != g["tree"]:
            wrong.append({"sentence": g["sentence"], "gold": g["tree"], "got": got})
    right = len(annotated) - len(wrong)
    return {
        "n": len(annotated),
        "right": right,
        "wrong": wrong,
        "pct": 100.0 * right / len(annotated) if annotated else float("nan"),
    }


def summarise(results: list[Result], gold: dict[str, object], cold: float) -> dict[str, object]:
    def counts(rows: list[Result], original: bool) -> dict[str, int]:
        key = (lambda r: r.sentence.original) if original else (lambda r: r.outcome)
        return {o: sum(1 for r in rows if key(r) == o) for o in OUTCOMES}

    valid = [r for r in results if r.sentence.valid]
    ours_ms = [r.ms for r in results]
    theirs_ms = [r.sentence.openccg_ms for r in results if r.sentence.openccg_ms is not None]
    lost = [r.sentence.text for r in valid if r.sentence.original == "tree" and r.outcome != "tree"]
    return {
        "n": len(results),
        "n_valid": len(valid),
        "ours_valid": counts(valid, False),
        "orig_valid": counts(valid, True),
        "ours_all": counts(results, False),
        "orig_all": counts(results, True),
        "ours_parsed": sum(1 for r in results if r.outcome != "failed"),
        "orig_parsed": sum(1 for r in results if r.sentence.original != "failed"),
        "ours_ms": ours_ms,
        "theirs_ms": theirs_ms,
        "total_ms": [r.total_ms for r in results],
        "cold_s": cold,
        "gold": gold,
        "lost": lost,
    }


def _pct(part: int, whole: int) -> str:
    return f"{part} ({100.0 * part / whole:.1f}%)" if whole else "0"


def print_tables(console: Console, s: dict) -> None:  # type: ignore[type-arg]
    n, nv = s["n"], s["n_valid"]
    table = Table(title=f"VEIL-500 outcomes ({nv} valid / {n} sentences)")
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
            o,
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

    gold = s["gold"]
    tv = 100.0 * s["ours_valid"]["tree"] / nv if nv else 0.0
    checks = [
        (
            "tree generated, valid",
            f"{tv:.1f}%",
            f"≥ {TARGETS['tree_valid']}%",
            tv >= TARGETS["tree_valid"],
        ),
        ("original's trees kept", f"{len(s['lost'])} lost", "0 lost", not s["lost"]),
        (
            "gold exact match",
            f"{gold['right']}/{gold['n']} = {gold['pct']:.1f}%",
            f"≥ {TARGETS['gold']}%",
            gold["pct"] >= TARGETS["gold"],
        ),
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
    held = s.get("held_out")
    if held and held["n"]:
        targets.add_row(
            "held-out gold exact match (never tuned on)",
            f"{held['right']}/{held['n']} = {held['pct']:.1f}%",
            "reported",
            "",
        )
    console.print(targets)


def write_sentences(path: Path, results: list[Result]) -> None:
    with path.open("w", newline="", encoding="utf-8") as fh:
        w = csv.writer(fh)
        w.writerow(
            [
                "sample_id",
                "sentence_id",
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
        w.writerow(["gold exact match %", f"{s['gold']['pct']:.2f}", ""])
        held = s.get("held_out")
        if held and held["n"]:
            w.writerow(["held-out gold exact match %", f"{held['pct']:.2f}", ""])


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

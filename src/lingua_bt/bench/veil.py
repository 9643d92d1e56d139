"""``lingua bench veil``: the language stage on the VEIL-500 corpus, side by side with the original.

Correctness comes first: the exact match of the tree notation against the three hand-annotated
gold sets of ``bench.veil_gold`` (the fresh held-out set leads; every item counts, "not a command"
items included). Then every sentence of the corpus is parsed with an empty dialogue context (as
``lingua parse --jsonl`` does) and classified like the paper's figure: *tree generated* (a frame
that compiles to a tree, right or wrong: not a correctness measure), *parse only* (a frame but no
tree) or *failed*. The original system's outcome per sentence comes from ``sentences.csv`` and
OpenCCG's parse time from ``baselines/openccg_veil.csv``.

Writes ``veil_sentences.csv`` (one row per sentence), ``veil_summary.csv``, one mismatch list per
gold set and ``veil_outcomes.png`` into the output directory, and prints the tables.
"""

from __future__ import annotations

import csv
import json
import random
import subprocess
import sys
import time
from collections.abc import Sequence
from dataclasses import dataclass
from pathlib import Path

from rich.console import Console
from rich.progress import Progress

from lingua_bt.bench import veil_report as report
from lingua_bt.bench.veil_gold import (
    GOLD_SETS,
    GoldSet,
    Output,
    Score,
    check_gold_dir,
    default_gold_dir,
    is_statement,
    load_gold,
    score,
)
from lingua_bt.bench.veil_report import OUTCOMES
from lingua_bt.errors import UsageError
from lingua_bt.language.parser import Parser, default_parser
from lingua_bt.pipeline import tree_notation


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
    statement: bool  # the utterance was read as a fact told, not an action

    @property
    def output(self) -> Output:
        return Output(self.tree, self.statement)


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


def run_one(sentence: Sentence, parser: Parser | None = None) -> Result:
    """One sentence parsed (by the default parser unless given) and classified."""
    start = time.perf_counter()
    result = (parser or default_parser()).parse(sentence.text)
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
        is_statement(result.frame),
    )


def output_of(text: str, parser: Parser | None = None) -> Output:
    result = (parser or default_parser()).parse(text)
    return Output(tree_notation(result), is_statement(result.frame))


def score_set(
    gold_dir: Path,
    gold_set: GoldSet,
    known: dict[tuple[int, int], Output] | None = None,
    parser: Parser | None = None,
) -> Score:
    """One gold set scored; sentences already parsed (``known``) are not parsed again."""
    gold = load_gold(gold_dir, gold_set)
    known = known or {}
    outputs = {}
    for row in gold:
        key = (row["sample_id"], row["sentence_id"])
        outputs[key] = known[key] if key in known else output_of(row["sentence"], parser)
    return score(gold, outputs)


def cold_start_seconds() -> float:
    """Wall time of a fresh ``lingua parse`` process (import, load, first parse)."""
    start = time.perf_counter()
    subprocess.run(
        [sys.executable, "-m", "lingua_bt.interfaces.cli", "parse", "pick up the block"],
        check=False,
        capture_output=True,
    )
    return time.perf_counter() - start


def run(
    console: Console,
    data: Path | None,
    out: Path,
    limit: int | None,
    seed: int,
    gold_dir: Path | None = None,
    parser: Parser | None = None,
    overrides: Sequence[str] = (),
) -> int:
    """The benchmark, with ``parser`` (the default one unless given: ``--set`` builds one)."""
    parser = parser or default_parser()
    gold_dir = gold_dir or default_gold_dir()
    check_gold_dir(gold_dir)
    corpus = load_corpus(data or default_data_dir())
    if limit:
        corpus = random.Random(seed).sample(corpus, min(limit, len(corpus)))
    if overrides:
        console.print(f"Settings changed: {', '.join(overrides)}", markup=False)
    parser.parse("warm up the parser")  # cold start is measured separately, in a fresh process
    results: list[Result] = []
    with Progress(console=console, transient=True) as progress:
        job = progress.add_task("VEIL-500", total=len(corpus))
        for sentence in corpus:
            results.append(run_one(sentence, parser))
            progress.advance(job)
    known = {(r.sentence.sample_id, r.sentence.sentence_id): r.output for r in results}
    scores = {s.key: score_set(gold_dir, s, known, parser) for s in GOLD_SETS}
    sets = {
        (row["sample_id"], row["sentence_id"]): s.key
        for s in GOLD_SETS
        for row in load_gold(gold_dir, s)
    }
    cold = cold_start_seconds()
    out.mkdir(parents=True, exist_ok=True)
    report.write_sentences(out / "veil_sentences.csv", results, sets)
    summary = summarise(results, scores, cold)
    report.write_summary(out / "veil_summary.csv", summary)
    for gold_set in GOLD_SETS:
        with (out / gold_set.mismatches).open("w", encoding="utf-8") as fh:
            for row in scores[gold_set.key].mismatches:
                fh.write(json.dumps(row) + "\n")
    report.print_tables(console, summary)
    chart = report.save_chart(out / "veil_outcomes.png", summary)
    console.print(
        f"Wrote {out / 'veil_sentences.csv'}, {out / 'veil_summary.csv'}, the mismatches of each "
        "gold set"
        + (f" and {chart}" if chart else " (no chart: install the 'bench' extra)")
        + f". Do not read {out / GOLD_SETS[0].mismatches} while fixing the parser.",
        markup=False,
    )
    return 0


def summarise(results: list[Result], scores: dict[str, Score], cold: float) -> dict[str, object]:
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
        "scores": scores,
        "lost": lost,
    }

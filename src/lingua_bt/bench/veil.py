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

``--jobs N`` parses the corpus in N worker processes (:func:`parse_all`): the sentences are dealt
round-robin, each worker parses its share with an empty context as one process would, and the
results are put back in corpus order, so every outcome, tree, frame and error is the same as
with one process (``tests/bench/test_veil_jobs.py``); only the times differ, each measured in
its worker.
"""

from __future__ import annotations

import csv
import json
import multiprocessing
import random
import time
from collections.abc import Sequence
from dataclasses import dataclass
from multiprocessing.connection import Connection, wait
from multiprocessing.process import BaseProcess
from pathlib import Path

from rich.console import Console
from rich.progress import Progress

from lingua_bt.bench import coldstart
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

COLD_RUNS = 5  # fresh processes timed for the cold start; the fastest is reported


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


def parse_all(
    corpus: Sequence[Sentence],
    parser: Parser | None = None,
    jobs: int = 1,
    overrides: Sequence[str] = (),
    console: Console | None = None,
) -> list[Result]:
    """Every sentence parsed and classified (:func:`run_one`), in corpus order.

    With ``jobs`` > 1 the sentences are dealt round-robin to that many worker processes, forked
    where the platform can fork, so each starts with this process's parser, loaded and warm;
    elsewhere (spawn) each builds the packaged parser with ``overrides``. A progress bar is
    shown on ``console``; it starts after the fork (its refresh thread must not be forked)."""
    parser = parser or default_parser()
    jobs = max(1, min(jobs, len(corpus)))
    workers = _start_workers(corpus, parser, jobs, overrides) if jobs > 1 else {}
    results: list[list[Result]] = [[] for _ in range(jobs)]
    with Progress(console=console, transient=True, disable=console is None) as progress:
        task = progress.add_task("VEIL-500", total=len(corpus))
        if not workers:
            for sentence in corpus:
                results[0].append(run_one(sentence, parser))
                progress.advance(task)
        pending = {conn: k for k, conn in enumerate(workers)}
        while pending:
            for conn in wait(list(pending)):
                assert isinstance(conn, Connection)
                try:
                    result = conn.recv()
                except EOFError:  # the worker died: its traceback is on stderr
                    raise RuntimeError(f"veil --jobs: worker {pending[conn]} stopped") from None
                if result is None:  # that worker's share is done
                    del pending[conn]
                    continue
                results[pending[conn]].append(result)
                progress.advance(task)
    for process in workers.values():
        process.join()
    ordered: list[Result] = [None] * len(corpus)  # type: ignore[list-item]
    for k, share in enumerate(results):
        ordered[k::jobs] = share
    return ordered


def _start_workers(
    corpus: Sequence[Sentence], parser: Parser, jobs: int, overrides: Sequence[str]
) -> dict[Connection, BaseProcess]:
    """Start ``jobs`` processes, worker k parsing ``corpus[k::jobs]``: their result pipes, in
    that order, and the processes."""
    fork = "fork" in multiprocessing.get_all_start_methods()
    context = multiprocessing.get_context("fork") if fork else multiprocessing.get_context("spawn")
    # forked, a worker shares this parser (nothing is pickled); spawned, it builds its own
    source: Parser | tuple[str, ...] = parser if fork else tuple(overrides)
    workers: dict[Connection, BaseProcess] = {}
    for k in range(jobs):
        receive, send = context.Pipe(duplex=False)
        process = context.Process(
            target=_parse_share, args=(list(corpus[k::jobs]), source, send), daemon=True
        )
        process.start()
        send.close()  # the worker holds the sending end; EOF here means it has gone
        workers[receive] = process
    return workers


def _parse_share(
    sentences: list[Sentence], source: Parser | tuple[str, ...], send: Connection
) -> None:
    """A worker process: send the result of each sentence, then None."""
    if isinstance(source, Parser):
        parser = source
    else:
        from lingua_bt.language.config import load_config

        parser = Parser(config=load_config(source)) if source else default_parser()
    for sentence in sentences:
        send.send(run_one(sentence, parser))
    send.send(None)
    send.close()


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


def cold_start_seconds(runs: int = COLD_RUNS) -> float:
    """Wall time of a fresh ``lingua parse`` process (import, load, first parse), the fastest of
    ``runs`` (other work on the machine only ever adds to it; ``lingua bench coldstart`` has
    the whole table)."""
    return coldstart.parse_seconds(runs)


def run(
    console: Console,
    data: Path | None,
    out: Path,
    limit: int | None,
    seed: int,
    gold_dir: Path | None = None,
    parser: Parser | None = None,
    overrides: Sequence[str] = (),
    jobs: int = 1,
) -> int:
    """The benchmark, with ``parser`` (the default one unless given: ``--set`` builds one, and
    ``overrides`` name its settings) and ``jobs`` worker processes."""
    parser = parser or default_parser()
    gold_dir = gold_dir or default_gold_dir()
    check_gold_dir(gold_dir)
    corpus = load_corpus(data or default_data_dir())
    if limit:
        corpus = random.Random(seed).sample(corpus, min(limit, len(corpus)))
    if overrides:
        console.print(f"Settings changed: {', '.join(overrides)}", markup=False)
    parser.parse("warm up the parser")  # cold start is measured separately, in a fresh process
    start = time.perf_counter()
    results = parse_all(corpus, parser, jobs, overrides, console)
    elapsed = time.perf_counter() - start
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
    workers = f"{jobs} worker processes" if jobs > 1 else "one process"
    console.print(
        f"Parsed {len(corpus)} sentences in {elapsed:.2f} s ({workers}; the wall time of the "
        "corpus pass, not counting the gold sets, the cold start or the files).",
        markup=False,
    )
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
